//! Every glTF and GLB file of the shared test assets: the valid sets load and render to finite
//! pixels, the glTF-Validator's corpus loads or fails with an error (never a panic), and every
//! scene that loads is consistent (indices in range, finite vertex data, materials in range).
//! Skips with a message where `<workspace>/../shared/assets` is missing.

use phong_model::{Light, Object, Renderer, Scene};
use phong_scene::{load, LoadOptions};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The tiny render every loaded valid scene gets.
const SIZE: (u32, u32) = (64, 48);

/// Files of the valid sets that cannot load, and why (each must fail, with this in its error).
const EXPECTED_FAILURES: [(&str, &str); 2] = [
    // The JSON of Lantern without its .bin and images: what a material or mesh reads must be an
    // error (its materials come first, so the missing base colour image is named).
    ("Lantern.gltf", "cannot be read"),
    // POSITION's `max` has 2 components: the gltf crate's validation refuses it.
    ("minimal_accessor_invalid.gltf", "not valid glTF"),
];

fn assets() -> Option<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/assets");
    if root.is_dir() {
        Some(root)
    } else {
        eprintln!("skipped: {} is missing", root.display());
        None
    }
}

fn gltf_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut paths: Vec<PathBuf> = entries.flatten().map(|e| e.path()).collect();
    paths.sort();
    for p in paths {
        if p.is_dir() {
            gltf_files(&p, out);
        } else if matches!(
            p.extension().and_then(|e| e.to_str()),
            Some("gltf") | Some("glb")
        ) {
            out.push(p);
        }
    }
}

/// What is wrong with a loaded scene, if anything.
fn inconsistency(scene: &Scene) -> Option<String> {
    let materials = scene.materials.len();
    for o in &scene.objects {
        let Object::Mesh(m) = o else { continue };
        let n = m.positions.len();
        if m.triangles.iter().flatten().any(|&i| i as usize >= n) {
            return Some("an index out of range".into());
        }
        if m.triangle_materials.len() != m.triangles.len()
            || m.triangle_materials
                .iter()
                .any(|&t| t as usize >= materials)
        {
            return Some("a material out of range".into());
        }
        for (what, len) in [
            ("normals", m.normals.len()),
            ("uvs", m.uvs.len()),
            ("tangents", m.tangents.len()),
        ] {
            if len != 0 && len != n {
                return Some(format!("{len} {what} for {n} positions"));
            }
        }
        let finite = m.positions.iter().all(|p| p.is_finite())
            && m.normals.iter().all(|p| p.is_finite())
            && m.uvs.iter().all(|p| p.is_finite())
            && m.tangents.iter().all(|p| p.is_finite());
        if !finite {
            return Some("a value that is not finite".into());
        }
    }
    let lights_finite = scene.lights.iter().all(|l| match l {
        Light::Ambient(a) => a.color.is_finite(),
        Light::Point(p) => p.position.is_finite() && p.diffuse.is_finite(),
        Light::Directional(d) => d.direction.is_finite() && d.diffuse.is_finite(),
        Light::Spot(s) => s.position.is_finite() && s.direction.is_finite(),
    });
    let c = &scene.camera;
    if !(lights_finite && c.eye.is_finite() && c.target.is_finite() && c.up.is_finite()) {
        return Some("a light or the camera is not finite".into());
    }
    None
}

/// Loads under `catch_unwind`: `Err(None)` is a panic, `Err(Some(message))` an error.
fn try_load(path: &Path) -> Result<Scene, Option<String>> {
    match catch_unwind(AssertUnwindSafe(|| load(path, &LoadOptions::default()))) {
        Ok(Ok(l)) => Ok(l.scene),
        Ok(Err(e)) => Err(Some(e.to_string())),
        Err(_) => Err(None),
    }
}

/// Renders `scene` small with the ray tracer; whether every pixel is finite.
fn renders_finite(mut scene: Scene) -> bool {
    (scene.settings.width, scene.settings.height) = SIZE;
    let mut tracer = phong_trace::Tracer::new(Arc::new(scene)).expect("the tracer accepts it");
    let image = tracer
        .render(&phong_model::NoProgress)
        .expect("the render finishes");
    image.pixels.iter().all(|p| p.is_finite())
}

/// The valid sets: everything loads (but the two known broken files), is consistent and
/// renders finite pixels; the vehicle has all its meshes.
#[test]
fn valid_sets_load_and_render() {
    let Some(root) = assets() else { return };
    let mut files = Vec::new();
    for set in [
        "khronos-gltf-samples",
        "gltf-rs-tests",
        "openmaterial-validation",
    ] {
        gltf_files(&root.join(set), &mut files);
    }
    assert!(files.len() >= 15, "found only {} files", files.len());
    for f in &files {
        let name = f.file_name().unwrap().to_string_lossy().into_owned();
        let expected = EXPECTED_FAILURES.iter().find(|(n, _)| *n == name);
        match (try_load(f), expected) {
            (Ok(scene), None) => {
                assert_eq!(inconsistency(&scene), None, "{name}");
                assert!(renders_finite(scene), "{name}: a pixel is not finite");
            }
            (Err(Some(e)), Some((_, why))) => assert!(e.contains(why), "{name}: {e}"),
            (Err(None), _) => panic!("{name}: loading panicked"),
            (Ok(_), Some(_)) => panic!("{name} was expected to fail"),
            (Err(Some(e)), None) => panic!("{name}: {e}"),
        }
    }
}

/// The vehicle: 42,500 triangles, as the assets README counts them over its 83 nodes.
#[test]
fn vehicle_has_every_triangle() {
    let Some(root) = assets() else { return };
    let path = root.join("openmaterial-validation/objects/vehicle_example.gltf");
    let scene = try_load(&path).expect("the vehicle loads");
    assert_eq!(scene.triangle_count(), 42_500);
}

/// `numErrors` of a validator report (`None` where there is none).
fn report_errors(file: &Path) -> Option<u64> {
    let stem = file.file_name()?.to_string_lossy().into_owned();
    let report = file.with_file_name(format!("{stem}.report.json"));
    let text = std::fs::read_to_string(report).ok()?;
    let at = text.find("\"numErrors\"")?;
    let rest = text[at..].split(':').nth(1)?;
    rest.trim()
        .split(|c: char| !c.is_ascii_digit())
        .next()?
        .parse()
        .ok()
}

/// The validator corpus: no panic, every loaded scene consistent; prints the counts that
/// `docs/gltf.md` gives, and every invalid file that loads, for the note on why it is harmless.
#[test]
fn validator_corpus_never_panics() {
    let Some(root) = assets() else { return };
    let mut files = Vec::new();
    gltf_files(&root.join("gltf-validator-tests"), &mut files);
    assert!(files.len() > 100, "found only {} files", files.len());
    let (mut invalid, mut rejected, mut valid, mut valid_loaded) = (0, 0, 0, 0);
    for f in &files {
        let shown = f.strip_prefix(&root).unwrap_or(f).display().to_string();
        let errors = report_errors(f);
        let outcome = try_load(f);
        if let Ok(scene) = &outcome {
            assert_eq!(inconsistency(scene), None, "{shown}");
        }
        assert!(!matches!(outcome, Err(None)), "{shown}: loading panicked");
        match errors {
            Some(0) => {
                valid += 1;
                match &outcome {
                    Ok(_) => valid_loaded += 1,
                    Err(e) => println!("valid but rejected: {shown}: {e:?}"),
                }
            }
            Some(_) => {
                invalid += 1;
                match &outcome {
                    Ok(_) => println!("invalid but accepted: {shown}"),
                    Err(_) => rejected += 1,
                }
            }
            None => {}
        }
    }
    println!("validator corpus: {invalid} invalid, {rejected} rejected; {valid} valid, {valid_loaded} loaded");
    assert!(invalid > 0 && rejected > 0);
}
