//! `unseam inspect`.

use anyhow::{Result, bail};
use std::process::ExitCode;

/// Arguments of `unseam inspect`.
#[derive(clap::Args)]
pub struct Args {}

/// Run `unseam inspect`.
pub fn run(_args: Args) -> Result<ExitCode> {
    bail!("'unseam inspect' is not built yet")
}
