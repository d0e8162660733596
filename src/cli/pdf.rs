//! `report --pdf`: the HTML report printed to PDF by headless Chromium (Debian's `chromium`),
//! with the page size, margins, running heads and page numbers of the report's print CSS.
//! The PDF is printed into a temporary file beside the target and renamed over it, so a
//! failed print leaves no half-written file.

use std::path::{Path, PathBuf};
use std::process::Command;

#[derive(Debug, thiserror::Error)]
pub enum PdfError {
    #[error("cannot print the PDF: headless Chromium not found (install Debian's package `chromium`, or set CHROMIUM to its path)")]
    NoChromium,
    #[error("cannot print the PDF {}: {what}", .path.display())]
    Print { path: PathBuf, what: String },
}

/// `CHROMIUM` (when it names a file), else `chromium` or `chromium-browser` on the `PATH`.
pub fn find_chromium() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("CHROMIUM") {
        return Some(PathBuf::from(p)).filter(|p| p.is_file());
    }
    let path = std::env::var_os("PATH")?;
    ["chromium", "chromium-browser"]
        .iter()
        .flat_map(|n| std::env::split_paths(&path).map(move |d| d.join(n)))
        .find(|p| p.is_file())
}

/// Prints `html` to the PDF file `out` with headless Chromium.
pub fn print_pdf(html: &str, out: &Path) -> Result<(), PdfError> {
    let bin = find_chromium().ok_or(PdfError::NoChromium)?;
    let fail = |what: String| PdfError::Print {
        path: out.to_path_buf(),
        what,
    };
    let folder = match out.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    if !folder.is_dir() {
        return Err(fail(format!("folder {} does not exist", folder.display())));
    }
    let work = tempfile::Builder::new()
        .prefix("intact-pdf-")
        .tempdir()
        .map_err(|e| fail(format!("temporary folder: {e}")))?;
    let page = work.path().join("report.html");
    std::fs::write(&page, html).map_err(|e| fail(format!("temporary HTML: {e}")))?;
    let mut builder = tempfile::Builder::new();
    builder.prefix(".intact-").suffix(".pdf.part");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    let part = builder
        .tempfile_in(&folder)
        .map_err(|e| fail(e.to_string()))?;
    let status = Command::new(&bin)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-background-networking",
            "--disable-component-update",
            "--no-first-run",
            "--no-pdf-header-footer",
        ])
        .arg(format!(
            "--user-data-dir={}",
            work.path().join("profile").display()
        ))
        .arg(format!("--print-to-pdf={}", part.path().display()))
        .arg(format!("file://{}", page.display()))
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .map_err(|e| fail(format!("running {}: {e}", bin.display())))?;
    let printed = std::fs::metadata(part.path()).map(|m| m.len()).unwrap_or(0);
    if !status.success() || printed == 0 {
        return Err(fail(format!(
            "{} exited with {status} and printed {printed} bytes",
            bin.display()
        )));
    }
    part.persist(out).map_err(|e| fail(e.error.to_string()))?;
    Ok(())
}
