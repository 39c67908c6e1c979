//! One ray's history as the writer takes it and the reader gives it back, and the columnar
//! builder that turns a chunk of rays into the four tables' record batches.

use std::sync::Arc;

use arrow_array::types::{
    ArrowPrimitiveType, Float32Type, Int16Type, UInt16Type, UInt32Type, UInt64Type,
};
use arrow_array::{Array, ArrayRef, PrimitiveArray, RecordBatch, UInt16Array};
use arrow_buffer::{NullBuffer, ScalarBuffer};

use crate::error::{Error, Result};
use crate::paths::{PathIndex, PathStep, PathTables};
use crate::quant::{dequantize_normal, quantize_normal};
use crate::schema::Table;

/// One vertex of a ray: row `seg` of the `segments` table. Vertex `k` is the start of
/// segment `k`; the last vertex is the terminal one (the paper's extra segment).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vertex {
    /// Object hit at this vertex; `None` for the emission point of a point source, a bulk
    /// event inside a medium, or the exit point on the scene's bounding sphere.
    pub object: Option<u16>,
    /// Face of `object`.
    pub face: Option<u16>,
    /// Triangle of the face (meshes) or analytic sub-surface index.
    pub triangle: Option<u32>,
    /// World position, in the scene unit.
    pub position: [f32; 3],
    /// Quantized surface normal (see [`crate::quant`]); `None` where it equals the face's
    /// flat normal in the dictionary or there is no surface. On a `LeftScene` vertex it is
    /// the exit direction.
    pub normal: Option<[i16; 3]>,
    /// Event bit set at this vertex (see [`Event`]).
    pub events: u32,
    /// Medium that the segment starting here travels in.
    pub medium: u16,
    /// Flux weight (W) the ray carries after the events of this vertex.
    pub flux: f32,
}

impl From<&Vertex> for PathStep {
    /// The vertex as a step of the path index: what a criterion can ask of it but its
    /// triangle and position.
    fn from(v: &Vertex) -> Self {
        PathStep {
            events: v.events,
            object: v.object,
            face: v.face,
            medium: v.medium,
        }
    }
}

/// A colour change: from vertex `seg` on, the ray has these normalized, quantized channels.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ColourChange {
    pub seg: u16,
    pub channels: Vec<u16>,
}

/// A detector registration (the paper's detector-hit descriptor).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    /// Segment (row index) on which the detector was met.
    pub seg: u16,
    pub detector: u16,
    /// Cell of the detector grid, `[u, v]`.
    pub cell: [u16; 2],
    /// |cos| between the ray and the detector normal, quantized to `u16` over `[0, 1]`.
    pub cos: u16,
    /// Relative position on the detector, each quantized to `u16` over `[0, 1]`.
    pub uv: [u16; 2],
    /// Flux (W) registered.
    pub flux: f32,
}

/// A whole ray.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RayRecord {
    pub id: u64,
    pub source: u16,
    /// Flux (W) at emission.
    pub flux_emitted: f32,
    pub vertices: Vec<Vertex>,
    /// Colour changes, the first at seg 0. Consecutive equal colours are dropped on write.
    pub colours: Vec<ColourChange>,
    /// Hits in segment order.
    pub hits: Vec<Hit>,
}

impl RayRecord {
    /// Empty the record for reuse without giving back its allocations.
    pub fn clear(&mut self) {
        self.vertices.clear();
        self.colours.clear();
        self.hits.clear();
    }

    /// The summary row of this ray, as the `rays` table stores it.
    pub fn summary(&self) -> RaySummary {
        let mut s = RaySummary {
            id: self.id,
            source: self.source,
            segments: self.vertices.len() as u16,
            events: 0,
            terminal: self.vertices.last().map_or(0, |v| v.events),
            flux_emitted: self.flux_emitted,
            flux_final: self.vertices.last().map_or(0.0, |v| v.flux),
            hits: self.hits.len() as u32,
            objects: 0,
            detectors: 0,
            faces: 0,
        };
        for v in &self.vertices {
            s.events |= v.events;
            if let Some(o) = v.object {
                s.objects |= id_bit(o);
                if let Some(f) = v.face {
                    s.faces |= face_bit(o, f).unwrap_or(0);
                }
            }
        }
        for h in &self.hits {
            s.detectors |= id_bit(h.detector);
        }
        s
    }
}

/// Bit of id `i` in a 64-bit membership mask: ids 0..=62 have their own bit, ids from 63 on
/// share bit 63 ("some id >= 63"), so a clear bit is always a sure "no".
pub fn id_bit(i: u16) -> u64 {
    1u64 << u64::from(i.min(63))
}

/// Bit of face `face` of object `object` in the `rays.faces` mask (format 1.2): objects 0..=7
/// have eight bits each, faces 0..=6 their own and faces from 7 on sharing the eighth, so a
/// clear bit is a sure "no" and a set bit of faces 0..=6 a sure "yes". `None` for objects from
/// 8 on, whose faces the mask does not record.
pub fn face_bit(object: u16, face: u16) -> Option<u64> {
    (object < 8).then(|| 1u64 << (u64::from(object) * 8 + u64::from(face.min(7))))
}

/// A `rays` table row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RaySummary {
    pub id: u64,
    pub source: u16,
    /// Vertex rows in `segments` (real segments + 1).
    pub segments: u16,
    /// Union of all vertices' event bits.
    pub events: u32,
    /// Event bits of the terminal vertex.
    pub terminal: u32,
    pub flux_emitted: f32,
    pub flux_final: f32,
    pub hits: u32,
    /// [`id_bit`] mask of the objects met.
    pub objects: u64,
    /// [`id_bit`] mask of the detectors registered on.
    pub detectors: u64,
    /// [`face_bit`] mask of the faces met (objects 0..=7).
    pub faces: u64,
}

/// Columns of one chunk of rays, filled ray by ray, then turned into four record batches.
#[derive(Debug)]
pub struct ChunkBuilder {
    channels: usize,
    /// Positions are snapped to multiples of this (a power of two), or stored as given.
    position_quantum: Option<f32>,
    rays: usize,
    last_id: Option<u64>,
    /// The path table of the part being written (format 1.3), and whether one is being
    /// kept (the table's allocations stay between parts).
    paths: PathIndex,
    indexing: bool,
    seg: SegmentColumns,
    col: ColourColumns,
    hit: HitColumns,
    ray: RayColumns,
    /// The `polarization` columns, when the run stores states ([`ChunkBuilder::save_states`]),
    /// and the vertices of the last pushed ray (its states must match them).
    states: Option<StateColumns>,
    last_vertices: usize,
}

/// A non-nullable column being filled: a plain vector, extended a ray at a time (one
/// capacity check per ray and column instead of per value, as Arrow's builders do).
#[derive(Debug)]
struct Values<T: ArrowPrimitiveType>(Vec<T::Native>);

impl<T: ArrowPrimitiveType> Default for Values<T> {
    fn default() -> Self {
        Values(Vec::new())
    }
}

impl<T: ArrowPrimitiveType> Values<T> {
    fn extend(&mut self, values: impl ExactSizeIterator<Item = T::Native>) {
        self.0.extend(values);
    }

    fn append_value(&mut self, v: T::Native) {
        self.0.push(v);
    }

    fn finish(&mut self) -> PrimitiveArray<T> {
        PrimitiveArray::new(ScalarBuffer::from(std::mem::take(&mut self.0)), None)
    }

    fn reserve(&mut self, n: usize) {
        self.0.reserve(n);
    }

    fn reclaim(&mut self, column: ArrayRef, need: usize) {
        if let Some(v) = reclaim_values::<T>(column)
            && v.capacity() >= need
        {
            self.0 = v;
        }
    }
}

/// A nullable column being filled: values (a default where null) and validity.
#[derive(Debug)]
struct Nullable<T: ArrowPrimitiveType> {
    values: Vec<T::Native>,
    valid: Vec<bool>,
    nulls: usize,
}

impl<T: ArrowPrimitiveType> Default for Nullable<T> {
    fn default() -> Self {
        Nullable {
            values: Vec::new(),
            valid: Vec::new(),
            nulls: 0,
        }
    }
}

impl<T: ArrowPrimitiveType> Nullable<T> {
    fn push(&mut self, v: Option<T::Native>) {
        self.values.push(v.unwrap_or_default());
        self.valid.push(v.is_some());
        self.nulls += usize::from(v.is_none());
    }

    /// Append the values that `get` reads from each item: three tight passes (values,
    /// validity, null count) over the items, which the compiler turns into straight stores.
    fn extend<I>(&mut self, items: &[I], get: impl Fn(&I) -> Option<T::Native>) {
        let start = self.valid.len();
        self.values
            .extend(items.iter().map(|i| get(i).unwrap_or_default()));
        self.valid.extend(items.iter().map(|i| get(i).is_some()));
        self.nulls += self.valid[start..].iter().filter(|&&v| !v).count();
    }

    fn finish(&mut self) -> PrimitiveArray<T> {
        let nulls =
            (std::mem::take(&mut self.nulls) > 0).then(|| NullBuffer::from(&self.valid[..]));
        self.valid.clear();
        PrimitiveArray::new(ScalarBuffer::from(std::mem::take(&mut self.values)), nulls)
    }

    fn reserve(&mut self, n: usize) {
        self.values.reserve(n);
        self.valid.reserve(n);
    }

    fn reclaim(&mut self, column: ArrayRef, need: usize) {
        if let Some(v) = reclaim_values::<T>(column)
            && v.capacity() >= need
        {
            self.values = v;
        }
    }
}

/// A struct of column vectors, one per column, with `reserve(n)`: every builder with
/// room for `n` rows, so that filling a chunk does not regrow (and page-fault) its buffers.
macro_rules! columns {
    ($name:ident { $($field:ident : $ty:ty),* $(,)? }) => {
        #[derive(Debug, Default)]
        struct $name {
            $($field: $ty),*
        }

        impl $name {
            /// Room for `n` more rows in every column.
            fn reserve(&mut self, n: usize) {
                $(self.$field.reserve(n);)*
            }

            /// Take back the buffers of a finished batch's columns (in field order) that
            /// hold at least `need` rows.
            fn reclaim(&mut self, columns: Vec<ArrayRef>, need: usize) {
                let mut columns = columns.into_iter();
                $(if let Some(c) = columns.next() {
                    self.$field.reclaim(c, need);
                })*
            }
        }
    };
}

/// The values vector of a finished column, emptied, when nothing else holds it.
fn reclaim_values<T: ArrowPrimitiveType>(column: ArrayRef) -> Option<Vec<T::Native>> {
    let data = column.to_data();
    drop(column);
    let buffer = data.buffers().first()?.clone();
    drop(data);
    let mut v = buffer.into_vec::<T::Native>().ok()?;
    v.clear();
    Some(v)
}

columns!(SegmentColumns {
    ray_id: Values<UInt64Type>,
    seg: Values<UInt16Type>,
    source: Values<UInt16Type>,
    object: Nullable<UInt16Type>,
    face: Nullable<UInt16Type>,
    triangle: Nullable<UInt32Type>,
    x: Values<Float32Type>,
    y: Values<Float32Type>,
    z: Values<Float32Type>,
    nx: Nullable<Int16Type>,
    ny: Nullable<Int16Type>,
    nz: Nullable<Int16Type>,
    events: Values<UInt32Type>,
    medium: Values<UInt16Type>,
    flux: Values<Float32Type>,
    hits: Values<UInt16Type>,
});
columns!(HitColumns {
    ray_id: Values<UInt64Type>,
    seg: Values<UInt16Type>,
    detector: Values<UInt16Type>,
    cell_x: Values<UInt16Type>,
    cell_y: Values<UInt16Type>,
    cos: Values<UInt16Type>,
    u: Values<UInt16Type>,
    v: Values<UInt16Type>,
    flux: Values<Float32Type>,
});
columns!(RayColumns {
    ray_id: Values<UInt64Type>,
    source: Values<UInt16Type>,
    segments: Values<UInt16Type>,
    events: Values<UInt32Type>,
    terminal: Values<UInt32Type>,
    flux_emitted: Values<Float32Type>,
    flux_final: Values<Float32Type>,
    hits: Values<UInt32Type>,
    objects: Values<UInt64Type>,
    detectors: Values<UInt64Type>,
    faces: Values<UInt64Type>,
    path: Nullable<UInt64Type>,
});
columns!(StateColumns {
    ray_id: Values<UInt64Type>,
    seg: Values<UInt16Type>,
    s1: Values<Int16Type>,
    s2: Values<Int16Type>,
    s3: Values<Int16Type>,
});

/// The `colours` columns being filled; `channels` is a list column (offsets, items,
/// validity), whose rows are null where `channel` holds a single channel.
#[derive(Debug)]
struct ColourColumns {
    ray_id: Values<UInt64Type>,
    seg: Values<UInt16Type>,
    channel: Nullable<UInt16Type>,
    channels_offsets: Vec<i32>,
    channels: Vec<u16>,
    channels_valid: Vec<bool>,
}

impl Default for ColourColumns {
    fn default() -> Self {
        ColourColumns {
            ray_id: Values::default(),
            seg: Values::default(),
            channel: Nullable::default(),
            channels_offsets: vec![0],
            channels: Vec::new(),
            channels_valid: Vec::new(),
        }
    }
}

impl ColourColumns {
    /// Room for `rows` more rows and `items` more list items.
    fn reserve(&mut self, rows: usize, items: usize) {
        self.ray_id.reserve(rows);
        self.seg.reserve(rows);
        self.channel.reserve(rows);
        self.channels_offsets.reserve(rows);
        self.channels_valid.reserve(rows);
        self.channels.reserve(items);
    }

    /// The `channels` list column; its vectors are left empty for the next chunk.
    fn finish_channels(&mut self) -> arrow_array::ListArray {
        let nulls = self
            .channels_valid
            .contains(&false)
            .then(|| NullBuffer::from(&self.channels_valid[..]));
        self.channels_valid.clear();
        let offsets = std::mem::replace(&mut self.channels_offsets, vec![0]);
        let items = UInt16Array::new(ScalarBuffer::from(std::mem::take(&mut self.channels)), None);
        arrow_array::ListArray::new(
            Arc::new(arrow_schema::Field::new(
                "item",
                arrow_schema::DataType::UInt16,
                false,
            )),
            arrow_buffer::OffsetBuffer::new(ScalarBuffer::from(offsets)),
            Arc::new(items),
            nulls,
        )
    }
}

/// The four record batches of one chunk, in [`Table::ALL`] order, and the optional
/// `polarization` rows.
#[derive(Debug, Clone)]
pub struct ChunkBatches {
    /// Colour channels of the chunk's run.
    pub channels: usize,
    pub segments: RecordBatch,
    pub colours: RecordBatch,
    pub hits: RecordBatch,
    pub rays: RecordBatch,
    /// Each vertex's polarization state, where the run stores them (format 1.6).
    pub polarization: Option<RecordBatch>,
}

impl ChunkBatches {
    /// The batch of `table`, `None` for an optional table the chunk does not have.
    pub fn get(&self, table: Table) -> Option<&RecordBatch> {
        match table {
            Table::Segments => Some(&self.segments),
            Table::Colours => Some(&self.colours),
            Table::Hits => Some(&self.hits),
            Table::Rays => Some(&self.rays),
            Table::Polarization => self.polarization.as_ref(),
        }
    }
}

impl ChunkBuilder {
    /// A builder for colours of `channels` channels (3 for RGB, wavelengths for spectral).
    pub fn new(channels: usize) -> Self {
        ChunkBuilder {
            channels,
            position_quantum: None,
            rays: 0,
            last_id: None,
            paths: PathIndex::default(),
            indexing: false,
            seg: SegmentColumns::default(),
            col: ColourColumns::default(),
            hit: HitColumns::default(),
            ray: RayColumns::default(),
            states: None,
            last_vertices: 0,
        }
    }

    /// Store each vertex's polarization state (the `polarization` table, format 1.6): from
    /// now on every pushed ray must be followed by [`ChunkBuilder::push_states`], and every
    /// finished chunk has its `polarization` batch.
    pub fn save_states(&mut self) {
        self.states.get_or_insert_with(StateColumns::default);
    }

    /// The polarization states of the ray pushed last, one per vertex: normalized Stokes
    /// `S1, S2, S3` on the segment that starts there (after the last vertex, the arriving
    /// one), in the frame of [`crate::schema`]'s `polarization` table; stored quantized as
    /// normals are ([`crate::quant::quantize_normal`]).
    pub fn push_states(&mut self, ray_id: u64, states: &[[f32; 3]]) -> Result<()> {
        let Some(t) = self.states.as_mut() else {
            return Err(Error::invalid(
                "polarization states pushed to a chunk that stores none",
            ));
        };
        if self.last_id != Some(ray_id) || states.len() != self.last_vertices {
            return Err(Error::invalid(format!(
                "ray {ray_id}: {} polarization states for the last pushed ray (ray {:?}, {} vertices)",
                states.len(),
                self.last_id,
                self.last_vertices
            )));
        }
        t.ray_id.extend(std::iter::repeat_n(ray_id, states.len()));
        t.seg.extend((0..states.len()).map(|k| k as u16));
        for &s in states {
            let [a, b, c] = quantize_normal(s);
            t.s1.0.push(a);
            t.s2.0.push(b);
            t.s3.0.push(c);
        }
        Ok(())
    }

    /// Snap stored positions to multiples of `quantum` (scene units). The quantum is
    /// rounded down to a power of two so that snapped values are exact in f32 (for
    /// coordinates below 2^24 quanta) and their low mantissa bytes are zero, which zstd
    /// then stores almost for free. The files stay plain f32 columns.
    pub fn set_position_quantum(&mut self, quantum: Option<f32>) -> Result<Option<f32>> {
        self.position_quantum = match quantum {
            None => None,
            Some(q) if q.is_finite() && q > 0.0 => Some(2f32.powi(q.log2().floor() as i32)),
            Some(q) => {
                return Err(Error::invalid(format!(
                    "position quantum must be positive, not {q}"
                )));
            }
        };
        Ok(self.position_quantum)
    }

    /// The position as the `segments` table stores it (snapped to the quantum, if any).
    pub fn stored_position(&self, p: [f32; 3]) -> [f32; 3] {
        match self.position_quantum {
            Some(q) => p.map(|c| snap(c, q)),
            None => p,
        }
    }

    /// Start indexing the paths of part `part` of run `run`, of at most `rays` rays
    /// ([`crate::paths`], which sizes the table from it): from now on
    /// every pushed ray gets its path's key in `rays.path`, until [`ChunkBuilder::take_paths`]
    /// hands over the table at the part's end. Without it `rays.path` is null.
    pub fn start_part(&mut self, run: u32, part: u32, rays: u64) {
        self.start_part_capped(run, part, crate::paths::path_cap(rays));
    }

    /// [`ChunkBuilder::start_part`] with the table's cap given: at most `cap` paths (at
    /// least 1, at most 2^24 - 1). The tracer sizes it with [`crate::paths::path_cap`];
    /// tests use small caps to put rays past them.
    pub fn start_part_capped(&mut self, run: u32, part: u32, cap: usize) {
        self.paths.start(run, part, cap.clamp(1, (1 << 24) - 1));
        self.indexing = true;
    }

    /// The path tables of the part started by [`ChunkBuilder::start_part`] (the steps and
    /// the detector sums), if one was started; indexing stops until the next start.
    pub fn take_paths(&mut self) -> Result<Option<PathTables>> {
        if !self.indexing {
            return Ok(None);
        }
        self.indexing = false;
        self.paths.tables().map(Some)
    }

    /// Rays pushed since the last [`ChunkBuilder::finish`].
    pub fn len(&self) -> usize {
        self.rays
    }

    /// No ray pushed since the last finish.
    pub fn is_empty(&self) -> bool {
        self.rays == 0
    }

    /// Append one ray. Ids must increase within a chunk; a ray needs at least one vertex,
    /// at most 65,535, colours of the builder's channel count, and hits on existing segments.
    pub fn push(&mut self, ray: &RayRecord) -> Result<()> {
        if let Some(last) = self.last_id
            && ray.id <= last
        {
            return Err(Error::invalid(format!(
                "ray {} pushed after ray {last}: ids must increase within a chunk",
                ray.id
            )));
        }
        let n = ray.vertices.len();
        if n == 0 || n > usize::from(u16::MAX) {
            return Err(Error::invalid(format!(
                "ray {} has {n} vertices (1..=65535 allowed)",
                ray.id
            )));
        }
        if let Some(c) = ray
            .colours
            .iter()
            .find(|c| c.channels.len() != self.channels)
        {
            return Err(Error::invalid(format!(
                "ray {}: colour with {} channels in a {}-channel chunk",
                ray.id,
                c.channels.len(),
                self.channels
            )));
        }
        if let Some(h) = ray.hits.iter().find(|h| usize::from(h.seg) >= n) {
            return Err(Error::invalid(format!(
                "ray {}: hit on segment {} of {n}",
                ray.id, h.seg
            )));
        }
        if ray.hits.windows(2).any(|w| w[0].seg > w[1].seg) {
            return Err(Error::invalid(format!(
                "ray {}: hits not in segment order",
                ray.id
            )));
        }
        if ray.colours.windows(2).any(|w| w[0].seg >= w[1].seg) {
            return Err(Error::invalid(format!(
                "ray {}: colour changes not in segment order",
                ray.id
            )));
        }
        self.last_id = Some(ray.id);
        self.last_vertices = n;
        self.rays += 1;

        let s = &mut self.seg;
        let vs = &ray.vertices;
        s.ray_id.extend(std::iter::repeat_n(ray.id, n));
        s.seg.extend((0..n).map(|k| k as u16));
        s.source.extend(std::iter::repeat_n(ray.source, n));
        s.object.extend(vs, |v| v.object);
        s.face.extend(vs, |v| v.face);
        s.triangle.extend(vs, |v| v.triangle);
        match self.position_quantum {
            None => {
                s.x.extend(vs.iter().map(|v| v.position[0]));
                s.y.extend(vs.iter().map(|v| v.position[1]));
                s.z.extend(vs.iter().map(|v| v.position[2]));
            }
            Some(q) => {
                s.x.extend(vs.iter().map(|v| snap(v.position[0], q)));
                s.y.extend(vs.iter().map(|v| snap(v.position[1], q)));
                s.z.extend(vs.iter().map(|v| snap(v.position[2], q)));
            }
        }
        s.nx.extend(vs, |v| v.normal.map(|n| n[0]));
        s.ny.extend(vs, |v| v.normal.map(|n| n[1]));
        s.nz.extend(vs, |v| v.normal.map(|n| n[2]));
        s.events.extend(vs.iter().map(|v| v.events));
        s.medium.extend(vs.iter().map(|v| v.medium));
        s.flux.extend(vs.iter().map(|v| v.flux));
        // Hits per segment: zeros, then one count per hit (hits are in segment order and
        // on existing segments, checked above).
        let first = s.hits.0.len();
        s.hits.extend(std::iter::repeat_n(0, n));
        for h in &ray.hits {
            let c = &mut s.hits.0[first + usize::from(h.seg)];
            *c = c.saturating_add(1);
        }

        let mut previous: Option<&[u16]> = None;
        for c in &ray.colours {
            if previous == Some(c.channels.as_slice()) {
                continue; // store nothing twice: an unchanged colour is implied
            }
            let col = &mut self.col;
            col.ray_id.append_value(ray.id);
            col.seg.append_value(c.seg);
            let single = single_channel(&c.channels);
            // A single wavelength (or primary) is stored as its index alone.
            col.channel.push(single);
            col.channels_valid.push(single.is_none());
            if single.is_none() {
                col.channels.extend_from_slice(&c.channels);
            }
            col.channels_offsets.push(col.channels.len() as i32);
            previous = Some(&c.channels);
        }

        let h = &mut self.hit;
        let hs = &ray.hits;
        h.ray_id.extend(std::iter::repeat_n(ray.id, hs.len()));
        h.seg.extend(hs.iter().map(|x| x.seg));
        h.detector.extend(hs.iter().map(|x| x.detector));
        h.cell_x.extend(hs.iter().map(|x| x.cell[0]));
        h.cell_y.extend(hs.iter().map(|x| x.cell[1]));
        h.cos.extend(hs.iter().map(|x| x.cos));
        h.u.extend(hs.iter().map(|x| x.uv[0]));
        h.v.extend(hs.iter().map(|x| x.uv[1]));
        h.flux.extend(hs.iter().map(|x| x.flux));

        let sum = ray.summary();
        let r = &mut self.ray;
        r.ray_id.append_value(sum.id);
        r.source.append_value(sum.source);
        r.segments.append_value(sum.segments);
        r.events.append_value(sum.events);
        r.terminal.append_value(sum.terminal);
        r.flux_emitted.append_value(sum.flux_emitted);
        r.flux_final.append_value(sum.flux_final);
        r.hits.append_value(sum.hits);
        r.objects.append_value(sum.objects);
        r.detectors.append_value(sum.detectors);
        r.faces.append_value(sum.faces);
        let path = if self.indexing {
            self.paths.key_of(ray.vertices.iter().map(PathStep::from))
        } else {
            None
        };
        if let Some(key) = path {
            for h in &ray.hits {
                // The colour at the hit's vertex: the last change at or before it.
                let colour = ray.colours.iter().rev().find(|c| c.seg <= h.seg);
                let colour = colour.map(|c| c.channels.as_slice());
                self.paths
                    .add_hit(key, h.detector, h.flux, colour, self.channels);
            }
            // Each detector once: how many times the ray registered there.
            for (i, h) in ray.hits.iter().enumerate() {
                if ray.hits[..i].iter().all(|e| e.detector != h.detector) {
                    let n = ray.hits[i..]
                        .iter()
                        .filter(|e| e.detector == h.detector)
                        .count();
                    self.paths
                        .count_ray(key, h.detector, u32::try_from(n).unwrap_or(u32::MAX));
                }
            }
        }
        self.ray.path.push(path);
        Ok(())
    }

    /// The chunk's record batches; the builder is empty afterwards and can be reused.
    pub fn finish(&mut self) -> Result<ChunkBatches> {
        let colour_items = self.col.channels.len();
        self.rays = 0;
        self.last_id = None;
        let s = &mut self.seg;
        let segments = batch(
            Table::Segments,
            vec![
                Arc::new(s.ray_id.finish()),
                Arc::new(s.seg.finish()),
                Arc::new(s.source.finish()),
                Arc::new(s.object.finish()),
                Arc::new(s.face.finish()),
                Arc::new(s.triangle.finish()),
                Arc::new(s.x.finish()),
                Arc::new(s.y.finish()),
                Arc::new(s.z.finish()),
                Arc::new(s.nx.finish()),
                Arc::new(s.ny.finish()),
                Arc::new(s.nz.finish()),
                Arc::new(s.events.finish()),
                Arc::new(s.medium.finish()),
                Arc::new(s.flux.finish()),
                Arc::new(s.hits.finish()),
            ],
        )?;
        let colours = batch(
            Table::Colours,
            vec![
                Arc::new(self.col.ray_id.finish()),
                Arc::new(self.col.seg.finish()),
                Arc::new(self.col.channel.finish()),
                Arc::new(self.col.finish_channels()),
            ],
        )?;
        let h = &mut self.hit;
        let hits = batch(
            Table::Hits,
            vec![
                Arc::new(h.ray_id.finish()),
                Arc::new(h.seg.finish()),
                Arc::new(h.detector.finish()),
                Arc::new(h.cell_x.finish()),
                Arc::new(h.cell_y.finish()),
                Arc::new(h.cos.finish()),
                Arc::new(h.u.finish()),
                Arc::new(h.v.finish()),
                Arc::new(h.flux.finish()),
            ],
        )?;
        let r = &mut self.ray;
        let rays = batch(
            Table::Rays,
            vec![
                Arc::new(r.ray_id.finish()),
                Arc::new(r.source.finish()),
                Arc::new(r.segments.finish()),
                Arc::new(r.events.finish()),
                Arc::new(r.terminal.finish()),
                Arc::new(r.flux_emitted.finish()),
                Arc::new(r.flux_final.finish()),
                Arc::new(r.hits.finish()),
                Arc::new(r.objects.finish()),
                Arc::new(r.detectors.finish()),
                Arc::new(r.faces.finish()),
                Arc::new(r.path.finish()),
            ],
        )?;
        // Room for a chunk like this one, so the next fills without regrowing; a caller that
        // hands the batches back ([`ChunkBuilder::recycle`]) gives these buffers back too,
        // and the chunk after touches no new memory.
        let room = |n: usize| n + n / 8;
        self.seg.reserve(room(segments.num_rows()));
        self.hit.reserve(room(hits.num_rows()));
        self.col
            .reserve(room(colours.num_rows()), room(colour_items));
        self.ray.reserve(rays.num_rows());
        let polarization = match self.states.as_mut() {
            Some(t) => {
                let b = batch(
                    Table::Polarization,
                    vec![
                        Arc::new(t.ray_id.finish()),
                        Arc::new(t.seg.finish()),
                        Arc::new(t.s1.finish()),
                        Arc::new(t.s2.finish()),
                        Arc::new(t.s3.finish()),
                    ],
                )?;
                if b.num_rows() != segments.num_rows() {
                    return Err(Error::invalid(format!(
                        "{} polarization states for {} vertices: every pushed ray needs its states",
                        b.num_rows(),
                        segments.num_rows()
                    )));
                }
                t.reserve(room(b.num_rows()));
                Some(b)
            }
            None => None,
        };
        Ok(ChunkBatches {
            channels: self.channels,
            segments,
            colours,
            hits,
            rays,
            polarization,
        })
    }
}

impl ChunkBuilder {
    /// Hand back the batches of the last [`ChunkBuilder::finish`] once written, so that the
    /// next chunk fills their buffers again instead of new memory (which the kernel must
    /// zero page by page). Buffers still shared elsewhere are simply left.
    pub fn recycle(&mut self, batches: ChunkBatches) {
        let ChunkBatches {
            segments,
            hits,
            rays,
            polarization,
            ..
        } = batches;
        // A chunk like the last one, with a little room to spare, fits the buffers taken.
        let need = |rows: usize| rows + rows / 16;
        let n = need(segments.num_rows());
        self.seg.reclaim(segments.into_parts().1, n);
        let n = need(hits.num_rows());
        self.hit.reclaim(hits.into_parts().1, n);
        let n = need(rays.num_rows());
        self.ray.reclaim(rays.into_parts().1, n);
        if let (Some(t), Some(b)) = (self.states.as_mut(), polarization) {
            let n = need(b.num_rows());
            t.reclaim(b.into_parts().1, n);
        }
    }
}

/// `c` snapped to a multiple of the position quantum `q`.
fn snap(c: f32, q: f32) -> f32 {
    (c / q).round() * q
}

fn batch(table: Table, columns: Vec<ArrayRef>) -> Result<RecordBatch> {
    RecordBatch::try_new(table.schema(), columns).map_err(|e| {
        Error::invalid(format!(
            "internal: {} batch does not match its schema: {e}",
            table.name()
        ))
    })
}

/// Typed access to a column of a batch read from `path`, or a corruption error naming it.
pub(crate) fn column<'a, T: 'static>(
    batch: &'a RecordBatch,
    name: &str,
    path: &std::path::Path,
) -> Result<&'a T> {
    batch
        .column_by_name(name)
        .and_then(|c| c.as_any().downcast_ref::<T>())
        .ok_or_else(|| {
            Error::corrupt(
                path,
                format!("column `{name}` missing or of the wrong type"),
            )
        })
}

/// A ray's id and its stored polarization states `[S1, S2, S3]`, one per vertex.
pub type RayStates = (u64, Vec<[f32; 3]>);

/// The stored polarization states of a `polarization` batch, ray by ray in row order:
/// each ray's id and its states `[S1, S2, S3]` (dequantized), one per vertex from `seg` 0
/// (checked).
pub fn decode_states(batch: &RecordBatch, path: &std::path::Path) -> Result<Vec<RayStates>> {
    use arrow_array::{Int16Array, UInt64Array};
    let id = column::<UInt64Array>(batch, "ray_id", path)?.values();
    let seg = column::<UInt16Array>(batch, "seg", path)?.values();
    let s1 = column::<Int16Array>(batch, "s1", path)?.values();
    let s2 = column::<Int16Array>(batch, "s2", path)?.values();
    let s3 = column::<Int16Array>(batch, "s3", path)?.values();
    let mut out: Vec<RayStates> = Vec::new();
    for i in 0..batch.num_rows() {
        let state = dequantize_normal([s1[i], s2[i], s3[i]]);
        match out.last_mut() {
            Some((last, states)) if *last == id[i] => {
                if usize::from(seg[i]) != states.len() {
                    return Err(Error::corrupt(
                        path,
                        format!(
                            "ray {}: polarization row of vertex {} after {} rows",
                            id[i],
                            seg[i],
                            states.len()
                        ),
                    ));
                }
                states.push(state);
            }
            _ => {
                if seg[i] != 0 || out.last().is_some_and(|(last, _)| *last > id[i]) {
                    return Err(Error::corrupt(
                        path,
                        format!(
                            "ray {}: polarization rows out of order at vertex {}",
                            id[i], seg[i]
                        ),
                    ));
                }
                out.push((id[i], vec![state]));
            }
        }
    }
    Ok(out)
}

/// Rebuild whole rays from the batches of one chunk (all columns of each table).
pub fn decode_rays(batches: &ChunkBatches, path: &std::path::Path) -> Result<Vec<RayRecord>> {
    use arrow_array::{Float32Array, Int16Array, ListArray, UInt16Array, UInt32Array, UInt64Array};
    let r = &batches.rays;
    let r_id = column::<UInt64Array>(r, "ray_id", path)?;
    let r_source = column::<UInt16Array>(r, "source", path)?;
    let r_flux = column::<Float32Array>(r, "flux_emitted", path)?;
    let r_segments = column::<UInt16Array>(r, "segments", path)?;

    let s = &batches.segments;
    let s_id = column::<UInt64Array>(s, "ray_id", path)?;
    let s_seg = column::<UInt16Array>(s, "seg", path)?;
    let object = column::<UInt16Array>(s, "object", path)?;
    let face = column::<UInt16Array>(s, "face", path)?;
    let triangle = column::<UInt32Array>(s, "triangle", path)?;
    let x = column::<Float32Array>(s, "x", path)?;
    let y = column::<Float32Array>(s, "y", path)?;
    let z = column::<Float32Array>(s, "z", path)?;
    let nx = column::<Int16Array>(s, "nx", path)?;
    let ny = column::<Int16Array>(s, "ny", path)?;
    let nz = column::<Int16Array>(s, "nz", path)?;
    let events = column::<UInt32Array>(s, "events", path)?;
    let medium = column::<UInt16Array>(s, "medium", path)?;
    let flux = column::<Float32Array>(s, "flux", path)?;

    let c = &batches.colours;
    let c_id = column::<UInt64Array>(c, "ray_id", path)?;
    let c_seg = column::<UInt16Array>(c, "seg", path)?;
    let c_single = column::<UInt16Array>(c, "channel", path)?;
    let c_ch = column::<ListArray>(c, "channels", path)?;
    let channels = batches.channels;

    let h = &batches.hits;
    let h_id = column::<UInt64Array>(h, "ray_id", path)?;
    let h_seg = column::<UInt16Array>(h, "seg", path)?;
    let h_det = column::<UInt16Array>(h, "detector", path)?;
    let h_cx = column::<UInt16Array>(h, "cell_x", path)?;
    let h_cy = column::<UInt16Array>(h, "cell_y", path)?;
    let h_cos = column::<UInt16Array>(h, "cos", path)?;
    let h_u = column::<UInt16Array>(h, "u", path)?;
    let h_v = column::<UInt16Array>(h, "v", path)?;
    let h_flux = column::<Float32Array>(h, "flux", path)?;

    let opt16 = |a: &UInt16Array, i: usize| if a.is_null(i) { None } else { Some(a.value(i)) };
    let (mut si, mut ci, mut hi) = (0, 0, 0);
    let mut out = Vec::with_capacity(r.num_rows());
    for i in 0..r.num_rows() {
        let id = r_id.value(i);
        let mut ray = RayRecord {
            id,
            source: r_source.value(i),
            flux_emitted: r_flux.value(i),
            ..Default::default()
        };
        while si < s.num_rows() && s_id.value(si) == id {
            if usize::from(s_seg.value(si)) != ray.vertices.len() {
                return Err(Error::corrupt(
                    path,
                    format!("ray {id}: segment rows out of order"),
                ));
            }
            let normal = if nx.is_null(si) || ny.is_null(si) || nz.is_null(si) {
                None
            } else {
                Some([nx.value(si), ny.value(si), nz.value(si)])
            };
            ray.vertices.push(Vertex {
                object: opt16(object, si),
                face: opt16(face, si),
                triangle: if triangle.is_null(si) {
                    None
                } else {
                    Some(triangle.value(si))
                },
                position: [x.value(si), y.value(si), z.value(si)],
                normal,
                events: events.value(si),
                medium: medium.value(si),
                flux: flux.value(si),
            });
            si += 1;
        }
        if ray.vertices.len() != usize::from(r_segments.value(i)) {
            return Err(Error::corrupt(
                path,
                format!(
                    "ray {id}: the rays table says {} segment rows, the segments table has {}",
                    r_segments.value(i),
                    ray.vertices.len()
                ),
            ));
        }
        while ci < c.num_rows() && c_id.value(ci) == id {
            let channels = if c_single.is_valid(ci) {
                let k = usize::from(c_single.value(ci));
                if k >= channels {
                    return Err(Error::corrupt(
                        path,
                        format!("ray {id}: colour channel {k} of {channels}"),
                    ));
                }
                let mut v = vec![0u16; channels];
                v[k] = u16::MAX;
                v
            } else if c_ch.is_valid(ci) {
                let list = c_ch.value(ci);
                let values = list
                    .as_any()
                    .downcast_ref::<UInt16Array>()
                    .ok_or_else(|| Error::corrupt(path, "colours.channels is not a list of u16"))?;
                values.values().to_vec()
            } else {
                return Err(Error::corrupt(
                    path,
                    format!("ray {id}: colour row with neither channel nor channels"),
                ));
            };
            ray.colours.push(ColourChange {
                seg: c_seg.value(ci),
                channels,
            });
            ci += 1;
        }
        while hi < h.num_rows() && h_id.value(hi) == id {
            ray.hits.push(Hit {
                seg: h_seg.value(hi),
                detector: h_det.value(hi),
                cell: [h_cx.value(hi), h_cy.value(hi)],
                cos: h_cos.value(hi),
                uv: [h_u.value(hi), h_v.value(hi)],
                flux: h_flux.value(hi),
            });
            hi += 1;
        }
        out.push(ray);
    }
    if si != s.num_rows() || ci != c.num_rows() || hi != h.num_rows() {
        return Err(Error::corrupt(
            path,
            "rows of rays that the rays table does not list",
        ));
    }
    Ok(out)
}

/// The index of the only non-zero channel when it holds everything (65535), else `None`.
pub fn single_channel(channels: &[u16]) -> Option<u16> {
    let mut found = None;
    for (i, &c) in channels.iter().enumerate() {
        match c {
            0 => {}
            u16::MAX if found.is_none() => found = Some(i as u16),
            _ => return None,
        }
    }
    found
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ray(id: u64, n: usize) -> RayRecord {
        RayRecord {
            id,
            vertices: (0..n)
                .map(|k| Vertex {
                    object: (k % 2 == 0).then_some(1),
                    face: None,
                    triangle: None,
                    position: [k as f32, 0.0, 1.0],
                    normal: None,
                    events: 1,
                    medium: 0,
                    flux: 1.0,
                })
                .collect(),
            colours: vec![ColourChange {
                seg: 0,
                channels: vec![1, 2, 3],
            }],
            ..Default::default()
        }
    }

    /// Recycled batches give their buffers back: the next chunk fills the same memory, and
    /// its batches are the same as without recycling.
    #[test]
    fn recycled_buffers_are_reused_and_change_nothing() {
        let mut a = ChunkBuilder::new(3);
        let mut b = ChunkBuilder::new(3);
        for i in 0..100 {
            a.push(&ray(i, 5)).expect("push");
            b.push(&ray(i, 5)).expect("push");
        }
        let first = a.finish().expect("finish");
        let _ = b.finish().expect("finish");
        let x_ptr = first.segments.column(6).to_data().buffers()[0].as_ptr();
        a.recycle(first);
        assert_eq!(
            a.seg.x.0.as_ptr(),
            x_ptr.cast(),
            "the x buffer was not taken back"
        );
        for i in 100..180 {
            a.push(&ray(i, 3)).expect("push");
            b.push(&ray(i, 3)).expect("push");
        }
        let (ra, rb) = (a.finish().expect("finish"), b.finish().expect("finish"));
        assert_eq!(ra.segments, rb.segments);
        assert_eq!(ra.hits, rb.hits);
        assert_eq!(ra.rays, rb.rays);
        assert_eq!(ra.colours, rb.colours);
    }
}
