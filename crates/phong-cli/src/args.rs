//! The command line, declared with clap.

use clap::{Args, Parser, Subcommand, ValueEnum};
use std::path::PathBuf;

/// phong: a renderer of the Phong lighting model. With no command, renders the built-in demo
/// scene to render.png.
#[derive(Debug, Parser)]
#[command(name = "phong", version, about, long_about = None)]
pub struct Cli {
    /// What to do (default: `render` the demo scene).
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Render a scene file (TOML) or a model (OBJ) to PNG or EXR.
    Render(RenderArgs),
    /// Validate a scene, print a summary and warn about likely mistakes.
    Check(CheckArgs),
    /// Time a back end on a scene: load once, render N frames, print median/min/max ms.
    Bench(BenchArgs),
    /// Explain one pixel: its rays, hits, every light's terms, the sum and the 8-bit value.
    Explain(crate::explain::ExplainArgs),
    /// Open the interactive viewer: orbit, edit lights and materials, switch back ends.
    View(crate::view::ViewArgs),
}

impl Default for Command {
    fn default() -> Self {
        Command::Render(RenderArgs::default())
    }
}

/// The back ends `--backend` can pick.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum BackendKind {
    /// The Whitted ray tracer (shadows, mirrors, glass).
    #[default]
    Trace,
    /// The tiled, multithreaded SIMD rasterizer (local illumination, shadow maps).
    Raster,
    /// The wgpu back end: headless, on any GPU or Mesa's software Vulkan (local illumination).
    Gpu,
}

impl BackendKind {
    /// The name as `--backend` spells it.
    pub fn name(self) -> &'static str {
        match self {
            BackendKind::Trace => "trace",
            BackendKind::Raster => "raster",
            BackendKind::Gpu => "gpu",
        }
    }
}

/// `on` or `off`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum OnOff {
    /// Enabled.
    On,
    /// Disabled.
    Off,
}

/// Settings that override the scene's `[render]` table, shared by `render` and `bench`.
#[derive(Clone, Debug, Default, Args)]
pub struct Overrides {
    /// Image width in pixels (overrides `[render] width`).
    #[arg(long, value_name = "W")]
    pub width: Option<u32>,
    /// Image height in pixels (overrides `[render] height`).
    #[arg(long, value_name = "H")]
    pub height: Option<u32>,
    /// Samples per pixel (overrides `[render] samples`).
    #[arg(long, value_name = "N")]
    pub samples: Option<u32>,
    /// Hard shadows on or off (overrides `[render] shadows`).
    #[arg(long, value_name = "on|off")]
    pub shadows: Option<OnOff>,
    /// Back end.
    #[arg(long, value_enum, default_value_t = BackendKind::Trace)]
    pub backend: BackendKind,
    /// Worker threads (default: one per core). The output is the same for any number.
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
}

/// `phong render`.
#[derive(Clone, Debug, Args)]
pub struct RenderArgs {
    /// The scene (.toml) or model (.obj); without it, the built-in demo scene.
    pub scene: Option<PathBuf>,
    /// The output image; `.png` (8-bit, the scene's output transform) or `.exr` (linear float).
    #[arg(short, long, value_name = "FILE", default_value = DEFAULT_OUTPUT)]
    pub output: PathBuf,
    /// Overrides of the scene's settings.
    #[command(flatten)]
    pub overrides: Overrides,
    /// No progress bar and no messages other than errors.
    #[arg(short, long)]
    pub quiet: bool,
    /// Also write these passes beside the output, as linear EXR (`out.png` → `out.ambient.exr`):
    /// emission, ambient, diffuse, specular, reflection, transmission, light:N, normal, depth.
    #[arg(long, value_name = "LIST", value_parser = crate::passes::parse_list)]
    pub passes: Option<crate::passes::PassList>,
    /// For a .gltf/.glb scene: view from the file's `cameras[N]`, numbered from 0 as the file
    /// numbers them (default: the first camera a node places, else the model is framed).
    #[arg(long, value_name = "N")]
    pub camera: Option<usize>,
}

/// The default output file of `phong render`.
pub const DEFAULT_OUTPUT: &str = "render.png";

impl Default for RenderArgs {
    /// `phong render` with no arguments: the demo scene to `render.png`.
    fn default() -> Self {
        RenderArgs {
            scene: None,
            output: DEFAULT_OUTPUT.into(),
            overrides: Overrides::default(),
            quiet: false,
            passes: None,
            camera: None,
        }
    }
}

/// `phong check`.
#[derive(Clone, Debug, Args)]
pub struct CheckArgs {
    /// The scene (.toml) or model (.obj) to check.
    pub scene: PathBuf,
}

/// `phong bench`.
#[derive(Clone, Debug, Args)]
pub struct BenchArgs {
    /// The scene (.toml) or model (.obj); without it, the built-in demo scene.
    pub scene: Option<PathBuf>,
    /// Frames to time (after the warm-up).
    #[arg(long, default_value_t = 5, value_name = "N")]
    pub frames: u32,
    /// Untimed frames rendered first.
    #[arg(long, default_value_t = 1, value_name = "N")]
    pub warmup: u32,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Cast Embree's ray set instead of rendering (the tracer only): one primary ray per pixel
    /// and one shadow ray per light per hit, with the checksums of `bench/embree`.
    #[arg(long)]
    pub embree_rays: bool,
    /// Let each timed frame reuse what the last one computed for the unchanged camera (the
    /// rasterizer's transformed and binned geometry): the frame a viewer gets while only lights
    /// or materials change. By default every frame is a whole frame, as a moving camera's is.
    #[arg(long)]
    pub still_camera: bool,
    /// Overrides of the scene's settings.
    #[command(flatten)]
    pub overrides: Overrides,
}
