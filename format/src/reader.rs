//! Reading a ray map: parts, row groups, chosen columns, whole rays, and verification.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use arrow_array::{Array, RecordBatch, UInt16Array, UInt32Array, UInt64Array};
use parquet::arrow::ProjectionMask;
use parquet::arrow::arrow_reader::{
    ArrowPredicateFn, ArrowReaderMetadata, ArrowReaderOptions, ParquetRecordBatchReaderBuilder,
    RowFilter,
};
use parquet::file::statistics::Statistics;

use crate::FORMAT_MAJOR;
use crate::error::{Error, Result};
use crate::files::{DETECTOR_RESULTS_DIR, parse_part_file_name};
use crate::manifest::Manifest;
use crate::paths::{DetectorSums, PATH_FLUX_DIR, PATHS_DIR, PathStep};
use crate::record::{ChunkBatches, RayRecord, RayStates, column, decode_rays};
use crate::schema::{Table, detector_results_schema};
use crate::store::{self, Source, list_names};

/// How to treat damaged parts when opening.
#[derive(Debug, Clone, Copy, Default)]
pub struct OpenOptions {
    /// Leave damaged parts out (listed by [`RayMap::damaged`]) instead of failing.
    pub skip_damaged: bool,
    /// Open only the parts `p` with `p % count == index`: one share of a selection run on
    /// many machines (a ray never spans parts, so the shares' ids together are the whole
    /// map's). The map's detector results stay the whole run's.
    pub parts: Option<crate::manifest::ShardInfo>,
}

/// One table file of a part.
#[derive(Debug, Clone)]
pub struct TableFile {
    pub path: PathBuf,
    /// Size on disk in bytes.
    pub bytes: u64,
    /// Row groups in file order, with the ray-id range each covers.
    pub row_groups: Vec<RowGroup>,
    meta: ArrowReaderMetadata,
}

/// A row group (a chunk of rays, or its rows in one table).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RowGroup {
    pub first_ray: u64,
    pub last_ray: u64,
    pub rows: u64,
}

/// A committed part: one file per table (and the optional tables' files it has).
#[derive(Debug, Clone)]
pub struct Part {
    pub run: u32,
    pub index: u32,
    pub files: BTreeMap<Table, TableFile>,
    /// The part's path table (`paths/`, format 1.3), when it has one.
    pub paths: Option<PathBuf>,
    /// Its size in bytes, as listed when the map was opened (0 without one).
    pub paths_bytes: u64,
    /// The paths' detector sums (`path_flux/`, format 1.7), where the part has them; a part
    /// with a path table but none of these was written before 1.7.
    pub path_flux: Option<PathBuf>,
    pub path_flux_bytes: u64,
}

impl Part {
    /// The part's file of `table`.
    pub fn file(&self, table: Table) -> &TableFile {
        // Every table is present: `open_part` refuses a part that lacks one.
        &self.files[&table]
    }

    /// The part's file of an optional table ([`Table::OPTIONAL`]), where it has one.
    pub fn optional(&self, table: Table) -> Option<&TableFile> {
        self.files.get(&table)
    }

    /// The row groups (chunks) of the part's `rays` file that have a ray without a path key:
    /// rays past the part's path cap, or every chunk of a part written before format 1.3.
    /// From the footer's null counts; a row group without them counts as unindexed.
    pub fn unindexed_chunks(&self) -> Vec<RowGroup> {
        let file = self.file(Table::Rays);
        let column = file.meta.schema().index_of("path").ok();
        let groups = file.meta.metadata().row_groups();
        file.row_groups
            .iter()
            .zip(groups)
            .filter(|(_, rg)| {
                column
                    .and_then(|c| rg.column(c).statistics())
                    .and_then(|s| s.null_count_opt())
                    .is_none_or(|n| n > 0)
            })
            .map(|(g, _)| *g)
            .collect()
    }

    /// The part's rays in id order with their path keys ([`NO_KEY`] where a ray has none,
    /// every ray of a file before 1.3). Where the ids run without a gap through the file (as
    /// the tracer writes them) only `rays.path` is read, and the ids follow from positions.
    pub fn path_keys(&self) -> Result<PathKeys> {
        let table = self.file(Table::Rays);
        let path = &table.path;
        let f = store::open_sized(path, table.bytes)?;
        let builder = ParquetRecordBatchReaderBuilder::new_with_metadata(f, table.meta.clone())
            .with_batch_size(1 << 16);
        let has_path = builder.schema().column_with_name("path").is_some();
        let first = table.row_groups.first().map_or(0, |g| g.first_ray);
        let mut next = first;
        let positional = table.row_groups.iter().all(|g| {
            let ok = g.first_ray == next && g.last_ray - g.first_ray + 1 == g.rows;
            next = g.last_ray.saturating_add(1);
            ok
        });
        let columns: &[&str] = match (has_path, positional) {
            (true, true) => &["path"],
            (true, false) => &["ray_id", "path"],
            _ => &["ray_id"],
        };
        let mask = ProjectionMask::columns(builder.parquet_schema(), columns.iter().copied());
        let n = usize::try_from(self.rays()).unwrap_or(0);
        let mut out = PathKeys {
            ids: (!positional).then(|| Vec::with_capacity(n)),
            first,
            keys: Vec::with_capacity(n),
        };
        let reader = builder
            .with_projection(mask)
            .build()
            .map_err(|e| Error::corrupt(path, e.to_string()))?;
        for b in reader {
            let b = b.map_err(|e| Error::corrupt(path, e.to_string()))?;
            if let Some(ids) = &mut out.ids {
                ids.extend_from_slice(column::<UInt64Array>(&b, "ray_id", path)?.values());
            }
            if has_path {
                let k = column::<UInt64Array>(&b, "path", path)?;
                if k.null_count() == 0 {
                    out.keys.extend_from_slice(k.values());
                } else {
                    out.keys.extend(k.iter().map(|k| k.unwrap_or(NO_KEY)));
                }
            } else {
                out.keys.extend(std::iter::repeat_n(NO_KEY, b.num_rows()));
            }
        }
        if out.keys.len() != n {
            return Err(Error::corrupt(
                path,
                format!("{} rows, its row groups say {n}", out.keys.len()),
            ));
        }
        Ok(out)
    }

    /// The part's path table, `None` where it has none. Read with the size listed when the
    /// map was opened: on a store, one request.
    pub fn path_table(&self) -> Option<Result<Vec<TablePath>>> {
        let path = self.paths.as_ref()?;
        Some(store::open_sized(path, self.paths_bytes).and_then(|f| path_table_of(path, f)))
    }

    /// The part's path flux table (format 1.7), `None` where it has none (or no path table,
    /// which it belongs to).
    pub fn path_flux_table(&self) -> Option<Result<Vec<PathFlux>>> {
        self.paths.as_ref()?;
        let path = self.path_flux.as_ref()?;
        Some(store::open_sized(path, self.path_flux_bytes).and_then(|f| path_flux_of(path, f)))
    }

    /// The first and last ray id of the part (`None` for a part without rays).
    pub fn ray_span(&self) -> Option<(u64, u64)> {
        let g = &self.file(Table::Rays).row_groups;
        g.first()
            .zip(g.last())
            .map(|(a, b)| (a.first_ray, b.last_ray))
    }

    /// Rays in the part.
    pub fn rays(&self) -> u64 {
        self.file(Table::Rays)
            .row_groups
            .iter()
            .map(|g| g.rows)
            .sum()
    }
}

/// A ray without a path key, in [`PathKeys::keys`].
pub const NO_KEY: u64 = u64::MAX;

/// A part's rays in id order and their path keys ([`Part::path_keys`]).
#[derive(Debug, Clone)]
pub struct PathKeys {
    /// The ids, where they are not `first..first + n`.
    pub ids: Option<Vec<u64>>,
    pub first: u64,
    /// Each ray's key, [`NO_KEY`] for none.
    pub keys: Vec<u64>,
}

impl PathKeys {
    /// The id of the ray at position `i`.
    pub fn id(&self, i: usize) -> u64 {
        match &self.ids {
            Some(ids) => ids[i],
            None => self.first + i as u64,
        }
    }

    /// The position of ray `id`, if the part has it.
    pub fn position(&self, id: u64) -> Option<usize> {
        match &self.ids {
            Some(ids) => ids.binary_search(&id).ok(),
            None => id
                .checked_sub(self.first)
                .and_then(|i| usize::try_from(i).ok())
                .filter(|&i| i < self.keys.len()),
        }
    }
}

/// A chunk of rays: row group `row_group` of part `part`'s `rays` file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ChunkRef {
    pub part: usize,
    pub row_group: usize,
    pub first_ray: u64,
    pub last_ray: u64,
}

/// An open ray map.
#[derive(Debug)]
pub struct RayMap {
    root: PathBuf,
    manifest: Manifest,
    parts: Vec<Part>,
    chunks: Vec<ChunkRef>,
    damaged: Vec<Error>,
    uncommitted: Vec<PathBuf>,
}

impl RayMap {
    /// Open the map at `root`, failing on the first damaged part.
    pub fn open(root: impl AsRef<Path>) -> Result<Self> {
        Self::open_with(root, OpenOptions::default())
    }

    /// Open the map at `root`. Only committed parts are read (see [`crate::writer`]).
    pub fn open_with(root: impl AsRef<Path>, options: OpenOptions) -> Result<Self> {
        let root = root.as_ref().to_path_buf();
        let manifest = Manifest::read(&root)?;
        let rays_dir = root.join(Table::Rays.name());
        // An object store has no directories: a remote map with no part has no `rays/`.
        if !store::is_remote(&root) && !rays_dir.is_dir() {
            return Err(Error::MissingFile {
                path: rays_dir,
                table: Table::Rays.name(),
            });
        }
        // Every table directory listed once, with sizes: a part's files are then opened
        // without a request each to find out whether they exist and how long they are.
        let mut sizes: BTreeMap<PathBuf, u64> = BTreeMap::new();
        let mut committed: Vec<(u32, u32, String)> = Vec::new();
        for (n, len) in store::list_sizes(&rays_dir)? {
            if let Some((r, i)) = parse_part_file_name(&n) {
                sizes.insert(rays_dir.join(&n), len);
                committed.push((r, i, n));
            }
        }
        let mut uncommitted = Vec::new();
        // Listed after `rays` (a part's other files are renamed before its `rays` file, so a
        // part committed meanwhile has them all), side by side: on a store each listing is
        // a round trip.
        let dirs: Vec<PathBuf> = [Table::Segments, Table::Colours, Table::Hits]
            .into_iter()
            .chain(Table::OPTIONAL)
            .map(|t| root.join(t.name()))
            .chain([root.join(PATHS_DIR), root.join(PATH_FLUX_DIR)])
            .collect();
        let workers = if store::is_remote(&root) {
            dirs.len()
        } else {
            1
        };
        let listings = store::parallel_map(dirs.len(), workers, |i| store::list_sizes(&dirs[i]));
        for (dir, listing) in dirs.iter().zip(listings) {
            for (n, len) in listing? {
                if parse_part_file_name(&n).is_none() {
                    continue;
                }
                if committed.iter().any(|c| c.2 == n) {
                    sizes.insert(dir.join(&n), len);
                } else {
                    uncommitted.push(dir.join(n));
                }
            }
        }
        // A share of the parts (after the uncommitted ones were told apart by every name).
        if let Some(share) = options.parts {
            committed.retain(|(_, i, _)| share.holds(u64::from(*i)));
        }
        let opened = open_parts(&root, &committed, &manifest, &sizes);
        let mut parts = Vec::new();
        let mut damaged = Vec::new();
        for p in opened {
            match p {
                Ok(p) => parts.push(p),
                Err(e) if options.skip_damaged => damaged.push(e),
                Err(e) => return Err(e),
            }
        }
        let chunks = chunks_of(&parts);
        if let Some(w) = chunks.windows(2).find(|w| w[1].first_ray <= w[0].last_ray) {
            let a = &parts[w[0].part].file(Table::Rays).path;
            let b = &parts[w[1].part].file(Table::Rays).path;
            return Err(Error::corrupt(
                b,
                format!("ray ids overlap those of {}", a.display()),
            ));
        }
        Ok(RayMap {
            root,
            manifest,
            parts,
            chunks,
            damaged,
            uncommitted,
        })
    }

    /// The map's directory.
    pub fn root(&self) -> &Path {
        &self.root
    }

    pub fn manifest(&self) -> &Manifest {
        &self.manifest
    }

    /// Committed, readable parts, ordered by (run, index).
    pub fn parts(&self) -> &[Part] {
        &self.parts
    }

    /// All chunks in ray-id order.
    pub fn chunks(&self) -> &[ChunkRef] {
        &self.chunks
    }

    /// Parts left out because they are damaged (only with `skip_damaged`).
    pub fn damaged(&self) -> &[Error] {
        &self.damaged
    }

    /// Leave out the part that `file` (one of its table files or its path table) belongs to,
    /// as damaged by `why`: what a reader does with `skip_damaged` when a page of the part is
    /// found damaged while a query runs, before it runs the query again. `false` when no
    /// open part has that file.
    pub fn leave_out(&mut self, file: &Path, why: Error) -> bool {
        let Some(i) = self.parts.iter().position(|p| {
            p.paths.as_deref() == Some(file)
                || p.path_flux.as_deref() == Some(file)
                || p.files.values().any(|f| f.path == file)
        }) else {
            return false;
        };
        self.parts.remove(i);
        self.chunks = chunks_of(&self.parts);
        self.damaged.push(why);
        true
    }

    /// Saved rays that the damaged parts left out: the rays the manifest says were saved
    /// less those the open parts hold (0 when no part was left out).
    pub fn rays_left_out(&self) -> u64 {
        if self.damaged.is_empty() {
            return 0;
        }
        self.manifest.saved_rays().saturating_sub(self.ray_count())
    }

    /// Table files of parts that were never committed (a writer was killed); readers ignore
    /// them and the next append removes them.
    pub fn uncommitted(&self) -> &[PathBuf] {
        &self.uncommitted
    }

    /// Saved rays in the map.
    pub fn ray_count(&self) -> u64 {
        self.parts.iter().map(Part::rays).sum()
    }

    /// Rows in `table`.
    pub fn row_count(&self, table: Table) -> u64 {
        self.parts
            .iter()
            .filter_map(|p| p.files.get(&table))
            .map(|f| f.row_groups.iter().map(|g| g.rows).sum::<u64>())
            .sum()
    }

    /// Read `columns` (all when `None`) of row groups `row_groups` (all when `None`) of
    /// `table` in `part`.
    pub fn read(
        &self,
        table: Table,
        part: &Part,
        row_groups: Option<Vec<usize>>,
        columns: Option<&[&str]>,
    ) -> Result<Vec<RecordBatch>> {
        self.read_rays_rows(table, part, row_groups, columns, None)
    }

    /// [`RayMap::read`] of the rows of rays `keep` only (ascending ids), where given: the
    /// `ray_id` column is decoded first, and the other columns only at its matching rows
    /// (the parquet crate's row filter), so a few rays of a chunk cost little more than
    /// the pages' decompression.
    fn read_rays_rows(
        &self,
        table: Table,
        part: &Part,
        row_groups: Option<Vec<usize>>,
        columns: Option<&[&str]>,
        keep: Option<&Arc<Vec<u64>>>,
    ) -> Result<Vec<RecordBatch>> {
        let file = part.files.get(&table).ok_or_else(|| {
            Error::invalid(format!(
                "part {} of run {} has no `{}` table",
                part.index,
                part.run,
                table.name()
            ))
        })?;
        let f = store::open_sized(&file.path, file.bytes)?;
        let mut b = ParquetRecordBatchReaderBuilder::new_with_metadata(f, file.meta.clone())
            .with_batch_size(64 * 1024);
        if let Some(keep) = keep {
            let id = file
                .meta
                .schema()
                .index_of("ray_id")
                .map_err(|_| Error::corrupt(&file.path, "no ray_id column"))?;
            let mask = ProjectionMask::roots(file.meta.parquet_schema(), [id]);
            let keep = Arc::clone(keep);
            let predicate = ArrowPredicateFn::new(mask, move |batch: RecordBatch| {
                let ids = batch
                    .column(0)
                    .as_any()
                    .downcast_ref::<UInt64Array>()
                    .ok_or_else(|| {
                        arrow_schema::ArrowError::SchemaError("ray_id is not UInt64".into())
                    })?;
                Ok(kept_rows(ids.values(), &keep))
            });
            b = b.with_row_filter(RowFilter::new(vec![Box::new(predicate)]));
        }
        let wanted: Vec<usize> = row_groups
            .clone()
            .unwrap_or_else(|| (0..file.row_groups.len()).collect());
        if let Some(rg) = row_groups {
            if let Some(bad) = rg.iter().find(|&&g| g >= file.row_groups.len()) {
                return Err(Error::invalid(format!(
                    "{}: no row group {bad} (it has {})",
                    file.path.display(),
                    file.row_groups.len()
                )));
            }
            b = b.with_row_groups(rg);
        }
        let mut order: Option<Vec<usize>> = None;
        if let Some(cols) = columns {
            let schema = file.meta.schema();
            let mut idx = Vec::new();
            for c in cols {
                let i = schema.index_of(c).map_err(|_| {
                    Error::invalid(format!(
                        "table {} has no column `{c}`; it has: {}",
                        table.name(),
                        schema
                            .fields()
                            .iter()
                            .map(|f| f.name().as_str())
                            .collect::<Vec<_>>()
                            .join(", ")
                    ))
                })?;
                idx.push(i);
            }
            // The projection yields columns in file order; give them back in the order asked.
            let mut sorted = idx.clone();
            sorted.sort_unstable();
            sorted.dedup();
            order = Some(
                idx.iter()
                    .filter_map(|i| sorted.iter().position(|s| s == i))
                    .collect(),
            );
            let mask = ProjectionMask::roots(file.meta.parquet_schema(), sorted);
            b = b.with_projection(mask);
        }
        let reader = b
            .build()
            .map_err(|e| Error::corrupt(&file.path, e.to_string()))?;
        reader
            .map(|r| {
                let batch = r.map_err(|e| file.damage(&wanted, e))?;
                match &order {
                    Some(o) => batch
                        .project(o)
                        .map_err(|e| Error::corrupt(&file.path, e.to_string())),
                    None => with_missing_columns(table, batch)
                        .map_err(|e| Error::corrupt(&file.path, e.to_string())),
                }
            })
            .collect()
    }

    /// Whether every part's file of `table` has column `name` (columns added by a later
    /// minor version are missing from files written before it).
    pub fn has_column(&self, table: Table, name: &str) -> bool {
        self.parts.iter().all(|p| {
            p.files
                .get(&table)
                .is_some_and(|f| f.meta.schema().index_of(name).is_ok())
        })
    }

    /// All four tables' rows of one chunk.
    pub fn read_chunk(&self, chunk: &ChunkRef) -> Result<ChunkBatches> {
        self.read_chunk_rays(chunk, None, ChunkColumns::ALL)
    }

    /// The four tables' rows of rays `keep` of one chunk (all its rays when `None`), their
    /// columns as `columns` says.
    fn read_chunk_rays(
        &self,
        chunk: &ChunkRef,
        keep: Option<&Arc<Vec<u64>>>,
        columns: ChunkColumns,
    ) -> Result<ChunkBatches> {
        let part = &self.parts[chunk.part];
        let mut out = Vec::with_capacity(4);
        for t in Table::ALL {
            let groups = part.file(t).row_groups_of(chunk);
            let (read, projection) = match t {
                Table::Segments => (true, columns.segments),
                Table::Hits => (columns.hits, None),
                _ => (true, None),
            };
            let batches = if groups.is_empty() || !read {
                Vec::new()
            } else {
                self.read_rays_rows(t, part, Some(groups), projection, keep)?
            };
            let schema = match projection {
                Some(names) => {
                    let full = t.schema();
                    let idx = names
                        .iter()
                        .map(|n| full.index_of(n))
                        .collect::<std::result::Result<Vec<_>, _>>()
                        .map_err(|e| Error::invalid(e.to_string()))?;
                    Arc::new(
                        full.project(&idx)
                            .map_err(|e| Error::invalid(e.to_string()))?,
                    )
                }
                None => t.schema(),
            };
            let all = arrow_select_concat(&schema, &batches, &part.file(t).path)?;
            out.push(all);
        }
        let rays = out
            .pop()
            .unwrap_or_else(|| RecordBatch::new_empty(Table::Rays.schema()));
        let hits = out
            .pop()
            .unwrap_or_else(|| RecordBatch::new_empty(Table::Hits.schema()));
        let colours = out
            .pop()
            .unwrap_or_else(|| RecordBatch::new_empty(Table::Colours.schema()));
        let segments = out
            .pop()
            .unwrap_or_else(|| RecordBatch::new_empty(Table::Segments.schema()));
        let channels = self
            .manifest
            .runs
            .get(part.run as usize)
            .map_or(0, |r| r.colour.channels());
        Ok(ChunkBatches {
            channels,
            segments,
            colours,
            hits,
            rays,
            polarization: None,
        })
    }

    /// The stored polarization states of one chunk's rays (format 1.6), ray by ray in id
    /// order ([`crate::record::decode_states`]); `None` where its part stores none.
    pub fn chunk_states(&self, chunk: &ChunkRef) -> Result<Option<Vec<RayStates>>> {
        let part = &self.parts[chunk.part];
        let Some(file) = part.optional(Table::Polarization) else {
            return Ok(None);
        };
        let groups = file.row_groups_of(chunk);
        let batches = if groups.is_empty() {
            Vec::new()
        } else {
            self.read(Table::Polarization, part, Some(groups), None)?
        };
        let all = arrow_select_concat(&Table::Polarization.schema(), &batches, &file.path)?;
        crate::record::decode_states(&all, &file.path).map(Some)
    }

    /// The stored polarization states of ray `id`, one per vertex; `None` where the ray is
    /// not saved or its part stores none.
    pub fn ray_states(&self, id: u64) -> Result<Option<Vec<[f32; 3]>>> {
        let Some(chunk) = self.chunk_of(id) else {
            return Ok(None);
        };
        Ok(self
            .chunk_states(chunk)?
            .and_then(|rays| rays.into_iter().find(|(i, _)| *i == id).map(|(_, s)| s)))
    }

    /// The four tables' rows of rays `ids` (ascending) of one chunk, for a columnar reader
    /// (exports). Where they are under a quarter of the chunk's rays, only their rows are
    /// decoded (the parquet crate's row filter on `ray_id`); else the chunk is decoded whole
    /// and its rows taken with Arrow's filter kernel, which is cheaper than a row filter
    /// that keeps most rows. Ids the chunk does not hold are left out.
    pub fn chunk_batches_of(&self, chunk: &ChunkRef, ids: &[u64]) -> Result<ChunkBatches> {
        self.chunk_columns_of(chunk, ids, ChunkColumns::ALL)
    }

    /// [`RayMap::chunk_batches_of`], decoding only the columns `columns` names: the other
    /// `segments` columns are absent from its batch, and `hits` is empty unless asked for.
    pub fn chunk_columns_of(
        &self,
        chunk: &ChunkRef,
        ids: &[u64],
        columns: ChunkColumns,
    ) -> Result<ChunkBatches> {
        let span = chunk.last_ray - chunk.first_ray + 1;
        if (ids.len() as u64) * 4 < span {
            return self.read_chunk_rays(chunk, Some(&Arc::new(ids.to_vec())), columns);
        }
        let all = self.read_chunk_rays(chunk, None, columns)?;
        let rays = all.rays.num_rows();
        if rays == ids.len() {
            return Ok(all);
        }
        let path = &self.parts[chunk.part].file(Table::Rays).path;
        let keep = |batch: &RecordBatch| -> Result<RecordBatch> {
            let column = batch
                .column_by_name("ray_id")
                .and_then(|c| c.as_any().downcast_ref::<UInt64Array>())
                .ok_or_else(|| Error::corrupt(path, "no UInt64 ray_id column"))?;
            let mask = kept_rows(column.values(), ids);
            arrow_select::filter::filter_record_batch(batch, &mask)
                .map_err(|e| Error::corrupt(path, e.to_string()))
        };
        Ok(ChunkBatches {
            channels: all.channels,
            segments: keep(&all.segments)?,
            colours: keep(&all.colours)?,
            hits: keep(&all.hits)?,
            rays: keep(&all.rays)?,
            polarization: None,
        })
    }

    /// Whole rays of one chunk, in id order.
    pub fn chunk_rays(&self, chunk: &ChunkRef) -> Result<Vec<RayRecord>> {
        let b = self.read_chunk(chunk)?;
        decode_rays(&b, &self.parts[chunk.part].file(Table::Rays).path)
    }

    /// The rays `ids` (ascending) of one chunk, whole, in id order; only their rows are
    /// decoded. For a few rays of a chunk; ids the chunk does not hold are left out.
    pub fn chunk_rays_of(&self, chunk: &ChunkRef, ids: &[u64]) -> Result<Vec<RayRecord>> {
        let b = self.chunk_batches_of(chunk, ids)?;
        decode_rays(&b, &self.parts[chunk.part].file(Table::Rays).path)
    }

    /// The chunk that holds ray `id`, if it was saved.
    fn chunk_of(&self, id: u64) -> Option<&ChunkRef> {
        self.chunks
            .iter()
            .find(|c| c.first_ray <= id && id <= c.last_ray)
    }

    /// The ray with id `id`, if it was saved.
    pub fn ray(&self, id: u64) -> Result<Option<RayRecord>> {
        let Some(chunk) = self.chunk_of(id) else {
            return Ok(None);
        };
        Ok(self.chunk_rays(chunk)?.into_iter().find(|r| r.id == id))
    }

    /// Every saved ray, chunk by chunk in id order; memory holds one chunk at a time.
    pub fn rays(&self) -> impl Iterator<Item = Result<RayRecord>> + '_ {
        self.chunks
            .iter()
            .flat_map(move |c| match self.chunk_rays(c) {
                Ok(rays) => rays.into_iter().map(Ok).collect::<Vec<_>>(),
                Err(e) => vec![Err(e)],
            })
    }

    /// Detector results of every run that finished, one batch per run file.
    pub fn detector_results(&self) -> Result<Vec<RecordBatch>> {
        let dir = self.root.join(DETECTOR_RESULTS_DIR);
        let mut out = Vec::new();
        for name in list_names(&dir)? {
            if !(name.starts_with("run-") && name.ends_with(".parquet")) {
                continue;
            }
            let path = dir.join(&name);
            let f = store::open(&path)?;
            for b in crate::page::read_small_table(&path, f)? {
                if b.schema().fields() != detector_results_schema().fields() {
                    return Err(Error::corrupt(
                        &path,
                        "detector results with an unexpected schema",
                    ));
                }
                out.push(b);
            }
        }
        Ok(out)
    }

    /// How many parts a whole-map read takes side by side: a thread per core on a local
    /// disk; on a store 16 (each worker holds a chunk's decoded rays, so a bounded number).
    fn part_readers(&self) -> usize {
        if store::is_remote(&self.root) {
            store::requests_in_flight().min(16)
        } else {
            std::thread::available_parallelism().map_or(1, |n| n.get())
        }
    }

    /// The first damaged page of the parts' files, in part order, as the error that names
    /// its file, row group and column: for a query engine whose own reader met damage without
    /// saying where (DataFusion's Parquet scan names no file). Reads every page of the map.
    pub fn locate_damage(&self) -> Option<Error> {
        store::parallel_map(self.parts.len(), self.part_readers(), |pi| {
            let part = &self.parts[pi];
            for f in part.files.values() {
                f.check_pages(None)?;
            }
            if let Some(table) = part.path_table() {
                table?;
            }
            Ok(())
        })
        .into_iter()
        .find_map(Result::err)
    }

    /// Read every row of every part and rebuild every ray: the check `raymap verify` runs.
    /// Returns the problems found (one per damaged part) and the rays that decoded.
    ///
    /// Every page is checked as it is read: its CRC-32 (format 1.5), that it decompresses
    /// and decodes, and the rays it holds. Parts are read side by side (a thread per core on
    /// a local disk, 16 on a store), reported in part order. The
    /// map's whole tables (detector results, detector grids of shards, geometry) are read
    /// too; their damage is reported after the parts'.
    pub fn verify(&self) -> (Vec<Error>, u64) {
        let per_part = store::parallel_map(self.parts.len(), self.part_readers(), |pi| {
            let mut rays = 0u64;
            let part = &self.parts[pi];
            // The path flux table (1.7) is checked against the part's own hits.
            let flux_table = part.path_flux_table();
            let keys = match &flux_table {
                Some(_) => Some(part.path_keys()?),
                None => None,
            };
            let mut sums: BTreeMap<(u64, u16), FluxCheck> = BTreeMap::new();
            for c in self.chunks.iter().filter(|c| c.part == pi) {
                let decoded = self.chunk_rays(c)?;
                if let Some(k) = &keys {
                    for r in &decoded {
                        let Some(key) = k.position(r.id).map(|i| k.keys[i]) else {
                            continue;
                        };
                        if key == NO_KEY {
                            continue;
                        }
                        for (i, h) in r.hits.iter().enumerate() {
                            let e = sums.entry((key, h.detector)).or_insert(FluxCheck {
                                hits: 0,
                                flux: 0.0,
                                rays: 0,
                                min_hits: u32::MAX,
                                max_hits: 0,
                            });
                            e.hits += 1;
                            e.flux += f64::from(h.flux);
                            if r.hits[..i].iter().all(|x| x.detector != h.detector) {
                                let n = r.hits.iter().filter(|x| x.detector == h.detector).count();
                                let n = u32::try_from(n).unwrap_or(u32::MAX);
                                e.rays += 1;
                                e.min_hits = e.min_hits.min(n);
                                e.max_hits = e.max_hits.max(n);
                            }
                        }
                    }
                }
                if let (Some(states), Some(file)) = (
                    self.chunk_states(c)?,
                    self.parts[pi].optional(Table::Polarization),
                ) {
                    check_states(&decoded, &states, &file.path)?;
                }
                rays += decoded.len() as u64;
            }
            if let Some(table) = part.path_table() {
                table?;
            }
            if let (Some(table), Some(file)) = (flux_table, &part.path_flux) {
                check_path_flux(&table?, &sums, file)?;
            }
            Ok::<u64, Error>(rays)
        });
        let mut problems: Vec<Error> = Vec::new();
        let mut rays = 0;
        for r in per_part {
            match r {
                Ok(n) => rays += n,
                Err(e) => problems.push(e),
            }
        }
        if let Err(e) = self.detector_results() {
            problems.push(e);
        }
        if let Err(e) = crate::geometry::read_geometry(&self.root) {
            problems.push(e);
        }
        let grids = self.root.join(crate::shard::DETECTOR_PARTS_DIR);
        match list_names(&grids) {
            Ok(names) => {
                for n in names.iter().filter(|n| parse_part_file_name(n).is_some()) {
                    if let Err(e) = crate::shard::read_part_cells(&grids.join(n)) {
                        problems.push(e);
                    }
                }
            }
            Err(e) => problems.push(e),
        }
        (problems, rays)
    }
}

/// One (path, detector)'s hits as `verify` adds them up: saved hits and their flux, rays
/// with a hit there and the fewest and most hits of one.
#[derive(Debug, Clone, Copy)]
struct FluxCheck {
    hits: u64,
    flux: f64,
    rays: u64,
    min_hits: u32,
    max_hits: u32,
}

/// That a part's path flux table holds, per (path, detector), the hits of the part's rays
/// on that path and their flux, as `sums` adds them up from the part's `hits`.
fn check_path_flux(
    table: &[PathFlux],
    sums: &BTreeMap<(u64, u16), FluxCheck>,
    path: &Path,
) -> Result<()> {
    let listed: BTreeMap<(u64, u16), FluxCheck> = table
        .iter()
        .map(|r| {
            let s = &r.sums;
            let check = FluxCheck {
                hits: s.hits,
                flux: s.flux,
                rays: s.rays,
                min_hits: s.min_hits,
                max_hits: s.max_hits,
            };
            ((r.key, s.detector), check)
        })
        .collect();
    for (k, want) in sums.iter() {
        let got = listed.get(k).copied().unwrap_or(FluxCheck {
            hits: 0,
            flux: 0.0,
            rays: 0,
            min_hits: 0,
            max_hits: 0,
        });
        // The writer adds the same f32 values in the same order: equal but for a
        // reader's rounding, which f64 sums of at most 2^24 terms keep far below 1e-9.
        let (f, tf) = (want.flux, got.flux);
        let counts = |c: &FluxCheck| (c.hits, c.rays, c.min_hits, c.max_hits);
        if counts(&got) != counts(want) || (tf - f).abs() > 1e-9 * f.abs().max(f64::MIN_POSITIVE) {
            return Err(Error::corrupt(
                path,
                format!(
                    "path {} on detector {}: the table says {} hits of {} rays ({} to {} each), {tf} W; the part's hits give {} of {} ({} to {}), {f} W",
                    k.0,
                    k.1,
                    got.hits,
                    got.rays,
                    got.min_hits,
                    got.max_hits,
                    want.hits,
                    want.rays,
                    want.min_hits,
                    want.max_hits
                ),
            ));
        }
    }
    if let Some(k) = listed.keys().find(|k| !sums.contains_key(k)) {
        return Err(Error::corrupt(
            path,
            format!(
                "path {} on detector {}: listed, but no ray of the part on that path has a hit there",
                k.0, k.1
            ),
        ));
    }
    Ok(())
}

/// That a chunk's stored polarization states are one per vertex of each of its rays.
fn check_states(rays: &[RayRecord], states: &[RayStates], path: &Path) -> Result<()> {
    if rays.len() != states.len() {
        return Err(Error::corrupt(
            path,
            format!(
                "states of {} rays where the chunk has {}",
                states.len(),
                rays.len()
            ),
        ));
    }
    for (r, (id, s)) in rays.iter().zip(states) {
        if r.id != *id || r.vertices.len() != s.len() {
            return Err(Error::corrupt(
                path,
                format!(
                    "ray {id}: {} states, where ray {} has {} vertices",
                    s.len(),
                    r.id,
                    r.vertices.len()
                ),
            ));
        }
    }
    Ok(())
}

/// The chunks of `parts` (their `rays` row groups), by first ray id.
fn chunks_of(parts: &[Part]) -> Vec<ChunkRef> {
    let mut chunks: Vec<ChunkRef> = parts
        .iter()
        .enumerate()
        .flat_map(|(pi, p)| {
            p.file(Table::Rays)
                .row_groups
                .iter()
                .enumerate()
                .map(move |(gi, g)| ChunkRef {
                    part: pi,
                    row_group: gi,
                    first_ray: g.first_ray,
                    last_ray: g.last_ray,
                })
        })
        .collect();
    chunks.sort_by_key(|c| c.first_ray);
    chunks
}

/// One path of a part's table ([`crate::paths`]), decoded.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TablePath {
    /// Its key, as in `rays.path`.
    pub key: u64,
    /// Rays of the part on this path.
    pub rays: u64,
    pub steps: Vec<PathStep>,
}

/// A part's path table, path by path in file order; damage (a wrong schema, steps out of
/// order) is an error naming the file.
pub fn read_path_table(path: &Path) -> Result<Vec<TablePath>> {
    path_table_of(path, store::open(path)?)
}

fn path_table_of(path: &Path, file: Source) -> Result<Vec<TablePath>> {
    let expected = crate::paths::paths_schema();
    let mut out: Vec<TablePath> = Vec::new();
    for batch in crate::page::read_small_table(path, file)? {
        if batch.schema().fields() != expected.fields() {
            return Err(Error::corrupt(
                path,
                format!("path table columns {:?}", batch.schema().fields()),
            ));
        }
        let key = column::<UInt64Array>(&batch, "path", path)?;
        let rays = column::<UInt64Array>(&batch, "rays", path)?;
        let seg = column::<UInt16Array>(&batch, "seg", path)?;
        let events = column::<UInt32Array>(&batch, "events", path)?;
        let object = column::<UInt16Array>(&batch, "object", path)?;
        let face = column::<UInt16Array>(&batch, "face", path)?;
        let medium = column::<UInt16Array>(&batch, "medium", path)?;
        for i in 0..batch.num_rows() {
            if out.last().is_none_or(|p| p.key != key.value(i)) {
                out.push(TablePath {
                    key: key.value(i),
                    rays: rays.value(i),
                    steps: Vec::new(),
                });
            }
            let Some(p) = out.last_mut() else { continue };
            if usize::from(seg.value(i)) != p.steps.len() {
                return Err(Error::corrupt(
                    path,
                    format!("path {}: step {} out of order", p.key, seg.value(i)),
                ));
            }
            p.steps.push(PathStep {
                events: events.value(i),
                object: object.is_valid(i).then(|| object.value(i)),
                face: face.is_valid(i).then(|| face.value(i)),
                medium: medium.value(i),
            });
        }
    }
    Ok(out)
}

/// One row of a part's path flux table ([`crate::paths::path_flux_schema`]): what the rays of
/// path `key` registered on one detector.
#[derive(Debug, Clone, PartialEq)]
pub struct PathFlux {
    pub key: u64,
    pub sums: DetectorSums,
}

/// A part's path flux table, row by row in file order; damage (a wrong schema, channel lists
/// of unequal lengths) is an error naming the file.
pub fn read_path_flux(path: &Path) -> Result<Vec<PathFlux>> {
    path_flux_of(path, store::open(path)?)
}

fn path_flux_of(path: &Path, file: Source) -> Result<Vec<PathFlux>> {
    use arrow_array::{Float64Array, ListArray};
    let expected = crate::paths::path_flux_schema();
    let mut out = Vec::new();
    for batch in crate::page::read_small_table(path, file)? {
        if batch.schema().fields() != expected.fields() {
            return Err(Error::corrupt(
                path,
                format!("path flux table columns {:?}", batch.schema().fields()),
            ));
        }
        let key = column::<UInt64Array>(&batch, "path", path)?;
        let detector = column::<UInt16Array>(&batch, "detector", path)?;
        let hits = column::<UInt64Array>(&batch, "hits", path)?;
        let rays = column::<UInt64Array>(&batch, "rays", path)?;
        let min_hits = column::<UInt32Array>(&batch, "min_hits", path)?;
        let max_hits = column::<UInt32Array>(&batch, "max_hits", path)?;
        let flux = column::<Float64Array>(&batch, "flux", path)?;
        let flux_sq = column::<Float64Array>(&batch, "flux_sq", path)?;
        let ch = column::<ListArray>(&batch, "channel_flux", path)?;
        let ch_sq = column::<ListArray>(&batch, "channel_flux_sq", path)?;
        let values = |l: &ListArray, i: usize| -> Result<Vec<f64>> {
            let v = l.value(i);
            let v = v
                .as_any()
                .downcast_ref::<Float64Array>()
                .ok_or_else(|| Error::corrupt(path, "channel flux values are not f64"))?;
            Ok(v.values().to_vec())
        };
        for i in 0..batch.num_rows() {
            let (c, c2) = (values(ch, i)?, values(ch_sq, i)?);
            if c.len() != c2.len() {
                return Err(Error::corrupt(
                    path,
                    format!(
                        "path {}: {} channel sums and {} of squares",
                        key.value(i),
                        c.len(),
                        c2.len()
                    ),
                ));
            }
            out.push(PathFlux {
                key: key.value(i),
                sums: DetectorSums {
                    detector: detector.value(i),
                    hits: hits.value(i),
                    rays: rays.value(i),
                    min_hits: min_hits.value(i),
                    max_hits: max_hits.value(i),
                    flux: flux.value(i),
                    flux_sq: flux_sq.value(i),
                    channel_flux: c,
                    channel_flux_sq: c2,
                },
            });
        }
    }
    Ok(out)
}

fn arrow_select_concat(
    schema: &arrow_schema::SchemaRef,
    batches: &[RecordBatch],
    path: &Path,
) -> Result<RecordBatch> {
    match batches {
        [] => Ok(RecordBatch::new_empty(schema.clone())),
        [one] => Ok(one.clone()),
        many => arrow_select::concat::concat_batches(schema, many)
            .map_err(|e| Error::corrupt(path, e.to_string())),
    }
}

/// Which columns of a chunk's tables a columnar reader decodes ([`RayMap::chunk_columns_of`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ChunkColumns {
    /// The `segments` columns, in this order (all of them when `None`).
    pub segments: Option<&'static [&'static str]>,
    /// Whether the `hits` rows are read (else the chunk's `hits` batch is empty).
    pub hits: bool,
}

impl ChunkColumns {
    /// Every column of the four tables.
    pub const ALL: ChunkColumns = ChunkColumns {
        segments: None,
        hits: true,
    };
    /// What drawing the rays takes: the vertices in order, their positions, and what any
    /// colouring reads (source, object, events, flux); no normals, media, faces or hits.
    pub const DRAWING: ChunkColumns = ChunkColumns {
        segments: Some(&[
            "ray_id", "seg", "source", "object", "x", "y", "z", "events", "flux",
        ]),
        hits: false,
    };
}

/// Open the committed parts, their footers read side by side where they are objects in a
/// store (a request each, which a local disk answers at once).
fn open_parts(
    root: &Path,
    committed: &[(u32, u32, String)],
    manifest: &Manifest,
    sizes: &BTreeMap<PathBuf, u64>,
) -> Vec<Result<Part>> {
    let open = |(run, index, name): &(u32, u32, String)| {
        open_part(root, *run, *index, name, manifest, sizes)
    };
    if !store::is_remote(root) {
        return committed.iter().map(open).collect();
    }
    // A part's four footers are four requests: the tables of all parts are opened side by
    // side, then put together part by part.
    let all: Vec<Table> = Table::ALL.into_iter().chain(Table::OPTIONAL).collect();
    let tables = all.len();
    let files: Vec<Result<Option<TableFile>>> =
        store::parallel_map(committed.len() * tables, store::requests_in_flight(), |i| {
            let (run, _, name) = &committed[i / tables];
            let t = all[i % tables];
            if manifest.runs.get(*run as usize).is_none() {
                return Ok(None); // `open_part` names this
            }
            let path = root.join(t.name()).join(name);
            match sizes.get(&path) {
                Some(&bytes) => open_table_file(&path, t, bytes).map(Some),
                None => Ok(None), // `open_part` names the missing file
            }
        });
    let mut files = files.into_iter();
    committed
        .iter()
        .map(|c| {
            let mut opened = BTreeMap::new();
            let mut first_error = None;
            for &t in &all {
                match files.next() {
                    Some(Ok(Some(f))) => {
                        opened.insert(t, f);
                    }
                    Some(Err(e)) => {
                        first_error.get_or_insert(e);
                    }
                    _ => {}
                }
            }
            match first_error {
                Some(e) => Err(e),
                None if Table::ALL.iter().all(|t| opened.contains_key(t))
                    && optional_tables_present(manifest, c.0, &opened) =>
                {
                    let (paths, paths_bytes) = path_table_in(root, PATHS_DIR, &c.2, sizes);
                    let (path_flux, path_flux_bytes) =
                        path_table_in(root, PATH_FLUX_DIR, &c.2, sizes);
                    Ok(Part {
                        run: c.0,
                        index: c.1,
                        files: opened,
                        paths,
                        paths_bytes,
                        path_flux,
                        path_flux_bytes,
                    })
                }
                // A run the manifest lacks or a missing file: the local path's message.
                None => open(c),
            }
        })
        .collect()
}

fn open_part(
    root: &Path,
    run: u32,
    index: u32,
    name: &str,
    manifest: &Manifest,
    sizes: &BTreeMap<PathBuf, u64>,
) -> Result<Part> {
    if manifest.runs.get(run as usize).is_none() {
        return Err(Error::corrupt(
            &root.join(Table::Rays.name()).join(name),
            format!(
                "part of run {run}, but the manifest lists {} runs",
                manifest.runs.len()
            ),
        ));
    }
    let mut files = BTreeMap::new();
    for t in Table::ALL {
        let path = root.join(t.name()).join(name);
        let Some(&bytes) = sizes.get(&path) else {
            return Err(Error::MissingFile {
                path,
                table: t.name(),
            });
        };
        files.insert(t, open_table_file(&path, t, bytes)?);
    }
    for t in Table::OPTIONAL {
        let path = root.join(t.name()).join(name);
        if let Some(&bytes) = sizes.get(&path) {
            files.insert(t, open_table_file(&path, t, bytes)?);
        }
    }
    if !optional_tables_present(manifest, run, &files) {
        let t = Table::Polarization;
        return Err(Error::MissingFile {
            path: root.join(t.name()).join(name),
            table: t.name(),
        });
    }
    let (paths, paths_bytes) = path_table_in(root, PATHS_DIR, name, sizes);
    let (path_flux, path_flux_bytes) = path_table_in(root, PATH_FLUX_DIR, name, sizes);
    Ok(Part {
        run,
        index,
        files,
        paths,
        paths_bytes,
        path_flux,
        path_flux_bytes,
    })
}

/// Whether a part of run `run` has the optional tables its run says it writes (a run that
/// stores polarization states has them in every part).
fn optional_tables_present(
    manifest: &Manifest,
    run: u32,
    files: &BTreeMap<Table, TableFile>,
) -> bool {
    let stores = manifest
        .runs
        .get(run as usize)
        .is_some_and(|r| r.polarization);
    !stores || files.contains_key(&Table::Polarization)
}

/// The path table (in `dir`: [`PATHS_DIR`] or [`PATH_FLUX_DIR`]) of the part named `name`
/// and its size, where the listing has one.
fn path_table_in(
    root: &Path,
    dir: &str,
    name: &str,
    sizes: &BTreeMap<PathBuf, u64>,
) -> (Option<PathBuf>, u64) {
    let path = root.join(dir).join(name);
    match sizes.get(&path) {
        Some(&bytes) => (Some(path), bytes),
        None => (None, 0),
    }
}

fn open_table_file(path: &Path, table: Table, bytes: u64) -> Result<TableFile> {
    let f: Source = store::open_sized(path, bytes)?;
    let meta = ArrowReaderMetadata::load(&f, ArrowReaderOptions::new()).map_err(|e| {
        Error::corrupt(
            path,
            format!("unreadable Parquet footer ({e}); the file is truncated or not Parquet"),
        )
    })?;
    let kv = meta.metadata().file_metadata().key_value_metadata();
    let get = |k: &str| {
        kv.and_then(|kv| kv.iter().find(|e| e.key == k))
            .and_then(|e| e.value.clone())
    };
    let version = get("raymap.version").ok_or_else(|| {
        Error::corrupt(
            path,
            "no raymap.version in its metadata: not a ray map file",
        )
    })?;
    let major: u32 = version
        .split('.')
        .next()
        .and_then(|m| m.parse().ok())
        .ok_or_else(|| Error::corrupt(path, format!("bad raymap.version `{version}`")))?;
    if major > FORMAT_MAJOR {
        return Err(Error::NewerVersion {
            path: path.to_path_buf(),
            found: major,
            supported: FORMAT_MAJOR,
        });
    }
    if get("raymap.table").as_deref() != Some(table.name()) {
        return Err(Error::corrupt(
            path,
            format!("not a `{}` table file", table.name()),
        ));
    }
    let expected = table.schema();
    let schema = meta.schema();
    for field in expected.fields() {
        match schema.field_with_name(field.name()) {
            Ok(f) if f.data_type() == field.data_type() => {}
            Ok(f) => {
                return Err(Error::corrupt(
                    path,
                    format!(
                        "column `{}` is {}, expected {}",
                        field.name(),
                        f.data_type(),
                        field.data_type()
                    ),
                ));
            }
            // A nullable column was added by a later minor version: older files lack it
            // and read back with nulls there.
            Err(_) if field.is_nullable() => {}
            Err(_) => {
                return Err(Error::corrupt(
                    path,
                    format!("column `{}` missing", field.name()),
                ));
            }
        }
    }
    let id_col = schema
        .index_of("ray_id")
        .map_err(|_| Error::corrupt(path, "column `ray_id` missing"))?;
    let mut row_groups = Vec::new();
    for (i, rg) in meta.metadata().row_groups().iter().enumerate() {
        let (first_ray, last_ray) = match rg.column(id_col).statistics() {
            Some(Statistics::Int64(s)) => match (s.min_opt(), s.max_opt()) {
                // u64 ids are stored in Parquet INT64 with an unsigned logical type.
                (Some(&lo), Some(&hi)) => (lo as u64, hi as u64),
                _ => {
                    return Err(Error::corrupt(
                        path,
                        format!("row group {i}: no ray_id range"),
                    ));
                }
            },
            _ => {
                return Err(Error::corrupt(
                    path,
                    format!("row group {i}: no ray_id statistics"),
                ));
            }
        };
        if first_ray > last_ray {
            return Err(Error::corrupt(
                path,
                format!("row group {i}: ray_id range {first_ray}..{last_ray} reversed"),
            ));
        }
        crate::page::check_column_chunks(path, i, rg, bytes)?;
        row_groups.push(RowGroup {
            first_ray,
            last_ray,
            rows: rg.num_rows() as u64,
        });
    }
    Ok(TableFile {
        path: path.to_path_buf(),
        bytes,
        row_groups,
        meta,
    })
}

/// Shared metadata handle (for crates that run their own Parquet readers over a map).
impl TableFile {
    /// The file's Parquet + Arrow metadata.
    pub fn metadata(&self) -> &Arc<parquet::file::metadata::ParquetMetaData> {
        self.meta.metadata()
    }

    /// The file's row groups that hold rays of `chunk` (one, or none where the chunk has no
    /// rows in this table).
    pub fn row_groups_of(&self, chunk: &ChunkRef) -> Vec<usize> {
        self.row_groups
            .iter()
            .enumerate()
            .filter(|(_, g)| g.first_ray <= chunk.last_ray && g.last_ray >= chunk.first_ray)
            .map(|(i, _)| i)
            .collect()
    }

    /// Whether every page of the file carries its CRC-32 (written by format 1.5 and later,
    /// which says so in the footer; see [`crate::page`]). Pages of other files are read
    /// unchecked.
    pub fn page_checksums(&self) -> bool {
        crate::page::footer_says_checksums(self.meta.metadata())
    }

    /// Read every page of the given row groups (all when `None`) and check it: its CRC-32
    /// where it has one, and that it decompresses. The first damaged page found, as an
    /// error naming the file, the row group and the column.
    pub fn check_pages(&self, row_groups: Option<&[usize]>) -> Result<()> {
        crate::page::check_pages(&self.path, self.bytes, self.meta.metadata(), row_groups)
    }

    /// The error for a failed read of `row_groups`: the damaged page located and named
    /// where a page walk finds it, else the reader's own message.
    pub(crate) fn damage(&self, row_groups: &[usize], e: impl std::fmt::Display) -> Error {
        match self.check_pages(Some(row_groups)) {
            Err(located) => located,
            Ok(()) => Error::corrupt(&self.path, e.to_string()),
        }
    }
}

/// `batch` (a whole file's columns) in `table`'s schema, nulls for the nullable columns a file
/// of an earlier minor version lacks.
fn with_missing_columns(
    table: Table,
    batch: RecordBatch,
) -> std::result::Result<RecordBatch, arrow_schema::ArrowError> {
    let schema = table.schema();
    if batch.num_columns() == schema.fields().len() {
        return Ok(batch);
    }
    let columns = schema
        .fields()
        .iter()
        .map(|f| match batch.column_by_name(f.name()) {
            Some(c) => c.clone(),
            None => arrow_array::new_null_array(f.data_type(), batch.num_rows()),
        })
        .collect();
    RecordBatch::try_new(schema, columns)
}

/// The rows of `ids` (a table's `ray_id` column) whose id is in `keep` (sorted ascending).
/// A table's rows come in id order, so the two lists are merged in one pass; where the
/// order breaks, the place in `keep` is found again by bisection, so any order is right.
/// (The mask was built from an iterator of `Option<bool>` before: 10 % of the CPU of reading
/// a 50 M-ray map's ghost paths, ten rays from each of 2,554 chunks.)
pub(crate) fn kept_rows(ids: &[u64], keep: &[u64]) -> arrow_array::BooleanArray {
    let mut j = 0;
    let mut last = 0;
    let bits = arrow_buffer::BooleanBuffer::collect_bool(ids.len(), |i| {
        let id = ids[i];
        if id < last {
            j = keep.partition_point(|&k| k < id);
        }
        last = id;
        while j < keep.len() && keep[j] < id {
            j += 1;
        }
        j < keep.len() && keep[j] == id
    });
    arrow_array::BooleanArray::new(bits, None)
}

#[cfg(test)]
mod tests {
    use super::kept_rows;
    use arrow_array::Array;

    /// The merged mask equals the naive one for rows in id order (several rows per ray, as
    /// in `segments`), out of order, and at the ends of the id range.
    #[test]
    fn kept_rows_are_the_rows_of_the_kept_ids() {
        let mut state = 7u64;
        let mut next = |n: u64| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 33) % n
        };
        for case in 0..40 {
            let mut ids: Vec<u64> = (0..500).map(|_| next(300)).collect();
            if case % 2 == 0 {
                ids.sort_unstable();
            }
            ids.push(0);
            ids.push(u64::MAX);
            let mut keep: Vec<u64> = (0..next(60)).map(|_| next(300)).collect();
            if case % 3 == 0 {
                keep.push(u64::MAX);
            }
            keep.sort_unstable();
            keep.dedup();
            let mask = kept_rows(&ids, &keep);
            assert_eq!(mask.len(), ids.len());
            let wrong = (0..ids.len())
                .filter(|&i| mask.value(i) != keep.binary_search(&ids[i]).is_ok())
                .count();
            assert_eq!(wrong, 0, "case {case}: {wrong} rows wrong");
            assert_eq!(mask.null_count(), 0);
        }
    }
}
