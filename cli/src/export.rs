//! `raymap export`: selected trajectories to Parquet, glTF, PNG or SVG, streamed: the ids
//! come from the selection in order, each chunk of the map is decoded once, and every ray is
//! handed to the output as soon as it is decoded.

use std::path::Path;

use anyhow::Result;
use raymap_view::export::Exporter;
use raymap_view::{PictureOptions, SceneGeometry};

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

pub fn export(a: ExportArgs<'_>) -> Result<()> {
    let kind = raymap_view::export::Kind::of(a.output)?;
    let selector = open(a.map, a.open)?;
    let map = selector.map();
    let manifest = map.manifest();
    let facets = raymap_format::geometry::read_geometry(map.root())?;
    if facets.is_none() && kind != raymap_view::export::Kind::Parquet {
        eprintln!(
            "note: {} was written before maps saved their geometry; only detectors are drawn (trace it again to see the scene)",
            a.map.display()
        );
    }
    let scene = SceneGeometry::new(manifest, facets);
    let mut out = Exporter::create(a.output, manifest, &scene, a.colour_by, a.picture)?;
    let node = a.criterion.map(|c| selector.bind(c)).transpose()?;
    let preparer = out.preparer();
    let prepare = |b| -> Result<_> { Ok(preparer.prepare(b)?) };
    let add = |chunk| -> Result<()> { Ok(out.add(chunk)?) };
    // With a limit, a sample of whole chunks where the selection holds more.
    let sample =
        raymap_sql::rays::for_each_chunk_up_to(&selector, node.as_ref(), a.limit, prepare, add)?;
    let done = out.finish()?;
    let (exported, segments, what) = (done.rays, done.segments, done.what);
    outln!(
        "exported {exported} rays ({segments} segments) to {} ({what})",
        a.output.display()
    );
    if let Some(line) = sample.and_then(|s| s.shortfall()) {
        outln!("{line}");
    }
    Ok(())
}
