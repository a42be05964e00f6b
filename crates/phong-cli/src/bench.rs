//! `phong bench SCENE`: load once, build the back end once, render N frames, and report the
//! median, min and max milliseconds per frame (and, for the tracer, rays per second and the BVH
//! build time); `--embree-rays` casts the ray set of `bench/embree` and prints its checksums.

use crate::args::{BackendKind, BenchArgs};
use crate::{backend, setup};
use anyhow::{anyhow, Result};
use phong_model::{Image, NoProgress};
use serde_json::json;
use std::sync::Arc;
use std::time::Instant;

/// Runs `phong bench`.
pub fn run(args: BenchArgs) -> Result<()> {
    if args.frames == 0 {
        return Err(anyhow!("--frames 0: time at least one frame"));
    }
    let limits = setup::limits()?;
    let t0 = Instant::now();
    let mut loaded = setup::load(args.scene.as_deref(), limits)?;
    let load_ms = ms(t0);
    setup::apply(&mut loaded.scene, &args.overrides, &limits)?;
    let scene = Arc::new(loaded.scene);
    let pool = setup::thread_pool(args.overrides.threads)?;
    let threads = pool.current_num_threads();
    let name = args
        .scene
        .as_ref()
        .map(|p| p.display().to_string())
        .unwrap_or_else(|| "demo".into());
    let s = &scene.settings;
    let mut report = json!({
        "scene": name,
        "backend": args.overrides.backend.name(),
        "width": s.width,
        "height": s.height,
        "samples": s.samples,
        "shadows": scene.shadows(args.overrides.backend == BackendKind::Trace),
        "lights": scene.lights.len(),
        "triangles": scene.triangle_count(),
        "threads": threads,
        "load_ms": load_ms,
    });
    if args.embree_rays {
        embree_rays(&args, scene, &pool, &mut report)?;
    } else {
        frames(&args, scene, &pool, &mut report)?;
    }
    report["peak_rss_mb"] = json!(peak_rss_mb());
    if args.json {
        println!("{report}");
    } else {
        print_text(&report);
    }
    Ok(())
}

/// Renders the warm-up and timed frames and fills in the timing fields.
fn frames(
    args: &BenchArgs,
    scene: Arc<phong_model::Scene>,
    pool: &rayon::ThreadPool,
    report: &mut serde_json::Value,
) -> Result<()> {
    pool.install(|| -> Result<()> {
        let t = Instant::now();
        let mut renderer = backend::create(args.overrides.backend, scene)?;
        let setup_ms = ms(t);
        let mut image = Image::default();
        // Every timed frame is a whole frame unless --still-camera: nothing the previous one
        // computed for the view is reused (the rasterizer would skip its geometry stage).
        let (median, _) = timed(args, report, || {
            if !args.still_camera {
                renderer.forget_view();
            }
            renderer.render_into(&mut image, &NoProgress)
        })?;
        let stats = renderer.stats();
        report["fps"] = json!(1000.0 / median);
        report["setup_ms"] = json!(setup_ms);
        report["still_camera"] = json!(args.still_camera);
        if args.overrides.backend == BackendKind::Trace {
            report["bvh_build_ms"] = json!(stats.build_ms);
            report["bvh_mb"] = json!(stats.accel_bytes as f64 / (1u64 << 20) as f64);
            report["primary_rays"] = json!(stats.primary_rays);
            report["shadow_rays"] = json!(stats.shadow_rays);
            report["secondary_rays"] = json!(stats.secondary_rays);
            report["rays_per_s"] = json!(stats.total_rays() as f64 / (median / 1000.0));
        }
        Ok(())
    })
}

/// Casts Embree's ray set `frames` times and reports its timing and checksums.
fn embree_rays(
    args: &BenchArgs,
    scene: Arc<phong_model::Scene>,
    pool: &rayon::ThreadPool,
    report: &mut serde_json::Value,
) -> Result<()> {
    if args.overrides.backend != BackendKind::Trace {
        return Err(anyhow!("--embree-rays needs --backend trace"));
    }
    pool.install(|| -> Result<()> {
        let tracer = phong_trace::Tracer::new(scene)?;
        let (median, r) = timed(args, report, || Ok(tracer.cast_embree_workload()))?;
        let rays = (r.primary_rays + r.shadow_rays) as f64;
        report["workload"] = json!("embree");
        report["primary_ms"] = json!(r.primary_ms);
        report["shadow_ms"] = json!(r.shadow_ms);
        report["bvh_build_ms"] = json!(phong_model::Renderer::stats(&tracer).build_ms);
        report["primary_rays"] = json!(r.primary_rays);
        report["shadow_rays"] = json!(r.shadow_rays);
        report["rays_per_s"] = json!(rays / (median / 1000.0));
        report["hit_fraction"] = json!(r.hit_fraction);
        report["unoccluded_per_hit"] = json!(r.unoccluded_per_hit);
        Ok(())
    })
}

/// Runs `frame` `--warmup` times untimed, then `--frames` times timed; writes `frames`,
/// `median_ms`, `min_ms` and `max_ms` into the report and returns the median and the last
/// frame's result.
fn timed<T>(
    args: &BenchArgs,
    report: &mut serde_json::Value,
    mut frame: impl FnMut() -> Result<T, phong_model::RenderError>,
) -> Result<(f64, T)> {
    for _ in 0..args.warmup {
        frame()?;
    }
    let mut times = Vec::with_capacity(args.frames as usize);
    let mut last = None;
    for _ in 0..args.frames {
        let t = Instant::now();
        last = Some(frame()?);
        times.push(ms(t));
    }
    let last = last.ok_or_else(|| anyhow!("--frames 0: time at least one frame"))?;
    let (median, min, max) = median_min_max(&mut times);
    report["frames"] = json!(args.frames);
    report["median_ms"] = json!(median);
    report["min_ms"] = json!(min);
    report["max_ms"] = json!(max);
    Ok((median, last))
}

fn ms(t: Instant) -> f64 {
    t.elapsed().as_secs_f64() * 1000.0
}

/// Median, min and max of a non-empty list.
fn median_min_max(times: &mut [f64]) -> (f64, f64, f64) {
    times.sort_by(f64::total_cmp);
    let n = times.len();
    let median = if n % 2 == 1 {
        times[n / 2]
    } else {
        0.5 * (times[n / 2 - 1] + times[n / 2])
    };
    (median, times[0], times[n - 1])
}

/// The peak resident memory of this process (`VmHWM`), in MiB, where Linux reports it.
fn peak_rss_mb() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = text.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb / 1024.0)
}

/// The report as aligned `key: value` lines.
fn print_text(report: &serde_json::Value) {
    if let Some(map) = report.as_object() {
        for (k, v) in map {
            match v.as_f64() {
                Some(x) if v.is_f64() => println!("{k:>20}: {x:.3}"),
                _ => println!("{k:>20}: {v}"),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The median of an even count is the mean of the middle two; min and max are the ends.
    #[test]
    fn median_of_even_and_odd() {
        assert_eq!(median_min_max(&mut [3.0, 1.0, 2.0]), (2.0, 1.0, 3.0));
        assert_eq!(median_min_max(&mut [4.0, 1.0, 3.0, 2.0]), (2.5, 1.0, 4.0));
    }
}
