//! What a ray map holds and what it costs on disk: `raymap info`'s figures, for the CLI's
//! text and JSON and for the Python module's `info()`.

use std::path::{Path, PathBuf};

use serde_json::{Value, json};

use crate::error::Result;
use crate::{RayMap, Table, store};

/// One table's rows, bytes and compressed bytes by column (summed over the parts).
#[derive(Debug, Clone)]
pub struct TableBytes {
    pub table: Table,
    pub bytes: u64,
    pub rows: u64,
    pub columns: Vec<(String, i64)>,
}

/// What the map's path index (format 1.3) covers.
#[derive(Debug, Clone, Copy, Default)]
pub struct PathIndexInfo {
    /// Parts with a path table.
    pub parts: usize,
    /// Paths in them.
    pub paths: u64,
    /// Rays they index (the sum of each path's ray count).
    pub rays: u64,
    /// The path tables' bytes.
    pub bytes: u64,
}

/// A map's description ([`describe`]).
#[derive(Debug, Clone)]
pub struct Description {
    pub tables: Vec<TableBytes>,
    pub index: PathIndexInfo,
    /// Parts with a table file whose pages carry no CRC-32 (written before format 1.5).
    pub unchecked: Vec<String>,
    /// Bytes of every file of the map.
    pub bytes: u64,
    /// Damage found on the way that costs only a figure (a path table that does not read).
    pub warnings: Vec<String>,
}

/// Bytes of all files under `dir`.
pub fn dir_bytes(dir: &Path) -> u64 {
    let mut total = 0;
    if let Ok(rd) = std::fs::read_dir(dir) {
        for e in rd.flatten() {
            let p = e.path();
            if p.is_dir() {
                total += dir_bytes(&p);
            } else if let Ok(m) = e.metadata() {
                total += m.len();
            }
        }
    }
    total
}

/// Bytes of the map at `path`: its directory, or its objects in a store (the map's own
/// directories, one listing each).
pub fn map_bytes(path: &Path) -> Result<u64> {
    if !store::is_remote(path) {
        return Ok(dir_bytes(path));
    }
    let dirs: Vec<PathBuf> = std::iter::once(path.to_path_buf())
        .chain(
            Table::ALL
                .iter()
                .chain(&Table::OPTIONAL)
                .map(|t| t.name())
                .chain([
                    crate::paths::PATHS_DIR,
                    crate::paths::PATH_FLUX_DIR,
                    crate::shard::DETECTOR_PARTS_DIR,
                    "detector_results",
                ])
                .map(|d| path.join(d)),
        )
        .collect();
    // One listing a directory, side by side: each is a round trip to the store.
    let mut total = 0;
    for listing in store::parallel_map(dirs.len(), dirs.len(), |i| store::list_sizes(&dirs[i])) {
        total += listing?.iter().map(|(_, b)| b).sum::<u64>();
    }
    Ok(total)
}

/// The figures of the map opened from `path`.
pub fn describe(map: &RayMap, path: &Path) -> Result<Description> {
    let mut tables = Vec::new();
    for t in Table::ALL.into_iter().chain(Table::OPTIONAL) {
        let files: Vec<&crate::reader::TableFile> =
            map.parts().iter().filter_map(|p| p.files.get(&t)).collect();
        if files.is_empty() && Table::OPTIONAL.contains(&t) {
            continue; // a table the map does not store
        }
        let bytes: u64 = files.iter().map(|f| f.bytes).sum();
        let rows = map.row_count(t);
        // Compressed bytes per column, summed over row groups.
        let mut cols: Vec<(String, i64)> = Vec::new();
        for f in &files {
            let meta = f.metadata();
            for rg in meta.row_groups() {
                for c in rg.columns() {
                    let name = c.column_path().string();
                    match cols.iter_mut().find(|x| x.0 == name) {
                        Some(x) => x.1 += c.compressed_size(),
                        None => cols.push((name, c.compressed_size())),
                    }
                }
            }
        }
        tables.push(TableBytes {
            table: t,
            bytes,
            rows,
            columns: cols,
        });
    }
    let mut warnings = Vec::new();
    let index = path_index(map, &mut warnings)?;
    let unchecked = map
        .parts()
        .iter()
        .filter(|p| p.files.values().any(|f| !f.page_checksums()))
        .map(|p| crate::writer::part_file_name(p.run, p.index))
        .collect();
    Ok(Description {
        tables,
        index,
        unchecked,
        bytes: map_bytes(path)?,
        warnings,
    })
}

impl Description {
    /// What `raymap info --json` prints.
    pub fn to_json(&self, map: &RayMap, path: &Path) -> Value {
        let m = map.manifest();
        let segments = map.row_count(Table::Segments);
        let per_segment = |b: u64| {
            if segments > 0 {
                b as f64 / segments as f64
            } else {
                0.0
            }
        };
        let mut tables = serde_json::Map::new();
        for t in &self.tables {
            tables.insert(
                t.table.name().into(),
                json!({
                    "rows": t.rows,
                    "bytes": t.bytes,
                    "bytes_per_segment": per_segment(t.bytes),
                    "columns": t.columns.iter().map(|(n, b)| json!({"name": n, "compressed_bytes": b})).collect::<Vec<_>>(),
                }),
            );
        }
        let runs: Vec<_> = m
            .runs
            .iter()
            .map(|r| {
                json!({
                    "run": r.run, "first_ray_id": r.first_ray_id, "rays_requested": r.rays_requested,
                    "rays_traced": r.rays_traced, "save_limit": r.save_limit, "seed": r.seed,
                    "params": r.params,
                    "colour": r.colour, "chunk_rays": r.chunk_rays, "complete": r.complete,
                })
            })
            .collect();
        let index = &self.index;
        json!({
            "path": path, "format": m.format, "version": m.version, "created_by": m.created_by,
            "rays": map.ray_count(), "segments": segments, "chunks": map.chunks().len(),
            "parts": map.parts().len(),
            "bytes": self.bytes, "bytes_per_segment": per_segment(self.bytes),
            "tables": tables, "runs": runs, "scene": m.scene,
            "path_index": {
                "parts": index.parts, "paths": index.paths, "rays_indexed": index.rays,
                "bytes": index.bytes, "min_cap_per_part": crate::paths::PATHS_PER_PART,
                "rays_per_path_of_cap": crate::paths::RAYS_PER_PATH,
            },
            "uncommitted_files": map.uncommitted(),
            "page_checksums": {
                "checked_parts": map.parts().len() - self.unchecked.len(),
                "unchecked_parts": self.unchecked,
            },
        })
    }
}

/// Parts with a path table, the paths in them and the rays they index, and the tables'
/// bytes; a path table that does not read costs its part the index (said in `warnings`).
fn path_index(map: &RayMap, warnings: &mut Vec<String>) -> Result<PathIndexInfo> {
    let mut out = PathIndexInfo::default();
    let tables: Vec<&crate::reader::Part> =
        map.parts().iter().filter(|p| p.paths.is_some()).collect();
    // Side by side: on a store each table is a request, which one after another cost the
    // round trip each (a local disk answers at once, one table after another).
    let workers = if store::is_remote(map.root()) {
        store::requests_in_flight()
    } else {
        1
    };
    let read = store::parallel_map(tables.len(), workers, |i| {
        tables[i].path_table().unwrap_or_else(|| Ok(Vec::new()))
    });
    for (part, table) in tables.into_iter().zip(read) {
        let table = match table {
            Ok(t) => t,
            Err(e) => {
                warnings.push(format!(
                    "{e} (its rays count as not indexed; `raymap verify` lists damage)"
                ));
                continue;
            }
        };
        out.parts += 1;
        out.bytes += part.paths_bytes + part.path_flux_bytes;
        out.paths += table.len() as u64;
        out.rays += table.iter().map(|p| p.rays).sum::<u64>();
    }
    Ok(out)
}
