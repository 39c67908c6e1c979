//! One exporter for every kind of trajectory file: the extension picks Parquet (decoded, one
//! row per vertex), glTF/GLB (lines with the scene), PNG or SVG (a picture with legend).
//! `raymap export` and the server's downloads both write through it.

use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use raymap_format::Manifest;
use raymap_format::report::RayReport;

use crate::gltf::GltfWriter;
use crate::table::TrajectoryWriter;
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
    rays: u64,
    segments: u64,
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
            rays: 0,
            segments: 0,
        })
    }

    pub fn add_ray(&mut self, r: &RayReport) -> Result<(), Error> {
        self.segments += r.vertices.len().saturating_sub(1) as u64;
        match &mut self.sink {
            Sink::Table(w) => w.add_ray(r)?,
            Sink::Gltf(w) => w.add_ray(r, &mut self.painter)?,
            Sink::Png(p) => p.add_ray(r, &mut self.painter),
            Sink::Svg(p) => p.add_ray(r, &mut self.painter),
        }
        self.rays += 1;
        Ok(())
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
