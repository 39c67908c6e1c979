//! Copying a finished map to an object store (or another directory) in the order that keeps
//! a map's commit rules, so that a reader never sees a part before it is whole and an
//! upload cut short reads as an interrupted run.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use bytes::Bytes;

use crate::error::{Error, Result};
use crate::store::{exists, list_names, read_if_exists, remove, write};

/// What [`upload`] sent.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Uploaded {
    pub objects: u64,
    pub bytes: u64,
}

/// Copy the finished local map `local` to the location `to` (a URL prefix, or a directory),
/// keeping the commit rules of a map in the order of writes: first the manifest as of an
/// unfinished last run, then each part's tables with its `rays` file last, then the
/// per-part detector grids, the detector results, the geometry, and the manifest as it is.
/// A reader that meets the upload half done sees an interrupted run with the parts that
/// are complete. Objects already at `to` are replaced, and those of the map's directories
/// that this map does not have are removed (after the unfinished manifest), so that an
/// upload run again over an interrupted one leaves exactly this map.
pub fn upload(local: &Path, to: &Path) -> Result<Uploaded> {
    use crate::manifest::{MANIFEST_FILE, Manifest};
    use crate::schema::Table;
    let manifest = Manifest::read(local)?;
    let mut unfinished = manifest.clone();
    if let Some(r) = unfinished.runs.last_mut() {
        r.complete = false;
        r.rays_traced = None;
    }
    let objects = AtomicU64::new(0);
    let sent_bytes = AtomicU64::new(0);
    let put = |rel: &Path, bytes: Bytes| -> Result<()> {
        objects.fetch_add(1, Ordering::Relaxed);
        sent_bytes.fetch_add(bytes.len() as u64, Ordering::Relaxed);
        write(&to.join(rel), bytes)
    };
    let json = |m: &Manifest| {
        serde_json::to_string_pretty(m)
            .map(|s| Bytes::from(s.into_bytes()))
            .map_err(|e| Error::invalid(format!("manifest cannot be serialized: {e}")))
    };
    put(Path::new(MANIFEST_FILE), json(&unfinished)?)?;
    // What an earlier upload to `to` left that this map does not have (another run's
    // parts) would count as committed: removed, `rays` objects first.
    let dirs = [
        Table::Rays.name(),
        Table::Segments.name(),
        Table::Colours.name(),
        Table::Hits.name(),
        Table::Polarization.name(),
        crate::paths::PATHS_DIR,
        crate::paths::PATH_FLUX_DIR,
        crate::shard::DETECTOR_PARTS_DIR,
        crate::files::DETECTOR_RESULTS_DIR,
    ];
    for dir in dirs {
        let mine: std::collections::HashSet<String> =
            list_names(&local.join(dir))?.into_iter().collect();
        for name in list_names(&to.join(dir))? {
            if !mine.contains(&name) {
                remove(&to.join(dir).join(name))?;
            }
        }
    }
    let geometry = Path::new(crate::geometry::GEOMETRY_FILE);
    if !exists(&local.join(geometry))? {
        remove(&to.join(geometry))?;
    }
    let file = |rel: PathBuf| -> Result<Option<(PathBuf, Bytes)>> {
        Ok(read_if_exists(&local.join(&rel))?.map(|b| (rel, b)))
    };
    // Parts in order: every table of a part with its `rays` file last. A part traced for
    // its detector grid alone (past the saved rays) has only that grid.
    let rays = Table::Rays.name();
    let grids = crate::shard::DETECTOR_PARTS_DIR;
    let mut parts: Vec<String> = list_names(&local.join(rays))?
        .into_iter()
        .chain(list_names(&local.join(grids))?)
        .filter(|n| crate::files::parse_part_file_name(n).is_some())
        .collect();
    parts.sort();
    parts.dedup();
    // A part's own order matters, not the order between parts: parts go up side by side
    // (an object store answers many requests at once far faster than one after another).
    let part = |name: &String| -> Result<()> {
        let others = [
            Table::Segments,
            Table::Colours,
            Table::Hits,
            Table::Polarization,
        ]
        .map(|t| t.name())
        .into_iter()
        .chain([crate::paths::PATH_FLUX_DIR, crate::paths::PATHS_DIR, grids]);
        for dir in others.chain([rays]) {
            if let Some((rel, b)) = file(Path::new(dir).join(name))? {
                put(&rel, b)?;
            }
        }
        Ok(())
    };
    crate::store::in_windows(
        parts.len(),
        crate::store::is_remote(to),
        |i| part(&parts[i]),
        |()| Ok(()),
    )?;
    for name in list_names(&local.join(crate::files::DETECTOR_RESULTS_DIR))? {
        if name.starts_with('.') {
            continue;
        }
        if let Some((rel, b)) = file(Path::new(crate::files::DETECTOR_RESULTS_DIR).join(&name))? {
            put(&rel, b)?;
        }
    }
    if let Some((rel, b)) = file(PathBuf::from(crate::geometry::GEOMETRY_FILE))? {
        put(&rel, b)?;
    }
    put(Path::new(MANIFEST_FILE), json(&manifest)?)?;
    Ok(Uploaded {
        objects: objects.into_inner(),
        bytes: sent_bytes.into_inner(),
    })
}
