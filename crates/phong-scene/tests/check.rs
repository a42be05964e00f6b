//! `warnings` (what `phong check` reports) and `summary`.

mod common;

use common::{data, load_text};
use phong_scene::{load, load_str, summary, warnings, LoadOptions, Loaded};
use std::fs;

/// Writes `text` as `scene.toml` in a fresh folder and loads it (so `warnings` can find lines).
fn load_file(text: &str) -> (tempfile::TempDir, Loaded) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("scene.toml");
    fs::write(&path, text).unwrap();
    let l = load(&path, &LoadOptions::default()).unwrap();
    (dir, l)
}

fn messages(l: &Loaded) -> Vec<String> {
    warnings(l).iter().map(|w| w.to_string()).collect()
}

const SPHERE_WITH_LIGHT_INSIDE: &str =
    "[[light]]\ntype = \"point\"\nposition = [0.0, 0.5, 0.0]\n\n\
     [[object]]\ntype = \"sphere\"\ncenter = [0, 0, 0]\nradius = 2.0\n";

/// A point light 0.5 from the centre of a sphere of radius 2 is inside it; the warning is at
/// the light's `position` (line 3, value at column 12).
#[test]
fn light_inside_a_sphere() {
    let (_dir, l) = load_file(SPHERE_WITH_LIGHT_INSIDE);
    let w = warnings(&l);
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(
        w[0].location
            .ends_with("scene.toml:3:12: [[light]] #1 key `position`"),
        "{}",
        w[0]
    );
    assert!(
        w[0].message.contains("inside the sphere [[object]] #1"),
        "{}",
        w[0]
    );
    assert!(w[0].message.contains("move it outside"), "{}", w[0]);
}

/// Without the file at hand (loaded from a string), the place still names table and key.
#[test]
fn place_without_the_file() {
    let l = load_text(SPHERE_WITH_LIGHT_INSIDE).unwrap();
    let w = messages(&l);
    assert!(
        w[0].starts_with("scene.toml: [[light]] #1 key `position`: "),
        "{w:?}"
    );
}

/// A light inside a closed cube mesh is enclosed: all six axis rays from it hit a face.
#[test]
fn light_enclosed_by_mesh() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("cube.obj"), CUBE_OBJ).unwrap();
    let text = "[[light]]\ntype = \"point\"\nposition = [0.5, 0.5, 0.5]\n\n\
                [[object]]\ntype = \"mesh\"\nfile = \"cube.obj\"\n";
    let l = load_str(
        text,
        &dir.path().join("scene.toml"),
        &LoadOptions::default(),
    )
    .unwrap();
    assert!(
        messages(&l)
            .iter()
            .any(|m| m.contains("enclosed by the mesh")),
        "{:?}",
        messages(&l)
    );
}

/// A light inside the bounds of an open mesh (mapped.obj is the unit square at z = 0, so
/// (0.5, 0.5, 0) is in its flat bounding box) is not enclosed: the ±z rays escape. No warning,
/// as for a lamp over a terrain.
#[test]
fn light_over_open_mesh_is_not_warned() {
    let text = "[[light]]\ntype = \"point\"\nposition = [0.5, 0.5, 0.0]\n\n\
                [[object]]\ntype = \"mesh\"\nfile = \"mapped.obj\"\n";
    let l = load_str(text, &data().join("scene.toml"), &LoadOptions::default()).unwrap();
    assert!(
        !messages(&l)
            .iter()
            .any(|m| m.contains("enclosed by the mesh")),
        "{:?}",
        messages(&l)
    );
}

/// The unit cube [0, 1]³ as 12 triangles.
const CUBE_OBJ: &str = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n\
    f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n\
    f 4 7 3\nf 4 8 7\nf 1 5 8\nf 1 8 4\nf 2 3 7\nf 2 7 6\n";

/// attenuation [0, 0, 1] with a plane 0.01 away: att = 1/0.01² = 10⁴ > 100.
#[test]
fn exploding_attenuation() {
    let l = load_text(
        "[[light]]\ntype = \"point\"\nposition = [0.0, 1.01, 0.0]\nattenuation = [0.0, 0.0, 1.0]\n\n\
         [[object]]\ntype = \"plane\"\npoint = [0, 1, 0]\nnormal = [0, 1, 0]\n",
    )
    .unwrap();
    let w = messages(&l);
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(w[0].contains("key `attenuation`"), "{w:?}");
    assert!(w[0].contains("att = 1.000e4"), "{w:?}");
    assert!(w[0].contains("add a constant term"), "{w:?}");
}

/// With a constant term of 1 the same light cannot exceed att = 1: no warning.
#[test]
fn constant_term_is_quiet() {
    let l = load_text(
        "[[light]]\ntype = \"point\"\nposition = [0.0, 1.01, 0.0]\nattenuation = [1.0, 0.0, 1.0]\n\n\
         [[object]]\ntype = \"plane\"\npoint = [0, 1, 0]\nnormal = [0, 1, 0]\n",
    )
    .unwrap();
    assert!(messages(&l).is_empty(), "{:?}", messages(&l));
}

/// kd + ks = 0.7 + 0.5 = 1.2 in red (and green, blue) is more light out than in.
#[test]
fn energy_over_one() {
    let (_dir, l) = load_file(
        "[[light]]\ntype = \"ambient\"\n\n[material.hot]\ndiffuse = [0.7, 0.2, 0.2]\nspecular = 0.5\n\n\
         [[object]]\ntype = \"plane\"\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\nmaterial = \"hot\"\n",
    );
    let w = warnings(&l);
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(
        w[0].location
            .ends_with("scene.toml:5:11: [material.hot] key `diffuse`"),
        "{}",
        w[0]
    );
    assert!(
        w[0].message.contains("over 1 in the red channel"),
        "{}",
        w[0]
    );
}

/// The load-time warning about `inner` ≥ `cutoff` is part of `warnings` too.
#[test]
fn load_time_warnings_are_included() {
    let l = load_text(
        "[[light]]\ntype = \"spot\"\nposition = [0, 4, 0]\ndirection = [0, -1, 0]\ncutoff = 30.0\ninner = 30.0\n\n\
         [[object]]\ntype = \"plane\"\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\n",
    )
    .unwrap();
    let w = warnings(&l);
    assert_eq!(w, l.warnings);
    assert_eq!(w.len(), 1);
}

/// No lights: everything but emission is black.
#[test]
fn no_lights() {
    let l = load_text("[[object]]\ntype = \"sphere\"\ncenter = [0, 0, 0]\nradius = 1\n").unwrap();
    let w = messages(&l);
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(w[0].contains("no lights"), "{w:?}");
}

/// The summary counts lights and objects by type, materials, triangles and the bounds.
#[test]
fn summary_counts() {
    let text =
        "[[light]]\ntype = \"ambient\"\n\n[[light]]\ntype = \"point\"\nposition = [0, 5, 0]\n\n\
                [[light]]\ntype = \"point\"\nposition = [0, 6, 0]\n\n[[light]]\ntype = \"spot\"\n\
                position = [0, 4, 0]\ndirection = [0, -1, 0]\ncutoff = 20.0\n\n\
                [[object]]\ntype = \"sphere\"\ncenter = [3, 0, 0]\nradius = 1\n\n\
                [[object]]\ntype = \"plane\"\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\n\n\
                [[object]]\ntype = \"mesh\"\nfile = \"mapped.obj\"\n";
    let l = load_str(text, &data().join("scene.toml"), &LoadOptions::default()).unwrap();
    let s = summary(&l.scene);
    assert_eq!(
        (
            s.ambient_lights,
            s.point_lights,
            s.directional_lights,
            s.spot_lights
        ),
        (1, 2, 0, 1)
    );
    assert_eq!((s.spheres, s.planes, s.meshes, s.triangles), (1, 1, 1, 4));
    // The sphere at (3,0,0) r 1 and the unit square at z = 0: (0,−1,−1) to (4,1,1).
    let (lo, hi) = s.bounds.unwrap();
    assert_eq!(
        (lo.to_array(), hi.to_array()),
        ([0.0, -1.0, -1.0], [4.0, 1.0, 1.0])
    );
    // shiny, plain, both and the default for `undefined_one`.
    assert_eq!(s.materials, 4);
    let text = s.to_string();
    assert!(
        text.starts_with("lights: 4 (1 ambient, 2 point, 0 directional, 1 spot)\n"),
        "{text}"
    );
    assert!(
        text.contains("objects: 3 (1 sphere, 1 plane, 1 mesh)\n"),
        "{text}"
    );
    assert!(text.contains("triangles: 4\n"), "{text}");
    assert!(text.contains("bounds: [0, -1, -1] to [4, 1, 1]"), "{text}");
}

/// A camera, a point light and one plane y = 0 whose material `m` has the lines `material`.
fn plane_scene(camera_y: f32, light_y: f32, material: &str) -> String {
    format!(
        "[camera]\neye = [0.0, {camera_y}, 5.0]\ntarget = [0.0, 0.0, 0.0]\n\n\
         [[light]]\ntype = \"point\"\nposition = [0.0, {light_y}, 0.0]\n\n\
         [material.m]\n{material}\n\n\
         [[object]]\ntype = \"plane\"\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\nmaterial = \"m\"\n"
    )
}

/// Shininess 0 with a specular colour: S = max(0, r·v)^0 = 1 everywhere lit, a trap named at
/// the material's `shininess` key (line 12: camera 1–3, light 5–7, [material.m] from 9).
#[test]
fn shininess_zero_is_a_trap() {
    let (_dir, l) = load_file(&plane_scene(
        2.0,
        3.0,
        "diffuse = 0.5\nspecular = 0.5\nshininess = 0.0",
    ));
    let w = warnings(&l);
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(
        w[0].location
            .ends_with("scene.toml:12:13: [material.m] key `shininess`"),
        "{}",
        w[0]
    );
    assert!(w[0].message.contains("whole lit side"), "{}", w[0]);
}

/// Shininess 0 without a specular colour changes nothing: no warning.
#[test]
fn shininess_zero_without_specular_is_quiet() {
    let l = load_text(&plane_scene(2.0, 3.0, "diffuse = 0.5\nshininess = 0.0")).unwrap();
    assert!(messages(&l).is_empty(), "{:?}", messages(&l));
}

/// A camera above the plane y = 0 and a light below it: the side the camera sees has n·l < 0
/// for that light.
#[test]
fn light_behind_a_plane_is_a_trap() {
    let l = load_text(&plane_scene(2.0, -3.0, "diffuse = 0.5")).unwrap();
    let w = messages(&l);
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(w[0].contains("[[light]] #1 key `position`"), "{w:?}");
    assert!(
        w[0].contains("far side of the plane [[object]] #1"),
        "{w:?}"
    );
    assert!(w[0].contains("n·l gate"), "{w:?}");
}

/// A spot with cutoff 60° and exponent 20: cos(60°)^20 = 0.5^20 = 9.5e-7 < 1/255, the edge is
/// invisible; the light is gone by acos((1/255)^(1/20)) = acos(0.7581) = 40.7°.
#[test]
fn spot_exponent_hiding_the_edge_is_a_trap() {
    let l = load_text(
        "[[light]]\ntype = \"spot\"\nposition = [0.0, 3.0, 0.0]\ndirection = [0, -1, 0]\n\
         cutoff = 60.0\nexponent = 20.0\n\n\
         [[object]]\ntype = \"sphere\"\ncenter = [0, 0, 0]\nradius = 1.0\n",
    )
    .unwrap();
    let w = messages(&l);
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(w[0].contains("key `exponent`"), "{w:?}");
    assert!(w[0].contains("cos(60.0°)^20 = 9.54e-7"), "{w:?}");
    assert!(w[0].contains("gone by 40.7°"), "{w:?}");
}

/// cutoff 30° with exponent 2: cos(30°)² = 0.75, well visible: no warning.
#[test]
fn mild_spot_exponent_is_quiet() {
    let l = load_text(
        "[[light]]\ntype = \"spot\"\nposition = [0.0, 3.0, 0.0]\ndirection = [0, -1, 0]\n\
         cutoff = 30.0\nexponent = 2.0\n\n\
         [[object]]\ntype = \"sphere\"\ncenter = [0, 0, 0]\nradius = 1.0\n",
    )
    .unwrap();
    assert!(messages(&l).is_empty(), "{:?}", messages(&l));
}

/// A small but non-zero constant term still blows up: [0.001, 0, 1] with a plane 0.01 away
/// gives att = 1/(0.001 + 0.0001) = 909 > 100.
#[test]
fn small_constant_term_still_explodes() {
    let l = load_text(
        "[[light]]\ntype = \"point\"\nposition = [0.0, 1.01, 0.0]\nattenuation = [0.001, 0.0, 1.0]\n\n\
         [[object]]\ntype = \"plane\"\npoint = [0, 1, 0]\nnormal = [0, 1, 0]\n",
    )
    .unwrap();
    let w = messages(&l);
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(w[0].contains("att = 9.09"), "{w:?}");
}
