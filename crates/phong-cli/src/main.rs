//! The `phong` command: `render` a scene (or the built-in demo) to PNG or EXR, `check` a scene
//! file, `bench` a back end. Exit status: 0 on success, 1 on bad input or a failed render, 2 on
//! bad usage. Every error message starts with `error:` and says what to change.

mod args;
mod backend;
mod bench;
mod check;
mod explain;
mod passes;
mod progress;
mod render;
mod setup;
mod view;

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = match args::Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            // clap prints `error:` lines for usage errors (exit 2) and help/version (exit 0).
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { 2 } else { 0 });
        }
    };
    let result = match cli.command.unwrap_or_default() {
        args::Command::Render(a) => render::run(a),
        args::Command::Check(a) => check::run(a),
        args::Command::Bench(a) => bench::run(a),
        args::Command::Explain(a) => explain::run(a),
        args::Command::View(a) => view::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(1)
        }
    }
}
