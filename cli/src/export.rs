//! `raymap export`: selected trajectories to Parquet, glTF, PNG or SVG, streamed: the ids
//! come from the selection in order, each chunk of the map is decoded once, and every ray is
//! handed to the output as soon as it is decoded.

use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

use anyhow::{Context, Result};
use raymap_format::{RayMap, RayRecord, report};
use raymap_sql::datafusion::arrow::array::{Array, UInt64Array};
use raymap_view::gltf::GltfWriter;
use raymap_view::table::TrajectoryWriter;
use raymap_view::{Painter, Picture, PictureOptions, Raster, SceneGeometry, Svg};

use crate::outln;
use crate::query::{OpenArgs, open};

/// What `raymap export` was asked for.
#[derive(Debug)]
pub struct ExportArgs<'a> {
    pub map: &'a Path,
    pub criterion: Option<&'a str>,
    pub limit: Option<usize>,
    pub output: &'a Path,
    pub colour_by: raymap_view::ColourBy,
    pub picture: PictureOptions,
    pub open: OpenArgs,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Parquet,
    Gltf,
    Png,
    Svg,
}

fn kind_of(path: &Path) -> Result<Kind> {
    Ok(match path.extension().and_then(|e| e.to_str()) {
        Some("parquet") => Kind::Parquet,
        Some("gltf" | "glb") => Kind::Gltf,
        Some("png") => Kind::Png,
        Some("svg") => Kind::Svg,
        other => anyhow::bail!(
            "{}: the output kind follows the extension: .parquet (decoded trajectories), .gltf or .glb (3D with the scene), .png or .svg (picture){}",
            path.display(),
            other.map_or(String::new(), |e| format!("; `.{e}` is none of them"))
        ),
    })
}

enum Sink {
    Table(Box<TrajectoryWriter>),
    Gltf(GltfWriter),
    Png(Picture<Raster>),
    Svg(Picture<Svg<BufWriter<File>>>),
}

/// Decodes each chunk of the map once, for ids that come in ascending order.
struct Rays<'m> {
    map: &'m RayMap,
    chunk: Option<usize>,
    rays: Vec<RayRecord>,
}

impl Rays<'_> {
    fn get(&mut self, id: u64) -> Result<Option<&RayRecord>> {
        let chunks = self.map.chunks();
        let c = chunks.partition_point(|c| c.last_ray < id);
        if c >= chunks.len() || chunks[c].first_ray > id {
            return Ok(None);
        }
        if self.chunk != Some(c) {
            self.rays = self.map.chunk_rays(&chunks[c])?;
            self.chunk = Some(c);
        }
        Ok(self
            .rays
            .binary_search_by_key(&id, |r| r.id)
            .ok()
            .map(|i| &self.rays[i]))
    }
}

/// Hand every selected ray (all saved rays without a criterion), in ray id order, to `each`;
/// at most `limit` of them.
pub fn for_each_selected(
    selector: &raymap_sql::Selector,
    criterion: Option<&str>,
    limit: Option<usize>,
    mut each: impl FnMut(&RayRecord) -> Result<()>,
) -> Result<()> {
    let map = selector.map();
    match criterion {
        Some(text) => {
            let node = selector.bind(text)?;
            let plan = selector.plan(&node, limit)?;
            let mut rays = Rays {
                map,
                chunk: None,
                rays: Vec::new(),
            };
            selector.try_for_each_batch(plan, |batch| -> Result<()> {
                let ids = batch
                    .column(0)
                    .as_any()
                    .downcast_ref::<UInt64Array>()
                    .context("selection returned no ray ids")?;
                for i in 0..ids.len() {
                    if let Some(ray) = rays.get(ids.value(i))? {
                        each(ray)?;
                    }
                }
                Ok(())
            })
        }
        None => {
            let limit = limit.map_or(u64::MAX, |n| n as u64);
            let mut taken = 0u64;
            for chunk in map.chunks() {
                for ray in map.chunk_rays(chunk)? {
                    if taken >= limit {
                        return Ok(());
                    }
                    each(&ray)?;
                    taken += 1;
                }
            }
            Ok(())
        }
    }
}

pub fn export(a: ExportArgs<'_>) -> Result<()> {
    let kind = kind_of(a.output)?;
    let selector = open(a.map, a.open)?;
    let map = selector.map();
    let manifest = map.manifest();
    let facets = raymap_format::geometry::read_geometry(map.root())?;
    if facets.is_none() && kind != Kind::Parquet {
        eprintln!(
            "note: {} was written before maps saved their geometry; only detectors are drawn (trace it again to see the scene)",
            a.map.display()
        );
    }
    let scene = SceneGeometry::new(manifest, facets);
    let tmp = a.output.with_file_name(format!(
        ".{}.tmp",
        a.output
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or("export")
    ));
    let mut sink = match kind {
        Kind::Parquet => Sink::Table(Box::new(TrajectoryWriter::create(a.output)?)),
        Kind::Gltf => Sink::Gltf(GltfWriter::create(a.output, &scene)?),
        Kind::Png => Sink::Png(Picture::new(
            Raster::new(a.picture.width, a.picture.height),
            &scene,
            a.picture.clone(),
        )),
        Kind::Svg => {
            let f = File::create(&tmp).with_context(|| format!("creating {}", tmp.display()))?;
            let canvas = Svg::new(BufWriter::new(f), a.picture.width, a.picture.height);
            Sink::Svg(Picture::new(canvas, &scene, a.picture.clone()))
        }
    };
    let mut painter = Painter::new(a.colour_by, manifest);
    let mut exported = 0u64;
    let mut segments = 0u64;
    for_each_selected(&selector, a.criterion, a.limit, |ray| {
        let r = report::build(manifest, ray);
        segments += r.vertices.len().saturating_sub(1) as u64;
        match &mut sink {
            Sink::Table(w) => w.add_ray(&r)?,
            Sink::Gltf(w) => w.add_ray(&r, &mut painter)?,
            Sink::Png(p) => p.add_ray(&r, &mut painter),
            Sink::Svg(p) => p.add_ray(&r, &mut painter),
        }
        exported += 1;
        Ok(())
    })?;
    let what = match sink {
        Sink::Table(w) => format!("{} rows", w.finish()?),
        Sink::Gltf(w) => {
            let s = w.finish()?;
            format!("{} meshes, {} bytes", s.meshes, s.bytes)
        }
        Sink::Png(p) => {
            let image = p.finish(&painter).image();
            let file = File::create(&tmp).with_context(|| format!("creating {}", tmp.display()))?;
            image
                .write_png(BufWriter::new(file))
                .with_context(|| format!("writing {}", tmp.display()))?;
            std::fs::rename(&tmp, a.output)
                .with_context(|| format!("writing {}", a.output.display()))?;
            format!("{}x{} pixels", image.width, image.height)
        }
        Sink::Svg(p) => {
            let out = p.finish(&painter).finish()?;
            out.into_inner()
                .map_err(|e| anyhow::anyhow!("writing {}: {}", tmp.display(), e.error()))?;
            std::fs::rename(&tmp, a.output)
                .with_context(|| format!("writing {}", a.output.display()))?;
            "SVG".to_string()
        }
    };
    outln!(
        "exported {exported} rays ({segments} segments) to {} ({what})",
        a.output.display()
    );
    Ok(())
}
