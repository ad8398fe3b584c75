//! `manifest.json`: every file of a run folder (but the manifest itself) with its size in bytes
//! and its SHA-256, written last, atomically:
//!
//! ```json
//! {"format": "unseam-manifest", "version": 1,
//!  "files": {"pieces/front.png": {"bytes": 52113, "sha256": "9f86…"}, …}}
//! ```
//!
//! Paths are relative, `/`-separated, without `.` or `..` components. [`Manifest::verify`]
//! compares a folder with its manifest and names every missing, extra, changed or non-regular
//! file ([`Finding`]); only regular files are ever opened (a FIFO in the folder is named, not
//! read). [`Manifest::read`] names the field of a malformed manifest.

use crate::{IoError, write_atomic};
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use std::path::{Component, Path, PathBuf};

/// File name of the manifest in a run folder.
pub const MANIFEST_NAME: &str = "manifest.json";
const FORMAT: &str = "unseam-manifest";

/// One file's size and hash.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct FileEntry {
    /// Size, bytes.
    pub bytes: u64,
    /// SHA-256 of the content, 64 lowercase hex digits.
    pub sha256: String,
}

impl FileEntry {
    /// The entry of `content`.
    pub fn of(content: &[u8]) -> FileEntry {
        let sha256 = Sha256::digest(content).iter().map(|b| format!("{b:02x}")).collect();
        FileEntry { bytes: content.len() as u64, sha256 }
    }
}

/// The files of a run folder.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Manifest {
    files: BTreeMap<String, FileEntry>,
}

#[derive(Serialize)]
struct FileForm<'a> {
    format: &'a str,
    version: u32,
    files: &'a BTreeMap<String, FileEntry>,
}

/// A difference between a folder and its manifest.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Finding {
    /// Listed, but not in the folder.
    Missing(String),
    /// In the folder, but not listed.
    Extra(String),
    /// Listed, but its size or content differs.
    Changed {
        /// The file.
        path: String,
        /// What differs.
        what: String,
    },
    /// Listed or present, but not a regular file (a link, a FIFO, a device, a folder).
    NotAFile(String),
}

impl std::fmt::Display for Finding {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Finding::Missing(p) => write!(f, "{p}: listed in {MANIFEST_NAME} but missing"),
            Finding::Extra(p) => {
                write!(f, "{p}: not in {MANIFEST_NAME} (not written by the run, or left over)")
            }
            Finding::Changed { path, what } => write!(f, "{path}: changed since the run ({what})"),
            Finding::NotAFile(p) => write!(f, "{p}: not a regular file"),
        }
    }
}

/// `rel` as a manifest key: `/`-separated normal components only, or `None`.
fn key_of(rel: &Path) -> Option<String> {
    let mut parts = Vec::new();
    for c in rel.components() {
        match c {
            Component::Normal(s) => parts.push(s.to_str()?.to_string()),
            _ => return None,
        }
    }
    (!parts.is_empty()).then(|| parts.join("/"))
}

/// Every path under `dir` (relative, as keys), with whether it is a regular file; folders are
/// walked, not listed. The manifest itself is left out.
fn walk(dir: &Path) -> Result<Vec<(String, bool)>, IoError> {
    let mut out = Vec::new();
    let mut stack = vec![PathBuf::new()];
    while let Some(rel) = stack.pop() {
        let here = dir.join(&rel);
        let entries = std::fs::read_dir(&here).map_err(|e| IoError::fs("read folder", &here, e))?;
        for entry in entries {
            let entry = entry.map_err(|e| IoError::fs("read folder", &here, e))?;
            let name = rel.join(entry.file_name());
            let kind = entry.file_type().map_err(|e| IoError::fs("inspect", &entry.path(), e))?;
            if kind.is_dir() {
                stack.push(name);
                continue;
            }
            let key = key_of(&name).unwrap_or_else(|| name.to_string_lossy().into_owned());
            if key != MANIFEST_NAME {
                out.push((key, kind.is_file()));
            }
        }
    }
    out.sort();
    Ok(out)
}

fn malformed(path: &Path, field: impl Into<String>, reason: impl Into<String>) -> IoError {
    IoError::Malformed { path: path.to_path_buf(), field: field.into(), reason: reason.into() }
}

impl Manifest {
    /// An empty manifest.
    pub fn new() -> Manifest {
        Manifest::default()
    }

    /// Record `rel` (relative to the folder) with `content`. Err: `rel` is not a plain relative
    /// path.
    pub fn insert(&mut self, rel: &Path, content: &[u8]) -> Result<(), IoError> {
        let key = key_of(rel).ok_or_else(|| IoError::BadPath {
            path: rel.to_path_buf(),
            reason: "is not a relative path inside the run folder".into(),
        })?;
        self.files.insert(key, FileEntry::of(content));
        Ok(())
    }

    /// Record `rel` with the content it has on disk in `dir` (or drop it if it is gone).
    pub fn insert_from_disk(&mut self, dir: &Path, rel: &Path) -> Result<(), IoError> {
        let path = dir.join(rel);
        match std::fs::symlink_metadata(&path) {
            Ok(m) if m.is_file() => {
                let content = std::fs::read(&path).map_err(|e| IoError::fs("read", &path, e))?;
                self.insert(rel, &content)
            }
            _ => {
                if let Some(k) = key_of(rel) {
                    self.files.remove(&k);
                }
                Ok(())
            }
        }
    }

    /// The manifest of everything in `dir` now.
    pub fn of_folder(dir: &Path) -> Result<Manifest, IoError> {
        let mut m = Manifest::new();
        for (key, regular) in walk(dir)? {
            if !regular {
                return Err(IoError::BadPath {
                    path: dir.join(&key),
                    reason: "is not a regular file".into(),
                });
            }
            m.insert_from_disk(dir, Path::new(&key))?;
        }
        Ok(m)
    }

    /// The files, by relative path.
    pub fn files(&self) -> &BTreeMap<String, FileEntry> {
        &self.files
    }

    /// The JSON text (deterministic: sorted paths).
    pub fn to_json(&self) -> String {
        let form = FileForm { format: FORMAT, version: 1, files: &self.files };
        // Strings and integers only: serialising cannot fail.
        serde_json::to_string_pretty(&form).unwrap_or_default() + "\n"
    }

    /// Write `dir/manifest.json` atomically.
    pub fn write(&self, dir: &Path) -> Result<(), IoError> {
        write_atomic(&dir.join(MANIFEST_NAME), self.to_json().as_bytes())
    }

    /// Read `dir/manifest.json`: `Ok(None)` when there is none; [`IoError::Malformed`] naming the
    /// field when it is not a valid manifest.
    pub fn read(dir: &Path) -> Result<Option<Manifest>, IoError> {
        let path = dir.join(MANIFEST_NAME);
        let text = match std::fs::read_to_string(&path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(e) => return Err(IoError::fs("read", &path, e)),
        };
        let value: serde_json::Value = serde_json::from_str(&text).map_err(|e| {
            malformed(
                &path,
                "(the file)",
                format!("not JSON at line {}, column {}: {e}", e.line(), e.column()),
            )
        })?;
        Self::from_value(&path, &value).map(Some)
    }

    fn from_value(path: &Path, v: &serde_json::Value) -> Result<Manifest, IoError> {
        if v.get("format").and_then(|f| f.as_str()) != Some(FORMAT) {
            return Err(malformed(path, "format", format!("must be \"{FORMAT}\"")));
        }
        if v.get("version").and_then(|f| f.as_u64()) != Some(1) {
            return Err(malformed(path, "version", "must be 1"));
        }
        let files = v
            .get("files")
            .and_then(|f| f.as_object())
            .ok_or_else(|| malformed(path, "files", "must be an object of path → entry"))?;
        let mut m = Manifest::new();
        for (key, entry) in files {
            let field = format!("files.\"{key}\"");
            if key_of(Path::new(key)).as_deref() != Some(key.as_str()) {
                return Err(malformed(
                    path,
                    field,
                    "is not a plain relative path inside the folder",
                ));
            }
            let bytes = entry.get("bytes").and_then(|b| b.as_u64()).ok_or_else(|| {
                malformed(path, format!("{field}.bytes"), "must be a whole number")
            })?;
            let sha256 = entry.get("sha256").and_then(|s| s.as_str()).unwrap_or_default();
            if sha256.len() != 64 || !sha256.bytes().all(|b| b.is_ascii_hexdigit()) {
                return Err(malformed(path, format!("{field}.sha256"), "must be 64 hex digits"));
            }
            m.files.insert(key.clone(), FileEntry { bytes, sha256: sha256.to_ascii_lowercase() });
        }
        Ok(m)
    }

    /// Compare `dir` with this manifest: every difference, in path order (empty: they agree).
    pub fn verify(&self, dir: &Path) -> Result<Vec<Finding>, IoError> {
        self.compare(dir, true)
    }

    /// Like [`Manifest::verify`] but by names only (no file is read): what is missing, extra or
    /// not a regular file.
    pub fn verify_names(&self, dir: &Path) -> Result<Vec<Finding>, IoError> {
        self.compare(dir, false)
    }

    fn compare(&self, dir: &Path, content: bool) -> Result<Vec<Finding>, IoError> {
        let mut found = Vec::new();
        let present = walk(dir)?;
        let mut regular = std::collections::BTreeSet::new();
        for (key, is_file) in &present {
            if !is_file {
                found.push(Finding::NotAFile(key.clone()));
            } else if !self.files.contains_key(key) {
                found.push(Finding::Extra(key.clone()));
            } else {
                regular.insert(key.as_str());
            }
        }
        for (key, want) in &self.files {
            if !regular.contains(key.as_str()) {
                if !present.iter().any(|(k, _)| k == key) {
                    found.push(Finding::Missing(key.clone()));
                }
                continue;
            }
            if !content {
                continue;
            }
            let path = dir.join(key);
            let content = std::fs::read(&path).map_err(|e| IoError::fs("read", &path, e))?;
            let have = FileEntry::of(&content);
            if have.bytes != want.bytes {
                found.push(Finding::Changed {
                    path: key.clone(),
                    what: format!("{} bytes, the manifest says {}", have.bytes, want.bytes),
                });
            } else if have.sha256 != want.sha256 {
                found.push(Finding::Changed {
                    path: key.clone(),
                    what: "same size, different SHA-256".into(),
                });
            }
        }
        found.sort_by(|a, b| finding_path(a).cmp(finding_path(b)));
        Ok(found)
    }

    /// Re-record `rels` from disk in `dir`'s manifest and write it atomically; `Ok(false)` when
    /// the folder has no manifest (nothing is created: a manifest vouches for a whole run).
    pub fn update_in(dir: &Path, rels: &[PathBuf]) -> Result<bool, IoError> {
        let Some(mut m) = Manifest::read(dir)? else { return Ok(false) };
        for rel in rels {
            m.insert_from_disk(dir, rel)?;
        }
        m.write(dir)?;
        Ok(true)
    }
}

fn finding_path(f: &Finding) -> &str {
    match f {
        Finding::Missing(p) | Finding::Extra(p) | Finding::NotAFile(p) => p,
        Finding::Changed { path, .. } => path,
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)] // tests may unwrap
mod tests {
    use super::*;

    fn folder(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("unseam-io-man-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(d.join("pieces")).unwrap();
        std::fs::write(d.join("a.json"), b"{}").unwrap();
        std::fs::write(d.join("pieces/front.png"), b"png").unwrap();
        d
    }

    #[test]
    fn every_kind_of_difference_is_named() {
        let d = folder("diff");
        let m = Manifest::of_folder(&d).unwrap();
        m.write(&d).unwrap();
        let back = Manifest::read(&d).unwrap().unwrap();
        assert_eq!(back, m);
        assert!(back.verify(&d).unwrap().is_empty());
        std::fs::write(d.join("a.json"), b"{ }").unwrap();
        std::fs::write(d.join("pieces/back.png"), b"png").unwrap();
        std::fs::remove_file(d.join("pieces/front.png")).unwrap();
        let found = back.verify(&d).unwrap();
        assert_eq!(
            found,
            vec![
                Finding::Changed {
                    path: "a.json".into(),
                    what: "3 bytes, the manifest says 2".into()
                },
                Finding::Extra("pieces/back.png".into()),
                Finding::Missing("pieces/front.png".into()),
            ]
        );
        std::fs::write(d.join("pieces/back.png"), b"gnp").unwrap();
        let mut m2 = Manifest::of_folder(&d).unwrap();
        m2.insert(Path::new("pieces/back.png"), b"png").unwrap();
        let found = m2.verify(&d).unwrap();
        assert_eq!(
            found[0].to_string(),
            "pieces/back.png: changed since the run (same size, different SHA-256)"
        );
    }

    #[test]
    fn a_malformed_manifest_names_the_field() {
        let d = folder("bad");
        let cases = [
            ("{\"format\":\"x\"}", "format"),
            ("{\"format\":\"unseam-manifest\",\"version\":1}", "files"),
            (
                "{\"format\":\"unseam-manifest\",\"version\":1,\"files\":{\"../x\":{}}}",
                "files.\"../x\"",
            ),
            (
                "{\"format\":\"unseam-manifest\",\"version\":1,\"files\":{\"a\":{\"bytes\":1,\"sha256\":\"zz\"}}}",
                "files.\"a\".sha256",
            ),
            ("{\"format\":\"unseam-manifest\",\"ver", "(the file)"),
        ];
        for (text, field) in cases {
            std::fs::write(d.join(MANIFEST_NAME), text).unwrap();
            match Manifest::read(&d) {
                Err(IoError::Malformed { field: f, .. }) => assert_eq!(f, field, "{text}"),
                other => panic!("{text}: {other:?}"),
            }
        }
        std::fs::remove_file(d.join(MANIFEST_NAME)).unwrap();
        assert!(Manifest::read(&d).unwrap().is_none());
    }

    #[cfg(unix)]
    #[test]
    fn a_link_is_named_not_followed() {
        let d = folder("link");
        let m = Manifest::of_folder(&d).unwrap();
        std::os::unix::fs::symlink("/dev/zero", d.join("z")).unwrap();
        assert_eq!(m.verify(&d).unwrap(), vec![Finding::NotAFile("z".into())]);
    }
}
