//! A criterion's count and its flux onto every detector from the path index alone (format
//! 1.3 and 1.7), where the index decides the whole tree: the count is the sum of the
//! selected paths' ray counts, the flux the sum of their rows in the parts' path flux tables
//! (each path's saved hits, summed at trace time), so no ray, segment or hit is read for the
//! rays that have a path key. Rays without one (past a part's cap, in parts written before
//! 1.3) are decided ray by ray and their own hits summed, as before.
//!
//! The viewer's live line asks this of every criterion typed; `raymap paths` ranks paths
//! by the same sums.

use std::collections::HashMap;

use crate::compile::compile_within;
use crate::criteria::Node;
use crate::error::{Error, Result};
use crate::evaluate::SelectedPaths;
use crate::select::{Selector, ray_ids};
use crate::tables::IndexCoverage;
use arrow_array::cast::AsArray;
use arrow_array::types::{Float32Type, UInt16Type, UInt64Type};
use datafusion::parquet::arrow::ProjectionMask;
use datafusion::parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use raymap_format::detector::SelectedTotal;
use raymap_format::reader::NO_KEY;
use raymap_format::{RayMap, Table};

/// What the path index answers for a criterion.
#[derive(Debug, Clone)]
pub struct PathAnswer {
    /// Rays selected.
    pub rays: u64,
    /// Unique paths selected (of the parts' tables).
    pub paths: u64,
    /// Rays without a path key, decided one by one; of them, how many are selected.
    pub unindexed_rays: u64,
    pub unindexed_selected: u64,
    /// Per detector of the dictionary, in its order: the selected rays' flux there (W) and
    /// its standard error (W), as an estimate over every traced ray (the scale of
    /// `detector --where`). `None` where it was not asked for, or where a part with a path
    /// table has no path flux table (written before 1.7): then the hits must be read.
    pub flux: Option<Vec<(f64, f64)>>,
}

impl PathAnswer {
    /// How the answer was made, for `--explain` and the API.
    pub fn explain(&self) -> String {
        let flux = match self.flux {
            Some(_) => "flux from the path flux tables",
            None => "no flux",
        };
        format!(
            "path index: the whole tree decided once per unique path ({} paths selected), {flux}; {} rays without a path key decided from segments ({} selected)",
            self.paths, self.unindexed_rays, self.unindexed_selected
        )
    }
}

/// Whether the path index decides `node` whole for every ray with a path key, whatever the
/// rays hold (each path's rays are then all selected or none): every leaf a function of the
/// path, detector leaves not (they may be settled per path by the rays' hits: [`answer`]).
pub fn decides_per_path(selector: &Selector, node: &Node) -> bool {
    selector.tables().plan != crate::tables::CriterionPlan::Joins
        && crate::evaluate::PerRaySelection::for_indexed_rays(node, selector.tables(), false)
            .is_some()
}

/// Whether [`answer`] may answer `node` (without running it): the index decides the whole
/// tree (detector leaves without a region included, where the path flux tables settle them
/// path by path, which only running it tells), and the chunks with rays without a path key
/// hold at most half the map's rays.
pub fn applies(selector: &Selector, node: &Node) -> bool {
    selector.tables().plan != crate::tables::CriterionPlan::Joins
        && crate::evaluate::PerRaySelection::for_indexed_rays(node, selector.tables(), true)
            .is_some()
        && selector
            .tables()
            .index
            .as_ref()
            .is_some_and(|c| c.spares_most())
}

/// The whole count of `node`: from the path index where [`answer`] gives it (and kept in
/// the selector, so that a second count of the tree is free), else [`Selector::count`].
pub fn count(selector: &Selector, node: &Node) -> Result<u64> {
    if let Some(n) = selector.known_count(node) {
        return Ok(n);
    }
    if let Some(a) = answer(selector, node, false)? {
        selector.keep_count(node, a.rays);
        return Ok(a.rays);
    }
    selector.count(node, None)
}

/// The count of `node` (and with `flux`, its flux onto every detector) from the path index,
/// or `None` where the index does not decide the whole tree (a detector leaf whose hits
/// differ between the rays of a path included), or where the rays without a path key are
/// so many (their chunks more than half the map) that reading every ray costs no more.
pub fn answer(selector: &Selector, node: &Node, flux: bool) -> Result<Option<PathAnswer>> {
    let Some(cover) = selector
        .tables()
        .index
        .clone()
        .filter(|_| applies(selector, node))
    else {
        return Ok(None);
    };
    let Some(selected) = selector
        .selected_paths(node, true)?
        .filter(|s| s.undecided == 0)
    else {
        return Ok(None);
    };
    let map = selector.map();
    // The rays without a key: their chunks' rays are decided ray by ray, and of those, the
    // ones the path tables do not already count are kept.
    let mut unindexed: Vec<u64> = Vec::new();
    let mut unindexed_rays = 0u64;
    if !cover.unindexed.is_empty() {
        let plan = compile_within(node, selector.tables(), &cover.unindexed)?;
        let ids = ray_ids(&selector.collect(plan)?);
        for part in map.parts() {
            let Some((lo, hi)) = part.ray_span() else {
                continue;
            };
            if !cover.unindexed.iter().any(|&(a, b)| a <= hi && lo <= b) {
                continue;
            }
            let keys = part.path_keys()?;
            unindexed_rays += keys.keys.iter().filter(|&&k| k == NO_KEY).count() as u64;
            let from = ids.partition_point(|&id| id < lo);
            for &id in ids[from..].iter().take_while(|&&id| id <= hi) {
                if keys.position(id).is_some_and(|i| keys.keys[i] == NO_KEY) {
                    unindexed.push(id);
                }
            }
        }
    }
    let flux = if flux && cover.has_path_flux() {
        Some(flux_of(map, &cover, &selected, &unindexed)?)
    } else {
        None
    };
    Ok(Some(PathAnswer {
        rays: selected.rays() + unindexed.len() as u64,
        paths: selected.paths(),
        unindexed_rays,
        unindexed_selected: unindexed.len() as u64,
        flux,
    }))
}

/// Per detector: the flux of the selected paths' rows in the path flux tables and of the
/// selected rays without a key (`unindexed`, ascending) from their hits, with the standard
/// error. Parts are summed in part order, so the sums do not depend on the thread count.
fn flux_of(
    map: &RayMap,
    cover: &IndexCoverage,
    selected: &SelectedPaths,
    unindexed: &[u64],
) -> Result<Vec<(f64, f64)>> {
    let detectors = map.manifest().scene.detectors.len();
    let mut totals: Vec<SelectedTotal> = (0..detectors)
        .map(|_| SelectedTotal::new(map.manifest()))
        .collect();
    let tables = cover.path_flux()?;
    for (part, rows) in cover.parts.iter().zip(tables.iter()) {
        let Some((first, last)) = part.ray_span() else {
            continue;
        };
        for r in rows.iter().filter(|r| selected.contains(r.key)) {
            if let Some(t) = totals.get_mut(usize::from(r.sums.detector)) {
                t.add(first, r.sums.flux, r.sums.flux_sq);
            }
        }
        let from = unindexed.partition_point(|&id| id < first);
        let mine: Vec<u64> = unindexed[from..]
            .iter()
            .take_while(|&&id| id <= last)
            .copied()
            .collect();
        if !mine.is_empty() {
            for (id, det, w) in part_hits(part, &mine)? {
                if let Some(t) = totals.get_mut(usize::from(det)) {
                    t.add(id, w, w * w);
                }
            }
        }
    }
    Ok(totals.iter().map(SelectedTotal::finish).collect())
}

/// The hits of the rays `ids` (ascending) of one part: ray, detector, flux.
fn part_hits(part: &raymap_format::Part, ids: &[u64]) -> Result<Vec<(u64, u16, f64)>> {
    let path = &part.file(Table::Hits).path;
    let io = |e: std::io::Error| Error::Io {
        path: path.clone(),
        source: e,
    };
    let pq = |e: datafusion::parquet::errors::ParquetError| io(std::io::Error::other(e));
    let file = raymap_format::store::open(path)?;
    let builder = ParquetRecordBatchReaderBuilder::try_new(file).map_err(pq)?;
    // Only the row groups that hold the wanted rays.
    let groups: Vec<usize> = part
        .file(Table::Hits)
        .row_groups
        .iter()
        .enumerate()
        .filter(|(_, g)| {
            let at = ids.partition_point(|&id| id < g.first_ray);
            ids.get(at).is_some_and(|&id| id <= g.last_ray)
        })
        .map(|(i, _)| i)
        .collect();
    let mask = ProjectionMask::columns(builder.parquet_schema(), ["ray_id", "detector", "flux"]);
    let mut out = Vec::new();
    let reader = builder
        .with_row_groups(groups)
        .with_projection(mask)
        .build()
        .map_err(pq)?;
    for b in reader {
        let b = b.map_err(|e| io(std::io::Error::other(e)))?;
        let id = b.column(0).as_primitive::<UInt64Type>();
        let d = b.column(1).as_primitive::<UInt16Type>();
        let f = b.column(2).as_primitive::<Float32Type>();
        for i in 0..b.num_rows() {
            if ids.binary_search(&id.value(i)).is_ok() {
                out.push((id.value(i), d.value(i), f64::from(f.value(i))));
            }
        }
    }
    Ok(out)
}

/// Per path key: its rays' flux onto detector `det` (unscaled sums of the saved hits' `w`),
/// for `raymap paths`. `None` without a path index, or where a part with a path table lacks
/// its path flux table.
pub fn path_flux_by_key(selector: &Selector, det: u16) -> Result<Option<HashMap<u64, f64>>> {
    let Some(cover) = selector
        .tables()
        .index
        .as_ref()
        .filter(|c| c.has_path_flux())
    else {
        return Ok(None);
    };
    let mut out = HashMap::new();
    for r in cover.path_flux()?.iter().flatten() {
        if r.sums.detector == det {
            *out.entry(r.key).or_insert(0.0) += r.sums.flux;
        }
    }
    Ok(Some(out))
}
