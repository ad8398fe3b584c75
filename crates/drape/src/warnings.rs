//! What the drape warns about: outcomes that are not errors (every file is still written and the
//! command succeeds) but mean the picture does not show the garment as worn. Each warning says
//! what happened and what to do; they go into `drape.json` (`warnings`, `fell`) and are printed
//! after the headline as `WARNING: …` lines.
//!
//! * **fell**: the settled garment's top (highest vertex, m) is below [`FELL_TOP_M`] — a garment
//!   is held up at the waist or higher, so below it the waistband slid over the hips or the shirt
//!   off the shoulders (the tests check the same height). A garment that *started* lower than
//!   that counts as fallen when its top sank more than [`FELL_DROP_M`].
//! * **inverted triangles** (see [`crate::measure`]): any at all.
//! * **open seams**: a seam vertex pair more than [`SEAM_OPEN_MM`] apart.
//! * **stretch**: stretch p95 above [`STRETCH_WARN`] — the garment is smaller than the body proxy
//!   (or was started on the wrong side of it) and is stretched over it.
//! * **automatic arrangement**: not every piece has a GarmentCode placement, so the 3D start is
//!   the cylinder of [`crate::placement`] — a guess.
//! * **slow**: before simulating, the estimated simulation time ([`estimated_simulation_seconds`])
//!   is over [`SLOW_WARN_S`].

use crate::measure::Measures;
use crate::placement::Arrangement;

/// A garment whose settled top is below this height (m) has fallen off the body.
pub const FELL_TOP_M: f64 = 0.9;
/// For a garment that starts below [`FELL_TOP_M`]: it has fallen when its top sank more than
/// this, m.
pub const FELL_DROP_M: f64 = 0.3;
/// A seam pair farther apart than this (mm) is an open seam.
pub const SEAM_OPEN_MM: f64 = 1.0;
/// Stretch p95 above this (0.2 = 20 %) means the garment is smaller than the body proxy.
pub const STRETCH_WARN: f64 = 0.2;
/// Estimated simulation times above this (s) are warned about before the simulation starts.
pub const SLOW_WARN_S: f64 = 60.0;
/// Simulation cost per vertex and substep, s, on the 2-core test machine: measured 1.2–1.3 × 10⁻⁷ s
/// at the default settings (tshirt 5 317 vertices × 4 800 substeps in 3.0 s, skirt_8_panels
/// 11 067 in 6.6 s) and 1.9 × 10⁻⁷ s on a finer mesh (tube at 8 mm: 11 374 vertices × 17 040
/// substeps in 36.6 s); the estimate takes the larger, rounded up.
pub const SECONDS_PER_VERTEX_SUBSTEP: f64 = 2.0e-7;

/// Whether a garment whose top was at `start_top_m` before and at `settled_top_m` after the
/// simulation has fallen (see the module documentation).
pub fn fell(start_top_m: f64, settled_top_m: f64) -> bool {
    let floor = if start_top_m >= FELL_TOP_M { FELL_TOP_M } else { start_top_m - FELL_DROP_M };
    settled_top_m < floor
}

/// The simulation's estimated wall time, s, for `vertices` over `substeps` substeps in all.
pub fn estimated_simulation_seconds(vertices: usize, substeps: u64) -> f64 {
    vertices as f64 * substeps as f64 * SECONDS_PER_VERTEX_SUBSTEP
}

/// The warning for a slow simulation, if the estimate is over [`SLOW_WARN_S`].
pub fn slow_warning(
    spacing_mm: f64,
    vertices: usize,
    substeps_per_frame: u32,
    substeps: u64,
) -> Option<String> {
    let estimate = estimated_simulation_seconds(vertices, substeps);
    (estimate > SLOW_WARN_S).then(|| {
        format!(
            "the drape mesh at {spacing_mm} mm has {vertices} vertices and {substeps_per_frame} \
             substeps per frame ({substeps} in all): the simulation will take about {} on one \
             core; a coarser --drape-spacing-mm (default 15) is much faster",
            duration(estimate)
        )
    })
}

fn duration(s: f64) -> String {
    if s < 120.0 {
        format!("{s:.0} s")
    } else if s < 7200.0 {
        format!("{:.0} min", s / 60.0)
    } else {
        format!("{:.1} h", s / 3600.0)
    }
}

/// Everything the drape found, in a fixed order: (fell, warnings).
pub fn outcome_warnings(
    m: &Measures,
    arrangement: Arrangement,
    unplaced: usize,
    pieces: usize,
    start_top_m: f64,
    settled_top_m: f64,
) -> (bool, Vec<String>) {
    let mut w = Vec::new();
    if arrangement == Arrangement::Cylinder {
        w.push(format!(
            "{unplaced} of {pieces} pieces have no GarmentCode 3D placement, so the 3D start is \
             automatic (the pieces hung round a cylinder at the waist): a guess, not how the \
             garment is worn; for a real drape import the garment from GarmentCode, whose \
             pieces carry their placement"
        ));
    }
    let fallen = fell(start_top_m, settled_top_m);
    if fallen {
        w.push(format!(
            "the garment fell: its top is at {:.2} m after settling (it started at {:.2} m; a \
             worn garment stays above {FELL_TOP_M} m): it does not fit the body proxy, or its 3D \
             start is wrong (pieces inside the body or on the wrong side of it); check the \
             pieces' placements in garment.unseam.json",
            settled_top_m, start_top_m
        ));
    }
    if m.inverted_triangles > 0 {
        let first = m
            .inverted_at
            .first()
            .map(|t| {
                format!(
                    ", the first in piece '{}' at ({:.0}, {:.0}, {:.0}) mm",
                    t.piece, t.at_mm[0], t.at_mm[1], t.at_mm[2]
                )
            })
            .unwrap_or_default();
        w.push(format!(
            "{} of {} triangles are inverted (turned inside out or collapsed{first}): the cloth \
             is folded through itself or caught on the body; see inverted_at in drape.json, \
             check the pieces' 3D start, or try another --drape-spacing-mm",
            m.inverted_triangles, m.triangles
        ));
    }
    if m.seam_gap_max_mm > SEAM_OPEN_MM {
        w.push(format!(
            "a seam is still {:.1} mm open (pieces {}): it is caught on the body or its pieces \
             start too far apart; check their 3D start",
            m.seam_gap_max_mm, m.seam_gap_worst
        ));
    }
    if m.stretch_p95 > STRETCH_WARN {
        w.push(format!(
            "stretch p95 is {:.0} % (over {:.0} %): the garment seems smaller than the body \
             proxy and is stretched over it (the proxy is one fixed figure, hips 1045 mm, waist \
             840 mm, chest 924 mm round), or its pieces started on the wrong side of the body",
            100.0 * m.stretch_p95,
            100.0 * STRETCH_WARN
        ));
    }
    (fallen, w)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fell_below_the_waist_or_sank() {
        assert!(!fell(1.45, 1.40));
        assert!(fell(1.45, 0.05));
        assert!(fell(1.1, 0.85));
        assert!(!fell(0.6, 0.5));
        assert!(fell(0.6, 0.2));
    }

    #[test]
    fn slow_estimate_scales_with_vertices_and_substeps() {
        // The tshirt at 15 mm: 5 317 vertices × 4 800 substeps ≈ 5 s, no warning.
        assert!(slow_warning(15.0, 5317, 20, 4800).is_none());
        // At 3 mm: 25× the vertices, 500 substeps a frame: over half an hour.
        let w = slow_warning(3.0, 133_000, 500, 120_000).unwrap_or_default();
        assert!(w.contains("about 53 min") && w.contains("--drape-spacing-mm"), "{w}");
    }
}
