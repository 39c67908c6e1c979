//! The index of unique paths (format 1.3): per part, the distinct step sequences of its rays,
//! and on every `rays` row the key of its path.
//!
//! In an optical system most rays follow one of few histories, and almost every criterion is
//! a function of that history alone. A part's path table lists each distinct sequence once,
//! one row per step with the columns a criterion tests on `segments` (`seg`, `events`,
//! `object`, `face`, `medium`), so a question can be decided once per path instead of once
//! per segment row and joined back to the rays by `rays.path`.
//!
//! A path's key is unique in the whole map: `run << 48 | part << 24 | local`, `local` the
//! path's index in its part's table (in order of first appearance). Parts whose rays rarely
//! share a history (diffuse scenes) must not pay for the index: a part's table takes at most
//! [`path_cap`] paths, and rays on further paths get a null key.

use std::collections::HashMap;
use std::sync::Arc;

use arrow_array::{
    ArrayRef, Float64Array, ListArray, RecordBatch, UInt16Array, UInt32Array, UInt64Array,
};
use arrow_buffer::OffsetBuffer;
use arrow_schema::{DataType, Field, Schema, SchemaRef};

use crate::error::{Error, Result};

/// Directory of the path tables, one file per committed part (`paths/part-RRRR-IIIIII.parquet`).
pub const PATHS_DIR: &str = "paths";

/// Directory of the paths' detector sums (format 1.7), one file per part that has a path
/// table (`path_flux/part-RRRR-IIIIII.parquet`).
pub const PATH_FLUX_DIR: &str = "path_flux";

/// Distinct paths a part's table takes at least room for; a larger part gets one path per
/// [`RAYS_PER_PATH`] rays ([`path_cap`]). Measured (2026-12-16, docs/format.md "paths"): the
/// lens example's parts of 786,432 rays (a 50 M-ray map) have about 2,400 paths each, which a
/// flat cap of 1,024 cut to 99.8 % of the rays indexed, and the rays left out sat in every
/// chunk, so rebuilding them cost as much as rebuilding every ray; the keypad's diffuse light
/// guide (parts of 32,768 rays) gets 77 % indexed for 0.13 bytes per segment row at 1,024,
/// where 4,096 gave 95 % for 0.32.
pub const PATHS_PER_PART: usize = 1024;

/// Rays per path of room in a large part's table: the table holds at most one path per 256
/// rays, so its steps are at most 1/256 of the part's segment rows.
pub const RAYS_PER_PATH: u64 = 256;

/// The most paths the table of a part of `rays` rays takes.
pub fn path_cap(rays: u64) -> usize {
    let scaled = usize::try_from(rays / RAYS_PER_PATH).unwrap_or(usize::MAX);
    scaled.clamp(PATHS_PER_PART, (1 << 24) - 1)
}

/// One step of a path: what a criterion can ask of a vertex except its triangle and
/// position.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct PathStep {
    pub events: u32,
    pub object: Option<u16>,
    pub face: Option<u16>,
    /// Medium of the segment that starts at the vertex.
    pub medium: u16,
}

/// The key of path `local` of part `part` of run `run`; `None` when the numbers do not fit
/// (more than 65,535 runs or 16,777,215 parts in a run).
pub fn path_key(run: u32, part: u32, local: u32) -> Option<u64> {
    (run < 1 << 16 && part < 1 << 24 && local < 1 << 24)
        .then(|| u64::from(run) << 48 | u64::from(part) << 24 | u64::from(local))
}

/// `(run, part, local)` of a path key.
pub fn split_path_key(key: u64) -> (u32, u32, u32) {
    (
        (key >> 48) as u32,
        ((key >> 24) & 0xFF_FFFF) as u32,
        (key & 0xFF_FFFF) as u32,
    )
}

/// Schema of a part's path table: one row per step, sorted by `path`, then `seg`.
pub fn paths_schema() -> SchemaRef {
    use DataType::*;
    Arc::new(Schema::new(vec![
        Field::new("path", UInt64, false),
        Field::new("rays", UInt64, false),
        Field::new("seg", UInt16, false),
        Field::new("events", UInt32, false),
        Field::new("object", UInt16, true),
        Field::new("face", UInt16, true),
        Field::new("medium", UInt16, false),
    ]))
}

/// Schema of a part's path flux table (format 1.7): one row per (path, detector) that the
/// path's rays registered on, sorted by `path`, then `detector`. `rays` of the path's rays
/// registered there, each between `min_hits` and `max_hits` times. `flux` and `flux_sq` are
/// the sums over those rays' saved hits of the hit flux `w` (as `hits.flux` stores it) and
/// of `w^2`; `channel_flux[k]` and `channel_flux_sq[k]` the same with the stored colour
/// channel `c_k` of the hit (`w c_k`, `w^2 c_k`), as `detector_results` keeps its channels.
pub fn path_flux_schema() -> SchemaRef {
    use DataType::*;
    let item = || Arc::new(Field::new("item", Float64, false));
    Arc::new(Schema::new(vec![
        Field::new("path", UInt64, false),
        Field::new("detector", UInt16, false),
        Field::new("hits", UInt64, false),
        Field::new("rays", UInt64, false),
        Field::new("min_hits", UInt32, false),
        Field::new("max_hits", UInt32, false),
        Field::new("flux", Float64, false),
        Field::new("flux_sq", Float64, false),
        Field::new("channel_flux", List(item()), false),
        Field::new("channel_flux_sq", List(item()), false),
    ]))
}

/// What one path's rays registered on one detector: sums over their saved hits.
#[derive(Debug, Clone, PartialEq)]
pub struct DetectorSums {
    pub detector: u16,
    pub hits: u64,
    /// Rays of the path with a hit there, and the fewest and most hits one of them has.
    pub rays: u64,
    pub min_hits: u32,
    pub max_hits: u32,
    /// Sum of the hits' flux `w` (W).
    pub flux: f64,
    /// Sum of `w^2`.
    pub flux_sq: f64,
    /// Per colour channel: sum of `w c_k` and of `w^2 c_k`.
    pub channel_flux: Vec<f64>,
    pub channel_flux_sq: Vec<f64>,
}

impl DetectorSums {
    /// Nothing registered yet on `detector`, with `channels` colour channels.
    pub fn new(detector: u16, channels: usize) -> DetectorSums {
        DetectorSums {
            detector,
            hits: 0,
            rays: 0,
            min_hits: u32::MAX,
            max_hits: 0,
            flux: 0.0,
            flux_sq: 0.0,
            channel_flux: vec![0.0; channels],
            channel_flux_sq: vec![0.0; channels],
        }
    }
}

/// A part's two path tables, written when it commits: the steps ([`paths_schema`]) and the
/// detector sums ([`path_flux_schema`]).
#[derive(Debug, Clone)]
pub struct PathTables {
    pub steps: RecordBatch,
    pub flux: RecordBatch,
}

/// A multiply-rotate hash (the one rustc uses for its own tables) for the step sequences:
/// std's SipHash, which resists chosen keys we do not have here, cost ~5 % of a trace with
/// saving on the lens example, hashing ~100 bytes per saved ray.
#[derive(Debug, Default, Clone, Copy)]
struct StepHasher(u64);

impl StepHasher {
    fn add(&mut self, x: u64) {
        self.0 = (self.0.rotate_left(5) ^ x).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
}

impl std::hash::Hasher for StepHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for b in bytes {
            self.add(u64::from(*b));
        }
    }
    fn write_u8(&mut self, x: u8) {
        self.add(u64::from(x));
    }
    fn write_u16(&mut self, x: u16) {
        self.add(u64::from(x));
    }
    fn write_u32(&mut self, x: u32) {
        self.add(u64::from(x));
    }
    fn write_u64(&mut self, x: u64) {
        self.add(x);
    }
    fn write_usize(&mut self, x: usize) {
        self.add(x as u64);
    }
    fn write_isize(&mut self, x: isize) {
        self.add(x as u64);
    }
}

type StepMap = HashMap<Vec<PathStep>, u32, std::hash::BuildHasherDefault<StepHasher>>;

/// The distinct paths of the part being written.
#[derive(Debug, Default)]
pub struct PathIndex {
    run: u32,
    part: u32,
    cap: usize,
    ids: StepMap,
    /// Paths by local id, with their ray counts.
    paths: Vec<(Vec<PathStep>, u64)>,
    /// Paths by local id: the sums of each detector their rays registered on.
    flux: Vec<Vec<DetectorSums>>,
    key: Vec<PathStep>,
}

impl PathIndex {
    /// Start the table of part `part` of run `run`, empty, with room for `cap` paths.
    pub fn start(&mut self, run: u32, part: u32, cap: usize) {
        self.run = run;
        self.part = part;
        self.cap = cap;
        self.ids.clear();
        self.paths.clear();
        self.flux.clear();
    }

    /// The key of the path of a ray with these steps (one per vertex), adding the path
    /// while the table has room.
    pub fn key_of(&mut self, steps: impl Iterator<Item = PathStep>) -> Option<u64> {
        self.key.clear();
        self.key.extend(steps);
        let local = match self.ids.get(&self.key) {
            Some(&id) => id,
            None if self.paths.len() < self.cap => {
                let id = self.paths.len() as u32;
                self.ids.insert(self.key.clone(), id);
                self.paths.push((self.key.clone(), 0));
                self.flux.push(Vec::new());
                id
            }
            None => return None,
        };
        let key = path_key(self.run, self.part, local)?;
        self.paths[local as usize].1 += 1;
        Some(key)
    }

    /// Add one saved hit of a ray on path `key` (from [`PathIndex::key_of`]) to the path's
    /// sums: its flux `flux` on `detector`, and per channel with `colour`, the ray's stored
    /// colour at the hit's vertex (`channels` wide, each `round(c * 65535)`).
    pub fn add_hit(
        &mut self,
        key: u64,
        detector: u16,
        flux: f32,
        colour: Option<&[u16]>,
        channels: usize,
    ) {
        let Some(sums) = self.flux.get_mut((key & 0xFF_FFFF) as usize) else {
            return;
        };
        let at = match sums.iter().position(|s| s.detector == detector) {
            Some(i) => i,
            None => {
                sums.push(DetectorSums::new(detector, channels));
                sums.len() - 1
            }
        };
        let s = &mut sums[at];
        let w = f64::from(flux);
        s.hits += 1;
        s.flux += w;
        s.flux_sq += w * w;
        for (k, &q) in colour.unwrap_or(&[]).iter().enumerate().take(channels) {
            let ck = f64::from(q) / 65535.0;
            s.channel_flux[k] += w * ck;
            s.channel_flux_sq[k] += w * w * ck;
        }
    }

    /// Count a ray on path `key` that registered `hits` times on `detector` (after its
    /// hits were added with [`PathIndex::add_hit`]).
    pub fn count_ray(&mut self, key: u64, detector: u16, hits: u32) {
        let Some(sums) = self.flux.get_mut((key & 0xFF_FFFF) as usize) else {
            return;
        };
        if let Some(s) = sums.iter_mut().find(|s| s.detector == detector) {
            s.rays += 1;
            s.min_hits = s.min_hits.min(hits);
            s.max_hits = s.max_hits.max(hits);
        }
    }

    /// The most paths this part's table takes.
    pub fn cap(&self) -> usize {
        self.cap
    }

    /// Distinct paths so far.
    pub fn len(&self) -> usize {
        self.paths.len()
    }

    /// No path yet.
    pub fn is_empty(&self) -> bool {
        self.paths.is_empty()
    }

    /// The part's path table (schema [`paths_schema`]).
    pub fn batch(&self) -> Result<RecordBatch> {
        let rows: usize = self.paths.iter().map(|p| p.0.len()).sum();
        let mut path = Vec::with_capacity(rows);
        let mut rays = Vec::with_capacity(rows);
        let mut seg = Vec::with_capacity(rows);
        let mut events = Vec::with_capacity(rows);
        let mut object = Vec::with_capacity(rows);
        let mut face = Vec::with_capacity(rows);
        let mut medium = Vec::with_capacity(rows);
        for (local, (steps, n)) in self.paths.iter().enumerate() {
            let key = path_key(self.run, self.part, local as u32)
                .ok_or_else(|| Error::invalid("internal: path key out of range"))?;
            for (k, s) in steps.iter().enumerate() {
                path.push(key);
                rays.push(*n);
                seg.push(k as u16);
                events.push(s.events);
                object.push(s.object);
                face.push(s.face);
                medium.push(s.medium);
            }
        }
        let columns: Vec<ArrayRef> = vec![
            Arc::new(UInt64Array::from(path)),
            Arc::new(UInt64Array::from(rays)),
            Arc::new(UInt16Array::from(seg)),
            Arc::new(UInt32Array::from(events)),
            Arc::new(UInt16Array::from(object)),
            Arc::new(UInt16Array::from(face)),
            Arc::new(UInt16Array::from(medium)),
        ];
        RecordBatch::try_new(paths_schema(), columns)
            .map_err(|e| Error::invalid(format!("internal: path table: {e}")))
    }

    /// The part's path flux table (schema [`path_flux_schema`]).
    pub fn flux_batch(&self) -> Result<RecordBatch> {
        let mut path = Vec::new();
        let mut detector = Vec::new();
        let mut hits = Vec::new();
        let (mut rays, mut min_hits, mut max_hits) = (Vec::new(), Vec::new(), Vec::new());
        let mut flux = Vec::new();
        let mut flux_sq = Vec::new();
        let (mut ch, mut ch_sq, mut offsets) = (Vec::new(), Vec::new(), vec![0i32]);
        for (local, sums) in self.flux.iter().enumerate() {
            let key = path_key(self.run, self.part, local as u32)
                .ok_or_else(|| Error::invalid("internal: path key out of range"))?;
            let mut sorted: Vec<&DetectorSums> = sums.iter().collect();
            sorted.sort_by_key(|s| s.detector);
            for s in sorted {
                path.push(key);
                detector.push(s.detector);
                hits.push(s.hits);
                rays.push(s.rays);
                min_hits.push(s.min_hits);
                max_hits.push(s.max_hits);
                flux.push(s.flux);
                flux_sq.push(s.flux_sq);
                ch.extend_from_slice(&s.channel_flux);
                ch_sq.extend_from_slice(&s.channel_flux_sq);
                offsets.push(i32::try_from(ch.len()).map_err(|_| {
                    Error::invalid("internal: path flux table too large for one batch")
                })?);
            }
        }
        let schema = path_flux_schema();
        let list = |values: Vec<f64>, field: usize| -> Result<ArrayRef> {
            let DataType::List(item) = schema.field(field).data_type() else {
                return Err(Error::invalid("internal: path flux schema"));
            };
            ListArray::try_new(
                Arc::clone(item),
                OffsetBuffer::new(offsets.clone().into()),
                Arc::new(Float64Array::from(values)),
                None,
            )
            .map(|a| Arc::new(a) as ArrayRef)
            .map_err(|e| Error::invalid(format!("internal: path flux table: {e}")))
        };
        let columns: Vec<ArrayRef> = vec![
            Arc::new(UInt64Array::from(path)),
            Arc::new(UInt16Array::from(detector)),
            Arc::new(UInt64Array::from(hits)),
            Arc::new(UInt64Array::from(rays)),
            Arc::new(UInt32Array::from(min_hits)),
            Arc::new(UInt32Array::from(max_hits)),
            Arc::new(Float64Array::from(flux)),
            Arc::new(Float64Array::from(flux_sq)),
            list(ch, 8)?,
            list(ch_sq, 9)?,
        ];
        RecordBatch::try_new(Arc::clone(&schema), columns)
            .map_err(|e| Error::invalid(format!("internal: path flux table: {e}")))
    }

    /// Both of the part's tables.
    pub fn tables(&self) -> Result<PathTables> {
        Ok(PathTables {
            steps: self.batch()?,
            flux: self.flux_batch()?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_round_trip_and_refuse_what_does_not_fit() {
        let k = path_key(3, 70_000, 4095).expect("fits");
        assert_eq!(split_path_key(k), (3, 70_000, 4095));
        assert_eq!(path_key(1 << 16, 0, 0), None);
        assert_eq!(path_key(0, 1 << 24, 0), None);
    }
}
