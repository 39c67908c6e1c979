//! How a map's ray tables are opened for queries: the options, the providers criteria
//! compile against ([`MapTables`]), and how a criterion is planned ([`CriterionPlan`]).
//! The lowest layer of the crate's query side: it knows the format and DataFusion, none of
//! the other modules.

use crate::error::Result;
use arrow_schema::{Schema, SchemaRef};
use datafusion::catalog::TableProvider;
use datafusion::common::{ScalarValue, SplitPoint};
use datafusion::datasource::MemTable;
use datafusion::datasource::file_format::parquet::ParquetFormat;
use datafusion::datasource::listing::{
    ListingOptions, ListingTable, ListingTableConfig, ListingTableUrl,
};
use datafusion::logical_expr::{Partitioning, RangePartitioning, col};
use raymap_format::{RayMap, Table};
use std::path::Path;
use std::sync::Arc;

/// How queries run. The defaults are what the command line uses.
#[derive(Debug, Clone, Copy)]
pub struct QueryOptions {
    /// Parallel partitions of every scan (0: one per core).
    pub partitions: usize,
    /// Evaluate filters inside the Parquet decoder (late materialization). Off by default:
    /// on our files it was slower for every criterion of `benches/selection.py` (the
    /// predicates are cheap bit and id tests, and decoding the other columns of a row group
    /// at once costs less than selecting rows inside the decoder; docs/performance.md).
    pub pushdown: bool,
    /// Memory that query operators may hold (bytes); above it they spill to temporary
    /// files or fail with "resources exhausted", never take the machine's memory.
    pub memory_limit: usize,
    /// How criteria are planned.
    pub plan: CriterionPlan,
    /// Decide the leaves that a ray's path decides once per unique path, on the path index
    /// (format 1.3), where the map has one. Off: every such leaf counts `segments` rows, as
    /// before the index (the reference the index is measured against).
    pub path_index: bool,
    /// Use the path index even where it spares reading `segments` for few rays
    /// ([`IndexCoverage::spares_most`]); slower there, the same rays. For tests of the
    /// indexed walk over maps with many rays past the cap.
    pub path_index_always: bool,
}

/// How a criterion runs; every choice selects the same rays (the property tests hold the
/// per-ray evaluator and the joins to the reference evaluator).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum CriterionPlan {
    /// The per-ray evaluator, except where `hits` decides the tree alone (detector leaves
    /// only, false for a ray without hits, as for a detector region): there DataFusion's
    /// filter and sorted aggregate over `hits` do the same work and measured faster
    /// (docs/performance.md). The default.
    #[default]
    Auto,
    /// One operator walks `rays` and the counted tables side by side in `ray_id` order and
    /// decides the tree ray by ray ([`crate::evaluate`]).
    PerRay,
    /// DataFusion operators only: per-table aggregates of the counted rows, merge-joined on
    /// `ray_id` and filtered by the tree ([`crate::compile`]).
    Joins,
}

/// Rows per record batch in query execution.
pub const BATCH_ROWS: usize = 65536;

/// The default memory budget of a query: 2 GiB.
pub const DEFAULT_MEMORY_LIMIT: usize = 2 << 30;

impl Default for QueryOptions {
    fn default() -> Self {
        QueryOptions {
            partitions: 0,
            pushdown: false,
            memory_limit: DEFAULT_MEMORY_LIMIT,
            plan: CriterionPlan::Auto,
            path_index: true,
            path_index_always: false,
        }
    }
}

impl QueryOptions {
    pub fn partition_count(&self) -> usize {
        if self.partitions > 0 {
            self.partitions
        } else {
            std::thread::available_parallelism().map_or(1, |n| n.get())
        }
    }

    /// Partitions of a plan: at least two, even on one thread. DataFusion plans a
    /// sort-merge join only for two or more partitions; with one it builds a hash table of the
    /// left input, which for criteria joined from `rays` is every ray (1.9 GB at 50 M rays:
    /// `not refraction(lens1)` on one thread failed at the 2 GiB memory limit).
    pub fn plan_partitions(&self) -> usize {
        self.partition_count().max(2)
    }
}

/// The providers of one map's ray tables, which criteria compile against.
#[derive(Debug, Clone)]
pub struct MapTables {
    pub segments: Arc<dyn TableProvider>,
    pub colours: Arc<dyn TableProvider>,
    pub hits: Arc<dyn TableProvider>,
    pub rays: Arc<dyn TableProvider>,
    /// The parts' path tables (format 1.3; empty for older maps): one row per step of each
    /// unique path, joined to `rays` on `path`.
    pub paths: Arc<dyn TableProvider>,
    /// Every `rays` file has the `faces` mask (maps of format 1.2 and later).
    pub ray_faces: bool,
    /// How criteria over these tables are planned.
    pub plan: CriterionPlan,
    /// What the path index covers, when the map has one and the options use it.
    pub index: Option<Arc<IndexCoverage>>,
    /// [`QueryOptions::path_index_always`].
    pub index_always: bool,
    /// For a map on an object store, how many path tables a scan reads side by side (one
    /// partition each): they are a few kilobytes, so their requests, not their bytes, take
    /// the time. `None` for a local map: the session's partitions.
    pub paths_partitions: Option<usize>,
}

/// What a map's path index covers: the parts with a path table, and the ray-id ranges whose
/// rays a path table does not decide (chunks with a ray past its part's cap, every chunk
/// of a part without a path table), merged where adjacent.
#[derive(Debug, Clone, Default)]
pub struct IndexCoverage {
    /// The committed parts, in id order (a tree decided on the paths reads their keys).
    pub parts: Vec<raymap_format::Part>,
    /// Whether some part has a path table.
    pub any_table: bool,
    /// Inclusive `(first, last)` ray ids, ascending, not touching.
    pub unindexed: Vec<(u64, u64)>,
    /// Rays in the map.
    pub rays: u64,
    /// The parts' path flux tables, read once ([`IndexCoverage::path_flux`]).
    path_flux: std::sync::OnceLock<Arc<Vec<Vec<raymap_format::reader::PathFlux>>>>,
}

impl IndexCoverage {
    /// Whether every part with a path table has its path flux table too (format 1.7).
    pub fn has_path_flux(&self) -> bool {
        self.parts
            .iter()
            .all(|p| p.paths.is_none() || p.path_flux.is_some())
    }

    /// Each part's path flux table (empty for a part without one), in [`IndexCoverage::parts`]
    /// order: read once for the coverage's life (the map it covers does not change), by the
    /// first question that needs it; an error is not kept.
    pub fn path_flux(
        &self,
    ) -> raymap_format::Result<Arc<Vec<Vec<raymap_format::reader::PathFlux>>>> {
        if let Some(t) = self.path_flux.get() {
            return Ok(Arc::clone(t));
        }
        let mut all = Vec::with_capacity(self.parts.len());
        for p in &self.parts {
            all.push(p.path_flux_table().transpose()?.unwrap_or_default());
        }
        let all = Arc::new(all);
        let _ = self.path_flux.set(Arc::clone(&all));
        Ok(all)
    }

    fn of(map: &RayMap) -> Option<IndexCoverage> {
        let mut cover = IndexCoverage {
            parts: map.parts().to_vec(),
            ..IndexCoverage::default()
        };
        for part in map.parts() {
            let chunks = match &part.paths {
                Some(_) => {
                    cover.any_table = true;
                    part.unindexed_chunks()
                }
                None => part.file(Table::Rays).row_groups.clone(),
            };
            for g in chunks {
                match cover.unindexed.last_mut() {
                    Some(last) if last.1.checked_add(1) == Some(g.first_ray) => last.1 = g.last_ray,
                    _ => cover.unindexed.push((g.first_ray, g.last_ray)),
                }
            }
        }
        cover.unindexed.sort_unstable();
        cover.rays = map.ray_count();
        cover.any_table.then_some(cover)
    }

    /// Rays of the chunks whose `segments` rows an indexed walk must still read.
    pub fn rays_in_unindexed_chunks(&self) -> u64 {
        self.unindexed.iter().map(|(a, b)| b - a + 1).sum()
    }

    /// Whether the index spares reading `segments` for most rays. Where it does not (a
    /// diffuse scene, whose rays past the cap sit in nearly every chunk), an indexed walk
    /// reads `segments` almost whole and `rays.path` and the path tables too: measured 15 to
    /// 30 % slower on the keypad (docs/performance.md), so criteria count `segments` there.
    pub fn spares_most(&self) -> bool {
        self.rays_in_unindexed_chunks().saturating_mul(2) <= self.rays
    }
}

/// The providers of the map's ray tables: only committed parts (never a killed writer's
/// leftovers), sorted by `ray_id` and declared range-partitioned on it, because a ray
/// never spans files. Partition `i` holds whole files, in path order, which is ray-id order.
pub fn map_tables(map: &RayMap, options: QueryOptions) -> Result<MapTables> {
    let parts = options.plan_partitions();
    let table = |t: Table| listing_table(map, t, parts);
    Ok(MapTables {
        segments: table(Table::Segments)?,
        colours: table(Table::Colours)?,
        hits: table(Table::Hits)?,
        rays: table(Table::Rays)?,
        paths: path_tables(map)?,
        ray_faces: map.has_column(Table::Rays, "faces"),
        plan: options.plan,
        index: options
            .path_index
            .then(|| IndexCoverage::of(map))
            .flatten()
            .map(Arc::new),
        index_always: options.path_index_always,
        paths_partitions: raymap_format::store::is_remote(map.root()).then(|| {
            let tables = map.parts().iter().filter(|p| p.paths.is_some()).count();
            tables.clamp(1, raymap_format::store::requests_in_flight())
        }),
    })
}

/// The path tables of the committed parts that have one, in part order.
fn path_tables(map: &RayMap) -> Result<Arc<dyn TableProvider>> {
    let schema = raymap_format::paths::paths_schema();
    let files: Vec<String> = map
        .parts()
        .iter()
        .filter_map(|p| p.paths.as_ref())
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    parquet_files(schema, files)
}

/// The `polarization` files of the parts that store them (format 1.6; an empty table for a
/// map that stores none): one row per vertex, joined to `segments` on `(ray_id, seg)`.
pub fn polarization_table(map: &RayMap) -> Result<Arc<dyn TableProvider>> {
    let files: Vec<String> = map
        .parts()
        .iter()
        .filter_map(|p| p.optional(Table::Polarization))
        .map(|f| f.path.to_string_lossy().into_owned())
        .collect();
    parquet_files(bare(Table::Polarization.schema()), files)
}

/// A table of whole Parquet files (in path order), or an empty one when there are none.
pub(crate) fn parquet_files(
    schema: SchemaRef,
    mut files: Vec<String>,
) -> Result<Arc<dyn TableProvider>> {
    if files.is_empty() {
        return Ok(Arc::new(MemTable::try_new(schema, vec![vec![]])?));
    }
    files.sort();
    let urls = files
        .iter()
        .map(ListingTableUrl::parse)
        .collect::<datafusion::error::Result<Vec<_>>>()?;
    let options =
        ListingOptions::new(Arc::new(ParquetFormat::default())).with_file_extension(".parquet");
    let config = ListingTableConfig::new_with_multi_paths(urls)
        .with_listing_options(options)
        .with_schema(schema);
    Ok(Arc::new(ListingTable::try_new(config)?))
}

/// The schema of a table without the writer's key-value metadata.
pub(crate) fn bare(schema: SchemaRef) -> SchemaRef {
    Arc::new(Schema::new(schema.fields().clone()))
}

fn listing_table(map: &RayMap, table: Table, partitions: usize) -> Result<Arc<dyn TableProvider>> {
    let schema = bare(table.schema());
    let mut files: Vec<(&Path, u64)> = map
        .parts()
        .iter()
        .map(|p| {
            let first = p
                .file(Table::Rays)
                .row_groups
                .first()
                .map_or(0, |g| g.first_ray);
            (p.file(table).path.as_path(), first)
        })
        .collect();
    if files.is_empty() {
        return Ok(Arc::new(MemTable::try_new(schema, vec![vec![]])?));
    }
    files.sort();
    let urls = files
        .iter()
        .map(|(p, _)| ListingTableUrl::parse(p.to_string_lossy()))
        .collect::<datafusion::error::Result<Vec<_>>>()?;
    let sort: Vec<_> = table
        .sort_columns()
        .iter()
        .map(|c| col(*c).sort(true, false))
        .collect();
    // DataFusion splits the path-ordered files into `partitions` groups of
    // ceil(n / partitions) files; partition i starts at the first ray of its first file.
    // Trailing empty groups get split points past every id.
    let group = files.len().div_ceil(partitions);
    // Past the largest id (not `first + count`: ids may have gaps inside a file, and a
    // range repartition after a join on another key then sent rays past the split point to
    // a partition that the scan's side does not hold them in; the portable SQL's join on
    // `path` found it).
    let last = map
        .chunks()
        .last()
        .map_or(0, |c| c.last_ray.saturating_add(1));
    let splits = (1..partitions)
        .map(|i| {
            let id = files.get(i * group).map_or(last + i as u64, |f| f.1);
            SplitPoint::new(vec![ScalarValue::UInt64(Some(id))])
        })
        .collect();
    let partitioning = RangePartitioning::try_new(vec![col("ray_id").sort(true, false)], splits)?;
    let options = ListingOptions::new(Arc::new(ParquetFormat::default()))
        .with_file_extension(".parquet")
        .with_file_sort_order(vec![sort])
        .with_output_partitioning(Some(Partitioning::Range(partitioning)));
    let config = ListingTableConfig::new_with_multi_paths(urls)
        .with_listing_options(options)
        .with_schema(schema);
    Ok(Arc::new(ListingTable::try_new(config)?))
}
