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

/// A CSV written row by row, so memory stays bounded however long the table,
/// and still atomically: rows go to a temporary file that becomes `path` (or
/// is copied to stdout) only in [`CsvSink::finish`]. Dropped unfinished (an
/// error, Ctrl-C), it removes the temporary file and leaves `path` as it was.
pub struct CsvSink {
    writer: Option<csv::Writer<std::io::BufWriter<std::fs::File>>>,
    tmp: PathBuf,
    /// the target file; `None` for stdout
    path: Option<PathBuf>,
    rows: u64,
}

impl CsvSink {
    /// A sink for `path`, or for stdout when `path` is None (its temporary
    /// file is then in the system's temporary folder).
    pub fn create(path: Option<&Path>) -> Result<CsvSink> {
        let tmp = match path {
            Some(p) => {
                let (name, dir) = check_writable(p)?;
                dir.join(format!(
                    ".{}.tmp-{}",
                    name.to_string_lossy(),
                    std::process::id()
                ))
            }
            None => {
                std::env::temp_dir().join(format!("gwimpact-stdout-{}.csv", std::process::id()))
            }
        };
        // an error names the file the user asked for (its temporary sibling
        // is ours), or the temporary file when the rows go to stdout
        let file = std::fs::File::create(&tmp).map_err(|source| Error::Write {
            path: path.map_or_else(|| tmp.clone(), Path::to_path_buf),
            source,
        })?;
        Ok(CsvSink {
            writer: Some(csv::Writer::from_writer(std::io::BufWriter::new(file))),
            tmp,
            path: path.map(Path::to_path_buf),
            rows: 0,
        })
    }

    /// Appends one row (the header is written before the first).
    pub fn write<T: serde::Serialize>(&mut self, row: &T) -> Result<()> {
        let w = self
            .writer
            .as_mut()
            .expect("a sink is written only before finish");
        w.serialize(row).map_err(|e| Error::Write {
            path: self.shown().to_path_buf(),
            source: std::io::Error::other(e),
        })?;
        self.rows += 1;
        Ok(())
    }

    /// Rows written so far.
    pub fn rows(&self) -> u64 {
        self.rows
    }

    /// Completes the file: renames it over the target, or copies it to stdout.
    pub fn finish(mut self) -> Result<u64> {
        let w = self.writer.take().expect("finish is called once");
        let tmp_err = |source| Error::Write {
            path: self.shown().to_path_buf(),
            source,
        };
        let file = w
            .into_inner()
            .map_err(|e| tmp_err(e.into_error()))?
            .into_inner()
            .map_err(|e| tmp_err(e.into_error()))?;
        file.sync_all().map_err(tmp_err)?;
        match &self.path {
            Some(p) => std::fs::rename(&self.tmp, p).map_err(|source| Error::Write {
                path: p.clone(),
                source,
            })?,
            None => {
                let mut f = std::fs::File::open(&self.tmp).map_err(tmp_err)?;
                let mut out = std::io::stdout().lock();
                std::io::copy(&mut f, &mut out)
                    .and_then(|_| out.flush())
                    .map_err(|source| Error::Write {
                        path: "<stdout>".into(),
                        source,
                    })?;
                let _ = std::fs::remove_file(&self.tmp);
            }
        }
        Ok(self.rows)
    }

    /// The file an error names: the target, or the temporary file for stdout.
    fn shown(&self) -> &Path {
        self.path.as_deref().unwrap_or(&self.tmp)
    }

    /// Where the rows end up, for messages.
    pub fn target(&self) -> String {
        self.path
            .as_ref()
            .map_or("<stdout>".into(), |p| p.display().to_string())
    }
}

impl Drop for CsvSink {
    fn drop(&mut self) {
        if self.writer.is_some() {
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}
