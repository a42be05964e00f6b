//! The shading points of sixteen samples at once: the SIMD form of [`crate::surface`]. Each lane's
//! primitive data (triangle normals, sphere centre, plane) is gathered into structure-of-arrays
//! form. A triangle's point comes from what the visibility pass left at the sample — the
//! perspective-correct barycentric weights (interpolating the normals) and the depth key `1/z`
//! (the distance along the tracer's unit primary ray) — with no re-intersection; spheres and
//! planes are intersected exactly with the tracer's formulas (plain `+ − × ÷ √`, no fused
//! multiply-add; only the ray's divisions by the image size are products with reciprocals, and
//! the ray is normalized by [`Lanes::rsqrt`]). Triangles' `1/key` and unit normals come from
//! [`Lanes::recip`] and [`Lanes::rsqrt`] (about 2⁻²² relative).
//! Snapping the vertices to 1/256 sample moves a triangle's point by far less than a pixel's
//! footprint, so the two back ends still agree to rounding away from silhouettes.
//!
//! The common case — sixteen samples of smooth, untextured triangles of one material, or of two
//! where a silhouette crosses the group — stays on the fast path; texture lookups, Gouraud
//! colours, clipped pieces (no weights: the ray is intersected, per lane) and degenerate normals
//! are finished per lane.

mod finish;
mod gather;

use crate::scene_data::{SceneData, INFO_MATERIAL_MASK, INFO_TWO_SIDED};
use crate::shade8::{Geom8, Mat8, Points8};
use crate::simd::{finite, LaneMask, Lanes, LANES, V3};
use crate::view::View;
use finish::{finish, Barycentrics, Group};
use gather::{gather, lanes_of, Gathered, Kind};
use glam::Vec3;
use std::ops::{Add, Neg, Sub};

/// Lane `l` holds `l`: the column offsets of a group's samples.
const LANE_STEPS: [f32; LANES] = {
    let mut a = [0.0; LANES];
    let mut l = 0;
    while l < LANES {
        a[l] = l as f32;
        l += 1;
    }
    a
};

/// Sixteen lit points, and for lanes not to light their final colour.
pub struct Surfaces8<V: Lanes> {
    /// Geometry of the lanes.
    pub geom: Geom8<V>,
    /// Materials of the lanes.
    pub mat: Mat8<V>,
    /// The lanes to light.
    pub lit: [bool; LANES],
    /// The colour of the other lanes (background, Gouraud colour).
    pub fixed: [Vec3; LANES],
    /// The material of every lane, when it is one untextured material for all (what
    /// [`crate::spec_floor`]'s floors are computed for).
    pub material: Option<u32>,
}

/// What the visibility pass left at up to sixteen neighbouring samples of a row.
pub struct Hits<'a> {
    /// Primitive ids.
    pub ids: &'a [u32],
    /// Depth keys (`1/z`).
    pub keys: &'a [f32],
    /// Barycentric weights of the triangle lanes ([`crate::raster::TileTarget::bary`]).
    pub bary: &'a [[f32; 2]],
}

/// Unit primary rays of samples `(i0 + k, j)` as `CameraRays::direction` computes them, with
/// its divisions by the image size and the grid replaced by products with reciprocals and the
/// normalization by [`Lanes::rsqrt`] (last-bit differences).
#[inline(always)]
fn primary_dirs<V: Lanes>(view: &View, i0: u32, j: u32) -> V3<V> {
    let r = &view.rays;
    // `View::image_point` of the sixteen samples, `(i + ½) / a`, as `(i + ½)·(1/a)`: `i0 + ½ + l`
    // is exact in `f32` (columns are far below 2²²), so every lane is the scalar value where
    // `a` is a power of two (one sample, 2×2, 4×4) and within a last bit otherwise.
    let x = (V::splat(i0 as f32 + 0.5) + V::load(&LANE_STEPS)) * V::splat(1.0 / view.grid.a as f32);
    let (_, y) = view.image_point(i0, j);
    let sx = (x * V::splat(2.0 / r.width) - V::splat(1.0))
        * V::splat(r.tan_half_fov)
        * V::splat(r.aspect);
    let sy = V::splat((1.0 - 2.0 * y / r.height) * r.tan_half_fov);
    let dir = V3::splat(r.forward)
        .add(V3::splat(r.right).scale(sx))
        .add(V3::splat(r.up).scale(sy));
    dir.scale(dir.dot(dir).rsqrt())
}

/// The common case of [`surfaces8`], without its bookkeeping: sixteen samples that all show
/// smooth (Phong-mode), untextured triangles of one material or of two (a silhouette between
/// two meshes), with usable normals. Gives their geometry, their materials and the material
/// when it is one for all — the same values `surfaces8` computes for them, by the same
/// operations — or `None` for any other group (which `surfaces8` then handles).
#[inline(always)]
pub fn smooth_triangles8<V: Lanes>(
    data: &SceneData,
    view: &View,
    hits: &Hits,
    i0: u32,
    j: u32,
) -> Option<(Geom8<V>, Mat8<V>, Option<u32>)> {
    let ids: &[u32; LANES] = hits.ids.try_into().ok()?;
    let keys: &[f32; LANES] = hits.keys.try_into().ok()?;
    let bary: &[[f32; 2]; LANES] = hits.bary.try_into().ok()?;
    // One record per triangle. Ids are triangle index + 1; 0 (nothing) and the spheres and
    // planes after the triangles wrap or fall out of range.
    let recs = &data.tri_shade;
    let mut recs8 = [recs.get(ids[0].wrapping_sub(1) as usize)?; LANES];
    for l in 1..LANES {
        recs8[l] = recs.get(ids[l].wrapping_sub(1) as usize)?;
    }
    // The records as lanes: the vertex normals' nine coordinates and the info word.
    let [ax, ay, az, bx, by, bz, cx, cy, cz, info] =
        V::transpose10(&std::array::from_fn(|l| recs8[l].words()));
    // Phong mode (0) and untextured; the two-sided bit and the material may differ.
    if (!info.bits_eq(!(INFO_TWO_SIDED | INFO_MATERIAL_MASK), 0)).any() {
        return None;
    }
    let materials = &data.shading_materials;
    let m0 = recs8[0].info & INFO_MATERIAL_MASK;
    let first = info.bits_eq(INFO_MATERIAL_MASK, m0);
    let (mat, material) = if (!first).any() {
        // Two materials: `surfaces8`'s per-lane materials, as a select between two splats.
        let other = first.to_bools().iter().position(|&b| !b)?;
        let m1 = recs8[other].info & INFO_MATERIAL_MASK;
        if (!(first | info.bits_eq(INFO_MATERIAL_MASK, m1))).any() {
            return None;
        }
        let mat = Mat8::select(
            first,
            &Mat8::splat(&materials[m0 as usize]),
            &Mat8::splat(&materials[m1 as usize]),
        );
        (mat, None)
    } else {
        (Mat8::splat(&materials[m0 as usize]), Some(m0))
    };
    let two_sided = !info.bits_eq(INFO_TWO_SIDED, 0);
    let r = &view.rays;
    let d = primary_dirs::<V>(view, i0, j);
    let eye = V3::<V>::splat(r.eye);
    let (bu, bv) = V::load_pairs(bary);
    let [u, v, w, t] = triangle_hit(V::load(keys), bu, bv, &d, r.forward);
    let normal = interpolate(
        V3 {
            x: ax,
            y: ay,
            z: az,
        },
        V3 {
            x: bx,
            y: by,
            z: bz,
        },
        V3 {
            x: cx,
            y: cy,
            z: cz,
        },
        [u, v, w],
    );
    let position = eye.add(d.scale(t));
    let len2 = normal.dot(normal);
    // Degenerate or non-finite normals, and clipped pieces (NaN weights), go the long way.
    if (unusable(len2) | !u.eq(u)).any() {
        return None;
    }
    let unit = normal.scale(len2.rsqrt());
    let geom = Geom8 {
        p: position,
        n: unit,
        v: d.neg(),
        two_sided,
    };
    Some((geom, mat, material))
}

/// A triangle hit from what the visibility pass left: `[u, v, w, t]`, the perspective-correct
/// weights of vertices 1, 2 and 0 and the distance along the unit rays `d`. The pairs `bu`, `bv`
/// are the weights times the depth key `1/z` (the visibility pass saves a division), and the
/// hit is `eye + d·t` with `t = z / (d·f)`, no re-intersection.
#[inline(always)]
fn triangle_hit<V: Lanes>(key: V, bu: V, bv: V, d: &V3<V>, forward: Vec3) -> [V; 4] {
    let inv_key = key.recip();
    let (u, v) = (bu * inv_key, bv * inv_key);
    let w = V::splat(1.0) - u - v;
    let t = inv_key * d.dot(V3::splat(forward)).recip();
    [u, v, w, t]
}

/// The normal interpolated from the vertex normals `n0`, `n1`, `n2` with weights `[u, v, w]`
/// (of vertices 1, 2, 0), not normalized.
#[inline(always)]
fn interpolate<V: Lanes>(n0: V3<V>, n1: V3<V>, n2: V3<V>, [u, v, w]: [V; 3]) -> V3<V> {
    n0.scale(w).add(n1.scale(u)).add(n2.scale(v))
}

/// Lanes whose normal, of squared length `len2`, cannot be normalized: zero or not finite.
#[inline(always)]
fn unusable<V: Lanes>(len2: V) -> V::Mask {
    let zero = V::splat(0.0);
    !len2.gt(zero) | !finite(len2)
}

/// The points of samples `(i0 + k, j)` for the `n ≤ 8` samples `hits`; lanes that show
/// nothing get `background`.
#[inline(always)]
pub fn surfaces8<V: Lanes>(
    data: &SceneData,
    view: &View,
    gouraud: &[Vec3],
    hits: &Hits,
    i0: u32,
    j: u32,
    background: Vec3,
) -> Surfaces8<V> {
    let ids = hits.ids;
    let n = ids.len().min(LANES);
    let mut fixed = [background; LANES];
    let Gathered {
        refs: g,
        uniform,
        mixed,
        any_flat,
        any_analytic,
        any_special,
    } = gather(data, ids);
    let two_sided = g.two_sided;
    let is = |k: Kind| V::Mask::from_bools(std::array::from_fn(|l| g.kind[l] == k));
    let r = &view.rays;
    let d = primary_dirs::<V>(view, i0, j);
    let eye = V3::<V>::splat(r.eye);
    let zero = V::splat(0.0);
    // Triangles: the visibility pass left the perspective-correct weights and the depth key.
    let (key, bu, bv) = match (hits.keys.try_into(), hits.bary.try_into()) {
        // A whole group (the common case): straight vector loads.
        (Ok(keys), Ok(bary)) => {
            let (bu, bv) = V::load_pairs(bary);
            (V::load(keys), bu, bv)
        }
        _ => {
            let mut bu = [0.0f32; LANES];
            let mut bv = [0.0f32; LANES];
            let mut keys = [1.0f32; LANES];
            for l in 0..n {
                [bu[l], bv[l]] = hits.bary[l];
                keys[l] = hits.keys[l];
            }
            (V::load(&keys), V::load(&bu), V::load(&bv))
        }
    };
    let [u, v, w, mut t] = triangle_hit(key, bu, bv, &d, r.forward);
    let n0 = lanes_of::<V>(&g.n0);
    let mut normal = interpolate(n0, lanes_of::<V>(&g.n1), lanes_of::<V>(&g.n2), [u, v, w]);
    if any_flat {
        // A flat triangle's record holds its face normal in `n0`.
        normal = V3::select(is(Kind::Flat), n0, normal);
    }
    if any_analytic {
        let p0 = lanes_of::<V>(&g.p0);
        let sphere = is(Kind::Sphere);
        let plane = is(Kind::Plane);
        // Spheres: the tracer's stable root.
        let f = eye.sub(p0);
        let a = d.dot(d);
        let b = -f.dot(d);
        let gp = f.add(d.scale(b / a));
        let r2 = V::load(&g.r2);
        let disc = (r2 - gp.dot(gp)).max(zero);
        let root = (a * disc).sqrt();
        let q = V::select(b.lt(zero), b - root, b + root);
        let c0 = f.dot(f) - r2;
        let t0 = c0 / q;
        let t1 = q / a;
        let (near, far) = (t0.min(t1), t0.max(t1));
        let ts = V::select(near.gt(zero), near, far);
        // Planes: t = ((p₀ − eye)·n) / (d·n).
        let pn = n0;
        let tp = p0.sub(eye).dot(pn) / d.dot(pn);
        t = V::select(sphere, ts, V::select(plane, tp, t));
        let hit = eye.add(d.scale(t));
        normal = V3::select(sphere, hit.sub(p0), V3::select(plane, pn, normal));
    }
    let position = eye.add(d.scale(t));
    let len2 = normal.dot(normal);
    let unit = normal.scale(len2.rsqrt());
    let view_dir = d.neg();
    // A zero or non-finite normal (degenerate triangle, hit at a centre) or a clipped
    // triangle piece (no weights: NaN) takes the slow path, which intersects the ray.
    let tri = is(Kind::Smooth) | is(Kind::Flat) | is(Kind::Gouraud);
    let bad = unusable(len2) | (!u.eq(u) & tri);
    let bad = bad.to_bools();
    let mut lit: [bool; LANES] = std::array::from_fn(|l| g.kind[l] != Kind::Empty);
    let mat = match (uniform, mixed) {
        (Some(m), false) => Mat8::splat(&data.shading_materials[m as usize]),
        (None, _) => Mat8::splat(&phong_model::ShadingMaterial::default()),
        _ => {
            let m: [&phong_model::ShadingMaterial; LANES] =
                std::array::from_fn(|l| &data.shading_materials[g.material[l] as usize]);
            Mat8 {
                ka: lanes3_of(&m, |m| m.ambient),
                kd: lanes3_of(&m, |m| m.diffuse),
                ks: lanes3_of(&m, |m| m.specular),
                ke: lanes3_of(&m, |m| m.emission),
                alpha: V::from_fn(|l| m[l].shininess),
            }
        }
    };
    let needs_lane_work = any_special || (0..n).any(|l| bad[l] && g.kind[l] != Kind::Empty);
    if needs_lane_work {
        // Per-lane finishing: spill to arrays, fix lanes, reload.
        let mut pts = Points8 {
            position: lanes3(position),
            normal: lanes3(unit),
            view: lanes3(view_dir),
            two_sided,
            ambient: lanes3(mat.ka),
            diffuse: lanes3(mat.kd),
            specular: lanes3(mat.ks),
            emission: lanes3(mat.ke),
            shininess: mat.alpha.to_array(),
        };
        let bary = Barycentrics {
            u: u.to_array(),
            v: v.to_array(),
            w: w.to_array(),
        };
        let grp = Group {
            data,
            view,
            gouraud,
            ids,
            i0,
            j,
        };
        finish(&grp, &g, &bad, &bary, &mut pts, &mut lit, &mut fixed);
        return Surfaces8 {
            geom: Geom8 {
                p: V3::load(&pts.position),
                n: V3::load(&pts.normal),
                v: V3::load(&pts.view),
                two_sided: V::Mask::from_bools(pts.two_sided),
            },
            mat: pts.material::<V>(),
            lit,
            fixed,
            material: None,
        };
    }
    Surfaces8 {
        geom: Geom8 {
            p: position,
            n: unit,
            v: view_dir,
            two_sided: V::Mask::from_bools(two_sided),
        },
        mat,
        lit,
        fixed,
        material: if mixed { None } else { uniform },
    }
}

/// The lanes of one colour field of sixteen materials.
#[inline(always)]
fn lanes3_of<V: Lanes>(
    m: &[&phong_model::ShadingMaterial; LANES],
    f: impl Fn(&phong_model::ShadingMaterial) -> Vec3,
) -> V3<V> {
    V3 {
        x: V::from_fn(|l| f(m[l]).x),
        y: V::from_fn(|l| f(m[l]).y),
        z: V::from_fn(|l| f(m[l]).z),
    }
}

#[inline(always)]
fn lanes3<V: Lanes>(v: V3<V>) -> [[f32; LANES]; 3] {
    [v.x.to_array(), v.y.to_array(), v.z.to_array()]
}
