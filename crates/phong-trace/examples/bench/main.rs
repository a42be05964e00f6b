//! Benchmarks the tracer on the peer scenes of `bench/` (see `bench/README.md`):
//!
//! ```text
//! cargo run --release -p phong-trace --example bench -- SCENE.json [--analytic]
//!     [--threads 2] [--frames 5] [--shadows on|off|both] [--embree] [--single] [--mirror]
//!     [--out image.ppm]
//! ```
//!
//! Prints the BVH build time and size, then per shadow setting the median frame time over
//! `--frames` frames (after one warm-up) and the rays per second (primary + shadow), and with
//! `--embree` the Embree workload's timings and checksums (`bench/embree/README.md`). `--single`
//! also times one-ray-at-a-time primary rays; `--mirror` makes every surface a half mirror with
//! `max_depth` 3, to time secondary rays.

mod obj;
mod scene_json;

use phong_model::{NoProgress, Renderer, Scene};
use phong_trace::Tracer;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

struct Args {
    scene: PathBuf,
    analytic: bool,
    threads: usize,
    frames: usize,
    shadows: Vec<bool>,
    embree: bool,
    single: bool,
    mirror: bool,
    out: Option<PathBuf>,
}

fn parse_args() -> Result<Args, String> {
    let mut a = Args {
        scene: PathBuf::new(),
        analytic: false,
        threads: 2,
        frames: 5,
        shadows: vec![true, false],
        embree: false,
        single: false,
        mirror: false,
        out: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(arg) = it.next() {
        let mut value = || it.next().ok_or(format!("{arg} needs a value"));
        match arg.as_str() {
            "--analytic" => a.analytic = true,
            "--embree" => a.embree = true,
            "--single" => a.single = true,
            "--mirror" => a.mirror = true,
            "--threads" => a.threads = value()?.parse().map_err(|e| format!("{e}"))?,
            "--frames" => a.frames = value()?.parse().map_err(|e| format!("{e}"))?,
            "--out" => a.out = Some(PathBuf::from(value()?)),
            "--shadows" => {
                a.shadows = match value()?.as_str() {
                    "on" => vec![true],
                    "off" => vec![false],
                    _ => vec![true, false],
                }
            }
            s if !s.starts_with("--") => a.scene = PathBuf::from(s),
            s => return Err(format!("unknown option {s}")),
        }
    }
    if a.scene.as_os_str().is_empty() {
        return Err(
            "usage: bench SCENE.json [--analytic] [--threads N] [--frames N] \
                    [--shadows on|off|both] [--embree] [--single] [--mirror] [--out image.ppm]"
                .into(),
        );
    }
    Ok(a)
}

/// CPU milliseconds this process has used so far (user + system, all threads), from
/// `/proc/self/stat` (Linux; 0 elsewhere). On a shared machine wall time is noisy; CPU time
/// shows the work done.
fn cpu_ms() -> f64 {
    let Ok(stat) = std::fs::read_to_string("/proc/self/stat") else {
        return 0.0;
    };
    // Fields after the `(comm)`: state is field 3; utime and stime are fields 14 and 15.
    let rest = stat.rsplit_once(')').map_or("", |(_, r)| r);
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks = |i: usize| f.get(i).and_then(|v| v.parse::<f64>().ok()).unwrap_or(0.0);
    // Clock ticks are 100 per second on Linux.
    (ticks(11) + ticks(12)) * 10.0
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}

fn write_ppm(path: &PathBuf, image: &phong_model::Image) -> std::io::Result<()> {
    let mut bytes = format!("P6\n{} {}\n255\n", image.width, image.height).into_bytes();
    bytes.extend(image.to_rgb8(phong_model::OutputTransform::Linear));
    std::fs::write(path, bytes)
}

/// Primary rays through every pixel centre, one `Accel::intersect` each (no packets).
fn single_rays(tracer: &Tracer) {
    use rayon::prelude::*;
    let s = &tracer.scene().settings;
    let cam = tracer.scene().camera.rays(s.width, s.height);
    let accel = tracer.accel();
    let start = Instant::now();
    let hits: usize = (0..s.height)
        .into_par_iter()
        .map(|y| {
            (0..s.width)
                .filter(|&x| {
                    let d = cam.direction(x as f32 + 0.5, y as f32 + 0.5);
                    accel
                        .intersect(&phong_trace::Ray::new(cam.eye, d))
                        .is_some()
                })
                .count()
        })
        .sum();
    let ms = start.elapsed().as_secs_f64() * 1e3;
    let n = s.width as f64 * s.height as f64;
    println!(
        "  single primary rays: {ms:.1} ms, {:.2} Mrays/s, hit fraction {:.6}",
        n / (ms * 1e3),
        hits as f64 / n
    );
}

fn run(args: &Args, base: Scene) -> Result<(), String> {
    let name = args
        .scene
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("?");
    let kind = if args.analytic { "analytic" } else { "mesh" };
    let mut scene = base;
    if args.mirror {
        // Every surface a half mirror, three bounces: a workload of secondary rays.
        for m in &mut scene.materials {
            m.reflect = phong_model::Vec3::splat(0.5);
        }
        scene.settings.max_depth = 3;
    }
    for &shadows in &args.shadows {
        scene.settings.shadows = Some(shadows);
        let start = Instant::now();
        let cpu0 = cpu_ms();
        let mut tracer = Tracer::new(Arc::new(scene.clone())).map_err(|e| e.to_string())?;
        let setup_ms = start.elapsed().as_secs_f64() * 1e3;
        let build_cpu = cpu_ms() - cpu0;
        let st = tracer.stats();
        println!(
            "{name} ({kind}): {} triangles, build {:.1} ms (setup {:.1} ms, {:.0} CPU ms), {:.1} MB, {} nodes, {} threads",
            scene.triangle_count(),
            st.build_ms,
            setup_ms,
            build_cpu,
            st.accel_bytes as f64 / 1e6,
            tracer.accel().node_count(),
            rayon::current_num_threads(),
        );
        let ts = tracer.accel().tree_stats();
        println!(
            "  tree: {} nodes, {} leaves of {:.2} primitives on average, depth {}, SAH cost {:.1}",
            ts.nodes,
            ts.leaves,
            ts.leaf_primitives as f64 / ts.leaves.max(1) as f64,
            ts.max_depth,
            ts.sah_cost,
        );
        let mut image = phong_model::Image::default();
        let mut times = Vec::new();
        let mut cpu = 0.0;
        for frame in 0..=args.frames {
            let cpu0 = cpu_ms();
            let start = Instant::now();
            tracer
                .render_into(&mut image, &NoProgress)
                .map_err(|e| e.to_string())?;
            if frame > 0 {
                times.push(start.elapsed().as_secs_f64() * 1e3);
                cpu += cpu_ms() - cpu0;
            }
        }
        let st = tracer.stats();
        let ms = median(times);
        let rays = st.primary_rays + st.shadow_rays;
        println!(
            "  shadows {}: frame {ms:.1} ms (median of {}; {:.0} CPU ms per frame), {} primary + {} shadow + {} secondary rays, {:.2} Mrays/s",
            if shadows { "on " } else { "off" },
            args.frames,
            cpu / args.frames.max(1) as f64,
            st.primary_rays,
            st.shadow_rays,
            st.secondary_rays,
            (rays + st.secondary_rays) as f64 / (ms * 1e3),
        );
        if let Some(out) = &args.out {
            write_ppm(out, &image).map_err(|e| e.to_string())?;
        }
        if args.single && shadows {
            single_rays(&tracer);
        }
        if args.embree && shadows {
            let mut runs = Vec::new();
            for _ in 0..=args.frames {
                runs.push(tracer.cast_embree_workload());
            }
            let r = runs[runs.len() - 1];
            let prim = median(runs[1..].iter().map(|r| r.primary_ms).collect());
            let shad = median(runs[1..].iter().map(|r| r.shadow_ms).collect());
            println!(
                "  embree workload: primary {prim:.1} ms + shadow {shad:.1} ms = {:.1} ms, \
                 {} + {} rays, {:.2} Mrays/s (primary {:.2}, shadow {:.2}); hit fraction {:.6}, \
                 unoccluded per hit {:.6}",
                prim + shad,
                r.primary_rays,
                r.shadow_rays,
                (r.primary_rays + r.shadow_rays) as f64 / ((prim + shad) * 1e3),
                r.primary_rays as f64 / (prim * 1e3),
                r.shadow_rays as f64 / (shad * 1e3),
                r.hit_fraction,
                r.unoccluded_per_hit,
            );
        }
    }
    Ok(())
}

fn main() {
    let result = parse_args().and_then(|args| {
        let start = Instant::now();
        let scene = scene_json::load(&args.scene, args.analytic)?;
        println!("loaded in {:.0} ms", start.elapsed().as_secs_f64() * 1e3);
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(args.threads)
            .build()
            .map_err(|e| e.to_string())?;
        pool.install(|| run(&args, scene))
    });
    if let Err(e) = result {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}
