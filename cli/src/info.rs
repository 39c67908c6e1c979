//! `raymap info`: what a ray map holds and what it costs on disk.

use std::path::{Path, PathBuf};

use anyhow::Result;

use crate::outln;
use raymap_format::{RayMap, Table};
use serde_json::json;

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
    use raymap_format::store;
    if !store::is_remote(path) {
        return Ok(dir_bytes(path));
    }
    let dirs: Vec<PathBuf> = std::iter::once(path.to_path_buf())
        .chain(
            Table::ALL
                .iter()
                .map(|t| t.name())
                .chain([
                    raymap_format::paths::PATHS_DIR,
                    raymap_format::shard::DETECTOR_PARTS_DIR,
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

pub fn info(path: &Path, as_json: bool) -> Result<()> {
    let map = RayMap::open(path)?;
    let m = map.manifest();
    let rays = map.ray_count();
    let segments = map.row_count(Table::Segments);
    let chunks = map.chunks().len();
    let mut tables = serde_json::Map::new();
    let mut table_bytes = Vec::new();
    for t in Table::ALL {
        let bytes: u64 = map.parts().iter().map(|p| p.file(t).bytes).sum();
        let rows = map.row_count(t);
        // Compressed bytes per column, summed over row groups.
        let mut cols: Vec<(String, i64)> = Vec::new();
        for p in map.parts() {
            let meta = p.file(t).metadata();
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
        table_bytes.push((t, bytes, rows, cols.clone()));
        tables.insert(
            t.name().into(),
            json!({
                "rows": rows,
                "bytes": bytes,
                "bytes_per_segment": if segments > 0 { bytes as f64 / segments as f64 } else { 0.0 },
                "columns": cols.iter().map(|(n, b)| json!({"name": n, "compressed_bytes": b})).collect::<Vec<_>>(),
            }),
        );
    }
    let index = path_index(&map)?;
    // Parts with a table file whose pages carry no CRC-32 (written before format 1.5).
    let unchecked: Vec<String> = map
        .parts()
        .iter()
        .filter(|p| Table::ALL.iter().any(|&t| !p.file(t).page_checksums()))
        .map(|p| raymap_format::writer::part_file_name(p.run, p.index))
        .collect();
    let total = map_bytes(path)?;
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
    if as_json {
        let v = json!({
            "path": path, "format": m.format, "version": m.version, "created_by": m.created_by,
            "rays": rays, "segments": segments, "chunks": chunks, "parts": map.parts().len(),
            "bytes": total, "bytes_per_segment": if segments > 0 { total as f64 / segments as f64 } else { 0.0 },
            "tables": tables, "runs": runs, "scene": m.scene,
            "path_index": {
                "parts": index.parts, "paths": index.paths, "rays_indexed": index.rays,
                "bytes": index.bytes, "min_cap_per_part": raymap_format::paths::PATHS_PER_PART,
                "rays_per_path_of_cap": raymap_format::paths::RAYS_PER_PATH,
            },
            "uncommitted_files": map.uncommitted(),
            "page_checksums": {
                "checked_parts": map.parts().len() - unchecked.len(),
                "unchecked_parts": unchecked,
            },
        });
        outln!("{}", serde_json::to_string_pretty(&v)?);
        return Ok(());
    }
    outln!(
        "ray map {} (format {} {}.{}, {})",
        path.display(),
        m.format,
        m.version.major,
        m.version.minor,
        m.created_by
    );
    outln!(
        "scene `{}`: {} sources, {} objects, {} media, {} surfaces, {} detectors (unit {})",
        m.scene.name,
        m.scene.sources.len(),
        m.scene.objects.len(),
        m.scene.media.len(),
        m.scene.surfaces.len(),
        m.scene.detectors.len(),
        m.scene.unit
    );
    outln!(
        "{rays} rays, {segments} segment rows ({:.2} per ray), {chunks} chunks in {} parts",
        segments as f64 / rays.max(1) as f64,
        map.parts().len()
    );
    for r in &m.runs {
        let colour = match &r.colour {
            raymap_format::ColourSpace::Rgb => "rgb".to_string(),
            raymap_format::ColourSpace::Spectral { wavelengths_nm } => format!(
                "spectral, {} wavelengths {:?} nm",
                wavelengths_nm.len(),
                wavelengths_nm
            ),
        };
        // How the seed came about: derived for an appended run, or an explicit one that
        // repeats the histories of earlier runs (the tracer warned then).
        let mut seed = r.seed.to_string();
        if let Some(d) = r.params.get("seed_derived_from") {
            seed += &format!(
                " (derived from the scene's seed {} and first ray id {})",
                d["scene_seed"], d["first_ray_id"]
            );
        }
        // From the seeds themselves, so that maps appended before seeds were derived (where
        // every run took the scene's seed) are flagged too.
        let repeats: Vec<String> = m
            .runs_sharing_a_seed()
            .iter()
            .filter(|(later, _)| *later == r.run)
            .map(|(_, earlier)| earlier.to_string())
            .collect();
        if !repeats.is_empty() {
            seed += &format!(
                " (the seed of run {}: repeats its histories)",
                repeats.join(", ")
            );
        }
        outln!(
            "run {}: ids {}..{}, {} requested, {} traced, {} saved at most, seed {seed}, {colour}{}",
            r.run,
            r.first_ray_id,
            r.first_ray_id + r.rays_requested,
            r.rays_requested,
            r.rays_traced.map_or("?".into(), |n| n.to_string()),
            r.save_limit,
            if r.complete { "" } else { " (interrupted)" }
        );
        if let Some(sh) = r.shard {
            let parts = r
                .rays_requested
                .div_ceil(u64::from(r.chunk_rays))
                .div_ceil(u64::from(r.part_chunks));
            let held: Vec<String> = (0..parts)
                .filter(|&p| sh.holds(p))
                .map(|p| p.to_string())
                .collect();
            outln!(
                "run {}: shard {} of {} (parts {} of {parts}): an incomplete run, readable as it is; `raymap merge` the {} shards for the whole run",
                r.run,
                sh.index,
                sh.count,
                held.join(", "),
                sh.count
            );
        }
    }
    outln!(
        "path index: {} of {rays} rays ({:.1}%) on {} unique paths in {} of {} parts (at most max({}, rays / {}) paths a part), {} bytes ({:.3} per segment row)",
        index.rays,
        100.0 * index.rays as f64 / rays.max(1) as f64,
        index.paths,
        index.parts,
        map.parts().len(),
        raymap_format::paths::PATHS_PER_PART,
        raymap_format::paths::RAYS_PER_PATH,
        index.bytes,
        index.bytes as f64 / segments.max(1) as f64
    );
    if unchecked.is_empty() {
        outln!(
            "page checksums: every page of the {} parts carries its CRC-32",
            map.parts().len()
        );
    } else {
        let shown: Vec<&str> = unchecked.iter().take(8).map(String::as_str).collect();
        outln!(
            "page checksums: {} of {} parts unchecked (written before format 1.5, their pages carry no CRC-32): {}{}",
            unchecked.len(),
            map.parts().len(),
            shown.join(", "),
            if unchecked.len() > shown.len() {
                ", ..."
            } else {
                ""
            }
        );
    }
    outln!(
        "{:<10} {:>12} {:>14} {:>10}",
        "table",
        "rows",
        "bytes",
        "B/segment"
    );
    for (t, bytes, rows, _) in &table_bytes {
        outln!(
            "{:<10} {:>12} {:>14} {:>10.3}",
            t.name(),
            rows,
            bytes,
            *bytes as f64 / segments.max(1) as f64
        );
    }
    outln!(
        "{:<10} {:>12} {:>14} {:>10.3}",
        "all files",
        "",
        total,
        total as f64 / segments.max(1) as f64
    );
    outln!("bytes per segment by column (compressed):");
    for (t, _, _, cols) in &table_bytes {
        let line: Vec<String> = cols
            .iter()
            .map(|(n, b)| format!("{n} {:.3}", *b as f64 / segments.max(1) as f64))
            .collect();
        outln!("  {}: {}", t.name(), line.join(", "));
    }
    let names = |v: Vec<&str>| v.join(", ");
    outln!(
        "sources: {}",
        names(m.scene.sources.iter().map(|s| s.name.as_str()).collect())
    );
    outln!(
        "objects: {}",
        m.scene
            .objects
            .iter()
            .map(|o| format!(
                "{} ({}: {})",
                o.name,
                o.kind,
                o.faces
                    .iter()
                    .map(|f| f.name.as_str())
                    .collect::<Vec<_>>()
                    .join("/")
            ))
            .collect::<Vec<_>>()
            .join(", ")
    );
    outln!(
        "media: {}",
        m.scene
            .media
            .iter()
            .map(|x| format!("{} (n_d {:.6})", x.name, x.n_d))
            .collect::<Vec<_>>()
            .join(", ")
    );
    outln!(
        "detectors: {}",
        m.scene
            .detectors
            .iter()
            .map(|d| format!("{} ({}x{})", d.name, d.resolution[0], d.resolution[1]))
            .collect::<Vec<_>>()
            .join(", ")
    );
    if !map.uncommitted().is_empty() {
        outln!(
            "note: {} file(s) of never-committed parts (a killed writer); ignored",
            map.uncommitted().len()
        );
    }
    Ok(())
}

/// What the map's path index (format 1.3) covers.
struct PathIndexInfo {
    parts: usize,
    paths: u64,
    rays: u64,
    bytes: u64,
}

/// Parts with a path table, the paths in them and the rays they index (the sum of each
/// path's ray count), and the tables' bytes.
fn path_index(map: &RayMap) -> Result<PathIndexInfo> {
    let mut out = PathIndexInfo {
        parts: 0,
        paths: 0,
        rays: 0,
        bytes: 0,
    };
    let sizes: std::collections::HashMap<String, u64> =
        raymap_format::store::list_sizes(&map.root().join(raymap_format::paths::PATHS_DIR))?
            .into_iter()
            .collect();
    let tables: Vec<&std::path::PathBuf> = map
        .parts()
        .iter()
        .filter_map(|p| p.paths.as_ref())
        .collect();
    // Side by side: on a store each table is a request, which one after another cost the
    // round trip each (a local disk answers at once, one table after another).
    let workers = if raymap_format::store::is_remote(map.root()) {
        raymap_format::store::requests_in_flight()
    } else {
        1
    };
    let read = raymap_format::store::parallel_map(tables.len(), workers, |i| {
        raymap_format::reader::read_path_table(tables[i])
    });
    for (path, table) in tables.into_iter().zip(read) {
        // A damaged table costs its part the index, not the whole description.
        let table = match table {
            Ok(t) => t,
            Err(e) => {
                eprintln!(
                    "warning: {e} (its rays count as not indexed; `raymap verify` lists damage)"
                );
                continue;
            }
        };
        out.parts += 1;
        out.bytes += path
            .file_name()
            .and_then(|n| sizes.get(n.to_string_lossy().as_ref()))
            .copied()
            .unwrap_or(0);
        out.paths += table.len() as u64;
        out.rays += table.iter().map(|p| p.rays).sum::<u64>();
    }
    Ok(out)
}
