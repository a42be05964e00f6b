//! The shading point behind a sample, rebuilt from the primitive id that the visibility pass
//! left there: the unit primary ray of the sample (the tracer's ray) is intersected with that
//! primitive exactly, so position, normal and view vector are the tracer's, up to rounding.
//!
//! For a triangle the ray's barycentric coordinates (Möller–Trumbore) interpolate normals,
//! texture coordinates and Gouraud colours, which is perspective-correct by construction.
//! `Flat` meshes use the face normal; `Gouraud` ones the colours computed at their vertices.
//!
//! Normal maps ([`phong_model::NormalMap`]) apply where the mesh has tangents and texture
//! coordinates, as in the tracer: the tangent is interpolated like the normal (the first
//! corner's handedness stands for the triangle) and [`phong_model::perturb_normal`] tilts the
//! interpolated normal — or, for `Flat` meshes (and meshes without normals), the face normal,
//! which is what the tracer perturbs for a mesh without normals. `Gouraud` meshes ignore
//! normal maps: they are lit at the vertices, where a per-pixel map has no meaning (as in
//! fixed-function GL).

use crate::scene_data::{MeshInfo, Primitive, SceneData};
use crate::view::View;
use glam::{Vec2, Vec3};
use phong_model::{ShadingMaterial, ShadingMode};

/// What a sample shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Surface {
    /// Nothing: the background.
    Background,
    /// A colour already computed (a Gouraud-shaded triangle).
    Color(Vec3),
    /// A point for the lighting formula.
    Lit(LitPoint),
}

/// A point for the formula: geometry and material.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LitPoint {
    /// World position.
    pub position: Vec3,
    /// Unit surface normal (not yet turned towards the viewer).
    pub normal: Vec3,
    /// Unit vector towards the eye.
    pub view: Vec3,
    /// Two-sided lighting.
    pub two_sided: bool,
    /// The material at the point (texture maps applied).
    pub material: ShadingMaterial,
}

/// Barycentric coordinates `(t, u, v)` of the ray `o + t·d` on triangle `(p0, p1, p2)`: the hit
/// is `p0 + u·(p1 − p0) + v·(p2 − p0)`. `None` for a ray parallel to the triangle.
#[inline]
pub fn ray_triangle(o: Vec3, d: Vec3, p0: Vec3, p1: Vec3, p2: Vec3) -> Option<(f32, f32, f32)> {
    let e1 = p1 - p0;
    let e2 = p2 - p0;
    let pvec = d.cross(e2);
    let det = e1.dot(pvec);
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let inv = 1.0 / det;
    let tvec = o - p0;
    let u = tvec.dot(pvec) * inv;
    let qvec = tvec.cross(e1);
    let v = d.dot(qvec) * inv;
    let t = e2.dot(qvec) * inv;
    Some((t, u, v))
}

/// The ray parameter of `o + t·d` on a sphere: the nearer root if it is in front of `o`, else
/// the farther (the eye inside the sphere sees its far side). This is the numerically stable
/// form the ray tracer uses — the closest point of the line to the centre decides the
/// discriminant, and `q = b + sign(b)·√…` never cancels — so both back ends find the same
/// point; a ray that only grazes (rounding) gets the tangent point.
#[inline]
pub fn ray_sphere(o: Vec3, d: Vec3, center: Vec3, r2: f32) -> f32 {
    let f = o - center;
    let a = d.dot(d);
    let b = -f.dot(d);
    let g = f + d * (b / a);
    let disc = (r2 - g.dot(g)).max(0.0);
    let root = (a * disc).sqrt();
    let q = b + root.copysign(b);
    let c0 = f.dot(f) - r2;
    let t0 = c0 / q;
    let t1 = q / a;
    let (near, far) = (t0.min(t1), t0.max(t1));
    if near > 0.0 {
        near
    } else {
        far
    }
}

/// Whether the line `o + t·D` meets the sphere, and its parameter there (as [`ray_sphere`]);
/// `None` for a miss or a sphere wholly behind `o`.
#[inline]
pub fn ray_sphere_hit(o_minus_c: Vec3, d: Vec3, r2: f32, c0: f32) -> Option<f32> {
    let f = o_minus_c;
    let a = d.dot(d);
    let b = -f.dot(d);
    let g = f + d * (b / a);
    let disc = r2 - g.dot(g);
    if disc.is_nan() || disc < 0.0 {
        return None;
    }
    let root = (a * disc).sqrt();
    let q = b + root.copysign(b);
    let t0 = c0 / q;
    let t1 = q / a;
    let (near, far) = (t0.min(t1), t0.max(t1));
    let t = if near > 0.0 { near } else { far };
    (t > 0.0).then_some(t)
}

/// The surface sample `(i, j)` shows, given the primitive id there and this frame's Gouraud
/// vertex colours.
#[inline]
pub fn surface(
    data: &SceneData,
    view: &View,
    gouraud: &[Vec3],
    id: u32,
    i: u32,
    j: u32,
) -> Surface {
    let Some(prim) = data.primitive(id) else {
        return Surface::Background;
    };
    let eye = view.rays.eye;
    let d = view.unit_ray(i, j);
    let materials = &data.scene.materials;
    match prim {
        Primitive::Sphere(k) => {
            let s = &data.spheres[k as usize];
            let t = ray_sphere(eye, d, s.center, s.radius * s.radius);
            let p = eye + t * d;
            let n = (p - s.center).normalize_or(-d);
            Surface::Lit(LitPoint {
                position: p,
                normal: n,
                view: -d,
                two_sided: s.two_sided,
                material: materials[s.material as usize].untextured(),
            })
        }
        Primitive::Plane(k) => {
            let pl = &data.planes[k as usize];
            let t = (pl.point - eye).dot(pl.normal) / d.dot(pl.normal);
            Surface::Lit(LitPoint {
                position: eye + t * d,
                normal: pl.normal,
                view: -d,
                two_sided: pl.two_sided,
                material: materials[pl.material as usize].untextured(),
            })
        }
        Primitive::Triangle(t) => triangle_surface(data, gouraud, eye, d, t),
    }
}

fn triangle_surface(data: &SceneData, gouraud: &[Vec3], eye: Vec3, d: Vec3, t: u32) -> Surface {
    let tri = data.triangles[t as usize];
    let [p0, p1, p2] = tri.map(|k| data.positions[k as usize]);
    let (position, u, v) = match ray_triangle(eye, d, p0, p1, p2) {
        Some((tt, u, v)) => (eye + tt * d, u, v),
        // Seen exactly edge-on (only snapping made it cover a sample): use its centroid.
        None => ((p0 + p1 + p2) / 3.0, 1.0 / 3.0, 1.0 / 3.0),
    };
    let w = 1.0 - u - v;
    let mesh = &data.meshes[data.triangle_meshes[t as usize] as usize];
    if mesh.shading == ShadingMode::Gouraud {
        let local = (t - mesh.first_triangle) as usize;
        let [c0, c1, c2] = mesh.gouraud_corners[local].map(|s| gouraud[s as usize]);
        return Surface::Color(c0 * w + c1 * u + c2 * v);
    }
    let face = (p1 - p0).cross(p2 - p0).normalize_or(-d);
    let normal = match mesh.shading {
        ShadingMode::Flat => face,
        _ => {
            let [n0, n1, n2] = tri.map(|k| data.normals[k as usize]);
            (n0 * w + n1 * u + n2 * v).normalize_or(face)
        }
    };
    let m = data.triangle_materials[t as usize] as usize;
    let (material, normal) = if data.textured[m] && mesh.has_uvs {
        let [t0, t1, t2] = tri.map(|k| data.uvs[k as usize]);
        let uv: Vec2 = t0 * w + t1 * u + t2 * v;
        let normal = normal_mapped(data, mesh, t, normal, [w, u, v], uv);
        (data.scene.materials[m].at(uv), normal)
    } else {
        (data.scene.materials[m].untextured(), normal)
    };
    Surface::Lit(LitPoint {
        position,
        normal,
        view: -d,
        two_sided: mesh.two_sided,
        material,
    })
}

/// The shading normal of triangle `t` (of `mesh`) at barycentric weights `[w, u, v]` (of
/// vertices 0, 1, 2) and texture coordinate `uv`, for the unit normal `normal` there: `normal`
/// perturbed by the material's normal map where the mesh has tangents and texture coordinates
/// and is not Gouraud-shaded, else `normal` unchanged (the tracer's rule, see the module
/// documentation).
#[inline]
pub fn normal_mapped(
    data: &SceneData,
    mesh: &MeshInfo,
    t: u32,
    normal: Vec3,
    [w, u, v]: [f32; 3],
    uv: Vec2,
) -> Vec3 {
    let m = data.triangle_materials[t as usize] as usize;
    let Some(map) = data.scene.materials[m].normal_map.as_ref() else {
        return normal;
    };
    if !(mesh.has_tangents && mesh.has_uvs) || mesh.shading == ShadingMode::Gouraud {
        return normal;
    }
    let [a, b, c] = data.triangles[t as usize].map(|k| data.tangents[k as usize]);
    let tangent = a * w + b * u + c * v;
    map.apply(normal, tangent.truncate().extend(a.w), uv)
}
