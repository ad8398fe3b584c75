//! The 17 wallpaper groups. (Skeleton: the issue-3 work replaces this file.)

use kurbo::{Point, Vec2};
use std::fmt;
use std::str::FromStr;

/// The 17 wallpaper groups, in the international (IUC) short notation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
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
}

impl fmt::Display for GroupName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for GroupName {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let l = s.to_ascii_lowercase();
        GroupName::ALL.iter().copied().find(|g| g.as_str() == l).ok_or_else(|| {
            format!(
                "unknown wallpaper group '{s}'; expected one of: {}",
                GroupName::ALL.map(|g| g.as_str()).join(", ")
            )
        })
    }
}

/// An isometry of the plane: x ↦ L·x + t with L orthogonal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Isometry {
    /// Image of (1,0) under the linear part.
    pub col_x: Vec2,
    /// Image of (0,1) under the linear part.
    pub col_y: Vec2,
    /// Translation.
    pub translation: Vec2,
}

impl Isometry {
    /// Apply to a point.
    pub fn apply(&self, p: Point) -> Point {
        (self.col_x * p.x + self.col_y * p.y + self.translation).to_point()
    }
}

/// A wallpaper group with its lattice.
#[derive(Debug, Clone, PartialEq)]
pub struct Group {
    /// Which group.
    pub name: GroupName,
    /// The two lattice vectors, in pattern units (the first is (1, 0)).
    pub lattice: [Vec2; 2],
}

impl Group {
    /// The group with its default lattice.
    pub fn new(name: GroupName) -> Group {
        let hex = matches!(
            name,
            GroupName::P3 | GroupName::P3m1 | GroupName::P31m | GroupName::P6 | GroupName::P6m
        );
        let b = if hex { Vec2::new(0.5, 3f64.sqrt() / 2.0) } else { Vec2::new(0.0, 1.0) };
        Group { name, lattice: [Vec2::new(1.0, 0.0), b] }
    }

    /// Distance between two pattern points modulo the group: min over elements g of |a − g(b)|.
    pub fn distance(&self, a: Point, b: Point) -> f64 {
        self.nearest_element(a, b).1
    }

    /// The element g minimising |a − g(b)|, and that distance.
    pub fn nearest_element(&self, a: Point, b: Point) -> (Isometry, f64) {
        // Skeleton: translations only.
        let [e1, e2] = self.lattice;
        let det = e1.x * e2.y - e2.x * e1.y;
        let d = a - b;
        let i = ((d.x * e2.y - e2.x * d.y) / det).round();
        let j = ((e1.x * d.y - d.x * e1.y) / det).round();
        let mut best = (Vec2::ZERO, f64::INFINITY);
        for di in -1..=1 {
            for dj in -1..=1 {
                let t = e1 * (i + di as f64) + e2 * (j + dj as f64);
                let dist = (d - t).hypot();
                if dist < best.1 {
                    best = (t, dist);
                }
            }
        }
        let g = Isometry {
            col_x: Vec2::new(1.0, 0.0),
            col_y: Vec2::new(0.0, 1.0),
            translation: best.0,
        };
        (g, best.1)
    }
}
