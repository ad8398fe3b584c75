//! Load a garment file of any supported format, detected by content, into a validated
//! [`Garment`]: a top-level `"unseam"` key means the native format; a `"pattern"` object with
//! `"panels"` means a GarmentCode specification. Every reader ends in [`finish`]: orient each loop
//! counter-clockwise, then validate.

use crate::error::{GarmentError, Warning};
use crate::{Garment, import_garmentcode, orient, read_native, validate_as};
use std::path::Path;

/// A loaded, oriented and validated garment with the warnings found on the way.
#[derive(Debug, Clone, PartialEq)]
pub struct Loaded {
    /// The garment (mm, counter-clockwise loops, checked seams).
    pub garment: Garment,
    /// Suspicious-but-normal findings (seam length mismatch, tiny segments).
    pub warnings: Vec<Warning>,
}

/// The formats [`load_garment`] recognises.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// `*.unseam.json`.
    Native,
    /// A GarmentCode (pygarment) specification JSON.
    GarmentCode,
}

/// Which format a text is in, by content. JSON syntax errors are reported with line:column.
pub fn detect_format(text: &str, source_name: &str) -> Result<Format, GarmentError> {
    let value: serde_json::Value =
        serde_json::from_str(text).map_err(|e| GarmentError::json(source_name, &e))?;
    let unknown = || GarmentError::UnknownFormat { file: source_name.into() };
    let obj = value.as_object().ok_or_else(unknown)?;
    if obj.contains_key("unseam") {
        Ok(Format::Native)
    } else if obj.get("pattern").and_then(|p| p.get("panels")).is_some() {
        Ok(Format::GarmentCode)
    } else {
        Err(unknown())
    }
}

/// Read a garment file (native or GarmentCode, detected by content), orient and validate it.
/// Messages start with the path as given.
pub fn load_garment(path: &Path) -> Result<Loaded, GarmentError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|error| GarmentError::Io { file: file.clone(), error })?;
    load_text(&text, &file)
}

/// [`load_garment`] on text already in memory; `source_name` names it in messages.
pub fn load_text(text: &str, source_name: &str) -> Result<Loaded, GarmentError> {
    match detect_format(text, source_name)? {
        Format::Native => read_native(text, source_name),
        Format::GarmentCode => import_garmentcode(text, source_name),
    }
}

/// Orient every loop counter-clockwise and validate: the last step of every reader.
pub(crate) fn finish(mut garment: Garment, source_name: &str) -> Result<Loaded, GarmentError> {
    orient(&mut garment);
    let warnings = validate_as(&garment, source_name)?;
    Ok(Loaded { garment, warnings })
}
