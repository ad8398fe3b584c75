//! What a method could not do, as typed warnings: the seams it left discontinuous and why,
//! the patches it left unprinted. Each [`MethodWarning`] displays as one sentence naming the
//! seam or piece and what to do about it. Each method module reads its own warnings off its
//! report (`sixfold` off the garment: its seams' directions decide them).
//!
//! Seam names are as each method's report gives them: `piece.segment ~ piece.segment` for
//! `sixfold` and `shape`, `piece.segment~piece.segment` for `crossfield`.

use std::fmt;
use unseam_wallpaper::GroupName;

/// Something a method could not do.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum MethodWarning {
    /// A seam across which the print does not continue.
    SeamNotContinuous {
        /// The seam, as the method's report names it.
        seam: String,
        /// Why.
        why: SeamBreak,
    },
    /// Method `crossfield`: the streamline ends on the two sides of a seam could not be paired,
    /// so the patches there do not meet corner to corner.
    UnpairedStreamlineEnds {
        /// The seam, `piece.segment` names of its two sides.
        seam: String,
    },
    /// Method `crossfield`: a face of a piece's subdivision is not four-sided; it gets no print.
    PatchNotFourSided {
        /// Piece name.
        piece: String,
        /// A point inside the patch, mm: (x, y).
        at: (f64, f64),
        /// The number of corners its turns add up to.
        corners: i32,
    },
    /// Method `field`: the grain weight asked for printed too much of the area off size, so a
    /// lower one was used (the pieces turn more, the print keeps its size).
    GrainWeightLowered {
        /// The weight asked for.
        asked: f64,
        /// The share of the area it printed outside [0.8, 1.25].
        off_size_share: f64,
        /// The weight used.
        used: f64,
    },
}

/// Why a seam is not continuous. Every case is a right-to-wrong seam (it joins the two sides
/// with the same orientation), which only a reflection can carry the print across.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[serde(tag = "reason", rename_all = "snake_case")]
pub enum SeamBreak {
    /// Method `sixfold`: the group has no reflections, so the print folds back there.
    FoldsBack {
        /// The print's group (p6).
        group: GroupName,
    },
    /// Method `shape`: the group has no mirror to join the seam with; left discontinuous.
    NoMirror {
        /// The print's group (p4).
        group: GroupName,
    },
    /// Method `crossfield`: the group has no reflections, so the print cannot be mirrored.
    CannotMirror {
        /// The print's group (p4).
        group: GroupName,
    },
    /// Method `crossfield`: the right-to-wrong seams ask a piece to be printed mirrored and not
    /// mirrored at once (they close a cycle of odd length).
    ConflictingMirrorings,
    /// The garment marks the seam `match: free`: not matched, as asked.
    Free,
    /// A `match: prefer` seam left to break: holding it would turn its pieces against each other
    /// by this many degrees (mod 90°), more than allowed.
    Preferred {
        /// The turn holding it would force, degrees.
        turn_deg: f64,
    },
}

/// The groups with the same rotations as `group` and reflections too, for advice.
fn with_reflections(group: GroupName) -> &'static str {
    match group {
        GroupName::P6 => "p6m",
        GroupName::P4 => "p4m or p4g",
        GroupName::P3 => "p3m1 or p31m",
        GroupName::P2 => "pmm or cmm",
        _ => "pm or cm",
    }
}

impl fmt::Display for SeamBreak {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        const RIGHT_TO_WRONG: &str = "it sews the right side to the wrong side";
        match *self {
            SeamBreak::FoldsBack { group } => write!(
                f,
                "{RIGHT_TO_WRONG}, and {group} has no reflections, so the print folds back there \
                 (use a {} print)",
                with_reflections(group)
            ),
            SeamBreak::NoMirror { group } => write!(
                f,
                "right-to-wrong seam: joining it needs a mirror, and {group} has none (use a {} \
                 print); left discontinuous",
                with_reflections(group)
            ),
            SeamBreak::CannotMirror { group } => write!(
                f,
                "{RIGHT_TO_WRONG}, and the print cannot be mirrored there ({group} has no \
                 reflections; use {})",
                with_reflections(group)
            ),
            SeamBreak::ConflictingMirrorings => write!(
                f,
                "{RIGHT_TO_WRONG}, and the print cannot be mirrored there (the mirrorings \
                 conflict)"
            ),
            SeamBreak::Free => write!(f, "the garment marks it `match: free`; not matched"),
            SeamBreak::Preferred { turn_deg } => write!(
                f,
                "it is `match: prefer`, and holding it would turn the print {turn_deg:+.1}° off \
                 the pieces' grain; left to break there (the mismatch is in the report)"
            ),
        }
    }
}

impl fmt::Display for MethodWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MethodWarning::SeamNotContinuous { seam, why } => {
                write!(f, "seam {seam} is not continuous: {why}")
            }
            MethodWarning::UnpairedStreamlineEnds { seam } => {
                write!(f, "seam {seam}: its streamline ends could not be paired")
            }
            MethodWarning::GrainWeightLowered { asked, off_size_share, used } => write!(
                f,
                "grain weight {asked} printed {:.1} % of the area off size (outside [0.8, 1.25]): \
                 holding every must seam with the pieces on grain stretches the print; used \
                 grain weight {used} (give --grain-weight to choose)",
                100.0 * off_size_share
            ),
            MethodWarning::PatchNotFourSided { piece, at, corners } => write!(
                f,
                "piece '{piece}': a patch near ({:.1}, {:.1}) mm is not four-sided (its corners \
                 add up to {corners}); it is left unprinted",
                at.0, at.1
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The texts the command line has always printed, word for word.
    #[test]
    fn texts_are_the_established_sentences() {
        let w = |seam: &str, why| MethodWarning::SeamNotContinuous { seam: seam.into(), why };
        assert_eq!(
            w("a.s ~ b.t", SeamBreak::FoldsBack { group: GroupName::P6 }).to_string(),
            "seam a.s ~ b.t is not continuous: it sews the right side to the wrong side, and p6 \
             has no reflections, so the print folds back there (use a p6m print)"
        );
        assert_eq!(
            w("a.s ~ b.t", SeamBreak::NoMirror { group: GroupName::P4 }).to_string(),
            "seam a.s ~ b.t is not continuous: right-to-wrong seam: joining it needs a mirror, \
             and p4 has none (use a p4m or p4g print); left discontinuous"
        );
        assert_eq!(
            w("a.s~b.t", SeamBreak::CannotMirror { group: GroupName::P4 }).to_string(),
            "seam a.s~b.t is not continuous: it sews the right side to the wrong side, and the \
             print cannot be mirrored there (p4 has no reflections; use p4m or p4g)"
        );
        assert_eq!(
            w("a.s~b.t", SeamBreak::ConflictingMirrorings).to_string(),
            "seam a.s~b.t is not continuous: it sews the right side to the wrong side, and the \
             print cannot be mirrored there (the mirrorings conflict)"
        );
        let unpaired = MethodWarning::UnpairedStreamlineEnds { seam: "a.s~b.t".into() };
        assert_eq!(unpaired.to_string(), "seam a.s~b.t: its streamline ends could not be paired");
        let patch =
            MethodWarning::PatchNotFourSided { piece: "front".into(), at: (1.5, -3.0), corners: 5 };
        assert_eq!(
            patch.to_string(),
            "piece 'front': a patch near (1.5, -3.0) mm is not four-sided (its corners add up to \
             5); it is left unprinted"
        );
    }
}
