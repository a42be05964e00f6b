//! `phong explain SCENE --pixel X,Y [--json]`: what one pixel is made of. The tracer re-traces
//! the pixel recording every step (`phong_trace::explain`): the primary ray's hit, each light's
//! `l`, `r` or `h`, `d`, `att`, spot factor, visibility and terms, emission, the mirror and
//! refracted rays (recursively, indented), the sum and the 8-bit value. The back end `--backend`
//! names renders the pixel too and its value is reported beside, with a note where they differ.
//! The traps of the model that matter at the pixel are named (`explain/traps.rs`).

mod json;
mod text;
mod traps;

use crate::args::{BackendKind, Overrides};
use crate::{backend, setup};
use anyhow::{anyhow, Result};
use clap::Args;
use phong_model::{Color, Scene};
use phong_trace::{PixelExplanation, Tracer};
use std::path::PathBuf;
use std::sync::Arc;

/// `phong explain`.
#[derive(Clone, Debug, Args)]
pub struct ExplainArgs {
    /// The scene (.toml) or model (.obj); without it, the built-in demo scene.
    pub scene: Option<PathBuf>,
    /// The pixel to explain, `X,Y` from the top-left corner (0,0).
    #[arg(long, value_name = "X,Y", value_parser = parse_pixel)]
    pub pixel: (u32, u32),
    /// Print one JSON object (a stable nested structure) instead of text.
    #[arg(long)]
    pub json: bool,
    /// Overrides of the scene's settings (as for `render`).
    #[command(flatten)]
    pub overrides: Overrides,
}

/// Parses `X,Y` (two whole numbers).
fn parse_pixel(text: &str) -> Result<(u32, u32), String> {
    let bad = || format!("{text:?}: give the pixel as X,Y, two whole numbers such as 120,45");
    let (x, y) = text.split_once(',').ok_or_else(bad)?;
    let x = x.trim().parse().map_err(|_| bad())?;
    let y = y.trim().parse().map_err(|_| bad())?;
    Ok((x, y))
}

/// What the chosen back end wrote at the pixel.
pub struct BackendValue {
    /// The back end's name.
    pub name: &'static str,
    /// Its linear colour there.
    pub linear: Color,
    /// Through the output transform.
    pub rgb8: [u8; 3],
}

/// Everything `explain` reports.
pub struct Report<'a> {
    /// The scene.
    pub scene: &'a Scene,
    /// The traced explanation.
    pub explanation: PixelExplanation,
    /// The pixel's 8-bit value from the explanation.
    pub rgb8: [u8; 3],
    /// The back end's value.
    pub backend: BackendValue,
    /// The traps of the model that matter at this pixel.
    pub warnings: Vec<String>,
}

impl Report<'_> {
    /// Whether the back end wrote exactly the explained 8-bit value.
    pub fn agrees(&self) -> bool {
        self.backend.rgb8 == self.rgb8
    }
}

/// Runs `phong explain`.
pub fn run(args: ExplainArgs) -> Result<()> {
    let limits = setup::limits()?;
    let mut loaded = setup::load(args.scene.as_deref(), limits)?;
    setup::apply(&mut loaded.scene, &args.overrides, &limits)?;
    let s = &loaded.scene.settings;
    let (x, y) = args.pixel;
    if x >= s.width || y >= s.height {
        return Err(anyhow!(
            "--pixel {x},{y} is outside the {}×{} image: x must be below {} and y below {}",
            s.width,
            s.height,
            s.width,
            s.height
        ));
    }
    let scene = Arc::new(loaded.scene);
    let pool = setup::thread_pool(args.overrides.threads)?;
    let (explanation, backend) = pool.install(|| -> Result<_> {
        let tracer = Tracer::new(scene.clone())?;
        let explanation = tracer
            .explain_pixel(x, y)
            .ok_or_else(|| anyhow!("--pixel {x},{y} is outside the image"))?;
        let linear = backend_value(args.overrides.backend, &tracer, &scene, x, y)?;
        Ok((explanation, linear))
    })?;
    let transform = scene.settings.output;
    let report = Report {
        rgb8: transform.to_rgb8(explanation.color),
        warnings: traps::at_pixel(&scene, &explanation),
        backend: BackendValue {
            name: args.overrides.backend.name(),
            linear: backend,
            rgb8: transform.to_rgb8(backend),
        },
        scene: &scene,
        explanation,
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&json::report(&report))?);
    } else {
        print!("{}", text::report(&report));
    }
    Ok(())
}

/// The linear colour `kind` writes at `(x, y)`. The tracer traces the pixel's block exactly
/// as a full render does (`Tracer::trace_pixel`); other back ends render the whole image.
fn backend_value(
    kind: BackendKind,
    tracer: &Tracer,
    scene: &Arc<Scene>,
    x: u32,
    y: u32,
) -> Result<Color> {
    if kind == BackendKind::Trace {
        return Ok(tracer.trace_pixel(x, y));
    }
    let mut renderer = backend::create(kind, scene.clone())?;
    let image = renderer.render(&phong_model::NoProgress)?;
    Ok(image.get(x, y))
}

#[cfg(test)]
mod tests {
    use super::parse_pixel;

    #[test]
    fn pixel_parses_with_spaces() {
        assert_eq!(parse_pixel("12, 7"), Ok((12, 7)));
    }

    #[test]
    fn pixel_needs_two_numbers() {
        assert!(parse_pixel("12").is_err());
        assert!(parse_pixel("-1,3").is_err());
        assert!(parse_pixel("a,b").is_err());
    }
}
