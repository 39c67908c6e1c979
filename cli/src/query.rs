//! `raymap sql` and `raymap select`.

use crate::outln;
use anyhow::{Context, Result};
use raymap_sql::datafusion::arrow::array::{RecordBatch, UInt64Array};
use raymap_sql::datafusion::arrow::datatypes::{DataType, Field, Schema};
use raymap_sql::datafusion::logical_expr::LogicalPlan;
use raymap_sql::{QueryOptions, Selector};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum TableFormat {
    Table,
    Csv,
    Json,
}

/// How every query opens its map.
#[derive(Debug, Clone, Copy, clap::Args)]
pub struct OpenArgs {
    /// Query threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Memory budget of the query in MiB; operators spill or fail above it.
    #[arg(long, value_name = "MIB", default_value_t = raymap_sql::tables::DEFAULT_MEMORY_LIMIT >> 20)]
    pub memory_limit: usize,
    /// Leave damaged parts out (and say how many rays that leaves out) instead of failing.
    #[arg(long)]
    pub skip_damaged: bool,
    /// Evaluate filters inside the Parquet decoder instead of decoding every projected
    /// column and filtering afterwards (slower on ray maps so far; both give the same rows).
    #[arg(long)]
    pub pushdown: bool,
    /// How criteria run: `per-ray` (one operator decides the tree ray by ray over the sorted
    /// tables), `joins` (DataFusion's aggregates and merge joins) or `auto` (per-ray, except
    /// joins where `hits` decides the tree alone); all select the same rays, the choice
    /// is for comparing them.
    #[arg(long, value_enum, default_value_t = CriterionPlanArg::Auto)]
    pub plan: CriterionPlanArg,
    /// Count `segments` rows for every criterion instead of deciding the path-decided
    /// leaves once per unique path on the path index (format 1.3): the same rays, slower;
    /// for comparing the two.
    #[arg(long)]
    pub no_index: bool,
}

#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum CriterionPlanArg {
    Auto,
    PerRay,
    Joins,
}

pub(crate) fn open(map: &Path, a: OpenArgs) -> Result<Selector> {
    open_share(map, a, None)
}

/// [`open`] with only the parts of `share` (`select --parts K/N`).
pub(crate) fn open_share(
    map: &Path,
    a: OpenArgs,
    share: Option<raymap_format::shard::ShardInfo>,
) -> Result<Selector> {
    open_leaving_out(map, a, share, &[])
}

/// Run `work` on the map; with `--skip-damaged`, a part whose page is found damaged while
/// `work` reads it (a CRC-32 mismatch, a page that does not decode: damage that opening the
/// map cannot see without reading every page) is left out and `work` runs again on the
/// other parts, so that the answer is the same as for a part left out when the map opened.
pub(crate) fn with_selector<T>(
    map: &Path,
    a: OpenArgs,
    share: Option<raymap_format::shard::ShardInfo>,
    mut work: impl FnMut(&Selector) -> Result<T>,
) -> Result<T> {
    // The damaged files found so far, with what is wrong with each.
    let mut left_out: Vec<(PathBuf, String)> = Vec::new();
    loop {
        let s = open_leaving_out(map, a, share, &left_out)?;
        match work(&s) {
            Err(e) if a.skip_damaged => match damaged_file(&e) {
                Some(found) if !left_out.iter().any(|(p, _)| *p == found.0) => {
                    eprintln!(
                        "warning: {}: damaged: {}; its part is left out and the query runs again (--skip-damaged)",
                        found.0.display(),
                        found.1
                    );
                    left_out.push(found);
                }
                _ => return Err(e),
            },
            r => return r,
        }
    }
}

/// The damaged table file an error is about, and what is wrong with it.
fn damaged_file(e: &anyhow::Error) -> Option<(PathBuf, String)> {
    let found = match e.downcast_ref::<raymap_sql::Error>() {
        Some(raymap_sql::Error::Format(f)) => Some(f),
        _ => e.downcast_ref::<raymap_format::Error>(),
    }?;
    match found {
        raymap_format::Error::Corrupt { path, detail } => Some((path.clone(), detail.clone())),
        _ => None,
    }
}

/// [`open_share`] with the parts of the files in `left_out` left out as damaged.
fn open_leaving_out(
    map: &Path,
    a: OpenArgs,
    share: Option<raymap_format::shard::ShardInfo>,
    left_out: &[(PathBuf, String)],
) -> Result<Selector> {
    let mut m = raymap_format::RayMap::open_with(
        map,
        raymap_format::OpenOptions {
            skip_damaged: a.skip_damaged,
            parts: share,
        },
    )?;
    for (path, detail) in left_out {
        let why = raymap_format::Error::Corrupt {
            path: path.clone(),
            detail: detail.clone(),
        };
        m.leave_out(path, why);
    }
    if !m.damaged().is_empty() {
        let saved = m.manifest().saved_rays();
        for d in m.damaged() {
            eprintln!("warning: skipped damaged part: {d}");
        }
        eprintln!(
            "warning: {} damaged part(s) left out: the query sees {} of the {saved} saved rays",
            m.damaged().len(),
            m.ray_count()
        );
    }
    Ok(Selector::new(m, options(a)?)?)
}

/// The query options the flags ask for.
pub(crate) fn options(a: OpenArgs) -> Result<QueryOptions> {
    if a.threads == Some(0) {
        anyhow::bail!("--threads must be at least 1");
    }
    if a.memory_limit == 0 {
        anyhow::bail!("--memory-limit must be at least 1 MiB");
    }
    let options = QueryOptions {
        partitions: a.threads.unwrap_or(0),
        memory_limit: a.memory_limit.saturating_mul(1 << 20),
        pushdown: a.pushdown,
        plan: match a.plan {
            CriterionPlanArg::Auto => raymap_sql::CriterionPlan::Auto,
            CriterionPlanArg::PerRay => raymap_sql::CriterionPlan::PerRay,
            CriterionPlanArg::Joins => raymap_sql::CriterionPlan::Joins,
        },
        path_index: !a.no_index,
        path_index_always: false,
    };
    Ok(options)
}

/// Write batches to a Parquet file: beside it first, renamed when complete, so that a
/// failed query leaves nothing half-written under the name.
struct ParquetOut {
    path: PathBuf,
    tmp: PathBuf,
    writer: Option<parquet::arrow::ArrowWriter<std::fs::File>>,
}

impl ParquetOut {
    fn new(path: &Path) -> Result<ParquetOut> {
        if path.extension().and_then(|e| e.to_str()) != Some("parquet") {
            anyhow::bail!(
                "{}: results are written as Parquet; name the file *.parquet",
                path.display()
            );
        }
        Ok(ParquetOut {
            path: path.to_path_buf(),
            tmp: path.with_extension("parquet.tmp"),
            writer: None,
        })
    }

    fn write(&mut self, batch: &RecordBatch) -> Result<()> {
        if self.writer.is_none() {
            let file = std::fs::File::create(&self.tmp)
                .with_context(|| format!("creating {}", self.tmp.display()))?;
            let props = parquet::file::properties::WriterProperties::builder()
                .set_compression(parquet::basic::Compression::ZSTD(Default::default()))
                .build();
            self.writer = Some(parquet::arrow::ArrowWriter::try_new(
                file,
                batch.schema(),
                Some(props),
            )?);
        }
        if let Some(w) = &mut self.writer {
            w.write(batch)
                .with_context(|| format!("writing {}", self.tmp.display()))?;
        }
        Ok(())
    }

    fn finish(mut self, schema: Arc<Schema>) -> Result<()> {
        if self.writer.is_none() {
            // An empty result is still a valid file with the result's columns.
            self.write(&RecordBatch::new_empty(schema))?;
        }
        if let Some(w) = self.writer.take() {
            w.close()
                .with_context(|| format!("writing {}", self.tmp.display()))?;
        }
        std::fs::rename(&self.tmp, &self.path)
            .with_context(|| format!("writing {}", self.path.display()))?;
        Ok(())
    }
}

pub fn sql(
    map: &Path,
    query: &str,
    format: TableFormat,
    output: Option<&Path>,
    open_args: OpenArgs,
) -> Result<()> {
    with_selector(map, open_args, None, |s| sql_on(s, query, format, output))
}

fn sql_on(s: &Selector, query: &str, format: TableFormat, output: Option<&Path>) -> Result<()> {
    let plan = s.sql_plan(query)?;
    let schema = Arc::new(plan.schema().as_arrow().clone());
    if let Some(path) = output {
        let mut out = ParquetOut::new(path)?;
        let mut rows = 0;
        s.for_each_batch(plan, |b| {
            rows += b.num_rows();
            out.write(&b).map_err(|e| raymap_sql::Error::Io {
                path: path.to_path_buf(),
                source: std::io::Error::other(e.to_string()),
            })
        })?;
        out.finish(schema)?;
        eprintln!("wrote {rows} rows to {}", path.display());
        return Ok(());
    }
    let batches = s.collect(plan)?;
    print_batches(&batches, schema, format)
}

fn print_batches(batches: &[RecordBatch], schema: Arc<Schema>, format: TableFormat) -> Result<()> {
    use raymap_sql::datafusion::arrow;
    match format {
        TableFormat::Table => {
            let text = if batches.is_empty() {
                arrow::util::pretty::pretty_format_batches(&[RecordBatch::new_empty(schema)])?
            } else {
                arrow::util::pretty::pretty_format_batches(batches)?
            };
            outln!("{text}");
        }
        TableFormat::Csv => {
            let mut buf = Vec::new();
            {
                let mut w = arrow::csv::WriterBuilder::new()
                    .with_header(true)
                    .build(&mut buf);
                if batches.is_empty() {
                    w.write(&RecordBatch::new_empty(schema))?;
                }
                for b in batches {
                    w.write(b)?;
                }
            }
            outln!("{}", String::from_utf8_lossy(&buf).trim_end());
        }
        TableFormat::Json => {
            let mut w = arrow::json::ArrayWriter::new(Vec::new());
            for b in batches {
                w.write(b)?;
            }
            w.finish()?;
            let buf = w.into_inner();
            outln!(
                "{}",
                if buf.is_empty() {
                    "[]".into()
                } else {
                    String::from_utf8_lossy(&buf)
                }
            );
        }
    }
    Ok(())
}

pub struct SelectArgs<'a> {
    pub map: &'a Path,
    pub criterion: &'a str,
    pub limit: Option<usize>,
    pub count: bool,
    pub explain: bool,
    pub output: Option<&'a Path>,
    pub json: bool,
    /// Only this share of the parts (`--parts K/N`).
    pub parts: Option<raymap_format::shard::ShardInfo>,
    pub open: OpenArgs,
}

/// The one-line summary on stderr; returns the map's ray count.
fn say_selected(s: &Selector, n: u64, start: Instant) -> u64 {
    let seconds = start.elapsed().as_secs_f64();
    let total = s.map().ray_count();
    let segments = s.map().row_count(raymap_format::Table::Segments);
    eprintln!(
        "selected {n} of {total} rays in {seconds:.3} s ({:.0} segment rows/s over {segments} rows)",
        segments as f64 / seconds.max(1e-9),
    );
    total
}

pub fn select(a: SelectArgs) -> Result<()> {
    with_selector(a.map, a.open, a.parts, |s| select_on(s, &a))
}

fn select_on(s: &Selector, a: &SelectArgs) -> Result<()> {
    // Parsed once: the tree is bound here and printed in its JSON form below.
    let criterion = raymap_sql::parse_any(a.criterion)?;
    let node = criterion.bind(&s.map().manifest().scene, a.criterion)?;
    let counting = a.count && a.output.is_none();
    let plan: LogicalPlan = if counting {
        s.count_plan(&node, a.limit)?
    } else {
        s.plan(&node, a.limit)?
    };
    let on_paths = counting && a.limit.is_none() && raymap_sql::on_paths::applies(s, &node);
    if a.explain {
        if on_paths {
            let unindexed = s
                .tables()
                .index
                .as_ref()
                .map_or(0, |c| c.rays_in_unindexed_chunks());
            outln!(
                "count: the path index decides the whole tree (detector leaves where each path's rays registered alike, which the count finds out; else the plan below counts); the count is the sum of the selected paths' ray counts in the path tables (paths.rays), and no ray is read but those of the chunks with rays without a path key ({unindexed} rays), decided ray by ray. Selecting the ids runs:"
            );
        }
        outln!("{}", s.explain(plan)?.trim_end());
        return Ok(());
    }
    let start = Instant::now();
    if counting {
        // From the path tables where they decide the tree; otherwise counted as the ids
        // stream by: constant memory however many rays are selected.
        let n = match a.limit {
            None => raymap_sql::on_paths::count(s, &node)?,
            Some(_) => s.count(&node, a.limit)?,
        };
        let total = say_selected(s, n, start);
        if a.json {
            let v = serde_json::json!({
                "criterion": serde_json::from_str::<serde_json::Value>(&criterion.to_json())?,
                "rays": total,
                "selected": n,
                "limit": a.limit,
            });
            outln!("{}", serde_json::to_string_pretty(&v)?);
        } else {
            outln!("{n}");
        }
        return Ok(());
    }
    let ids = if std::io::stderr().is_terminal() {
        let ids = s.select_with_progress(&node, a.limit, |done, total| {
            eprint!(
                "\rscanning: {:.0}% of {total} rows",
                100.0 * done as f64 / total.max(1) as f64
            );
        })?;
        eprint!("\r\x1b[K");
        ids
    } else {
        s.select(&node, a.limit)?
    };
    let total = say_selected(s, ids.len() as u64, start);
    if let Some(path) = a.output {
        let schema = Arc::new(Schema::new(vec![Field::new(
            "ray_id",
            DataType::UInt64,
            false,
        )]));
        let batch = RecordBatch::try_new(
            schema.clone(),
            vec![Arc::new(UInt64Array::from(ids.clone()))],
        )?;
        let mut out = ParquetOut::new(path)?;
        out.write(&batch)?;
        out.finish(schema)?;
    }
    if a.json {
        let mut v = serde_json::json!({
            "criterion": serde_json::from_str::<serde_json::Value>(&criterion.to_json())?,
            "rays": total,
            "selected": ids.len(),
            "limit": a.limit,
        });
        if !a.count {
            v["ray_ids"] = serde_json::json!(ids);
        }
        outln!("{}", serde_json::to_string_pretty(&v)?);
    } else if a.count {
        outln!("{}", ids.len());
    } else if a.output.is_none() {
        for id in &ids {
            outln!("{id}");
        }
    }
    Ok(())
}
