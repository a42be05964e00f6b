//! The shadow rays of a block, built eight pixels at a time and cast one packet per light.
//!
//! For each light and group of pixels this computes, in lanes, what `Light::sample` gives
//! (`l = (pos − p)/|pos − p|`, the distance) with the same operations in the same order, so the
//! rays are bit for bit those [`crate::whitted::shadow_ray`] builds; and it asks for a ray
//! where `shade` will ask for one: a front face with `n·l > 0` and a light that may reach the
//! point (`att·spot > 0` is tested only as far as the cone and the range go, a superset; a
//! request this misses is answered later by a single ray).

use crate::accel::Accel;
use crate::lanes::{Lanes8, F8, V3};
use crate::packet::{Mask, RayPacket, GROUPS, LANES};
use crate::ray::offset_epsilon;
use crate::surface::SurfaceHit;
use phong_model::{Light, SurfacePoint};

/// Lights whose shadow rays go in packets (one bit each per pixel); others cast their own.
pub(crate) const PACKET_LIGHTS: usize = 64;

/// The hit points of a block in lanes: what the shadow rays start from.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct HitLanes {
    p: [[F8; 3]; GROUPS],
    /// The shading normal facing the viewer (as `SurfacePoint::facing_normal` gives it).
    n: [[F8; 3]; GROUPS],
    /// The geometric normal.
    ng: [[F8; 3]; GROUPS],
    eps: [F8; GROUPS],
    /// Rays that hit a front face (bit per packet ray): only those get shadow rays.
    pub lit: Mask,
}

impl HitLanes {
    /// Records packet ray `i`'s hit `s`, seen as `point`.
    pub fn set(&mut self, i: usize, s: &SurfaceHit, point: &SurfacePoint) {
        let (g, l) = (i / LANES, i % LANES);
        let (n, front) = point.facing_normal();
        let (p, ng) = (s.position.to_array(), s.geometric_normal.to_array());
        let n = n.to_array();
        for a in 0..3 {
            self.p[g][a].0[l] = p[a];
            self.n[g][a].0[l] = n[a];
            self.ng[g][a].0[l] = ng[a];
        }
        self.eps[g].0[l] = offset_epsilon(s.position);
        if front {
            self.lit |= 1 << i;
        }
    }
}

/// A light reduced to what the shadow rays need.
enum Target {
    /// A point or spot light: position, the cone (`cos cutoff`, axis) and the range.
    At {
        pos: [f32; 3],
        cone: Option<(f32, [f32; 3])>,
        range: Option<f32>,
    },
    /// A directional light: `l`.
    Along([f32; 3]),
}

fn target(light: &Light) -> Option<Target> {
    match light {
        Light::Ambient(_) => None,
        Light::Directional(d) => Some(Target::Along((-d.direction).to_array())),
        Light::Point(p) => Some(Target::At {
            pos: p.position.to_array(),
            cone: None,
            range: p.attenuation.range,
        }),
        Light::Spot(s) => Some(Target::At {
            pos: s.position.to_array(),
            cone: Some((s.cone.cos_cutoff, s.direction.to_array())),
            range: s.attenuation.range,
        }),
    }
}

/// Per light (bit `i` for packet ray `i`): the rays whose visibility was computed, and those
/// of them that see the light.
pub(crate) struct Visibility {
    /// Shadow rays cast.
    pub asked: [Mask; PACKET_LIGHTS],
    /// Of those, the unoccluded ones.
    pub visible: [Mask; PACKET_LIGHTS],
    /// How many rays were cast.
    pub rays: u64,
}

/// Casts the shadow rays of the hits in `hits` towards the first [`PACKET_LIGHTS`] lights,
/// one packet per light.
#[inline(always)]
pub(crate) fn block_visibility<V: Lanes8>(
    accel: &Accel,
    lights: &[Light],
    hits: &HitLanes,
    packet: &mut RayPacket,
) -> Visibility {
    let mut vis = Visibility {
        asked: [0; PACKET_LIGHTS],
        visible: [0; PACKET_LIGHTS],
        rays: 0,
    };
    for (j, light) in lights.iter().enumerate().take(PACKET_LIGHTS) {
        let Some(target) = target(light) else {
            continue;
        };
        let asked = light_packet::<V>(&target, hits, packet);
        if asked == 0 {
            continue;
        }
        vis.asked[j] = asked;
        vis.rays += u64::from(asked.count_ones());
        vis.visible[j] = asked & !crate::packet_walk::any::<V>(accel, packet);
    }
    vis
}

/// Fills `packet` with the shadow rays towards `target` of the hits that need one; returns
/// which (bit per packet ray).
#[inline(always)]
fn light_packet<V: Lanes8>(target: &Target, hits: &HitLanes, packet: &mut RayPacket) -> Mask {
    let zero = V::splat(0.0);
    packet.active = 0;
    for g in 0..GROUPS {
        let gb = crate::packet::group_bits(hits.lit, g);
        if gb == 0 {
            continue;
        }
        let load = |r: &[F8; 3]| V3 {
            x: V::load(&r[0]),
            y: V::load(&r[1]),
            z: V::load(&r[2]),
        };
        let (p, n, ng) = (load(&hits.p[g]), load(&hits.n[g]), load(&hits.ng[g]));
        let mut ok = V::mask_from_bits(gb);
        let (l, dist) = match target {
            Target::Along(l) => (V3::splat(*l), V::splat(f32::INFINITY)),
            Target::At { pos, cone, range } => {
                // As `Light::sample`: to = pos − p, d = |to|, l = to / d.
                let to = V3::<V>::splat(*pos).sub(&p);
                let d = to.dot(&to).sqrt();
                let l = V3 {
                    x: to.x / d,
                    y: to.y / d,
                    z: to.z / d,
                };
                if let Some((cos_cutoff, axis)) = cone {
                    let back = V3 {
                        x: -l.x,
                        y: -l.y,
                        z: -l.z,
                    };
                    ok = ok & back.dot(&V3::splat(*axis)).ge(V::splat(*cos_cutoff));
                }
                if let Some(r) = range {
                    ok = ok & d.lt(V::splat(*r));
                }
                (l, d)
            }
        };
        // `shade` asks only where n·l > 0 (n the facing shading normal).
        let bits = V::bits(ok & n.dot(&l).gt(zero));
        if bits == 0 {
            continue;
        }
        // The origin moves eps along the geometric normal, to the light's side.
        let eps = V::load(&hits.eps[g]);
        let flip = ng.dot(&l).lt(zero);
        let side = |c: V| V::select(flip, -c, c) * eps;
        let o = V3 {
            x: p.x + side(ng.x),
            y: p.y + side(ng.y),
            z: p.z + side(ng.z),
        };
        packet.set_group(g, &o, &l, zero, dist - eps, bits);
    }
    packet.active
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lanes::Soft8;
    use crate::packet::PACKET_SIZE;
    use crate::whitted::shadow_ray;
    use glam::Vec3;
    use phong_model::{Attenuation, DirectionalLight, PointLight, SpotCone, SpotLight};

    /// The gate of `phong_model::shade_terms`: the lights `shade` asks visibility for.
    fn shade_asks(light: &Light, point: &SurfacePoint) -> Option<phong_model::LightSample> {
        let sample = light.sample(point.position)?;
        let (n, front) = point.facing_normal();
        (sample.factor > 0.0 && front && n.dot(sample.l) > 0.0).then_some(sample)
    }

    /// Hits on a bumpy surface under a point light with a range, a spot and a directional
    /// light: every ray `shade` will ask for is in the packet, and it is bit for bit the ray
    /// `shadow_ray` builds from `Light::sample`.
    #[test]
    fn packet_rays_are_the_single_rays() {
        let lights = [
            Light::Point(PointLight {
                attenuation: Attenuation {
                    coefficients: [1.0, 0.0, 0.1],
                    range: Some(6.0),
                },
                ..PointLight::new(Vec3::new(1.0, 3.0, -2.0))
            }),
            Light::Spot(SpotLight {
                position: Vec3::new(-2.0, 4.0, 0.0),
                direction: Vec3::new(0.3, -1.0, 0.1).normalize(),
                diffuse: Vec3::ONE,
                specular: Vec3::ONE,
                ambient: Vec3::ZERO,
                attenuation: Attenuation::default(),
                cone: SpotCone::new(0.5),
            }),
            Light::Directional(DirectionalLight::new(Vec3::new(0.4, -1.0, 0.3))),
        ];
        let mut hits = HitLanes::default();
        let mut surfaces = Vec::new();
        for i in 0..PACKET_SIZE {
            let (x, z) = ((i % 8) as f32 * 0.7 - 2.5, (i / 8) as f32 * 0.6 - 2.0);
            let n = Vec3::new((x * 1.3).sin(), 1.0, (z * 0.7).cos() - 0.5).normalize();
            let s = SurfaceHit {
                position: Vec3::new(x, 0.2 * (x + z).sin(), z),
                shading_normal: n,
                geometric_normal: (n + Vec3::new(0.1, 0.0, -0.1)).normalize(),
                material: 0,
                uv: None,
                two_sided: i % 5 != 0,
            };
            let view = (Vec3::new(0.0, 3.0, 5.0) - s.position).normalize();
            let point = SurfacePoint {
                position: s.position,
                normal: if i % 3 == 0 { -n } else { n },
                view,
                two_sided: s.two_sided,
            };
            hits.set(i, &s, &point);
            surfaces.push((s, point));
        }
        let mut packet = RayPacket::default();
        let mut asked_total = 0;
        for light in &lights {
            let asked = light_packet::<Soft8>(&target(light).expect("a light"), &hits, &mut packet);
            for (i, (s, point)) in surfaces.iter().enumerate() {
                if let Some(sample) = shade_asks(light, point) {
                    assert_eq!(asked >> i & 1, 1, "ray {i} is missing");
                    assert_eq!(packet.ray(i), shadow_ray(s, &sample), "ray {i}");
                }
            }
            asked_total += asked.count_ones();
        }
        // Some but not all rays are asked for (back faces, the cone, the range).
        assert!(
            asked_total > 20 && asked_total < 3 * PACKET_SIZE as u32,
            "{asked_total}"
        );
    }
}
