//! One 8 × 8 block of pixels, traced as packets: per sample, the 64 primary rays go through the
//! BVH together; then, per light, the shadow rays that shading will ask for go as one packet
//! ([`crate::shadow`]); then every pixel is shaded (`phong_model::shade`, reading the packet's
//! answers) and its secondary rays, if any, are traced one by one.
//!
//! Blocks are aligned to multiples of 8 in the image, and a pixel's colour depends only on its
//! block, so [`crate::Tracer::trace_pixel`] gets exactly the bytes of a full render by tracing
//! the block that holds the pixel.

use crate::lanes::{Lanes8, F8};
use crate::packet::{RayPacket, GROUPS, LANES, PACKET_SIZE};
use crate::ray::Ray;
use crate::sampling::Strata;
use crate::shadow::{HitLanes, PACKET_LIGHTS};
use crate::surface::SurfaceHit;
use crate::whitted::{Counters, Shader};
use phong_model::camera::CameraRays;
use phong_model::{Color, Vec3};

/// The width of a block, in pixels.
pub(crate) const BLOCK_W: u32 = 8;
/// The height of a block, in pixels.
pub(crate) const BLOCK_H: u32 = (PACKET_SIZE as u32) / BLOCK_W;

/// A group's pixels: 4 × 2.
const GROUP_W: u32 = 4;
/// Groups side by side in a block.
const GROUPS_ACROSS: u32 = BLOCK_W / GROUP_W;

/// Where pixel `(lx, ly)` of a block sits in the packet: groups of 4 × 2 pixels, so the eight
/// rays of a group are close together.
#[inline]
pub(crate) fn lane_of(lx: u32, ly: u32) -> usize {
    let group = (ly / 2) * GROUPS_ACROSS + lx / GROUP_W;
    let lane = (ly % 2) * GROUP_W + lx % GROUP_W;
    (group * LANES as u32 + lane) as usize
}

/// The block pixel of packet ray `i` (the inverse of [`lane_of`]).
#[inline]
pub(crate) fn pixel_of(i: usize) -> (u32, u32) {
    let (group, lane) = ((i / LANES) as u32, (i % LANES) as u32);
    (
        (group % GROUPS_ACROSS) * GROUP_W + lane % GROUP_W,
        (group / GROUPS_ACROSS) * 2 + lane / GROUP_W,
    )
}

/// A block: its top-left pixel and its size (smaller than 8 at the image's right and bottom).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Block {
    /// Left column.
    pub x0: u32,
    /// Top row.
    pub y0: u32,
    /// Columns in the block.
    pub w: u32,
    /// Rows in the block.
    pub h: u32,
}

impl Block {
    /// The block holding pixel `(x, y)` of a `width × height` image.
    pub fn containing(x: u32, y: u32, width: u32, height: u32) -> Block {
        let (x0, y0) = (x - x % BLOCK_W, y - y % BLOCK_H);
        Block {
            x0,
            y0,
            w: BLOCK_W.min(width - x0),
            h: BLOCK_H.min(height - y0),
        }
    }

    /// Whether packet ray `i` is a pixel of this block.
    #[inline]
    pub fn has(&self, i: usize) -> bool {
        let (lx, ly) = pixel_of(i);
        lx < self.w && ly < self.h
    }
}

/// Fills `packet` with the primary rays of `sample` for the pixels of `block`: the camera
/// formula of `CameraRays::direction` in lanes, operation for operation (including glam's
/// `normalize`, `v · (1 / |v|)`), so each ray is bit for bit the scalar one.
#[inline(always)]
pub(crate) fn primary_packet<V: Lanes8>(
    cam: &CameraRays,
    strata: &Strata,
    block: &Block,
    sample: u32,
    packet: &mut RayPacket,
) {
    packet.active = 0;
    let (one, two) = (V::splat(1.0), V::splat(2.0));
    let eye = crate::lanes::V3::splat(cam.eye.to_array());
    let (f, s, u) = (cam.forward, cam.right, cam.up);
    let (t, a) = (V::splat(cam.tan_half_fov), V::splat(cam.aspect));
    let (w, h) = (V::splat(cam.width), V::splat(cam.height));
    for g in 0..GROUPS {
        let (mut px, mut py) = (F8::default(), F8::default());
        let mut bits = 0u32;
        for l in 0..LANES {
            let i = g * LANES + l;
            if block.has(i) {
                let (lx, ly) = pixel_of(i);
                let (x, y) = (block.x0 + lx, block.y0 + ly);
                let (ox, oy) = strata.offset(x, y, sample);
                px.0[l] = x as f32 + ox;
                py.0[l] = y as f32 + oy;
                bits |= 1 << l;
            }
        }
        if bits == 0 {
            continue;
        }
        let sx = (two * V::load(&px) / w - one) * t * a;
        let sy = (one - two * V::load(&py) / h) * t;
        let comp = |fc: f32, sc: f32, uc: f32| V::splat(fc) + V::splat(sc) * sx + V::splat(uc) * sy;
        let d = crate::lanes::V3 {
            x: comp(f.x, s.x, u.x),
            y: comp(f.y, s.y, u.y),
            z: comp(f.z, s.z, u.z),
        };
        let r = one / d.dot(&d).sqrt();
        let d = crate::lanes::V3 {
            x: d.x * r,
            y: d.y * r,
            z: d.z * r,
        };
        let inf = V::splat(f32::INFINITY);
        packet.set_group(g, &eye, &d, V::splat(0.0), inf, bits);
    }
}

/// Traces every sample of every pixel of `block`; returns the averaged colours by packet ray
/// index ([`lane_of`]); entries outside the block are unspecified.
pub(crate) fn render_block(
    shader: &Shader<'_>,
    cam: &CameraRays,
    strata: &Strata,
    block: &Block,
    counters: &Counters,
) -> [Color; PACKET_SIZE] {
    let mut sum = [Vec3::ZERO; PACKET_SIZE];
    let mut packet = RayPacket::default();
    // The mask's emission flag owns the background seen by camera rays (see `whitted`).
    let background = shader.primary_background();
    for sample in 0..strata.samples {
        shader
            .accel
            .primary_packet(cam, strata, block, sample, &mut packet);
        let rays: [Ray; PACKET_SIZE] = std::array::from_fn(|i| packet.ray(i));
        shader.accel.intersect_packet(&mut packet);
        let mut surfaces: [Option<SurfaceHit>; PACKET_SIZE] = [None; PACKET_SIZE];
        let mut hits = HitLanes::default();
        for (i, s) in surfaces.iter_mut().enumerate() {
            if block.has(i) {
                *s = packet.hit(i).map(|h| shader.accel.surface(&rays[i], &h));
                if let Some(s) = s {
                    hits.set(i, s, &Shader::surface_point(&rays[i], s));
                }
            }
        }
        let vis = shader.shadows.then(|| {
            shader
                .accel
                .block_visibility(&shader.scene.lights, &hits, &mut packet)
        });
        if let Some(v) = &vis {
            counters.shadow.set(counters.shadow.get() + v.rays);
        }
        for i in 0..PACKET_SIZE {
            let Some(s) = &surfaces[i] else {
                if block.has(i) {
                    sum[i] += background;
                }
                continue;
            };
            let known = |j: usize, _: &phong_model::LightSample| {
                let v = vis.as_ref()?;
                (j < PACKET_LIGHTS && v.asked[j] >> i & 1 == 1).then(|| v.visible[j] >> i & 1 == 1)
            };
            sum[i] += shader.shade_hit(&rays[i], s, 1, counters, known);
        }
    }
    if strata.samples > 1 {
        let n = strata.samples as f32;
        sum.iter_mut().for_each(|c| *c /= n);
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every pixel of a block has its own lane, and `pixel_of` undoes `lane_of`.
    #[test]
    fn lanes_are_a_bijection() {
        let mut seen = [false; PACKET_SIZE];
        for ly in 0..BLOCK_H {
            for lx in 0..BLOCK_W {
                let i = lane_of(lx, ly);
                assert!(!seen[i]);
                seen[i] = true;
                assert_eq!(pixel_of(i), (lx, ly));
            }
        }
    }

    /// The block of pixel (21, 13) in a 22 × 14 image starts at (16, 8) and is 6 × 6.
    /// The lanes' primary rays are bit for bit `CameraRays::direction` (4 jittered samples,
    /// an oblique camera, a partial block).
    #[test]
    fn primary_lanes_match_the_camera() {
        let cam = phong_model::Camera {
            eye: Vec3::new(1.0, 2.0, 7.0),
            target: Vec3::new(-0.3, 0.1, 0.0),
            up: Vec3::Y,
            fov: 0.9,
        }
        .rays(37, 21);
        let strata = Strata::new(4);
        let block = Block::containing(33, 17, 37, 21);
        for sample in 0..4 {
            let mut pk = RayPacket::default();
            primary_packet::<crate::lanes::Soft8>(&cam, &strata, &block, sample, &mut pk);
            for i in (0..PACKET_SIZE).filter(|&i| block.has(i)) {
                let (lx, ly) = pixel_of(i);
                let (x, y) = (block.x0 + lx, block.y0 + ly);
                let (ox, oy) = strata.offset(x, y, sample);
                let d = cam.direction(x as f32 + ox, y as f32 + oy);
                assert_eq!(pk.ray(i), Ray::new(cam.eye, d), "pixel ({x}, {y})");
            }
            assert_eq!(pk.active.count_ones(), block.w * block.h);
        }
    }

    #[test]
    fn edge_blocks_are_clipped() {
        let b = Block::containing(21, 13, 22, 14);
        assert_eq!((b.x0, b.y0, b.w, b.h), (16, 8, 6, 6));
    }
}
