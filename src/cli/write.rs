//! Every file the tool writes (the HTML report, the `--timeseries` CSV) goes through
//! [`write_atomically`]: written whole to a temporary file in the target's folder, then renamed
//! over the target, so a failed write never leaves a truncated file behind. A destination `-`
//! is standard output ([`Destination`]): the file's bytes are then the command's output.

use std::io::Write;
use std::path::{Path, PathBuf};

/// A file that could not be written; the cause is the [`source`](std::error::Error::source).
#[derive(Debug, thiserror::Error)]
#[error("cannot write {what} to {}", path.display())]
pub struct WriteError {
    /// What the file holds, e.g. "the report".
    pub what: &'static str,
    pub path: PathBuf,
    #[source]
    pub cause: std::io::Error,
}

/// Where a command writes a file: standard output (`-`) or a file.
#[derive(Debug, Clone, PartialEq)]
pub enum Destination {
    Stdout,
    File(PathBuf),
}

impl Destination {
    /// `-` is standard output, anything else a file.
    pub fn from_arg(path: PathBuf) -> Self {
        if path.as_os_str() == "-" {
            Destination::Stdout
        } else {
            Destination::File(path)
        }
    }

    pub fn is_stdout(&self) -> bool {
        matches!(self, Destination::Stdout)
    }

    /// [`check_target`] for a file; standard output is always there.
    pub fn check(&self, what: &'static str) -> Result<(), WriteError> {
        match self {
            Destination::Stdout => Ok(()),
            Destination::File(p) => check_target(p, what).map(|_| ()),
        }
    }

    /// Writes `text` to the file ([`write_atomically`]) and returns `None`, or returns the
    /// text for standard output.
    pub fn write(&self, text: String, what: &'static str) -> Result<Option<String>, WriteError> {
        match self {
            Destination::Stdout => Ok(Some(text)),
            Destination::File(p) => write_atomically(p, text.as_bytes(), what).map(|_| None),
        }
    }
}

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename; the
/// target is either the old file or the complete new one. The new file gets the usual
/// permissions of a created file (0666 less the umask), not the temporary file's 0600.
pub fn write_atomically(path: &Path, bytes: &[u8], what: &'static str) -> Result<(), WriteError> {
    let fail = |cause: std::io::Error| WriteError {
        what,
        path: path.to_path_buf(),
        cause,
    };
    let folder = check_target(path, what)?;
    let mut builder = tempfile::Builder::new();
    builder.prefix(".intact-").suffix(".part");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    let mut tmp = builder.tempfile_in(folder).map_err(|e| fail(plain(e)))?;
    tmp.write_all(bytes)
        .and_then(|_| tmp.as_file().sync_all())
        .map_err(|e| fail(plain(e)))?;
    // On failure the temporary file is dropped, which deletes it.
    tmp.persist(path).map_err(|e| fail(plain(e.error)))?;
    Ok(())
}

/// Refuses a target whose folder does not exist or that is a folder, before any work is done
/// for it; returns the folder.
pub fn check_target<'a>(path: &'a Path, what: &'static str) -> Result<&'a Path, WriteError> {
    let fail = |kind, message: String| WriteError {
        what,
        path: path.to_path_buf(),
        cause: std::io::Error::new(kind, message),
    };
    let folder = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if !folder.is_dir() {
        return Err(fail(
            std::io::ErrorKind::NotFound,
            format!("the folder {} does not exist", folder.display()),
        ));
    }
    if path.is_dir() {
        return Err(fail(
            std::io::ErrorKind::IsADirectory,
            format!("{} is a folder", path.display()),
        ));
    }
    Ok(folder)
}

/// The I/O error without the temporary file's name that `tempfile` adds to some messages.
fn plain(e: std::io::Error) -> std::io::Error {
    match e.raw_os_error() {
        Some(code) => std::io::Error::from_raw_os_error(code),
        None => e,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("intact-write-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    fn leftovers(dir: &Path) -> Vec<String> {
        std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.starts_with(".intact-"))
            .collect()
    }

    #[test]
    fn writes_and_replaces_whole_files() {
        let d = scratch("ok");
        let p = d.join("r.html");
        write_atomically(&p, b"first", "the report").unwrap();
        write_atomically(&p, b"second, longer", "the report").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"second, longer");
        assert!(leftovers(&d).is_empty());
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let mode = std::fs::metadata(&p).unwrap().permissions().mode();
            assert_ne!(
                mode & 0o044,
                0,
                "mode {mode:o}: not readable by others as a created file is"
            );
        }
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_destination_writes_the_file_or_hands_the_text_back() {
        let d = scratch("destination");
        let p = d.join("t.csv");
        let file = Destination::from_arg(p.clone());
        assert_eq!(file.write("a,b\n".into(), "the time series").unwrap(), None);
        assert_eq!(std::fs::read(&p).unwrap(), b"a,b\n");
        let out = Destination::from_arg("-".into());
        assert!(out.check("the time series").is_ok());
        assert_eq!(
            out.write("a,b\n".into(), "the time series").unwrap(),
            Some("a,b\n".to_string())
        );
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_missing_folder_is_named_and_nothing_is_left() {
        let d = scratch("missing");
        let p = d.join("no/such/dir/r.html");
        let e = write_atomically(&p, b"x", "the report").unwrap_err();
        assert!(e.to_string().contains("no/such/dir/r.html"), "{e}");
        let cause = std::error::Error::source(&e).unwrap().to_string();
        assert!(cause.contains("does not exist"), "{cause}");
        assert!(!p.exists());
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_folder_as_target_is_refused_and_left_untouched() {
        let d = scratch("dir");
        let target = d.join("out.csv");
        std::fs::create_dir_all(target.join("inside")).unwrap();
        assert!(write_atomically(&target, b"x", "the time series").is_err());
        assert!(target.join("inside").is_dir());
        assert!(leftovers(&d).is_empty());
        std::fs::remove_dir_all(&d).unwrap();
    }
}
