//! The output folder's lock: `.<name>.unseam-lock` beside the folder, created with `create_new`
//! (exclusive: of two processes exactly one succeeds) and holding the holder's pid and, on
//! Linux, its start time (field 22 of `/proc/<pid>/stat`), so a pid reused by another program
//! is not taken for the holder. Dropping the [`FolderLock`] removes the file.
//!
//! A lock whose holder is gone (killed, crashed) is stale: the next taker removes it and says so
//! ([`StaleLock`]). A lock file without a pid yet is being written by its creator and is waited
//! for briefly (a process killed right after creating it leaves one that goes stale in 2 s). Liveness is known on Linux (`/proc`); elsewhere a lock is always taken as
//! live, and the error says which file to delete.

use crate::IoError;
use std::ffi::OsStr;
use std::fs::OpenOptions;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Held while a process writes into an output folder.
#[derive(Debug)]
pub struct FolderLock {
    path: PathBuf,
}

/// A stale lock that taking a [`FolderLock`] removed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct StaleLock {
    /// The lock file.
    pub path: PathBuf,
    /// The pid it named.
    pub pid: u32,
}

impl std::fmt::Display for StaleLock {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "removed the stale lock {} of process {}, which no longer runs (an interrupted run)",
            self.path.display(),
            self.pid
        )
    }
}

/// What a lock file says: the holder's pid and start time (0 where unknown).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Holder {
    pid: u32,
    start: u64,
}

impl Holder {
    fn me() -> Holder {
        let pid = std::process::id();
        Holder { pid, start: start_time(pid).unwrap_or(0) }
    }

    fn text(&self) -> String {
        format!("pid {}\nstart {}\n", self.pid, self.start)
    }

    fn parse(text: &str) -> Option<Holder> {
        let mut pid = None;
        let mut start = 0;
        for line in text.lines() {
            match line.split_once(' ') {
                Some(("pid", v)) => pid = v.trim().parse().ok(),
                Some(("start", v)) => start = v.trim().parse().unwrap_or(0),
                _ => {}
            }
        }
        Some(Holder { pid: pid?, start })
    }

    /// Whether the holder still runs. Unknown (not Linux) counts as alive.
    fn alive(&self) -> bool {
        if !cfg!(target_os = "linux") {
            return true;
        }
        match start_time(self.pid) {
            None => false,
            Some(now) => self.start == 0 || now == self.start,
        }
    }
}

/// Start time of process `pid` in clock ticks since boot (Linux), `None` if it does not run.
fn start_time(pid: u32) -> Option<u64> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    // The command name (field 2) is in parentheses and may hold spaces: count after the last ')'.
    let after = &stat[stat.rfind(')')? + 1..];
    after.split_whitespace().nth(19)?.parse().ok()
}

/// How long a lock file without a holder's pid counts as being written (its creator is between
/// `create_new` and writing the pid) rather than stale.
const BEING_WRITTEN: Duration = Duration::from_secs(2);

/// The lock file's text and holder. A file without a pid that is younger than
/// [`BEING_WRITTEN`] is read again until its creator has written the pid.
fn read_holder(path: &Path) -> (String, Option<Holder>) {
    let started = Instant::now();
    loop {
        let text = std::fs::read_to_string(path).unwrap_or_default();
        let holder = Holder::parse(&text);
        let young = std::fs::metadata(path)
            .and_then(|m| m.modified())
            .ok()
            .and_then(|t| t.elapsed().ok())
            .is_some_and(|age| age < BEING_WRITTEN);
        if holder.is_some() || !young || started.elapsed() > BEING_WRITTEN {
            return (text, holder);
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// The lock file of output folder `name` in `parent`.
pub(crate) fn lock_path(parent: &Path, name: &OsStr) -> PathBuf {
    parent.join(crate::staged::sibling(name, ".unseam-lock"))
}

impl FolderLock {
    /// Take the lock of the output folder `folder` (`parent`/`name`). Err: a live holder
    /// ([`IoError::Locked`], naming its pid) or the parent is not writable.
    pub(crate) fn acquire(
        folder: &Path,
        parent: &Path,
        name: &OsStr,
    ) -> Result<(FolderLock, Option<StaleLock>), IoError> {
        let path = lock_path(parent, name);
        let mut stale = None;
        // Twice at most: once more after removing a stale lock.
        for _ in 0..2 {
            match OpenOptions::new().write(true).create_new(true).open(&path) {
                Ok(mut f) => {
                    f.write_all(Holder::me().text().as_bytes())
                        .and_then(|()| f.sync_all())
                        .map_err(|e| IoError::fs("write", &path, e))?;
                    return Ok((FolderLock { path }, stale));
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                    let (text, holder) = read_holder(&path);
                    match holder {
                        Some(h) if h.alive() => {
                            return Err(IoError::Locked {
                                folder: folder.to_path_buf(),
                                lock: path,
                                pid: h.pid,
                            });
                        }
                        _ => {
                            // Remove it only if it is still the stale one just read.
                            if std::fs::read_to_string(&path).unwrap_or_default() == text {
                                let _ = std::fs::remove_file(&path);
                            }
                            stale = Some(StaleLock {
                                path: path.clone(),
                                pid: holder.map_or(0, |h| h.pid),
                            });
                        }
                    }
                }
                Err(e) => return Err(IoError::fs("create the lock file", &path, e)),
            }
        }
        let pid =
            Holder::parse(&std::fs::read_to_string(&path).unwrap_or_default()).map_or(0, |h| h.pid);
        Err(IoError::Locked { folder: folder.to_path_buf(), lock: path, pid })
    }

    /// Take the lock of the existing folder `dir`, to change files in it in place (`unseam
    /// drape`, `unseam check --write-report`).
    pub fn of_folder(dir: &Path) -> Result<(FolderLock, Option<StaleLock>), IoError> {
        let (parent, name) = crate::staged::resolve(dir)?;
        FolderLock::acquire(dir, &parent, &name)
    }

    /// The lock file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for FolderLock {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.path);
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)] // tests may unwrap
mod tests {
    use super::*;

    fn dir(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("unseam-io-lock-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn a_second_taker_is_refused_with_the_holders_pid_until_the_first_drops() {
        let d = dir("twice");
        let (first, stale) = FolderLock::acquire(&d.join("out"), &d, OsStr::new("out")).unwrap();
        assert!(stale.is_none());
        let e = FolderLock::acquire(&d.join("out"), &d, OsStr::new("out")).unwrap_err();
        let IoError::Locked { pid, .. } = e else { panic!("{e}") };
        assert_eq!(pid, std::process::id());
        drop(first);
        assert!(!lock_path(&d, OsStr::new("out")).exists());
        assert!(FolderLock::acquire(&d.join("out"), &d, OsStr::new("out")).is_ok());
    }

    #[cfg(target_os = "linux")]
    #[test]
    fn a_lock_of_a_dead_process_is_broken_and_reported() {
        let d = dir("stale");
        let mut child = std::process::Command::new("true").spawn().unwrap();
        let dead = child.id();
        child.wait().unwrap();
        std::fs::write(lock_path(&d, OsStr::new("out")), format!("pid {dead}\nstart 1\n")).unwrap();
        let (_lock, stale) = FolderLock::acquire(&d.join("out"), &d, OsStr::new("out")).unwrap();
        assert_eq!(stale.map(|s| s.pid), Some(dead));
        // A live pid with another start time is a reused pid: stale as well.
        let me = std::process::id();
        std::fs::write(lock_path(&d, OsStr::new("other")), format!("pid {me}\nstart 1\n")).unwrap();
        let (_l, stale) = FolderLock::acquire(&d.join("other"), &d, OsStr::new("other")).unwrap();
        assert_eq!(stale.map(|s| s.pid), Some(me));
    }
}
