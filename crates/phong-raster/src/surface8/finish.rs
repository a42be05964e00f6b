//! The per-lane finishing of [`super::surfaces8`] for the rare lanes the vector code leaves
//! open: Gouraud colours, texture lookups (and normal maps), and degenerate geometry (which falls back to the
//! scalar [`crate::surface::surface`]).

use super::gather::{Kind, Refs};
use crate::scene_data::{SceneData, INFO_TEXTURED};
use crate::shade8::Points8;
use crate::simd::LANES;
use crate::view::View;
use glam::{Vec2, Vec3};
use phong_model::SurfacePoint;

/// The lanes' barycentric coordinates `(u, v, w)` of their triangles.
pub(super) struct Barycentrics {
    /// Weight of vertex 1.
    pub u: [f32; LANES],
    /// Weight of vertex 2.
    pub v: [f32; LANES],
    /// Weight of vertex 0.
    pub w: [f32; LANES],
}

/// What the finishing needs to know about one group.
pub(super) struct Group<'a, 'b> {
    /// The scene.
    pub data: &'a SceneData,
    /// The frame's camera.
    pub view: &'a View,
    /// This frame's Gouraud vertex colours.
    pub gouraud: &'a [Vec3],
    /// The lanes' ids.
    pub ids: &'b [u32],
    /// The first lane's sample column.
    pub i0: u32,
    /// The sample row.
    pub j: u32,
}

/// Fixes the lanes that need it in `pts`, `lit` and `fixed`.
pub(super) fn finish(
    grp: &Group,
    g: &Refs,
    bad: &[bool; LANES],
    bary: &Barycentrics,
    pts: &mut Points8,
    lit: &mut [bool; LANES],
    fixed: &mut [Vec3; LANES],
) {
    let data = grp.data;
    let (u, v, w) = (&bary.u, &bary.v, &bary.w);
    for lane in 0..grp.ids.len().min(LANES) {
        let kind = g.kind[lane];
        if kind == Kind::Empty {
            continue;
        }
        let is_tri = matches!(kind, Kind::Smooth | Kind::Flat | Kind::Gouraud);
        if bad[lane] {
            finish_scalar(grp, lane, pts, lit, fixed);
            continue;
        }
        if !is_tri {
            continue;
        }
        let t = g.prim[lane];
        if kind == Kind::Gouraud {
            let mesh = &data.meshes[data.triangle_meshes[t as usize] as usize];
            let local = (t - mesh.first_triangle) as usize;
            let [c0, c1, c2] = mesh.gouraud_corners[local].map(|s| grp.gouraud[s as usize]);
            fixed[lane] = c0 * w[lane] + c1 * u[lane] + c2 * v[lane];
            lit[lane] = false;
        } else if data.triangle_info[t as usize] & INFO_TEXTURED != 0 {
            let tri = data.triangles[t as usize];
            let [t0, t1, t2] = tri.map(|k| data.uvs[k as usize]);
            let uv: Vec2 = t0 * w[lane] + t1 * u[lane] + t2 * v[lane];
            let m = g.material[lane] as usize;
            pts.set_material(lane, &data.scene.materials[m].at(uv));
            if data.scene.materials[m].normal_map.is_some() {
                let mesh = &data.meshes[data.triangle_meshes[t as usize] as usize];
                let n = Vec3::new(
                    pts.normal[0][lane],
                    pts.normal[1][lane],
                    pts.normal[2][lane],
                );
                let weights = [w[lane], u[lane], v[lane]];
                let n = crate::surface::normal_mapped(data, mesh, t, n, weights, uv);
                pts.set_normal(lane, n);
            }
        }
    }
}

/// A lane done by the scalar [`crate::surface::surface`].
#[cold]
fn finish_scalar(
    grp: &Group,
    lane: usize,
    pts: &mut Points8,
    lit: &mut [bool; LANES],
    fixed: &mut [Vec3; LANES],
) {
    lit[lane] = false;
    let (i, j) = (grp.i0 + lane as u32, grp.j);
    match crate::surface::surface(grp.data, grp.view, grp.gouraud, grp.ids[lane], i, j) {
        crate::surface::Surface::Background => {}
        crate::surface::Surface::Color(c) => fixed[lane] = c,
        crate::surface::Surface::Lit(p) => {
            let point = SurfacePoint {
                position: p.position,
                normal: p.normal,
                view: p.view,
                two_sided: p.two_sided,
            };
            pts.set_lane(lane, &point, &p.material);
            lit[lane] = true;
        }
    }
}
