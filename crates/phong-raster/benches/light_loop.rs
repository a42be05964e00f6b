//! The cost of the SIMD light loop ([`phong_raster::shade8`]) per light and per point, against
//! the scalar reference [`phong_model::shade`] on the same points in the same run:
//!
//! ```text
//! cargo bench -p phong-raster --bench light_loop
//! ```
//!
//! Sixteen points on a tilted patch seen from above, one material (`α = 32`, or `30.5` where a
//! row says so: the power through `log2`/`exp2` instead of repeated squaring), every light
//! reaching every point (the worst case for the loop: no light is skipped, every highlight is
//! computed). Each row times 1 and 8 lights of one kind, in nanoseconds a point; the columns
//! `simd/light` and `scalar/light` are what one more light adds to a point. Times are the best
//! of five runs (a shared machine only ever slows a run down).

use phong_model::{
    Attenuation, DirectionalLight, Light, PointLight, ShadingMaterial, SpecularModel, SpotCone,
    SpotLight, SurfacePoint, Vec3,
};
use phong_raster::shade8::{shade_points_at, Points8};
use phong_raster::simd::{Level, LANES};
use std::hint::black_box;
use std::time::Instant;

/// Calls of the 16-point kernel per timed run.
const CALLS: usize = 200_000;

/// The sixteen points: a 4×4 patch around the origin, normals tilted a little each, viewed
/// from `(0, 6, 4)`.
fn points() -> [SurfacePoint; LANES] {
    let eye = Vec3::new(0.0, 6.0, 4.0);
    std::array::from_fn(|l| {
        let (i, j) = ((l % 4) as f32, (l / 4) as f32);
        let position = Vec3::new(i * 0.1 - 0.15, 0.0, j * 0.1 - 0.15);
        let normal = Vec3::new(0.05 * (i - 1.5), 1.0, 0.05 * (j - 1.5)).normalize();
        SurfacePoint::new(position, normal, (eye - position).normalize())
    })
}

/// The points and `material` in lanes.
fn lanes(pts: &[SurfacePoint; LANES], m: &ShadingMaterial) -> Points8 {
    let mut p = Points8::default();
    for (l, s) in pts.iter().enumerate() {
        p.set_lane(l, s, m);
    }
    p
}

/// `count` lights of one kind, above the patch, spread so no two are alike.
fn lights(kind: &str, count: usize) -> Vec<Light> {
    let att = Attenuation {
        coefficients: [1.0, 0.0, 0.03],
        range: None,
    };
    let color = Vec3::new(0.9, 0.8, 0.7);
    (0..count)
        .map(|k| {
            let position = Vec3::new(k as f32 * 0.4 - 1.4, 5.0, 1.0 + 0.1 * k as f32);
            match kind {
                "point" => Light::Point(PointLight {
                    diffuse: color,
                    specular: color,
                    attenuation: att,
                    ..PointLight::new(position)
                }),
                "spot" => Light::Spot(SpotLight {
                    position,
                    direction: (Vec3::ZERO - position).normalize(),
                    diffuse: color,
                    specular: color,
                    ambient: Vec3::ZERO,
                    attenuation: att,
                    cone: SpotCone {
                        exponent: 2.0,
                        ..SpotCone::new(60f32.to_radians())
                    },
                }),
                _ => Light::Directional(DirectionalLight {
                    diffuse: color,
                    specular: color,
                    ..DirectionalLight::new((Vec3::ZERO - position).normalize())
                }),
            }
        })
        .collect()
}

/// Best of five runs of `CALLS` calls of `f`, in nanoseconds per point.
fn time(mut f: impl FnMut() -> f32) -> f64 {
    let mut best = f64::INFINITY;
    let mut sink = 0.0;
    for _ in 0..5 {
        let t = Instant::now();
        for _ in 0..CALLS {
            sink += f();
        }
        best = best.min(t.elapsed().as_secs_f64() * 1e9 / (CALLS * LANES) as f64);
    }
    black_box(sink);
    best
}

fn main() {
    let level = Level::detect();
    let pts = points();
    println!("light loop, {LANES} points a call, lanes: {level:?}; ns per point (best of 5)");
    println!(
        "{:<28} {:>6} {:>10} {:>10} {:>8} {:>12} {:>12}",
        "lights", "count", "simd", "scalar", "ratio", "simd/light", "scalar/light"
    );
    let rows = [
        ("point", SpecularModel::Phong, 32.0),
        ("point", SpecularModel::Blinn, 32.0),
        ("point", SpecularModel::Phong, 30.5),
        ("spot", SpecularModel::Phong, 32.0),
        ("directional", SpecularModel::Phong, 32.0),
    ];
    for (kind, model, alpha) in rows {
        let material = ShadingMaterial {
            specular: Vec3::splat(0.5),
            shininess: alpha,
            ..ShadingMaterial::default()
        };
        let simd_pts = lanes(&pts, &material);
        let mut per = [(0.0, 0.0); 2];
        for (slot, count) in [1usize, 8].into_iter().enumerate() {
            let ls = lights(kind, count);
            let simd = time(|| shade_points_at(level, black_box(&simd_pts), &ls, model)[0][5]);
            let scalar = time(|| {
                black_box(&pts)
                    .iter()
                    .map(|p| phong_model::shade(p, &material, &ls, model, &mut |_, _| true).x)
                    .sum()
            });
            per[slot] = (simd, scalar);
            let name = format!("{kind}, {model:?}, α = {alpha}");
            let (simd_light, scalar_light) = if slot == 1 {
                let n = (count - 1) as f64;
                (
                    format!("{:.2}", (simd - per[0].0) / n),
                    format!("{:.2}", (scalar - per[0].1) / n),
                )
            } else {
                (String::new(), String::new())
            };
            println!(
                "{name:<28} {count:>6} {simd:>10.2} {scalar:>10.2} {:>7.1}× {simd_light:>12} {scalar_light:>12}",
                scalar / simd
            );
        }
    }
}
