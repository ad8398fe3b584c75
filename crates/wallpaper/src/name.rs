//! The names of the 17 wallpaper groups in the international (IUC) short notation, with parsing,
//! printing and serde as lower-case strings (`p4m`, `p31m`, …).

use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// The 17 wallpaper groups, in the international (IUC) short notation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
#[allow(missing_docs)]
pub enum GroupName {
    P1,
    P2,
    Pm,
    Pg,
    Cm,
    Pmm,
    Pmg,
    Pgg,
    Cmm,
    P4,
    P4m,
    P4g,
    P3,
    P3m1,
    P31m,
    P6,
    P6m,
}

/// Which kind of lattice a group requires.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LatticeKind {
    /// Any lattice (p1, p2).
    Oblique,
    /// Orthogonal lattice vectors (1,0), (0,h) (pm, pg, pmm, pmg, pgg).
    Rectangular,
    /// Centred rectangular, also called rhombic: (1,0), (½, h/2) (cm, cmm).
    Centred,
    /// The square lattice (1,0), (0,1) (p4, p4m, p4g).
    Square,
    /// The hexagonal lattice (1,0), (½, √3/2) (p3, p3m1, p31m, p6, p6m).
    Hexagonal,
}

impl GroupName {
    /// All groups, in the usual order.
    pub const ALL: [GroupName; 17] = [
        GroupName::P1,
        GroupName::P2,
        GroupName::Pm,
        GroupName::Pg,
        GroupName::Cm,
        GroupName::Pmm,
        GroupName::Pmg,
        GroupName::Pgg,
        GroupName::Cmm,
        GroupName::P4,
        GroupName::P4m,
        GroupName::P4g,
        GroupName::P3,
        GroupName::P3m1,
        GroupName::P31m,
        GroupName::P6,
        GroupName::P6m,
    ];

    /// The lower-case name, e.g. `p4m`.
    pub fn as_str(self) -> &'static str {
        match self {
            GroupName::P1 => "p1",
            GroupName::P2 => "p2",
            GroupName::Pm => "pm",
            GroupName::Pg => "pg",
            GroupName::Cm => "cm",
            GroupName::Pmm => "pmm",
            GroupName::Pmg => "pmg",
            GroupName::Pgg => "pgg",
            GroupName::Cmm => "cmm",
            GroupName::P4 => "p4",
            GroupName::P4m => "p4m",
            GroupName::P4g => "p4g",
            GroupName::P3 => "p3",
            GroupName::P3m1 => "p3m1",
            GroupName::P31m => "p31m",
            GroupName::P6 => "p6",
            GroupName::P6m => "p6m",
        }
    }

    /// The lattice the group requires.
    pub fn lattice_kind(self) -> LatticeKind {
        use GroupName::*;
        match self {
            P1 | P2 => LatticeKind::Oblique,
            Pm | Pg | Pmm | Pmg | Pgg => LatticeKind::Rectangular,
            Cm | Cmm => LatticeKind::Centred,
            P4 | P4m | P4g => LatticeKind::Square,
            P3 | P3m1 | P31m | P6 | P6m => LatticeKind::Hexagonal,
        }
    }

    /// Order of the highest rotation (1, 2, 3, 4 or 6); the centre of that rotation is the origin.
    pub fn rotation_order(self) -> u32 {
        use GroupName::*;
        match self {
            P1 | Pm | Pg | Cm => 1,
            P2 | Pmm | Pmg | Pgg | Cmm => 2,
            P3 | P3m1 | P31m => 3,
            P4 | P4m | P4g => 4,
            P6 | P6m => 6,
        }
    }

    /// Whether the group contains orientation-reversing elements (reflections or glides).
    pub fn has_reflections(self) -> bool {
        !matches!(
            self,
            GroupName::P1 | GroupName::P2 | GroupName::P3 | GroupName::P4 | GroupName::P6
        )
    }

    /// Order of the point group (number of linear parts): rotation order, doubled with reflections.
    pub fn point_group_order(self) -> u32 {
        self.rotation_order() * if self.has_reflections() { 2 } else { 1 }
    }

    /// The name of the orientation-preserving subgroup (p4g → p4, pmg → p2, cm → p1, …).
    pub fn rotation_subgroup(self) -> GroupName {
        match self.rotation_order() {
            1 => GroupName::P1,
            2 => GroupName::P2,
            3 => GroupName::P3,
            4 => GroupName::P4,
            _ => GroupName::P6,
        }
    }
}

impl fmt::Display for GroupName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for GroupName {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let l = s.trim().to_ascii_lowercase();
        GroupName::ALL.iter().copied().find(|g| g.as_str() == l).ok_or_else(|| {
            format!(
                "unknown wallpaper group '{s}'; expected one of: {}",
                GroupName::ALL.map(|g| g.as_str()).join(", ")
            )
        })
    }
}
