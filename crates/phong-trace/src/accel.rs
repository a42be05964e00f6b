//! [`Accel`], the scene's geometry as the tracer queries it: spheres and triangles in a BVH8,
//! planes beside it, and the two queries of every ray tracer — `intersect` (closest hit) and
//! `occluded` (any hit) — for one ray or a packet, on AVX2 where the CPU has it.

use crate::binning::BuildPrim;
use crate::build::build;
use crate::bvh::Node8;
use crate::leaf::{self, TriBlock};
use crate::packet::RayPacket;
use crate::primitives::{plane, LeafPrim, PlaneData};
use crate::ray::{Hit, Ray, NO_HIT};
use crate::{traverse, validate};
use phong_model::{Mesh, NormalMap, Object, Plane, RenderError, Scene, Sphere};
use rayon::prelude::*;
use std::sync::Arc;
use std::time::Instant;

/// The SIMD instruction set the traversal uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SimdLevel {
    /// AVX2 (x86_64, detected at run time).
    Avx2,
    /// Plain Rust lanes, for any CPU.
    Portable,
}

impl SimdLevel {
    /// The best level this CPU supports.
    pub fn detect() -> SimdLevel {
        #[cfg(target_arch = "x86_64")]
        if is_x86_feature_detected!("avx2") {
            return SimdLevel::Avx2;
        }
        SimdLevel::Portable
    }
}

/// Relative padding of sphere boxes, so `center ± radius` rounded to `f32` still contains the
/// whole sphere.
const SPHERE_BOX_PAD: f32 = 4.0 * f32::EPSILON;

/// The geometry of a scene, ready for ray queries. Primitive ids: the triangles of every mesh
/// in object order, then the spheres, then the planes.
#[derive(Debug)]
pub struct Accel {
    pub(crate) nodes: Vec<Node8>,
    pub(crate) prims: Vec<LeafPrim>,
    pub(crate) blocks: Vec<TriBlock>,
    pub(crate) planes: Vec<PlaneData>,
    pub(crate) tri_count: u32,
    pub(crate) meshes: Vec<Arc<Mesh>>,
    /// `tri_offsets[k]` is the id of mesh `k`'s first triangle; one extra entry at the end.
    pub(crate) tri_offsets: Vec<u32>,
    pub(crate) spheres: Vec<Sphere>,
    pub(crate) plane_objects: Vec<Plane>,
    /// Each material's normal map (indexed like the scene's materials), for [`Accel::surface`].
    pub(crate) normal_maps: Vec<Option<NormalMap>>,
    simd: SimdLevel,
    build_ms: f64,
}

impl Accel {
    /// Builds the BVH of `scene` with the best SIMD level of this CPU.
    ///
    /// Errors: [`RenderError::InvalidScene`] where the scene's geometry is inconsistent.
    pub fn new(scene: &Scene) -> Result<Accel, RenderError> {
        Accel::with_simd(scene, SimdLevel::detect())
    }

    /// Builds the BVH of `scene` for traversal with `simd` (which must be supported: a level
    /// the CPU lacks falls back to [`SimdLevel::Portable`]).
    pub fn with_simd(scene: &Scene, simd: SimdLevel) -> Result<Accel, RenderError> {
        validate::geometry(scene)?;
        let simd = if simd == SimdLevel::Avx2 && SimdLevel::detect() != SimdLevel::Avx2 {
            SimdLevel::Portable
        } else {
            simd
        };
        let mut meshes = Vec::new();
        let mut spheres = Vec::new();
        let mut plane_objects = Vec::new();
        for o in &scene.objects {
            match o {
                Object::Mesh(m) => meshes.push(Arc::clone(m)),
                Object::Sphere(s) => spheres.push(s.clone()),
                Object::Plane(p) => plane_objects.push(Plane {
                    normal: p.normal.normalize(),
                    ..p.clone()
                }),
            }
        }
        let mut tri_offsets = vec![0u32];
        for m in &meshes {
            let last = tri_offsets[tri_offsets.len() - 1];
            tri_offsets.push(last + m.triangles.len() as u32);
        }
        let tri_count = tri_offsets[meshes.len()];
        let planes = plane_objects
            .iter()
            .enumerate()
            .map(|(k, p)| PlaneData {
                point: p.point.to_array(),
                normal: p.normal.to_array(),
                id: tri_count + spheres.len() as u32 + k as u32,
            })
            .collect();
        let mut accel = Accel {
            nodes: Vec::new(),
            prims: Vec::new(),
            blocks: Vec::new(),
            planes,
            tri_count,
            meshes,
            tri_offsets,
            spheres,
            plane_objects,
            normal_maps: scene
                .materials
                .iter()
                .map(|m| m.normal_map.clone())
                .collect(),
            simd,
            build_ms: 0.0,
        };
        let start = Instant::now();
        let mut build_prims = accel.build_prims();
        let mut nodes = build(&mut build_prims);
        let ids: Vec<u32> = build_prims.par_iter().map(|b| b.id()).collect();
        drop(build_prims);
        let (blocks, rest) = leaf::pack(&mut nodes, &ids, tri_count, |id| accel.leaf_prim(id));
        accel.nodes = nodes;
        accel.blocks = blocks;
        accel.prims = rest;
        accel.build_ms = start.elapsed().as_secs_f64() * 1e3;
        Ok(accel)
    }

    /// The boxes of every bounded primitive, in id order.
    fn build_prims(&self) -> Vec<BuildPrim> {
        let mut out = Vec::with_capacity(self.tri_count as usize + self.spheres.len());
        for (k, m) in self.meshes.iter().enumerate() {
            let base = self.tri_offsets[k];
            let tris = m.triangles.par_iter().enumerate().map(|(i, t)| {
                let [a, b, c] = t.map(|v| m.positions[v as usize]);
                BuildPrim::new(
                    base + i as u32,
                    a.min(b).min(c).to_array(),
                    a.max(b).max(c).to_array(),
                )
            });
            out.par_extend(tris);
        }
        for (k, s) in self.spheres.iter().enumerate() {
            let pad = SPHERE_BOX_PAD * (s.center.abs().max_element() + s.radius);
            let r = s.radius + pad;
            out.push(BuildPrim::new(
                self.tri_count + k as u32,
                (s.center - r).to_array(),
                (s.center + r).to_array(),
            ));
        }
        out
    }

    /// The leaf form of bounded primitive `id` (a triangle or a sphere).
    pub(crate) fn leaf_prim(&self, id: u32) -> LeafPrim {
        if id < self.tri_count {
            let (m, t) = self.triangle_of(id);
            let mesh = &self.meshes[m];
            let [a, b, c] = mesh.triangles[t].map(|v| mesh.positions[v as usize].to_array());
            LeafPrim::triangle(id, a, b, c)
        } else {
            let s = &self.spheres[(id - self.tri_count) as usize];
            LeafPrim::sphere(id, s.center.to_array(), s.radius)
        }
    }

    /// The mesh index and the triangle index within it of triangle id `id`.
    pub(crate) fn triangle_of(&self, id: u32) -> (usize, usize) {
        let m = self.tri_offsets.partition_point(|&o| o <= id) - 1;
        (m, (id - self.tri_offsets[m]) as usize)
    }

    /// The closest hit of `ray` strictly inside `(tmin, tmax)`.
    pub fn intersect(&self, ray: &Ray) -> Option<Hit> {
        #[cfg(target_arch = "x86_64")]
        if self.simd == SimdLevel::Avx2 {
            // SAFETY: `Avx2` is only kept when the CPU was detected to support AVX2.
            return unsafe { crate::avx2::intersect(self, ray) };
        }
        traverse::closest::<crate::lanes::Soft8>(self, ray)
    }

    /// Whether anything lies on `ray` strictly inside `(tmin, tmax)` (stops at the first hit).
    pub fn occluded(&self, ray: &Ray) -> bool {
        #[cfg(target_arch = "x86_64")]
        if self.simd == SimdLevel::Avx2 {
            // SAFETY: as in `intersect`.
            return unsafe { crate::avx2::occluded(self, ray) };
        }
        traverse::any::<crate::lanes::Soft8>(self, ray)
    }

    /// Closest hits of every ray of a packet.
    pub(crate) fn intersect_packet(&self, packet: &mut RayPacket) {
        #[cfg(target_arch = "x86_64")]
        if self.simd == SimdLevel::Avx2 {
            // SAFETY: as in `intersect`.
            return unsafe { crate::avx2::intersect_packet(self, packet) };
        }
        crate::packet_walk::closest::<crate::lanes::Soft8>(self, packet)
    }

    /// The occluded rays of a packet, as bits.
    pub(crate) fn occluded_packet(&self, packet: &RayPacket) -> crate::packet::Mask {
        #[cfg(target_arch = "x86_64")]
        if self.simd == SimdLevel::Avx2 {
            // SAFETY: as in `intersect`.
            return unsafe { crate::avx2::occluded_packet(self, packet) };
        }
        crate::packet_walk::any::<crate::lanes::Soft8>(self, packet)
    }

    /// The primary rays of one sample of a block, in a packet.
    pub(crate) fn primary_packet(
        &self,
        cam: &phong_model::camera::CameraRays,
        strata: &crate::sampling::Strata,
        block: &crate::block::Block,
        sample: u32,
        packet: &mut RayPacket,
    ) {
        #[cfg(target_arch = "x86_64")]
        if self.simd == SimdLevel::Avx2 {
            // SAFETY: as in `intersect`.
            return unsafe { crate::avx2::primary_packet(cam, strata, block, sample, packet) };
        }
        crate::block::primary_packet::<crate::lanes::Soft8>(cam, strata, block, sample, packet)
    }

    /// The shadow rays of a block's hits towards its lights, in packets.
    pub(crate) fn block_visibility(
        &self,
        lights: &[phong_model::Light],
        hits: &crate::shadow::HitLanes,
        packet: &mut RayPacket,
    ) -> crate::shadow::Visibility {
        #[cfg(target_arch = "x86_64")]
        if self.simd == SimdLevel::Avx2 {
            // SAFETY: as in `intersect`.
            return unsafe { crate::avx2::block_visibility(self, lights, hits, packet) };
        }
        crate::shadow::block_visibility::<crate::lanes::Soft8>(self, lights, hits, packet)
    }

    /// How many primitives there are (triangles, spheres and planes).
    pub fn primitive_count(&self) -> u32 {
        self.tri_count + (self.spheres.len() + self.planes.len()) as u32
    }

    /// The hit of `ray` with primitive `prim` alone, by the same routine the traversal uses:
    /// the brute-force reference for the BVH (`None` for a miss or an id out of range).
    pub fn intersect_primitive(&self, prim: u32, ray: &Ray) -> Option<Hit> {
        let bounded = self.tri_count + self.spheres.len() as u32;
        let o = crate::lanes::V3 {
            x: ray.origin.x,
            y: ray.origin.y,
            z: ray.origin.z,
        };
        let d = crate::lanes::V3 {
            x: ray.dir.x,
            y: ray.dir.y,
            z: ray.dir.z,
        };
        let (t, u, v) = if prim < bounded {
            traverse::prim_hit(self, &self.leaf_prim(prim), &o, &d, ray.tmin)?
        } else {
            let pl = self.planes.get((prim - bounded) as usize)?;
            let p = crate::lanes::V3::splat(pl.point);
            let n = crate::lanes::V3::splat(pl.normal);
            (plane(&o, &d, &p, &n), 0.0, 0.0)
        };
        (t > ray.tmin && t < ray.tmax && prim != NO_HIT).then_some(Hit { t, prim, u, v })
    }

    /// The SIMD level the queries run with.
    pub fn simd(&self) -> SimdLevel {
        self.simd
    }

    /// Milliseconds the BVH build took (boxes, tree, leaf data).
    pub fn build_ms(&self) -> f64 {
        self.build_ms
    }

    /// Bytes held by the BVH nodes and the leaf primitives.
    pub fn memory_bytes(&self) -> u64 {
        (self.nodes.len() * std::mem::size_of::<Node8>()
            + self.prims.len() * std::mem::size_of::<LeafPrim>()
            + self.blocks.len() * std::mem::size_of::<TriBlock>()
            + self.planes.len() * std::mem::size_of::<PlaneData>()
            + self.tri_offsets.len() * std::mem::size_of::<u32>()) as u64
    }

    /// The number of BVH nodes.
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }
}
