//! Selected trajectories as one flat Parquet table of decoded values (names instead of ids,
//! floats instead of quantized integers), for pyarrow, DuckDB or pandas as they are. The
//! columns are listed in `docs/export.md`.

use std::fs::File;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use arrow_array::builder::{
    Float32Builder, Float64Builder, ListBuilder, StringBuilder, StructBuilder, UInt16Builder,
    UInt32Builder, UInt64Builder,
};
use arrow_array::{ArrayRef, RecordBatch};
use arrow_schema::{DataType, Field, Fields, Schema, SchemaRef};
use parquet::arrow::ArrowWriter;
use parquet::basic::{Compression, ZstdLevel};
use parquet::file::properties::WriterProperties;
use raymap_format::report::RayReport;

use crate::Error;

/// Rows buffered before a batch is handed to the Parquet writer.
const BATCH_ROWS: usize = 65536;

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
    Arc::new(Schema::new(vec![
        f("ray_id", UInt64, false),
        f("seg", UInt16, false),
        f("run", UInt32, true),
        f("source", Utf8, false),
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
        f("object", Utf8, true),
        f("face", Utf8, true),
        f("triangle", UInt32, true),
        f("normal_x", Float64, true),
        f("normal_y", Float64, true),
        f("normal_z", Float64, true),
        f("medium", Utf8, true),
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

/// Column builders for [`trajectory_schema`].
struct Columns {
    ray_id: UInt64Builder,
    seg: UInt16Builder,
    run: UInt32Builder,
    source: StringBuilder,
    xyz: [Float32Builder; 3],
    end: [Float32Builder; 3],
    dir: [Float64Builder; 3],
    length: Float64Builder,
    events: ListBuilder<StringBuilder>,
    object: StringBuilder,
    face: StringBuilder,
    triangle: UInt32Builder,
    normal: [Float64Builder; 3],
    medium: StringBuilder,
    index: Float64Builder,
    absorption: Float64Builder,
    flux_before: Float32Builder,
    flux: Float32Builder,
    colour: ListBuilder<Float32Builder>,
    wavelength: Float32Builder,
    hits: ListBuilder<StructBuilder>,
    rows: usize,
}

impl Columns {
    fn new() -> Columns {
        Columns {
            ray_id: UInt64Builder::new(),
            seg: UInt16Builder::new(),
            run: UInt32Builder::new(),
            source: StringBuilder::new(),
            xyz: Default::default(),
            end: Default::default(),
            dir: Default::default(),
            length: Float64Builder::new(),
            events: ListBuilder::new(StringBuilder::new()),
            object: StringBuilder::new(),
            face: StringBuilder::new(),
            triangle: UInt32Builder::new(),
            normal: Default::default(),
            medium: StringBuilder::new(),
            index: Float64Builder::new(),
            absorption: Float64Builder::new(),
            flux_before: Float32Builder::new(),
            flux: Float32Builder::new(),
            colour: ListBuilder::new(Float32Builder::new()),
            wavelength: Float32Builder::new(),
            hits: ListBuilder::new(StructBuilder::from_fields(hit_fields(), 0)),
            rows: 0,
        }
    }

    fn push(&mut self, ray: &RayReport) -> Result<(), Error> {
        let mut before = ray.flux_emitted_w;
        for v in &ray.vertices {
            self.ray_id.append_value(ray.ray_id);
            self.seg.append_value(v.index);
            self.run.append_option(ray.run);
            self.source.append_value(&ray.source);
            for k in 0..3 {
                self.xyz[k].append_value(v.position[k]);
            }
            let s = v.segment.as_ref();
            for k in 0..3 {
                self.end[k].append_option(s.map(|s| s.end[k]));
                self.dir[k].append_option(s.map(|s| s.direction[k]));
                self.normal[k].append_option(v.normal.map(|n| n[k]));
            }
            self.length.append_option(s.map(|s| s.length_mm));
            for e in &v.events {
                self.events.values().append_value(e);
            }
            self.events.append(true);
            self.object.append_option(v.object.as_deref());
            self.face.append_option(v.face.as_deref());
            self.triangle.append_option(v.triangle);
            self.medium.append_option(s.map(|s| s.medium.as_str()));
            self.index.append_option(s.map(|s| s.refractive_index));
            self.absorption
                .append_option(s.map(|s| s.absorption_per_mm));
            self.flux_before.append_value(before);
            self.flux.append_value(v.flux_w);
            before = v.flux_w;
            self.colour.values().append_slice(&v.colour);
            self.colour.append(true);
            self.wavelength.append_option(v.wavelength_nm);
            let hits = s.map_or(&[][..], |s| s.hits.as_slice());
            let missing = || Error::Output("hit column builder".into());
            for h in hits {
                let b = self.hits.values();
                b.field_builder::<StringBuilder>(0)
                    .ok_or_else(missing)?
                    .append_value(&h.detector);
                b.field_builder::<UInt16Builder>(1)
                    .ok_or_else(missing)?
                    .append_value(h.cell[0]);
                b.field_builder::<UInt16Builder>(2)
                    .ok_or_else(missing)?
                    .append_value(h.cell[1]);
                for (i, x) in [h.u, h.v, h.cos, h.flux_w].into_iter().enumerate() {
                    b.field_builder::<Float32Builder>(3 + i)
                        .ok_or_else(missing)?
                        .append_value(x);
                }
                b.append(true);
            }
            self.hits.append(true);
            self.rows += 1;
        }
        Ok(())
    }

    fn finish(&mut self) -> Result<RecordBatch, Error> {
        let mut cols: Vec<ArrayRef> = vec![
            Arc::new(self.ray_id.finish()),
            Arc::new(self.seg.finish()),
            Arc::new(self.run.finish()),
            Arc::new(self.source.finish()),
        ];
        cols.extend(
            self.xyz
                .iter_mut()
                .map(|b| Arc::new(b.finish()) as ArrayRef),
        );
        cols.extend(
            self.end
                .iter_mut()
                .map(|b| Arc::new(b.finish()) as ArrayRef),
        );
        cols.extend(
            self.dir
                .iter_mut()
                .map(|b| Arc::new(b.finish()) as ArrayRef),
        );
        cols.push(Arc::new(self.length.finish()));
        cols.push(Arc::new(self.events.finish()));
        cols.push(Arc::new(self.object.finish()));
        cols.push(Arc::new(self.face.finish()));
        cols.push(Arc::new(self.triangle.finish()));
        cols.extend(
            self.normal
                .iter_mut()
                .map(|b| Arc::new(b.finish()) as ArrayRef),
        );
        cols.push(Arc::new(self.medium.finish()));
        cols.push(Arc::new(self.index.finish()));
        cols.push(Arc::new(self.absorption.finish()));
        cols.push(Arc::new(self.flux_before.finish()));
        cols.push(Arc::new(self.flux.finish()));
        cols.push(Arc::new(self.colour.finish()));
        cols.push(Arc::new(self.wavelength.finish()));
        cols.push(Arc::new(self.hits.finish()));
        self.rows = 0;
        RecordBatch::try_new(trajectory_schema(), cols)
            .map_err(|e| Error::Output(format!("trajectory batch: {e}")))
    }
}

/// A Parquet export in progress: written beside the target and renamed when complete.
pub struct TrajectoryWriter {
    path: PathBuf,
    tmp: PathBuf,
    writer: ArrowWriter<File>,
    columns: Columns,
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

impl TrajectoryWriter {
    pub fn create(path: &Path) -> Result<TrajectoryWriter, Error> {
        let name = path
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or("export");
        let tmp = path.with_file_name(format!(".{name}.tmp"));
        let file = File::create(&tmp)
            .map_err(|e| Error::Output(format!("creating {}: {e}", tmp.display())))?;
        let props = WriterProperties::builder()
            .set_compression(Compression::ZSTD(ZstdLevel::default()))
            .set_created_by(format!("raymap {}", env!("CARGO_PKG_VERSION")))
            .build();
        let writer = ArrowWriter::try_new(file, trajectory_schema(), Some(props))
            .map_err(|e| Error::Output(format!("{}: {e}", tmp.display())))?;
        Ok(TrajectoryWriter {
            path: path.to_path_buf(),
            tmp,
            writer,
            columns: Columns::new(),
            rows: 0,
        })
    }

    fn flush(&mut self) -> Result<(), Error> {
        let batch = self.columns.finish()?;
        self.writer
            .write(&batch)
            .map_err(|e| Error::Output(format!("writing {}: {e}", self.tmp.display())))
    }

    /// Add one ray's rows.
    pub fn add_ray(&mut self, ray: &RayReport) -> Result<(), Error> {
        self.columns.push(ray)?;
        self.rows += ray.vertices.len() as u64;
        if self.columns.rows >= BATCH_ROWS {
            self.flush()?;
        }
        Ok(())
    }

    /// Finish the file and move it into place; returns the rows written.
    pub fn finish(mut self) -> Result<u64, Error> {
        if self.columns.rows > 0 || self.rows == 0 {
            self.flush()?;
        }
        self.writer
            .close()
            .map_err(|e| Error::Output(format!("writing {}: {e}", self.tmp.display())))?;
        std::fs::rename(&self.tmp, &self.path)
            .map_err(|e| Error::Output(format!("writing {}: {e}", self.path.display())))?;
        Ok(self.rows)
    }
}
