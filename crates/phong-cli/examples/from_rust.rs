//! Rendering a scene from Rust code: load a scene file (or build a `Scene` by hand), hand it to
//! a back end, write the image. `cargo run --release --example from_rust -- scene.toml out.png`
//! (without arguments it renders the built-in demo scene to `from_rust.png`).

use phong_model::{NoProgress, Renderer};
use std::path::PathBuf;
use std::sync::Arc;

fn main() -> anyhow::Result<()> {
    let mut args = std::env::args().skip(1);
    let scene_path = args.next().map(PathBuf::from);
    let out = PathBuf::from(args.next().unwrap_or_else(|| "from_rust.png".into()));

    // 1. A scene: from a file, or the built-in demo.
    let loaded = match &scene_path {
        Some(p) => phong_scene::load(p, &phong_scene::LoadOptions::default())?,
        None => phong_scene::demo_scene(),
    };
    let mut scene = loaded.scene;
    // 2. Anything can be changed in code: here, a smaller image.
    scene.settings.width = 400;
    scene.settings.height = 300;
    let transform = scene.settings.output;

    // 3. A back end (the ray tracer builds its BVH here) renders it.
    let mut tracer = phong_trace::Tracer::new(Arc::new(scene))?;
    let image = tracer.render(&NoProgress)?;

    // 4. PNG through the output transform (or .exr for linear float), written atomically.
    phong_output::write_image(&out, &image, transform)?;
    println!("wrote {}", out.display());
    Ok(())
}
