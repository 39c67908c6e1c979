//! Selected trajectories as one flat Parquet table of decoded values (names instead of ids,
//! floats instead of quantized integers), for pyarrow, DuckDB or pandas as they are. The
//! columns are listed in `docs/export.md`.

use std::fs::File;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use arrow_array::types::{ArrowPrimitiveType, Float32Type, Float64Type, UInt16Type};
use arrow_array::{
    Array, ArrayRef, DictionaryArray, Float32Array, ListArray, PrimitiveArray, RecordBatch,
    StringArray, StructArray, UInt16Array, UInt32Array,
};
use arrow_buffer::{NullBuffer, OffsetBuffer, ScalarBuffer};
use arrow_schema::{DataType, Field, Fields, Schema, SchemaRef};
use parquet::arrow::ArrowWriter;
use parquet::arrow::arrow_writer::{
    ArrowColumnChunk, ArrowColumnWriter, ArrowRowGroupWriterFactory, compute_leaves,
};
use parquet::basic::{Compression, ZstdLevel};
use parquet::file::properties::WriterProperties;
use parquet::file::writer::SerializedFileWriter;
use raymap_format::Manifest;

use crate::Error;
use crate::rows::{ChunkRows, MapLookups, column};

fn hit_fields() -> Fields {
    Fields::from(vec![
        Field::new("detector", DataType::Utf8, false),
        Field::new("cell_x", DataType::UInt16, false),
        Field::new("cell_y", DataType::UInt16, false),
        Field::new("u", DataType::Float32, false),
        Field::new("v", DataType::Float32, false),
        Field::new("cos", DataType::Float32, false),
        Field::new("flux", DataType::Float32, false),
    ])
}

/// The export's schema: one row per vertex (segment `seg` starts at it; the last row of a ray
/// is its terminal vertex, with no segment).
pub fn trajectory_schema() -> SchemaRef {
    use DataType::*;
    let f = |name: &str, t: DataType, null: bool| Field::new(name, t, null);
    let list = |t: DataType| List(Arc::new(Field::new("item", t, true)));
    let name = || Dictionary(Box::new(UInt16), Box::new(Utf8));
    Arc::new(Schema::new(vec![
        f("ray_id", UInt64, false),
        f("seg", UInt16, false),
        f("run", UInt32, true),
        f("source", name(), false),
        f("x", Float32, false),
        f("y", Float32, false),
        f("z", Float32, false),
        f("end_x", Float32, true),
        f("end_y", Float32, true),
        f("end_z", Float32, true),
        f("dir_x", Float64, true),
        f("dir_y", Float64, true),
        f("dir_z", Float64, true),
        f("length", Float64, true),
        f("events", list(Utf8), false),
        f("object", name(), true),
        f("face", name(), true),
        f("triangle", UInt32, true),
        f("normal_x", Float64, true),
        f("normal_y", Float64, true),
        f("normal_z", Float64, true),
        f("medium", name(), true),
        f("refractive_index", Float64, true),
        f("absorption_per_mm", Float64, true),
        f("flux_before", Float32, false),
        f("flux", Float32, false),
        f("colour", list(Float32), false),
        f("wavelength_nm", Float32, true),
        f(
            "hits",
            List(Arc::new(Field::new("item", Struct(hit_fields()), true))),
            false,
        ),
    ]))
}

/// The names a chunk's keys stand for, shared by every batch of an export: names become
/// dictionary arrays over the scene's lists (a face's key is its place in the list of every
/// object's faces), and the per-key facts (a face's exact geometry, a medium's absorption)
/// are looked up by key.
#[derive(Debug)]
pub struct Names {
    sources: Vec<String>,
    objects: Vec<String>,
    /// Every object's faces, one after another; `face_base[o]` is object `o`'s first.
    faces: Vec<String>,
    face_base: Vec<u32>,
    face_geometry: Vec<Option<raymap_format::manifest::FaceGeometry>>,
    media: Vec<String>,
    absorption: Vec<f64>,
    detectors: Vec<String>,
    /// Event names by bit.
    events: [&'static str; 32],
    lookups: MapLookups,
}

/// The name of an entry that the scene dictionary lacks, as the report writes it.
fn missing(i: usize) -> String {
    format!("#{i} (not in the dictionary)")
}

impl Names {
    pub fn new(manifest: &Manifest) -> Names {
        let scene = &manifest.scene;
        let mut face_base = Vec::new();
        let (mut faces, mut face_geometry) = (Vec::new(), Vec::new());
        for o in &scene.objects {
            face_base.push(faces.len() as u32);
            for f in &o.faces {
                faces.push(f.name.clone());
                face_geometry.push(f.geometry);
            }
        }
        let mut events = [""; 32];
        for (b, e) in events.iter_mut().enumerate() {
            *e = raymap_format::event_names(1 << b)
                .first()
                .copied()
                .unwrap_or("");
        }
        Names {
            sources: scene.sources.iter().map(|s| s.name.clone()).collect(),
            objects: scene.objects.iter().map(|o| o.name.clone()).collect(),
            faces,
            face_base,
            face_geometry,
            media: scene.media.iter().map(|m| m.name.clone()).collect(),
            absorption: scene.media.iter().map(|m| m.absorption_per_mm).collect(),
            detectors: scene.detectors.iter().map(|d| d.name.clone()).collect(),
            events,
            lookups: MapLookups::new(manifest),
        }
    }

    /// What the export's dictionaries derive from: the runs' wavelengths and indices.
    pub(crate) fn lookups(&self) -> &MapLookups {
        &self.lookups
    }

    /// The name of source `k`, as the report gives it.
    pub(crate) fn source(&self, k: u16) -> String {
        let k = usize::from(k);
        self.sources.get(k).cloned().unwrap_or_else(|| missing(k))
    }

    /// The name of object `k`, as the report gives it.
    pub(crate) fn object(&self, k: u16) -> String {
        let k = usize::from(k);
        self.objects.get(k).cloned().unwrap_or_else(|| missing(k))
    }

    /// The flat face key of face `f` of object `o`, where the dictionary has it.
    fn face_key(&self, o: u16, f: u16) -> Option<u16> {
        let base = *self.face_base.get(usize::from(o))?;
        let end = self
            .face_base
            .get(usize::from(o) + 1)
            .copied()
            .unwrap_or(self.faces.len() as u32);
        let k = base + u32::from(f);
        (k < end).then_some(k as u16)
    }
}

/// `keys` as a dictionary array over `names`; keys past the list name themselves as missing.
fn dictionary(keys: UInt16Array, names: &[String]) -> Result<ArrayRef, Error> {
    let max = keys.iter().flatten().max().map_or(0, usize::from);
    let values: StringArray = if max < names.len() {
        names.iter().map(Some).collect()
    } else {
        (0..=max)
            .map(|i| Some(names.get(i).cloned().unwrap_or_else(|| missing(i))))
            .collect()
    };
    let dict = DictionaryArray::<UInt16Type>::try_new(keys, Arc::new(values))
        .map_err(|e| Error::Output(format!("dictionary column: {e}")))?;
    Ok(Arc::new(dict))
}

/// A float column with nulls where `valid` says so.
fn nullable<T: ArrowPrimitiveType>(values: Vec<T::Native>, valid: &NullBuffer) -> ArrayRef {
    Arc::new(PrimitiveArray::<T>::new(
        ScalarBuffer::from(values),
        Some(valid.clone()),
    ))
}

/// A list column of `offsets` into `values`, every list present.
fn list_of(values: ArrayRef, offsets: Vec<i32>, item: DataType) -> Result<ArrayRef, Error> {
    let field = Arc::new(Field::new("item", item, true));
    ListArray::try_new(
        field,
        OffsetBuffer::new(ScalarBuffer::from(offsets)),
        values,
        None,
    )
    .map(|l| Arc::new(l) as ArrayRef)
    .map_err(|e| Error::Output(format!("list column: {e}")))
}

/// The export's rows of one chunk, a column at a time (what `report::build` gives ray by
/// ray, `docs/export.md`).
pub fn chunk_batch(rows: &ChunkRows, names: &Names) -> Result<RecordBatch, Error> {
    let s = &rows.batches.segments;
    let n = rows.rows;
    let seg_ok = &rows.segment;
    let col = |name: &str| -> Result<ArrayRef, Error> {
        s.column_by_name(name)
            .cloned()
            .ok_or_else(|| Error::Output(format!("segments batch without `{name}`")))
    };
    let [x, y, z] = rows.positions()?;
    let next = |v: &[f32]| -> Vec<f32> {
        (0..n)
            .map(|i| if seg_ok[i] { v[i + 1] } else { 0.0 })
            .collect()
    };
    let mut dir = [vec![0f64; n], vec![0f64; n], vec![0f64; n]];
    let mut length = vec![0f64; n];
    for i in 0..n {
        if !seg_ok[i] {
            continue;
        }
        let d = [
            f64::from(x[i + 1]) - f64::from(x[i]),
            f64::from(y[i + 1]) - f64::from(y[i]),
            f64::from(z[i + 1]) - f64::from(z[i]),
        ];
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        length[i] = len;
        if len > 0.0 {
            for k in 0..3 {
                dir[k][i] = d[k] / len;
            }
        }
    }
    let runs: UInt32Array = rows.ray.iter().map(|&r| rows.run[r as usize]).collect();

    // Events: the names of each row's bits, in bit order.
    let events = column::<UInt32Array>(s, "events")?.values();
    let mut ev_offsets = Vec::with_capacity(n + 1);
    let mut ev_value_offsets: Vec<i32> = vec![0];
    let mut ev_bytes: Vec<u8> = Vec::with_capacity(n * 12);
    ev_offsets.push(0i32);
    for &e in events.iter() {
        let mut bits = e;
        while bits != 0 {
            let b = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            let name = names.events[b];
            if name.is_empty() {
                continue;
            }
            ev_bytes.extend_from_slice(name.as_bytes());
            ev_value_offsets.push(ev_bytes.len() as i32);
        }
        ev_offsets.push(ev_value_offsets.len() as i32 - 1);
    }
    let ev_values = StringArray::try_new(
        OffsetBuffer::new(ScalarBuffer::from(ev_value_offsets)),
        ev_bytes.into(),
        None,
    )
    .map_err(|e| Error::Output(format!("events column: {e}")))?;

    let object = column::<UInt16Array>(s, "object")?;
    let face = column::<UInt16Array>(s, "face")?;
    let face_keys: UInt16Array = (0..n)
        .map(|i| {
            (object.is_valid(i) && face.is_valid(i))
                .then(|| names.face_key(object.value(i), face.value(i)))
                .flatten()
        })
        .collect();

    // Normals: stored, else the face's exact geometry at the vertex.
    let [nx, ny, nz] = rows.normals()?;
    let mut normal = [vec![0f64; n], vec![0f64; n], vec![0f64; n]];
    let mut has_normal = vec![false; n];
    for i in 0..n {
        let stored = nx.is_valid(i) && ny.is_valid(i) && nz.is_valid(i);
        let value = if stored {
            let q = [nx.value(i), ny.value(i), nz.value(i)];
            Some(raymap_format::quant::dequantize_normal(q).map(f64::from))
        } else {
            face_keys
                .is_valid(i)
                .then(|| names.face_geometry[usize::from(face_keys.value(i))])
                .flatten()
                .map(|g| g.normal_at([x[i], y[i], z[i]].map(f64::from)))
        };
        if let Some(v) = value {
            has_normal[i] = true;
            for k in 0..3 {
                normal[k][i] = v[k];
            }
        }
    }

    // The medium of each segment, its index at the ray's wavelength and its absorption.
    let medium = column::<UInt16Array>(s, "medium")?.values();
    let lookups = &names.lookups;
    let mut index = vec![0f64; n];
    let mut absorption = vec![0f64; n];
    let mut wavelength = vec![0f32; n];
    let mut single = vec![false; n];
    for i in 0..n {
        let at = rows.single(lookups, i);
        if let Some((run, c)) = at {
            single[i] = true;
            wavelength[i] = lookups.wavelengths[run][c];
        }
        if !seg_ok[i] {
            continue;
        }
        let m = usize::from(medium[i]);
        index[i] = match at {
            _ if m >= names.media.len() => f64::NAN,
            Some((run, c)) => lookups.index[run][m][c],
            None => lookups.d_line[m],
        };
        absorption[i] = names.absorption.get(m).copied().unwrap_or(0.0);
    }
    let medium_keys = ScalarBuffer::from(medium.to_vec());

    let flux = column::<Float32Array>(s, "flux")?.values();
    let emitted = rows.emitted()?;
    let flux_before: Float32Array = (0..n)
        .map(|i| {
            Some(if i > 0 && seg_ok[i - 1] {
                flux[i - 1]
            } else {
                emitted[rows.ray[i] as usize]
            })
        })
        .collect();

    let mut colour_offsets = Vec::with_capacity(n + 1);
    let mut colour_values: Vec<f32> = Vec::with_capacity(rows.colour_values.len() * 4);
    colour_offsets.push(0i32);
    for i in 0..n {
        colour_values.extend_from_slice(rows.colour_of(i));
        colour_offsets.push(colour_values.len() as i32);
    }

    // One validity buffer per kind of row, shared by the columns that have it.
    let on_segment = NullBuffer::from(seg_ok.clone());
    let has_normal = NullBuffer::from(has_normal);
    let single = NullBuffer::from(single);
    let mut cols: Vec<ArrayRef> = vec![
        col("ray_id")?,
        col("seg")?,
        Arc::new(runs),
        dictionary(column::<UInt16Array>(s, "source")?.clone(), &names.sources)?,
        col("x")?,
        col("y")?,
        col("z")?,
    ];
    for v in [x, y, z] {
        cols.push(nullable::<Float32Type>(next(v), &on_segment));
    }
    for d in dir {
        cols.push(nullable::<Float64Type>(d, &on_segment));
    }
    cols.push(nullable::<Float64Type>(length, &on_segment));
    cols.push(list_of(Arc::new(ev_values), ev_offsets, DataType::Utf8)?);
    cols.push(dictionary(object.clone(), &names.objects)?);
    cols.push(dictionary(face_keys, &names.faces)?);
    cols.push(col("triangle")?);
    for v in normal {
        cols.push(nullable::<Float64Type>(v, &has_normal));
    }
    cols.push(dictionary(
        UInt16Array::new(medium_keys, Some(on_segment.clone())),
        &names.media,
    )?);
    cols.push(nullable::<Float64Type>(index, &on_segment));
    cols.push(nullable::<Float64Type>(absorption, &on_segment));
    cols.push(Arc::new(flux_before));
    cols.push(col("flux")?);
    cols.push(list_of(
        Arc::new(Float32Array::from(colour_values)),
        colour_offsets,
        DataType::Float32,
    )?);
    cols.push(nullable::<Float32Type>(wavelength, &single));
    cols.push(hits_column(rows, names)?);
    RecordBatch::try_new(trajectory_schema(), cols)
        .map_err(|e| Error::Output(format!("trajectory batch: {e}")))
}

/// Each row's detector hits (those of the segment that starts there).
fn hits_column(rows: &ChunkRows, names: &Names) -> Result<ArrayRef, Error> {
    let h = &rows.batches.hits;
    let kept: Vec<usize> = (0..h.num_rows())
        .filter(|&k| rows.hit_row[k].is_some())
        .collect();
    let u16s = |name: &str| -> Result<Vec<u16>, Error> {
        let v = column::<UInt16Array>(h, name)?.values();
        Ok(kept.iter().map(|&k| v[k]).collect())
    };
    let unit = |name: &str| -> Result<ArrayRef, Error> {
        let v = u16s(name)?;
        Ok(Arc::new(Float32Array::from_iter_values(
            v.into_iter().map(raymap_format::quant::dequantize_unit),
        )))
    };
    let detector: StringArray = u16s("detector")?
        .into_iter()
        .map(|d| {
            Some(
                names
                    .detectors
                    .get(usize::from(d))
                    .cloned()
                    .unwrap_or_else(|| missing(usize::from(d))),
            )
        })
        .collect();
    let flux = column::<Float32Array>(h, "flux")?.values();
    let children: Vec<ArrayRef> = vec![
        Arc::new(detector),
        Arc::new(UInt16Array::from(u16s("cell_x")?)),
        Arc::new(UInt16Array::from(u16s("cell_y")?)),
        unit("u")?,
        unit("v")?,
        unit("cos")?,
        Arc::new(Float32Array::from_iter_values(
            kept.iter().map(|&k| flux[k]),
        )),
    ];
    let values = StructArray::try_new(hit_fields(), children, None)
        .map_err(|e| Error::Output(format!("hits column: {e}")))?;
    let mut offsets = Vec::with_capacity(rows.rows + 1);
    offsets.push(0i32);
    let mut k = 0usize;
    let at: Vec<u32> = rows.hit_row.iter().flatten().copied().collect();
    for i in 0..rows.rows {
        while k < at.len() && at[k] as usize == i {
            k += 1;
        }
        offsets.push(k as i32);
    }
    list_of(Arc::new(values), offsets, DataType::Struct(hit_fields()))
}

/// Rows per row group of an export: large enough for zstd and for readers' scans, small
/// enough that a reader of a few rays' rows skips most of the file by the page index.
const ROW_GROUP_ROWS: usize = 1 << 20;

/// A Parquet export in progress: written beside the target and renamed when complete. The
/// columns of a row group are encoded side by side ([`RowGroup`]), so that zstd, the
/// statistics and the levels of the thirty-odd leaf columns keep every core busy.
pub struct TrajectoryWriter {
    path: PathBuf,
    tmp: PathBuf,
    file: Option<SerializedFileWriter<File>>,
    factory: ArrowRowGroupWriterFactory,
    group: Option<RowGroup>,
    groups: usize,
    rows: u64,
}

impl std::fmt::Debug for TrajectoryWriter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TrajectoryWriter")
            .field("path", &self.path)
            .field("rows", &self.rows)
            .finish()
    }
}

/// One row group being encoded: each batch's columns are levelled and encoded side by side
/// (a task per column on the thread pool, so that the expensive ones, names and lists, do
/// not leave a core idle), in batch order per column.
struct RowGroup {
    /// The leaf writers of each top-level column.
    columns: Vec<Vec<ArrowColumnWriter>>,
    rows: usize,
}

/// Leaf columns under a field.
fn leaves(t: &DataType) -> usize {
    match t {
        DataType::List(f) => leaves(f.data_type()),
        DataType::Struct(fs) => fs.iter().map(|f| leaves(f.data_type())).sum(),
        _ => 1,
    }
}

impl RowGroup {
    fn start(
        factory: &ArrowRowGroupWriterFactory,
        index: usize,
    ) -> parquet::errors::Result<RowGroup> {
        let mut writers = factory.create_column_writers(index)?.into_iter();
        let columns = trajectory_schema()
            .fields()
            .iter()
            .map(|f| writers.by_ref().take(leaves(f.data_type())).collect())
            .collect();
        Ok(RowGroup { columns, rows: 0 })
    }

    fn write(&mut self, batch: &RecordBatch) -> Result<(), Error> {
        use rayon::prelude::*;
        let schema = batch.schema();
        self.columns
            .par_iter_mut()
            .zip(schema.fields().par_iter())
            .zip(batch.columns().par_iter())
            .try_for_each(|((writers, field), column)| -> Result<(), Error> {
                let failed = |e: parquet::errors::ParquetError| {
                    Error::Output(format!("encoding `{}`: {e}", field.name()))
                };
                let leaves = compute_leaves(field, column).map_err(failed)?;
                for (w, leaf) in writers.iter_mut().zip(leaves) {
                    w.write(&leaf).map_err(failed)?;
                }
                Ok(())
            })?;
        self.rows += batch.num_rows();
        Ok(())
    }

    /// The encoded column chunks, in leaf order.
    fn finish(self) -> Result<Vec<ArrowColumnChunk>, Error> {
        use rayon::prelude::*;
        self.columns
            .into_par_iter()
            .flatten()
            .map(|w| {
                w.close()
                    .map_err(|e| Error::Output(format!("encoding a row group: {e}")))
            })
            .collect()
    }
}

/// How the export's columns are written: zstd, statistics per page (so the page index is
/// written), rows sorted by `ray_id`, `seg`; dictionaries only for the names and small
/// integers, where they pay (a float column would fill a dictionary and fall back).
fn properties() -> WriterProperties {
    use parquet::file::metadata::SortingColumn;
    use parquet::file::properties::EnabledStatistics;
    use parquet::schema::types::ColumnPath;
    let mut b = WriterProperties::builder()
        .set_compression(Compression::ZSTD(ZstdLevel::default()))
        .set_created_by(format!("raymap {}", env!("CARGO_PKG_VERSION")))
        .set_max_row_group_row_count(Some(ROW_GROUP_ROWS))
        .set_statistics_enabled(EnabledStatistics::Page)
        .set_sorting_columns(Some(vec![
            SortingColumn {
                column_idx: 0,
                descending: false,
                nulls_first: false,
            },
            SortingColumn {
                column_idx: 1,
                descending: false,
                nulls_first: false,
            },
        ]))
        .set_dictionary_enabled(false);
    for name in [
        "run",
        "source",
        "object",
        "face",
        "medium",
        "refractive_index",
        "absorption_per_mm",
        "wavelength_nm",
    ] {
        b = b.set_column_dictionary_enabled(ColumnPath::from(name), true);
    }
    // Positions, directions, lengths and normals are floats that zstd shrinks by 5-20 %
    // (measured on the lens map): stored plain, they cost no compression time.
    for name in [
        "x", "y", "z", "end_x", "end_y", "end_z", "dir_x", "dir_y", "dir_z", "length", "normal_x",
        "normal_y", "normal_z",
    ] {
        b = b.set_column_compression(ColumnPath::from(name), Compression::UNCOMPRESSED);
    }
    for path in [
        vec!["events", "list", "item"],
        vec!["hits", "list", "item", "detector"],
    ] {
        let path = ColumnPath::new(path.into_iter().map(String::from).collect());
        b = b.set_column_dictionary_enabled(path, true);
    }
    b.build()
}

impl TrajectoryWriter {
    pub fn create(path: &Path) -> Result<TrajectoryWriter, Error> {
        let name = path
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or("export");
        let tmp = path.with_file_name(format!(".{name}.tmp"));
        let file = File::create(&tmp)
            .map_err(|e| Error::Output(format!("creating {}: {e}", tmp.display())))?;
        let failed =
            |e: parquet::errors::ParquetError| Error::Output(format!("{}: {e}", tmp.display()));
        // The Arrow writer puts the Arrow schema in the file's metadata (so that readers get
        // the dictionary columns back as dictionaries); its parts encode the row groups.
        let (file, factory) = ArrowWriter::try_new(file, trajectory_schema(), Some(properties()))
            .and_then(|w| w.into_serialized_writer())
            .map_err(failed)?;
        Ok(TrajectoryWriter {
            path: path.to_path_buf(),
            tmp,
            file: Some(file),
            factory,
            group: None,
            groups: 0,
            rows: 0,
        })
    }

    fn failed(&self, e: impl std::fmt::Display) -> Error {
        Error::Output(format!("writing {}: {e}", self.tmp.display()))
    }

    /// Add one batch of rows ([`chunk_batch`]); a row group is closed at [`ROW_GROUP_ROWS`].
    pub fn add_batch(&mut self, batch: &RecordBatch) -> Result<(), Error> {
        let mut offset = 0;
        while offset < batch.num_rows() {
            if self.group.is_none() {
                let g = RowGroup::start(&self.factory, self.groups).map_err(|e| self.failed(e))?;
                self.group = Some(g);
            }
            let Some(group) = self.group.as_mut() else {
                break;
            };
            let take = (ROW_GROUP_ROWS - group.rows).min(batch.num_rows() - offset);
            group.write(&batch.slice(offset, take))?;
            offset += take;
            if group.rows >= ROW_GROUP_ROWS {
                self.close_group()?;
            }
        }
        self.rows += batch.num_rows() as u64;
        Ok(())
    }

    fn close_group(&mut self) -> Result<(), Error> {
        let Some(group) = self.group.take() else {
            return Ok(());
        };
        let chunks = group.finish()?;
        let tmp = self.tmp.clone();
        let failed = |e: parquet::errors::ParquetError| {
            Error::Output(format!("writing {}: {e}", tmp.display()))
        };
        let file = self
            .file
            .as_mut()
            .ok_or_else(|| Error::Output("the export is closed".into()))?;
        let mut rg = file.next_row_group().map_err(failed)?;
        for c in chunks {
            c.append_to_row_group(&mut rg).map_err(failed)?;
        }
        rg.close().map_err(failed)?;
        self.groups += 1;
        Ok(())
    }

    /// Finish the file and move it into place; returns the rows written.
    pub fn finish(mut self) -> Result<u64, Error> {
        self.close_group()?;
        if let Some(file) = self.file.take() {
            file.close().map_err(|e| self.failed(e))?;
        }
        std::fs::rename(&self.tmp, &self.path)
            .map_err(|e| Error::Output(format!("writing {}: {e}", self.path.display())))?;
        Ok(self.rows)
    }
}
