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
//! The maps depend on the objects and the lights only, not on the camera or the materials: they
//! are built on the first frame with shadows and reused by later frames; after a `set_scene`
//! that keeps the objects ([`ShadowMaps::update`]) only the lights whose maps changed (moved,
//! turned, a new cone) are drawn again — orbiting the camera or editing one light of a viewer's
//! scene does not redraw every light's maps.

pub mod clusters;
pub mod map;

use crate::scene_data::SceneData;
use crate::shade8::Geom8;
use crate::simd::{LaneMask, Lanes, V3};
use clusters::Clusters;
use glam::Vec3;
use map::Map;
use phong_model::raster_plan::{LightPlan, ShadowPlan};
use phong_model::Light;
use rayon::prelude::*;
use std::sync::Arc;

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
    /// What each light's maps were drawn for: its plan and the side of its maps.
    drawn_for: Vec<(LightPlan, u32)>,
    /// How many maps the last [`ShadowMaps::update`] drew (the others it kept).
    drawn: usize,
    planes: Vec<(Vec3, Vec3)>,
    /// Every light's position or direction, for the plane test.
    sources: Vec<Source>,
    /// The meshes' triangles in clusters, for drawing maps (made with the first maps drawn,
    /// kept for the same objects).
    clusters: Option<Arc<Clusters>>,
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
        ShadowMaps::update(data, None)
    }

    /// The maps of `data`, keeping from `old` — maps built for the same objects — every light's
    /// maps whose plan (projection and side) is unchanged, wherever that light now stands in
    /// the list, and drawing only the others.
    pub fn update(data: &SceneData, old: Option<ShadowMaps>) -> ShadowMaps {
        let plan = ShadowPlan::for_lights(&data.scene.lights, data.bounds);
        let (single, face) = (plan.single_size, plan.face_size);
        let drawn_for: Vec<(LightPlan, u32)> = plan
            .lights
            .into_iter()
            .map(|p| {
                let side = match p {
                    LightPlan::None => 0,
                    LightPlan::Single(_) => single,
                    LightPlan::Cube { .. } => face,
                };
                (p, side)
            })
            .collect();
        let old_clusters = old.as_ref().and_then(|o| o.clusters.clone());
        let mut kept: Vec<Option<((LightPlan, u32), LightMaps)>> = match old {
            Some(old) => old
                .drawn_for
                .into_iter()
                .zip(old.lights)
                .map(Some)
                .collect(),
            None => Vec::new(),
        };
        let reused: Vec<Option<LightMaps>> = drawn_for
            .iter()
            .map(|key| {
                let k = kept
                    .iter()
                    .position(|e| e.as_ref().is_some_and(|(was, _)| was == key))?;
                kept[k].take().map(|(_, maps)| maps)
            })
            .collect();
        let drawn = drawn_for
            .iter()
            .zip(&reused)
            .filter(|(_, r)| r.is_none())
            .map(|((p, _), _)| match p {
                LightPlan::None => 0,
                LightPlan::Single(_) => 1,
                LightPlan::Cube { .. } => 6,
            })
            .sum();
        let clusters = match old_clusters {
            None if drawn > 0 => Some(Arc::new(Clusters::new(data))),
            kept => kept,
        };
        let empty = Clusters::default();
        let clusters_ref = clusters.as_deref().unwrap_or(&empty);
        debug_assert!(
            drawn == 0 || clusters_ref.triangles.len() == data.triangles.len(),
            "clusters kept for other objects"
        );
        let lights = drawn_for
            .par_iter()
            .zip(reused)
            .map(|((p, side), reused)| match (reused, p) {
                (Some(maps), _) => maps,
                (None, LightPlan::None) => LightMaps::None,
                (None, LightPlan::Single(proj)) => {
                    LightMaps::Single(Map::render(data, clusters_ref, *proj, *side))
                }
                (None, LightPlan::Cube { position, faces }) => {
                    let faces: Vec<Map> = faces
                        .par_iter()
                        .map(|&proj| Map::render(data, clusters_ref, proj, *side))
                        .collect();
                    match <[Map; 6]>::try_from(faces) {
                        Ok(faces) => LightMaps::Cube {
                            position: *position,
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
            drawn_for,
            drawn,
            planes: data.planes.iter().map(|p| (p.point, p.normal)).collect(),
            sources,
            clusters,
        }
    }

    /// How many maps (a cube counts six) the last [`ShadowMaps::update`] drew rather than kept.
    pub fn drawn(&self) -> usize {
        self.drawn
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

    /// [`ShadowMaps::visibility`] for the lanes of `mask` (others get 1), in lanes: the plane
    /// tests, the cube face of each lane and the filtered lookups ([`Map::visibility_lanes`])
    /// by the scalar path's operations, so that every lane is the bits `visibility` gives.
    #[inline(always)]
    pub fn visibility_lanes<V: Lanes>(
        &self,
        light: usize,
        geom: &Geom8<V>,
        n: &V3<V>,
        _l: &V3<V>,
        mask: V::Mask,
    ) -> V {
        let (zero, one) = (V::splat(0.0), V::splat(1.0));
        if !mask.any() {
            return one;
        }
        let p = &geom.p;
        let source = self.sources.get(light).copied().unwrap_or(Source::None);
        let mut open = mask;
        if !self.planes.is_empty() {
            let m = abs(p.x).max(abs(p.y)).max(abs(p.z)).max(one);
            let q = *p + n.scale(V::splat(OFFSET_SCALE) * m);
            for &(point, normal) in &self.planes {
                let sq = (q - V3::splat(point)).dot(V3::splat(normal));
                let side = match source {
                    Source::None => continue,
                    Source::At(l) => (l - point).dot(normal),
                    Source::Towards(dir) => dir.dot(normal),
                };
                open = open & !(sq * V::splat(side)).lt(zero);
            }
            if !open.any() {
                return V::select(mask, zero, one);
            }
        }
        let v = match self.lights.get(light) {
            None | Some(LightMaps::None) => one,
            Some(LightMaps::Single(m)) => m.visibility_lanes(p, n, open),
            Some(LightMaps::Cube { position, faces }) => {
                let d = *p - V3::splat(*position);
                let a = V3 {
                    x: abs(d.x),
                    y: abs(d.y),
                    z: abs(d.z),
                };
                let on_x = ge(a.x, a.y) & ge(a.x, a.z);
                let on_y = !on_x & ge(a.y, a.z);
                let on_z = !on_x & !on_y;
                let pos = [ge(d.x, zero), ge(d.y, zero), ge(d.z, zero)];
                let axes = [on_x, on_y, on_z];
                let mut v = one;
                for (face, map) in faces.iter().enumerate() {
                    let (axis, positive) = (axes[face / 2], pos[face / 2]);
                    let side = if face % 2 == 0 { positive } else { !positive };
                    let lanes = open & axis & side;
                    if lanes.any() {
                        v = V::select(lanes, map.visibility_lanes(p, n, lanes), v);
                    }
                }
                v
            }
        };
        // Lanes a plane blocks see nothing; lanes outside `mask` hold 1.
        V::select(open, v, V::select(mask, zero, one))
    }
}

/// `|x|` as `max(x, −x)`: the magnitude (a zero's sign aside, which no comparison or product
/// of [`ShadowMaps::visibility_lanes`] sees). (A function, not a closure: see
/// [`map::Map::visibility_lanes`].)
#[inline(always)]
fn abs<V: Lanes>(x: V) -> V {
    x.max(-x)
}

/// `a >= b` per lane (false for NaN).
#[inline(always)]
fn ge<V: Lanes>(a: V, b: V) -> V::Mask {
    a.gt(b) | a.eq(b)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simd::portable::Portable;
    use crate::simd::{Level, LANES};
    use crate::test_rng::Rng;
    use phong_model::light::SpotCone;
    use phong_model::{
        Attenuation, DirectionalLight, Material, Mesh, Object, Plane, PointLight, Scene, Sphere,
        SpotLight,
    };
    use std::sync::Arc;

    /// A box, a ground quad, a sphere and a plane under every kind of map: a directional light
    /// (orthographic), a narrow spot (a frustum), a wide spot and a point light (cube maps),
    /// and an ambient light (none).
    fn maps() -> (ShadowMaps, usize) {
        let mut s = Scene::default();
        s.materials.push(Material::default());
        let mut m = Mesh {
            name: "box and ground".into(),
            ..Mesh::default()
        };
        for z in [-1.0, 1.0] {
            for y in [0.0, 1.5] {
                for x in [-1.0, 1.0] {
                    m.positions.push(Vec3::new(x, y, z));
                }
            }
        }
        for [a, b, c, d] in [
            [0, 1, 3, 2],
            [4, 6, 7, 5],
            [0, 4, 5, 1],
            [2, 3, 7, 6],
            [0, 2, 6, 4],
            [1, 5, 7, 3],
        ] {
            m.triangles.push([a, b, c]);
            m.triangles.push([a, c, d]);
        }
        let g = m.positions.len() as u32;
        for (x, z) in [(-6.0, -6.0), (6.0, -6.0), (6.0, 6.0), (-6.0, 6.0)] {
            m.positions.push(Vec3::new(x, -0.01, z));
        }
        m.triangles.push([g, g + 2, g + 1]);
        m.triangles.push([g, g + 3, g + 2]);
        m.normals = vec![Vec3::Y; m.positions.len()];
        m.triangle_materials = vec![0; m.triangles.len()];
        s.objects.push(Object::Mesh(Arc::new(m)));
        s.objects.push(Object::Sphere(Sphere {
            center: Vec3::new(2.5, 1.0, 0.5),
            radius: 0.8,
            material: 0,
            two_sided: false,
        }));
        s.objects.push(Object::Plane(Plane {
            point: Vec3::new(0.0, 0.0, -4.0),
            normal: Vec3::new(0.0, 0.3, 1.0).normalize(),
            material: 0,
            two_sided: true,
        }));
        let spot = |position: Vec3, degrees: f32| {
            Light::Spot(SpotLight {
                position,
                direction: (Vec3::new(0.5, 0.0, 0.0) - position).normalize(),
                diffuse: Vec3::ONE,
                specular: Vec3::ONE,
                ambient: Vec3::ZERO,
                attenuation: Attenuation::default(),
                cone: SpotCone::new(degrees.to_radians()),
            })
        };
        s.lights = vec![
            Light::Directional(DirectionalLight::new(Vec3::new(-0.4, -1.0, -0.3))),
            spot(Vec3::new(-2.0, 5.0, 3.0), 30.0),
            spot(Vec3::new(3.0, 4.0, -2.0), 75.0),
            Light::Point(PointLight::new(Vec3::new(0.5, 3.0, 2.0))),
            Light::Ambient(phong_model::AmbientLight {
                color: Vec3::splat(0.1),
            }),
        ];
        let lights = s.lights.len();
        let data = SceneData::new(Arc::new(s)).expect("the scene is valid");
        (ShadowMaps::build(&data), lights)
    }

    /// A point on the ground within a texel of light `light`'s shadow edge (partly lit), found
    /// by bisecting between a lit and a shadowed point, if the tries find both.
    fn edge_point(f: &mut impl FnMut(f32, f32) -> f32, maps: &ShadowMaps, light: usize) -> Vec3 {
        let ground =
            |f: &mut dyn FnMut(f32, f32) -> f32| Vec3::new(f(-7.0, 7.0), 0.0, f(-7.0, 7.0));
        let vis = |p: Vec3| maps.visibility(light, p, Vec3::Y);
        let (mut a, mut b) = (ground(f), ground(f));
        for _ in 0..8 {
            if vis(a) != vis(b) {
                break;
            }
            b = ground(f);
        }
        for _ in 0..40 {
            let m = (a + b) * 0.5;
            let v = vis(m);
            if v > 0.0 && v < 1.0 {
                return m;
            }
            if v == vis(a) {
                a = m;
            } else {
                b = m;
            }
        }
        a
    }

    /// Random points and normals for light `light`: on and around the objects, near its shadow
    /// edges, beyond the maps, at and next to the point light (cube face seams), with some
    /// lanes off.
    fn group(
        rng: &mut Rng,
        maps: &ShadowMaps,
        light: usize,
    ) -> ([Vec3; LANES], [Vec3; LANES], [bool; LANES]) {
        let mut f = |lo: f32, hi: f32| lo + (hi - lo) * (rng.next() % 1_000_001) as f32 * 1e-6;
        let mut p = [Vec3::ZERO; LANES];
        let mut n = [Vec3::Y; LANES];
        let mut on = [true; LANES];
        for l in 0..LANES {
            p[l] = match (f(0.0, 1.0) * 6.0) as u32 {
                0 => Vec3::new(f(-60.0, 60.0), f(-20.0, 40.0), f(-60.0, 60.0)),
                2 => edge_point(&mut f, maps, light),
                1 => match maps.sources[3] {
                    // On a cube seam of the point light (|dx| = |dy|), or at the light.
                    Source::At(c) => {
                        let t = f(-2.0, 2.0);
                        c + if f(0.0, 1.0) < 0.2 {
                            Vec3::ZERO
                        } else {
                            Vec3::new(t, t.abs(), f(-1.0, 1.0))
                        }
                    }
                    _ => Vec3::ZERO,
                },
                _ => Vec3::new(f(-7.0, 7.0), f(-0.1, 3.0), f(-7.0, 7.0)),
            };
            let d = Vec3::new(f(-1.0, 1.0), f(-1.0, 1.0), f(-1.0, 1.0));
            n[l] = if d.length() > 1e-3 {
                d.normalize()
            } else {
                Vec3::Y
            };
            on[l] = f(0.0, 1.0) < 0.85;
        }
        (p, n, on)
    }

    /// The lanes of one light's lookups.
    #[inline(always)]
    fn lanes<V: Lanes>(
        maps: &ShadowMaps,
        light: usize,
        p: &[Vec3; LANES],
        n: &[Vec3; LANES],
        on: [bool; LANES],
    ) -> [f32; LANES] {
        let v3 = |a: &[Vec3; LANES]| V3 {
            x: V::from_fn(|l| a[l].x),
            y: V::from_fn(|l| a[l].y),
            z: V::from_fn(|l| a[l].z),
        };
        let geom = Geom8 {
            p: v3(p),
            n: v3(n),
            v: v3(n),
            two_sided: V::Mask::from_bools(on),
        };
        let nn = v3(n);
        maps.visibility_lanes::<V>(light, &geom, &nn, &nn, V::Mask::from_bools(on))
            .to_array()
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn lanes_avx2(
        maps: &ShadowMaps,
        light: usize,
        p: &[Vec3; LANES],
        n: &[Vec3; LANES],
        on: [bool; LANES],
    ) -> [f32; LANES] {
        lanes::<crate::simd::avx2::Avx>(maps, light, p, n, on)
    }

    /// Sixteen lookups in lanes (portable, and AVX2 where the CPU has it) give the scalar
    /// lookup's bits in every lane of the mask and 1 elsewhere, for every kind of map, and the
    /// points cover lit, shadowed and partly shadowed cases.
    #[test]
    fn lanes_match_scalar_lookups() {
        let (maps, lights) = maps();
        let avx2 = Level::detect() == crate::simd::Level::Avx2;
        let mut rng = Rng(0x2545_f491_4f6c_dd1d);
        let (mut shadowed, mut partial, mut lit) = (0, 0, 0);
        for round in 0..2000 {
            let light = round % lights;
            let (p, n, on) = group(&mut rng, &maps, light);
            let want: [f32; LANES] = std::array::from_fn(|l| {
                if on[l] {
                    maps.visibility(light, p[l], n[l])
                } else {
                    1.0
                }
            });
            for (_, &v) in want.iter().enumerate().filter(|&(l, _)| on[l]) {
                match v {
                    0.0 => shadowed += 1,
                    1.0 => lit += 1,
                    _ => partial += 1,
                }
            }
            let bits = |a: [f32; LANES]| a.map(f32::to_bits);
            let got = lanes::<Portable>(&maps, light, &p, &n, on);
            assert_eq!(bits(got), bits(want), "portable, light {light}: {p:?}");
            #[cfg(target_arch = "x86_64")]
            if avx2 {
                // SAFETY: AVX2 and FMA were detected.
                let got = unsafe { lanes_avx2(&maps, light, &p, &n, on) };
                assert_eq!(bits(got), bits(want), "AVX2, light {light}: {p:?}");
            }
        }
        eprintln!("{shadowed} shadowed, {partial} partly, {lit} lit");
        assert!(
            shadowed > 1000 && partial > 300 && lit > 1000,
            "{shadowed} shadowed, {partial} partly, {lit} lit"
        );
    }
}
