//! The shading points of eight samples at once: the SIMD form of [`crate::surface`]. Each lane's
//! primitive data (triangle vertices and normals, sphere centre, plane) is gathered into
//! structure-of-arrays form, then the unit primary rays, the intersections, the interpolated
//! normals and the hit points are computed on eight lanes with the same operations in the same
//! order as the scalar code and the ray tracer (plain `+ − × ÷ √`, no fused multiply-add; only
//! the ray's divisions by the image size are products with reciprocals), so the points are the
//! tracer's to within a few ulp.
//!
//! The common case — eight samples of smooth, untextured triangles of one material — stays on
//! the fast path; texture lookups, Gouraud colours and degenerate normals are finished per lane.

mod finish;
mod gather;

use crate::scene_data::SceneData;
use crate::shade8::{Geom8, Mat8, Points8};
use crate::simd::{LaneMask, Lanes, LANES, V3};
use crate::view::View;
use finish::{finish, Barycentrics, Group};
use gather::{gather, lanes_of, Gathered, Kind};
use glam::Vec3;
use std::ops::{Add, Neg, Sub};

/// Eight lit points, and for lanes not to light their final colour.
pub struct Surfaces8<V: Lanes> {
    /// Geometry of the lanes.
    pub geom: Geom8<V>,
    /// Materials of the lanes.
    pub mat: Mat8<V>,
    /// The lanes to light.
    pub lit: [bool; LANES],
    /// The colour of the other lanes (background, Gouraud colour).
    pub fixed: [Vec3; LANES],
}

/// The points of samples `(i0 + k, j)` for the `n ≤ 8` ids `ids`.
#[inline(always)]
pub fn surfaces8<V: Lanes>(
    data: &SceneData,
    view: &View,
    gouraud: &[Vec3],
    ids: &[u32],
    i0: u32,
    j: u32,
) -> Surfaces8<V> {
    let n = ids.len().min(LANES);
    let mut fixed = [data.scene.settings.background; LANES];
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
    // Unit primary rays as `CameraRays::direction` computes them, with its divisions by the
    // image size and the grid replaced by products with reciprocals (a last-bit difference).
    let r = &view.rays;
    let xs: [f32; LANES] = std::array::from_fn(|l| {
        let (x, _) = view.image_point(i0 + l as u32, j);
        x
    });
    let x = V::load(&xs);
    let (_, y) = view.image_point(i0, j);
    let sx = (x * V::splat(2.0 / r.width) - V::splat(1.0))
        * V::splat(r.tan_half_fov)
        * V::splat(r.aspect);
    let sy = V::splat((1.0 - 2.0 * y / r.height) * r.tan_half_fov);
    let dir = V3::splat(r.forward)
        .add(V3::splat(r.right).scale(sx))
        .add(V3::splat(r.up).scale(sy));
    let d = dir.scale(V::splat(1.0) / dir.dot(dir).sqrt());
    let eye = V3::<V>::splat(r.eye);
    let p0 = lanes_of::<V>(&g.p0);
    let zero = V::splat(0.0);
    // Triangles: Möller–Trumbore in the tracer's order.
    let e1 = lanes_of::<V>(&g.p1).sub(p0);
    let e2 = lanes_of::<V>(&g.p2).sub(p0);
    let pvec = cross(d, e2);
    let det = e1.dot(pvec);
    let inv = V::splat(1.0) / det;
    let tvec = eye.sub(p0);
    let u = tvec.dot(pvec) * inv;
    let qvec = cross(tvec, e1);
    let v = d.dot(qvec) * inv;
    let mut t = e2.dot(qvec) * inv;
    let w = V::splat(1.0) - u - v;
    let n0 = lanes_of::<V>(&g.n0);
    let mut normal = n0
        .scale(w)
        .add(lanes_of::<V>(&g.n1).scale(u))
        .add(lanes_of::<V>(&g.n2).scale(v));
    if any_flat {
        normal = V3::select(is(Kind::Flat), cross(e1, e2), normal);
    }
    if any_analytic {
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
    let unit = normal.scale(V::splat(1.0) / len2.sqrt());
    let view_dir = d.neg();
    // A zero or non-finite normal (degenerate triangle, hit at a centre) or a triangle seen
    // exactly edge-on (det = 0, only snapping made it cover a sample) takes the slow path.
    let tri = is(Kind::Smooth) | is(Kind::Flat) | is(Kind::Gouraud);
    let bad = !len2.gt(zero) | !(len2 * zero).eq(zero) | (det.eq(zero) & tri);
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
    }
}

/// The lanes of one colour field of eight materials.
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

/// glam's cross product order on lanes.
#[inline(always)]
fn cross<V: Lanes>(a: V3<V>, b: V3<V>) -> V3<V> {
    V3 {
        x: a.y * b.z - b.y * a.z,
        y: a.z * b.x - b.z * a.x,
        z: a.x * b.y - b.x * a.y,
    }
}
