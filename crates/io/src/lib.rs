//! The run folder on disk: one atomic file write, the manifest that lists every file of a run
//! with its size and SHA-256, the lock that keeps two runs out of one folder, and the staged
//! folder that replaces an earlier run in one step. `docs/output.md` states the contract.
//!
//! **Why a crate of its own.** Every writer of files needs the atomic write: the command line
//! (run folders, `mesh`, `motif`, `import`), the drape crate (its Blender script and log) and the
//! methods' figure example. The lowest crate they all share is `unseam-param`, the data waist —
//! but file-system policy (temporary names, renames, locks, hashes) is not part of a
//! parameterization, and `unseam-geom` is pure geometry. This crate depends on no other crate of
//! the workspace, so any crate (and any example or test) can use it without pulling geometry in,
//! and the run folder's rules live in one place: whoever writes into a run folder, and `unseam
//! check` which verifies one, use the same [`Manifest`], [`FolderLock`] and [`StagedFolder`].
//!
//! [`json_path_at`] turns a JSON parser's line and column into the field it lies in, so a
//! malformed run file is reported by field.
//!
//! Invariants:
//! - [`write_atomic`]: a reader sees the old file or the new one, never a part; a failed write
//!   leaves no temporary file.
//! - [`StagedFolder::commit`]: the output folder holds the earlier complete run or the new
//!   complete run at every instant (on Linux by one `renameat2(RENAME_EXCHANGE)`; elsewhere, or
//!   on a file system without it, by two renames whose gap leaves the old run under a
//!   recognisable sibling name that the next run restores).
//! - [`Manifest`]: written last; lists every file of the folder but itself, so a missing, extra
//!   or changed file is named by [`Manifest::verify`].
//! - [`FolderLock`]: at most one live holder per output folder; a lock whose process is gone is
//!   broken (and said so) by the next taker.

mod atomic;
mod error;
mod json_path;
mod lock;
mod manifest;
mod staged;

pub use atomic::write_atomic;
pub use error::IoError;
pub use json_path::json_path_at;
pub use lock::{FolderLock, StaleLock};
pub use manifest::{FileEntry, Finding, MANIFEST_NAME, Manifest};
pub use staged::{StagedFolder, leftovers, sibling_names};
