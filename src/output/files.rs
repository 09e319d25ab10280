//! Writing output files so that a failed or interrupted run never leaves a half-written one.
//!
//! Every file is written to a temporary sibling (`.NAME.tmp-PID`) and renamed
//! over the target only when complete; rename is atomic on one file system.

use crate::error::{Error, Result};
use std::io::Write;
use std::path::{Path, PathBuf};

/// Checks that `path` can be an output file (its folder exists, it is not a
/// folder), so a command can refuse a bad path before any work; returns the
/// file name and the folder.
pub fn check_writable(path: &Path) -> Result<(std::ffi::OsString, PathBuf)> {
    let refuse = |reason: String| Error::OutputPath {
        path: path.to_path_buf(),
        reason,
    };
    let name = path
        .file_name()
        .ok_or_else(|| refuse("names no file".into()))?;
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    if !dir.is_dir() {
        return Err(refuse(format!("folder {} does not exist", dir.display())));
    }
    if path.is_dir() {
        return Err(refuse("is a folder, not a file".into()));
    }
    Ok((name.to_os_string(), dir))
}

/// Writes `bytes` to `path` atomically.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let (name, dir) = check_writable(path)?;
    let tmp = dir.join(format!(
        ".{}.tmp-{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map_err(|source| Error::Write {
        path: path.to_path_buf(),
        source,
    })
}

/// Writes `bytes` to `path` atomically, or to stdout when `path` is None.
pub fn emit(path: Option<&Path>, bytes: &[u8]) -> Result<()> {
    match path {
        Some(p) => write_atomic(p, bytes),
        None => {
            let mut out = std::io::stdout().lock();
            out.write_all(bytes)
                .and_then(|_| out.flush())
                .map_err(|source| Error::Write {
                    path: "<stdout>".into(),
                    source,
                })
        }
    }
}
