//! The gather step of [`super::surfaces8`]: for each of sixteen samples, which primitive it shows
//! and references to that primitive's data (normals, sphere, plane, material), so the
//! lane vectors can be built straight from them. Sixteen triangles — the common case — take a
//! path without data-dependent branches.

use crate::scene_data::{
    Primitive, SceneData, INFO_MATERIAL_MASK, INFO_MODE_SHIFT, INFO_TEXTURED, INFO_TWO_SIDED,
    MODE_FLAT, MODE_GOURAUD, MODE_PHONG,
};
use crate::simd::{Lanes, LANES, V3};
use glam::Vec3;

/// What each lane holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub(super) enum Kind {
    /// Background.
    #[default]
    Empty,
    /// A triangle with interpolated normals.
    Smooth,
    /// A triangle with its face normal.
    Flat,
    /// A Gouraud triangle (colour interpolated, not lit here).
    Gouraud,
    /// A sphere.
    Sphere,
    /// A plane.
    Plane,
}

/// What the gather pass finds for each lane: references to the lane's primitive data (so the
/// vectors can be built straight from them), its kind, primitive and material.
#[derive(Clone, Copy)]
pub(super) struct Refs<'a> {
    pub kind: [Kind; LANES],
    /// Sphere centre or plane point.
    pub p0: [&'a Vec3; LANES],
    /// Vertex normals (`n0` holds a flat triangle's face normal, a plane's normal).
    pub n0: [&'a Vec3; LANES],
    pub n1: [&'a Vec3; LANES],
    pub n2: [&'a Vec3; LANES],
    /// Sphere radius squared.
    pub r2: [f32; LANES],
    /// Triangle index (triangle lanes).
    pub prim: [u32; LANES],
    /// Material index.
    pub material: [u32; LANES],
    pub two_sided: [bool; LANES],
}

/// The lane kind of each triangle mode (`MODE_PHONG`, `MODE_FLAT`, `MODE_GOURAUD`).
const TRIANGLE_KINDS: [Kind; 3] = [Kind::Smooth, Kind::Flat, Kind::Gouraud];

/// What lanes without a primitive of that kind point at.
static ZERO: Vec3 = Vec3::ZERO;

impl Refs<'_> {
    /// Copies lane `from` to lane `to`.
    #[inline(always)]
    pub fn copy_lane(&mut self, from: usize, to: usize) {
        self.kind[to] = self.kind[from];
        self.p0[to] = self.p0[from];
        self.n0[to] = self.n0[from];
        self.n1[to] = self.n1[from];
        self.n2[to] = self.n2[from];
        self.r2[to] = self.r2[from];
        self.prim[to] = self.prim[from];
        self.material[to] = self.material[from];
        self.two_sided[to] = self.two_sided[from];
    }
}

/// Lanes of one coordinate of the referenced vectors.
#[inline(always)]
pub(super) fn lanes_of<V: Lanes>(r: &[&Vec3; LANES]) -> V3<V> {
    V3 {
        x: V::from_fn(|l| r[l].x),
        y: V::from_fn(|l| r[l].y),
        z: V::from_fn(|l| r[l].z),
    }
}

/// The gathered lanes and what the group holds.
pub(super) struct Gathered<'a> {
    /// Per-lane references.
    pub refs: Refs<'a>,
    /// The material of the lanes when it is one for all.
    pub uniform: Option<u32>,
    /// Whether the lanes have more than one material.
    pub mixed: bool,
    /// Some lane is a flat-shaded triangle.
    pub any_flat: bool,
    /// Some lane is a sphere or a plane.
    pub any_analytic: bool,
    /// Some lane needs per-lane finishing (Gouraud, texture).
    pub any_special: bool,
}

/// Gathers the lanes of the ids `ids` (at most sixteen).
#[inline(always)]
pub(super) fn gather<'a>(data: &'a SceneData, ids: &[u32]) -> Gathered<'a> {
    let n = ids.len().min(LANES);
    let (mut any_flat, mut any_analytic, mut any_special) = (false, false, false);
    let mut uniform: Option<u32> = None;
    let mut mixed = false;
    let mut g = Refs {
        kind: [Kind::Empty; LANES],
        p0: [&ZERO; LANES],
        n0: [&ZERO; LANES],
        n1: [&ZERO; LANES],
        n2: [&ZERO; LANES],
        r2: [0.0; LANES],
        prim: [0; LANES],
        material: [0; LANES],
        two_sided: [false; LANES],
    };
    let tri_count = data.triangle_count();
    if n == LANES && ids.iter().all(|&id| id.wrapping_sub(1) < tri_count) {
        // Sixteen triangles: the common case, gathered without a data-dependent branch.
        let mut modes = 0u32;
        let mut textured = 0u32;
        let m0 = data.tri_shade[(ids[0] - 1) as usize].info & INFO_MATERIAL_MASK;
        for (lane, &id) in ids.iter().enumerate() {
            let t = id - 1;
            // One record per triangle: its normals (a flat one's face normal) and info.
            let rec = &data.tri_shade[t as usize];
            let info = rec.info;
            g.n0[lane] = &rec.normals[0];
            g.n1[lane] = &rec.normals[1];
            g.n2[lane] = &rec.normals[2];
            g.prim[lane] = t;
            let mode = (info >> INFO_MODE_SHIFT).min(MODE_GOURAUD);
            g.kind[lane] = TRIANGLE_KINDS[mode as usize];
            modes |= 1 << mode;
            textured |= info & INFO_TEXTURED;
            g.two_sided[lane] = info & INFO_TWO_SIDED != 0;
            g.material[lane] = info & INFO_MATERIAL_MASK;
            mixed |= g.material[lane] != m0;
        }
        uniform = Some(m0);
        any_flat = modes & (1 << MODE_FLAT) != 0;
        any_special = modes & (1 << MODE_GOURAUD) != 0 || textured != 0;
    } else {
        for lane in 0..n {
            if lane > 0 && ids[lane] == ids[lane - 1] {
                // Neighbouring samples often see the same primitive: copy instead of fetching.
                g.copy_lane(lane - 1, lane);
                continue;
            }
            let Some(prim) = data.primitive(ids[lane]) else {
                continue;
            };
            let material = match prim {
                Primitive::Triangle(t) => {
                    let rec = &data.tri_shade[t as usize];
                    let info = rec.info;
                    g.n0[lane] = &rec.normals[0];
                    g.n1[lane] = &rec.normals[1];
                    g.n2[lane] = &rec.normals[2];
                    g.prim[lane] = t;
                    g.kind[lane] = match info >> INFO_MODE_SHIFT {
                        MODE_PHONG => Kind::Smooth,
                        MODE_FLAT => {
                            any_flat = true;
                            Kind::Flat
                        }
                        MODE_GOURAUD => {
                            any_special = true;
                            Kind::Gouraud
                        }
                        _ => unreachable!("triangle_info holds modes 0 to 2"),
                    };
                    any_special |= info & INFO_TEXTURED != 0;
                    g.two_sided[lane] = info & INFO_TWO_SIDED != 0;
                    info & INFO_MATERIAL_MASK
                }
                Primitive::Sphere(k) => {
                    let s = &data.spheres[k as usize];
                    g.p0[lane] = &s.center;
                    g.r2[lane] = s.radius * s.radius;
                    g.kind[lane] = Kind::Sphere;
                    g.two_sided[lane] = s.two_sided;
                    any_analytic = true;
                    s.material
                }
                Primitive::Plane(k) => {
                    let p = &data.planes[k as usize];
                    g.p0[lane] = &p.point;
                    g.n0[lane] = &p.normal;
                    g.kind[lane] = Kind::Plane;
                    g.two_sided[lane] = p.two_sided;
                    any_analytic = true;
                    p.material
                }
            };
            g.material[lane] = material;
            match uniform {
                None => uniform = Some(material),
                Some(u) => mixed |= u != material,
            }
        }
    }
    Gathered {
        refs: g,
        uniform,
        mixed,
        any_flat,
        any_analytic,
        any_special,
    }
}
