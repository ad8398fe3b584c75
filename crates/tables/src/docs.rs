//! The generated tables' place in a docs file: between the lines `<!-- tables:<id>:begin -->` and
//! `<!-- tables:<id>:end -->`, each marker exactly once and begin before end. What lies between
//! is owned by the generator and written as a blank line, the table, a blank line (so markdown
//! never reads a marker as part of the table); everything outside the markers is kept byte for
//! byte. Errors name the file and the marker that is missing, repeated or out of order.

use anyhow::{Result, bail};
use std::ops::Range;
use std::path::Path;

/// The begin and end marker lines of table `id`.
pub fn markers(id: &str) -> (String, String) {
    (format!("<!-- tables:{id}:begin -->"), format!("<!-- tables:{id}:end -->"))
}

/// The byte range strictly between table `id`'s markers in `text` (`file` names it in errors).
pub fn region(text: &str, id: &str, file: &Path) -> Result<Range<usize>> {
    let (begin, end) = markers(id);
    let find_once = |marker: &str| -> Result<usize> {
        let mut hits = text.match_indices(marker).map(|(i, _)| i);
        match (hits.next(), hits.next()) {
            (Some(i), None) => Ok(i),
            (None, _) => bail!(
                "{}: no `{marker}` marker (table {id} goes between `{}` and `{}` lines)",
                file.display(),
                markers(id).0,
                markers(id).1
            ),
            (Some(_), Some(_)) => {
                bail!("{}: the marker `{marker}` appears more than once", file.display())
            }
        }
    };
    let (b, e) = (find_once(&begin)?, find_once(&end)?);
    let start = b + begin.len();
    if e < start {
        bail!("{}: `{end}` comes before `{begin}`", file.display());
    }
    Ok(start..e)
}

/// `text` with table `id`'s region replaced by `table` (markdown ending in a newline).
pub fn splice(text: &str, id: &str, table: &str, file: &Path) -> Result<String> {
    let r = region(text, id, file)?;
    Ok(format!("{}\n\n{table}\n{}", &text[..r.start], &text[r.end..]))
}

#[cfg(test)]
mod tests {
    use super::*;

    const DOC: &str = "# Doc\n\nprose\n<!-- tables:t:begin -->\nold\n<!-- tables:t:end -->\nmore\n";

    #[test]
    fn splice_replaces_only_the_region_and_is_idempotent() {
        let f = Path::new("docs/x.md");
        let once = splice(DOC, "t", "| a |\n|---|\n", f).expect("splices");
        assert_eq!(
            once,
            "# Doc\n\nprose\n<!-- tables:t:begin -->\n\n| a |\n|---|\n\n<!-- tables:t:end -->\nmore\n"
        );
        assert_eq!(splice(&once, "t", "| a |\n|---|\n", f).expect("splices"), once);
        let r = region(&once, "t", f).expect("region");
        assert_eq!(&once[r], "\n\n| a |\n|---|\n\n");
    }

    #[test]
    fn marker_errors_name_the_file_and_the_marker() {
        let f = Path::new("docs/x.md");
        let e = region(DOC, "u", f).expect_err("missing").to_string();
        assert!(e.contains("docs/x.md") && e.contains("<!-- tables:u:begin -->"), "{e}");
        let twice = format!("{DOC}<!-- tables:t:end -->\n");
        let e = region(&twice, "t", f).expect_err("twice").to_string();
        assert!(e.contains("more than once") && e.contains("tables:t:end"), "{e}");
        let swapped = "<!-- tables:t:end -->\n<!-- tables:t:begin -->\n";
        let e = region(swapped, "t", f).expect_err("order").to_string();
        assert!(e.contains("comes before"), "{e}");
    }
}
