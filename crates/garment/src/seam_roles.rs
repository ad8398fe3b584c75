//! Seam roles: which seams hold the body together (centre, side, shoulder seams; a trouser's
//! inseam, outseam and crotch) and which attach a limb or a small part (sleeve to armhole, a
//! sleeve's own seams, cuff, collar, hood, waistband) — and the [`SeamMatch`] each gets under
//! `--match body` (body seams must match, the others prefer to) or `--match all` (all must).
//!
//! Pieces first ([`piece_roles`]), geometry and topology before names:
//! 1. **Limb**: a piece whose lengthwise seams form a tube held away from the body in its 3D
//!    placement ([`held_out_axis`]: an arm held out; its grain runs along the limb), unless it
//!    is sewn to its own mirror partner (`mirror_of`, either way) — a piece sewn to its mirror
//!    image sits on the body's centre line, as a trouser leg does at the centre front and back.
//!    Names are a hint for what geometry cannot see (a garment without placements, a sleeve
//!    on an arm that hangs): a piece whose name has the word `sleeve` or `arm` is a limb too,
//!    with the same mirror-partner exception.
//! 2. **Attachment**: any other piece smaller than [`ATTACHMENT_AREA`] of the largest piece's
//!    area (collars, cuffs, waistbands, pockets), or named with `collar`, `hood`, `cuff`,
//!    `waistband`, `wb`, `belt` or `pocket` (a hood is not small).
//! 3. **Body**: the rest — torso, skirt and trouser panels.
//!
//! A seam is then [`SeamRole::Attachment`] if either side is on an attachment, else
//! [`SeamRole::Limb`] if either side is on a limb, else [`SeamRole::Body`] (darts of a body
//! piece included). Invariant: one role per seam, in the garment's seam order; the result depends
//! only on the garment (not on the order of its pieces).

use crate::limb::{held_out_axis, seam_partners};
use crate::{Garment, Piece, SeamMatch};

/// A piece smaller than this fraction of the largest piece's area is an attachment.
pub const ATTACHMENT_AREA: f64 = 0.15;

/// What a piece is, for seam roles.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PieceRole {
    /// Torso, skirt or trouser panel.
    Body,
    /// A sleeve (a limb held away from the body).
    Limb,
    /// A small part sewn on: collar, cuff, waistband, pocket, hood.
    Attachment,
}

/// What a seam does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SeamRole {
    /// Between body pieces: centre, side, shoulder, inseam, outseam, crotch, darts.
    Body,
    /// On a limb: sleeve to armhole, the sleeve's own seams.
    Limb,
    /// Sews on an attachment: collar, cuff, waistband, hood.
    Attachment,
}

/// Which seams `--match` holds exactly.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum MatchMode {
    /// Only body seams must match; limb and attachment seams prefer to.
    Body,
    /// Every seam must match (what a garment file says when it says nothing).
    #[default]
    All,
}

impl MatchMode {
    /// Parse `body` or `all`.
    pub fn parse(s: &str) -> Option<MatchMode> {
        match s {
            "body" => Some(MatchMode::Body),
            "all" => Some(MatchMode::All),
            _ => None,
        }
    }

    /// The spelling `body` / `all`.
    pub fn as_str(self) -> &'static str {
        match self {
            MatchMode::Body => "body",
            MatchMode::All => "all",
        }
    }
}

impl PieceRole {
    /// `body`, `limb`, `attachment`.
    pub fn as_str(self) -> &'static str {
        match self {
            PieceRole::Body => "body",
            PieceRole::Limb => "limb",
            PieceRole::Attachment => "attachment",
        }
    }
}

impl SeamRole {
    /// `body`, `limb`, `attachment`.
    pub fn as_str(self) -> &'static str {
        match self {
            SeamRole::Body => "body",
            SeamRole::Limb => "limb",
            SeamRole::Attachment => "attachment",
        }
    }

    /// The priority a seam of this role gets under `mode`.
    pub fn matching(self, mode: MatchMode) -> SeamMatch {
        match (mode, self) {
            (MatchMode::All, _) | (MatchMode::Body, SeamRole::Body) => SeamMatch::Must,
            (MatchMode::Body, _) => SeamMatch::Prefer,
        }
    }
}

/// The words of a name, split at `_`, `-` and between letters and digits, lower case.
fn words(name: &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    let mut cur = String::new();
    let mut last_digit = None;
    for c in name.chars() {
        let boundary = c == '_' || c == '-' || last_digit.is_some_and(|d| d != c.is_ascii_digit());
        if boundary && !cur.is_empty() {
            out.push(std::mem::take(&mut cur));
        }
        if c != '_' && c != '-' {
            cur.push(c.to_ascii_lowercase());
            last_digit = Some(c.is_ascii_digit());
        } else {
            last_digit = None;
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

fn named(piece: &Piece, hints: &[&str]) -> bool {
    words(&piece.name).iter().any(|w| hints.contains(&w.as_str()))
}

/// Name hints of a limb.
const LIMB_WORDS: [&str; 3] = ["sleeve", "sleeves", "arm"];
/// Name hints of an attachment.
const ATTACHMENT_WORDS: [&str; 9] =
    ["collar", "hood", "cuff", "cuffs", "waistband", "wb", "belt", "pocket", "band"];

/// The role of every piece (module rule), in piece order.
pub fn piece_roles(g: &Garment) -> Vec<PieceRole> {
    let partners = seam_partners(g);
    let largest = g.pieces.iter().map(Piece::area).fold(0.0, f64::max);
    (0..g.pieces.len())
        .map(|i| {
            let p = &g.pieces[i];
            let held_out = held_out_axis(g, &partners, i).is_some();
            if (held_out || named(p, &LIMB_WORDS)) && !sewn_to_mirror(g, i) {
                PieceRole::Limb
            } else if p.area() < ATTACHMENT_AREA * largest || named(p, &ATTACHMENT_WORDS) {
                PieceRole::Attachment
            } else {
                PieceRole::Body
            }
        })
        .collect()
}

/// Whether piece i is sewn to its mirror partner (named by `mirror_of` either way).
fn sewn_to_mirror(g: &Garment, i: usize) -> bool {
    let name = &g.pieces[i].name;
    let partner = g.pieces.iter().position(|q| {
        q.mirror_of.as_deref() == Some(name.as_str())
            || g.pieces[i].mirror_of.as_deref() == Some(q.name.as_str())
    });
    let Some(j) = partner else { return false };
    g.seams.iter().any(|s| (s.a.piece == i && s.b.piece == j) || (s.a.piece == j && s.b.piece == i))
}

/// The role of every seam (module rule), in seam order.
pub fn seam_roles(g: &Garment) -> Vec<SeamRole> {
    let roles = piece_roles(g);
    g.seams
        .iter()
        .map(|s| {
            let role = |i: usize| roles.get(i).copied().unwrap_or(PieceRole::Body);
            let (a, b) = (role(s.a.piece), role(s.b.piece));
            if a == PieceRole::Attachment || b == PieceRole::Attachment {
                SeamRole::Attachment
            } else if a == PieceRole::Limb || b == PieceRole::Limb {
                SeamRole::Limb
            } else {
                SeamRole::Body
            }
        })
        .collect()
}

/// The priority of every seam under `mode`, in seam order.
pub fn seam_matches(g: &Garment, mode: MatchMode) -> Vec<SeamMatch> {
    seam_roles(g).into_iter().map(|r| r.matching(mode)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_split_into_lower_case_words() {
        assert_eq!(words("skirt_panel_0"), ["skirt", "panel", "0"]);
        assert_eq!(words("WB-front2"), ["wb", "front", "2"]);
        assert_eq!(words("left__Sleeve"), ["left", "sleeve"]);
    }

    #[test]
    fn body_seams_must_match_under_body_and_everything_under_all() {
        assert_eq!(SeamRole::Body.matching(MatchMode::Body), SeamMatch::Must);
        assert_eq!(SeamRole::Limb.matching(MatchMode::Body), SeamMatch::Prefer);
        assert_eq!(SeamRole::Attachment.matching(MatchMode::Body), SeamMatch::Prefer);
        for r in [SeamRole::Body, SeamRole::Limb, SeamRole::Attachment] {
            assert_eq!(r.matching(MatchMode::All), SeamMatch::Must);
        }
        assert_eq!(MatchMode::parse("body"), Some(MatchMode::Body));
        assert_eq!(MatchMode::parse("all").map(MatchMode::as_str), Some("all"));
        assert_eq!(MatchMode::parse("some"), None);
    }
}
