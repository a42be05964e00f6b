//! The highlight floors of `phong_raster::spec_floor` change a result by at most
//! `NEGLIGIBLE` per light, plus one rounding step of the result per light: a group of points
//! of one material (the only case the rasterizer uses floors for) under random point, spot and
//! directional lights, bright ones included, shaded with and without the floors, for shininess
//! from 1 to 512. (The rounding steps: a dropped term, however small, changes the partial sum
//! it would have joined, and each later, larger term added to the two partial sums can round
//! to neighbouring floats — half a step of the result each, in each sum, the terms being
//! positive. Seen: a 3.7·10⁻¹¹ term and a one-step difference of 0.154; a two-step difference
//! of 0.0461.)

use glam::Vec3;
use phong_model::light::SpotCone;
use phong_model::{
    Attenuation, DirectionalLight, Light, PointLight, ShadingMaterial, SpecularModel, SpotLight,
    TermMask,
};
use phong_raster::shade8::{shade8_masked, PerLight, Points8};
use phong_raster::simd::portable::Portable;
use phong_raster::simd::{Lanes, LANES};
use phong_raster::spec_floor::{SpecFloors, NEGLIGIBLE};

mod common;
use common::rng::Rng;

/// Groups of points.
const GROUPS: usize = 20_000;

/// The test's own draw on top of the shared generator.
impl Rng {
    fn color(&mut self, scale: f32) -> Vec3 {
        Vec3::new(self.next(), self.next(), self.next()) * scale
    }
}

fn lights(r: &mut Rng) -> Vec<Light> {
    (0..6)
        .map(|k| {
            // Up to 40× brighter than white: the floors must scale with the light.
            let (d, s) = (r.color(40.0), r.color(40.0));
            let attenuation = Attenuation {
                coefficients: [r.range(0.05, 1.0), r.range(0.0, 0.3), r.range(0.0, 0.1)],
                range: None,
            };
            let position = Vec3::new(r.range(-5.0, 5.0), r.range(-5.0, 5.0), r.range(-5.0, 5.0));
            match k % 3 {
                0 => Light::Point(PointLight {
                    position,
                    diffuse: d,
                    specular: s,
                    ambient: Vec3::ZERO,
                    attenuation,
                }),
                1 => Light::Directional(DirectionalLight {
                    direction: r.unit(),
                    diffuse: d,
                    specular: s,
                    ambient: Vec3::ZERO,
                }),
                _ => Light::Spot(SpotLight {
                    position,
                    direction: (-position + r.unit() * 2.0).normalize(),
                    diffuse: d,
                    specular: s,
                    ambient: Vec3::ZERO,
                    attenuation,
                    cone: SpotCone::new(r.range(20.0, 90.0).to_radians()),
                }),
            }
        })
        .collect()
}

/// The largest difference beyond one rounding step per light, in units of
/// `NEGLIGIBLE · lights`, between shading with and without floors, over the random groups; and
/// how many groups differ at all.
fn worst(model: SpecularModel) -> (f64, usize) {
    let mut r = Rng(7 + model as u64);
    let (mut worst, mut differing) = (0.0f64, 0);
    let mut table = SpecFloors::default();
    for _ in 0..GROUPS {
        let lights = lights(&mut r);
        let m = ShadingMaterial {
            ambient: Vec3::ZERO,
            // No diffuse colour: the result is the highlights alone, so what a skip drops is
            // not lost in the rounding of a larger sum.
            diffuse: Vec3::ZERO,
            specular: r.color(1.0),
            shininess: [1.0, 8.0, 32.0, 128.0, 512.0][(r.next() * 5.0) as usize % 5],
            emission: Vec3::ZERO,
        };
        table.update(std::slice::from_ref(&m), &lights);
        let mut pts = Points8::default();
        for lane in 0..LANES {
            let (p, n, v) = (r.color(4.0) - 2.0, r.unit(), r.unit());
            for (dst, x) in [
                (&mut pts.position, p),
                (&mut pts.normal, n),
                (&mut pts.view, v),
            ] {
                dst[0][lane] = x.x;
                dst[1][lane] = x.y;
                dst[2][lane] = x.z;
            }
            pts.two_sided[lane] = true;
        }
        let (g, mat) = (
            pts.geometry::<Portable>(),
            phong_raster::shade8::Mat8::splat(&m),
        );
        let one = &mut |_, _: &_, _: &_, _| Portable::splat(1.0);
        let mask = TermMask::ALL;
        let exact = shade8_masked::<Portable>(&g, &mat, &lights, model, &mask, PerLight::NONE, one);
        let floored = shade8_masked::<Portable>(
            &g,
            &mat,
            &lights,
            model,
            &mask,
            PerLight {
                floors: table.of(0),
                ..PerLight::NONE
            },
            one,
        );
        let (e, f) = (
            [exact.x, exact.y, exact.z],
            [floored.x, floored.y, floored.z],
        );
        for c in 0..3 {
            for (a, b) in e[c].to_array().iter().zip(f[c].to_array()) {
                let d = (*a as f64 - b as f64).abs();
                differing += (d > 0.0) as usize;
                // A rounding step of the result: the gap from `a` to the next float away from 0.
                let step = (f32::from_bits(a.abs().to_bits() + 1) - a.abs()) as f64;
                let excess = (d - step * lights.len() as f64).max(0.0);
                worst = worst.max(excess / (NEGLIGIBLE as f64 * lights.len() as f64));
            }
        }
    }
    (worst, differing)
}

/// Phong: every difference is within the bound, and the floors did skip terms.
#[test]
fn floors_drop_only_negligible_phong_terms() {
    let (w, n) = worst(SpecularModel::Phong);
    eprintln!("worst {w} of the bound, {n} differing channels");
    assert!(w <= 1.0, "a skipped term was {w} times the bound");
    assert!(
        n > 0,
        "no group skipped a highlight: the floors are not used"
    );
}

/// Blinn-Phong likewise.
#[test]
fn floors_drop_only_negligible_blinn_terms() {
    let (w, n) = worst(SpecularModel::Blinn);
    eprintln!("worst {w} of the bound, {n} differing channels");
    assert!(w <= 1.0, "a skipped term was {w} times the bound");
    assert!(
        n > 0,
        "no group skipped a highlight: the floors are not used"
    );
}
