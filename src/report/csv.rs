//! `report --csv DIR`: every [`Table`] of the report with a CSV form written to `DIR/<id>.csv`
//! (the directory is created), each through a temporary file in `DIR` renamed into place, so
//! no half-written file is left.

use super::table::Table;
use std::io::Write;
use std::path::{Path, PathBuf};

#[derive(Debug, thiserror::Error)]
pub enum CsvError {
    #[error("cannot create the CSV directory {path}: {source}")]
    Dir {
        path: String,
        source: std::io::Error,
    },
    #[error("{path} is not a directory (--csv takes a directory)")]
    NotADir { path: String },
    #[error("cannot write {path}: {source}")]
    Write {
        path: String,
        source: std::io::Error,
    },
    #[error("table {id}: {source}")]
    Csv { id: String, source: csv::Error },
}

/// Writes `tables` into `dir` (created when missing); the files written, in order. `shown`
/// names a path in the errors (e.g. relative to the working directory).
pub fn write_tables(
    dir: &Path,
    tables: &[Table],
    shown: &dyn Fn(&Path) -> String,
) -> Result<Vec<PathBuf>, CsvError> {
    if dir.exists() && !dir.is_dir() {
        return Err(CsvError::NotADir { path: shown(dir) });
    }
    std::fs::create_dir_all(dir).map_err(|source| CsvError::Dir {
        path: shown(dir),
        source,
    })?;
    let mut out = vec![];
    for t in tables {
        let Some(bytes) = t.csv() else { continue };
        let bytes = bytes.map_err(|source| CsvError::Csv {
            id: t.id.clone(),
            source,
        })?;
        let path = dir.join(format!("{}.csv", t.id));
        let werr = |source| CsvError::Write {
            path: shown(&path),
            source,
        };
        let mut tmp = tempfile::NamedTempFile::new_in(dir).map_err(werr)?;
        tmp.write_all(&bytes).map_err(werr)?;
        tmp.persist(&path).map_err(|e| werr(e.error))?;
        out.push(path);
    }
    Ok(out)
}
