//! Renders the test scene of `tests/common` (spheres, a mesh and a plane under every light
//! type) with the rasterizer and writes it as a binary PPM: `cargo run --release -p
//! phong-raster --example raster_demo -- out.ppm [width height [samples [shadows|noshadows
//! [textured]]]]`; `textured` swaps the ground plane for a checkerboard mesh that runs behind
//! the camera.

#[path = "../tests/common/mod.rs"]
mod common;

use phong_model::{NoProgress, Renderer};
use std::io::Write;
use std::sync::Arc;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let out = args.get(1).map(String::as_str).unwrap_or("demo.ppm");
    let width = args.get(2).map(|s| s.parse()).transpose()?.unwrap_or(640);
    let height = args.get(3).map(|s| s.parse()).transpose()?.unwrap_or(360);
    let mut scene = if args.get(6).map(String::as_str) == Some("textured") {
        common::textured_ground_scene(width, height)
    } else {
        common::spheres_scene(width, height)
    };
    scene.settings.samples = args.get(4).map(|s| s.parse()).transpose()?.unwrap_or(1);
    scene.settings.shadows = Some(args.get(5).map(|s| s == "shadows").unwrap_or(false));
    let transform = scene.settings.output;
    let mut r = phong_raster::Rasterizer::new(Arc::new(scene))?;
    let t = std::time::Instant::now();
    let image = r.render(&NoProgress)?;
    eprintln!(
        "{}x{} in {:.2} ms",
        width,
        height,
        t.elapsed().as_secs_f64() * 1e3
    );
    let mut f = std::io::BufWriter::new(std::fs::File::create(out)?);
    write!(f, "P6\n{} {}\n255\n", image.width, image.height)?;
    f.write_all(&image.to_rgb8(transform))?;
    Ok(())
}
