//! `phong render [SCENE] [-o FILE] ...`: load, override, render, write atomically.

use crate::args::RenderArgs;
use crate::{backend, passes, progress, setup};
use anyhow::{Context, Result};
use phong_output::Format;
use std::sync::Arc;
use std::time::Instant;

/// Runs `phong render`.
pub fn run(args: RenderArgs) -> Result<()> {
    let started = Instant::now();
    // Refuse a bad output name before any work is done.
    Format::for_path(&args.output)?;
    let limits = setup::limits()?;
    let mut loaded = setup::load_viewed(args.scene.as_deref(), limits, args.camera)?;
    setup::apply(&mut loaded.scene, &args.overrides, &limits)?;
    if let Some(list) = &args.passes {
        passes::check(list, &loaded.scene)?;
    }
    if !args.quiet {
        setup::print_warnings(&loaded, args.scene.as_deref());
    }
    let transform = loaded.scene.settings.output;
    let scene = Arc::new(loaded.scene);
    let pool = setup::thread_pool(args.overrides.threads)?;
    let image = pool.install(|| -> Result<_> {
        let mut renderer = backend::create(args.overrides.backend, scene.clone())?;
        let bar = progress::Bar::new(renderer.name(), args.quiet);
        Ok(renderer.render(&bar)?)
    })?;
    phong_output::write_image(&args.output, &image, transform)
        .with_context(|| "the image was rendered but not saved; check the -o path")?;
    if !args.quiet {
        eprintln!(
            "wrote {} ({}×{}, {} spp, {:.2} s)",
            args.output.display(),
            image.width,
            image.height,
            scene.settings.samples,
            started.elapsed().as_secs_f64()
        );
    }
    if let Some(list) = &args.passes {
        let written =
            pool.install(|| passes::write_all(list, &scene, args.overrides.backend, &args.output))?;
        if !args.quiet {
            for path in written {
                eprintln!("wrote {}", path.display());
            }
        }
    }
    Ok(())
}
