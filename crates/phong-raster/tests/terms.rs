//! The rasterizer honours `scene.settings.terms` ([`TermMask`]): every pixel keeps only the
//! masked terms, so the lighting passes add up to the full render. The model is linear in its
//! terms (`I = ke + ambient + diffuse + specular`, each a sum over lights), so summing the
//! renders of a partition of the terms gives the full image up to `f32` rounding of the
//! regrouped sums (far below 1e-5 for values of order 1).

mod common;

use common::{spheres_scene, with_mesh_shading};
use phong_model::{Image, NoProgress, Renderer, Scene, ShadingMode, TermMask, Vec3};
use phong_raster::Rasterizer;
use std::sync::Arc;

/// How far a sum of passes may be from the full render, per channel (linear units).
const TOLERANCE: f32 = 1e-5;

fn render(mut scene: Scene, terms: TermMask) -> Image {
    scene.settings.terms = terms;
    let mut r = Rasterizer::new(Arc::new(scene)).expect("valid scene");
    r.render(&NoProgress).expect("render")
}

/// The pixel-wise sum of the renders of `scene` under each of `masks`.
fn sum_of(scene: &Scene, masks: &[TermMask]) -> Vec<Vec3> {
    let mut sum: Vec<Vec3> = Vec::new();
    for mask in masks {
        let img = render(scene.clone(), *mask);
        if sum.is_empty() {
            sum = img.pixels;
        } else {
            for (s, p) in sum.iter_mut().zip(&img.pixels) {
                *s += *p;
            }
        }
    }
    sum
}

/// The largest channel difference between two images' pixels.
fn max_diff(a: &[Vec3], b: &[Vec3]) -> f32 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (*x - *y).abs().max_element())
        .fold(0.0, f32::max)
}

/// A mask with only the channel that `set` turns on.
fn only(set: fn(&mut TermMask)) -> TermMask {
    let mut m = TermMask::NONE;
    set(&mut m);
    m
}

/// The four local channels of the model.
fn channel_masks() -> [TermMask; 4] {
    [
        only(|m| m.emission = true),
        only(|m| m.ambient = true),
        only(|m| m.diffuse = true),
        only(|m| m.specular = true),
    ]
}

/// A small scene with every light type (ambient, point, spot, ranged point, directional), an
/// emissive sphere, spheres, a plane and a mesh.
fn scene(mode: ShadingMode) -> Scene {
    with_mesh_shading(spheres_scene(96, 64), mode)
}

/// Emission + ambient + diffuse + specular = the full render (background included: the
/// emission pass owns it), with the per-pixel (Phong) mesh.
#[test]
fn channel_passes_sum_to_full_render() {
    let s = scene(ShadingMode::Phong);
    let full = render(s.clone(), TermMask::ALL);
    let sum = sum_of(&s, &channel_masks());
    let d = max_diff(&sum, &full.pixels);
    assert!(
        d <= TOLERANCE,
        "channel passes differ from the full render by {d}"
    );
}

/// The same with a Gouraud mesh: its vertex colours come from the scalar `shade_masked`.
#[test]
fn gouraud_channel_passes_sum_to_full_render() {
    let s = scene(ShadingMode::Gouraud);
    let full = render(s.clone(), TermMask::ALL);
    let sum = sum_of(&s, &channel_masks());
    let d = max_diff(&sum, &full.pixels);
    assert!(d <= TOLERANCE, "Gouraud passes differ by {d}");
}

/// `light:N` for every light, plus the emission pass, = the full render.
#[test]
fn light_passes_plus_emission_sum_to_full_render() {
    let s = scene(ShadingMode::Phong);
    let full = render(s.clone(), TermMask::ALL);
    let mut masks: Vec<TermMask> = (0..s.lights.len()).map(TermMask::light_only).collect();
    masks.push(only(|m| m.emission = true));
    let sum = sum_of(&s, &masks);
    let d = max_diff(&sum, &full.pixels);
    assert!(d <= TOLERANCE, "light passes differ by {d}");
}

/// One light alone is not the whole image: the spot light's pass (light 2) is nonzero
/// somewhere and darker than the full render everywhere (every term is non-negative).
#[test]
fn one_light_is_part_of_the_image() {
    let s = scene(ShadingMode::Phong);
    let full = render(s.clone(), TermMask::ALL);
    let spot = render(s, TermMask::light_only(2));
    assert!(spot.pixels.iter().any(|p| p.max_element() > 0.01));
    for (a, b) in spot.pixels.iter().zip(&full.pixels) {
        assert!(a.cmple(*b + Vec3::splat(TOLERANCE)).all(), "{a} > {b}");
    }
}

/// The raster has no reflection or transmission: those passes are black, background included.
#[test]
fn reflection_and_transmission_passes_are_black() {
    let s = scene(ShadingMode::Phong);
    for mask in [
        only(|m| m.reflection = true),
        only(|m| m.transmission = true),
    ] {
        let img = render(s.clone(), mask);
        assert!(img.pixels.iter().all(|p| *p == Vec3::ZERO), "{mask:?}");
    }
}

/// The emission pass shows the background where nothing is hit (the top-left corner looks
/// above the ground plane at the sky) and the other passes do not.
#[test]
fn background_belongs_to_emission() {
    let s = scene(ShadingMode::Phong);
    let bg = s.settings.background;
    let emission = render(s.clone(), only(|m| m.emission = true));
    assert_eq!(emission.get(0, 0), bg);
    let diffuse = render(s, only(|m| m.diffuse = true));
    assert_eq!(diffuse.get(0, 0), Vec3::ZERO);
}
