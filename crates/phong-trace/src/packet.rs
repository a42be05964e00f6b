//! Ray packets: up to 64 rays in eight groups of eight lanes (structure of arrays), as the
//! packet traversal ([`crate::packet_walk`]) reads them, with their closest-hit results; and
//! the helpers that walk the groups of a 64-bit ray mask.

use crate::lanes::{Lanes8, F8, U8, V3};
use crate::ray::{safe_recip, Hit, Ray, NO_HIT};

/// Lanes per group.
pub(crate) const LANES: usize = 8;
/// Groups per packet.
pub(crate) const GROUPS: usize = 8;
/// Rays per packet.
pub(crate) const PACKET_SIZE: usize = LANES * GROUPS;

/// The bits of one group in a [`Mask`].
const LANE_BITS: Mask = (1 << LANES) - 1;

/// One bit per ray of a packet.
pub(crate) type Mask = u64;

const _: () = assert!(
    Mask::BITS as usize == PACKET_SIZE,
    "one mask bit per packet ray"
);

/// Eight rays in structure-of-arrays form, with their closest-hit results.
#[derive(Clone, Copy, Debug, Default)]
#[repr(C, align(32))]
pub(crate) struct RayGroup {
    /// Origins.
    pub o: [F8; 3],
    /// Directions.
    pub d: [F8; 3],
    /// Safe reciprocal directions (see `ray::safe_recip`).
    pub inv: [F8; 3],
    /// Interval start.
    pub tmin: F8,
    /// Interval end.
    pub tmax: F8,
    /// Closest hit so far (starts at `tmax`).
    pub t: F8,
    /// Its first barycentric.
    pub u: F8,
    /// Its second barycentric.
    pub v: F8,
    /// Its primitive ([`NO_HIT`] for none).
    pub id: U8,
}

/// Up to [`PACKET_SIZE`] rays; ray `i` is lane `i % 8` of group `i / 8`.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct RayPacket {
    /// The groups.
    pub groups: [RayGroup; GROUPS],
    /// Bit `i` set where ray `i` is present.
    pub active: Mask,
}

impl RayPacket {
    /// Sets ray `i`.
    #[inline]
    pub fn set(&mut self, i: usize, ray: &Ray) {
        let (g, l) = (i / LANES, i % LANES);
        let grp = &mut self.groups[g];
        let (o, d) = (ray.origin.to_array(), ray.dir.to_array());
        for a in 0..3 {
            grp.o[a].0[l] = o[a];
            grp.d[a].0[l] = d[a];
            grp.inv[a].0[l] = safe_recip(d[a]);
        }
        grp.tmin.0[l] = ray.tmin;
        grp.tmax.0[l] = ray.tmax;
        self.active |= 1 << i;
    }

    /// Sets the rays of group `g` in lanes `bits` (others keep whatever they held and stay
    /// inactive): origins, directions and intervals, with the reciprocal directions computed
    /// as [`safe_recip`] does.
    #[inline(always)]
    pub fn set_group<V: Lanes8>(
        &mut self,
        g: usize,
        o: &V3<V>,
        d: &V3<V>,
        tmin: V,
        tmax: V,
        bits: u32,
    ) {
        let grp = &mut self.groups[g];
        let one = V::splat(1.0);
        let small = V::splat(crate::ray::MIN_DIR_COMPONENT);
        for (a, (oa, da)) in [(o.x, d.x), (o.y, d.y), (o.z, d.z)].into_iter().enumerate() {
            oa.store(&mut grp.o[a]);
            da.store(&mut grp.d[a]);
            let tiny = da.copysign(one).lt(small);
            (one / V::select(tiny, small.copysign(da), da)).store(&mut grp.inv[a]);
        }
        tmin.store(&mut grp.tmin);
        tmax.store(&mut grp.tmax);
        self.active |= Mask::from(bits) << (LANES * g);
    }

    /// Ray `i` as it was set.
    #[inline]
    pub(crate) fn ray(&self, i: usize) -> Ray {
        let (g, l) = (&self.groups[i / LANES], i % LANES);
        Ray {
            origin: glam::Vec3::new(g.o[0].0[l], g.o[1].0[l], g.o[2].0[l]),
            dir: glam::Vec3::new(g.d[0].0[l], g.d[1].0[l], g.d[2].0[l]),
            tmin: g.tmin.0[l],
            tmax: g.tmax.0[l],
        }
    }

    /// The best hit of ray `i` so far (`prim == NO_HIT` for none).
    #[inline]
    pub(crate) fn best(&self, i: usize) -> Hit {
        let (g, l) = (&self.groups[i / LANES], i % LANES);
        Hit {
            t: g.t.0[l],
            prim: g.id.0[l],
            u: g.u.0[l],
            v: g.v.0[l],
        }
    }

    /// Replaces the best hit of ray `i`.
    #[inline]
    pub(crate) fn set_best(&mut self, i: usize, h: &Hit) {
        let (g, l) = (&mut self.groups[i / LANES], i % LANES);
        g.t.0[l] = h.t;
        g.id.0[l] = h.prim;
        g.u.0[l] = h.u;
        g.v.0[l] = h.v;
    }

    /// The closest hit of ray `i` after the closest-hit traversal.
    #[inline]
    pub fn hit(&self, i: usize) -> Option<Hit> {
        let (g, l) = (&self.groups[i / LANES], i % LANES);
        (g.id.0[l] != NO_HIT).then(|| Hit {
            t: g.t.0[l],
            prim: g.id.0[l],
            u: g.u.0[l],
            v: g.v.0[l],
        })
    }
}

/// The rays of group `g` that are in `mask`, as 8 bits.
#[inline(always)]
pub(crate) fn group_bits(mask: Mask, g: usize) -> u32 {
    ((mask >> (LANES * g)) & LANE_BITS) as u32
}

/// Bit `g` set where group `g` has a ray in `mask`: each byte's bits folded into its lowest
/// bit, then the eight lowest bits gathered by one multiplication.
#[inline(always)]
pub(crate) fn group_mask(mask: Mask) -> u32 {
    /// The lowest bit of every byte.
    const BYTE_LOW_BITS: u64 = 0x0101_0101_0101_0101;
    /// Moves the lowest bit of byte `k` to bit `56 + k`.
    const GATHER: u64 = 0x0102_0408_1020_4080;
    let word = |w: u64| {
        let mut x = w | (w >> 4);
        x |= x >> 2;
        x |= x >> 1;
        ((x & BYTE_LOW_BITS).wrapping_mul(GATHER) >> 56) as u32
    };
    // The cast is a no-op while `Mask` is `u64`, and takes each half of a wider mask.
    #[allow(clippy::unnecessary_cast)]
    (0..Mask::BITS / 64).fold(0, |acc, k| acc | word((mask >> (64 * k)) as u64) << (8 * k))
}

/// The groups with rays in `mask`, with their 8 bits, in order.
#[inline(always)]
pub(crate) fn groups(mask: Mask) -> impl Iterator<Item = (usize, u32)> {
    let mut gm = group_mask(mask);
    std::iter::from_fn(move || {
        (gm != 0).then(|| {
            let g = gm.trailing_zeros() as usize;
            gm &= gm - 1;
            (g, group_bits(mask, g))
        })
    })
}

/// The set bits of an 8-bit lane mask, lowest first.
#[inline(always)]
pub(crate) fn bits_of(mut b: u32) -> impl Iterator<Item = usize> {
    std::iter::from_fn(move || {
        (b != 0).then(|| {
            let i = b.trailing_zeros() as usize;
            b &= b - 1;
            i
        })
    })
}

/// One group loaded into lanes.
pub(crate) struct Lanes<V> {
    /// Origins.
    pub o: V3<V>,
    /// Directions.
    pub d: V3<V>,
    /// Interval start.
    pub tmin: V,
    /// Interval end.
    pub tmax: V,
}

/// Three rows of lanes as a vector.
#[inline(always)]
pub(crate) fn load3<V: Lanes8>(a: &[F8; 3]) -> V3<V> {
    V3 {
        x: V::load(&a[0]),
        y: V::load(&a[1]),
        z: V::load(&a[2]),
    }
}

/// The rays of a group in lanes.
#[inline(always)]
pub(crate) fn lanes<V: Lanes8>(g: &RayGroup) -> Lanes<V> {
    Lanes {
        o: load3(&g.o),
        d: load3(&g.d),
        tmin: V::load(&g.tmin),
        tmax: V::load(&g.tmax),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accel::{Accel, SimdLevel};
    use phong_model::{Material, Mesh, Object, Plane, Scene, Sphere, Vec3};
    use std::sync::Arc;

    /// A small deterministic generator (the test needs reproducible, not good, randomness).
    struct Lcg(u64);
    impl Lcg {
        fn f(&mut self) -> f32 {
            self.0 = self
                .0
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1);
            (self.0 >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0
        }
        fn v(&mut self, s: f32) -> Vec3 {
            Vec3::new(self.f(), self.f(), self.f()) * s
        }
    }

    fn scene(rng: &mut Lcg) -> Scene {
        let mut positions = Vec::new();
        for _ in 0..400 {
            let a = rng.v(8.0);
            positions.extend([a, a + rng.v(1.0), a + rng.v(1.0)]);
        }
        let n = positions.len() as u32 / 3;
        let mesh = Mesh {
            positions,
            triangles: (0..n).map(|i| [3 * i, 3 * i + 1, 3 * i + 2]).collect(),
            triangle_materials: vec![0; n as usize],
            two_sided: true,
            ..Mesh::default()
        };
        let mut objects = vec![Object::Mesh(Arc::new(mesh))];
        for _ in 0..20 {
            objects.push(Object::Sphere(Sphere {
                center: rng.v(8.0),
                radius: rng.f().abs() + 0.2,
                material: 0,
                two_sided: true,
            }));
        }
        objects.push(Object::Plane(Plane {
            point: Vec3::new(0.0, -7.0, 0.0),
            normal: Vec3::Y,
            material: 0,
            two_sided: true,
        }));
        Scene {
            materials: vec![Material::default()],
            objects,
            ..Scene::default()
        }
    }

    /// Packets of rays from one point (like primary rays) and from scattered points towards
    /// one point (like shadow rays), with some lanes left out.
    fn packets(rng: &mut Lcg) -> Vec<Vec<Option<Ray>>> {
        (0..40)
            .map(|k| {
                let eye = rng.v(12.0);
                let aim = rng.v(3.0);
                (0..PACKET_SIZE)
                    .map(|i| {
                        let skip = (i * 7 + k) % 5 == 0;
                        let ray = if k % 2 == 0 {
                            let d = (aim + rng.v(2.0) - eye).normalize();
                            Ray::new(eye, d)
                        } else {
                            let o = aim + rng.v(6.0);
                            let to = eye - o;
                            Ray::segment(o, to.normalize(), to.length())
                        };
                        (!skip).then_some(ray)
                    })
                    .collect()
            })
            .collect()
    }

    /// `group_mask` has a bit for each group with a ray, and none for empty groups.
    #[test]
    fn group_mask_marks_groups_with_rays() {
        assert_eq!(group_mask(0), 0);
        assert_eq!(group_mask(1), 1);
        assert_eq!(group_mask(0x80 << 56), 0x80);
        assert_eq!(group_mask(0x0100_0000_0000_4001), 0b1000_0011);
        for g in 0..GROUPS {
            assert_eq!(group_mask(0xFF << (8 * g)), 1 << g);
        }
    }

    /// Every lane of a packet gets bit for bit the hit the single-ray traversal finds, and the
    /// same occlusion, on both SIMD levels.
    #[test]
    fn packets_agree_with_single_rays() {
        let mut rng = Lcg(7);
        let scene = scene(&mut rng);
        let rays = packets(&mut rng);
        for simd in [SimdLevel::Avx2, SimdLevel::Portable] {
            let accel = Accel::with_simd(&scene, simd).expect("valid scene");
            let mut hits = 0;
            for lanes in &rays {
                let mut pk = RayPacket::default();
                for (i, r) in lanes.iter().enumerate() {
                    if let Some(r) = r {
                        pk.set(i, r);
                    }
                }
                let occluded = accel.occluded_packet(&pk);
                accel.intersect_packet(&mut pk);
                for (i, r) in lanes.iter().enumerate() {
                    let Some(r) = r else {
                        assert_eq!(occluded >> i & 1, 0, "an absent ray is never occluded");
                        continue;
                    };
                    let single = accel.intersect(r);
                    hits += usize::from(single.is_some());
                    assert_eq!(pk.hit(i), single, "lane {i} of {simd:?}");
                    assert_eq!(occluded >> i & 1 == 1, accel.occluded(r), "lane {i}");
                }
            }
            // The scene is dense enough that a good share of the rays hit something.
            assert!(hits > 500, "{hits}");
        }
    }
}
