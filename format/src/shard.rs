//! Sharded runs: a run traced as N shards on N machines, each a map of its own that holds
//! the parts `p` with `p % N == K`, and `merge`, which links their part files into one map
//! and sums their detector grids exactly as one machine would have.
//!
//! Why the sums come out equal to the bit: one machine adds each part's detector grid into
//! the run's grid in part order, starting from zeros. A shard saves each of its parts' grids
//! as they were (`detector_parts/part-RRRR-IIIIII.parquet`, the touched cells only), and the
//! merge adds them in the same part order into the same zeros, so every cell sees the same
//! sequence of f64 additions. The detector results are then written by the same function
//! ([`results_batch`]) with the same cell areas, which the shards record in their run.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use arrow_array::builder::{Float64Builder, UInt16Builder, UInt32Builder, UInt64Builder};
use arrow_array::{
    Array, ArrayRef, Float64Array, RecordBatch, UInt16Array, UInt32Array, UInt64Array,
};
use arrow_schema::{DataType, Field, Schema, SchemaRef};

use crate::error::{Error, Result};
use crate::files::{DETECTOR_RESULTS_DIR, parse_part_file_name, part_file_name};
use crate::manifest::Manifest;
pub use crate::manifest::ShardInfo;
use crate::schema::{Table, detector_results_schema};
use crate::store::{self, list_names};

/// Directory of a shard's per-part detector grids.
pub const DETECTOR_PARTS_DIR: &str = "detector_parts";

/// The run parameter holding each detector's cell area in m^2, as the tracer computed it.
pub const CELL_AREAS_PARAM: &str = "detector_cell_area_m2";

/// One touched cell of a part's detector grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PartCell {
    pub detector: u16,
    /// `cell_y * nx + cell_x`.
    pub cell: u32,
    pub channel: u16,
    pub flux: f64,
    pub flux_sq: f64,
    pub hits: u64,
}

fn part_cells_schema() -> SchemaRef {
    Arc::new(Schema::new(vec![
        Field::new("detector", DataType::UInt16, false),
        Field::new("cell", DataType::UInt32, false),
        Field::new("channel", DataType::UInt16, false),
        Field::new("flux", DataType::Float64, false),
        Field::new("flux_sq", DataType::Float64, false),
        Field::new("hits", DataType::UInt64, false),
    ]))
}

/// Writes part `part` of run `run`'s detector cells under `root`, atomically (written to
/// a temporary name, synced, renamed).
pub fn write_part_cells(root: &Path, run: u32, part: u32, cells: &[PartCell]) -> Result<()> {
    let dir = root.join(DETECTOR_PARTS_DIR);
    std::fs::create_dir_all(&dir).map_err(|e| Error::io(&dir, e))?;
    let mut d = UInt16Builder::new();
    let mut c = UInt32Builder::new();
    let mut k = UInt16Builder::new();
    let (mut f, mut f2) = (Float64Builder::new(), Float64Builder::new());
    let mut h = UInt64Builder::new();
    for x in cells {
        d.append_value(x.detector);
        c.append_value(x.cell);
        k.append_value(x.channel);
        f.append_value(x.flux);
        f2.append_value(x.flux_sq);
        h.append_value(x.hits);
    }
    let cols: Vec<ArrayRef> = vec![
        Arc::new(d.finish()),
        Arc::new(c.finish()),
        Arc::new(k.finish()),
        Arc::new(f.finish()),
        Arc::new(f2.finish()),
        Arc::new(h.finish()),
    ];
    let name = part_file_name(run, part);
    let tmp = dir.join(crate::files::tmp_name(&name));
    let batch = RecordBatch::try_new(part_cells_schema(), cols)
        .map_err(|e| Error::corrupt(&tmp, e.to_string()))?;
    crate::writer::write_table_file(
        &tmp,
        &batch,
        crate::schema::table_properties("detector_parts"),
    )?;
    let path = dir.join(name);
    std::fs::rename(&tmp, &path).map_err(|e| Error::io(&path, e))?;
    crate::files::sync_dir(&dir)
}

/// Reads a part's detector cells.
pub fn read_part_cells(path: &Path) -> Result<Vec<PartCell>> {
    let file = store::open(path)?;
    let mut out = Vec::new();
    for b in crate::page::read_small_table(path, file)? {
        let col = |i: usize| b.column(i).clone();
        let bad = || Error::corrupt(path, "unexpected detector part schema".to_string());
        let (d, c, k) = (col(0), col(1), col(2));
        let (f, f2, h) = (col(3), col(4), col(5));
        let d = d.as_any().downcast_ref::<UInt16Array>().ok_or_else(bad)?;
        let c = c.as_any().downcast_ref::<UInt32Array>().ok_or_else(bad)?;
        let k = k.as_any().downcast_ref::<UInt16Array>().ok_or_else(bad)?;
        let f = f.as_any().downcast_ref::<Float64Array>().ok_or_else(bad)?;
        let f2 = f2.as_any().downcast_ref::<Float64Array>().ok_or_else(bad)?;
        let h = h.as_any().downcast_ref::<UInt64Array>().ok_or_else(bad)?;
        for i in 0..b.num_rows() {
            out.push(PartCell {
                detector: d.value(i),
                cell: c.value(i),
                channel: k.value(i),
                flux: f.value(i),
                flux_sq: f2.value(i),
                hits: h.value(i),
            });
        }
    }
    Ok(out)
}

/// One detector's sums, `[cell_y][cell_x][channel]`.
#[derive(Debug, Clone, Copy)]
pub struct GridRef<'a> {
    pub resolution: [u16; 2],
    pub flux: &'a [f64],
    pub flux_sq: &'a [f64],
    pub hits: &'a [u64],
}

/// The detector results rows of one run (schema [`detector_results_schema`]): per cell and
/// channel its flux and flux squared times `scale` (and `scale^2`), hits, and irradiance
/// `flux * scale / cell_area`. The tracer and [`merge`] both write through this function.
pub fn results_batch(
    grids: &[GridRef<'_>],
    channels: usize,
    cell_areas_m2: &[f64],
    run: u32,
    scale: f64,
) -> Result<RecordBatch> {
    let mut runs = UInt32Builder::new();
    let mut det = UInt16Builder::new();
    let (mut cx, mut cy, mut ch) = (
        UInt16Builder::new(),
        UInt16Builder::new(),
        UInt16Builder::new(),
    );
    let (mut flux, mut flux_sq, mut irr) = (
        Float64Builder::new(),
        Float64Builder::new(),
        Float64Builder::new(),
    );
    let mut hits = UInt64Builder::new();
    for (di, (g, &cell_area_m2)) in grids.iter().zip(cell_areas_m2).enumerate() {
        let [nx, ny] = g.resolution;
        for y in 0..ny {
            for x in 0..nx {
                for k in 0..channels {
                    let i = (usize::from(y) * usize::from(nx) + usize::from(x)) * channels + k;
                    runs.append_value(run);
                    det.append_value(di as u16);
                    cx.append_value(x);
                    cy.append_value(y);
                    ch.append_value(k as u16);
                    flux.append_value(g.flux[i] * scale);
                    flux_sq.append_value(g.flux_sq[i] * scale * scale);
                    hits.append_value(g.hits[i]);
                    irr.append_value(g.flux[i] * scale / cell_area_m2);
                }
            }
        }
    }
    let cols: Vec<ArrayRef> = vec![
        Arc::new(runs.finish()),
        Arc::new(det.finish()),
        Arc::new(cx.finish()),
        Arc::new(cy.finish()),
        Arc::new(ch.finish()),
        Arc::new(flux.finish()),
        Arc::new(flux_sq.finish()),
        Arc::new(hits.finish()),
        Arc::new(irr.finish()),
    ];
    RecordBatch::try_new(detector_results_schema(), cols).map_err(|e| Error::InvalidInput {
        detail: format!("internal: detector results batch: {e}"),
    })
}

/// What [`merge`] did.
#[derive(Debug, Clone, PartialEq)]
pub struct MergeSummary {
    pub shards: u32,
    pub parts: u64,
    /// Files linked (or copied across file systems) into the merged map.
    pub files: u64,
    pub rays_traced: u64,
}

fn invalid(detail: String) -> Error {
    Error::InvalidInput { detail }
}

/// The first difference between two shards' runs and scenes, in words.
fn difference(a: &Manifest, b: &Manifest) -> Option<String> {
    let (ra, rb) = (&a.runs[0], &b.runs[0]);
    if a.scene != b.scene {
        let what = if a.scene.name != b.scene.name {
            format!("scene `{}` against `{}`", a.scene.name, b.scene.name)
        } else if a.scene.objects != b.scene.objects {
            "the scene's objects".to_owned()
        } else if a.scene.media != b.scene.media {
            "the scene's media".to_owned()
        } else if a.scene.sources != b.scene.sources {
            "the scene's sources".to_owned()
        } else if a.scene.detectors != b.scene.detectors {
            "the scene's detectors".to_owned()
        } else {
            "the scene".to_owned()
        };
        return Some(format!("they trace different scenes ({what} differ)"));
    }
    let pairs: [(&str, String, String); 7] = [
        ("seed", ra.seed.to_string(), rb.seed.to_string()),
        (
            "ray count",
            ra.rays_requested.to_string(),
            rb.rays_requested.to_string(),
        ),
        (
            "saved rays",
            ra.save_limit.to_string(),
            rb.save_limit.to_string(),
        ),
        (
            "chunk size",
            ra.chunk_rays.to_string(),
            rb.chunk_rays.to_string(),
        ),
        (
            "chunks per part",
            ra.part_chunks.to_string(),
            rb.part_chunks.to_string(),
        ),
        (
            "colour",
            format!("{:?}", ra.colour),
            format!("{:?}", rb.colour),
        ),
        (
            "shard count",
            ra.shard.map_or(0, |s| s.count).to_string(),
            rb.shard.map_or(0, |s| s.count).to_string(),
        ),
    ];
    for (what, x, y) in pairs {
        if x != y {
            return Some(format!("{what} {x} against {y}"));
        }
    }
    if (&ra.sources, &ra.objects, &ra.detectors) != (&rb.sources, &rb.objects, &rb.detectors) {
        return Some("the simulation's choice of sources, objects or detectors".to_owned());
    }
    None
}

/// A part as a merge has taken it in: where its grid came from, the grid's cells, and how
/// many of its files were linked.
type MergedPart = (PathBuf, Vec<PartCell>, u64);

/// Merges the shards of one run (`raymap trace --shard K/N`, every K from 0 to N - 1) into
/// the new map `out`: their part files linked in, their detector grids summed in part
/// order, the manifest of the whole run. The shards stay as they are. Refused, naming the
/// difference, when the shards do not belong to the same run, one is missing, repeated or
/// interrupted.
pub fn merge(shards: &[PathBuf], out: &Path) -> Result<MergeSummary> {
    let remote_out = store::is_remote(out);
    let involves_store = remote_out || shards.iter().any(|s| store::is_remote(s));
    let taken = if remote_out {
        store::exists(&out.join(crate::manifest::MANIFEST_FILE))?
    } else {
        out.exists()
    };
    if taken {
        return Err(Error::AlreadyExists {
            path: out.to_path_buf(),
        });
    }
    let mut manifests = Vec::new();
    for s in shards {
        let m = Manifest::read(s)?;
        let Some(run) = m.runs.first() else {
            return Err(invalid(format!("{}: the map has no run", s.display())));
        };
        if m.runs.len() != 1 {
            return Err(invalid(format!(
                "{}: a shard holds one run; this map has {}",
                s.display(),
                m.runs.len()
            )));
        }
        let Some(info) = run.shard else {
            return Err(invalid(format!(
                "{}: not a shard (traced without --shard K/N)",
                s.display()
            )));
        };
        if !run.complete {
            return Err(invalid(format!(
                "{}: shard {} of {} was interrupted: trace it again (`raymap trace ... --shard {}/{}`) and merge",
                s.display(),
                info.index,
                info.count,
                info.index,
                info.count
            )));
        }
        manifests.push((s.clone(), info, m));
    }
    let Some((first_path, first_info, first)) = manifests.first().cloned() else {
        return Err(invalid("no shards to merge".into()));
    };
    for (p, _, m) in &manifests[1..] {
        if let Some(d) = difference(&first, m) {
            return Err(invalid(format!(
                "{} and {} are not shards of the same run: {d}",
                first_path.display(),
                p.display()
            )));
        }
    }
    let count = first_info.count;
    let mut by_index: Vec<Option<&PathBuf>> = vec![None; count as usize];
    for (p, info, _) in &manifests {
        match by_index.get_mut(info.index as usize) {
            Some(slot @ None) => *slot = Some(p),
            Some(Some(other)) => {
                return Err(invalid(format!(
                    "{} and {} are both shard {} of {count}",
                    other.display(),
                    p.display(),
                    info.index
                )));
            }
            None => {
                return Err(invalid(format!(
                    "{}: shard {} of {count} is out of range",
                    p.display(),
                    info.index
                )));
            }
        }
    }
    if let Some(k) = by_index.iter().position(Option::is_none) {
        return Err(invalid(format!(
            "shard {k} of {count} is missing (given: {})",
            manifests
                .iter()
                .map(|(_, i, _)| i.index.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        )));
    }
    let run = first.runs[0].clone();
    let chunks = run.rays_requested.div_ceil(u64::from(run.chunk_rays));
    let parts = chunks.div_ceil(u64::from(run.part_chunks));
    let cell_areas: Vec<f64> = run
        .params
        .get(CELL_AREAS_PARAM)
        .and_then(|v| v.as_array())
        .map(|a| a.iter().filter_map(|x| x.as_f64()).collect())
        .unwrap_or_default();
    let channels = run.colour.channels();
    if cell_areas.len() != first.scene.detectors.len() {
        return Err(invalid(format!(
            "{}: the run does not record its detectors' cell areas",
            first_path.display()
        )));
    }

    let mut dirs: Vec<&str> = Table::ALL
        .iter()
        .chain(&Table::OPTIONAL)
        .map(|t| t.name())
        .collect();
    dirs.push(crate::paths::PATHS_DIR);
    dirs.push(crate::paths::PATH_FLUX_DIR);
    // Each shard's files, listed once (an object store answers a listing for a thousand
    // objects, where asking for each would take a request apiece).
    let mut present = std::collections::HashSet::new();
    for (path, _, _) in &manifests {
        for d in dirs.iter().chain([&DETECTOR_PARTS_DIR]) {
            let dir = path.join(d);
            for name in list_names(&dir)? {
                present.insert(dir.join(name));
            }
        }
    }
    // Files of parts a shard should not hold would be silently dropped: refuse instead.
    for (path, info, _) in &manifests {
        for name in list_names(&path.join(Table::Rays.name()))? {
            if let Some((_, p)) = parse_part_file_name(&name)
                && (!info.holds(u64::from(p)) || u64::from(p) >= parts)
            {
                return Err(invalid(format!(
                    "{}: part {p} does not belong to shard {} of {count}",
                    path.display(),
                    info.index
                )));
            }
        }
    }
    // Build under a temporary name; the manifest is written last and the directory renamed
    // into place, so an interrupted merge leaves no map that looks whole. Into an object
    // store the part files are copied in place (there is no rename), the detector results
    // and the manifest are written here first and put last: objects without a manifest are
    // not a map, and a merge run again replaces them.
    let parent = out
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = out
        .file_name()
        .map_or_else(|| "map".into(), |n| n.to_string_lossy().into_owned());
    let tmp = if remote_out {
        std::env::temp_dir().join(format!(".raymap-merge-{}-{name}", std::process::id()))
    } else {
        parent.join(format!(".{name}.merging"))
    };
    if tmp.exists() {
        std::fs::remove_dir_all(&tmp).map_err(|e| Error::io(&tmp, e))?;
    }
    let dest = if remote_out { out } else { tmp.as_path() };
    let mut rays_traced = 0u64;
    for (_, _, m) in &manifests {
        rays_traced += m.runs[0].rays_traced.unwrap_or(0);
    }
    // Everything but the rename, into `tmp`; on any failure `tmp` is removed.
    let build = |tmp: &Path| -> Result<u64> {
        let mut files = 0u64;
        for d in dirs.iter().chain([DETECTOR_RESULTS_DIR].iter()) {
            let p = tmp.join(d);
            std::fs::create_dir_all(&p).map_err(|e| Error::io(&p, e))?;
        }
        let mut grids: Vec<(Vec<f64>, Vec<f64>, Vec<u64>)> = first
            .scene
            .detectors
            .iter()
            .map(|d| {
                let n = usize::from(d.resolution[0]) * usize::from(d.resolution[1]) * channels;
                (vec![0.0; n], vec![0.0; n], vec![0; n])
            })
            .collect();
        // One part: its grid's cells read and its files linked (copied, in a store).
        let one_part = |p: u64| -> Result<Option<MergedPart>> {
            let k = (p % u64::from(count)) as usize;
            let Some(shard) = by_index[k] else {
                return Ok(None);
            };
            let part_name = part_file_name(run.run, p as u32);
            let cells_path = shard.join(DETECTOR_PARTS_DIR).join(&part_name);
            if !present.contains(&cells_path) {
                return Err(invalid(format!(
                    "{}: part {p} has no detector grid ({} is missing): the shard is incomplete; trace it again",
                    shard.display(),
                    cells_path.display()
                )));
            }
            let cells = read_part_cells(&cells_path)?;
            let mut linked = 0;
            for d in &dirs {
                let from = shard.join(d).join(&part_name);
                if present.contains(&from) {
                    store::link(&from, &dest.join(d).join(&part_name))?;
                    linked += 1;
                }
            }
            Ok(Some((cells_path, cells, linked)))
        };
        // Where a store is involved every read and copy is a request: parts go side by
        // side, and their grids are still added in part order, as one machine adds them.
        store::in_windows(
            parts as usize,
            involves_store,
            |p| one_part(p as u64),
            |done| {
                let Some((cells_path, cells, linked)) = done else {
                    return Ok(());
                };
                for c in cells {
                    let Some(g) = grids.get_mut(usize::from(c.detector)) else {
                        return Err(Error::corrupt(
                            &cells_path,
                            format!("detector {} out of range", c.detector),
                        ));
                    };
                    let i = c.cell as usize * channels + usize::from(c.channel);
                    if i >= g.0.len() {
                        return Err(Error::corrupt(
                            &cells_path,
                            format!("cell {} out of range", c.cell),
                        ));
                    }
                    g.0[i] += c.flux;
                    g.1[i] += c.flux_sq;
                    g.2[i] += c.hits;
                }
                files += linked;
                Ok(())
            },
        )?;
        let geometry = first_path.join(crate::geometry::GEOMETRY_FILE);
        if store::exists(&geometry)? {
            store::link(&geometry, &dest.join(crate::geometry::GEOMETRY_FILE))?;
            files += 1;
        }
        let refs: Vec<GridRef> = first
            .scene
            .detectors
            .iter()
            .zip(&grids)
            .map(|(d, g)| GridRef {
                resolution: d.resolution,
                flux: &g.0,
                flux_sq: &g.1,
                hits: &g.2,
            })
            .collect();
        let scale = if rays_traced > 0 {
            run.rays_requested as f64 / rays_traced as f64
        } else {
            0.0
        };
        let batch = results_batch(&refs, channels, &cell_areas, run.run, scale)?;
        crate::writer::write_detector_results_file(tmp, run.run, &batch)?;
        let mut merged = first.clone();
        let r = &mut merged.runs[0];
        r.shard = None;
        r.rays_traced = Some(rays_traced);
        r.complete = true;
        r.params.remove(CELL_AREAS_PARAM);
        let seconds: f64 = manifests
            .iter()
            .filter_map(|(_, _, m)| m.runs[0].params.get("seconds").and_then(|v| v.as_f64()))
            .sum();
        let threads: u64 = manifests
            .iter()
            .filter_map(|(_, _, m)| m.runs[0].params.get("threads").and_then(|v| v.as_u64()))
            .sum();
        r.params
            .insert("seconds".into(), serde_json::json!(seconds));
        r.params
            .insert("threads".into(), serde_json::json!(threads));
        r.params
            .insert("merged_shards".into(), serde_json::json!(count));
        merged.write(tmp)?;
        if remote_out {
            let results = Path::new(DETECTOR_RESULTS_DIR);
            for name in list_names(&tmp.join(results))? {
                store::link(
                    &tmp.join(results).join(&name),
                    &out.join(results).join(&name),
                )?;
            }
            let manifest = crate::manifest::MANIFEST_FILE;
            store::link(&tmp.join(manifest), &out.join(manifest))?;
        }
        Ok(files)
    };
    let built = build(&tmp);
    if remote_out || built.is_err() {
        let _ = std::fs::remove_dir_all(&tmp);
    }
    let files = built?;
    if !remote_out {
        std::fs::rename(&tmp, out).map_err(|e| Error::io(out, e))?;
        crate::files::sync_dir(parent)?;
    }
    Ok(MergeSummary {
        shards: count,
        parts,
        files,
        rays_traced,
    })
}
