//! `parameterization.json`: the public, versioned JSON form of a [`Parameterization`].

use crate::{Parameterization, PieceParam};
use kurbo::{Point, Vec2};
use serde::{Deserialize, Serialize};
use std::path::Path;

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
    /// Not valid JSON or not of the expected shape.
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
    /// Valid JSON whose content breaks the contract.
    #[error("{path}: {message}")]
    Content {
        /// File.
        path: String,
        /// What is wrong.
        message: String,
    },
}

#[derive(Serialize, Deserialize)]
struct FileForm {
    format: String,
    version: u32,
    method: String,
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
    let form = FileForm {
        format: FORMAT.to_string(),
        version: 1,
        method: p.method.clone(),
        group: p.group.to_string(),
        lattice: [[p.lattice[0].x, p.lattice[0].y], [p.lattice[1].x, p.lattice[1].y]],
        tile_mm: p.tile_mm,
        pieces: p
            .pieces
            .iter()
            .map(|pc| PieceForm {
                name: pc.name.clone(),
                vertices: pc.vertices.iter().map(|v| [v.x, v.y]).collect(),
                triangles: pc.triangles.clone(),
                uv: pc.uv.iter().map(|c| c.map(|q| [q.x, q.y])).collect(),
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
    let content = |message: String| ParamIoError::Content { path: name.clone(), message };
    if form.format != FORMAT || form.version != 1 {
        return Err(content(format!(
            "not an unseam parameterization (format '{}', version {}); expected '{FORMAT}' version 1",
            form.format, form.version
        )));
    }
    let group = form.group.parse().map_err(content)?;
    let p = Parameterization {
        method: form.method,
        group,
        lattice: form.lattice.map(|v| Vec2::new(v[0], v[1])),
        tile_mm: form.tile_mm,
        pieces: form
            .pieces
            .into_iter()
            .map(|pc| PieceParam {
                name: pc.name,
                vertices: pc.vertices.into_iter().map(pt).collect(),
                triangles: pc.triangles,
                uv: pc.uv.into_iter().map(|c| c.map(pt)).collect(),
            })
            .collect(),
    };
    p.check().map_err(content)?;
    Ok(p)
}
