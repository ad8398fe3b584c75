//! Stage timings and progress bars: a bar per long stage on a terminal (indicatif), nothing when
//! stderr is piped or `--quiet`; every stage's wall time goes into `report.json`. Stages may run
//! side by side (the output stages do): their bars share one [`MultiProgress`], and each stage's
//! time is its own wall time, recorded in a fixed order whatever order they finish in.

use indicatif::{MultiProgress, ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::time::Instant;

/// Records stage timings and shows progress.
pub struct Stages {
    show: bool,
    bars: MultiProgress,
    timings: Vec<(String, f64)>,
}

/// One running stage.
pub struct Stage {
    name: String,
    start: Instant,
    bar: ProgressBar,
}

impl Stage {
    /// Advance the stage's bar by one unit.
    pub fn tick(&self) {
        self.bar.inc(1);
    }

    /// End the stage: its name and wall time, to [`Stages::record`] later (for stages running
    /// side by side, which cannot borrow the recorder mutably).
    pub fn end(self) -> (String, f64) {
        self.bar.finish_and_clear();
        (self.name, self.start.elapsed().as_secs_f64())
    }
}

impl Stages {
    /// Bars only when stderr is a terminal and not `quiet`.
    pub fn new(quiet: bool) -> Stages {
        Stages {
            show: !quiet && std::io::stderr().is_terminal(),
            bars: MultiProgress::new(),
            timings: Vec::new(),
        }
    }

    /// Start a stage of `units` steps (0 = a spinner).
    pub fn start(&self, name: &str, units: u64) -> Stage {
        let bar = if !self.show {
            ProgressBar::hidden()
        } else if units == 0 {
            let b = self.bars.add(ProgressBar::new_spinner());
            b.enable_steady_tick(std::time::Duration::from_millis(120));
            b
        } else {
            self.bars.add(ProgressBar::new(units))
        };
        if let Ok(style) = ProgressStyle::with_template("{spinner} {msg:<14} {bar:30} {pos}/{len}")
        {
            bar.set_style(style);
        }
        bar.set_message(name.to_string());
        Stage { name: name.to_string(), start: Instant::now(), bar }
    }

    /// End a stage and record its time.
    pub fn finish(&mut self, stage: Stage) {
        let t = stage.end();
        self.record(t);
    }

    /// Record a stage ended with [`Stage::end`].
    pub fn record(&mut self, timing: (String, f64)) {
        self.timings.push(timing);
    }

    /// Timings so far, in order.
    pub fn timings(&self) -> &[(String, f64)] {
        &self.timings
    }
}
