//! `parameterization.json`: the public, versioned JSON form of a [`Parameterization`]. Reading
//! goes through the checking constructors, so a file that breaks the contract is refused with
//! the broken invariant named.

use crate::{MethodName, ParamError, Parameterization, PieceParam};
use serde::{Deserialize, Serialize};
use std::path::Path;
use unseam_geom::{Point, Vec2};

/// Why a parameterization file could not be read.
#[derive(Debug, thiserror::Error)]
pub enum ParamIoError {
    /// The file could not be read.
    #[error("{path}: cannot read: {source}")]
    Read {
        /// File.
        path: String,
        /// Cause.
        source: std::io::Error,
    },
    /// Not valid JSON or not of the expected shape (an unknown method included).
    #[error("{path}:{line}:{column}: {message}")]
    Json {
        /// File.
        path: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// What is wrong.
        message: String,
    },
    /// Another format or version.
    #[error(
        "{path}: not an unseam parameterization (format '{format}', version {version}); \
         expected 'unseam-parameterization' version 1"
    )]
    Format {
        /// File.
        path: String,
        /// The `format` field found.
        format: String,
        /// The `version` field found.
        version: u32,
    },
    /// The group name is not one of the 17.
    #[error("{path}: {message}")]
    Group {
        /// File.
        path: String,
        /// What is wrong.
        message: String,
    },
    /// Valid JSON whose content breaks an invariant of the parameterization.
    #[error("{path}: {problem}")]
    Invalid {
        /// File.
        path: String,
        /// The broken invariant (in the message, so not repeated as a source).
        problem: ParamError,
    },
}

#[derive(Serialize, Deserialize)]
struct FileForm {
    format: String,
    version: u32,
    method: MethodName,
    group: String,
    lattice: [[f64; 2]; 2],
    tile_mm: f64,
    pieces: Vec<PieceForm>,
}

#[derive(Serialize, Deserialize)]
struct PieceForm {
    name: String,
    vertices: Vec<[f64; 2]>,
    triangles: Vec<[u32; 3]>,
    uv: Vec<[[f64; 2]; 3]>,
}

const FORMAT: &str = "unseam-parameterization";

fn pt(p: [f64; 2]) -> Point {
    Point::new(p[0], p[1])
}

/// Serialise to the JSON text of `parameterization.json` (deterministic).
pub fn write_parameterization_json(p: &Parameterization) -> String {
    let lattice = p.lattice();
    let form = FileForm {
        format: FORMAT.to_string(),
        version: 1,
        method: p.method(),
        group: p.group_name().to_string(),
        lattice: [[lattice[0].x, lattice[0].y], [lattice[1].x, lattice[1].y]],
        tile_mm: p.tile_mm(),
        pieces: p
            .pieces()
            .iter()
            .map(|pc| PieceForm {
                name: pc.name().to_string(),
                vertices: pc.vertices().iter().map(|v| [v.x, v.y]).collect(),
                triangles: pc.triangles().to_vec(),
                uv: pc.uv().iter().map(|c| c.map(|q| [q.x, q.y])).collect(),
            })
            .collect(),
    };
    // Serialising plain numbers and strings cannot fail.
    serde_json::to_string(&form).unwrap_or_default()
}

/// Read and check a `parameterization.json` file.
pub fn read_parameterization(path: &Path) -> Result<Parameterization, ParamIoError> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|source| ParamIoError::Read { path: name.clone(), source })?;
    let form: FileForm = serde_json::from_str(&text).map_err(|e| ParamIoError::Json {
        path: name.clone(),
        line: e.line(),
        column: e.column(),
        message: e.to_string(),
    })?;
    if form.format != FORMAT || form.version != 1 {
        return Err(ParamIoError::Format {
            path: name,
            format: form.format,
            version: form.version,
        });
    }
    let group = form
        .group
        .parse()
        .map_err(|message| ParamIoError::Group { path: name.clone(), message })?;
    from_form(form.method, group, form.lattice, form.tile_mm, form.pieces)
        .map_err(|problem| ParamIoError::Invalid { path: name, problem })
}

/// Build the parameterization of a file's fields through the checking constructors.
fn from_form(
    method: MethodName,
    group: unseam_wallpaper::GroupName,
    lattice: [[f64; 2]; 2],
    tile_mm: f64,
    pieces: Vec<PieceForm>,
) -> Result<Parameterization, ParamError> {
    let pieces = pieces
        .into_iter()
        .map(|pc| {
            PieceParam::new(
                pc.name,
                pc.vertices.into_iter().map(pt).collect(),
                pc.triangles,
                pc.uv.into_iter().map(|c| c.map(pt)).collect(),
            )
        })
        .collect::<Result<Vec<_>, _>>()?;
    Parameterization::new(method, group, lattice.map(|v| Vec2::new(v[0], v[1])), tile_mm, pieces)
}
