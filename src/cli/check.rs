//! `unseam check`.

use anyhow::{Result, bail};
use std::process::ExitCode;

/// Arguments of `unseam check`.
#[derive(clap::Args)]
pub struct Args {}

/// Run `unseam check`.
pub fn run(_args: Args) -> Result<ExitCode> {
    bail!("'unseam check' is not built yet")
}
