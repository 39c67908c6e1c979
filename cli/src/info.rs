//! `raymap info`: what a ray map holds and what it costs on disk.

use std::path::Path;

use anyhow::Result;

use crate::outln;
use raymap_format::{RayMap, Table};

pub use raymap_format::describe::dir_bytes;

pub fn info(path: &Path, as_json: bool) -> Result<()> {
    let map = RayMap::open(path)?;
    let m = map.manifest();
    let rays = map.ray_count();
    let segments = map.row_count(Table::Segments);
    let chunks = map.chunks().len();
    let d = raymap_format::describe::describe(&map, path)?;
    for w in &d.warnings {
        eprintln!("warning: {w}");
    }
    if as_json {
        outln!("{}", serde_json::to_string_pretty(&d.to_json(&map, path))?);
        return Ok(());
    }
    let (index, unchecked, total) = (&d.index, &d.unchecked, d.bytes);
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
    for t in &d.tables {
        outln!(
            "{:<10} {:>12} {:>14} {:>10.3}",
            t.table.name(),
            t.rows,
            t.bytes,
            t.bytes as f64 / segments.max(1) as f64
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
    for t in &d.tables {
        let line: Vec<String> = t
            .columns
            .iter()
            .map(|(n, b)| format!("{n} {:.3}", *b as f64 / segments.max(1) as f64))
            .collect();
        outln!("  {}: {}", t.table.name(), line.join(", "));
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
