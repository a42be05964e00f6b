//! What `render` and `bench` share: limits from the environment, loading the scene (or the demo),
//! applying command-line overrides, checking the result against the limits, the thread pool.

use crate::args::{OnOff, Overrides};
use anyhow::{anyhow, Context, Result};
use phong_model::{Limits, Scene};
use phong_scene::{LoadOptions, Loaded};
use std::path::Path;

/// Environment variables that raise (or lower) the limits, with what each sets.
const LIMIT_VARS: [&str; 4] = [
    "PHONG_MAX_PIXELS",
    "PHONG_MAX_SAMPLES",
    "PHONG_MAX_TRIANGLES",
    "PHONG_MAX_MEMORY_MB",
];

/// The limits in force: the defaults, the memory limit capped by the memory this machine has
/// free, and any `PHONG_MAX_*` environment variable.
pub fn limits() -> Result<Limits> {
    let mut limits = Limits::default();
    if let Some(available) = available_memory_bytes() {
        limits.max_memory_bytes = limits.max_memory_bytes.min(available);
    }
    for var in LIMIT_VARS {
        let Ok(text) = std::env::var(var) else {
            continue;
        };
        let value: u64 = text
            .trim()
            .parse()
            .map_err(|_| anyhow!("{var}={text:?}: must be a whole number"))?;
        match var {
            "PHONG_MAX_PIXELS" => limits.max_pixels = value,
            "PHONG_MAX_SAMPLES" => limits.max_samples = value.min(u32::MAX as u64) as u32,
            "PHONG_MAX_TRIANGLES" => limits.max_triangles = value,
            _ => limits.max_memory_bytes = value.saturating_mul(1 << 20),
        }
    }
    Ok(limits)
}

/// `MemAvailable` from `/proc/meminfo`, where there is one.
fn available_memory_bytes() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

/// Loads `path` (or the demo scene when `None`) with `limits`.
pub fn load(path: Option<&Path>, limits: Limits) -> Result<Loaded> {
    load_viewed(path, limits, None)
}

/// Loads like [`load`], viewed from `camera` (`--camera N`: the glTF file's `cameras[N]`,
/// numbered from 0 as the file numbers them) where one is given. Only a `.gltf`/`.glb` scene
/// has cameras to pick from; an `N` the file does not have is an error naming the file and
/// how many cameras it has.
pub fn load_viewed(path: Option<&Path>, limits: Limits, camera: Option<usize>) -> Result<Loaded> {
    let Some(p) = path else {
        if let Some(n) = camera {
            return Err(anyhow!(
                "--camera {n}: the built-in demo scene has one camera; --camera picks one of a \
                 .gltf/.glb file's cameras"
            ));
        }
        return Ok(phong_scene::demo_scene());
    };
    if let Some(n) = camera {
        let ext = p.extension().map(|e| e.to_string_lossy().to_lowercase());
        if !matches!(ext.as_deref(), Some("gltf" | "glb")) {
            return Err(anyhow!(
                "--camera {n}: {} is not a .gltf/.glb file; --camera picks one of a glTF \
                 file's cameras (a TOML scene's view is its [camera])",
                p.display()
            ));
        }
    }
    let options = LoadOptions { limits, camera };
    let loaded = phong_scene::load(p, &options);
    match camera {
        Some(n) => loaded.with_context(|| format!("--camera {n}")),
        None => Ok(loaded?),
    }
}

/// Applies the command-line overrides to the scene's settings and checks the result.
pub fn apply(scene: &mut Scene, o: &Overrides, limits: &Limits) -> Result<()> {
    let s = &mut scene.settings;
    if let Some(w) = o.width {
        s.width = w;
    }
    if let Some(h) = o.height {
        s.height = h;
    }
    if let Some(n) = o.samples {
        s.samples = n;
    }
    if let Some(sh) = o.shadows {
        s.shadows = Some(sh == OnOff::On);
    }
    let flags = [
        ("--width", o.width.is_some()),
        ("--height", o.height.is_some()),
        ("--samples", o.samples.is_some()),
    ];
    let named: Vec<&str> = flags.iter().filter(|f| f.1).map(|f| f.0).collect();
    limits.check_scene(scene).with_context(|| {
        if named.is_empty() {
            "the scene's [render] settings".to_string()
        } else {
            format!(
                "{} (with the scene's other [render] settings)",
                named.join(", ")
            )
        }
    })?;
    Ok(())
}

/// A rayon pool with `threads` workers (default: one per core).
pub fn thread_pool(threads: Option<usize>) -> Result<rayon::ThreadPool> {
    let mut b = rayon::ThreadPoolBuilder::new();
    if let Some(n) = threads {
        if n == 0 {
            return Err(anyhow!(
                "--threads 0: give at least 1 thread, or leave it out for one per core"
            ));
        }
        b = b.num_threads(n);
    }
    b.build().context("could not start the worker threads")
}

/// How many warnings `render` prints before it summarizes the rest (`check` prints them all).
const WARNINGS_SHOWN: usize = 5;

/// Prints the loader's and checker's warnings to stderr: the first few, then a count of the
/// rest and where to see them all.
pub fn print_warnings(loaded: &Loaded, scene: Option<&Path>) {
    let warnings = phong_scene::warnings(loaded);
    for w in warnings.iter().take(WARNINGS_SHOWN) {
        eprintln!("warning: {w}");
    }
    if warnings.len() > WARNINGS_SHOWN {
        let more = warnings.len() - WARNINGS_SHOWN;
        let file = scene.map(|p| p.display().to_string()).unwrap_or_default();
        eprintln!("warning: … and {more} more; `phong check {file}` lists them all");
    }
}
