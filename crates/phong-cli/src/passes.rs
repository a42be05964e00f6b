//! `phong render --passes LIST`: one extra image per pass, beside the main output
//! (`out.png` → `out.ambient.exr`, `out.light1.exr`, `out.normal.exr`, …).
//!
//! - Lighting passes (`emission`, `ambient`, `diffuse`, `specular`, `reflection`,
//!   `transmission`, `light:N`): the scene rendered again through the `Renderer` trait by the
//!   `--backend` back end, once per pass, with `scene.settings.terms` narrowed to that pass
//!   ([`TermMask`]: applied at the camera ray's first hit, the whole model beyond). Always
//!   linear float EXR, unclamped, so they add up: emission + ambient + diffuse + specular +
//!   reflection + transmission is the main image, and so is every `light:N` plus emission,
//!   reflection and transmission (within float rounding; the mean over samples is linear, so
//!   anti-aliasing keeps the sum). Emission owns the background seen by camera rays that miss.
//!   `light:N` counts the scene's lights from 1 in file order (`[[light]] #N`).
//! - Data passes (`normal`, `depth`): from the ray tracer's geometry whatever the back end, one
//!   ray per pixel through its centre: the world-space shading normal as the surface defines it
//!   (not flipped towards the camera; 0 where the ray misses) and the distance along the ray to
//!   the first hit (+∞ where it misses). EXR, the depth in all three channels.

use crate::args::BackendKind;
use crate::backend;
use anyhow::{anyhow, Context, Result};
use phong_model::{Color, Image, NoProgress, OutputTransform, Scene, TermMask, Vec3};
use phong_trace::{Ray, Tracer};
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// One pass.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pass {
    /// `ke`, and the background where camera rays miss.
    Emission,
    /// The ambient terms.
    Ambient,
    /// The diffuse terms.
    Diffuse,
    /// The specular terms.
    Specular,
    /// `kr` times what the mirror ray sees.
    Reflection,
    /// `kt` times what the refracted ray sees.
    Transmission,
    /// Ambient, diffuse and specular of light N alone (counted from 1).
    Light(usize),
    /// The world-space normal at the first hit.
    Normal,
    /// The distance to the first hit.
    Depth,
}

/// The names `--passes` takes (besides `light:N`).
const NAMES: [(&str, Pass); 8] = [
    ("emission", Pass::Emission),
    ("ambient", Pass::Ambient),
    ("diffuse", Pass::Diffuse),
    ("specular", Pass::Specular),
    ("reflection", Pass::Reflection),
    ("transmission", Pass::Transmission),
    ("normal", Pass::Normal),
    ("depth", Pass::Depth),
];

/// A comma-separated list of passes, as `--passes` takes it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PassList(pub Vec<Pass>);

/// Parses `--passes`: names from [`NAMES`] and `light:N` (N ≥ 1), separated by commas.
pub fn parse_list(text: &str) -> Result<PassList, String> {
    let mut out = Vec::new();
    for item in text.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let pass = if let Some(n) = item.strip_prefix("light:") {
            match n.parse::<usize>() {
                Ok(n) if n >= 1 => Pass::Light(n),
                _ => {
                    return Err(format!(
                        "{item:?}: light:N needs N = 1, 2, … (the [[light]] number)"
                    ))
                }
            }
        } else {
            match NAMES.iter().find(|(name, _)| *name == item) {
                Some((_, p)) => *p,
                None => {
                    let names: Vec<&str> = NAMES.iter().map(|(n, _)| *n).collect();
                    return Err(format!(
                        "unknown pass {item:?}; the passes are {} and light:N",
                        names.join(", ")
                    ));
                }
            }
        };
        if !out.contains(&pass) {
            out.push(pass);
        }
    }
    if out.is_empty() {
        return Err("no passes given; e.g. --passes ambient,diffuse,specular".into());
    }
    Ok(PassList(out))
}

impl Pass {
    /// The name in the file (`ambient`, `light1`, …).
    pub fn file_name(self) -> String {
        match self {
            Pass::Light(n) => format!("light{n}"),
            other => NAMES
                .iter()
                .find(|(_, p)| *p == other)
                .map_or("pass", |(n, _)| n)
                .to_owned(),
        }
    }

    /// The mask of a lighting pass; `None` for a data pass.
    pub fn mask(self) -> Option<TermMask> {
        let mut m = TermMask::NONE;
        match self {
            Pass::Emission => m.emission = true,
            Pass::Ambient => m.ambient = true,
            Pass::Diffuse => m.diffuse = true,
            Pass::Specular => m.specular = true,
            Pass::Reflection => m.reflection = true,
            Pass::Transmission => m.transmission = true,
            Pass::Light(n) => m = TermMask::light_only(n - 1),
            Pass::Normal | Pass::Depth => return None,
        }
        Some(m)
    }
}

/// Where pass `pass` of the main output `main` goes: beside it, `STEM.NAME.exr`.
pub fn path_for(main: &Path, pass: Pass) -> PathBuf {
    let stem = main
        .file_stem()
        .map_or_else(|| "render".into(), |s| s.to_string_lossy().into_owned());
    main.with_file_name(format!("{stem}.{}.exr", pass.file_name()))
}

/// Whether `path` names a PNG (case-insensitive extension).
fn is_png(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png"))
}

/// Refuses a `light:N` beyond the scene's lights (before anything is rendered).
pub fn check(list: &PassList, scene: &Scene) -> Result<()> {
    let count = scene.lights.len();
    for p in &list.0 {
        if let Pass::Light(n) = *p {
            if n > count {
                return Err(anyhow!(
                    "--passes light:{n}: the scene has {count} light{} (light:1 … light:{count})",
                    if count == 1 { "" } else { "s" }
                ));
            }
        }
    }
    Ok(())
}

/// Renders and writes every pass of `list` beside `main`; returns the files written. Runs on
/// the caller's thread pool.
pub fn write_all(
    list: &PassList,
    scene: &Arc<Scene>,
    kind: BackendKind,
    main: &Path,
) -> Result<Vec<PathBuf>> {
    let mut written = Vec::new();
    for &pass in &list.0 {
        let image = match pass.mask() {
            Some(mask) => lighting(scene, kind, mask)?,
            None => data(scene, pass)?,
        };
        let path = path_for(main, pass);
        // EXR ignores the transform; the argument only picks the encoder's signature.
        phong_output::write_image(&path, &image, OutputTransform::Linear)
            .with_context(|| format!("could not write the {} pass", pass.file_name()))?;
        written.push(path);
        // Beside a PNG main image, a lighting pass also gets an 8-bit preview through the
        // scene's output transform, to look at (the EXR is the one that adds up).
        if pass.mask().is_some() && is_png(main) {
            let preview = path_for(main, pass).with_extension("png");
            phong_output::write_image(&preview, &image, scene.settings.output)
                .with_context(|| format!("could not write the {} preview", pass.file_name()))?;
            written.push(preview);
        }
    }
    Ok(written)
}

/// The scene rendered by `kind` with only `mask` kept.
fn lighting(scene: &Arc<Scene>, kind: BackendKind, mask: TermMask) -> Result<Image> {
    let mut narrowed = Scene::clone(scene);
    narrowed.settings.terms = mask;
    let mut renderer = backend::create(kind, Arc::new(narrowed))?;
    Ok(renderer.render(&NoProgress)?)
}

/// A data pass from the tracer's geometry: one ray through each pixel centre.
fn data(scene: &Arc<Scene>, pass: Pass) -> Result<Image> {
    let tracer = Tracer::new(scene.clone())?;
    let accel = tracer.accel();
    let s = &scene.settings;
    let (w, h) = (s.width, s.height);
    let cam = scene.camera.rays(w, h);
    /// The pixel centre, as the renderers' one-sample ray.
    const CENTRE: f32 = 0.5;
    let mut image = Image::new(w, h);
    image
        .pixels
        .par_chunks_mut(w as usize)
        .enumerate()
        .for_each(|(y, row)| {
            for (x, px) in row.iter_mut().enumerate() {
                let dir = cam.direction(x as f32 + CENTRE, y as f32 + CENTRE);
                let ray = Ray::new(cam.eye, dir);
                let hit = accel.intersect(&ray);
                *px = match (pass, hit) {
                    (Pass::Normal, Some(hit)) => accel.surface(&ray, &hit).shading_normal,
                    (Pass::Normal, None) => Color::ZERO,
                    (_, Some(hit)) => Vec3::splat(hit.t),
                    (_, None) => Vec3::splat(f32::INFINITY),
                };
            }
        });
    Ok(image)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_names_and_lights() {
        let list = parse_list("ambient, light:2,depth,ambient").expect("a valid list");
        assert_eq!(list.0, vec![Pass::Ambient, Pass::Light(2), Pass::Depth]);
    }

    #[test]
    fn refuses_unknown_names_and_light_zero() {
        assert!(parse_list("ambiant").is_err_and(|e| e.contains("unknown pass")));
        assert!(parse_list("light:0").is_err());
        assert!(parse_list(",").is_err());
    }

    #[test]
    fn files_go_beside_the_output() {
        let p = path_for(Path::new("out/frame.png"), Pass::Light(1));
        assert_eq!(p, Path::new("out/frame.light1.exr"));
        let p = path_for(Path::new("frame.exr"), Pass::Normal);
        assert_eq!(p, Path::new("frame.normal.exr"));
    }

    #[test]
    fn light_pass_masks_the_zero_based_light() {
        assert_eq!(Pass::Light(3).mask(), Some(TermMask::light_only(2)));
        assert_eq!(Pass::Depth.mask(), None);
    }
}
