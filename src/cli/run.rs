//! `unseam run` and `unseam demo`.

use anyhow::{Result, bail};
use std::process::ExitCode;

/// Arguments of `unseam run`.
#[derive(clap::Args)]
pub struct Args {}

/// Arguments of `unseam demo`.
#[derive(clap::Args)]
pub struct DemoArgs {}

/// Run `unseam run`.
pub fn run(_args: Args) -> Result<ExitCode> {
    bail!("'unseam run' is not built yet")
}

/// Run `unseam demo`.
pub fn demo(_args: DemoArgs) -> Result<ExitCode> {
    bail!("'unseam demo' is not built yet")
}
