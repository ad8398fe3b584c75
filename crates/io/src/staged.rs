//! A run folder built beside its destination and swapped in when complete.
//!
//! For the output folder `P/NAME`: [`StagedFolder::begin`] takes the lock `P/.NAME.unseam-lock`,
//! puts back or removes what an interrupted run left (see below), and creates the empty staging
//! folder `P/.NAME.unseam-new-<pid>`, into which the run writes everything.
//! [`StagedFolder::commit`] writes the manifest last, then replaces `P/NAME`:
//! - no `P/NAME` yet: one rename;
//! - on Linux: `renameat2(RENAME_EXCHANGE)` swaps the two folders in one step, and the staging
//!   name, now holding the old run, is deleted;
//! - otherwise (or where the file system lacks the exchange): `P/NAME` → `P/.NAME.unseam-old-<pid>`,
//!   staging → `P/NAME`, the old one deleted. Killed between the two renames, `P/NAME` is gone and
//!   the complete old run waits under the `-old-` name: the next `begin` (or a reader that calls
//!   [`leftovers`]) finds it, and `begin` renames it back.
//!
//! A run that fails or is dropped removes its staging folder; one that is killed leaves it, and
//! the next `begin` under the lock deletes every `.NAME.unseam-new-*` and `-old-*` left over (no
//! live run can own them: it would hold the lock). So no file of an earlier run survives a new
//! run, and a reader of `P/NAME` sees the old complete run or the new one, never a mix.
//!
//! Only an empty folder or a run folder (a `manifest.json`, or an older run's `job.toml` and
//! `parameterization.json`) is ever replaced: `-o ~/Documents` is refused, not emptied.

use crate::lock::{FolderLock, StaleLock};
use crate::{IoError, MANIFEST_NAME, Manifest};
use std::ffi::{OsStr, OsString};
use std::path::{Path, PathBuf};

/// Longest name of an output folder, bytes: its siblings add 30 bytes to it and a file name may
/// have 255.
const MAX_NAME_BYTES: usize = 225;

/// `.NAME<suffix>`.
pub(crate) fn sibling(name: &OsStr, suffix: &str) -> OsString {
    let mut s = OsString::from(".");
    s.push(name);
    s.push(suffix);
    s
}

/// The staging and the set-aside names of output folder `name` for process `pid`:
/// (`.NAME.unseam-new-PID`, `.NAME.unseam-old-PID`).
pub fn sibling_names(name: &OsStr, pid: u32) -> (OsString, OsString) {
    (sibling(name, &format!(".unseam-new-{pid}")), sibling(name, &format!(".unseam-old-{pid}")))
}

/// The output folder `out` as (absolute parent without links, folder name); creates the parent.
pub(crate) fn resolve(out: &Path) -> Result<(PathBuf, OsString), IoError> {
    let cwd = std::env::current_dir().map_err(|e| IoError::fs("find", Path::new("."), e))?;
    let abs = cwd.join(out);
    let abs = match std::fs::canonicalize(&abs) {
        Ok(c) => c,
        Err(_) => {
            let (Some(parent), Some(name)) = (abs.parent(), abs.file_name()) else {
                return Err(bad(out, "does not name a folder"));
            };
            std::fs::create_dir_all(parent).map_err(|e| IoError::fs("create folder", parent, e))?;
            let parent =
                std::fs::canonicalize(parent).map_err(|e| IoError::fs("find", parent, e))?;
            parent.join(name)
        }
    };
    match (abs.parent(), abs.file_name()) {
        (Some(p), Some(n)) => Ok((p.to_path_buf(), n.to_os_string())),
        _ => Err(bad(out, "is the root of the file system; give a folder inside it")),
    }
}

fn bad(path: &Path, reason: &str) -> IoError {
    IoError::BadPath { path: path.to_path_buf(), reason: reason.to_string() }
}

/// What interrupted runs left beside output folder `out`: (path, true for a set-aside old run,
/// false for a staging folder). Empty when `out` cannot be resolved.
pub fn leftovers(out: &Path) -> Vec<(PathBuf, bool)> {
    let Ok((parent, name)) = resolve_existing_parent(out) else { return Vec::new() };
    let (new, old) = (sibling(&name, ".unseam-new-"), sibling(&name, ".unseam-old-"));
    let Ok(entries) = std::fs::read_dir(&parent) else { return Vec::new() };
    let mut found: Vec<(PathBuf, bool)> = entries
        .filter_map(Result::ok)
        .filter_map(|e| {
            let n = e.file_name();
            let n = n.as_encoded_bytes();
            let is = |prefix: &OsStr| n.starts_with(prefix.as_encoded_bytes());
            if is(&old) {
                Some((e.path(), true))
            } else if is(&new) {
                Some((e.path(), false))
            } else {
                None
            }
        })
        .collect();
    found.sort();
    found
}

/// Like [`resolve`] but never creates anything (for readers).
fn resolve_existing_parent(out: &Path) -> Result<(PathBuf, OsString), IoError> {
    let cwd = std::env::current_dir().map_err(|e| IoError::fs("find", Path::new("."), e))?;
    let abs = cwd.join(out);
    let (Some(parent), Some(name)) = (abs.parent(), abs.file_name()) else {
        return Err(bad(out, "does not name a folder"));
    };
    let parent = std::fs::canonicalize(parent).map_err(|e| IoError::fs("find", parent, e))?;
    Ok((parent, name.to_os_string()))
}

/// True when replacing `dir` loses nothing that is not a run's: it is empty, or holds a
/// manifest, or an older run's `job.toml` and `parameterization.json`.
fn replaceable(dir: &Path) -> Result<bool, IoError> {
    let mut entries = std::fs::read_dir(dir).map_err(|e| IoError::fs("read folder", dir, e))?;
    if entries.next().is_none() {
        return Ok(true);
    }
    let has = |n: &str| dir.join(n).is_file();
    Ok(has(MANIFEST_NAME) || (has("job.toml") && has("parameterization.json")))
}

/// A run folder being written beside its destination; see the module doc.
#[derive(Debug)]
pub struct StagedFolder {
    target: PathBuf,
    staging: PathBuf,
    old: PathBuf,
    committed: bool,
    // Dropped last: the staging folder is gone before another run may start.
    _lock: FolderLock,
}

impl StagedFolder {
    /// Lock the output folder `out`, clean up after interrupted runs, and create the staging
    /// folder. Returns what was done that the user should hear of (a stale lock broken, an old
    /// run put back). Err: `out` is a file, not a run folder, its name is too long, its parent is
    /// not writable, or another live process holds the lock.
    pub fn begin(out: &Path) -> Result<(StagedFolder, Vec<String>), IoError> {
        let (parent, name) = resolve(out)?;
        if name.len() > MAX_NAME_BYTES {
            return Err(bad(
                out,
                &format!(
                    "the folder's name is {} bytes; an output folder's name may have at most \
                     {MAX_NAME_BYTES}",
                    name.len()
                ),
            ));
        }
        let target = parent.join(&name);
        if target.exists() && !target.is_dir() {
            return Err(bad(out, "is an existing file, not a folder"));
        }
        let (lock, stale) = FolderLock::acquire(out, &parent, &name)?;
        let mut notes: Vec<String> = stale.iter().map(StaleLock::to_string).collect();
        notes.extend(clean_up(&target)?);
        if target.is_dir() && !replaceable(&target)? {
            return Err(bad(
                out,
                "holds files that are not an unseam run (no manifest.json); a run replaces its \
                 output folder whole, so give a new or empty folder",
            ));
        }
        let (new, old) = sibling_names(&name, std::process::id());
        let staging = parent.join(new);
        let _ = std::fs::remove_dir_all(&staging);
        std::fs::create_dir(&staging).map_err(|e| IoError::fs("create folder", &staging, e))?;
        let staged =
            StagedFolder { target, staging, old: parent.join(old), committed: false, _lock: lock };
        Ok((staged, notes))
    }

    /// The folder to write into (the staging folder).
    pub fn dir(&self) -> &Path {
        &self.staging
    }

    /// The output folder it will replace.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Write `manifest` into the staging folder, check that it lists exactly what is there, and
    /// swap the staging folder into place (module doc).
    pub fn commit(mut self, manifest: &Manifest) -> Result<(), IoError> {
        let unlisted = manifest.verify_names(&self.staging)?;
        if let Some(f) = unlisted.first() {
            return Err(bad(
                &self.staging,
                &format!("the run's files and its manifest differ: {f}"),
            ));
        }
        manifest.write(&self.staging)?;
        sync_dir(&self.staging);
        if std::fs::symlink_metadata(&self.target).is_err() {
            rename(&self.staging, &self.target)?;
        } else if exchange(&self.staging, &self.target) {
            // The staging name now holds the old run.
            let _ = std::fs::remove_dir_all(&self.staging);
        } else {
            rename(&self.target, &self.old)?;
            if let Err(e) = rename(&self.staging, &self.target) {
                let _ = std::fs::rename(&self.old, &self.target);
                return Err(e);
            }
            let _ = std::fs::remove_dir_all(&self.old);
        }
        if let Some(p) = self.target.parent() {
            sync_dir(p);
        }
        self.committed = true;
        Ok(())
    }
}

impl Drop for StagedFolder {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.staging);
        }
    }
}

fn rename(from: &Path, to: &Path) -> Result<(), IoError> {
    std::fs::rename(from, to).map_err(|e| IoError::fs("rename", from, e))
}

/// Make a folder's entries durable (best effort: not every platform can open a folder).
fn sync_dir(dir: &Path) {
    if let Ok(f) = std::fs::File::open(dir) {
        let _ = f.sync_all();
    }
}

/// Swap two folders in one step; false where the platform or file system cannot.
#[cfg(target_os = "linux")]
fn exchange(a: &Path, b: &Path) -> bool {
    use rustix::fs::{CWD, RenameFlags, renameat_with};
    renameat_with(CWD, a, CWD, b, RenameFlags::EXCHANGE).is_ok()
}

#[cfg(not(target_os = "linux"))]
fn exchange(_: &Path, _: &Path) -> bool {
    false
}

/// Under the lock: put back an old run set aside by an interrupted swap when the output folder is
/// missing, then delete every other leftover. Returns notes for the user.
fn clean_up(target: &Path) -> Result<Vec<String>, IoError> {
    let mut notes = Vec::new();
    let mut left = leftovers(target);
    if std::fs::symlink_metadata(target).is_err() {
        if let Some(i) = left.iter().rposition(|(_, old)| *old) {
            let (old, _) = left.remove(i);
            rename(&old, target)?;
            notes.push(format!(
                "put back the previous run from {}: the run replacing it was interrupted",
                old.display()
            ));
        }
    }
    for (p, _) in left {
        std::fs::remove_dir_all(&p).map_err(|e| IoError::fs("remove", &p, e))?;
    }
    Ok(notes)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)] // tests may unwrap
mod tests {
    use super::*;

    fn parent(name: &str) -> PathBuf {
        let d =
            std::env::temp_dir().join(format!("unseam-io-staged-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    fn run_into(out: &Path, files: &[(&str, &str)]) {
        let (staged, _) = StagedFolder::begin(out).unwrap();
        let mut m = Manifest::new();
        for (rel, text) in files {
            crate::write_atomic(&staged.dir().join(rel), text.as_bytes()).unwrap();
            m.insert(Path::new(rel), text.as_bytes()).unwrap();
        }
        staged.commit(&m).unwrap();
    }

    #[test]
    fn a_second_run_replaces_the_first_whole_and_leaves_nothing_beside_it() {
        let p = parent("replace");
        let out = p.join("out");
        run_into(&out, &[("pieces/front.png", "1"), ("a.json", "1")]);
        run_into(&out, &[("pieces/back.png", "2"), ("a.json", "2")]);
        let m = Manifest::read(&out).unwrap().unwrap();
        assert!(m.verify(&out).unwrap().is_empty());
        assert_eq!(m.files().keys().collect::<Vec<_>>(), ["a.json", "pieces/back.png"]);
        assert!(!out.join("pieces/front.png").exists());
        let names: Vec<_> =
            std::fs::read_dir(&p).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(names, ["out"], "no lock, staging or old folder left");
    }

    #[test]
    fn a_dropped_run_leaves_the_old_one_and_a_killed_swap_is_put_back() {
        let p = parent("drop");
        let out = p.join("out");
        run_into(&out, &[("a.json", "1")]);
        let (staged, _) = StagedFolder::begin(&out).unwrap();
        crate::write_atomic(&staged.dir().join("a.json"), b"2").unwrap();
        drop(staged);
        assert_eq!(std::fs::read(out.join("a.json")).unwrap(), b"1");
        // A swap killed between its renames: the folder missing, the old run set aside.
        let (_, old) = sibling_names(OsStr::new("out"), 4_000_000);
        std::fs::rename(&out, p.join(&old)).unwrap();
        assert_eq!(leftovers(&out), vec![(p.join(&old), true)]);
        let (staged, notes) = StagedFolder::begin(&out).unwrap();
        assert!(notes[0].starts_with("put back the previous run"), "{notes:?}");
        assert_eq!(std::fs::read(out.join("a.json")).unwrap(), b"1");
        drop(staged);
        assert!(leftovers(&out).is_empty());
    }

    #[test]
    fn a_folder_that_is_not_a_run_is_refused() {
        let p = parent("foreign");
        std::fs::create_dir_all(p.join("docs")).unwrap();
        std::fs::write(p.join("docs/letter.txt"), b"keep me").unwrap();
        let e = StagedFolder::begin(&p.join("docs")).unwrap_err();
        assert!(e.to_string().contains("not an unseam run"), "{e}");
        assert_eq!(std::fs::read(p.join("docs/letter.txt")).unwrap(), b"keep me");
        let long = p.join("x".repeat(226));
        let e = StagedFolder::begin(&long).unwrap_err();
        assert!(e.to_string().contains("at most 225"), "{e}");
    }
}
