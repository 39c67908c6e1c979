//! One exporter for every kind of trajectory file: the extension picks Parquet (decoded, one
//! row per vertex), glTF/GLB (lines with the scene), PNG or SVG (a picture with legend).
//! `raymap export` and the server's downloads both write through it.

use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use std::sync::Arc;

use arrow_array::RecordBatch;
use raymap_format::{ChunkBatches, Manifest};

use crate::gltf::GltfWriter;
use crate::rows::ChunkRows;
use crate::table::{Names, TrajectoryWriter, chunk_batch};
use crate::{ColourBy, Error, Painter, Picture, PictureOptions, Raster, SceneGeometry, Svg};

/// The kind of file, from its extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Parquet,
    Gltf,
    Png,
    Svg,
}

impl Kind {
    /// The kind that `path`'s extension names.
    pub fn of(path: &Path) -> Result<Kind, Error> {
        Ok(match path.extension().and_then(|e| e.to_str()) {
            Some("parquet") => Kind::Parquet,
            Some("gltf" | "glb") => Kind::Gltf,
            Some("png") => Kind::Png,
            Some("svg") => Kind::Svg,
            other => {
                return Err(Error::Output(format!(
                    "{}: the output kind follows the extension: .parquet (decoded trajectories), .gltf or .glb (3D with the scene), .png or .svg (picture){}",
                    path.display(),
                    other.map_or(String::new(), |e| format!("; `.{e}` is none of them"))
                )));
            }
        })
    }
}

enum Sink {
    Table(Box<TrajectoryWriter>),
    Gltf(GltfWriter),
    Png(Picture<Raster>),
    Svg(Picture<Svg<BufWriter<File>>>),
}

/// Rays in, one file out. Pictures are written beside the file and renamed when complete.
pub struct Exporter<'m> {
    path: PathBuf,
    tmp: PathBuf,
    sink: Sink,
    painter: Painter<'m>,
    preparer: Preparer<'m>,
    rays: u64,
    segments: u64,
}

/// The part of an export that can run on several chunks side by side: decoding a chunk's
/// rows, and for a Parquet export building its batch.
#[derive(Debug, Clone)]
pub struct Preparer<'m> {
    manifest: &'m Manifest,
    names: Arc<Names>,
    table: bool,
}

/// A chunk ready for [`Exporter::add`].
#[derive(Debug)]
pub struct Prepared {
    rows: ChunkRows,
    batch: Option<RecordBatch>,
}

impl Preparer<'_> {
    /// Decode the chunk's selected rows (its four tables, `RayMap::chunk_batches_of`).
    pub fn prepare(&self, batches: ChunkBatches) -> Result<Prepared, Error> {
        let rows = ChunkRows::new(self.manifest, batches)?;
        let batch = self
            .table
            .then(|| chunk_batch(&rows, &self.names))
            .transpose()?;
        Ok(Prepared { rows, batch })
    }
}

impl std::fmt::Debug for Exporter<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Exporter")
            .field("path", &self.path)
            .finish_non_exhaustive()
    }
}

/// What was written.
#[derive(Debug, Clone)]
pub struct Exported {
    pub rays: u64,
    pub segments: u64,
    /// A few words on the file: rows, meshes and bytes, or pixels.
    pub what: String,
}

impl<'m> Exporter<'m> {
    pub fn create(
        path: &Path,
        manifest: &'m Manifest,
        scene: &SceneGeometry,
        colour_by: ColourBy,
        picture: PictureOptions,
    ) -> Result<Exporter<'m>, Error> {
        let kind = Kind::of(path)?;
        let tmp = path.with_file_name(format!(
            ".{}.tmp",
            path.file_name()
                .and_then(|n| n.to_str())
                .unwrap_or("export")
        ));
        let created = |e: std::io::Error| Error::Output(format!("creating {}: {e}", tmp.display()));
        let sink = match kind {
            Kind::Parquet => Sink::Table(Box::new(TrajectoryWriter::create(path)?)),
            Kind::Gltf => Sink::Gltf(GltfWriter::create(path, scene)?),
            Kind::Png => Sink::Png(Picture::new(
                Raster::new(picture.width, picture.height),
                scene,
                picture,
            )),
            Kind::Svg => {
                let f = File::create(&tmp).map_err(created)?;
                let canvas = Svg::new(BufWriter::new(f), picture.width, picture.height);
                Sink::Svg(Picture::new(canvas, scene, picture))
            }
        };
        Ok(Exporter {
            path: path.to_path_buf(),
            tmp,
            sink,
            painter: Painter::new(colour_by, manifest),
            preparer: Preparer {
                manifest,
                names: Arc::new(Names::new(manifest)),
                table: kind == Kind::Parquet,
            },
            rays: 0,
            segments: 0,
        })
    }

    /// What decodes chunks for this export, on any thread.
    pub fn preparer(&self) -> Preparer<'m> {
        self.preparer.clone()
    }

    /// Add a prepared chunk's rays, in order.
    pub fn add(&mut self, chunk: Prepared) -> Result<(), Error> {
        let rows = &chunk.rows;
        self.segments += rows.segments() as u64;
        self.rays += rows.rays() as u64;
        if let (Sink::Table(w), Some(batch)) = (&mut self.sink, &chunk.batch) {
            return w.add_batch(batch);
        }
        let colours = self.painter.row_colours(rows, &self.preparer.names)?;
        match &mut self.sink {
            Sink::Table(_) => Ok(()),
            Sink::Gltf(w) => w.add_chunk(rows, &colours),
            Sink::Png(p) => p.add_chunk(rows, &colours),
            Sink::Svg(p) => p.add_chunk(rows, &colours),
        }
    }

    pub fn finish(self) -> Result<Exported, Error> {
        let writing = |e: &dyn std::fmt::Display, p: &Path| {
            Error::Output(format!("writing {}: {e}", p.display()))
        };
        let what = match self.sink {
            Sink::Table(w) => format!("{} rows", w.finish()?),
            Sink::Gltf(w) => {
                let s = w.finish()?;
                format!("{} meshes, {} bytes", s.meshes, s.bytes)
            }
            Sink::Png(p) => {
                let image = p.finish(&self.painter).image();
                let file = File::create(&self.tmp).map_err(|e| writing(&e, &self.tmp))?;
                image.write_png(BufWriter::new(file))?;
                std::fs::rename(&self.tmp, &self.path).map_err(|e| writing(&e, &self.path))?;
                format!("{}x{} pixels", image.width, image.height)
            }
            Sink::Svg(p) => {
                let out = p.finish(&self.painter).finish()?;
                out.into_inner()
                    .map_err(|e| writing(&e.error(), &self.tmp))?;
                std::fs::rename(&self.tmp, &self.path).map_err(|e| writing(&e, &self.path))?;
                "SVG".to_string()
            }
        };
        Ok(Exported {
            rays: self.rays,
            segments: self.segments,
            what,
        })
    }
}
