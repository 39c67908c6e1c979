//! Writing a ray map: the manifest, part files of chunks, per-run detector results.
//!
//! Crash safety comes from two rules. A file is written under a hidden temporary name
//! (`.NAME.tmp`) and renamed when complete and synced, so a reader never opens a half file.
//! A part's `rays` file is renamed last, so its presence commits the part: a reader takes a
//! part only when its `rays` file exists. A killed writer therefore loses at most the parts
//! it had open; [`MapWriter::append`] removes what such a writer left behind.
//!
//! Each [`PartWriter`] owns its files, so any number of them (one per tracing thread) can
//! encode and compress at once; nothing is shared but the directory.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use arrow_array::RecordBatch;

use crate::encode::{EncoderBuffers, FlatWriter};
use crate::error::{Error, Result};
pub use crate::files::{DETECTOR_RESULTS_DIR, parse_part_file_name, part_file_name};
use crate::files::{sync_dir, tmp_name};
use crate::manifest::{Manifest, RunInfo};
use crate::paths::{PATH_FLUX_DIR, PATHS_DIR, PathTables};
use crate::record::ChunkBatches;
use crate::schema::{Table, detector_results_properties, writer_properties};
use crate::store::list_names;

/// Writes one run into a ray map.
#[derive(Debug)]
pub struct MapWriter {
    root: PathBuf,
    manifest: Manifest,
    run: u32,
    spares: Spares,
}

/// Encoder buffers and file buffers of finished parts, for the parts after them: each part
/// file's writer grows several megabytes of buffers, and freeing them with the part gave
/// them back to the system, to be page-faulted and zeroed again by the next part (~30,000
/// page faults in a 2 M-ray trace).
type Spares = std::sync::Arc<std::sync::Mutex<Vec<(EncoderBuffers, Vec<u8>)>>>;

impl MapWriter {
    /// Create a new ray map at `root` (which must not exist or be an empty directory) and
    /// start `run` in it. `run.run` and `run.first_ray_id` are set here.
    pub fn create(root: &Path, manifest: Manifest, run: RunInfo) -> Result<Self> {
        if root.exists() {
            let empty = root.is_dir()
                && std::fs::read_dir(root)
                    .map_err(|e| Error::io(root, e))?
                    .next()
                    .is_none();
            if !empty {
                return Err(Error::AlreadyExists {
                    path: root.to_path_buf(),
                });
            }
        }
        std::fs::create_dir_all(root).map_err(|e| Error::io(root, e))?;
        for t in Table::ALL {
            let d = root.join(t.name());
            std::fs::create_dir_all(&d).map_err(|e| Error::io(&d, e))?;
        }
        let d = root.join(DETECTOR_RESULTS_DIR);
        std::fs::create_dir_all(&d).map_err(|e| Error::io(&d, e))?;
        let mut manifest = Manifest {
            runs: Vec::new(),
            ..manifest
        };
        Self::start(root, &mut manifest, run)?;
        Ok(MapWriter {
            root: root.to_path_buf(),
            run: manifest.runs.len() as u32 - 1,
            manifest,
            spares: Spares::default(),
        })
    }

    /// Open the existing map at `root` and start a new run in it, with ray ids after every
    /// earlier run's. Files left by a killed writer (temporary files, parts without their
    /// commit marker) are removed first. `prepare` sees the existing manifest and the new
    /// run, with its `run` index and `first_ray_id` already set: it may refuse the run (for
    /// example when the scene differs) or settle what depends on the earlier runs (the
    /// tracer derives an appended run's seed from its first ray id).
    pub fn append(
        root: &Path,
        mut run: RunInfo,
        prepare: impl FnOnce(&Manifest, &mut RunInfo) -> Result<()>,
    ) -> Result<Self> {
        let mut manifest = Manifest::read(root)?;
        run.run = u32::try_from(manifest.runs.len())
            .map_err(|_| Error::invalid("too many runs in one map"))?;
        run.first_ray_id = manifest.next_ray_id();
        prepare(&manifest, &mut run)?;
        remove_leftovers(root)?;
        Self::start(root, &mut manifest, run)?;
        Ok(MapWriter {
            root: root.to_path_buf(),
            run: manifest.runs.len() as u32 - 1,
            manifest,
            spares: Spares::default(),
        })
    }

    fn start(root: &Path, manifest: &mut Manifest, mut run: RunInfo) -> Result<()> {
        if run.chunk_rays == 0 || run.part_chunks == 0 {
            return Err(Error::invalid(
                "chunk_rays and part_chunks must be at least 1",
            ));
        }
        if run.colour.channels() == 0 {
            return Err(Error::invalid("a colour space needs at least one channel"));
        }
        run.run = u32::try_from(manifest.runs.len())
            .map_err(|_| Error::invalid("too many runs in one map"))?;
        run.first_ray_id = manifest.next_ray_id();
        run.complete = false;
        run.rays_traced = None;
        manifest.runs.push(run);
        manifest.write(root)
    }

    /// The map's directory.
    pub fn root(&self) -> &Path {
        &self.root
    }

    /// The manifest as it now stands (with this run last).
    pub fn manifest(&self) -> &Manifest {
        &self.manifest
    }

    /// This writer's run.
    pub fn run(&self) -> &RunInfo {
        &self.manifest.runs[self.run as usize]
    }

    /// A writer of part `index` of this run. Distinct indices may be written concurrently.
    pub fn part(&self, index: u32) -> Result<PartWriter> {
        PartWriter::new(&self.root, self.run().clone(), index, self.spares.clone())
    }

    /// Write this run's accumulated detector results (schema
    /// [`crate::schema::detector_results_schema`]), atomically.
    pub fn write_detector_results(&self, batch: &RecordBatch) -> Result<()> {
        write_detector_results_file(&self.root, self.run, batch)
    }

    /// Save the scene's surfaces as triangles (`geometry.parquet`, see [`crate::geometry`]),
    /// atomically. A map keeps the geometry of its first run: appends continue the same
    /// scene, so an existing file is left as it is.
    pub fn write_geometry(&self, facets: &[crate::geometry::Facet]) -> Result<()> {
        let path = self.root.join(crate::geometry::GEOMETRY_FILE);
        if path.exists() {
            return Ok(());
        }
        let batch = crate::geometry::geometry_batch(facets)?;
        let tmp = self.root.join(tmp_name(crate::geometry::GEOMETRY_FILE));
        write_table_file(&tmp, &batch, crate::schema::table_properties("geometry"))?;
        std::fs::rename(&tmp, &path).map_err(|e| Error::io(&path, e))?;
        sync_dir(&self.root)
    }

    /// Mark the run finished with `rays_traced` rays (fewer than requested when a time limit
    /// stopped it) and any settings learnt while tracing.
    pub fn finish(mut self, rays_traced: u64, params: crate::manifest::Params) -> Result<Manifest> {
        let run = &mut self.manifest.runs[self.run as usize];
        run.rays_traced = Some(rays_traced);
        run.complete = true;
        run.params.extend(params);
        self.manifest.write(&self.root)?;
        Ok(self.manifest)
    }
}

/// Write run `run`'s accumulated detector results under `root`, atomically.
pub(crate) fn write_detector_results_file(
    root: &Path,
    run: u32,
    batch: &RecordBatch,
) -> Result<()> {
    let dir = root.join(DETECTOR_RESULTS_DIR);
    let name = format!("run-{run:04}.parquet");

    let tmp = dir.join(tmp_name(&name));
    write_table_file(&tmp, batch, detector_results_properties())?;
    let path = dir.join(name);
    std::fs::rename(&tmp, &path).map_err(|e| Error::io(&path, e))?;
    sync_dir(&dir)
}

/// Write `batch` as one row group of a new file at `path` with the format's encoder (every
/// page with its CRC-32), and sync it. For the small tables beside the part files: detector
/// results and grids, geometry, path tables.
pub(crate) fn write_table_file(
    path: &Path,
    batch: &RecordBatch,
    props: parquet::file::properties::WriterProperties,
) -> Result<()> {
    let file = File::create(path).map_err(|e| Error::io(path, e))?;
    let mut w = FlatWriter::try_new(BufWriter::new(file), batch.schema(), props)
        .map_err(|e| Error::corrupt(path, e.to_string()))?;
    w.write(batch).map_err(|e| parquet_io(path, e))?;
    sync_closed(w.into_inner(), path)
}

fn parquet_io(path: &Path, e: parquet::errors::ParquetError) -> Error {
    match e {
        parquet::errors::ParquetError::External(inner) => {
            match inner.downcast::<std::io::Error>() {
                Ok(io) => Error::io(path, *io),
                Err(other) => Error::Io {
                    path: path.to_path_buf(),
                    source: std::io::Error::other(other),
                },
            }
        }
        other => Error::Io {
            path: path.to_path_buf(),
            source: std::io::Error::other(other),
        },
    }
}

/// Sync the file a Parquet writer gave back once closed (its footer written).
fn sync_closed(closed: parquet::errors::Result<BufWriter<File>>, path: &Path) -> Result<()> {
    let buf = closed.map_err(|e| parquet_io(path, e))?;
    let file = buf
        .into_inner()
        .map_err(|e| Error::io(path, e.into_error()))?;
    file.sync_all().map_err(|e| Error::io(path, e))
}

/// Remove temporary files and uncommitted parts (no `rays` file) left by a killed writer,
/// and return what was removed. Only safe while no writer is working on the map.
/// On an object store too (`raymap verify --repair s3://...`).
fn remove_leftovers(root: &Path) -> Result<Vec<PathBuf>> {
    let committed: std::collections::HashSet<String> = list_names(&root.join(Table::Rays.name()))?
        .into_iter()
        .filter(|n| parse_part_file_name(n).is_some())
        .collect();
    let mut removed = Vec::new();
    let dirs = Table::ALL
        .iter()
        .chain(&Table::OPTIONAL)
        .map(|t| (root.join(t.name()), true))
        .chain([
            (root.join(PATHS_DIR), true),
            (root.join(PATH_FLUX_DIR), true),
        ]);
    for (dir, parts) in dirs.chain(std::iter::once((root.join(DETECTOR_RESULTS_DIR), false))) {
        for name in list_names(&dir)? {
            let stale = (name.starts_with('.') && name.ends_with(".tmp"))
                || (parts && parse_part_file_name(&name).is_some() && !committed.contains(&name));
            if stale {
                let p = dir.join(&name);
                crate::store::remove(&p)?;
                removed.push(p);
            }
        }
    }
    Ok(removed)
}

impl MapWriter {
    /// Remove what a killed writer left (temporary files, table files of parts that were
    /// never committed), which other Parquet readers globbing a table directory would
    /// otherwise see. Returns the removed paths. Run it only while no trace writes to the map.
    pub fn remove_uncommitted(root: &Path) -> Result<Vec<PathBuf>> {
        Manifest::read(root)?;
        remove_leftovers(root)
    }
}

/// The writer of one table file of a part: the format's own encoder.
type TableWriter = FlatWriter<FileSink>;

/// Bytes a table file collects before writing them to the file.
const SINK_BYTES: usize = 1 << 20;

/// A buffered file whose buffer can be handed on to the next file (`BufWriter` keeps its
/// own).
#[derive(Debug)]
struct FileSink {
    file: File,
    buf: Vec<u8>,
}

impl FileSink {
    fn write_buffer(&mut self) -> std::io::Result<()> {
        if !self.buf.is_empty() {
            self.file.write_all(&self.buf)?;
            self.buf.clear();
        }
        Ok(())
    }

    /// Write what is buffered, and give back the file and the (empty) buffer.
    fn into_parts(mut self) -> std::io::Result<(File, Vec<u8>)> {
        self.write_buffer()?;
        Ok((self.file, self.buf))
    }
}

impl Write for FileSink {
    fn write(&mut self, data: &[u8]) -> std::io::Result<usize> {
        if self.buf.len() + data.len() > SINK_BYTES {
            self.write_buffer()?;
        }
        if data.len() >= SINK_BYTES {
            self.file.write_all(data)?;
        } else {
            self.buf.extend_from_slice(data);
        }
        Ok(data.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.write_buffer()?;
        self.file.flush()
    }
}

/// Writes the chunks of one part: one Parquet file per table, one row group per chunk.
#[derive(Debug)]
pub struct PartWriter {
    files: Vec<(Table, PathBuf, PathBuf, TableWriter)>,
    chunks: usize,
    dirs: Vec<PathBuf>,
    spares: Spares,
    /// The map's directory and the part's file name, for its path tables.
    root: PathBuf,
    name: String,
    paths: Option<PathTables>,
}

impl PartWriter {
    fn new(root: &Path, run: RunInfo, index: u32, spares: Spares) -> Result<Self> {
        let name = part_file_name(run.run, index);
        let mut files = Vec::new();
        let mut dirs = Vec::new();
        // The optional tables the run writes go before `rays`, whose rename commits.
        let tables = [Table::Segments, Table::Colours, Table::Hits]
            .into_iter()
            .chain(run.polarization.then_some(Table::Polarization))
            .chain([Table::Rays]);
        for t in tables {
            let dir = root.join(t.name());
            if Table::OPTIONAL.contains(&t) {
                std::fs::create_dir_all(&dir).map_err(|e| Error::io(&dir, e))?;
            }
            let tmp = dir.join(tmp_name(&name));
            let path = dir.join(&name);
            if path.exists() {
                return Err(Error::AlreadyExists { path });
            }
            let file = File::create(&tmp).map_err(|e| Error::io(&tmp, e))?;
            let schema = t.schema();
            let meta = vec![
                ("raymap.run".to_string(), run.run.to_string()),
                ("raymap.part".to_string(), index.to_string()),
                (
                    "raymap.colour_space".to_string(),
                    run.colour.name().to_string(),
                ),
                (
                    "raymap.colour_channels".to_string(),
                    run.colour.channels().to_string(),
                ),
            ];
            let props = writer_properties(t, &schema, meta);
            let spare = spares.lock().unwrap_or_else(|e| e.into_inner()).pop();
            let (buffers, mut buf) = spare.map_or((None, Vec::new()), |(e, b)| (Some(e), b));
            buf.clear();
            buf.reserve(SINK_BYTES);
            let sink = FileSink { file, buf };
            let w = FlatWriter::try_new_reusing(sink, schema, props, buffers)
                .map_err(|e| parquet_io(&tmp, e))?;
            files.push((t, tmp, path, w));
            dirs.push(dir);
        }
        Ok(PartWriter {
            files,
            chunks: 0,
            dirs,
            spares,
            root: root.to_path_buf(),
            name,
            paths: None,
        })
    }

    /// The part's path tables ([`crate::paths`]: the steps and the detector sums), written
    /// when the part is committed, before its `rays` file.
    pub fn set_paths(&mut self, tables: PathTables) {
        self.paths = Some(tables);
    }

    /// Write one chunk: a row group in each table (none in a table where the chunk has no
    /// rows, such as `hits` for a chunk without detector hits).
    pub fn write_chunk(&mut self, chunk: &ChunkBatches) -> Result<()> {
        for (table, tmp, _, w) in &mut self.files {
            let Some(batch) = chunk.get(*table) else {
                return Err(Error::invalid(format!(
                    "the run stores `{}` rows, and a chunk came without them",
                    table.name()
                )));
            };
            if batch.num_rows() == 0 {
                continue;
            }
            w.write(batch).map_err(|e| parquet_io(tmp, e))?;
        }
        self.chunks += 1;
        Ok(())
    }

    /// Chunks written so far.
    pub fn chunks(&self) -> usize {
        self.chunks
    }

    /// Close and commit the part: footers written, files synced, renamed with `rays` last.
    /// A part with no chunk leaves no file.
    pub fn finish(self) -> Result<()> {
        let empty = self.chunks == 0;
        let mut renames = Vec::new();
        for (_, tmp, path, w) in self.files {
            let (sink, buffers) = w
                .into_inner_and_buffers()
                .map_err(|e| parquet_io(&tmp, e))?;
            let (file, buf) = sink.into_parts().map_err(|e| Error::io(&tmp, e))?;
            file.sync_all().map_err(|e| Error::io(&tmp, e))?;
            self.spares
                .lock()
                .unwrap_or_else(|e| e.into_inner())
                .push((buffers, buf));
            if empty {
                std::fs::remove_file(&tmp).map_err(|e| Error::io(&tmp, e))?;
            } else {
                renames.push((tmp, path));
            }
        }
        let mut dirs = self.dirs;
        if let Some(tables) = self.paths.filter(|_| !empty) {
            // Written whole before any rename, and renamed before `rays`: a committed part of
            // 1.3 always has its table (and of 1.7 its flux table), an uncommitted one's are
            // leftovers. The flux table goes first: a part with steps but no flux table is
            // one of a writer before 1.7, whose flux comes from `hits`.
            for (table, batch) in [(PATHS_DIR, &tables.steps), (PATH_FLUX_DIR, &tables.flux)] {
                let dir = self.root.join(table);
                std::fs::create_dir_all(&dir).map_err(|e| Error::io(&dir, e))?;
                let tmp = dir.join(tmp_name(&self.name));
                write_table_file(&tmp, batch, crate::schema::table_properties(table))?;
                renames.insert(0, (tmp, dir.join(&self.name)));
                dirs.push(dir);
            }
        }
        for (tmp, path) in renames {
            std::fs::rename(&tmp, &path).map_err(|e| Error::io(&path, e))?;
        }
        for d in &dirs {
            sync_dir(d)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_sink_writes_every_byte_in_order_and_hands_back_its_buffer() {
        let dir = tempfile::tempdir().expect("tmp");
        let path = dir.path().join("f");
        let mut sink = FileSink {
            file: File::create(&path).expect("create"),
            buf: Vec::new(),
        };
        // Small writes that fill the buffer past its size, one larger than the buffer
        // (written through), and a tail left buffered until the end.
        let mut expected = Vec::new();
        let pieces: Vec<Vec<u8>> = vec![
            vec![1; 1000],
            vec![2; SINK_BYTES - 500],
            vec![3; 2 * SINK_BYTES + 7],
            vec![4; 10],
        ];
        for p in &pieces {
            sink.write_all(p).expect("write");
            expected.extend_from_slice(p);
        }
        let (file, buf) = sink.into_parts().expect("close");
        drop(file);
        assert!(buf.is_empty());
        assert_eq!(std::fs::read(&path).expect("read"), expected);
    }
}
