//! The one error type of the crate: every variant names the path involved.

use std::path::PathBuf;

/// Why a run-folder operation failed.
#[derive(Debug, thiserror::Error)]
pub enum IoError {
    /// A file-system call failed.
    #[error("cannot {action} {path}: {source}")]
    Fs {
        /// What was being done ("write", "create folder", "rename", …).
        action: &'static str,
        /// The path it was done to.
        path: PathBuf,
        /// The operating system's reason.
        source: std::io::Error,
    },
    /// Another live process holds the folder's lock.
    #[error(
        "output folder {folder} is being written by another unseam process (pid {pid}, lock file \
         {lock}); wait for it to finish, or delete the lock file if that process is not unseam"
    )]
    Locked {
        /// The output folder.
        folder: PathBuf,
        /// The lock file.
        lock: PathBuf,
        /// The holder's process id.
        pid: u32,
    },
    /// A path that cannot be an output folder or file (a root, a name too long, …).
    #[error("{path}: {reason}")]
    BadPath {
        /// The path.
        path: PathBuf,
        /// Why.
        reason: String,
    },
    /// `manifest.json` exists but is not a valid manifest; `field` says where.
    #[error("{path}: field `{field}`: {reason}")]
    Malformed {
        /// The manifest file.
        path: PathBuf,
        /// The field (JSON path) that is wrong.
        field: String,
        /// What is wrong with it.
        reason: String,
    },
}

impl IoError {
    /// A failed file-system call on `path`.
    pub(crate) fn fs(action: &'static str, path: &std::path::Path, source: std::io::Error) -> Self {
        IoError::Fs { action, path: path.to_path_buf(), source }
    }
}
