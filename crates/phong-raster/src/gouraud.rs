//! Gouraud shading: the model evaluated once per vertex (and material) with the normative
//! scalar [`phong_model::shade_masked()`] (the scene's [`phong_model::TermMask`]), and the colours interpolated across each triangle by the
//! shading pass ([`crate::surface`]). The view vector is the vertex's own, towards the eye, and
//! a textured material is sampled at the vertex's texture coordinate, so texture detail
//! between vertices is lost, as in classic per-vertex lighting.

use crate::scene_data::SceneData;
use glam::Vec3;
use phong_model::{shade_masked, LightSample, SurfacePoint};
use rayon::prelude::*;

/// Vertices lit per parallel task.
const SLOTS_PER_TASK: usize = 4096;

/// Computes the colour of every Gouraud slot of `data` seen from `eye` into `out`.
/// `visible(j, p, n, sample)` is the shadow test of light `j` at point `p` with normal `n`.
pub fn vertex_colors(
    data: &SceneData,
    eye: Vec3,
    visible: &(dyn Fn(usize, Vec3, Vec3, &LightSample) -> bool + Sync),
    out: &mut Vec<Vec3>,
) {
    let scene = &data.scene;
    out.resize(data.gouraud_slots.len(), Vec3::ZERO);
    out.par_chunks_mut(SLOTS_PER_TASK)
        .zip(data.gouraud_slots.par_chunks(SLOTS_PER_TASK))
        .for_each(|(colors, slots)| {
            for (c, slot) in colors.iter_mut().zip(slots) {
                let v = slot.vertex as usize;
                let p = data.positions[v];
                let view = (eye - p).normalize_or(Vec3::Z);
                let normal = data.normals[v].normalize_or(view);
                let m = &scene.materials[slot.material as usize];
                let material = if m.has_maps() && slot.has_uvs {
                    m.at(data.uvs[v])
                } else {
                    m.untextured()
                };
                let point = SurfacePoint {
                    position: p,
                    normal,
                    view,
                    two_sided: slot.two_sided,
                };
                let (n, _) = point.facing_normal();
                *c = shade_masked(
                    &point,
                    &material,
                    &scene.lights,
                    scene.settings.specular,
                    &scene.settings.terms,
                    &mut |j, s| visible(j, p, n, s),
                );
            }
        });
}
