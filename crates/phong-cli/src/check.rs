//! `phong check SCENE`: validate, print a summary, warn about likely mistakes.

use crate::args::CheckArgs;
use crate::setup;
use anyhow::Result;

/// Runs `phong check`: the summary goes to stdout, warnings to stderr; exit 0 if the scene loads.
pub fn run(args: CheckArgs) -> Result<()> {
    let limits = setup::limits()?;
    let loaded = setup::load(Some(&args.scene), limits)?;
    println!("{}: ok", args.scene.display());
    println!("{}", phong_scene::summary(&loaded.scene));
    let warnings = phong_scene::warnings(&loaded);
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    println!(
        "{} warning{}",
        warnings.len(),
        if warnings.len() == 1 { "" } else { "s" }
    );
    Ok(())
}
