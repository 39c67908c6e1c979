//! The map's file names and durable file writes, shared by the reader, the writer and the
//! manifest: the bottom of the crate's module graph.

use std::fs::File;
use std::io::Write;
use std::path::Path;

use crate::error::{Error, Result};

/// Directory of the per-run detector results.
pub const DETECTOR_RESULTS_DIR: &str = "detector_results";

/// The file name of part `index` of run `run` (the same in every table directory).
pub fn part_file_name(run: u32, index: u32) -> String {
    format!("part-{run:04}-{index:06}.parquet")
}

/// Parse a [`part_file_name`] back to `(run, index)`.
pub fn parse_part_file_name(name: &str) -> Option<(u32, u32)> {
    let rest = name.strip_prefix("part-")?.strip_suffix(".parquet")?;
    let (run, index) = rest.split_once('-')?;
    if run.len() != 4 || index.len() != 6 {
        return None;
    }
    Some((run.parse().ok()?, index.parse().ok()?))
}

/// The hidden name a file is written under before it is renamed into place.
pub(crate) fn tmp_name(name: &str) -> String {
    format!(".{name}.tmp")
}

/// Write `bytes` to `path` and sync the file.
pub(crate) fn write_synced(path: &Path, bytes: &[u8]) -> Result<()> {
    let mut f = File::create(path).map_err(|e| Error::io(path, e))?;
    f.write_all(bytes).map_err(|e| Error::io(path, e))?;
    f.sync_all().map_err(|e| Error::io(path, e))
}

/// Sync a directory after renames in it.
pub(crate) fn sync_dir(dir: &Path) -> Result<()> {
    // Make renames durable. Opening a directory for sync is not supported everywhere;
    // where it is not, the rename is still atomic, only its durability is the OS's.
    if let Ok(d) = File::open(dir) {
        let _ = d.sync_all();
    }
    Ok(())
}

/// The names in `dir`, sorted; none for a missing directory.
pub(crate) fn list_names(dir: &Path) -> Result<Vec<String>> {
    let rd = match std::fs::read_dir(dir) {
        Ok(rd) => rd,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(Error::io(dir, e)),
    };
    let mut names = Vec::new();
    for entry in rd {
        let entry = entry.map_err(|e| Error::io(dir, e))?;
        if let Ok(name) = entry.file_name().into_string() {
            names.push(name);
        }
    }
    names.sort();
    Ok(names)
}
