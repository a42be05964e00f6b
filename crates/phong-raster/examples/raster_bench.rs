//! Frame-time benchmark of the rasterizer on a scene file (the bench scenes of
//! `shared/bench`, laid out with `python3 scenes/gen_scenes.py && python3 scenes/to_toml.py`):
//!
//! ```text
//! cargo run --release -p phong-raster --example raster_bench -- SCENE.toml [FRAMES] [THREADS] [OUT.ppm] [--move-lights]
//! ```
//!
//! Loads the scene with `phong_scene::load`, builds the rasterizer, renders 2 warm-up frames
//! and then FRAMES frames (default 10) with `render_into` into the same image, and prints the
//! median, minimum and mean milliseconds per frame. THREADS (default: all cores) sizes the
//! rayon pool. OUT writes the last frame as a binary PPM. `--move-lights` moves every point and
//! spot light 0.01 along x (and turns directional lights a little) before each frame, through
//! `set_scene`, as a viewer dragging lights does: with shadows on, every frame draws every
//! light's shadow maps again.

use phong_model::{Image, Light, NoProgress, Renderer};
use std::io::Write;
use std::sync::Arc;
use std::time::Instant;

/// Frames rendered before timing starts (first-frame allocations, caches, page faults).
const WARMUP_FRAMES: usize = 2;

/// User + system CPU time of this process so far, in milliseconds (Linux `/proc/self/stat`,
/// clock ticks of 10 ms; 0 elsewhere).
fn cpu_ms() -> f64 {
    /// Clock ticks per second on Linux.
    const TICKS_PER_SECOND: f64 = 100.0;
    let Ok(stat) = std::fs::read_to_string("/proc/self/stat") else {
        return 0.0;
    };
    // Fields after the command name (which is in parentheses and may hold spaces).
    let rest = stat.rsplit(')').next().unwrap_or("");
    let fields: Vec<&str> = rest.split_whitespace().collect();
    let tick = |k: usize| {
        fields
            .get(k)
            .and_then(|f| f.parse::<f64>().ok())
            .unwrap_or(0.0)
    };
    // utime and stime are fields 14 and 15 of the line, 12 and 13 after the name.
    (tick(11) + tick(12)) * 1e3 / TICKS_PER_SECOND
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args: Vec<String> = std::env::args().collect();
    let move_lights = args.iter().any(|a| a == "--move-lights");
    args.retain(|a| a != "--move-lights");
    let Some(path) = args.get(1) else {
        eprintln!("usage: raster_bench SCENE.toml [FRAMES] [THREADS] [OUT.ppm] [--move-lights]");
        std::process::exit(2);
    };
    let frames: usize = args.get(2).map(|s| s.parse()).transpose()?.unwrap_or(10);
    let threads: usize = args.get(3).map(|s| s.parse()).transpose()?.unwrap_or(0);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()?;
    let t = Instant::now();
    let loaded = phong_scene::load(std::path::Path::new(path), &Default::default())?;
    let mut moving = loaded.scene.clone();
    let scene = Arc::new(loaded.scene);
    eprintln!(
        "loaded {path}: {} triangles, {} lights in {:.0} ms",
        scene.triangle_count(),
        scene.lights.len(),
        t.elapsed().as_secs_f64() * 1e3
    );
    let transform = scene.settings.output;
    let (times, image) = pool.install(|| -> Result<_, phong_model::RenderError> {
        let t = Instant::now();
        let mut r = phong_raster::Rasterizer::new(scene.clone())?;
        eprintln!("set-up {:.1} ms", t.elapsed().as_secs_f64() * 1e3);
        let mut image = Image::default();
        let mut times = Vec::with_capacity(frames);
        let mut cpu0 = 0.0;
        for k in 0..WARMUP_FRAMES + frames {
            if k == WARMUP_FRAMES {
                cpu0 = cpu_ms();
            }
            if move_lights {
                move_a_little(&mut moving.lights);
                r.set_scene(Arc::new(moving.clone()))?;
            }
            let t = Instant::now();
            r.render_into(&mut image, &NoProgress)?;
            if k >= WARMUP_FRAMES {
                times.push(t.elapsed().as_secs_f64() * 1e3);
            }
        }
        let cpu = (cpu_ms() - cpu0) / frames.max(1) as f64;
        eprintln!("cpu time {cpu:.1} ms per frame (all threads; the machine's other load inflates wall time, not this)");
        Ok((times, image))
    })?;
    let mut sorted = times.clone();
    sorted.sort_by(f64::total_cmp);
    let median = sorted.get(sorted.len() / 2).copied().unwrap_or(f64::NAN);
    let min = sorted.first().copied().unwrap_or(f64::NAN);
    let mean = times.iter().sum::<f64>() / times.len().max(1) as f64;
    println!(
        "{path}: {}x{} threads={} frames={frames} median {median:.2} ms min {min:.2} ms mean {mean:.2} ms ({:.1} fps)",
        image.width,
        image.height,
        pool.current_num_threads(),
        1e3 / median
    );
    if let Some(out) = args.get(4) {
        let mut f = std::io::BufWriter::new(std::fs::File::create(out)?);
        write!(f, "P6\n{} {}\n255\n", image.width, image.height)?;
        f.write_all(&image.to_rgb8(transform))?;
    }
    Ok(())
}

/// Moves point and spot lights 0.01 along x and turns directional lights by about 0.001 rad.
fn move_a_little(lights: &mut [Light]) {
    for l in lights {
        match l {
            Light::Point(p) => p.position.x += 0.01,
            Light::Spot(s) => s.position.x += 0.01,
            Light::Directional(d) => {
                d.direction = (d.direction + glam::Vec3::new(0.001, 0.0, 0.0)).normalize()
            }
            Light::Ambient(_) => {}
        }
    }
}
