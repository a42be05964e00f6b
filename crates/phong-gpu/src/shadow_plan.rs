//! Which shadow maps a scene gets and how each looks at it, computed on the CPU exactly as
//! phong-raster's `shadow/mod.rs` and `shadow/projection.rs` plan them (the same sizes, memory
//! cap, frusta, margins and near distance), so that both back ends sample the same maps: an
//! orthographic map per directional light fitted to the bounds of the bounded objects, a
//! frustum per spot light (a cube for cones wider than 60°) and a cube per point light.

use glam::{Mat4, Vec3, Vec4};
use phong_model::{Light, Scene};

/// Side of a directional or spot light's map, before the memory cap (phong-raster's `MAP_SIZE`).
pub const MAP_SIZE: u32 = 2048;
/// Side of each cube-map face, before the memory cap (`CUBE_FACE_SIZE`).
pub const CUBE_FACE_SIZE: u32 = 1024;
/// The most texels all maps of a scene may hold together: sides are halved until they fit.
pub const MAX_TEXELS: u64 = 32 << 20;
/// The smallest side a map is ever given.
const MIN_SIZE: u32 = 64;
/// Spot cones wider than this half-angle get a cube map.
const MAX_SPOT_FRUSTUM_DEGREES: f32 = 60.0;
/// Texels of margin each frustum gets beyond its nominal field (for the filter's taps).
const EDGE_TEXELS: f32 = 2.0;
/// The near distance of a light's frusta, as a fraction of the scene's extent.
const NEAR_FRACTION: f32 = 1e-4;
/// The orthographic depth range is this multiple of the bounds' depth (with margins), so that
/// every bounded surface stores a key well above 0, the "nothing here" value.
const ORTHO_RANGE_FACTOR: f32 = 2.0;

/// The cube faces' axes: +x, −x, +y, −y, +z, −z (the order the lookup picks them in).
pub const CUBE_AXES: [Vec3; 6] = [
    Vec3::X,
    Vec3::NEG_X,
    Vec3::Y,
    Vec3::NEG_Y,
    Vec3::Z,
    Vec3::NEG_Z,
];

/// A shadow map's projection (phong-raster's `Projection`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// Parallel rays along `f`; texel `(x, y)` is `((p − origin)·s, −(p − origin)·u)·scale`.
    Ortho {
        /// The corner of the map (texel (0, 0)) at depth 0.
        origin: Vec3,
        /// Right.
        s: Vec3,
        /// Up.
        u: Vec3,
        /// The way the light travels.
        f: Vec3,
        /// Texels per world unit.
        scale: f32,
        /// The depth that maps to key 0 (beyond every bounded surface).
        range: f32,
    },
    /// A square frustum from `eye` along `f`.
    Persp {
        /// The light's position.
        eye: Vec3,
        /// Right.
        s: Vec3,
        /// Up.
        u: Vec3,
        /// The axis.
        f: Vec3,
        /// `tan` of half the field of view.
        tan_half: f32,
        /// The nearest depth drawn.
        znear: f32,
    },
}

/// A right-handed orthonormal pair `(s, u)` perpendicular to unit `f`.
pub fn basis(f: Vec3) -> (Vec3, Vec3) {
    let helper = if f.y.abs() < 0.9 { Vec3::Y } else { Vec3::X };
    let s = f.cross(helper).normalize();
    let u = s.cross(f);
    (s, u)
}

impl Projection {
    /// World to wgpu clip space for the GPU rasterizer: `x, y` over the map (y up), depth
    /// `znear / z` (perspective) or `1 − z / range` (orthographic), larger nearer the light.
    pub fn ndc_from_world(&self, size: u32) -> Mat4 {
        let view = |o: Vec3, s: Vec3, u: Vec3, f: Vec3| {
            Mat4::from_cols(
                Vec4::new(s.x, s.y, s.z, -s.dot(o)),
                Vec4::new(u.x, u.y, u.z, -u.dot(o)),
                Vec4::new(f.x, f.y, f.z, -f.dot(o)),
                Vec4::W,
            )
            .transpose()
        };
        match *self {
            Projection::Ortho {
                origin,
                s,
                u,
                f,
                scale,
                range,
            } => {
                // Texel x = r·s·scale → x_ndc = 2x/size − 1; texel y = −r·u·scale (down)
                // → y_ndc = 1 − 2y/size.
                let k = 2.0 * scale / size as f32;
                let m = Mat4::from_cols(
                    Vec4::new(k, 0.0, 0.0, 0.0),
                    Vec4::new(0.0, k, 0.0, 0.0),
                    Vec4::new(0.0, 0.0, -1.0 / range, 0.0),
                    Vec4::new(-1.0, 1.0, 1.0, 1.0),
                );
                m * view(origin, s, u, f)
            }
            Projection::Persp {
                eye,
                s,
                u,
                f,
                tan_half,
                znear,
            } => {
                let m = Mat4::from_cols(
                    Vec4::new(1.0 / tan_half, 0.0, 0.0, 0.0),
                    Vec4::new(0.0, 1.0 / tan_half, 0.0, 0.0),
                    Vec4::new(0.0, 0.0, 0.0, 1.0),
                    Vec4::new(0.0, 0.0, znear, 0.0),
                );
                m * view(eye, s, u, f)
            }
        }
    }

    /// The inclusive texel rectangle `[i0, i1, j0, j1]` bounding a sphere, or `None` when it
    /// lies wholly outside (phong-raster's `Projection::sphere_rect`, the same margins).
    pub fn sphere_rect(&self, center: Vec3, radius: f32, size: u32) -> Option<[i32; 4]> {
        let last = size as f32 - 1.0;
        let c = 0.5 * size as f32;
        let (x0, x1, y0, y1) = match *self {
            Projection::Ortho {
                origin,
                s,
                u,
                scale,
                ..
            } => {
                let r = center - origin;
                let (x, y) = (r.dot(s) * scale, -r.dot(u) * scale);
                let rr = radius * scale;
                (x - rr, x + rr, y - rr, y + rr)
            }
            Projection::Persp {
                eye,
                s,
                u,
                f,
                tan_half,
                ..
            } => {
                let rel = center - eye;
                let (xc, yc, zc) = (rel.dot(s), rel.dot(u), rel.dot(f));
                if zc + radius <= 0.0 {
                    return None;
                }
                let k = c / tan_half;
                if zc - radius <= 0.0 {
                    (0.0, size as f32, 0.0, size as f32)
                } else {
                    let hi = |a: f32| {
                        (a + radius)
                            / if a + radius >= 0.0 {
                                zc - radius
                            } else {
                                zc + radius
                            }
                    };
                    let lo = |a: f32| {
                        (a - radius)
                            / if a - radius <= 0.0 {
                                zc - radius
                            } else {
                                zc + radius
                            }
                    };
                    (
                        c + k * lo(xc),
                        c + k * hi(xc),
                        c - k * hi(yc),
                        c - k * lo(yc),
                    )
                }
            }
        };
        let i0 = (x0 - 1.5).floor().max(0.0);
        let i1 = (x1 + 0.5).ceil().min(last);
        let j0 = (y0 - 1.5).floor().max(0.0);
        let j1 = (y1 + 0.5).ceil().min(last);
        (i0 <= i1 && j0 <= j1).then_some([i0 as i32, i1 as i32, j0 as i32, j1 as i32])
    }
}

/// The maps of one light.
#[derive(Clone, Debug, PartialEq)]
pub enum LightPlan {
    /// Ambient lights, or no bounded geometry: only planes can block.
    None,
    /// One map of side [`ShadowPlan::single_size`].
    Single(Projection),
    /// Six faces of side [`ShadowPlan::face_size`], in [`CUBE_AXES`] order.
    Cube(Box<[Projection; 6]>),
}

/// Every light's maps and the two map sides.
#[derive(Clone, Debug, PartialEq)]
pub struct ShadowPlan {
    /// One per scene light.
    pub lights: Vec<LightPlan>,
    /// Side of directional and spot maps.
    pub single_size: u32,
    /// Side of cube faces.
    pub face_size: u32,
}

impl ShadowPlan {
    /// Plans the maps of `scene` as the CPU rasterizer does.
    pub fn new(scene: &Scene) -> ShadowPlan {
        let bounds = scene.bounds();
        let extent = bounds.map_or(1.0, |(lo, hi)| (hi - lo).length().max(f32::MIN_POSITIVE));
        let znear = extent * NEAR_FRACTION;
        let kinds: Vec<Kind> = scene.lights.iter().map(|l| kind(l, bounds)).collect();
        let singles = kinds.iter().filter(|k| matches!(k, Kind::Single)).count() as u64;
        let cubes = kinds.iter().filter(|k| matches!(k, Kind::Cube(_))).count() as u64;
        let (mut single, mut face) = (MAP_SIZE, CUBE_FACE_SIZE);
        let texels = |s: u32, f: u32| singles * (s as u64).pow(2) + cubes * 6 * (f as u64).pow(2);
        while texels(single, face) > MAX_TEXELS && single.max(face) > MIN_SIZE {
            single = (single / 2).max(MIN_SIZE);
            face = (face / 2).max(MIN_SIZE);
        }
        let lights = scene
            .lights
            .iter()
            .zip(&kinds)
            .map(|(light, k)| match (k, bounds) {
                (Kind::Single, Some(b)) => single_map(light, b, znear, single),
                (Kind::Cube(position), Some(_)) => {
                    let tan_half = 1.0 + 2.0 * EDGE_TEXELS / face as f32;
                    LightPlan::Cube(Box::new(CUBE_AXES.map(|f| {
                        let (s, u) = basis(f);
                        Projection::Persp {
                            eye: *position,
                            s,
                            u,
                            f,
                            tan_half,
                            znear,
                        }
                    })))
                }
                _ => LightPlan::None,
            })
            .collect();
        ShadowPlan {
            lights,
            single_size: single,
            face_size: face,
        }
    }

    /// How many single maps and cube faces there are.
    pub fn counts(&self) -> (u32, u32) {
        let singles = self
            .lights
            .iter()
            .filter(|l| matches!(l, LightPlan::Single(_)))
            .count();
        let cubes = self
            .lights
            .iter()
            .filter(|l| matches!(l, LightPlan::Cube(_)))
            .count();
        (singles as u32, 6 * cubes as u32)
    }
}

/// The kind of map a light gets.
enum Kind {
    None,
    Single,
    Cube(Vec3),
}

fn kind(light: &Light, bounds: Option<(Vec3, Vec3)>) -> Kind {
    if bounds.is_none() {
        return Kind::None;
    }
    match light {
        Light::Ambient(_) => Kind::None,
        Light::Point(p) => Kind::Cube(p.position),
        Light::Spot(s) => {
            let cutoff = s.cone.cos_cutoff.clamp(-1.0, 1.0).acos();
            if cutoff > MAX_SPOT_FRUSTUM_DEGREES.to_radians() {
                Kind::Cube(s.position)
            } else {
                Kind::Single
            }
        }
        Light::Directional(_) => Kind::Single,
    }
}

/// A directional or narrow spot light's map of side `size`, with phong-raster's `fit` margins.
fn single_map(light: &Light, (lo, hi): (Vec3, Vec3), znear: f32, size: u32) -> LightPlan {
    let inner = size as f32 - 2.0 * EDGE_TEXELS;
    match light {
        Light::Spot(s) => {
            let cutoff = s.cone.cos_cutoff.clamp(-1.0, 1.0).acos();
            let (su, u) = basis(s.direction);
            LightPlan::Single(Projection::Persp {
                eye: s.position,
                s: su,
                u,
                f: s.direction,
                tan_half: cutoff.tan() * size as f32 / inner,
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
            let side = (max.x - min.x).max(max.y - min.y).max(f32::MIN_POSITIVE);
            let scale = inner / side;
            let margin = EDGE_TEXELS / scale;
            let origin = min.x * s + max.y * u + min.z * f;
            LightPlan::Single(Projection::Ortho {
                origin: origin - margin * s + margin * u - margin * f,
                s,
                u,
                f,
                scale,
                range: ORTHO_RANGE_FACTOR * ((max.z - min.z) + 2.0 * margin).max(f32::MIN_POSITIVE),
            })
        }
        _ => LightPlan::None,
    }
}
