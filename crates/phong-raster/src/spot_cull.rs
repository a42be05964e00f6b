//! Spot lights a whole tile lies outside of, found once per tile so that its groups of sixteen
//! need not each test the cone ([`crate::shade8`] does that per group, and skips the light
//! where no lane is inside it — about a dozen vector operations per spot light and group).
//!
//! A tile's triangle samples are points on their primary rays at view depth `1/key`, so they
//! lie in the frustum slab between the tile's corner rays and its nearest and farthest keys;
//! the slab lies in the sphere around its eight corners. Where that sphere is outside a spot's
//! cone by a margin far above the rounding of the per-group test, every group of the tile
//! would skip the light: skipping it for the tile gives the same bits (a light skipped adds
//! nothing; outside the cone it adds exact zeros).
//!
//! Only tiles that show nothing but unclipped or clipped triangles are culled: spheres' and
//! planes' points come from intersecting the ray, and a plane's key stepped in `f32` near its
//! horizon can be far from its true `1/t`.

use crate::simd::Level;
use crate::tiles::TileRect;
use crate::view::View;
use glam::DVec3;
use phong_model::Light;

/// The relative widening of the tile's depth range, and of its bounding sphere's radius.
const SLACK: f64 = 1e-3;
/// How far below the cone's cosine the tile's largest `cos γ` must be.
const COS_MARGIN: f64 = 1e-4;

/// Fills `skip` (one flag per light of `lights`) with the spot lights that tile `rect` lies
/// outside of, given its samples' ids and depth keys (row-major over the rectangle) and the
/// number of triangle ids (`1..=triangles`); clears it (skips nothing) where the tile shows
/// anything else or nothing at all. Returns `skip` as a slice, empty when nothing is skipped.
/// `level` is the rasterizer's SIMD level (the key range is found in lanes on AVX2).
#[allow(clippy::too_many_arguments)]
pub fn cull_spots<'a>(
    level: Level,
    lights: &[Light],
    view: &View,
    rect: TileRect,
    ids: &[u32],
    keys: &[f32],
    triangles: u32,
    skip: &'a mut Vec<bool>,
) -> &'a [bool] {
    skip.clear();
    if !lights.iter().any(|l| matches!(l, Light::Spot(_))) {
        return skip;
    }
    let (lo, hi, top) = key_range(level, ids, keys);
    let finite = lo > 0.0 && hi.is_finite();
    if top == 0 || top > triangles || !finite {
        return skip;
    }
    let (z_near, z_far) = (
        (1.0 / hi as f64) * (1.0 - SLACK),
        (1.0 / lo as f64) * (1.0 + SLACK),
    );
    // The slab's eight corners: the corner samples' rays (`D·f = 1`) at both depths.
    let eye = view.rays.eye.as_dvec3();
    let ray = |i: u32, j: u32| {
        view.d0.as_dvec3() + i as f64 * view.dx.as_dvec3() + j as f64 * view.dy.as_dvec3()
    };
    let rays = [
        ray(rect.x0, rect.y0),
        ray(rect.x1 - 1, rect.y0),
        ray(rect.x0, rect.y1 - 1),
        ray(rect.x1 - 1, rect.y1 - 1),
    ];
    let mut points = [DVec3::ZERO; 8];
    for (k, d) in rays.iter().enumerate() {
        points[2 * k] = eye + *d * z_near;
        points[2 * k + 1] = eye + *d * z_far;
    }
    let centre = points.iter().sum::<DVec3>() / 8.0;
    let radius = points
        .iter()
        .map(|p| p.distance(centre))
        .fold(0.0f64, f64::max)
        * (1.0 + SLACK);
    skip.extend(lights.iter().map(|light| match light {
        Light::Spot(s) => outside_cone(
            s.position.as_dvec3(),
            s.direction.as_dvec3(),
            s.cone.cos_cutoff as f64,
            centre,
            radius,
        ),
        _ => false,
    }));
    if !skip.iter().any(|&s| s) {
        // Nothing to skip: an empty slice keeps the per-light check trivial.
        skip.clear();
    }
    skip
}

/// The tile's key range over the samples that show something (a key above 0: an empty sample
/// keeps the cleared 0, and nothing drawn has a key at or below it), and its largest id (above
/// the triangles': a sphere or a plane): `(lo, hi, top)`. In AVX2 lanes at [`Level::Avx2`]
/// (this runs for every tile).
fn key_range(level: Level, ids: &[u32], keys: &[f32]) -> (f32, f32, u32) {
    // `Level` is public, so a caller could ask for AVX2 on a CPU without it: check again (the
    // detection is cached), as `shade_tile` does.
    #[cfg(target_arch = "x86_64")]
    if level == Level::Avx2 && Level::detect() == Level::Avx2 {
        // SAFETY: AVX2 was detected.
        return unsafe { key_range_avx2(ids, keys) };
    }
    let _ = level;
    key_range_scalar(ids, keys)
}

/// [`key_range`] eight samples at a time.
///
/// # Safety
/// The CPU must support AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn key_range_avx2(ids: &[u32], keys: &[f32]) -> (f32, f32, u32) {
    use std::arch::x86_64::*;
    let n = ids.len().min(keys.len()) / 8 * 8;
    let (inf, zero) = (_mm256_set1_ps(f32::INFINITY), _mm256_setzero_ps());
    let (mut lo, mut hi, mut top) = (inf, zero, _mm256_setzero_si256());
    for i in (0..n).step_by(8) {
        // SAFETY: `i + 8 ≤ n`, within both slices.
        let (k, id) = unsafe {
            (
                _mm256_loadu_ps(keys.as_ptr().add(i)),
                _mm256_loadu_si256(ids.as_ptr().add(i).cast()),
            )
        };
        // (Keys are never NaN: a NaN key fails every depth test.)
        let shown = _mm256_cmp_ps::<_CMP_GT_OQ>(k, zero);
        lo = _mm256_min_ps(lo, _mm256_blendv_ps(inf, k, shown));
        hi = _mm256_max_ps(hi, k);
        top = _mm256_max_epu32(top, id);
    }
    let (mut lo8, mut hi8, mut top8) = ([0f32; 8], [0f32; 8], [0u32; 8]);
    // SAFETY: eight lanes each.
    unsafe {
        _mm256_storeu_ps(lo8.as_mut_ptr(), lo);
        _mm256_storeu_ps(hi8.as_mut_ptr(), hi);
        _mm256_storeu_si256(top8.as_mut_ptr().cast(), top);
    }
    let (rlo, rhi, rtop) = key_range_scalar(&ids[n..], &keys[n..]);
    (
        lo8.into_iter().fold(rlo, f32::min),
        hi8.into_iter().fold(rhi, f32::max),
        top8.into_iter().fold(rtop, u32::max),
    )
}

/// [`key_range`] one sample at a time.
fn key_range_scalar(ids: &[u32], keys: &[f32]) -> (f32, f32, u32) {
    let (mut lo, mut hi, mut top) = (f32::INFINITY, 0.0f32, 0u32);
    for (&id, &key) in ids.iter().zip(keys) {
        if key > 0.0 {
            lo = lo.min(key);
        }
        hi = hi.max(key);
        top = top.max(id);
    }
    (lo, hi, top)
}

/// Whether every point of the sphere (`centre`, `radius`) has `cos γ = (p − apex)·axis / |p −
/// apex|` below `cos_cutoff` by [`COS_MARGIN`] (`axis` as the light has it: unit by contract,
/// its length honoured all the same).
fn outside_cone(apex: DVec3, axis: DVec3, cos_cutoff: f64, centre: DVec3, radius: f64) -> bool {
    let v = centre - apex;
    let dist = v.length();
    let len = axis.length();
    let clear_of_apex = dist > radius && len > 0.0;
    if !clear_of_apex {
        // The sphere holds the apex (or the cone has no axis): some point may be inside.
        return false;
    }
    // The angle from the axis to the centre, less the sphere's angular radius seen from the
    // apex: the smallest angle of any of its points.
    let phi = (v.dot(axis) / (dist * len)).clamp(-1.0, 1.0).acos();
    let beta = (radius / dist).asin();
    let nearest = (phi - beta).max(0.0);
    len * nearest.cos() < cos_cutoff - COS_MARGIN
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_rng::Rng;

    /// Random spheres and cones: where the sphere is called outside, no point sampled in it
    /// (its centre, its surface towards the axis, random points) has `cos γ` at or above the
    /// cutoff; and the test does cull some (it is not trivially `false`).
    #[test]
    fn outside_means_every_point_outside() {
        let mut rng = Rng(0x1234_5678_9abc_def1);
        let unit = |rng: &mut Rng| (rng.next() % 1_000_000) as f64 / 1_000_000.0;
        let mut culled = 0;
        for _ in 0..20_000 {
            let apex = DVec3::new(unit(&mut rng), unit(&mut rng), unit(&mut rng)) * 20.0 - 10.0;
            let axis =
                (DVec3::new(unit(&mut rng), unit(&mut rng), unit(&mut rng)) - 0.5).normalize();
            let cos_cutoff = (unit(&mut rng) * 1.5).cos();
            let centre = DVec3::new(unit(&mut rng), unit(&mut rng), unit(&mut rng)) * 20.0 - 10.0;
            let radius = unit(&mut rng) * 3.0;
            if !outside_cone(apex, axis, cos_cutoff, centre, radius) {
                continue;
            }
            culled += 1;
            let cos_gamma = |p: DVec3| (p - apex).normalize().dot(axis);
            // The point of the sphere nearest the axis direction, and random points in it.
            let v = centre - apex;
            let towards = (axis - v.normalize() * v.normalize().dot(axis)).normalize_or_zero();
            let mut probes = vec![centre, centre + towards * radius];
            for _ in 0..16 {
                let d = DVec3::new(unit(&mut rng), unit(&mut rng), unit(&mut rng)) - 0.5;
                probes.push(centre + d.normalize_or_zero() * radius * unit(&mut rng));
            }
            for p in probes {
                assert!(
                    cos_gamma(p) < cos_cutoff,
                    "cos γ {} ≥ cutoff {cos_cutoff} at {p} (sphere {centre}, {radius})",
                    cos_gamma(p)
                );
            }
        }
        assert!(culled > 2_000, "only {culled} culled");
    }

    /// A sphere around the apex is never outside; a sphere straight down the axis is inside.
    #[test]
    fn apex_and_axis_are_inside() {
        let (apex, axis) = (DVec3::ZERO, DVec3::new(0.0, -1.0, 0.0));
        let cos = 0.9;
        assert!(!outside_cone(
            apex,
            axis,
            cos,
            DVec3::new(0.5, 0.0, 0.0),
            1.0
        ));
        assert!(!outside_cone(
            apex,
            axis,
            cos,
            DVec3::new(0.0, -5.0, 0.0),
            0.1
        ));
        // Beside the cone, well clear of it.
        assert!(outside_cone(
            apex,
            axis,
            cos,
            DVec3::new(5.0, -1.0, 0.0),
            0.5
        ));
        // Behind the apex.
        assert!(outside_cone(
            apex,
            axis,
            cos,
            DVec3::new(0.0, 5.0, 0.0),
            1.0
        ));
    }
}
