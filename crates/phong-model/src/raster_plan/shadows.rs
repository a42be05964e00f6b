//! Which shadow maps a scene gets, how large, and how each looks at it: an orthographic map per
//! directional light fitted to the bounds of the bounded objects, a perspective frustum per spot
//! light (a cube of six 90° frusta for cones wider than 60°) and a cube per point light. The
//! sides are halved together until all maps fit a memory cap. Ambient lights, and scenes with
//! no bounded objects, get no map (only planes, decided exactly per point, can block them).

use super::projection::{basis, Projection};
use super::view::box_corners;
use crate::{Light, Scene};
use glam::Vec3;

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
/// The orthographic depth range is this multiple of the bounds' depth (with margins), so that
/// every bounded surface stores a wgpu depth well above 0, the "nothing here" value.
const ORTHO_RANGE_FACTOR: f32 = 2.0;

/// The cube faces' axes: +x, −x, +y, −y, +z, −z (the order a lookup picks them in).
pub const CUBE_AXES: [Vec3; 6] = [
    Vec3::X,
    Vec3::NEG_X,
    Vec3::Y,
    Vec3::NEG_Y,
    Vec3::Z,
    Vec3::NEG_Z,
];

/// The maps of one light.
#[derive(Clone, Debug, PartialEq)]
pub enum LightPlan {
    /// Ambient lights, or no bounded geometry: only planes can block.
    None,
    /// One map of side [`ShadowPlan::single_size`].
    Single(Projection),
    /// Six faces of side [`ShadowPlan::face_size`] around the light, in [`CUBE_AXES`] order.
    Cube {
        /// The light's position (every face's eye).
        position: Vec3,
        /// The faces.
        faces: Box<[Projection; 6]>,
    },
}

/// Every light's maps and the two map sides.
#[derive(Clone, Debug, PartialEq)]
pub struct ShadowPlan {
    /// One per light, in scene order.
    pub lights: Vec<LightPlan>,
    /// Side of directional and spot maps.
    pub single_size: u32,
    /// Side of cube faces.
    pub face_size: u32,
}

/// The kind of map a light gets.
enum Kind {
    None,
    Single,
    Cube(Vec3),
}

impl ShadowPlan {
    /// The maps of `scene` (its lights over [`Scene::bounds`]).
    pub fn new(scene: &Scene) -> ShadowPlan {
        ShadowPlan::for_lights(&scene.lights, scene.bounds())
    }

    /// The maps of `lights` over `bounds`, the bounds of the bounded objects (`None`: there
    /// are none, and no light gets a map).
    pub fn for_lights(lights: &[Light], bounds: Option<(Vec3, Vec3)>) -> ShadowPlan {
        let extent = bounds.map_or(1.0, |(lo, hi)| (hi - lo).length().max(f32::MIN_POSITIVE));
        let znear = extent * NEAR_FRACTION;
        let kinds: Vec<Kind> = lights.iter().map(|l| kind(l, bounds.is_some())).collect();
        let singles = kinds.iter().filter(|k| matches!(k, Kind::Single)).count() as u64;
        let cubes = kinds.iter().filter(|k| matches!(k, Kind::Cube(_))).count() as u64;
        let (mut single, mut face) = (MAP_SIZE, CUBE_FACE_SIZE);
        let texels = |s: u32, f: u32| singles * (s as u64).pow(2) + cubes * 6 * (f as u64).pow(2);
        while texels(single, face) > MAX_TEXELS && single.max(face) > MIN_SIZE {
            single = (single / 2).max(MIN_SIZE);
            face = (face / 2).max(MIN_SIZE);
        }
        let lights = lights
            .iter()
            .zip(&kinds)
            .map(|(light, k)| match (k, bounds) {
                (Kind::Single, Some(b)) => single_map(light, b, znear, single),
                (Kind::Cube(position), Some(_)) => cube(*position, znear, face),
                _ => LightPlan::None,
            })
            .collect();
        ShadowPlan {
            lights,
            single_size: single,
            face_size: face,
        }
    }

    /// A plan of no maps (shadows off), with 1-texel sides.
    pub fn empty() -> ShadowPlan {
        ShadowPlan {
            lights: Vec::new(),
            single_size: 1,
            face_size: 1,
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
            .filter(|l| matches!(l, LightPlan::Cube { .. }))
            .count();
        (singles as u32, 6 * cubes as u32)
    }
}

fn kind(light: &Light, bounded: bool) -> Kind {
    if !bounded {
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

/// Six 90° frusta around `position`, widened by [`EDGE_TEXELS`] on faces of side `face`.
fn cube(position: Vec3, znear: f32, face: u32) -> LightPlan {
    let tan_half = 1.0 + 2.0 * EDGE_TEXELS / face as f32;
    let faces = CUBE_AXES.map(|f| {
        let (s, u) = basis(f);
        Projection::Persp {
            eye: position,
            s,
            u,
            f,
            tan_half,
            znear,
        }
    });
    LightPlan::Cube {
        position,
        faces: Box::new(faces),
    }
}

/// A directional or narrow spot light's map of side `size`, with a margin of [`EDGE_TEXELS`]
/// each side: the spot's frustum is widened by it, the orthographic map covers the bounds in
/// `size − 2·EDGE_TEXELS` texels.
fn single_map(light: &Light, bounds: (Vec3, Vec3), znear: f32, size: u32) -> LightPlan {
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
            for c in box_corners(bounds) {
                let v = Vec3::new(c.dot(s), c.dot(u), c.dot(f));
                min = min.min(v);
                max = max.max(v);
            }
            // The map's top-left corner at the near side of the bounds, moved out by the margin.
            let side = (max.x - min.x).max(max.y - min.y).max(f32::MIN_POSITIVE);
            // (1/side)·inner, not inner/side: the rounding the CPU rasterizer always had.
            let scale = (1.0 / side) * inner;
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{DirectionalLight, PointLight};

    fn unit_box() -> Option<(Vec3, Vec3)> {
        Some((Vec3::splat(-1.0), Vec3::splat(1.0)))
    }

    /// One directional and one point light: 2048² + 6·1024² = 10 Mi texels fit the 32 Mi cap,
    /// so the sides stay at their defaults; the point light gets a cube at its position.
    #[test]
    fn small_scenes_keep_full_size_maps() {
        let lights = [
            Light::Directional(DirectionalLight::new(Vec3::NEG_Y)),
            Light::Point(PointLight::new(Vec3::new(0.0, 3.0, 0.0))),
        ];
        let plan = ShadowPlan::for_lights(&lights, unit_box());
        assert_eq!(
            (plan.single_size, plan.face_size),
            (MAP_SIZE, CUBE_FACE_SIZE)
        );
        assert_eq!(plan.counts(), (1, 6));
        assert!(
            matches!(&plan.lights[1], LightPlan::Cube { position, .. } if *position == Vec3::new(0.0, 3.0, 0.0))
        );
    }

    /// Six point lights want 6·6·1024² = 36 Mi texels, over the 32 Mi cap: one halving
    /// (to 512-texel faces, 9 Mi) makes them fit.
    #[test]
    fn many_maps_are_halved_to_fit() {
        let lights: Vec<Light> = (0..6)
            .map(|k| Light::Point(PointLight::new(Vec3::new(k as f32, 3.0, 0.0))))
            .collect();
        let plan = ShadowPlan::for_lights(&lights, unit_box());
        assert_eq!(plan.face_size, CUBE_FACE_SIZE / 2);
    }

    /// Without bounded objects nothing gets a map.
    #[test]
    fn no_bounds_no_maps() {
        let lights = [Light::Point(PointLight::new(Vec3::Y))];
        let plan = ShadowPlan::for_lights(&lights, None);
        assert_eq!(plan.lights, vec![LightPlan::None]);
    }

    /// A light straight down on the box [−1, 1]³: the map spans the box's 2-unit side in
    /// `2048 − 4` texels, and the box's corners land `EDGE_TEXELS` inside the map's edges.
    #[test]
    fn directional_map_fits_the_bounds_with_margins() {
        let lights = [Light::Directional(DirectionalLight::new(Vec3::NEG_Y))];
        let plan = ShadowPlan::for_lights(&lights, unit_box());
        let LightPlan::Single(p) = plan.lights[0] else {
            panic!("{:?}", plan.lights[0]);
        };
        let Projection::Ortho { scale, .. } = p else {
            panic!("{p:?}");
        };
        assert!((scale - (MAP_SIZE as f32 - 2.0 * EDGE_TEXELS) / 2.0).abs() < 1e-2);
        for c in box_corners(unit_box().unwrap_or_default()) {
            let q = p.clip(c, MAP_SIZE);
            assert!(q.x >= EDGE_TEXELS - 1e-2 && q.x <= MAP_SIZE as f32 - EDGE_TEXELS + 1e-2);
            assert!(q.y >= EDGE_TEXELS - 1e-2 && q.y <= MAP_SIZE as f32 - EDGE_TEXELS + 1e-2);
        }
    }
}
