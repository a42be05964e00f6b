//! Warnings about likely mistakes, for `phong check`: the load-time ones (an MTL that is missing,
//! a spot whose `inner` is not below `cutoff`…) plus checks of the resolved scene:
//!
//! - a point or spot light inside a sphere, or enclosed by a mesh (it lights only the
//!   inside; not checked for a model's own light rig, whose lamp sits inside a room on purpose);
//! - attenuation that explodes near a surface: a small `a` (below 1/100) with `b` or `c` > 0,
//!   so that at the nearest object's distance `att = 1/(a + b·d + c·d²)` is over 100;
//! - a material with `diffuse + specular > 1` in a channel (it sends out more light than it
//!   receives);
//! - a scene with no lights, or no objects;
//! - the traps of the model (`traps`): a shininess below 1, a spot exponent that hides the
//!   cone's edge, a light behind a plane the camera sees (the `n·l` gate).
//!
//! Each warning names its place (`file:line:col: table key` where the scene file is at hand)
//! and says what to change.

mod traps;

use crate::errors::{place, Warning};
use crate::locate::{describe, keys, path_in, KeyPath, Source};
use crate::Loaded;
use glam::Vec3;
use phong_model::{Light, Material, Object, Scene};

/// Attenuation factors above this at the nearest surface are reported.
const ATTENUATION_WARN: f32 = 100.0;
/// `kd + ks` may exceed 1 by this much (rounding in the file) before it is reported.
const ENERGY_EPSILON: f32 = 1e-4;
/// Channel names, for messages.
const CHANNELS: [&str; 3] = ["red", "green", "blue"];

/// The load-time warnings of `loaded` plus the checks of its scene (see the module docs).
pub fn warnings(loaded: &Loaded) -> Vec<Warning> {
    let mut out = loaded.warnings.clone();
    let ext = |e: &str| {
        loaded.path.as_ref().is_some_and(|p| {
            p.extension()
                .is_some_and(|x| x.to_string_lossy().eq_ignore_ascii_case(e))
        })
    };
    // Lines come from the scene file where it can still be read; else places have no line.
    let text = if ext("toml") {
        loaded
            .path
            .as_ref()
            .and_then(|p| std::fs::read_to_string(p).ok())
    } else {
        None
    };
    let name = match &loaded.path {
        Some(p) => p.display().to_string(),
        None => "demo scene".to_owned(),
    };
    let source = text.as_deref().and_then(|t| Source::parse(&name, t).ok());
    let places = Places {
        name: &name,
        source: source.as_ref(),
    };
    let scene = &loaded.scene;
    if !ext("obj") {
        lights_inside(scene, &places, &mut out);
    }
    exploding_attenuation(scene, &places, &mut out);
    traps::check(scene, &places, &mut out);
    for m in &scene.materials {
        energy(m, &places, &mut out);
    }
    if scene.lights.is_empty() {
        out.push(Warning::new(
            name.clone(),
            "the scene has no lights, so only emission shows; add a [[light]]",
        ));
    }
    if scene.objects.is_empty() {
        out.push(Warning::new(
            name.clone(),
            "the scene has no objects, so the image is the background; add an [[object]]",
        ));
    }
    out
}

/// Names places in the scene file, with lines where its text is at hand.
struct Places<'a> {
    name: &'a str,
    source: Option<&'a Source<'a>>,
}

impl Places<'_> {
    /// `file:line:col: table key` for `path`, or `file: table key` without the text.
    fn at(&self, path: &KeyPath) -> String {
        let (context, key) = describe(path);
        let place = place(&context, &key);
        let place = place.trim_end_matches(": ");
        match self.source {
            Some(s) => format!("{}: {place}", s.value_location(path)),
            None => format!("{}: {place}", self.name),
        }
    }
}

/// The distance from `p` to the nearest surface of `o` (0 inside a mesh's bounds).
fn distance(o: &Object, p: Vec3) -> f32 {
    match o {
        Object::Sphere(s) => ((p - s.center).length() - s.radius).abs(),
        Object::Plane(pl) => (p - pl.point).dot(pl.normal).abs(),
        Object::Mesh(m) => match bounds(&m.positions) {
            Some((lo, hi)) => (lo - p).max(p - hi).max(Vec3::ZERO).length(),
            None => f32::INFINITY,
        },
    }
}

/// The bounds of a set of points.
fn bounds(points: &[Vec3]) -> Option<(Vec3, Vec3)> {
    let first = *points.first()?;
    Some(
        points
            .iter()
            .fold((first, first), |(lo, hi), p| (lo.min(*p), hi.max(*p))),
    )
}

/// A point or spot light inside a sphere or inside a mesh's bounds.
fn lights_inside(scene: &Scene, places: &Places<'_>, out: &mut Vec<Warning>) {
    for (j, light) in scene.lights.iter().enumerate() {
        let Some(p) = light.position() else { continue };
        for (k, o) in scene.objects.iter().enumerate() {
            let inside = match o {
                Object::Sphere(s) => (p - s.center).length() < s.radius,
                Object::Mesh(m) => {
                    bounds(&m.positions)
                        .is_some_and(|(lo, hi)| p.cmpge(lo).all() && p.cmple(hi).all())
                        && enclosed(m, p)
                }
                Object::Plane(_) => false,
            };
            if !inside {
                continue;
            }
            let what = match o {
                Object::Sphere(s) => format!(
                    "is inside the sphere [[object]] #{} (center {}, radius {})",
                    k + 1,
                    s.center,
                    s.radius
                ),
                Object::Mesh(m) => format!(
                    "is enclosed by the mesh `{}` ([[object]] #{})",
                    m.name,
                    k + 1
                ),
                Object::Plane(_) => continue,
            };
            out.push(Warning::new(
                places.at(&path_in("light", j, "position")),
                format!(
                    "the {} light {what}, so it may light only the inside; move it outside \
                     (unless the object is a room it should light)",
                    light.type_name()
                ),
            ));
        }
    }
}

/// A light whose attenuation has a small constant term and blows up near the nearest surface.
fn exploding_attenuation(scene: &Scene, places: &Places<'_>, out: &mut Vec<Warning>) {
    for (j, light) in scene.lights.iter().enumerate() {
        let (p, att) = match light {
            Light::Point(l) => (l.position, l.attenuation),
            Light::Spot(l) => (l.position, l.attenuation),
            _ => continue,
        };
        let [a, b, c] = att.coefficients;
        // With a ≥ 1/ATTENUATION_WARN the factor 1/(a + …) cannot exceed ATTENUATION_WARN.
        if a * ATTENUATION_WARN >= 1.0 || (b <= 0.0 && c <= 0.0) {
            continue;
        }
        let nearest = scene
            .objects
            .iter()
            .map(|o| distance(o, p))
            .fold(f32::INFINITY, f32::min);
        if !nearest.is_finite() {
            continue;
        }
        let factor = 1.0 / (a + b * nearest + c * nearest * nearest);
        if factor > ATTENUATION_WARN {
            out.push(Warning::new(
                places.at(&path_in("light", j, "attenuation")),
                format!(
                    "attenuation [{a}, {b}, {c}] gives att = {factor:.3e} at the nearest surface \
                     ({nearest} away), which blows out (1/(a + b·d + c·d²) tends to 1/a as \
                     d → 0, huge for a small a); add a constant term, e.g. \
                     attenuation = [1, {b}, {c}]"
                ),
            ));
        }
    }
}

/// A material that reflects more than it receives.
fn energy(m: &Material, places: &Places<'_>, out: &mut Vec<Warning>) {
    let sum = m.diffuse + m.specular;
    let Some(channel) = (0..3).find(|&i| sum[i] > 1.0 + ENERGY_EPSILON) else {
        return;
    };
    let in_file = places
        .source
        .is_some_and(|s| s.table_order("material").contains(&m.name));
    let location = if in_file {
        places.at(&keys(&["material", &m.name, "diffuse"]))
    } else {
        format!("{}: material `{}`", places.name, m.name)
    };
    out.push(Warning::new(
        location,
        format!(
            "diffuse + specular = {sum} is over 1 in the {} channel, so the surface sends out \
             more light than it receives; scale diffuse and specular so each channel sums to \
             at most 1",
            CHANNELS[channel]
        ),
    ));
}

/// Whether the mesh surrounds `p`: rays from `p` along all six axis directions hit it. An open
/// mesh such as a terrain under the light lets at least one of them out.
fn enclosed(mesh: &phong_model::Mesh, p: Vec3) -> bool {
    const AXES: [Vec3; 6] = [
        Vec3::X,
        Vec3::NEG_X,
        Vec3::Y,
        Vec3::NEG_Y,
        Vec3::Z,
        Vec3::NEG_Z,
    ];
    AXES.iter().all(|&d| {
        mesh.triangles.iter().any(|t| {
            let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
            ray_hits_triangle(p, d, a, b, c)
        })
    })
}

/// Möller–Trumbore: does the ray `o + t·d`, `t > 0`, cross the triangle `abc`?
fn ray_hits_triangle(o: Vec3, d: Vec3, a: Vec3, b: Vec3, c: Vec3) -> bool {
    let (e1, e2) = (b - a, c - a);
    let pv = d.cross(e2);
    let det = e1.dot(pv);
    if det.abs() < f32::EPSILON * e1.length_squared().max(e2.length_squared()) {
        return false;
    }
    let inv = 1.0 / det;
    let tv = o - a;
    let u = tv.dot(pv) * inv;
    if !(0.0..=1.0).contains(&u) {
        return false;
    }
    let qv = tv.cross(e1);
    let v = d.dot(qv) * inv;
    v >= 0.0 && u + v <= 1.0 && e2.dot(qv) * inv > 0.0
}
