//! `phong view`: the interactive viewer (crate `phong-view`), and its scripted run for CI.

use anyhow::Result;
use clap::{Args, ValueEnum};
use phong_view::{Backend, LightEdit, Script, ViewOptions, WindowRenderer};
use std::path::PathBuf;

/// The back ends the viewer can show first.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum ViewBackend {
    /// The GPU back end (wgpu).
    Gpu,
    /// The CPU rasterizer.
    #[default]
    Raster,
    /// The ray tracer (progressive in the window).
    Trace,
}

/// The window's renderer.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum ViewRenderer {
    /// wgpu, else OpenGL.
    #[default]
    Auto,
    /// wgpu only.
    Wgpu,
    /// OpenGL (glow) only.
    Glow,
}

/// `phong view`.
#[derive(Clone, Debug, Args)]
pub struct ViewArgs {
    /// The scene (.toml) or model (.obj); without it, the built-in demo scene.
    pub scene: Option<PathBuf>,
    /// The back end shown first.
    #[arg(long, value_enum, default_value_t = ViewBackend::Raster)]
    pub backend: ViewBackend,
    /// Scripted run: save the rendered image (PNG, the scene's size) after the first complete
    /// frame, then close.
    #[arg(long, value_name = "FILE")]
    pub screenshot: Option<PathBuf>,
    /// Scripted run: save the whole window (PNG) after the first complete frame, then close.
    #[arg(long, value_name = "FILE")]
    pub window_screenshot: Option<PathBuf>,
    /// Change a light before the first frame: N:KEY=VALUE, N from 1, VALUE a number or x,y,z
    /// (e.g. 2:position=1,4,3). May be repeated.
    #[arg(long, value_name = "N:KEY=VALUE")]
    pub set_light: Vec<String>,
    /// The window's renderer (auto: wgpu, falling back to OpenGL).
    #[arg(long, value_enum, default_value_t = ViewRenderer::Auto)]
    pub renderer: ViewRenderer,
}

/// Runs the viewer; returns when its window closes.
pub fn run(args: ViewArgs) -> Result<()> {
    let set_lights = args
        .set_light
        .iter()
        .map(|s| LightEdit::parse(s))
        .collect::<Result<Vec<_>, _>>()?;
    let script = (args.screenshot.is_some() || args.window_screenshot.is_some()).then(|| Script {
        screenshot: args.screenshot.clone(),
        window_screenshot: args.window_screenshot.clone(),
    });
    let options = ViewOptions {
        scene: args.scene,
        backend: match args.backend {
            ViewBackend::Gpu => Backend::Gpu,
            ViewBackend::Raster => Backend::Raster,
            ViewBackend::Trace => Backend::Trace,
        },
        set_lights,
        script,
        renderer: match args.renderer {
            ViewRenderer::Auto => WindowRenderer::Auto,
            ViewRenderer::Wgpu => WindowRenderer::Wgpu,
            ViewRenderer::Glow => WindowRenderer::Glow,
        },
    };
    phong_view::run(options)?;
    Ok(())
}
