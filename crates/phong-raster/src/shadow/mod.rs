//! Shadows for the rasterizer (off unless the scene asks: `scene.shadows(false)`): a shadow map
//! per directional light (orthographic, fitted to the bounds of the scene's bounded objects), per
//! spot light (a perspective frustum over its cone, or a cube map for cones wider than 60°) and a
//! cube map of six 90° frusta per point light, filtered with bilinear percentage-closer
//! filtering and offset along the normal against self-shadowing. Planes are infinite and are not
//! in the maps: whether a plane lies between a point and a light is decided exactly, per point.
//!
//! How this differs from the tracer's shadow rays, which are exact and hard:
//! - shadow edges are soft over about one texel of the map (PCF) instead of sharp, and are
//!   placed to within a texel: the maps' resolution (below) sets how far the two back ends'
//!   shadow boundaries may lie apart on screen;
//! - the normal offset and depth bias (1.5 and 1 texel) let a little light through where an
//!   occluder touches the receiver (contact shadows start about a texel late), and thin
//!   occluders closer than the bias to a receiver cast nothing;
//! - a shadow is fractional (`V_j` in [0, 1]) at its edge, where the tracer's is 0 or 1.
//!
//! The maps depend on the scene only, not the camera: they are built on the first frame with
//! shadows after `new`/`set_scene` and reused by later frames.

pub mod map;
pub mod projection;

use crate::scene_data::SceneData;
use crate::shade8::Geom8;
use crate::simd::{LaneMask, Lanes, LANES, V3};
use glam::Vec3;
use map::Map;
use phong_model::Light;
use projection::{basis, Projection};
use rayon::prelude::*;

/// Side of a directional or spot light's map, before the memory cap.
pub const MAP_SIZE: u32 = 2048;
/// Side of each cube-map face, before the memory cap.
pub const CUBE_FACE_SIZE: u32 = 1024;
/// The most texels all maps of a scene may hold together (4 bytes each): sides are halved
/// until they fit.
pub const MAX_TEXELS: u64 = 32 << 20;
/// The smallest side a map is ever given.
const MIN_SIZE: u32 = 64;
/// Spot cones wider than this half-angle get a cube map (a single frustum would be too wide).
const MAX_SPOT_FRUSTUM_DEGREES: f32 = 60.0;
/// Texels of margin each frustum gets beyond its nominal field, so the filter's taps near an
/// edge (of a cone, or of a cube face) still land inside the map.
const EDGE_TEXELS: f32 = 2.0;
/// The near distance of a light's frusta, as a fraction of the scene's extent.
const NEAR_FRACTION: f32 = 1e-4;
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

/// What a shadow map of a light will be, before it is rendered.
enum Plan {
    None,
    Single(Projection),
    Cube(Vec3),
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

/// The cube faces' axes, in [`LightMaps::Cube`] order.
const CUBE_AXES: [Vec3; 6] = [
    Vec3::X,
    Vec3::NEG_X,
    Vec3::Y,
    Vec3::NEG_Y,
    Vec3::Z,
    Vec3::NEG_Z,
];

impl ShadowMaps {
    /// Renders every light's maps for `data`.
    pub fn build(data: &SceneData) -> ShadowMaps {
        let bounds = data.bounds;
        let extent = bounds.map_or(1.0, |(lo, hi)| (hi - lo).length().max(f32::MIN_POSITIVE));
        let znear = extent * NEAR_FRACTION;
        let plans: Vec<Plan> = data
            .scene
            .lights
            .iter()
            .map(|l| plan(l, bounds, znear))
            .collect();
        let singles = plans
            .iter()
            .filter(|p| matches!(p, Plan::Single(_)))
            .count() as u64;
        let cubes = plans.iter().filter(|p| matches!(p, Plan::Cube(_))).count() as u64;
        let (mut single, mut face) = (MAP_SIZE, CUBE_FACE_SIZE);
        let texels = |s: u32, f: u32| singles * (s as u64).pow(2) + cubes * 6 * (f as u64).pow(2);
        while texels(single, face) > MAX_TEXELS && single.max(face) > MIN_SIZE {
            single = (single / 2).max(MIN_SIZE);
            face = (face / 2).max(MIN_SIZE);
        }
        let lights = plans
            .into_par_iter()
            .map(|p| match p {
                Plan::None => LightMaps::None,
                Plan::Single(proj) => {
                    LightMaps::Single(Map::render(data, fit(proj, single), single))
                }
                Plan::Cube(position) => {
                    let faces: Vec<Map> = CUBE_AXES
                        .par_iter()
                        .map(|&f| {
                            let (s, u) = basis(f);
                            let tan_half = 1.0 + 2.0 * EDGE_TEXELS / face as f32;
                            let proj = Projection::Persp {
                                eye: position,
                                s,
                                u,
                                f,
                                tan_half,
                                znear,
                            };
                            Map::render(data, proj, face)
                        })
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

/// The kind of map a light gets.
fn plan(light: &Light, bounds: Option<(Vec3, Vec3)>, znear: f32) -> Plan {
    let Some((lo, hi)) = bounds else {
        return Plan::None;
    };
    match light {
        Light::Ambient(_) => Plan::None,
        Light::Point(p) => Plan::Cube(p.position),
        Light::Spot(s) => {
            let cutoff = s.cone.cos_cutoff.clamp(-1.0, 1.0).acos();
            if cutoff > MAX_SPOT_FRUSTUM_DEGREES.to_radians() {
                return Plan::Cube(s.position);
            }
            let (su, u) = basis(s.direction);
            Plan::Single(Projection::Persp {
                eye: s.position,
                s: su,
                u,
                f: s.direction,
                tan_half: cutoff.tan(),
                znear,
            })
        }
        Light::Directional(d) => {
            let f = d.direction;
            let (s, u) = basis(f);
            let mut min = Vec3::splat(f32::INFINITY);
            let mut max = Vec3::splat(f32::NEG_INFINITY);
            for k in 0..8 {
                let c = Vec3::new(
                    if k & 1 == 0 { lo.x } else { hi.x },
                    if k & 2 == 0 { lo.y } else { hi.y },
                    if k & 4 == 0 { lo.z } else { hi.z },
                );
                let v = Vec3::new(c.dot(s), c.dot(u), c.dot(f));
                min = min.min(v);
                max = max.max(v);
            }
            // The origin is the map's top-left corner at the near side of the bounds; `scale`
            // is filled in by `fit` once the size is known.
            let side = (max.x - min.x).max(max.y - min.y).max(f32::MIN_POSITIVE);
            Plan::Single(Projection::Ortho {
                origin: min.x * s + max.y * u + min.z * f,
                s,
                u,
                f,
                scale: 1.0 / side,
            })
        }
    }
}

/// Completes a plan's projection for a `size`-texel map: the orthographic scale (with a margin
/// of [`EDGE_TEXELS`] each side) and the spot frustum's margin.
fn fit(proj: Projection, size: u32) -> Projection {
    let inner = size as f32 - 2.0 * EDGE_TEXELS;
    match proj {
        Projection::Ortho {
            origin,
            s,
            u,
            f,
            scale,
        } => {
            // `scale` holds 1/side here: side world units over `inner` texels.
            let scale = scale * inner;
            let margin = EDGE_TEXELS / scale;
            Projection::Ortho {
                origin: origin - margin * s + margin * u - margin * f,
                s,
                u,
                f,
                scale,
            }
        }
        Projection::Persp {
            eye,
            s,
            u,
            f,
            tan_half,
            znear,
        } => Projection::Persp {
            eye,
            s,
            u,
            f,
            tan_half: tan_half * size as f32 / inner,
            znear,
        },
    }
}
