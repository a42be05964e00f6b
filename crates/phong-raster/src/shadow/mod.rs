//! Shadows for the rasterizer (off unless the scene asks: `scene.shadows(false)`): a shadow map
//! per directional light (orthographic, fitted to the bounds of the scene's bounded objects), per
//! spot light (a perspective frustum over its cone, or a cube map for cones wider than 60°) and a
//! cube map of six 90° frusta per point light, filtered with bilinear percentage-closer
//! filtering and offset along the normal against self-shadowing. Planes are infinite and are not
//! in the maps: whether a plane lies between a point and a light is decided exactly, per point.
//!
//! How this differs from the tracer's shadow rays, which are exact and hard:
//! - shadow edges are soft over about one texel of the map (PCF) instead of sharp, and are
//!   placed to within a texel: the maps' resolution sets how far the two back ends'
//!   shadow boundaries may lie apart on screen;
//! - the normal offset and depth bias (1.5 and 1 texel) let a little light through where an
//!   occluder touches the receiver (contact shadows start about a texel late), and thin
//!   occluders closer than the bias to a receiver cast nothing;
//! - a shadow is fractional (`V_j` in [0, 1]) at its edge, where the tracer's is 0 or 1.
//!
//! Which maps there are, their sizes and projections are the plan both rasterizing back ends
//! share ([`phong_model::raster_plan`]); this module renders and filters them.
//! The maps depend on the scene only, not the camera: they are built on the first frame with
//! shadows after `new`/`set_scene` and reused by later frames.

pub mod map;

use crate::scene_data::SceneData;
use crate::shade8::Geom8;
use crate::simd::{LaneMask, Lanes, LANES, V3};
use glam::Vec3;
use map::Map;
use phong_model::raster_plan::{LightPlan, ShadowPlan};
use phong_model::Light;
use rayon::prelude::*;

/// Shadow-ray offset scale: points move `1e-4·max(1, |p|∞)` along the normal before the exact
/// plane test, as the tracer offsets its shadow rays.
const OFFSET_SCALE: f32 = 1e-4;

/// One light's maps.
#[derive(Clone, Debug)]
enum LightMaps {
    /// Ambient lights, or no bounded geometry: only planes can block.
    None,
    /// A directional light's or a spot light's single map.
    Single(Map),
    /// Six faces around `position`: +x, −x, +y, −y, +z, −z.
    Cube {
        position: Vec3,
        faces: Box<[Map; 6]>,
    },
}

/// The shadow maps of a scene.
#[derive(Clone, Debug)]
pub struct ShadowMaps {
    lights: Vec<LightMaps>,
    planes: Vec<(Vec3, Vec3)>,
    /// Every light's position or direction, for the plane test.
    sources: Vec<Source>,
}

#[derive(Clone, Copy, Debug)]
enum Source {
    None,
    At(Vec3),
    Towards(Vec3),
}

impl ShadowMaps {
    /// Renders every light's maps for `data`.
    pub fn build(data: &SceneData) -> ShadowMaps {
        let plan = ShadowPlan::for_lights(&data.scene.lights, data.bounds);
        let (single, face) = (plan.single_size, plan.face_size);
        let lights = plan
            .lights
            .into_par_iter()
            .map(|p| match p {
                LightPlan::None => LightMaps::None,
                LightPlan::Single(proj) => LightMaps::Single(Map::render(data, proj, single)),
                LightPlan::Cube { position, faces } => {
                    let faces: Vec<Map> = faces
                        .par_iter()
                        .map(|&proj| Map::render(data, proj, face))
                        .collect();
                    match <[Map; 6]>::try_from(faces) {
                        Ok(faces) => LightMaps::Cube {
                            position,
                            faces: Box::new(faces),
                        },
                        Err(_) => LightMaps::None,
                    }
                }
            })
            .collect();
        let sources = data
            .scene
            .lights
            .iter()
            .map(|l| match l {
                Light::Ambient(_) => Source::None,
                Light::Directional(d) => Source::Towards(-d.direction),
                Light::Point(p) => Source::At(p.position),
                Light::Spot(s) => Source::At(s.position),
            })
            .collect();
        ShadowMaps {
            lights,
            planes: data.planes.iter().map(|p| (p.point, p.normal)).collect(),
            sources,
        }
    }

    /// `V_j` of light `light` at `p` with the normal `n` turned towards the viewer, in [0, 1].
    pub fn visibility(&self, light: usize, p: Vec3, n: Vec3) -> f32 {
        let eps = OFFSET_SCALE * p.abs().max_element().max(1.0);
        let q = p + n * eps;
        let source = self.sources.get(light).copied().unwrap_or(Source::None);
        for &(point, normal) in &self.planes {
            let sq = (q - point).dot(normal);
            let blocked = match source {
                Source::None => false,
                Source::At(l) => sq * (l - point).dot(normal) < 0.0,
                Source::Towards(dir) => sq * dir.dot(normal) < 0.0,
            };
            if blocked {
                return 0.0;
            }
        }
        match self.lights.get(light) {
            None | Some(LightMaps::None) => 1.0,
            Some(LightMaps::Single(m)) => m.visibility(p, n),
            Some(LightMaps::Cube { position, faces }) => {
                let d = p - *position;
                let a = d.abs();
                let face = if a.x >= a.y && a.x >= a.z {
                    if d.x >= 0.0 {
                        0
                    } else {
                        1
                    }
                } else if a.y >= a.z {
                    if d.y >= 0.0 {
                        2
                    } else {
                        3
                    }
                } else if d.z >= 0.0 {
                    4
                } else {
                    5
                };
                faces[face].visibility(p, n)
            }
        }
    }

    /// [`ShadowMaps::visibility`] for the lanes of `mask` (others get 1).
    #[inline(always)]
    pub fn visibility_lanes<V: Lanes>(
        &self,
        light: usize,
        geom: &Geom8<V>,
        n: &V3<V>,
        _l: &V3<V>,
        mask: V::Mask,
    ) -> V {
        let m = mask.to_bools();
        let (px, py, pz) = (
            geom.p.x.to_array(),
            geom.p.y.to_array(),
            geom.p.z.to_array(),
        );
        let (nx, ny, nz) = (n.x.to_array(), n.y.to_array(), n.z.to_array());
        let mut out = [1.0f32; LANES];
        for k in 0..LANES {
            if m[k] {
                let p = Vec3::new(px[k], py[k], pz[k]);
                let nn = Vec3::new(nx[k], ny[k], nz[k]);
                out[k] = self.visibility(light, p, nn);
            }
        }
        V::load(&out)
    }
}
