//! Method dispatch: the one place that maps a method name to the code that parameterizes a
//! garment, and picks the best method for a group.

use anyhow::{Result, bail};
use unseam_garment::Garment;
use unseam_param::Parameterization;
use unseam_wallpaper::{Group, GroupName};

/// Methods `--method` accepts.
pub const METHODS: [&str; 4] = ["naive", "sixfold", "shape", "crossfield"];

/// The best available method for a group: `sixfold` for p6/p6m (exact continuity by
/// construction), `shape` for groups with 4-fold rotations, else `naive`.
pub fn best_method(group: GroupName) -> &'static str {
    match group {
        GroupName::P6 | GroupName::P6m => "sixfold",
        GroupName::P4 | GroupName::P4m | GroupName::P4g => "shape",
        _ => "naive",
    }
}

/// Run method `name` (already resolved from `auto`). Returns the parameterization and the
/// method's warnings (e.g. seams it could not make continuous, and why).
pub fn parameterize(
    name: &str,
    garment: &Garment,
    group: &Group,
    tile_mm: f64,
    seams: &str,
) -> Result<(Parameterization, Vec<String>)> {
    match name {
        "naive" => {
            let mesh = unseam_mesh::mesh_garment(garment, &unseam_mesh::MeshOptions::default())?;
            Ok((unseam_methods::naive::naive(garment, &mesh, group, tile_mm)?, Vec::new()))
        }
        "sixfold" => {
            let opts = unseam_methods::sixfold::SixfoldOptions::default();
            let r = unseam_methods::sixfold::sixfold(garment, group, tile_mm, &opts)?;
            // A right-to-wrong seam joins the two sides with the same orientation; only a
            // reflection can carry the print across it, and p6 has none (p6m does).
            let warnings = if group.name == GroupName::P6 {
                garment
                    .seams
                    .iter()
                    .filter(|s| s.same_direction)
                    .map(|s| {
                        format!(
                            "seam {} ~ {} is not continuous: it sews the right side to the wrong \
                             side, and p6 has no reflections, so the print folds back there \
                             (use a p6m print)",
                            garment.segment_name(s.a),
                            garment.segment_name(s.b)
                        )
                    })
                    .collect()
            } else {
                Vec::new()
            };
            Ok((r.parameterization, warnings))
        }
        "shape" => {
            use unseam_methods::shape::{SeamMode, ShapeOptions};
            let seams = if seams == "fixed" { SeamMode::Fixed } else { SeamMode::Transfer };
            let opts = ShapeOptions { seams, ..ShapeOptions::default() };
            let r = unseam_methods::shape::shape(garment, group, tile_mm, &opts)?;
            let warnings = r
                .report
                .unmatched_seams
                .iter()
                .map(|u| format!("seam {} ~ {} is not continuous: {}", u.a, u.b, u.reason))
                .collect();
            Ok((r.parameterization, warnings))
        }
        "crossfield" => {
            let opts = unseam_methods::crossfield::CrossfieldOptions::default();
            let r = unseam_methods::crossfield::crossfield(garment, group, tile_mm, &opts)?;
            let mut warnings = Vec::new();
            for p in &r.report.pieces {
                for n in &p.not_quads {
                    warnings.push(format!(
                        "piece '{}': a patch near ({:.1}, {:.1}) mm is not four-sided (its corners \
                         add up to {}); it is left unprinted",
                        p.name, n.at.x, n.at.y, n.corners
                    ));
                }
            }
            for s in &r.report.folded_seams {
                warnings.push(format!(
                    "seam {s} is not continuous: it sews the right side to the wrong side, and \
                     the print cannot be mirrored there ({})",
                    if group.name == GroupName::P4 {
                        "p4 has no reflections; use p4m or p4g"
                    } else {
                        "the mirrorings conflict"
                    }
                ));
            }
            for s in &r.report.alignment.unmatched {
                warnings.push(format!("seam {s}: its streamline ends could not be paired"));
            }
            Ok((r.parameterization, warnings))
        }
        other => bail!("unknown method '{other}'; expected one of: auto, {}", METHODS.join(", ")),
    }
}
