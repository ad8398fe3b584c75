//! `unseam motif`.

use anyhow::{Result, bail};
use std::process::ExitCode;

/// Arguments of `unseam motif`.
#[derive(clap::Args)]
pub struct Args {}

/// Run `unseam motif`.
pub fn run(_args: Args) -> Result<ExitCode> {
    bail!("'unseam motif' is not built yet")
}
