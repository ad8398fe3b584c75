//! [`MethodName`]: which method produced a parameterization — `naive`, `sixfold`, `shape` or
//! `crossfield`, written and read as those lower-case strings (the `method` field of
//! `parameterization.json`).

use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// The methods that produce a [`Parameterization`](crate::Parameterization).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MethodName {
    /// Pieces cut from ordinary printed yardage (the baseline, no continuity).
    Naive,
    /// One equilateral tile per triangle of a seam-matched mesh (p6, p6m).
    Sixfold,
    /// Pieces placed in pattern space, one garment-wide harmonic map (p4, p4m, p4g).
    Shape,
    /// Cross-field quad layout with integer tiles per patch (p4, p4m, p4g).
    Crossfield,
    /// Along a garment-wide direction field aligned to the grain (p4, p4m, p4g).
    Field,
}

impl MethodName {
    /// Every method, in the order the documentation lists them.
    pub const ALL: [MethodName; 5] = [
        MethodName::Naive,
        MethodName::Sixfold,
        MethodName::Shape,
        MethodName::Crossfield,
        MethodName::Field,
    ];

    /// The lower-case name, as written in `parameterization.json` and accepted by `--method`.
    pub fn as_str(self) -> &'static str {
        match self {
            MethodName::Naive => "naive",
            MethodName::Sixfold => "sixfold",
            MethodName::Shape => "shape",
            MethodName::Crossfield => "crossfield",
            MethodName::Field => "field",
        }
    }
}

impl fmt::Display for MethodName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A name that is not one of [`MethodName::ALL`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown method '{0}'; expected one of: naive, sixfold, shape, crossfield")]
pub struct UnknownMethod(pub String);

impl FromStr for MethodName {
    type Err = UnknownMethod;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        MethodName::ALL
            .into_iter()
            .find(|m| m.as_str() == s)
            .ok_or_else(|| UnknownMethod(s.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_through_text_and_serde() {
        for m in MethodName::ALL {
            assert_eq!(m.as_str().parse::<MethodName>(), Ok(m));
            assert_eq!(serde_json::to_string(&m).ok(), Some(format!("\"{m}\"")));
        }
        assert_eq!("auto".parse::<MethodName>(), Err(UnknownMethod("auto".into())));
    }
}
