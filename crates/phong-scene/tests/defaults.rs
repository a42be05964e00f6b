//! Defaults resolve as `MODEL.md` says, and degrees in the file are radians in the scene.

mod common;

use common::{close, load_text};
use glam::Vec3;
use phong_model::{Camera, Light, Material, Object, RenderSettings};

fn only_light(text: &str) -> Light {
    let l = load_text(text).unwrap();
    assert_eq!(l.scene.lights.len(), 1);
    l.scene.lights[0].clone()
}

/// `diffuse` and `specular` default to color·intensity: [0.5, 0.25, 1] · 2 = [1, 0.5, 2];
/// the per-light ambient to black; attenuation to [1, 0, 0] without a range.
#[test]
fn light_colours_default_to_color_times_intensity() {
    let Light::Point(p) = only_light(
        "[[light]]\ntype = \"point\"\nposition = [1, 2, 3]\ncolor = [0.5, 0.25, 1.0]\nintensity = 2.0\n",
    ) else {
        panic!("not a point light")
    };
    assert_eq!(p.diffuse, Vec3::new(1.0, 0.5, 2.0));
    assert_eq!(p.specular, Vec3::new(1.0, 0.5, 2.0));
    assert_eq!(p.ambient, Vec3::ZERO);
    assert_eq!(p.attenuation.coefficients, [1.0, 0.0, 0.0]);
    assert_eq!(p.attenuation.range, None);
    assert_eq!(p.position, Vec3::new(1.0, 2.0, 3.0));
}

/// An explicit `diffuse` is used as written; `specular` still defaults to color·intensity.
#[test]
fn explicit_diffuse_is_kept() {
    let Light::Point(p) = only_light(
        "[[light]]\ntype = \"point\"\nposition = [0, 1, 0]\nintensity = 3.0\ndiffuse = [0.1, 0.2, 0.3]\n",
    ) else {
        panic!("not a point light")
    };
    assert_eq!(p.diffuse, Vec3::new(0.1, 0.2, 0.3));
    assert_eq!(p.specular, Vec3::splat(3.0));
}

/// An ambient light is La = color·intensity, and one number is a grey.
#[test]
fn ambient_light_and_grey() {
    let Light::Ambient(a) =
        only_light("[[light]]\ntype = \"ambient\"\ncolor = 0.2\nintensity = 0.5\n")
    else {
        panic!("not an ambient light")
    };
    assert!(close(a.color, Vec3::splat(0.1), 1e-7));
}

/// A directional light's direction is normalized: (0, −3, 4)/5.
#[test]
fn directional_direction_is_unit() {
    let Light::Directional(d) =
        only_light("[[light]]\ntype = \"directional\"\ndirection = [0, -3, 4]\n")
    else {
        panic!("not a directional light")
    };
    assert!(close(d.direction, Vec3::new(0.0, -0.6, 0.8), 1e-6));
}

/// Degrees become radians once: cutoff 60° is cos 0.5, inner 30° is cos √3/2; fov 60° is π/3.
#[test]
fn degrees_become_radians() {
    let l = load_text(
        "[camera]\nfov = 60.0\n\n[[light]]\ntype = \"spot\"\nposition = [0, 4, 0]\n\
         direction = [0, -1, 0]\ncutoff = 60.0\ninner = 30.0\nexponent = 2.0\n",
    )
    .unwrap();
    assert!((l.scene.camera.fov - std::f32::consts::FRAC_PI_3).abs() < 1e-6);
    let Light::Spot(s) = &l.scene.lights[0] else {
        panic!("not a spot light")
    };
    assert!((s.cone.cos_cutoff - 0.5).abs() < 1e-6);
    assert!((s.cone.cos_inner.unwrap() - 3f32.sqrt() / 2.0).abs() < 1e-6);
    assert_eq!(s.cone.exponent, 2.0);
    assert!(l.warnings.is_empty());
}

/// `inner` ≥ `cutoff` is a warning at the `inner` line, and the soft edge is dropped.
#[test]
fn inner_not_below_cutoff_warns_and_drops_the_edge() {
    let l = load_text(
        "[[light]]\ntype = \"spot\"\nposition = [0, 4, 0]\ndirection = [0, -1, 0]\ncutoff = 30.0\ninner = 35.0\n",
    )
    .unwrap();
    let Light::Spot(s) = &l.scene.lights[0] else {
        panic!("not a spot light")
    };
    assert_eq!(s.cone.cos_inner, None);
    assert_eq!(l.warnings.len(), 1);
    assert!(
        l.warnings[0].location.starts_with("scene.toml:6:9"),
        "{}",
        l.warnings[0]
    );
    assert!(l.warnings[0].message.contains("hard edge"));
}

/// A material's ambient is its diffuse when not given; the rest default as in `MODEL.md`.
#[test]
fn material_ambient_defaults_to_diffuse() {
    let l = load_text("[material.m]\ndiffuse = [0.3, 0.6, 0.9]\n").unwrap();
    let m = &l.scene.materials[0];
    assert_eq!(m.name, "m");
    assert_eq!(m.ambient, Vec3::new(0.3, 0.6, 0.9));
    assert_eq!(m.specular, Vec3::ZERO);
    assert_eq!(m.shininess, 32.0);
    assert_eq!(m.emission, Vec3::ZERO);
    assert_eq!(m.ior, 1.5);
    assert!(m.diffuse_map.is_none());
}

/// An empty file resolves to the example camera, the default settings (shadows unset) and the
/// default material.
#[test]
fn empty_file_defaults() {
    let l = load_text("").unwrap();
    assert_eq!(l.scene.camera, Camera::default());
    assert_eq!(l.scene.camera.eye, Vec3::new(0.0, 1.0, 5.0));
    assert_eq!(l.scene.settings, RenderSettings::default());
    assert_eq!(l.scene.settings.shadows, None);
    assert_eq!(l.scene.materials, vec![Material::default()]);
}

/// `[render]` values are taken as written.
#[test]
fn render_settings() {
    let l = load_text(
        "[render]\nwidth = 320\nheight = 200\nbackground = 0.5\noutput = \"linear\"\n\
         specular = \"blinn\"\nsamples = 4\nshadows = false\nmax_depth = 2\n",
    )
    .unwrap();
    let s = &l.scene.settings;
    assert_eq!(
        (s.width, s.height, s.samples, s.max_depth),
        (320, 200, 4, 2)
    );
    assert_eq!(s.background, Vec3::splat(0.5));
    assert_eq!(s.output, phong_model::OutputTransform::Linear);
    assert_eq!(s.specular, phong_model::SpecularModel::Blinn);
    assert_eq!(s.shadows, Some(false));
}

/// An object without `material` gets the built-in default, named "default", once; objects
/// are two-sided unless told otherwise.
#[test]
fn objects_get_the_default_material() {
    let l = load_text(
        "[material.red]\ndiffuse = [1, 0, 0]\n\n[[object]]\ntype = \"sphere\"\ncenter = [0, 0, 0]\n\
         radius = 1\n\n[[object]]\ntype = \"plane\"\npoint = [0, -1, 0]\nnormal = [0, 2, 0]\n\
         two_sided = false\n",
    )
    .unwrap();
    assert_eq!(l.scene.materials.len(), 2);
    assert_eq!(l.scene.materials[1], Material::default());
    let (Object::Sphere(s), Object::Plane(p)) = (&l.scene.objects[0], &l.scene.objects[1]) else {
        panic!("wrong objects")
    };
    assert_eq!((s.material, p.material), (1, 1));
    assert!(s.two_sided);
    assert!(!p.two_sided);
    assert_eq!(p.normal, Vec3::Y);
}

/// A material named `default` in the file is the one objects without `material` use.
#[test]
fn file_default_material_wins() {
    let l = load_text(
        "[material.default]\ndiffuse = 0.25\n\n[[object]]\ntype = \"sphere\"\ncenter = [0, 0, 0]\nradius = 1\n",
    )
    .unwrap();
    assert_eq!(l.scene.materials.len(), 1);
    assert_eq!(l.scene.materials[0].diffuse, Vec3::splat(0.25));
}

/// Materials keep the order the file writes them in, not alphabetical order.
#[test]
fn materials_keep_file_order() {
    let l = load_text("[material.zinc]\n[material.amber]\n[material.moss]\n").unwrap();
    let names: Vec<&str> = l.scene.materials.iter().map(|m| m.name.as_str()).collect();
    assert_eq!(names, ["zinc", "amber", "moss"]);
}
