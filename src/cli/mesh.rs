//! `unseam mesh`.

use anyhow::{Result, bail};
use std::process::ExitCode;

/// Arguments of `unseam mesh`.
#[derive(clap::Args)]
pub struct Args {}

/// Run `unseam mesh`.
pub fn run(_args: Args) -> Result<ExitCode> {
    bail!("'unseam mesh' is not built yet")
}
