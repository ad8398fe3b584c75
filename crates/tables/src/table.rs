//! The table model: [`Column`]s render measured rows into markdown cells, a [`Table`] names its
//! docs file and measures its rows, [`Rendered`] is the result — rendered to markdown for the
//! docs, or compared with the docs' copy cell by cell under each column's [`Tolerance`].
//!
//! Comparison reads the numbers out of a cell (`1.904 → 1.591` is two numbers and the text
//! `N → N`); the text between numbers must match exactly, each number within the column's
//! tolerance. Rows are matched by their [`Tolerance::Key`] cells.

use anyhow::{Result, anyhow, bail};
use std::sync::OnceLock;

/// Which rows a table measures.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scope {
    /// Every row (the `tables` command).
    Full,
    /// The rows cheap enough for `cargo test` (a subset of `Full`, same rendering).
    Fast,
}

/// How closely a docs cell must agree with the measured one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Tolerance {
    /// Identifies the row (garment, group, tile …): must match exactly.
    Key,
    /// Must match exactly (solver names, field kinds, counts).
    Text,
    /// Same text between numbers; each number within `abs + rel · |docs value|`.
    Within {
        /// Absolute tolerance.
        abs: f64,
        /// Relative tolerance.
        rel: f64,
    },
}

/// Within an absolute tolerance.
pub const fn abs(abs: f64) -> Tolerance {
    Tolerance::Within { abs, rel: 0.0 }
}

/// Within a relative tolerance (plus an absolute floor).
pub const fn rel(rel: f64, abs: f64) -> Tolerance {
    Tolerance::Within { abs, rel }
}

/// One column: its header, its tolerance in `cargo test`, and how a measured row renders it.
pub struct Column<M> {
    /// Markdown header text.
    pub header: &'static str,
    /// How closely the docs must agree (see [`Tolerance`]).
    pub tolerance: Tolerance,
    /// The cell text of a measured row (no `|`, no wall-clock time).
    pub cell: fn(&M) -> String,
}

/// Shorthand for a [`Column`].
pub const fn col<M>(
    header: &'static str,
    tolerance: Tolerance,
    cell: fn(&M) -> String,
) -> Column<M> {
    Column { header, tolerance, cell }
}

/// One generated table.
pub struct Table {
    /// Marker id: the table sits between `<!-- tables:<id>:begin -->` and `…:end -->`.
    pub id: &'static str,
    /// Its docs file, relative to the repository root.
    pub doc: &'static str,
    /// Measure and render the rows of a scope.
    pub render: fn(Scope) -> Result<Rendered>,
}

/// A rendered table: header, per-column tolerance, rows of cells.
#[derive(Clone, Debug, PartialEq)]
pub struct Rendered {
    /// Header cells.
    pub header: Vec<String>,
    /// One tolerance per column.
    pub tolerances: Vec<Tolerance>,
    /// Rows of cells, one per measured row.
    pub rows: Vec<Vec<String>>,
}

impl Rendered {
    /// Render `measured` with `columns`.
    pub fn new<M>(columns: &[Column<M>], measured: &[M]) -> Rendered {
        Rendered {
            header: columns.iter().map(|c| c.header.to_string()).collect(),
            tolerances: columns.iter().map(|c| c.tolerance).collect(),
            rows: measured.iter().map(|m| columns.iter().map(|c| (c.cell)(m)).collect()).collect(),
        }
    }

    /// The markdown table, one line per row, ending in a newline.
    pub fn markdown(&self) -> String {
        let line = |cells: &[String]| format!("| {} |\n", cells.join(" | "));
        let mut out = line(&self.header);
        out += &format!("|{}\n", "---|".repeat(self.header.len()));
        for r in &self.rows {
            out += &line(r);
        }
        out
    }

    /// Every way `docs` (the markdown between a table's markers) disagrees with these rows
    /// under the columns' tolerances: header differences, rows missing from the docs, cells out
    /// of tolerance. Rows the docs have beyond these (e.g. slow rows of a `Fast` render) are
    /// not compared.
    pub fn disagreements(&self, docs: &str) -> Result<Vec<String>> {
        let lines = parse_markdown(docs)?;
        let Some((header, rows)) = lines.split_first() else {
            bail!("no table between the markers");
        };
        let mut out = Vec::new();
        if header != &self.header {
            out.push(format!("header is {header:?}, the generator writes {:?}", self.header));
            return Ok(out);
        }
        let key = |r: &[String]| -> Vec<String> {
            r.iter()
                .zip(&self.tolerances)
                .filter(|(_, t)| **t == Tolerance::Key)
                .map(|(c, _)| c.clone())
                .collect()
        };
        for row in &self.rows {
            let k = key(row);
            let Some(docs_row) = rows.iter().find(|d| key(d) == k) else {
                out.push(format!("row {} is not in the docs", k.join(" ")));
                continue;
            };
            if docs_row.len() != row.len() {
                out.push(format!(
                    "row {}: {} cells, expected {}",
                    k.join(" "),
                    docs_row.len(),
                    row.len()
                ));
                continue;
            }
            for ((h, t), (d, m)) in
                self.header.iter().zip(&self.tolerances).zip(docs_row.iter().zip(row))
            {
                if !agrees(*t, d, m) {
                    out.push(format!(
                        "row {}, column \"{h}\": docs say `{d}`, measured `{m}` (tolerance {t:?})",
                        k.join(" ")
                    ));
                }
            }
        }
        Ok(out)
    }
}

/// The header and rows of a markdown table (the separator line dropped); blank lines skipped.
pub fn parse_markdown(text: &str) -> Result<Vec<Vec<String>>> {
    let mut out = Vec::new();
    for (i, line) in text.lines().map(str::trim).enumerate().filter(|(_, l)| !l.is_empty()) {
        let inner = line
            .strip_prefix('|')
            .and_then(|l| l.strip_suffix('|'))
            .ok_or_else(|| anyhow!("line {} is not a table row: {line}", i + 1))?;
        let cells: Vec<String> = inner.split('|').map(|c| c.trim().to_string()).collect();
        if cells.iter().all(|c| !c.is_empty() && c.chars().all(|ch| ch == '-' || ch == ':')) {
            continue;
        }
        out.push(cells);
    }
    Ok(out)
}

/// Does the docs cell `docs` agree with the measured cell `measured` under `t`?
pub fn agrees(t: Tolerance, docs: &str, measured: &str) -> bool {
    match t {
        Tolerance::Key | Tolerance::Text => docs == measured,
        Tolerance::Within { abs, rel } => {
            let (dt, dn) = numbers(docs);
            let (mt, mn) = numbers(measured);
            dt == mt
                && dn.len() == mn.len()
                && dn.iter().zip(&mn).all(|(d, m)| (d - m).abs() <= abs + rel * d.abs())
        }
    }
}

/// The cell's text with every unsigned number replaced by `#`, and the numbers (decimal, with an
/// optional exponent such as `7.54e1` or `2.5e-3`). Signs stay in the text.
pub fn numbers(cell: &str) -> (String, Vec<f64>) {
    let chars: Vec<char> = cell.chars().collect();
    let (mut text, mut values) = (String::new(), Vec::new());
    let mut i = 0;
    while i < chars.len() {
        if !chars[i].is_ascii_digit() {
            text.push(chars[i]);
            i += 1;
            continue;
        }
        let start = i;
        while i < chars.len() && (chars[i].is_ascii_digit() || chars[i] == '.') {
            i += 1;
        }
        // An exponent only if digits follow (`e-3`, `e1`), so words after a number stay text.
        if i < chars.len() && chars[i] == 'e' {
            let mut j = i + 1;
            if j < chars.len() && (chars[j] == '-' || chars[j] == '+') {
                j += 1;
            }
            if j < chars.len() && chars[j].is_ascii_digit() {
                while j < chars.len() && chars[j].is_ascii_digit() {
                    j += 1;
                }
                i = j;
            }
        }
        let s: String = chars[start..i].iter().collect();
        match s.parse::<f64>() {
            Ok(v) => {
                text.push('#');
                values.push(v);
            }
            Err(_) => text.push_str(&s),
        }
    }
    (text, values)
}

/// `measure` on every run in order, each run's wall time printed to stderr (never to the docs):
/// `what` and `label` name the run there.
pub fn measure_each<R, T>(
    what: &str,
    runs: &[R],
    label: impl Fn(&R) -> String,
    measure: impl Fn(&R) -> Result<T>,
) -> Result<Vec<T>> {
    runs.iter()
        .map(|r| {
            let clock = std::time::Instant::now();
            let out = measure(r);
            eprintln!("  {what} {}: {:.2} s", label(r), clock.elapsed().as_secs_f64());
            out
        })
        .collect()
}

/// Measured rows computed once per scope and shared by the tables made from them (the shape
/// runs feed two tables; `cargo test` threads share them too).
pub struct Memo<T> {
    fast: OnceLock<Result<Vec<T>, String>>,
    full: OnceLock<Result<Vec<T>, String>>,
}

impl<T> Memo<T> {
    /// Nothing measured yet.
    pub const fn new() -> Self {
        Memo { fast: OnceLock::new(), full: OnceLock::new() }
    }

    /// The rows of `scope`, measured by `measure` the first time.
    pub fn get(&self, scope: Scope, measure: fn(Scope) -> Result<Vec<T>>) -> Result<&[T]> {
        let cell = match scope {
            Scope::Fast => &self.fast,
            Scope::Full => &self.full,
        };
        cell.get_or_init(|| measure(scope).map_err(|e| format!("{e:#}")))
            .as_deref()
            .map_err(|e| anyhow!("{e}"))
    }
}

impl<T> Default for Memo<T> {
    fn default() -> Self {
        Memo::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_split_text_and_values() {
        let (t, v) = numbers("1.904 → 1.591");
        assert_eq!((t.as_str(), v), ("# → #", vec![1.904, 1.591]));
        let (t, v) = numbers("Exact 7.54e1 (lb 2.5e-3)");
        assert_eq!((t.as_str(), v), ("Exact # (lb #)", vec![75.4, 0.0025]));
        let (t, v) = numbers("−1@25 +1@253");
        assert_eq!((t.as_str(), v), ("−#@# +#@#", vec![1.0, 25.0, 1.0, 253.0]));
        assert_eq!(numbers("5 each").0, "# each");
    }

    #[test]
    fn tolerances() {
        assert!(agrees(abs(0.02), "1.819", "1.830"));
        assert!(!agrees(abs(0.02), "1.819", "1.850"));
        assert!(!agrees(abs(0.02), "1.8 → 1.7", "1.8 / 1.7"));
        assert!(agrees(rel(0.1, 0.0), "34→0", "32→0"));
        assert!(!agrees(rel(0.1, 0.0), "34→0", "34→1"));
        assert!(!agrees(Tolerance::Text, "Exact", "Fallback"));
    }

    struct M(&'static str, f64);
    const COLS: &[Column<M>] = &[
        col("name", Tolerance::Key, |m| m.0.to_string()),
        col("x", abs(0.01), |m| format!("{:.3}", m.1)),
    ];

    #[test]
    fn render_and_compare_round_trip() {
        let r = Rendered::new(COLS, &[M("a", 1.0), M("b", 2.0)]);
        let md = r.markdown();
        assert_eq!(md, "| name | x |\n|---|---|\n| a | 1.000 |\n| b | 2.000 |\n");
        assert!(r.disagreements(&md).expect("parses").is_empty());
        let fast = Rendered::new(COLS, &[M("b", 2.005)]);
        assert!(fast.disagreements(&md).expect("parses").is_empty());
        let off = Rendered::new(COLS, &[M("b", 2.5), M("c", 1.0)]);
        let d = off.disagreements(&md).expect("parses");
        assert_eq!(d.len(), 2, "{d:?}");
        assert!(
            d[0].contains("docs say `2.000`, measured `2.500`") && d[1].contains("row c"),
            "{d:?}"
        );
    }
}
