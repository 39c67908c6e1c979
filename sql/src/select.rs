//! Running queries on one map: SQL, criteria, and `select_rays` inside SQL.

use crate::compile::{Order, compile, compile_in};
use crate::criteria::{Node, parse_any};
use crate::error::{Error, Result};
use crate::register::{describe_tables, register, session};
use crate::tables::{MapTables, QueryOptions};
use arrow_array::RecordBatch;
use arrow_array::cast::AsArray;
use arrow_array::types::UInt64Type;
use datafusion::logical_expr::LogicalPlan;
use datafusion::physical_plan::SendableRecordBatchStream;
use datafusion::prelude::{DataFrame, SessionContext};
use futures::StreamExt;
use raymap_format::RayMap;
use std::sync::Arc;

/// A map opened for queries: a DataFusion session with every table registered, and a
/// runtime to run it on. Every method blocks.
pub struct Selector {
    map: Arc<RayMap>,
    ctx: SessionContext,
    tables: MapTables,
    runtime: tokio::runtime::Runtime,
    /// Whole counts already made, by bound tree: the map a selector reads does not change
    /// (a server opens a new selector when a map is appended to), so a second count of the
    /// same criterion (the viewer's live count, then its rays) is free.
    counts: std::sync::Mutex<std::collections::HashMap<String, u64>>,
    /// Other answers kept for the selector's life, by key ([`Selector::kept`]).
    kept: std::sync::Mutex<std::collections::HashMap<String, Kept>>,
}

/// An answer kept by [`Selector::kept`].
type Kept = Arc<dyn std::any::Any + Send + Sync>;

/// The most whole counts a selector keeps; past it they are forgotten and made again.
const COUNTS_KEPT: usize = 1024;

impl std::fmt::Debug for Selector {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Selector")
            .field("map", &self.map.root())
            .finish_non_exhaustive()
    }
}

impl Selector {
    pub fn new(map: RayMap, options: QueryOptions) -> Result<Selector> {
        let runtime = tokio::runtime::Builder::new_multi_thread()
            .worker_threads(options.partition_count())
            .enable_all()
            .build()
            .map_err(|source| Error::Io {
                path: map.root().to_path_buf(),
                source,
            })?;
        let map = Arc::new(map);
        let ctx = session(options)?;
        let tables = register(&ctx, Arc::clone(&map), options)?;
        Ok(Selector {
            map,
            ctx,
            tables,
            runtime,
            counts: Default::default(),
            kept: Default::default(),
        })
    }

    pub fn map(&self) -> &RayMap {
        &self.map
    }

    pub fn context(&self) -> &SessionContext {
        &self.ctx
    }

    /// Parse (text or JSON) and bind against the map's dictionary.
    pub fn bind(&self, input: &str) -> Result<Node> {
        parse_any(input)?.bind(&self.map.manifest().scene, input)
    }

    /// The logical plan of a bound criterion.
    pub fn plan(&self, node: &Node, limit: Option<usize>) -> Result<LogicalPlan> {
        compile(node, &self.tables, limit)
    }

    /// The plan [`Selector::count`] runs: the ids in no particular order, since a count
    /// needs none (sorting them cost a sort of the whole selection).
    pub fn count_plan(&self, node: &Node, limit: Option<usize>) -> Result<LogicalPlan> {
        compile_in(node, &self.tables, limit, Order::Any)
    }

    /// [`Selector::count`] from the path tables alone, where the index decides the whole
    /// tree (not with the `joins` plan, which is kept for comparison).
    pub fn count_on_paths(&self, node: &Node) -> Result<Option<u64>> {
        if self.tables.plan == crate::tables::CriterionPlan::Joins {
            return Ok(None);
        }
        let selection = crate::evaluate::PerRaySelection::new(node, &self.tables);
        Ok(self.runtime.block_on(async {
            let state = self.ctx.state();
            selection.count_on_paths(&state, self.ctx.task_ctx()).await
        })?)
    }

    /// The paths the index selects for a tree it decides whole for the rays that have a
    /// path key ([`crate::evaluate::PerRaySelection::for_indexed_rays`], with `hits` its
    /// detector leaves too); the rays without one are left to the caller. `None` where the tree is not decided so (or the `joins`
    /// plan is asked for).
    pub fn selected_paths(
        &self,
        node: &Node,
        hits: bool,
    ) -> Result<Option<crate::evaluate::SelectedPaths>> {
        if self.tables.plan == crate::tables::CriterionPlan::Joins {
            return Ok(None);
        }
        let Some(selection) =
            crate::evaluate::PerRaySelection::for_indexed_rays(node, &self.tables, hits)
        else {
            return Ok(None);
        };
        Ok(self.runtime.block_on(async {
            let state = self.ctx.state();
            selection.selected_paths(&state, self.ctx.task_ctx()).await
        })?)
    }

    /// The answer kept under `key`, made by `make` the first time: for what does not change
    /// while the map is unchanged (a server's detector totals and scene answer; a server
    /// opens a new selector when the map is appended to, which drops them). An error is not
    /// kept.
    pub fn kept<T: Send + Sync + 'static, E>(
        &self,
        key: &str,
        make: impl FnOnce() -> std::result::Result<T, E>,
    ) -> std::result::Result<Arc<T>, E> {
        let lock = || self.kept.lock().unwrap_or_else(|p| p.into_inner());
        if let Some(v) = lock().get(key).cloned()
            && let Ok(v) = v.downcast::<T>()
        {
            return Ok(v);
        }
        let v = Arc::new(make()?);
        lock().insert(key.to_string(), Arc::clone(&v) as Kept);
        Ok(v)
    }

    /// The tables criteria compile against.
    pub fn tables(&self) -> &MapTables {
        &self.tables
    }

    /// The whole count of `node` where one was made and kept.
    pub fn known_count(&self, node: &Node) -> Option<u64> {
        let key = format!("{node:?}");
        self.counts.lock().ok().and_then(|c| c.get(&key).copied())
    }

    /// Keep `n` as the whole count of `node`, made elsewhere (from the path index), so that
    /// a later count of the same tree is free.
    pub fn keep_count(&self, node: &Node, n: u64) {
        self.remember_count(format!("{node:?}"), n);
    }

    /// Ids of the selected rays, ascending (the first `limit` of them).
    pub fn select(&self, node: &Node, limit: Option<usize>) -> Result<Vec<u64>> {
        let plan = self.plan(node, limit)?;
        let batches = self.collect(plan)?;
        Ok(ray_ids(&batches))
    }

    /// How many rays are selected (at most `limit`). Where the path index decides the whole
    /// tree, the sum of the selected paths' ray counts (no ray is read); otherwise counted as
    /// the ids stream by: memory does not grow with the selection.
    pub fn count(&self, node: &Node, limit: Option<usize>) -> Result<u64> {
        let (key, known) = self.count_without_scan(node)?;
        if let Some(n) = known {
            return Ok(limit.map_or(n, |l| n.min(l as u64)));
        }
        let plan = self.count_plan(node, limit)?;
        let mut n = 0u64;
        self.try_for_each_batch(plan, |b| -> Result<()> {
            n += b.num_rows() as u64;
            Ok(())
        })?;
        if limit.is_none() {
            self.remember_count(key, n);
        }
        Ok(n)
    }

    /// The tree's key in the kept counts, and its whole count where it needs no scan: kept
    /// from an earlier count, or decided on the path tables (then kept).
    fn count_without_scan(&self, node: &Node) -> Result<(String, Option<u64>)> {
        let key = format!("{node:?}");
        let known = self.counts.lock().ok().and_then(|c| c.get(&key).copied());
        if known.is_some() {
            return Ok((key, known));
        }
        let on_paths = self.count_on_paths(node)?;
        if let Some(n) = on_paths {
            self.remember_count(key.clone(), n);
        }
        Ok((key, on_paths))
    }

    /// Keep a whole count of the tree printed as `key`.
    fn remember_count(&self, key: String, n: u64) {
        if let Ok(mut c) = self.counts.lock() {
            if c.len() >= COUNTS_KEPT {
                c.clear();
            }
            c.insert(key, n);
        }
    }

    /// Like [`Selector::select`], calling `progress(rows_scanned, rows_to_scan)` about four
    /// times a second while the scan runs. Rows in row groups that statistics prune are never
    /// scanned, so the count may end below the total.
    pub fn select_with_progress(
        &self,
        node: &Node,
        limit: Option<usize>,
        mut progress: impl FnMut(u64, u64),
    ) -> Result<Vec<u64>> {
        let plan = self.plan(node, limit)?;
        let (total, physical) = self.scanned_plan(plan)?;
        let task = self.ctx.task_ctx();
        let run = Arc::clone(&physical);
        let handle = self
            .runtime
            .spawn(async move { datafusion::physical_plan::collect(run, task).await });
        while !handle.is_finished() {
            std::thread::sleep(std::time::Duration::from_millis(250));
            progress(rows_scanned(physical.as_ref()), total);
        }
        let batches = self
            .runtime
            .block_on(handle)
            .map_err(|e| datafusion::error::DataFusionError::External(Box::new(e)))?
            .map_err(|e| self.named(e.into()))?;
        Ok(ray_ids(&batches))
    }

    /// [`Selector::count`] that calls `progress(rows_scanned, rows_to_scan)` about ten times
    /// a second while it runs and stops when `progress` returns `false` (the asker has gone):
    /// `None` then. A count decided on the path index is one step and reports no progress.
    pub fn count_with_progress(
        &self,
        node: &Node,
        mut progress: impl FnMut(u64, u64) -> bool,
    ) -> Result<Option<u64>> {
        let (key, known) = self.count_without_scan(node)?;
        if known.is_some() {
            return Ok(known);
        }
        let plan = self.count_plan(node, None)?;
        let (total, physical) = self.scanned_plan(plan)?;
        let task = self.ctx.task_ctx();
        let run = Arc::clone(&physical);
        let handle = self.runtime.spawn(async move {
            let mut stream = datafusion::physical_plan::execute_stream(run, task)?;
            let mut n = 0u64;
            while let Some(b) = stream.next().await {
                n += b?.num_rows() as u64;
            }
            Ok::<u64, datafusion::error::DataFusionError>(n)
        });
        while !handle.is_finished() {
            std::thread::sleep(std::time::Duration::from_millis(100));
            if !progress(rows_scanned(physical.as_ref()), total) {
                handle.abort();
                return Ok(None);
            }
        }
        let n = self
            .runtime
            .block_on(handle)
            .map_err(|e| datafusion::error::DataFusionError::External(Box::new(e)))?
            .map_err(|e| self.named(e.into()))?;
        self.remember_count(key, n);
        Ok(Some(n))
    }

    /// The physical plan of `plan`, and how many rows of the map's tables it scans (for
    /// progress).
    fn scanned_plan(
        &self,
        plan: LogicalPlan,
    ) -> Result<(u64, Arc<dyn datafusion::physical_plan::ExecutionPlan>)> {
        let total = self.rows_read_by(&plan);
        let physical = self.runtime.block_on(async {
            DataFrame::new(self.ctx.state(), plan)
                .create_physical_plan()
                .await
        })?;
        Ok((total, physical))
    }

    /// Rows of the map's tables that a plan scans.
    fn rows_read_by(&self, plan: &LogicalPlan) -> u64 {
        use datafusion::common::tree_node::{TreeNode, TreeNodeRecursion};
        let mut total = 0;
        let _ = plan.apply(|node| {
            if let LogicalPlan::TableScan(scan) = node {
                if let Some(t) = raymap_format::Table::from_name(scan.table_name.table()) {
                    total += self.map.row_count(t);
                } else if let Ok(p) = datafusion::datasource::source_as_provider(&scan.source)
                    && let Some(sel) = p.downcast_ref::<crate::evaluate::PerRaySelection>()
                {
                    total += sel
                        .tables_read()
                        .into_iter()
                        .map(|t| self.map.row_count(t))
                        .sum::<u64>();
                }
            }
            Ok(TreeNodeRecursion::Continue)
        });
        total
    }

    /// Run a logical plan to completion.
    pub fn collect(&self, plan: LogicalPlan) -> Result<Vec<RecordBatch>> {
        self.runtime
            .block_on(async {
                let df = self.ctx.execute_logical_plan(plan).await?;
                Ok(df.collect().await?)
            })
            .map_err(|e| self.named(e))
    }

    /// A query error where DataFusion's Parquet reader met a damaged page (a CRC-32
    /// mismatch, a page that does not decompress or decode): that reader names no file, so
    /// the map's pages are walked to find it, and the damage is named as `raymap verify`
    /// names it (file, row group, column). Other errors pass unchanged.
    pub fn named(&self, e: Error) -> Error {
        let Error::Query { source, .. } = &e else {
            return e;
        };
        let text = source.to_string();
        if !(text.contains("Parquet error") || text.contains("CRC checksum")) {
            return e;
        }
        match self.map.locate_damage() {
            Some(found) => Error::Format(found),
            None => e,
        }
    }

    /// Run a logical plan and hand each batch to `each` as it comes.
    pub fn for_each_batch(
        &self,
        plan: LogicalPlan,
        each: impl FnMut(RecordBatch) -> Result<()>,
    ) -> Result<()> {
        self.try_for_each_batch(plan, each)
    }

    /// [`Selector::for_each_batch`] for callers with their own error type: `each` may stop
    /// the query with any error that a query error converts into.
    pub fn try_for_each_batch<E: From<Error>>(
        &self,
        plan: LogicalPlan,
        mut each: impl FnMut(RecordBatch) -> std::result::Result<(), E>,
    ) -> std::result::Result<(), E> {
        self.batches_while(plan, |b| each(b).map(|()| true))
    }

    /// Hand each batch to `each` while it returns `true`; on `false` the query stops there
    /// (its stream is dropped, so no more is read), as for the first ids of a selection.
    pub fn batches_while<E: From<Error>>(
        &self,
        plan: LogicalPlan,
        mut each: impl FnMut(RecordBatch) -> std::result::Result<bool, E>,
    ) -> std::result::Result<(), E> {
        self.runtime.block_on(async {
            let df = self
                .ctx
                .execute_logical_plan(plan)
                .await
                .map_err(Error::from)?;
            let mut stream: SendableRecordBatchStream =
                df.execute_stream().await.map_err(Error::from)?;
            while let Some(batch) = stream.next().await {
                if !each(batch.map_err(|e| self.named(Error::from(e)))?)? {
                    break;
                }
            }
            Ok(())
        })
    }

    /// Start a logical plan and hand back its batches as an iterator that pulls them one at
    /// a time (blocking on this selector's runtime), an Arrow [`RecordBatchReader`]: what
    /// crosses to another runtime (the Python module's Arrow streams) without collecting
    /// the result first. The reader holds the selector, so it may outlive the caller's.
    pub fn stream(self: &Arc<Self>, plan: LogicalPlan) -> Result<BatchStream> {
        let stream = self
            .runtime
            .block_on(async {
                let df = self.ctx.execute_logical_plan(plan).await?;
                Ok::<_, Error>(df.execute_stream().await?)
            })
            .map_err(|e| self.named(e))?;
        Ok(BatchStream {
            schema: stream.schema(),
            stream: Some(stream),
            selector: Arc::clone(self),
        })
    }

    /// The plan of the tree's selection among the rays of `ranges` (inclusive id ranges,
    /// ascending, not touching), ids ascending; only those ranges' row groups are read.
    pub fn plan_within(&self, node: &Node, ranges: &[(u64, u64)]) -> Result<LogicalPlan> {
        crate::compile::compile_within(node, &self.tables, ranges)
    }

    /// The criterion as SQL text for another engine (`duckdb`, `postgres`, `spark`), over
    /// tables named as ours (`segments`, `hits`, `rays`, `paths`). Where it uses the path
    /// index (`crate::compile::compile_portable`) it names the map's unindexed ray ranges
    /// and the keys of the paths a path expression matches: it holds for the map as it is.
    pub fn portable_sql(&self, node: &Node, dialect: &str) -> Result<String> {
        use datafusion::sql::unparser::Unparser;
        use datafusion::sql::unparser::dialect::{
            CustomDialectBuilder, DuckDBDialect, PostgreSqlDialect,
        };
        if !matches!(dialect, "duckdb" | "postgres" | "spark") {
            return Err(Error::Criterion {
                input: dialect.to_string(),
                column: None,
                message: format!("no SQL dialect `{dialect}`: duckdb, postgres or spark"),
            });
        }
        // The plan as compiled, not optimized: DataFusion's optimizer pushes projections
        // through the joins' subquery aliases, and the unparser then names a table alias
        // outside the subquery that defines it (DuckDB and Spark both refuse such SQL; the
        // random trees of `cli/tests/portable.rs` found it). The other engine optimizes.
        let plan = crate::compile::compile_portable(node, &self.tables)?;
        // The one place where the dialects differ in what the plan says (quoting aside):
        // Spark reads Parquet's unsigned 64-bit columns as DECIMAL(20,0), on which `&` does
        // not exist.
        let plan = if dialect == "spark" {
            crate::compile::signed_masks(plan)?
        } else {
            plan
        };
        let statement = match dialect {
            "duckdb" => Unparser::new(&DuckDBDialect::new()).plan_to_sql(&plan),
            "postgres" => Unparser::new(&PostgreSqlDialect {}).plan_to_sql(&plan),
            _ => {
                let spark = CustomDialectBuilder::new()
                    .with_identifier_quote_style('`')
                    .build();
                Unparser::new(&spark).plan_to_sql(&plan)
            }
        }?;
        Ok(statement.to_string())
    }

    /// The ids that the criterion's portable SQL of `dialect` selects, run here: the text
    /// [`Selector::portable_sql`] prints, parsed and run by DataFusion over this map's tables
    /// (the check that the printed query means the criterion, without another engine).
    pub fn select_portable(&self, node: &Node, dialect: &str) -> Result<Vec<u64>> {
        let text = self.portable_sql(node, dialect)?;
        let plan = self.sql_plan(&text)?;
        let mut ids = ray_ids(&self.collect(plan)?);
        ids.sort_unstable();
        Ok(ids)
    }

    /// The logical plan of a SQL query; errors carry the list of tables and columns.
    pub fn sql_plan(&self, query: &str) -> Result<LogicalPlan> {
        self.runtime
            .block_on(async { self.ctx.state().create_logical_plan(query).await })
            .map_err(|source| Error::Query {
                source,
                context: describe_tables(&self.ctx),
            })
    }

    /// The optimized logical plan and the physical plan, as text.
    pub fn explain(&self, plan: LogicalPlan) -> Result<String> {
        self.runtime.block_on(async {
            let df = DataFrame::new(self.ctx.state(), plan);
            let batches = df.explain(false, false)?.collect().await?;
            let mut out = String::new();
            for b in &batches {
                let kinds = b.column(0).as_string::<i32>();
                let plans = b.column(1).as_string::<i32>();
                for i in 0..b.num_rows() {
                    out.push_str(&format!("{}:\n{}\n\n", kinds.value(i), plans.value(i)));
                }
            }
            Ok(out)
        })
    }
}

/// A running query's batches ([`Selector::stream`]).
pub struct BatchStream {
    schema: arrow_schema::SchemaRef,
    stream: Option<SendableRecordBatchStream>,
    selector: Arc<Selector>,
}

impl std::fmt::Debug for BatchStream {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BatchStream")
            .field("schema", &self.schema)
            .finish_non_exhaustive()
    }
}

impl Iterator for BatchStream {
    type Item = std::result::Result<RecordBatch, arrow_schema::ArrowError>;

    fn next(&mut self) -> Option<Self::Item> {
        let stream = self.stream.as_mut()?;
        let next = self.selector.runtime.block_on(stream.next());
        match next {
            Some(Ok(batch)) => Some(Ok(batch)),
            Some(Err(e)) => {
                self.stream = None;
                let e = self.selector.named(Error::from(e));
                Some(Err(arrow_schema::ArrowError::ExternalError(Box::new(e))))
            }
            None => {
                self.stream = None;
                None
            }
        }
    }
}

impl arrow_array::RecordBatchReader for BatchStream {
    fn schema(&self) -> arrow_schema::SchemaRef {
        Arc::clone(&self.schema)
    }
}

impl Drop for BatchStream {
    fn drop(&mut self) {
        // A stream dropped part-way stops its tasks inside the runtime it runs on.
        let _inside = self.selector.runtime.enter();
        self.stream = None;
    }
}

/// Rows the scans of a running physical plan have gone through so far (those filtered out
/// inside the Parquet decoder included).
fn rows_scanned(plan: &dyn datafusion::physical_plan::ExecutionPlan) -> u64 {
    let mut n = 0;
    if plan.name() == "DataSourceExec"
        && let Some(m) = plan.metrics()
    {
        n += m.output_rows().unwrap_or(0) as u64;
        n += m
            .sum_by_name("pushdown_rows_pruned")
            .map_or(0, |v| v.as_usize() as u64);
    }
    for child in plan.children() {
        n += rows_scanned(child.as_ref());
    }
    n
}

/// The `ray_id` column of result batches.
pub fn ray_ids(batches: &[RecordBatch]) -> Vec<u64> {
    batches
        .iter()
        .filter_map(|b| b.column_by_name("ray_id"))
        .flat_map(|c| c.as_primitive::<UInt64Type>().values().to_vec())
        .collect()
}
