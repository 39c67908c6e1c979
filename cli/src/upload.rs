//! `raymap trace -o s3://bucket/prefix`: the run is traced into a local staging map and
//! uploaded when it ends, in the order that keeps a map's commit rules
//! ([`raymap_format::upload::upload`]). Staging needs local disk for one map (one shard of a
//! sharded run); it is removed when the upload is done or fails.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use raymap_format::Manifest;
use raymap_format::manifest::MANIFEST_FILE;
use raymap_format::store;
use raymap_format::upload::Uploaded;

/// A local directory the run is traced into, removed on drop.
#[derive(Debug)]
pub struct Staging {
    dir: PathBuf,
    map: PathBuf,
}

impl Staging {
    /// The staging map's directory.
    pub fn map(&self) -> &Path {
        &self.map
    }

    /// Send the traced map to `to`.
    pub fn upload(&self, to: &Path) -> Result<Uploaded> {
        raymap_format::upload::upload(&self.map, to).with_context(|| {
            format!(
                "uploading {} (run the same command again: an interrupted upload is replaced)",
                to.display()
            )
        })
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// Check that `output` (an object-store location) may be written, and make the staging
/// directory. A location that holds a finished map is refused; one that holds an upload
/// or trace that was interrupted is replaced.
pub fn staging(output: &Path, append: bool) -> Result<Staging> {
    if append {
        bail!(
            "{}: --append works on local maps only (an object store has no rename to commit a run's parts into a map that readers see); append locally and upload, or trace a new map or shard",
            output.display()
        );
    }
    let manifest = output.join(MANIFEST_FILE);
    if let Some(bytes) = store::read_if_exists(&manifest)? {
        let m: Manifest = serde_json::from_slice(&bytes)
            .with_context(|| format!("{}: not a ray map manifest", manifest.display()))?;
        if m.runs.iter().any(|r| r.complete) {
            bail!(
                "{} already holds a ray map; choose another output",
                output.display()
            );
        }
        eprintln!(
            "note: {} holds an interrupted run; it is replaced",
            output.display()
        );
    }
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.subsec_nanos());
    let dir =
        std::env::temp_dir().join(format!("raymap-staging-{}-{nanos:09}", std::process::id()));
    std::fs::create_dir_all(&dir)
        .with_context(|| format!("creating the staging directory {}", dir.display()))?;
    Ok(Staging {
        map: dir.join("map"),
        dir,
    })
}
