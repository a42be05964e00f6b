//! The shading points of eight samples at once: the SIMD form of [`crate::surface`]. Each lane's
//! primitive data (triangle vertices and normals, sphere centre, plane) is gathered into
//! structure-of-arrays form, then the unit primary rays, the intersections, the interpolated
//! normals and the hit points are computed on eight lanes with the same operations in the same
//! order as the scalar code (plain `+ − × ÷ √`, no fused multiply-add), which is also the ray
//! tracer's order, so the points are the tracer's to the last bit wherever its code agrees.
//!
//! The common case — eight samples of smooth, untextured triangles of one material — stays on
//! the fast path; texture lookups, Gouraud colours and degenerate normals are finished per lane.

use crate::scene_data::{
    Primitive, SceneData, INFO_MATERIAL_MASK, INFO_MODE_SHIFT, INFO_TEXTURED, INFO_TWO_SIDED,
    MODE_FLAT, MODE_GOURAUD, MODE_PHONG,
};
use crate::shade8::{Geom8, Mat8, Points8};
use crate::simd::{LaneMask, Lanes, LANES, V3};
use crate::view::View;
use glam::{Vec2, Vec3};

/// What each lane holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
enum Kind {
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

/// Per-lane inputs, kept between groups (lanes not written this time hold stale but finite
/// values, which are computed on and discarded).
#[derive(Clone, Debug, Default)]
pub struct Gather {
    kind: [Kind; LANES],
    /// Triangle vertex 0, sphere centre or plane point.
    p0: [[f32; LANES]; 3],
    p1: [[f32; LANES]; 3],
    p2: [[f32; LANES]; 3],
    /// Vertex normals (`n0` holds a plane's normal).
    n0: [[f32; LANES]; 3],
    n1: [[f32; LANES]; 3],
    n2: [[f32; LANES]; 3],
    /// Sphere radius squared.
    r2: [f32; LANES],
    /// Triangle index or the material, per lane, for the finishing steps.
    prim: [u32; LANES],
    material: [u32; LANES],
    /// Per-lane materials when the group has more than one.
    mats: Points8,
}

#[inline(always)]
fn put3(dst: &mut [[f32; LANES]; 3], lane: usize, v: Vec3) {
    dst[0][lane] = v.x;
    dst[1][lane] = v.y;
    dst[2][lane] = v.z;
}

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
    g: &mut Gather,
) -> Surfaces8<V> {
    let n = ids.len().min(LANES);
    let mut fixed = [data.scene.settings.background; LANES];
    let mut two_sided = [false; LANES];
    let (mut any_flat, mut any_analytic, mut any_special) = (false, false, false);
    let mut uniform: Option<u32> = None;
    let mut mixed = false;
    for lane in 0..LANES {
        g.kind[lane] = Kind::Empty;
        if lane >= n {
            continue;
        }
        let Some(prim) = data.primitive(ids[lane]) else {
            continue;
        };
        let material = match prim {
            Primitive::Triangle(t) => {
                let tri = data.triangles[t as usize];
                let info = data.triangle_info[t as usize];
                for (dst, k) in [(&mut g.p0, 0), (&mut g.p1, 1), (&mut g.p2, 2)] {
                    put3(dst, lane, data.positions[tri[k] as usize]);
                }
                g.prim[lane] = t;
                g.kind[lane] = match info >> INFO_MODE_SHIFT {
                    MODE_PHONG => {
                        for (dst, k) in [(&mut g.n0, 0), (&mut g.n1, 1), (&mut g.n2, 2)] {
                            put3(dst, lane, data.normals[tri[k] as usize]);
                        }
                        Kind::Smooth
                    }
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
                two_sided[lane] = info & INFO_TWO_SIDED != 0;
                info & INFO_MATERIAL_MASK
            }
            Primitive::Sphere(k) => {
                let s = &data.spheres[k as usize];
                put3(&mut g.p0, lane, s.center);
                g.r2[lane] = s.radius * s.radius;
                g.kind[lane] = Kind::Sphere;
                two_sided[lane] = s.two_sided;
                any_analytic = true;
                s.material
            }
            Primitive::Plane(k) => {
                let p = &data.planes[k as usize];
                put3(&mut g.p0, lane, p.point);
                put3(&mut g.n0, lane, p.normal);
                g.kind[lane] = Kind::Plane;
                two_sided[lane] = p.two_sided;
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
    let is = |k: Kind| V::Mask::from_bools(std::array::from_fn(|l| g.kind[l] == k));
    // Unit primary rays exactly as `CameraRays::direction` computes them.
    let r = &view.rays;
    let xs: [f32; LANES] = std::array::from_fn(|l| (i0 + l as u32) as f32 + 0.5);
    let x = V::load(&xs) / V::splat(view.grid.a as f32);
    let y = V::splat((j as f32 + 0.5) / view.grid.b as f32);
    let sx = (V::splat(2.0) * x / V::splat(r.width) - V::splat(1.0))
        * V::splat(r.tan_half_fov)
        * V::splat(r.aspect);
    let sy = (V::splat(1.0) - V::splat(2.0) * y / V::splat(r.height)) * V::splat(r.tan_half_fov);
    let dir = V3::splat(r.forward)
        .add(V3::splat(r.right).scale(sx))
        .add(V3::splat(r.up).scale(sy));
    let d = dir.scale(V::splat(1.0) / dir.dot(dir).sqrt());
    let eye = V3::<V>::splat(r.eye);
    let p0 = V3::<V>::load(&g.p0);
    let zero = V::splat(0.0);
    // Triangles: Möller–Trumbore in the tracer's order.
    let e1 = V3::<V>::load(&g.p1).sub(p0);
    let e2 = V3::<V>::load(&g.p2).sub(p0);
    let pvec = cross(d, e2);
    let det = e1.dot(pvec);
    let inv = V::splat(1.0) / det;
    let tvec = eye.sub(p0);
    let u = tvec.dot(pvec) * inv;
    let qvec = cross(tvec, e1);
    let v = d.dot(qvec) * inv;
    let mut t = e2.dot(qvec) * inv;
    let w = V::splat(1.0) - u - v;
    let mut normal = V3::<V>::load(&g.n0)
        .scale(w)
        .add(V3::<V>::load(&g.n1).scale(u))
        .add(V3::<V>::load(&g.n2).scale(v));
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
        let pn = V3::<V>::load(&g.n0);
        let tp = p0.sub(eye).dot(pn) / d.dot(pn);
        t = V::select(sphere, ts, V::select(plane, tp, t));
        let hit = eye.add(d.scale(t));
        normal = V3::select(sphere, hit.sub(p0), V3::select(plane, pn, normal));
    }
    let position = eye.add(d.scale(t));
    let len2 = normal.dot(normal);
    let mut unit = normal.scale(V::splat(1.0) / len2.sqrt());
    let view_dir = d.neg();
    // A zero or non-finite normal (degenerate triangle, hit at a centre) or a triangle seen
    // exactly edge-on (det = 0, only snapping made it cover a sample) takes the slow path.
    let tri = is(Kind::Smooth) | is(Kind::Flat) | is(Kind::Gouraud);
    let bad = !len2.gt(zero) | !(len2 * zero).eq(zero) | (det.eq(zero) & tri);
    let bad = bad.to_bools();
    let mut lit: [bool; LANES] = std::array::from_fn(|l| g.kind[l] != Kind::Empty);
    let mut mat = match (uniform, mixed) {
        (Some(m), false) => Mat8::splat(&data.shading_materials[m as usize]),
        (None, _) => Mat8::splat(&phong_model::ShadingMaterial::default()),
        _ => {
            for lane in 0..n {
                if g.kind[lane] != Kind::Empty {
                    let m = &data.shading_materials[g.material[lane] as usize];
                    put_material(&mut g.mats, lane, m);
                }
            }
            g.mats.material::<V>()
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
            ..g.mats
        };
        if !mixed {
            if let Some(m) = uniform {
                for lane in 0..LANES {
                    put_material(&mut pts, lane, &data.shading_materials[m as usize]);
                }
            }
        }
        let (u, v, w) = (u.to_array(), v.to_array(), w.to_array());
        for lane in 0..n {
            let kind = g.kind[lane];
            if kind == Kind::Empty {
                continue;
            }
            let is_tri = matches!(kind, Kind::Smooth | Kind::Flat | Kind::Gouraud);
            if bad[lane] {
                finish_scalar(data, view, gouraud, ids[lane], i0 + lane as u32, j, lane, &mut pts, &mut lit, &mut fixed);
                continue;
            }
            if !is_tri {
                continue;
            }
            let t = g.prim[lane];
            if kind == Kind::Gouraud {
                let mesh = &data.meshes[data.triangle_meshes[t as usize] as usize];
                let local = (t - mesh.first_triangle) as usize;
                let [c0, c1, c2] = mesh.gouraud_corners[local].map(|s| gouraud[s as usize]);
                fixed[lane] = c0 * w[lane] + c1 * u[lane] + c2 * v[lane];
                lit[lane] = false;
            } else if data.triangle_info[t as usize] & INFO_TEXTURED != 0 {
                let tri = data.triangles[t as usize];
                let [t0, t1, t2] = tri.map(|k| data.uvs[k as usize]);
                let uv: Vec2 = t0 * w[lane] + t1 * u[lane] + t2 * v[lane];
                let m = g.material[lane] as usize;
                put_material(&mut pts, lane, &data.scene.materials[m].at(uv));
            }
        }
        unit = V3::load(&pts.normal);
        mat = pts.material::<V>();
        return Surfaces8 {
            geom: Geom8 {
                p: V3::load(&pts.position),
                n: unit,
                v: V3::load(&pts.view),
                two_sided: V::Mask::from_bools(pts.two_sided),
            },
            mat,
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

#[inline(always)]
fn lanes3<V: Lanes>(v: V3<V>) -> [[f32; LANES]; 3] {
    [v.x.to_array(), v.y.to_array(), v.z.to_array()]
}

#[inline(always)]
fn put_material(pts: &mut Points8, lane: usize, m: &phong_model::ShadingMaterial) {
    put3(&mut pts.ambient, lane, m.ambient);
    put3(&mut pts.diffuse, lane, m.diffuse);
    put3(&mut pts.specular, lane, m.specular);
    put3(&mut pts.emission, lane, m.emission);
    pts.shininess[lane] = m.shininess;
}

/// A lane done by the scalar [`crate::surface::surface`].
#[allow(clippy::too_many_arguments)]
#[cold]
fn finish_scalar(
    data: &SceneData,
    view: &View,
    gouraud: &[Vec3],
    id: u32,
    i: u32,
    j: u32,
    lane: usize,
    pts: &mut Points8,
    lit: &mut [bool; LANES],
    fixed: &mut [Vec3; LANES],
) {
    lit[lane] = false;
    match crate::surface::surface(data, view, gouraud, id, i, j) {
        crate::surface::Surface::Background => {}
        crate::surface::Surface::Color(c) => fixed[lane] = c,
        crate::surface::Surface::Lit(p) => {
            put3(&mut pts.position, lane, p.position);
            put3(&mut pts.normal, lane, p.normal);
            put3(&mut pts.view, lane, p.view);
            put_material(pts, lane, &p.material);
            pts.two_sided[lane] = p.two_sided;
            lit[lane] = true;
        }
    }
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
