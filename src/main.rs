//! `unseam`: make a repeating print flow across every seam of a garment.
//!
//! This file only parses the command line, runs the command and maps the outcome to an exit code:
//! 0 success, 1 a check failed (e.g. `unseam check` over its threshold), 2 bad input or any other
//! error (the message names the file, piece and segment involved).

mod atomic;
mod cli;
mod pipeline;

use clap::Parser;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "unseam",
    version,
    about = "Make a repeating print flow across every seam of a garment"
)]
struct Cli {
    #[command(subcommand)]
    command: cli::Command,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli::run(cli.command) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}
