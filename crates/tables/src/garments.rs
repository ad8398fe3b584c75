//! The inputs every table measures: the five GarmentCode garments in the repository's
//! `tests/data/garmentcode/` (found from this crate's manifest directory, so the command and the
//! tests read the same files wherever they are run from), and the tile-size rules the tables use.

use crate::table::Scope;
use anyhow::{Result, anyhow};
use std::path::PathBuf;
use unseam_garment::{Garment, load_garment};

/// The shared test garments, in table order.
pub const GARMENTS: [&str; 5] =
    ["tshirt", "pants", "circle_skirt", "skirt_8_panels", "shirt_lapel"];

/// The garments a table measures in `scope`: all of [`GARMENTS`], or only those in `fast`
/// (kept in [`GARMENTS`] order) for `cargo test`.
pub fn garments(scope: Scope, fast: &[&str]) -> Vec<&'static str> {
    GARMENTS.into_iter().filter(|g| scope == Scope::Full || fast.contains(g)).collect()
}

/// The repository root (two levels above this crate; canonical when it can be, so that error
/// messages name `…/docs/shape.md`, not `…/crates/tables/../../docs/shape.md`).
pub fn repo_root() -> PathBuf {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    root.canonicalize().unwrap_or(root)
}

/// Load `tests/data/garmentcode/<name>.json`; the error names the file.
pub fn garment(name: &str) -> Result<Garment> {
    let path = repo_root().join("tests/data/garmentcode").join(format!("{name}.json"));
    load_garment(&path).map(|l| l.garment).map_err(|e| anyhow!("{}: {e}", path.display()))
}

/// The tile size (mm) at which the garment's largest piece spans `tiles` tiles (its larger
/// bounding-box extent / tiles): the thesis scales the whole pattern, so the largest piece sets it.
pub fn tile_for(g: &Garment, tiles: f64) -> f64 {
    let width = g
        .pieces
        .iter()
        .map(|p| {
            let (a, b) = p.bounding_box();
            (b.x - a.x).max(b.y - a.y)
        })
        .fold(0.0, f64::max);
    width / tiles
}

/// The family of a piece name, without its side or index: `left_btorso` → `btorso`,
/// `pant_f_r` → `pant_f`, `skirt_panel_3` → `skirt_panel_*`. Tables merge a family's pieces
/// whose rows are identical.
pub fn family(name: &str) -> String {
    let n = name.strip_prefix("left_").or_else(|| name.strip_prefix("right_")).unwrap_or(name);
    let n = n.strip_suffix("_l").or_else(|| n.strip_suffix("_r")).unwrap_or(n);
    match n.rfind('_') {
        Some(i) if i + 1 < n.len() && n[i + 1..].chars().all(|c| c.is_ascii_digit()) => {
            format!("{}_*", &n[..i])
        }
        _ => n.to_string(),
    }
}

/// Merge per-piece rows whose cells (all but the name) are equal within a family, keeping first
/// appearance order. `rows` are (piece name, cells); the result's name is the piece's own name
/// for a single piece, `family (×n)` for a merged group, so a row is always identified uniquely.
pub fn merge_mirrored<C: PartialEq + Clone>(rows: &[(String, C)]) -> Vec<(String, C)> {
    let mut groups: Vec<(String, Vec<String>, C)> = Vec::new();
    for (name, cells) in rows {
        let fam = family(name);
        match groups.iter_mut().find(|(f, _, c)| *f == fam && c == cells) {
            Some(g) => g.1.push(name.clone()),
            None => groups.push((fam, vec![name.clone()], cells.clone())),
        }
    }
    groups
        .into_iter()
        .map(|(fam, names, cells)| match names.as_slice() {
            [one] => (one.clone(), cells),
            _ => (format!("{fam} (×{})", names.len()), cells),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn families_and_merging() {
        assert_eq!(family("left_btorso"), "btorso");
        assert_eq!(family("pant_f_r"), "pant_f");
        assert_eq!(family("skirt_panel_3"), "skirt_panel_*");
        assert_eq!(family("wb_back"), "wb_back");
        let rows: Vec<(String, u32)> =
            [("left_a", 1), ("right_a", 1), ("p_1", 2), ("p_2", 3), ("p_3", 2)]
                .map(|(n, c)| (n.to_string(), c))
                .to_vec();
        let merged: Vec<(String, u32)> = merge_mirrored(&rows);
        let names: Vec<&str> = merged.iter().map(|r| r.0.as_str()).collect();
        assert_eq!(names, ["a (×2)", "p_* (×2)", "p_2"]);
    }
}
