//! The one atomic file write of the workspace: the bytes go to a temporary file in the target's
//! folder (`.<name>.tmp-<pid>-<n>`, unique per process and call), are synced to disk, and the
//! file is renamed over the target. A reader never sees a half-written file; an interrupted
//! write leaves the old file (and at worst the temporary one, which a failed write removes).

use crate::IoError;
use std::io::Write;
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};

/// Distinguishes temporary files of concurrent writes within one process.
static COUNTER: AtomicU64 = AtomicU64::new(0);

/// Write `bytes` to `path` atomically, creating missing parent folders.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), IoError> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let name = path.file_name().ok_or_else(|| IoError::BadPath {
        path: path.to_path_buf(),
        reason: "is not a file path".into(),
    })?;
    std::fs::create_dir_all(dir).map_err(|e| IoError::fs("create folder", dir, e))?;
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let tmp = dir.join(format!(".{}.tmp-{}-{n}", name.to_string_lossy(), std::process::id()));
    let result = (|| -> std::io::Result<()> {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(IoError::fs("write", path, e));
    }
    Ok(())
}

#[cfg(test)]
#[allow(clippy::unwrap_used)] // tests may unwrap
mod tests {
    use super::*;

    #[test]
    fn replaces_the_file_and_leaves_no_temporary() {
        let dir = std::env::temp_dir().join(format!("unseam-io-atomic-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let path = dir.join("sub/a.txt");
        write_atomic(&path, b"one").unwrap();
        write_atomic(&path, b"two").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"two");
        let names: Vec<_> = std::fs::read_dir(dir.join("sub")).unwrap().collect();
        assert_eq!(names.len(), 1, "only the file itself");
        // A folder in the way: the write fails, names the path, and leaves nothing behind.
        std::fs::create_dir_all(dir.join("sub/b")).unwrap();
        let e = write_atomic(&dir.join("sub/b"), b"x").unwrap_err();
        assert!(e.to_string().contains("sub/b"), "{e}");
        assert_eq!(std::fs::read_dir(dir.join("sub")).unwrap().count(), 2);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
