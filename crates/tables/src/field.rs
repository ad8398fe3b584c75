//! docs/crossfield.md, the cross field of every piece (thesis 6.1–6.3): at 5 mm spacing, the
//! corners and their valences, the singularities of the harmonic, Ginzburg–Landau (MBO) and
//! default (`Auto`) fields — index and distance from the piece's sampled boundary — and where
//! the default field's separatrices end. Pieces of one family with identical rows are merged.
//! Fast rows: tshirt and pants.

use crate::garments::{garment, garments, merge_mirrored};
use crate::table::{
    Column, Rendered, Scope, Table, Tolerance::Key, Tolerance::Text, abs, col, measure_each,
};
use anyhow::{Result, anyhow};
use unseam_garment::Garment;
use unseam_methods::stages::crossfield::{PieceCrossField, StreamEnd, garment_cross_fields};
use unseam_methods::{FieldKind, FieldOptions};

/// Mesh spacing of the fields (mm), as in the method's default field options.
pub const SPACING_MM: f64 = 5.0;

/// The fields compared, in column order.
pub const KINDS: [FieldKind; 3] = [FieldKind::Harmonic, FieldKind::GinzburgLandau, FieldKind::Auto];

/// The cells of one piece (all but its name), equal for mirrored pieces.
#[derive(Clone, Debug, PartialEq)]
pub struct PieceField {
    /// Corner valences, e.g. `6 × 1; tie 132°`.
    pub corners: String,
    /// Singularities per field of [`KINDS`], e.g. `−1@25 −1@35`.
    pub singularities: [String; 3],
    /// The kind the default field used.
    pub default_kind: String,
    /// Default field's separatrices: total and ends on boundary / singularity / corner.
    pub separatrices: String,
    /// Default field's unfinished separatrices, fallback directions, cancelled pairs, omitted
    /// corner singularities.
    pub diagnostics: String,
}

/// One table row.
pub struct FieldRow {
    /// Garment name.
    pub garment: &'static str,
    /// Piece name or `family (×n)`.
    pub piece: String,
    /// Its cells.
    pub field: PieceField,
}

/// Distance from p to the piece's sampled boundary polygon (mm).
fn boundary_distance(f: &PieceCrossField, p: unseam_geom::Point) -> f64 {
    let v = &f.field.vertices;
    let nb = f.field.boundary.len();
    (0..nb)
        .map(|k| {
            let a = v[k];
            let b = v[(k + 1) % nb];
            let e = b - a;
            let u = ((p - a).dot(e) / e.hypot2()).clamp(0.0, 1.0);
            (a + e * u).distance(p)
        })
        .fold(f64::INFINITY, f64::min)
}

/// `−1@25 −1@35` (index in quarters, then mm from the boundary, sorted), or `none`.
fn singularities(f: &PieceCrossField) -> String {
    let mut s: Vec<(i32, f64)> =
        f.singularities.iter().map(|s| (s.index_quarters, boundary_distance(f, s.point))).collect();
    if s.is_empty() {
        return "none".into();
    }
    s.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let one = |(q, d): (i32, f64)| {
        let sign = if q < 0 { '−' } else { '+' };
        format!("{sign}{}@{d:.0}", q.abs())
    };
    s.into_iter().map(one).collect::<Vec<_>>().join(" ")
}

/// `6 × 1` or `9 × 1, 2 × −2; tie 132°` (valences, most frequent first, then ties' turns).
fn corners(f: &PieceCrossField) -> String {
    let mut counts: Vec<(i32, usize)> = Vec::new();
    for c in &f.corners {
        match counts.iter_mut().find(|(v, _)| *v == c.valence) {
            Some(e) => e.1 += 1,
            None => counts.push((c.valence, 1)),
        }
    }
    counts.sort_by(|a, b| b.1.cmp(&a.1).then(b.0.cmp(&a.0)));
    let v = |x: i32| if x < 0 { format!("−{}", -x) } else { x.to_string() };
    let mut out =
        counts.iter().map(|&(x, n)| format!("{n} × {}", v(x))).collect::<Vec<_>>().join(", ");
    let ties: Vec<String> =
        f.corners.iter().filter(|c| c.tie).map(|c| format!("{:.0}°", c.turn_deg)).collect();
    if !ties.is_empty() {
        out += &format!("; tie {}", ties.join(" "));
    }
    out
}

fn fields(g: &Garment, kind: FieldKind) -> Result<Vec<PieceCrossField>> {
    garment_cross_fields(g, &FieldOptions { spacing_mm: SPACING_MM, kind })
        .map_err(|e| anyhow!("{} {kind:?} field: {e}", g.name))
}

/// Every piece's cells of one garment, in garment order.
pub fn measure(name: &'static str) -> Result<Vec<(String, PieceField)>> {
    let g = garment(name)?;
    let per_kind: Vec<Vec<PieceCrossField>> =
        KINDS.iter().map(|&k| fields(&g, k)).collect::<Result<_>>()?;
    let [h, gl, auto] = [&per_kind[0], &per_kind[1], &per_kind[2]];
    let mut out = Vec::new();
    for (pi, piece) in g.pieces.iter().enumerate() {
        let (Some(fh), Some(fg), Some(fa)) = (h.get(pi), gl.get(pi), auto.get(pi)) else {
            return Err(anyhow!("{name}: no field for piece {}", piece.name));
        };
        let ends =
            |want: fn(&StreamEnd) -> bool| fa.separatrices.iter().filter(|l| want(&l.end)).count();
        let d = &fa.diagnostics;
        out.push((
            piece.name.clone(),
            PieceField {
                corners: corners(fa),
                singularities: [singularities(fh), singularities(fg), singularities(fa)],
                default_kind: d.kind.map_or("–".into(), |k| format!("{k:?}")),
                separatrices: format!(
                    "{} ({} / {} / {})",
                    fa.separatrices.len(),
                    ends(|e| matches!(e, StreamEnd::Boundary { .. })),
                    ends(|e| matches!(e, StreamEnd::Singularity(_))),
                    ends(|e| matches!(e, StreamEnd::Corner(_))),
                ),
                diagnostics: format!(
                    "{} / {} / {} / {}",
                    d.unfinished_separatrices,
                    d.fallback_directions.len(),
                    d.cancelled_pairs,
                    d.corner_singularities_omitted
                ),
            },
        ));
    }
    Ok(out)
}

fn measure_all(scope: Scope) -> Result<Vec<FieldRow>> {
    // `cargo test` measures these; Poincaré–Hopf, separatrix ends and the circle skirt's
    // singularity-free default field are asserted on every garment by
    // `crates/methods/tests/crossfield_field.rs`.
    let names = garments(scope, &["tshirt", "pants"]);
    let per_garment = measure_each("cross fields", &names, |n| n.to_string(), |&n| measure(n))?;
    Ok(names
        .iter()
        .zip(per_garment)
        .flat_map(|(&garment, pieces)| {
            merge_mirrored(&pieces).into_iter().map(move |(piece, field)| FieldRow {
                garment,
                piece,
                field,
            })
        })
        .collect())
}

/// The field table's columns.
pub const FIELD_COLUMNS: &[Column<FieldRow>] = &[
    col("garment", Key, |r| r.garment.to_string()),
    col("piece", Key, |r| r.piece.clone()),
    col("corners (valence)", Text, |r| r.field.corners.clone()),
    col("harmonic", abs(1.0), |r| r.field.singularities[0].clone()),
    col("Ginzburg–Landau (MBO)", abs(1.0), |r| r.field.singularities[1].clone()),
    col("default", abs(1.0), |r| format!("{}: {}", r.field.default_kind, r.field.singularities[2])),
    col("separatrices (boundary / singularity / corner)", abs(0.0), |r| {
        r.field.separatrices.clone()
    }),
    col("unfinished / fallback / cancelled / omitted", abs(0.0), |r| r.field.diagnostics.clone()),
];

/// docs/crossfield.md, the cross fields.
pub const FIELDS: Table = Table {
    id: "crossfield:field",
    doc: "docs/crossfield.md",
    render: |scope| Ok(Rendered::new(FIELD_COLUMNS, &measure_all(scope)?)),
};
