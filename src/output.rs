//! Writing output files so that a failed or interrupted run never leaves a half-written one.
//!
//! Every file is written to a temporary sibling (`.NAME.tmp-PID`) and renamed
//! over the target only when complete; rename is atomic on one file system.

use crate::error::{Error, Result};
use std::io::Write;
use std::path::Path;

/// Checks that `path` can be an output file (its folder exists, it is not a
/// folder), so a command can refuse a bad path before any work; returns the
/// file name and the folder.
pub fn check_writable(path: &Path) -> Result<(std::ffi::OsString, std::path::PathBuf)> {
    let name = path
        .file_name()
        .ok_or_else(|| Error::invalid("output path", path.display(), "names no file"))?;
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => std::path::PathBuf::from("."),
    };
    if !dir.is_dir() {
        return Err(Error::Io {
            path: path.display().to_string(),
            message: format!("folder {} does not exist", dir.display()),
        });
    }
    if path.is_dir() {
        return Err(Error::Io {
            path: path.display().to_string(),
            message: "is a folder, not a file".into(),
        });
    }
    Ok((name.to_os_string(), dir))
}

/// Writes `bytes` to `path` atomically.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let io_err = |e: std::io::Error| Error::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    };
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
    result.map_err(io_err)
}

/// Serializes `rows` as CSV (header from the first row's field names).
pub fn csv_bytes<T: serde::Serialize>(rows: &[T]) -> Result<Vec<u8>> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        w.serialize(r).map_err(|e| Error::Io {
            path: "<csv>".into(),
            message: e.to_string(),
        })?;
    }
    w.into_inner().map_err(|e| Error::Io {
        path: "<csv>".into(),
        message: e.to_string(),
    })
}
