//! `unseam tile`.

use anyhow::{Result, bail};
use std::process::ExitCode;

/// Arguments of `unseam tile`.
#[derive(clap::Args)]
pub struct Args {}

/// Run `unseam tile`.
pub fn run(_args: Args) -> Result<ExitCode> {
    bail!("'unseam tile' is not built yet")
}
