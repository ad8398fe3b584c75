//! `tables`: regenerate every measured table in docs/ in place, or check that the docs are up to
//! date.
//!
//! ```sh
//! cargo tables                                  # measure, rewrite the docs files that changed
//! cargo tables --check                          # exit 1 if any docs table differs
//! cargo tables --only shape:measured --only shape:solvers
//! cargo tables --list                           # table ids and their docs files
//! ```
//!
//! `cargo tables` is the alias in `.cargo/config.toml` for
//! `cargo run --release -p unseam-tables --bin tables --` (the root package `unseam` is the
//! workspace's default, so a bare `cargo run --bin tables` would not find it).
//!
//! Why a binary of its own crate (not an example of `unseam-methods`, not an xtask that shells
//! out, not ignored tests): the tables measure several methods *and* the metrics crate, and the
//! same measuring functions are called by this command and by `cargo test`
//! (`crates/tables/tests/docs_agree.rs` compares the fast rows with the docs); a library crate is
//! the one place both can share without `#[path]` includes, and as a workspace member its tests
//! run in `cargo test --workspace` with nothing to register.
//!
//! Time: the full run is dominated by `shape` at one tile across (pants alone ≈ 10 s idle, minutes
//! under load): ≈ 3 min on the idle 2-core machine, 6+ min under load — too slow for CI, which
//! runs the fast rows through `cargo test` instead.
//!
//! Invariants: every marker is checked in every selected docs file before anything is measured
//! (a missing marker fails in milliseconds, naming the file and the marker); output is
//! deterministic — no wall-clock time is written to the docs (each run's time goes to stderr);
//! only the text between a table's markers changes, and a file is written only if it changed
//! (atomically). Exit codes: 0 done / up to date, 1 `--check` found differences, 2 error.

use anyhow::{Context, Result, bail};
use std::collections::BTreeMap;
use std::process::ExitCode;
use std::time::Instant;
use unseam_tables::garments::repo_root;
use unseam_tables::{Scope, Table, docs, tables};

struct Args {
    check: bool,
    list: bool,
    only: Vec<String>,
}

const USAGE: &str = "usage: tables [--check] [--only TABLE_ID]... [--list]";

fn parse_args() -> Result<Args> {
    let mut args = Args { check: false, list: false, only: Vec::new() };
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        match a.as_str() {
            "--check" => args.check = true,
            "--list" => args.list = true,
            "--only" => match it.next() {
                Some(id) => args.only.push(id),
                None => bail!("--only needs a table id (see --list)\n{USAGE}"),
            },
            "-h" | "--help" => {
                println!("{USAGE}");
                std::process::exit(0);
            }
            other => bail!("unknown argument `{other}`\n{USAGE}"),
        }
    }
    Ok(args)
}

fn main() -> ExitCode {
    match run() {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(1),
        Err(e) => {
            eprintln!("tables: {e:#}");
            ExitCode::from(2)
        }
    }
}

/// Ok(false) when `--check` found a difference.
fn run() -> Result<bool> {
    let args = parse_args()?;
    let all = tables();
    if args.list {
        for t in &all {
            println!("{}\t{}", t.id, t.doc);
        }
        return Ok(true);
    }
    for id in &args.only {
        if !all.iter().any(|t| t.id == id) {
            bail!("no table `{id}` (see --list)");
        }
    }
    let selected: Vec<&Table> = all
        .into_iter()
        .filter(|t| args.only.is_empty() || args.only.iter().any(|o| o == t.id))
        .collect();
    // Docs file → its text, read once; every marker checked before measuring.
    let root = repo_root();
    let mut texts: BTreeMap<&str, (String, String)> = BTreeMap::new();
    for t in &selected {
        if !texts.contains_key(t.doc) {
            let path = root.join(t.doc);
            let text = std::fs::read_to_string(&path)
                .with_context(|| format!("reading {}", path.display()))?;
            texts.insert(t.doc, (text.clone(), text));
        }
        let (text, _) = &texts[t.doc];
        docs::region(text, t.id, &root.join(t.doc))?;
    }
    let mut stale = Vec::new();
    let started = Instant::now();
    for t in &selected {
        let path = root.join(t.doc);
        let clock = Instant::now();
        let rendered =
            (t.render)(Scope::Full).with_context(|| format!("measuring table {}", t.id))?;
        let entry = texts.get_mut(t.doc).with_context(|| format!("{} was not read", t.doc))?;
        let before = entry.1[docs::region(&entry.1, t.id, &path)?].to_string();
        entry.1 = docs::splice(&entry.1, t.id, &rendered.markdown(), &path)?;
        let changed = entry.1[docs::region(&entry.1, t.id, &path)?] != before;
        if changed {
            stale.push(t.id);
        }
        eprintln!(
            "{:<24} {:>3} rows {:>6.1} s  {}",
            t.id,
            rendered.rows.len(),
            clock.elapsed().as_secs_f64(),
            if changed { "changed" } else { "unchanged" }
        );
    }
    eprintln!("all tables measured in {:.1} s", started.elapsed().as_secs_f64());
    if args.check {
        if stale.is_empty() {
            eprintln!("docs are up to date");
            return Ok(true);
        }
        eprintln!(
            "docs differ from the measurements in: {} (run `cargo tables`)",
            stale.join(", ")
        );
        return Ok(false);
    }
    for (doc, (old, new)) in &texts {
        if old != new {
            let path = root.join(doc);
            unseam_io::write_atomic(&path, new.as_bytes())
                .with_context(|| format!("writing {}", path.display()))?;
            eprintln!("wrote {}", path.display());
        }
    }
    Ok(true)
}
