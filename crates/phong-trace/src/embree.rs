//! Embree's benchmark workload (`bench/embree/README.md`, "The ray set"), cast by this tracer:
//! one primary ray per pixel centre; for every hit one shadow ray per non-ambient light, with
//! no `n·l` or cone test, from `P + 1e-4·n` (`n` the unit geometric normal facing the eye),
//! ending `1e-4` short of a point or spot light and unbounded for a directional one. The two
//! checksums (hit fraction, unoccluded lights per hit pixel) show that the same work was done.

use crate::block::{pixel_of, Block, BLOCK_H, BLOCK_W};
use crate::packet::{RayPacket, PACKET_SIZE};
use crate::ray::Ray;
use crate::tracer::Tracer;
use glam::Vec3;
use phong_model::Light;
use rayon::prelude::*;
use std::time::Instant;

/// The fixed offset of Embree's shadow rays (origin along the normal, and short of the light).
const EMBREE_OFFSET: f32 = 1e-4;

/// What [`Tracer::cast_embree_workload`] measured.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RayCastReport {
    /// Primary rays cast (one per pixel).
    pub primary_rays: u64,
    /// Shadow rays cast (hit pixels × non-ambient lights).
    pub shadow_rays: u64,
    /// The fraction of pixels whose primary ray hit something.
    pub hit_fraction: f64,
    /// The mean number of unoccluded lights per hit pixel.
    pub unoccluded_per_hit: f64,
    /// Wall-clock milliseconds of the primary pass.
    pub primary_ms: f64,
    /// Wall-clock milliseconds of the shadow pass.
    pub shadow_ms: f64,
}

impl RayCastReport {
    /// Primary and shadow rays per second over both passes, in millions.
    pub fn mrays_per_second(&self) -> f64 {
        (self.primary_rays + self.shadow_rays) as f64 / ((self.primary_ms + self.shadow_ms) * 1e3)
    }
}

/// A non-ambient light as the workload sees it: a position, or a direction of travel.
#[derive(Clone, Copy, Debug)]
enum Target {
    At(Vec3),
    Along(Vec3),
}

/// The primary hit of one pixel: its distance (∞ for a miss) and the normal facing the eye.
#[derive(Clone, Copy, Debug)]
struct PixelHit {
    t: f32,
    n: Vec3,
}

impl Tracer {
    /// Casts Embree's workload on this scene (its camera and resolution) and times the two
    /// passes, each spread over the rayon pool in 8 × 8 packets.
    pub fn cast_embree_workload(&self) -> RayCastReport {
        let scene = self.scene();
        let (w, h) = (scene.settings.width, scene.settings.height);
        let cam = scene.camera.rays(w, h);
        let accel = self.accel();
        let targets: Vec<Target> = scene
            .lights
            .iter()
            .filter_map(|l| match l {
                Light::Ambient(_) => None,
                Light::Directional(d) => Some(Target::Along(d.direction)),
                other => other.position().map(Target::At),
            })
            .collect();
        let blocks_x = w.div_ceil(BLOCK_W);
        let band = w as usize * BLOCK_H as usize;
        let miss = PixelHit {
            t: f32::INFINITY,
            n: Vec3::ZERO,
        };
        let mut hits = vec![miss; w as usize * h as usize];
        let ray_of =
            |x: u32, y: u32| Ray::new(cam.eye, cam.direction(x as f32 + 0.5, y as f32 + 0.5));
        let each_block = |by: usize, f: &mut dyn FnMut(&Block)| {
            for bx in 0..blocks_x {
                f(&Block::containing(bx * BLOCK_W, by as u32 * BLOCK_H, w, h));
            }
        };

        let start = Instant::now();
        let hit_pixels: u64 = hits
            .par_chunks_mut(band)
            .enumerate()
            .map(|(by, rows)| {
                let mut count = 0;
                each_block(by, &mut |b| {
                    let mut packet = RayPacket::default();
                    for i in (0..PACKET_SIZE).filter(|&i| b.has(i)) {
                        let (lx, ly) = pixel_of(i);
                        packet.set(i, &ray_of(b.x0 + lx, b.y0 + ly));
                    }
                    accel.intersect_packet(&mut packet);
                    for i in (0..PACKET_SIZE).filter(|&i| b.has(i)) {
                        let Some(hit) = packet.hit(i) else { continue };
                        let (lx, ly) = pixel_of(i);
                        let ray = ray_of(b.x0 + lx, b.y0 + ly);
                        let ng = accel.surface(&ray, &hit).geometric_normal;
                        let n = if ng.dot(ray.dir) > 0.0 { -ng } else { ng };
                        rows[ly as usize * w as usize + (b.x0 + lx) as usize] =
                            PixelHit { t: hit.t, n };
                        count += 1;
                    }
                });
                count
            })
            .sum();
        let primary_ms = start.elapsed().as_secs_f64() * 1e3;

        let start = Instant::now();
        let unoccluded: u64 = hits
            .par_chunks(band)
            .enumerate()
            .map(|(by, rows)| {
                let mut count = 0u64;
                each_block(by, &mut |b| {
                    for target in &targets {
                        let mut packet = RayPacket::default();
                        let mut rays = 0;
                        for i in (0..PACKET_SIZE).filter(|&i| b.has(i)) {
                            let (lx, ly) = pixel_of(i);
                            let hit = rows[ly as usize * w as usize + (b.x0 + lx) as usize];
                            if hit.t.is_finite() {
                                let p = ray_of(b.x0 + lx, b.y0 + ly).at(hit.t);
                                packet.set(i, &shadow(p, hit.n, *target));
                                rays += 1;
                            }
                        }
                        if rays > 0 {
                            let blocked = accel.occluded_packet(&packet);
                            count += u64::from((packet.active & !blocked).count_ones());
                        }
                    }
                });
                count
            })
            .sum();
        let shadow_ms = start.elapsed().as_secs_f64() * 1e3;

        let pixels = u64::from(w) * u64::from(h);
        RayCastReport {
            primary_rays: pixels,
            shadow_rays: hit_pixels * targets.len() as u64,
            hit_fraction: hit_pixels as f64 / pixels as f64,
            unoccluded_per_hit: if hit_pixels > 0 {
                unoccluded as f64 / hit_pixels as f64
            } else {
                0.0
            },
            primary_ms,
            shadow_ms,
        }
    }
}

/// Embree's shadow ray from hit point `p` with eye-facing normal `n` towards `target`.
fn shadow(p: Vec3, n: Vec3, target: Target) -> Ray {
    let o = p + EMBREE_OFFSET * n;
    match target {
        Target::At(pos) => {
            let l = pos - o;
            let d = l.length();
            Ray::segment(o, l / d, d - EMBREE_OFFSET)
        }
        Target::Along(dir) => {
            let l = -dir;
            Ray::new(o, l / l.length())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 2 M primary and 8 M shadow rays in 100 + 400 ms are 10 M rays in 0.5 s: 20 Mrays/s.
    #[test]
    fn rays_per_second() {
        let r = RayCastReport {
            primary_rays: 2_000_000,
            shadow_rays: 8_000_000,
            primary_ms: 100.0,
            shadow_ms: 400.0,
            ..RayCastReport::default()
        };
        assert!((r.mrays_per_second() - 20.0).abs() < 1e-9);
    }

    /// A shadow ray towards a point light 5 units above starts 1e-4 along the normal and
    /// stops 1e-4 short of the light; towards a directional light it never stops.
    #[test]
    fn shadow_rays_follow_embree() {
        let r = shadow(Vec3::ZERO, Vec3::Y, Target::At(Vec3::new(0.0, 5.0, 0.0)));
        assert_eq!(r.origin, Vec3::new(0.0, 1e-4, 0.0));
        assert_eq!(r.dir, Vec3::Y);
        assert!((r.tmax - (5.0 - 2e-4)).abs() < 1e-6, "{}", r.tmax);
        let r = shadow(
            Vec3::ZERO,
            Vec3::Y,
            Target::Along(Vec3::new(0.0, -2.0, 0.0)),
        );
        assert_eq!((r.dir, r.tmax), (Vec3::Y, f32::INFINITY));
    }
}
