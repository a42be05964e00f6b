//! The SIMD twin of `shade` against the normative scalar `phong_model::shade` on random inputs:
//! every light type (with attenuation, ranges, per-light ambient, spot cutoff, soft edge and
//! exponent), Phong and Blinn, one- and two-sided points, shininess from 0 to 512. A seeded
//! loop of 20 000 groups of sixteen points; each channel must agree within a relative error of
//! 1e-4 (relative to the larger of the value and 1e-3, since near 0 a relative bound means
//! nothing). Both lane implementations are checked (AVX2+FMA where this CPU has it), and both
//! ways of raising to a power: groups whose lanes differ in shininess (`exp2(α·log2 x)`) and
//! groups of one whole shininess from 0 to 300 (repeated squaring up to 256), as a group on
//! one material has; spot exponents are whole in a third of the spots.

use phong_model::light::SpotCone;
use phong_model::{
    shade, AmbientLight, Attenuation, DirectionalLight, Light, PointLight, ShadingMaterial,
    SpecularModel, SpotLight, SurfacePoint, Vec3,
};
use phong_raster::shade8::{shade_points_at, Points8};
use phong_raster::simd::{Level, LANES};

mod common;
use common::rng::Rng;

/// The largest relative difference allowed.
const MAX_RELATIVE: f32 = 1e-4;
/// Below this, differences are measured against it instead of the value.
const FLOOR: f32 = 1e-3;
/// Groups of sixteen points per check.
const GROUPS: usize = 20_000;

/// The test's own draws on top of the shared generator.
impl Rng {
    fn color(&mut self) -> Vec3 {
        Vec3::new(self.next(), self.next(), self.next())
    }
    fn point(&mut self) -> Vec3 {
        Vec3::new(
            self.range(-5.0, 5.0),
            self.range(-5.0, 5.0),
            self.range(-5.0, 5.0),
        )
    }
    fn attenuation(&mut self) -> Attenuation {
        Attenuation {
            coefficients: [
                self.range(0.2, 1.0),
                self.range(0.0, 0.3),
                self.range(0.0, 0.1),
            ],
            range: (self.next() < 0.3).then(|| self.range(2.0, 12.0)),
        }
    }
}

fn random_lights(r: &mut Rng) -> Vec<Light> {
    let mut lights = vec![Light::Ambient(AmbientLight {
        color: r.color() * 0.2,
    })];
    for k in 0..6 {
        let light = match k % 3 {
            0 => Light::Point(PointLight {
                position: r.point(),
                diffuse: r.color(),
                specular: r.color(),
                ambient: r.color() * 0.1,
                attenuation: r.attenuation(),
            }),
            1 => Light::Directional(DirectionalLight {
                direction: r.unit(),
                diffuse: r.color(),
                specular: r.color(),
                ambient: Vec3::ZERO,
            }),
            _ => {
                let mut cone = SpotCone::new(r.range(10.0, 90.0).to_radians());
                if r.next() < 0.5 {
                    cone.cos_inner = Some((cone.cos_cutoff.acos() * r.range(0.3, 0.9)).cos());
                }
                let e = r.next();
                if e < 0.3 {
                    cone.exponent = r.range(0.0, 20.0);
                } else if e < 0.6 {
                    cone.exponent = (r.range(0.0, 20.0)).floor();
                }
                let position = r.point();
                // Aim roughly at the origin so that the cone covers some points.
                let direction = (-position + r.unit() * 2.0).normalize();
                Light::Spot(SpotLight {
                    position,
                    direction,
                    diffuse: r.color(),
                    specular: r.color(),
                    ambient: r.color() * 0.1,
                    attenuation: r.attenuation(),
                    cone,
                })
            }
        };
        lights.push(light);
    }
    lights
}

/// Random points; with `whole`, every lane has one whole shininess from 0 to 300.
fn random_points(r: &mut Rng, whole: bool) -> (Points8, Vec<(SurfacePoint, ShadingMaterial)>) {
    let mut pts = Points8::default();
    let mut scalar = Vec::new();
    let shared = r.range(0.0, 301.0).floor().min(300.0);
    for lane in 0..LANES {
        let p = Vec3::new(r.range(-2.0, 2.0), r.range(-2.0, 2.0), r.range(-2.0, 2.0));
        let point = SurfacePoint {
            position: p,
            normal: r.unit(),
            view: r.unit(),
            two_sided: r.next() < 0.7,
        };
        let shininess = match lane % 4 {
            _ if whole => shared,
            0 => 0.0,
            1 => r.range(0.0, 2.0),
            2 => r.range(1.0, 128.0),
            _ => r.range(100.0, 512.0),
        };
        let m = ShadingMaterial {
            ambient: r.color(),
            diffuse: r.color(),
            specular: if r.next() < 0.2 {
                Vec3::ZERO
            } else {
                r.color()
            },
            shininess,
            emission: r.color() * 0.1,
        };
        pts.set_lane(lane, &point, &m);
        scalar.push((point, m));
    }
    (pts, scalar)
}

/// The largest relative error of `level`'s lanes against scalar `shade` over the random cases
/// (every other group of one whole shininess).
fn worst_error(level: Level, model: SpecularModel, seed: u64) -> f32 {
    let mut r = Rng(seed);
    let mut worst = 0.0f32;
    for group in 0..GROUPS {
        let lights = random_lights(&mut r);
        let (pts, scalar) = random_points(&mut r, group % 2 == 1);
        let got = shade_points_at(level, &pts, &lights, model);
        for (lane, (point, m)) in scalar.iter().enumerate() {
            let want = shade(point, m, &lights, model, &mut |_, _| true);
            for c in 0..3 {
                let (g, w) = (got[c][lane], want[c]);
                let err = (g - w).abs() / w.abs().max(FLOOR);
                assert!(err.is_finite(), "non-finite result {g} for {w}");
                worst = worst.max(err);
            }
        }
    }
    worst
}

/// The best lanes of this CPU, Phong specular.
#[test]
fn best_lanes_match_scalar_phong() {
    let e = worst_error(Level::detect(), SpecularModel::Phong, 1);
    eprintln!("worst {e:e}");
    assert!(e <= MAX_RELATIVE, "worst relative error {e:e}");
}

/// The best lanes of this CPU, Blinn-Phong specular.
#[test]
fn best_lanes_match_scalar_blinn() {
    let e = worst_error(Level::detect(), SpecularModel::Blinn, 2);
    assert!(e <= MAX_RELATIVE, "worst relative error {e:e}");
}

/// The portable lanes (what a CPU without AVX2 runs), Phong.
#[test]
fn portable_lanes_match_scalar_phong() {
    let e = worst_error(Level::Portable, SpecularModel::Phong, 3);
    assert!(e <= MAX_RELATIVE, "worst relative error {e:e}");
}

/// The portable lanes, Blinn-Phong.
#[test]
fn portable_lanes_match_scalar_blinn() {
    let e = worst_error(Level::Portable, SpecularModel::Blinn, 4);
    assert!(e <= MAX_RELATIVE, "worst relative error {e:e}");
}

/// A one-sided point seen from behind gets only emission and ambient terms, in both: here with
/// a single point light whose per-light ambient is zero, exactly `ke + ka ⊙ La`.
#[test]
fn one_sided_back_face_gets_ambient_only() {
    let lights = vec![
        Light::Ambient(AmbientLight {
            color: Vec3::splat(0.25),
        }),
        Light::Point(PointLight::new(Vec3::new(0.0, 0.0, -3.0))),
    ];
    let mut pts = Points8::default();
    for lane in 0..LANES {
        pts.normal[2][lane] = 1.0;
        pts.view[2][lane] = -1.0;
        pts.ambient[0][lane] = 0.8;
        pts.emission[1][lane] = 0.1;
        pts.shininess[lane] = 32.0;
    }
    // ke + ka·La = (0.8·0.25, 0.1, 0) = (0.2, 0.1, 0).
    let got = shade_points_at(Level::detect(), &pts, &lights, SpecularModel::Phong);
    for ((r, g), b) in got[0].iter().zip(&got[1]).zip(&got[2]) {
        assert!((r - 0.2).abs() < 1e-6, "{r}");
        assert!((g - 0.1).abs() < 1e-6, "{g}");
        assert_eq!(*b, 0.0);
    }
}
