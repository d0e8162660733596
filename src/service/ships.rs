//! Adding a ship: the bundle read within its limits, its files written to a staging folder,
//! every path of the ship file confined to the bundle, the ship loaded as `intact assess`
//! loads it (a bad ship is refused with the command line's message, and nothing is kept),
//! then the folder moved under its id.

use super::bundle::{normalised, Bundle, BundleLimits, SHIP_FILE};
use super::error::{chain_text, ApiError};
use super::store::{ShipRow, Store};
use crate::hydrostatics::tanks::load_ship;
use crate::ship::parse_ship_str;
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};

/// What adding a bundle gave.
#[derive(Debug, Clone, PartialEq)]
pub struct Added {
    pub ship: ShipRow,
    /// False when the same bundle was stored before.
    pub new: bool,
}

/// Reads, checks and stores the bundle `bytes`.
pub fn add_bundle(store: &Store, bytes: &[u8], limits: &BundleLimits) -> Result<Added, ApiError> {
    let bundle = Bundle::read(bytes, limits).map_err(|e| ApiError::bad(e.to_string()))?;
    let ship_id = bundle.id();
    if let Some(ship) = store.ship(&ship_id)? {
        return Ok(Added { ship, new: false });
    }
    let staging = Staging::new(store)?;
    bundle
        .write_to(&staging.dir)
        .map_err(|e| ApiError::internal(format!("writing the bundle: {e}")))?;
    let (name, revision) = check_ship(&staging.dir)?;
    let ship = ShipRow {
        ship_id: ship_id.clone(),
        name,
        revision,
        uploaded_at: crate::report::date::format_utc(unix_now()),
    };
    let dest = store.ship_dir(&ship_id);
    // a concurrent upload of the same bundle may have moved its folder there first
    if let Err(e) = std::fs::rename(&staging.dir, &dest) {
        if !dest.join(SHIP_FILE).is_file() {
            return Err(ApiError::internal(format!("storing the bundle: {e}")));
        }
    }
    let new = store.add_ship(&ship)?;
    Ok(Added {
        ship: store.ship(&ship_id)?.unwrap_or(ship),
        new,
    })
}

/// The ship's name and revision, or the 400 the command line's message gives; the message
/// names the files relative to the bundle's root, as `intact assess ship.toml` run inside
/// the unpacked bundle prints them.
fn check_ship(dir: &Path) -> Result<(String, Option<String>), ApiError> {
    let ship_path = dir.join(SHIP_FILE);
    let relative = |text: String| text.replace(&format!("{}/", dir.display()), "");
    let text = std::fs::read_to_string(&ship_path)
        .map_err(|e| ApiError::bad(format!("{SHIP_FILE}: cannot read it as text: {e}")))?;
    let file =
        parse_ship_str(&text, Path::new(SHIP_FILE)).map_err(|e| ApiError::bad(chain_text(&e)))?;
    for geometry in file.geometry_files() {
        let p = geometry.path;
        let inside = p.to_str().map(normalised);
        if !matches!(inside, Some(Ok(_))) {
            return Err(ApiError::bad(format!(
                "{SHIP_FILE}: the {} file {} lies outside the bundle; a bundle's ship file \
                 names its files relative to itself, inside the bundle",
                geometry.role,
                p.display()
            )));
        }
    }
    load_ship(&ship_path).map_err(|e| ApiError::bad(relative(chain_text(&e))))?;
    Ok((file.name, file.identity.revision))
}

fn unix_now() -> i64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs() as i64)
}

/// A fresh folder under `staging/`, removed when dropped (unless moved away).
struct Staging {
    dir: std::path::PathBuf,
}

impl Staging {
    fn new(store: &Store) -> Result<Self, ApiError> {
        static NEXT: AtomicU64 = AtomicU64::new(0);
        let n = NEXT.fetch_add(1, Ordering::Relaxed);
        let dir = store
            .data_dir
            .join("staging")
            .join(format!("{}-{n}", std::process::id()));
        std::fs::create_dir_all(&dir)
            .map_err(|e| ApiError::internal(format!("creating a staging folder: {e}")))?;
        Ok(Self { dir })
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}
