//! The selected rays grouped by their sequence of (events, object, face): the light paths,
//! the most important first, each with a criterion that selects exactly its rays, as
//! stray-light tools list ray paths. `raymap paths` prints them; the server serves them.

use std::collections::HashMap;

use crate::criteria::Node;
use crate::error::{Error, Result};
use crate::rays::for_each_selected;
use crate::select::Selector;
use arrow_array::cast::AsArray;
use arrow_array::types::{Float32Type, UInt16Type, UInt64Type};
use datafusion::parquet::arrow::ProjectionMask;
use datafusion::parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use raymap_format::detector::{SavedSample, detector_grid};
use raymap_format::{RayMap, RayRecord, Table, event_names};

/// One vertex of a path: event bits, object, face.
type Step = (u32, Option<u16>, Option<u16>);

#[derive(Debug, Default, Clone, Copy)]
struct Tally {
    rays: u64,
    /// Flux onto the detector, as an estimate over every traced ray (W).
    detector_w: f64,
}

/// What to list.
#[derive(Debug, Clone, Default)]
pub struct PathQuery<'a> {
    /// Only the rays of this (bound) criterion; all saved rays when `None`.
    pub criterion: Option<&'a Node>,
    /// How many paths to list.
    pub top: usize,
    /// Rank by flux onto this detector (default: the scene's only detector, else the first
    /// detector the criterion asks rays to reach; with none of these, by ray count).
    pub detector: Option<&'a str>,
    /// Rebuild every selected ray instead of reading the path index (the reference the
    /// index is tested against).
    pub decode: bool,
}

/// One listed path.
#[derive(Debug, Clone, serde::Serialize)]
pub struct PathRow {
    /// Selected rays that follow it.
    pub rays: u64,
    /// Their flux onto the detector, as an estimate over every traced ray (W).
    pub detector_flux_w: Option<f64>,
    /// That flux as a share of the detector's accumulated flux.
    pub detector_share: Option<f64>,
    pub vertices: usize,
    /// The criterion that selects exactly these rays.
    pub criterion: String,
}

/// Why a path table ranks by its detector (or by ray count).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum DetectorChosen {
    /// `--detector` (the API's `detector`) named it.
    #[serde(rename = "given")]
    Given,
    /// The scene has one.
    #[serde(rename = "only detector")]
    OnlyDetector,
    /// The first the criterion asks rays to reach.
    #[serde(rename = "named by the criterion")]
    NamedByTheCriterion,
    /// Several, none of them named: by ray count.
    #[serde(rename = "none chosen")]
    NoneChosen,
    /// The scene has none: by ray count.
    #[serde(rename = "no detector")]
    NoDetector,
}

/// Where a path table's flux comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum FluxFrom {
    /// The parts' path flux tables (format 1.7): no hit is read for the indexed rays.
    #[serde(rename = "path flux tables")]
    PathFluxTables,
    /// The saved hits of the selected rays.
    #[serde(rename = "hits")]
    Hits,
    /// No detector: ranked by ray count.
    #[serde(rename = "no detector")]
    NoDetector,
}

/// The path table of a selection.
#[derive(Debug, Clone, serde::Serialize)]
pub struct PathList {
    pub detector: Option<String>,
    /// Why that detector (or why none).
    pub detector_chosen: DetectorChosen,
    /// Where the flux came from.
    pub flux_from: FluxFrom,
    /// The detector's accumulated flux, the whole that shares are of (W).
    pub detector_flux_w: f64,
    pub selected_rays: u64,
    pub distinct_paths: usize,
    pub paths: Vec<PathRow>,
}

/// The selected rays' paths, ranked by flux onto the detector, then by ray count.
pub fn path_list(selector: &Selector, q: &PathQuery<'_>) -> Result<PathList> {
    let manifest = selector.map().manifest();
    let dict = &manifest.scene;
    let named = q
        .criterion
        .and_then(|c| c.detectors_reached().first().copied())
        .and_then(|d| dict.detectors.get(usize::from(d)));
    let (detector, detector_chosen) = match (q.detector, named) {
        (Some(name), _) => (Some(name.to_string()), DetectorChosen::Given),
        _ if dict.detectors.len() == 1 => (
            Some(dict.detectors[0].name.clone()),
            DetectorChosen::OnlyDetector,
        ),
        (None, Some(d)) => (Some(d.name.clone()), DetectorChosen::NamedByTheCriterion),
        (None, None) if dict.detectors.is_empty() => (None, DetectorChosen::NoDetector),
        (None, None) => (None, DetectorChosen::NoneChosen),
    };
    // The detector's accumulated flux: the whole the shares are of. Also checks the name.
    let (det_id, det_total) = match &detector {
        Some(name) => {
            let g = detector_grid(selector.map(), name)?;
            let id = dict.detectors.iter().position(|d| &d.name == name);
            (id.map(|i| i as u16), g.totals().flux_w)
        }
        None => (None, 0.0),
    };
    // Saved hits scaled to an estimate over every traced ray, as `detector --where` does.
    let sample = SavedSample::new(manifest);
    // Flux from the path flux tables (1.7) where every listed path's rays are all selected
    // or none (no criterion, or one the index decides per path); else from `hits`.
    let whole_paths = match q.criterion {
        None => true,
        Some(node) => crate::on_paths::decides_per_path(selector, node),
    };
    let path_flux = match det_id {
        Some(d) if whole_paths && !q.decode => crate::on_paths::path_flux_by_key(selector, d)?,
        _ => None,
    };
    let flux_from = match (&detector, &path_flux) {
        (None, _) => FluxFrom::NoDetector,
        (Some(_), Some(_)) => FluxFrom::PathFluxTables,
        (Some(_), None) => FluxFrom::Hits,
    };
    let (groups, selected) = if q.decode {
        tally_by_decoding(selector, q.criterion, det_id, &sample)?
    } else {
        tally_from_index(selector, q.criterion, det_id, &sample, path_flux.as_ref())?
    };
    let mut list: Vec<(Vec<Step>, Tally)> = groups.into_iter().collect();
    list.sort_by(|x, y| {
        y.1.detector_w
            .total_cmp(&x.1.detector_w)
            .then(y.1.rays.cmp(&x.1.rays))
            .then(x.0.cmp(&y.0))
    });
    let distinct = list.len();
    list.truncate(q.top);
    let criterion_of = |steps: &[Step]| -> String {
        let named: Vec<(Vec<&str>, Option<&str>, Option<&str>)> = steps
            .iter()
            .map(|&(events, object, face)| {
                let o = object.and_then(|o| dict.objects.get(usize::from(o)));
                let f = o.zip(face).and_then(|(o, f)| o.faces.get(usize::from(f)));
                (
                    event_names(events),
                    o.map(|o| o.name.as_str()),
                    f.map(|f| f.name.as_str()),
                )
            })
            .collect();
        crate::criteria::path_text(&named)
    };
    let paths = list
        .iter()
        .map(|(steps, t)| PathRow {
            rays: t.rays,
            detector_flux_w: detector.as_ref().map(|_| t.detector_w),
            detector_share: (det_total > 0.0).then(|| t.detector_w / det_total),
            vertices: steps.len(),
            criterion: criterion_of(steps),
        })
        .collect();
    Ok(PathList {
        detector,
        detector_chosen,
        flux_from,
        detector_flux_w: det_total,
        selected_rays: selected,
        distinct_paths: distinct,
        paths,
    })
}

/// Per path, the selected rays and their flux onto detector `det` (scaled by `sample`).
type Groups = HashMap<Vec<Step>, Tally>;

fn add_ray(groups: &mut Groups, ray: &RayRecord, det: Option<u16>, sample: &SavedSample) {
    let key: Vec<Step> = ray
        .vertices
        .iter()
        .map(|v| (v.events, v.object, v.face))
        .collect();
    let t = groups.entry(key).or_default();
    t.rays += 1;
    if let Some(d) = det {
        let f: f64 = ray
            .hits
            .iter()
            .filter(|h| h.detector == d)
            .map(|h| f64::from(h.flux))
            .sum();
        t.detector_w += f * sample.weight(ray.id);
    }
}

/// Every selected ray rebuilt from `segments` and `hits` and grouped by its steps.
fn tally_by_decoding(
    selector: &Selector,
    criterion: Option<&Node>,
    det: Option<u16>,
    sample: &SavedSample,
) -> Result<(Groups, u64)> {
    let mut groups = Groups::new();
    let mut selected = 0u64;
    for_each_selected(selector, criterion, None, |ray: &RayRecord| -> Result<()> {
        add_ray(&mut groups, ray, det, sample);
        selected += 1;
        Ok(())
    })?;
    Ok((groups, selected))
}

/// The same tally from the path index (format 1.3): per part, the path table gives each
/// key's steps, `rays.path` each ray's key and `hits` its flux, so no ray is rebuilt. Rays
/// without a key (past a part's cap, or in parts written before 1.3) are rebuilt as in
/// [`tally_by_decoding`], chunk by chunk. Parts are tallied on one thread per core and
/// merged in part order, so the sums do not depend on the thread count.
fn tally_from_index(
    selector: &Selector,
    criterion: Option<&Node>,
    det: Option<u16>,
    sample: &SavedSample,
    path_flux: Option<&HashMap<u64, f64>>,
) -> Result<(Groups, u64)> {
    let map = selector.map();
    let chosen: Option<Chosen> = match criterion {
        Some(node) => Some(Chosen::select(selector, node)?),
        None => None,
    };
    let parts = map.parts().len();
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(parts.max(1));
    let chosen = chosen.as_ref();
    let mut results: Vec<Option<Result<PartTally>>> = (0..parts).map(|_| None).collect();
    std::thread::scope(|scope| -> Result<()> {
        let workers: Vec<_> = (0..threads)
            .map(|t| {
                scope.spawn(move || {
                    (t..parts)
                        .step_by(threads)
                        .map(|pi| (pi, tally_part(map, pi, chosen, det, sample, path_flux)))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        for w in workers {
            let done = w.join().map_err(|_| Error::Io {
                path: map.root().to_path_buf(),
                source: std::io::Error::other("a thread tallying paths failed"),
            })?;
            for (pi, r) in done {
                results[pi] = Some(r);
            }
        }
        Ok(())
    })?;
    let mut groups = Groups::new();
    let mut selected = 0u64;
    // In part order, and within a part in local-id order, then the rebuilt rays' groups
    // sorted: the same sums for any thread count.
    for r in results.into_iter().flatten() {
        let (listed, rebuilt, n) = r?;
        selected += n;
        let mut rebuilt: Vec<_> = rebuilt.into_iter().collect();
        rebuilt.sort_by(|a, b| a.0.cmp(&b.0));
        for (path, t) in listed.into_iter().chain(rebuilt) {
            let g = groups.entry(path).or_default();
            g.rays += t.rays;
            g.detector_w += t.detector_w;
        }
    }
    Ok((groups, selected))
}

/// The selected rays as one bit per saved ray, part by part: a selection streams into it,
/// so its memory is the map's ray count / 8 (6 MB at 50 M rays), whatever the number of
/// rays selected (the ids themselves took 8 bytes each).
struct Chosen {
    /// Per part: the first id its bits stand for, and the bits.
    parts: Vec<(u64, Vec<u64>)>,
}

impl Chosen {
    fn select(selector: &Selector, node: &Node) -> Result<Chosen> {
        let map = selector.map();
        let mut parts: Vec<(u64, u64)> = vec![(u64::MAX, 0); map.parts().len()];
        for c in map.chunks() {
            let r = &mut parts[c.part];
            *r = (r.0.min(c.first_ray), r.1.max(c.last_ray));
        }
        let mut chosen = Chosen {
            parts: parts.iter().map(|&(lo, _)| (lo, Vec::new())).collect(),
        };
        let sizes: Vec<usize> = parts
            .iter()
            .map(|&(lo, hi)| {
                if lo > hi {
                    0
                } else {
                    (hi - lo) as usize / 64 + 1
                }
            })
            .collect();
        let chunks = map.chunks();
        let plan = selector.plan(node, None)?;
        selector.try_for_each_batch(plan, |b| -> Result<()> {
            for id in crate::select::ray_ids(std::slice::from_ref(&b)) {
                let at = chunks.partition_point(|c| c.last_ray < id);
                let Some(c) = chunks.get(at).filter(|c| c.first_ray <= id) else {
                    continue;
                };
                let (first, bits) = &mut chosen.parts[c.part];
                if bits.is_empty() {
                    bits.resize(sizes[c.part], 0);
                }
                let i = (id - *first) as usize;
                bits[i / 64] |= 1 << (i % 64);
            }
            Ok(())
        })?;
        Ok(chosen)
    }

    fn contains(&self, part: usize, id: u64) -> bool {
        let (first, bits) = &self.parts[part];
        id >= *first && {
            let i = (id - first) as usize;
            bits.get(i / 64).is_some_and(|w| w >> (i % 64) & 1 == 1)
        }
    }
}

/// The tally of part `pi`'s selected rays (`chosen`; all when `None`): the table's paths,
/// the rebuilt rays' groups, and the number selected. With `path_flux` (each path key's
/// flux onto `det`, where every path's rays are all selected or none) the indexed rays'
/// flux is their path's, and no hit is read.
fn tally_part(
    map: &RayMap,
    pi: usize,
    chosen: Option<&Chosen>,
    det: Option<u16>,
    sample: &SavedSample,
    path_flux: Option<&HashMap<u64, f64>>,
) -> Result<PartTally> {
    let wanted = |id: u64| chosen.is_none_or(|c| c.contains(pi, id));
    let mut groups = Groups::new();
    let mut selected = 0u64;
    let part = &map.parts()[pi];
    // The part's paths by local id (keys are `run << 48 | part << 24 | local`), with the
    // table's ray count of each.
    let mut steps: Vec<Vec<Step>> = Vec::new();
    let mut table_rays: Vec<u64> = Vec::new();
    let mut part_key: Option<u64> = None;
    if let Some(file) = &part.paths {
        for p in raymap_format::reader::read_path_table(file)? {
            part_key = Some(p.key >> 24);
            let local = (p.key & 0xFF_FFFF) as usize;
            if steps.len() <= local {
                steps.resize(local + 1, Vec::new());
                table_rays.resize(local + 1, 0);
            }
            table_rays[local] = p.rays;
            steps[local] = p
                .steps
                .iter()
                .map(|s| (s.events, s.object, s.face))
                .collect();
        }
    }
    let keys = map.parts()[pi].path_keys()?;
    let local_of = |key: u64| {
        (key != raymap_format::reader::NO_KEY && Some(key >> 24) == part_key)
            .then_some((key & 0xFF_FFFF) as usize)
            .filter(|&l| l < steps.len() && !steps[l].is_empty())
    };
    let mut tally = vec![Tally::default(); steps.len()];
    let mut unindexed: Vec<u64> = Vec::new();
    match chosen {
        // Every ray: the table counts each path's rays; only the unindexed are listed.
        None => {
            for (l, t) in tally.iter_mut().enumerate() {
                t.rays = table_rays[l];
            }
            selected = keys.keys.len() as u64;
            for (i, &k) in keys.keys.iter().enumerate() {
                if local_of(k).is_none() {
                    unindexed.push(keys.id(i));
                }
            }
        }
        Some(c) => {
            for (i, &key) in keys.keys.iter().enumerate() {
                let id = keys.id(i);
                if !c.contains(pi, id) {
                    continue;
                }
                selected += 1;
                match local_of(key) {
                    Some(l) => tally[l].rays += 1,
                    None => unindexed.push(id),
                }
            }
        }
    }
    // Detector flux: the path's own where the tables have it, else hit ray by hit ray.
    if let (Some(flux), Some(key), Some((first, _))) = (path_flux, part_key, part.ray_span()) {
        let w = sample.weight(first);
        for (l, t) in tally.iter_mut().enumerate() {
            if t.rays > 0 {
                let f = flux.get(&(key << 24 | l as u64)).copied().unwrap_or(0.0);
                t.detector_w += f * w;
            }
        }
    } else if let Some(d) = det {
        for (hit_id, f) in detector_flux(map, pi, d)? {
            if !wanted(hit_id) {
                continue;
            }
            if let Some(l) = keys.position(hit_id).and_then(|i| local_of(keys.keys[i])) {
                tally[l].detector_w += f * sample.weight(hit_id);
            }
        }
    }
    // Paths of the table that differ only in their media are one path here: the global
    // merge adds them up.
    let listed: Vec<(Vec<Step>, Tally)> = steps
        .into_iter()
        .zip(tally)
        .filter(|(_, t)| t.rays > 0)
        .collect();
    if !unindexed.is_empty() {
        for chunk in map.chunks().iter().filter(|c| c.part == pi) {
            let lo = unindexed.partition_point(|&id| id < chunk.first_ray);
            if unindexed.get(lo).is_none_or(|&id| id > chunk.last_ray) {
                continue;
            }
            for ray in map.chunk_rays(chunk)? {
                if unindexed.binary_search(&ray.id).is_ok() {
                    add_ray(&mut groups, &ray, det, sample);
                }
            }
        }
    }
    Ok((listed, groups, selected))
}

/// A part's tally: its table's paths (local-id order), its rebuilt rays' groups, and how
/// many of its rays are selected.
type PartTally = (Vec<(Vec<Step>, Tally)>, Groups, u64);

/// Rows per batch of this command's own Parquet readers.
const BATCH: usize = 1 << 16;

/// Per ray of part `pi` that registered on detector `det`, in id order: its flux there (W).
fn detector_flux(map: &RayMap, pi: usize, det: u16) -> Result<Vec<(u64, f64)>> {
    let path = &map.parts()[pi].file(Table::Hits).path;
    let io = |e: std::io::Error| Error::Io {
        path: path.clone(),
        source: e,
    };
    let pq = |e: datafusion::parquet::errors::ParquetError| io(std::io::Error::other(e));
    let file = raymap_format::store::open(path)?;
    let builder = ParquetRecordBatchReaderBuilder::try_new(file)
        .map_err(pq)?
        .with_batch_size(BATCH);
    let mask = ProjectionMask::columns(builder.parquet_schema(), ["ray_id", "detector", "flux"]);
    let mut out: Vec<(u64, f64)> = Vec::new();
    for b in builder.with_projection(mask).build().map_err(pq)? {
        let b = b.map_err(|e| io(std::io::Error::other(e)))?;
        let id = b.column(0).as_primitive::<UInt64Type>();
        let d = b.column(1).as_primitive::<UInt16Type>();
        let f = b.column(2).as_primitive::<Float32Type>();
        for i in 0..b.num_rows() {
            if d.value(i) != det {
                continue;
            }
            let (id, f) = (id.value(i), f64::from(f.value(i)));
            match out.last_mut() {
                Some(last) if last.0 == id => last.1 += f,
                _ => out.push((id, f)),
            }
        }
    }
    Ok(out)
}
