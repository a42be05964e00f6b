//! One 8 × 8 block of pixels, traced as packets: per sample, the 64 primary rays go through the
//! BVH together; then, per light, the shadow rays that shading will ask for go as one packet;
//! then every pixel is shaded (`phong_model::shade`, reading the packet's answers) and its
//! secondary rays, if any, are traced one by one.
//!
//! Blocks are aligned to multiples of 8 in the image, and a pixel's colour depends only on its
//! block, so [`crate::Tracer::trace_pixel`] gets exactly the bytes of a full render by tracing
//! the block that holds the pixel.

use crate::packet::{RayPacket, LANES, PACKET_SIZE};
use crate::ray::Ray;
use crate::sampling::Strata;
use crate::surface::SurfaceHit;
use crate::whitted::{shadow_ray, shadow_request, Counters, Shader};
use phong_model::camera::CameraRays;
use phong_model::{Color, Vec3};

/// The side of a block, in pixels.
pub(crate) const BLOCK: u32 = 8;

/// Lights whose shadow rays go in packets (one bit each per pixel); others cast their own.
const PACKET_LIGHTS: usize = 64;

/// Where pixel `(lx, ly)` of a block sits in the packet: groups of 4 × 2 pixels, so the eight
/// rays of a group are close together.
#[inline]
pub(crate) fn lane_of(lx: u32, ly: u32) -> usize {
    let group = (ly / 2) * 2 + lx / 4;
    let lane = (ly % 2) * 4 + lx % 4;
    (group * LANES as u32 + lane) as usize
}

/// The block pixel of packet ray `i` (the inverse of [`lane_of`]).
#[inline]
pub(crate) fn pixel_of(i: usize) -> (u32, u32) {
    let (group, lane) = ((i / LANES) as u32, (i % LANES) as u32);
    ((group % 2) * 4 + lane % 4, (group / 2) * 2 + lane / 4)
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
        let (x0, y0) = (x - x % BLOCK, y - y % BLOCK);
        Block {
            x0,
            y0,
            w: BLOCK.min(width - x0),
            h: BLOCK.min(height - y0),
        }
    }

    /// Whether packet ray `i` is a pixel of this block.
    #[inline]
    pub fn has(&self, i: usize) -> bool {
        let (lx, ly) = pixel_of(i);
        lx < self.w && ly < self.h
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
    for sample in 0..strata.samples {
        let mut rays = [Ray::new(cam.eye, Vec3::Z); PACKET_SIZE];
        let mut packet = RayPacket::default();
        for (i, ray) in rays.iter_mut().enumerate() {
            if block.has(i) {
                let (lx, ly) = pixel_of(i);
                let (x, y) = (block.x0 + lx, block.y0 + ly);
                let (ox, oy) = strata.offset(x, y, sample);
                ray.dir = cam.direction(x as f32 + ox, y as f32 + oy);
                packet.set(i, ray);
            }
        }
        shader.accel.intersect_packet(&mut packet);
        let mut surfaces: [Option<SurfaceHit>; PACKET_SIZE] = [None; PACKET_SIZE];
        for (i, s) in surfaces.iter_mut().enumerate() {
            if block.has(i) {
                *s = packet.hit(i).map(|h| shader.accel.surface(&rays[i], &h));
            }
        }
        let (asked, visible) = if shader.shadows {
            shadow_packets(shader, &rays, &surfaces, counters)
        } else {
            ([0; PACKET_SIZE], [0; PACKET_SIZE])
        };
        for i in 0..PACKET_SIZE {
            let Some(s) = &surfaces[i] else {
                if block.has(i) {
                    sum[i] += shader.scene.settings.background;
                }
                continue;
            };
            let (a, v) = (asked[i], visible[i]);
            let mut known = |j: usize, _: &phong_model::LightSample| {
                (j < PACKET_LIGHTS && a >> j & 1 == 1).then_some(v >> j & 1 == 1)
            };
            sum[i] += shader.shade_hit(&rays[i], s, 1, counters, &mut known);
        }
    }
    if strata.samples > 1 {
        let n = strata.samples as f32;
        sum.iter_mut().for_each(|c| *c /= n);
    }
    sum
}

/// Casts, one packet per light, the shadow rays shading will ask for; returns per pixel the
/// lights asked (bit `j`) and those found visible.
fn shadow_packets(
    shader: &Shader<'_>,
    rays: &[Ray; PACKET_SIZE],
    surfaces: &[Option<SurfaceHit>; PACKET_SIZE],
    counters: &Counters,
) -> ([u64; PACKET_SIZE], [u64; PACKET_SIZE]) {
    let mut asked = [0u64; PACKET_SIZE];
    let mut visible = [0u64; PACKET_SIZE];
    let points: [Option<phong_model::SurfacePoint>; PACKET_SIZE] =
        std::array::from_fn(|i| surfaces[i].map(|s| Shader::surface_point(&rays[i], &s)));
    for (j, light) in shader.scene.lights.iter().enumerate().take(PACKET_LIGHTS) {
        let mut packet = RayPacket::default();
        let mut pixel = [0u8; PACKET_SIZE];
        let mut n = 0;
        for i in 0..PACKET_SIZE {
            let (Some(s), Some(p)) = (&surfaces[i], &points[i]) else {
                continue;
            };
            if let Some(sample) = shadow_request(light, p) {
                packet.set(n, &shadow_ray(s, &sample));
                pixel[n] = i as u8;
                asked[i] |= 1 << j;
                n += 1;
            }
        }
        if n == 0 {
            continue;
        }
        counters.shadow.set(counters.shadow.get() + n as u64);
        let blocked = shader.accel.occluded_packet(&packet);
        for (k, &i) in pixel[..n].iter().enumerate() {
            if blocked >> k & 1 == 0 {
                visible[i as usize] |= 1 << j;
            }
        }
    }
    (asked, visible)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every pixel of a block has its own lane, and `pixel_of` undoes `lane_of`.
    #[test]
    fn lanes_are_a_bijection() {
        let mut seen = [false; PACKET_SIZE];
        for ly in 0..BLOCK {
            for lx in 0..BLOCK {
                let i = lane_of(lx, ly);
                assert!(!seen[i]);
                seen[i] = true;
                assert_eq!(pixel_of(i), (lx, ly));
            }
        }
    }

    /// The block of pixel (21, 13) in a 22 × 14 image starts at (16, 8) and is 6 × 6.
    #[test]
    fn edge_blocks_are_clipped() {
        let b = Block::containing(21, 13, 22, 14);
        assert_eq!((b.x0, b.y0, b.w, b.h), (16, 8, 6, 6));
    }
}
