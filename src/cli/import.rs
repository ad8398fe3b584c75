//! `unseam import`.

use anyhow::{Result, bail};
use std::process::ExitCode;

/// Arguments of `unseam import`.
#[derive(clap::Args)]
pub struct Args {}

/// Run `unseam import`.
pub fn run(_args: Args) -> Result<ExitCode> {
    bail!("'unseam import' is not built yet")
}
