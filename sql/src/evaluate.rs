//! The per-ray evaluator: one operator that decides a criterion tree ray by ray.
//!
//! Its inputs are the `rays` summary and the tables whose rows a leaf counts (`segments`,
//! `hits`), scanned with the columns the leaves read. All are sorted by `ray_id` and split
//! into the same ray ranges per partition, so one partition walks them side by side:
//!
//! 1. take a batch of `rays` and evaluate the summary leaves on it (vectorized);
//! 2. for each counted table, evaluate every row test on its batches (vectorized), then add
//!    each matching row to its ray's counter (the rows of a ray are contiguous; a binary
//!    search finds where the rays batch ends, a merge finds each row's ray);
//! 3. turn the counters into leaf values by their count conditions, combine the leaves by
//!    the tree with SQL's three-valued AND/OR/NOT, and emit the ids that are true.
//!
//! No hash table, no join, no per-row aggregate state: memory is one batch per input and a
//! counter per (ray of the batch, counted leaf). A row whose ray is not in `rays` (inputs out
//! of step) is an error, never a silently wrong answer.

use crate::criteria::pattern::Automaton;
use crate::criteria::{Count, Leaf, Node};
use crate::leaves::{
    Input, atom_test, false_without_rows, input_of, leaf_count, path_decides, rays_test, row_test,
};
use crate::tables::{IndexCoverage, MapTables};
use arrow_array::cast::AsArray;
use arrow_array::types::UInt64Type;
use arrow_array::{Array, ArrayRef, BooleanArray, RecordBatch};
use arrow_buffer::BooleanBuffer;
use arrow_schema::{DataType, Field, Schema, SchemaRef};
use async_trait::async_trait;
use datafusion::arrow::compute::kernels::boolean::{and_kleene, not, or_kleene};
use datafusion::arrow::compute::{filter, prep_null_mask_filter};
use datafusion::catalog::{Session, TableProvider};
use datafusion::common::runtime::SpawnedTask;
use datafusion::common::tree_node::TreeNodeRecursion;
use datafusion::common::{DFSchema, DataFusionError, internal_err};
use datafusion::datasource::TableType;
use datafusion::execution::session_state::{SessionState, SessionStateBuilder};
use datafusion::execution::{SendableRecordBatchStream, TaskContext};
use datafusion::logical_expr::Expr;
use datafusion::physical_expr::{
    Distribution, EquivalenceProperties, LexOrdering, OrderingRequirements, Partitioning,
    PhysicalExpr, PhysicalSortExpr,
};
use datafusion::physical_plan::execution_plan::{Boundedness, EmissionType};
use datafusion::physical_plan::stream::RecordBatchStreamAdapter;
use datafusion::physical_plan::{
    DisplayAs, DisplayFormatType, ExecutionPlan, ExecutionPlanProperties, PlanProperties,
};
use futures::StreamExt;
use std::collections::HashMap;
use std::fmt;
use std::sync::Arc;

type DfResult<T> = datafusion::error::Result<T>;
/// Per-row tests (a leaf's expressions), physical over a scan's schema.
type Tests = Vec<Arc<dyn PhysicalExpr>>;

/// Where a leaf's value comes from.
#[derive(Debug, Clone)]
enum Slot {
    /// Summary test number `i` on the `rays` batch.
    Summary(usize),
    /// Counter `row` of counted input `input`, tested by `count`.
    Counted {
        input: usize,
        row: usize,
        count: Count,
    },
    /// Automaton `k` of counted input `input` (`segments`): accepted or not.
    Automaton { input: usize, k: usize },
    /// A detector leaf without a region, decided per path from the path flux tables (format
    /// 1.7: how many of the path's rays registered there, and between how many times each)
    /// where they settle it; only in the layouts of
    /// [`PerRaySelection::for_indexed_rays`] with hits.
    PathHits { detector: u16, count: Count },
}

/// A path expression in a counted input: which of the input's row tests are its atoms.
#[derive(Debug, Clone)]
struct AutomatonRun {
    /// `atoms[a]`: the row test of atom `a`.
    atoms: Vec<usize>,
    /// `by_atom[a]`: the automaton's positions that test atom `a`.
    by_atom: Vec<u64>,
    automaton: Arc<Automaton>,
}

impl AutomatonRun {
    /// Per row, the positions it matches, from the set bits of the atoms' row-test masks.
    fn matched(&self, masks: &[BooleanArray], rows: usize) -> Vec<u64> {
        let mut m = vec![0u64; rows];
        for (atom, &t) in self.atoms.iter().enumerate() {
            for r in masks[t].values().set_indices() {
                m[r] |= self.by_atom[atom];
            }
        }
        m
    }
}

/// The criterion tree over slots.
#[derive(Debug, Clone)]
enum Tree {
    Const(bool),
    Leaf(usize),
    Not(Box<Tree>),
    And(Vec<Tree>),
    Or(Vec<Tree>),
}

/// The leaves of a tree sorted by where they are decided, as logical expressions.
#[derive(Debug, Clone)]
struct Layout {
    tree: Tree,
    slots: Vec<Slot>,
    /// Summary tests on `rays`.
    summary: Vec<Expr>,
    /// Counted inputs: the table and its row tests.
    counted: Vec<(Input, Vec<Expr>)>,
    /// Path expressions, per counted input (only `segments` has any).
    automata: Vec<Vec<AutomatonRun>>,
    /// No summary leaf, one counted input, and the tree is false for a ray without rows
    /// there: that input alone drives the walk and `rays` is not read (a detector region
    /// reads `hits` only).
    driven: bool,
    /// The path index decides every `segments` leaf (the map has one, and no leaf is on a
    /// mesh triangle): their row tests run on the path tables, once per unique path, and
    /// `segments` is read only for the rays without a path key.
    indexed: bool,
    /// Every ray has a path key and every leaf is a function of the path (no `source`,
    /// no detector leaf): the whole tree is decided once per unique path, every leaf on
    /// the path tables, and the walk reads only `rays.ray_id` and `rays.path`.
    on_paths: bool,
    /// Detector leaves without a region become [`Slot::PathHits`] (a tree on the paths).
    hits_on_paths: bool,
}

impl Layout {
    /// `index`: whether the map has a path index that the options allow, and whether it
    /// has every ray.
    /// No leaf, nothing decided yet.
    fn empty() -> Layout {
        Layout {
            tree: Tree::Const(false),
            slots: Vec::new(),
            summary: Vec::new(),
            counted: Vec::new(),
            automata: Vec::new(),
            driven: false,
            indexed: false,
            on_paths: false,
            hits_on_paths: false,
        }
    }

    /// Whether `leaf` is a function of a ray's path, so that a tree of such leaves is
    /// decided once per unique path; with `hits`, detector leaves without a region count
    /// (settled per path from the path flux tables, where they can be).
    fn of_the_path(leaf: &Leaf, faces: bool, hits: bool) -> bool {
        match leaf {
            Leaf::Source(_) => false,
            Leaf::Hits { region, .. } => hits && region.is_none(),
            // Summary leaves (events anywhere, objects, faces, vertex count) are functions
            // of the path too.
            _ => path_decides(leaf) || input_of(leaf, faces) == Input::Rays,
        }
    }

    fn new(node: &Node, faces: bool, index: IndexUse) -> Layout {
        let mut layout = Layout::empty();
        let mut seen: Vec<Leaf> = Vec::new();
        // Only where `segments` would be read: a tree that the summary decides alone reads
        // `rays` either way, and its summary columns cost less than `rays.path`.
        if index == IndexUse::Whole
            && node
                .leaves()
                .iter()
                .any(|l| input_of(l, faces) == Input::Segments)
            && node
                .leaves()
                .iter()
                .all(|l| Layout::of_the_path(l, faces, false))
        {
            layout.on_paths = true;
            layout.tree = layout.build(node, faces, true, &mut seen);
            layout.indexed = true;
            return layout;
        }
        let index = index != IndexUse::No;
        layout.tree = layout.build(node, faces, false, &mut seen);
        let segment_leaves: Vec<&Leaf> = seen
            .iter()
            .filter(|l| input_of(l, faces) == Input::Segments)
            .collect();
        layout.indexed =
            index && !segment_leaves.is_empty() && segment_leaves.iter().all(|l| path_decides(l));
        // An indexed walk reads `rays` for the path keys, so it is never driven by segments;
        // an automaton needs every row of a ray, not only the matching ones.
        layout.driven = layout.summary.is_empty()
            && layout.automata.iter().all(Vec::is_empty)
            && layout.counted.len() == 1
            && false_without_rows(node, layout.counted[0].0, faces)
            && !(layout.indexed && layout.counted[0].0 == Input::Segments);
        layout
    }

    /// The layout of a tree decided whole on the path tables, detector leaves without a
    /// region included (as [`Slot::PathHits`]): `None` where a leaf is not a function of the
    /// path (a source, a region, a triangle).
    fn on_paths_with_hits(node: &Node, faces: bool) -> Option<Layout> {
        if !node
            .leaves()
            .iter()
            .all(|l| Layout::of_the_path(l, faces, true))
        {
            return None;
        }
        let mut layout = Layout {
            indexed: true,
            on_paths: true,
            hits_on_paths: true,
            ..Layout::empty()
        };
        layout.tree = layout.build(node, faces, true, &mut Vec::new());
        Some(layout)
    }

    /// `paths`: every leaf is counted on `segments` (decided on the path tables), summary
    /// leaves included.
    fn build(&mut self, node: &Node, faces: bool, paths: bool, seen: &mut Vec<Leaf>) -> Tree {
        let mut all = |args: &[Node], s: &mut Self| -> Vec<Tree> {
            args.iter()
                .map(|a| s.build(a, faces, paths, seen))
                .collect()
        };
        match node {
            Node::Const(b) => Tree::Const(*b),
            Node::Not(a) => Tree::Not(Box::new(all(std::slice::from_ref(a), self).remove(0))),
            Node::And(args) => Tree::And(all(args, self)),
            Node::Or(args) => Tree::Or(all(args, self)),
            Node::Leaf(leaf) => {
                if let Some(i) = seen.iter().position(|l| l == leaf) {
                    return Tree::Leaf(i);
                }
                if let (
                    true,
                    true,
                    Leaf::Hits {
                        detector, count, ..
                    },
                ) = (paths, self.hits_on_paths, leaf)
                {
                    seen.push(leaf.clone());
                    self.slots.push(Slot::PathHits {
                        detector: *detector,
                        count: *count,
                    });
                    return Tree::Leaf(self.slots.len() - 1);
                }
                let input = match input_of(leaf, faces) {
                    Input::Rays if paths => Input::Segments,
                    other => other,
                };
                let slot = match input {
                    Input::Rays => {
                        self.summary.push(
                            rays_test(leaf, "", faces).unwrap_or(datafusion::prelude::lit(false)),
                        );
                        Slot::Summary(self.summary.len() - 1)
                    }
                    table => {
                        let input = match self.counted.iter().position(|(t, _)| *t == table) {
                            Some(i) => i,
                            None => {
                                self.counted.push((table, Vec::new()));
                                self.automata.push(Vec::new());
                                self.counted.len() - 1
                            }
                        };
                        let rows = &mut self.counted[input].1;
                        if let Leaf::Pattern(p) = leaf {
                            let atoms = p
                                .atoms
                                .iter()
                                .map(|a| {
                                    rows.push(atom_test(a));
                                    rows.len() - 1
                                })
                                .collect();
                            let automata = &mut self.automata[input];
                            automata.push(AutomatonRun {
                                atoms,
                                by_atom: p.automaton.positions_by_atom(p.atoms.len()),
                                automaton: Arc::clone(&p.automaton),
                            });
                            Slot::Automaton {
                                input,
                                k: automata.len() - 1,
                            }
                        } else {
                            rows.push(row_test(leaf));
                            Slot::Counted {
                                input,
                                row: rows.len() - 1,
                                count: leaf_count(leaf),
                            }
                        }
                    }
                };
                seen.push(leaf.clone());
                self.slots.push(slot);
                Tree::Leaf(self.slots.len() - 1)
            }
        }
    }
}

/// What the path index can do for a layout.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum IndexUse {
    No,
    /// Decide the `segments` leaves; some rays lack a key.
    Partial,
    /// Every ray has a key.
    Whole,
}

/// Whether `hits` decides the tree alone: detector leaves only, and the tree false for a
/// ray without hits rows (the evaluator would then read `hits` only).
pub fn hits_decide_alone(node: &Node, faces: bool) -> bool {
    let layout = Layout::new(node, faces, IndexUse::No);
    layout.driven
        && layout
            .counted
            .first()
            .is_some_and(|(t, _)| *t == Input::Hits)
}

/// The schema of a selection: the selected ids.
pub fn selection_schema() -> SchemaRef {
    Arc::new(Schema::new(vec![Field::new(
        "ray_id",
        DataType::UInt64,
        false,
    )]))
}

/// A criterion as a table of the selected `ray_id`s, scanned by the per-ray evaluator.
#[derive(Debug)]
pub struct PerRaySelection {
    layout: Layout,
    tables: MapTables,
    schema: SchemaRef,
    text: String,
    /// Only the rays of these inclusive `(first, last)` id ranges (ascending, not touching):
    /// the scans skip every other row group, a tree on the paths every other part.
    within: Option<Arc<Vec<(u64, u64)>>>,
}

impl PerRaySelection {
    pub fn new(node: &Node, tables: &MapTables) -> PerRaySelection {
        PerRaySelection {
            layout: Layout::new(
                node,
                tables.ray_faces,
                match &tables.index {
                    Some(c) if c.unindexed.is_empty() => IndexUse::Whole,
                    Some(c) if tables.index_always || c.spares_most() => IndexUse::Partial,
                    _ => IndexUse::No,
                },
            ),
            tables: tables.clone(),
            schema: selection_schema(),
            text: format!("{node:?}"),
            within: None,
        }
    }

    /// The selection among the rays of `ranges` only (inclusive id ranges, ascending, not
    /// touching): what a sample of whole chunks reads. Rays outside them may still come out
    /// of a row group that straddles a range's end; the caller filters the ids.
    pub fn within(mut self, ranges: Vec<(u64, u64)>) -> PerRaySelection {
        self.within = Some(Arc::new(ranges));
        self
    }

    /// `plan` skipping the row groups outside [`PerRaySelection::within`] (and outside
    /// `also`, where given).
    fn restricted(
        &self,
        plan: Arc<dyn ExecutionPlan>,
        also: Option<&[(u64, u64)]>,
        state: &dyn Session,
    ) -> DfResult<Arc<dyn ExecutionPlan>> {
        let ranges = match (self.within.as_deref(), also) {
            (None, None) => return Ok(plan),
            (Some(w), None) => w.clone(),
            (None, Some(a)) => a.to_vec(),
            (Some(w), Some(a)) => intersect(w, a),
        };
        if ranges.is_empty() {
            // Nothing to read: a range that no ray id reaches prunes every row group.
            return pruned_to(plan, &[(u64::MAX, u64::MAX)], state);
        }
        pruned_to(plan, &ranges, state)
    }

    /// The map tables the evaluator reads (`segments` only where a ray lacks a path key).
    pub fn tables_read(&self) -> Vec<raymap_format::Table> {
        let mut out = Vec::new();
        if !self.layout.driven {
            out.push(raymap_format::Table::Rays);
        }
        for (t, _) in &self.layout.counted {
            match t {
                Input::Hits => out.push(raymap_format::Table::Hits),
                _ if self.index().is_some_and(|c| c.unindexed.is_empty()) => {}
                _ => out.push(raymap_format::Table::Segments),
            }
        }
        out
    }

    /// Where the whole tree is decided on the paths: how many rays it selects, the sum of
    /// the selected paths' ray counts in the path tables, so that no ray is read. `None`
    /// where the tree is not decided so.
    pub async fn count_on_paths(
        &self,
        state: &dyn Session,
        context: Arc<TaskContext>,
    ) -> DfResult<Option<u64>> {
        if self
            .tables
            .index
            .as_ref()
            .is_none_or(|c| !c.unindexed.is_empty())
        {
            return Ok(None);
        }
        Ok(self
            .selected_paths(state, context)
            .await?
            .filter(|p| p.undecided == 0)
            .map(|p| p.rays()))
    }

    /// The selection of a tree that the path index decides whole for every ray that has a
    /// path key (every leaf a function of the path), whether or not every ray has one:
    /// `None` where the map has no path index or a leaf is not a function of the path.
    /// Its [`PerRaySelection::selected_paths`] leaves the rays without a key to the caller.
    /// With `hits`, detector leaves without a region join (decided per path from the path
    /// flux tables, where every indexed part has one, and where each path's hits settle
    /// them: [`SelectedPaths::undecided`] counts the paths they do not).
    pub fn for_indexed_rays(
        node: &Node,
        tables: &MapTables,
        hits: bool,
    ) -> Option<PerRaySelection> {
        let cover = tables.index.as_ref()?;
        let plain = Layout::new(node, tables.ray_faces, IndexUse::Whole);
        let layout = if plain.on_paths {
            plain
        } else if hits && cover.has_path_flux() {
            Layout::on_paths_with_hits(node, tables.ray_faces)?
        } else {
            return None;
        };
        Some(PerRaySelection {
            layout,
            tables: tables.clone(),
            schema: selection_schema(),
            text: format!("{node:?}"),
            within: None,
        })
    }

    /// Where the whole tree is decided on the paths: which paths of each part it selects,
    /// from the path tables alone. `None` where the tree is not decided so.
    pub async fn selected_paths(
        &self,
        state: &dyn Session,
        context: Arc<TaskContext>,
    ) -> DfResult<Option<SelectedPaths>> {
        if !self.layout.on_paths {
            return Ok(None);
        }
        // A tree of detector leaves alone tests no step: the tables are read for their
        // paths and ray counts.
        let (rows, automata) = match (self.layout.counted.first(), self.layout.automata.first()) {
            (Some((_, rows)), Some(automata)) => (rows.clone(), automata.clone()),
            _ => (Vec::new(), Vec::new()),
        };
        let rows = &rows;
        let hits = if self
            .layout
            .slots
            .iter()
            .any(|s| matches!(s, Slot::PathHits { .. }))
        {
            let cover = self.tables.index.clone().unwrap_or_default();
            let read = SpawnedTask::spawn_blocking(move || path_hits_of(&cover))
                .join()
                .await
                .map_err(|e| DataFusionError::External(Box::new(e)))??;
            Some(Arc::new(read))
        } else {
            None
        };
        let (plan, tests) = scan_partitioned(
            state,
            self.tables.paths_partitions,
            &self.tables.paths,
            "path",
            &["rays"],
            rows,
        )
        .await?;
        let side = PathSide {
            plan,
            tests,
            automata,
            tree: Some(Arc::new((
                self.layout.tree.clone(),
                self.layout.slots.clone(),
            ))),
            hits,
            values: Arc::new(tokio::sync::OnceCell::new()),
        };
        let values = side.values(&context).await?;
        Ok(Some(SelectedPaths {
            undecided: values
                .parts
                .values()
                .map(|p| p.selected.iter().filter(|&&s| s == 3).count() as u64)
                .sum(),
            parts: values
                .parts
                .iter()
                .map(|(&k, p)| {
                    (
                        k,
                        PartPaths {
                            selected: p.selected.iter().map(|&s| s == 1).collect(),
                            rays: p.rays.clone(),
                        },
                    )
                })
                .collect(),
        }))
    }

    /// Whether the path index decides the tree's `segments` leaves.
    pub fn uses_index(&self) -> bool {
        self.layout.indexed
    }

    fn index(&self) -> Option<&Arc<IndexCoverage>> {
        self.tables.index.as_ref().filter(|_| self.layout.indexed)
    }
}

/// The paths a tree decided on the path tables selects, by part.
#[derive(Debug, Clone, Default)]
pub struct SelectedPaths {
    /// By part key (`run << 24 | part`, the key's bits above the local id).
    pub parts: HashMap<u64, PartPaths>,
    /// Paths whose rays the tree does not settle together (a detector leaf on a path some
    /// of whose rays registered there and some not): the selection is not decided per path
    /// where this is not 0.
    pub undecided: u64,
}

/// The path flux tables' hit counts of the covered parts, by path key.
fn path_hits_of(cover: &IndexCoverage) -> DfResult<PathHits> {
    let tables = cover
        .path_flux()
        .map_err(|e| DataFusionError::External(Box::new(e)))?;
    let mut out = PathHits::new();
    for r in tables.iter().flatten() {
        let s = &r.sums;
        out.entry(r.key)
            .or_default()
            .push((s.detector, s.rays, s.min_hits, s.max_hits));
    }
    Ok(out)
}

/// One part's paths, by local id (a key's low 24 bits).
#[derive(Debug, Clone, Default)]
pub struct PartPaths {
    /// Whether the tree selects the path (false where the table has no such path).
    pub selected: Vec<bool>,
    /// The table's ray count of each path.
    pub rays: Vec<u64>,
}

impl SelectedPaths {
    /// The rays of the selected paths, as the path tables count them.
    pub fn rays(&self) -> u64 {
        self.parts
            .values()
            .map(|p| {
                p.selected
                    .iter()
                    .zip(&p.rays)
                    .filter(|(s, _)| **s)
                    .map(|(_, n)| n)
                    .sum::<u64>()
            })
            .sum()
    }

    /// How many paths are selected.
    pub fn paths(&self) -> u64 {
        self.parts
            .values()
            .map(|p| p.selected.iter().filter(|s| **s).count() as u64)
            .sum()
    }

    /// Whether the path with this key is selected.
    pub fn contains(&self, key: u64) -> bool {
        self.parts
            .get(&(key >> 24))
            .and_then(|p| p.selected.get((key & 0xFF_FFFF) as usize))
            .copied()
            .unwrap_or(false)
    }
}

/// The most ray-id ranges the `segments` scan of an indexed walk names in its pruning
/// predicate; with more it reads every row group (still the same rays: rows of indexed rays
/// are ignored).
const PRUNE_RANGES: usize = 256;

/// `plan` (a Parquet scan) skipping the row groups whose `ray_id` range misses `ranges`,
/// by the footer statistics. The scan is left whole where it cannot be pruned.
fn pruned_to(
    plan: Arc<dyn ExecutionPlan>,
    ranges: &[(u64, u64)],
    state: &dyn Session,
) -> DfResult<Arc<dyn ExecutionPlan>> {
    use datafusion::datasource::source::DataSourceExec;
    use datafusion::prelude::{col, lit};
    if ranges.is_empty() || ranges.len() > PRUNE_RANGES {
        return Ok(plan);
    }
    let Some(exec) = plan.downcast_ref::<DataSourceExec>() else {
        return Ok(plan);
    };
    let predicate = ranges
        .iter()
        .map(|&(a, b)| col("ray_id").gt_eq(lit(a)).and(col("ray_id").lt_eq(lit(b))))
        .reduce(Expr::or)
        .unwrap_or(lit(true));
    let df_schema = DFSchema::try_from(plan.schema().as_ref().clone())?;
    let physical = state.create_physical_expr(predicate, &df_schema)?;
    let pushed = exec
        .data_source()
        .try_pushdown_filters(vec![physical], state.config_options())?;
    Ok(match pushed.updated_node {
        Some(source) => Arc::new(exec.clone().with_data_source(source)),
        None => plan,
    })
}

/// The ids in both range lists (inclusive, ascending, not touching).
fn intersect(a: &[(u64, u64)], b: &[(u64, u64)]) -> Vec<(u64, u64)> {
    let mut out = Vec::new();
    let (mut i, mut j) = (0, 0);
    while i < a.len() && j < b.len() {
        let (lo, hi) = (a[i].0.max(b[j].0), a[i].1.min(b[j].1));
        if lo <= hi {
            out.push((lo, hi));
        }
        if a[i].1 < b[j].1 {
            i += 1;
        } else {
            j += 1;
        }
    }
    out
}

/// The columns a scan of `provider` reads for `key`, `extra` and `exprs`, and `exprs` made
/// physical over them, without scanning (which, for a listing table, lists its files and
/// reads their footers).
fn projection_for(
    state: &dyn Session,
    provider: &Arc<dyn TableProvider>,
    key: &str,
    extra: &[&str],
    exprs: &[Expr],
) -> DfResult<(Vec<usize>, Tests)> {
    let schema = provider.schema();
    let mut projection = vec![schema.index_of(key)?];
    let names = extra
        .iter()
        .map(|n| n.to_string())
        .chain(exprs.iter().flat_map(|e| {
            e.column_refs()
                .into_iter()
                .map(|c| c.name.clone())
                .collect::<Vec<_>>()
        }));
    for name in names {
        let i = schema.index_of(&name)?;
        if !projection.contains(&i) {
            projection.push(i);
        }
    }
    let df_schema = DFSchema::try_from(schema.project(&projection)?)?;
    let physical = exprs
        .iter()
        .map(|e| state.create_physical_expr(e.clone(), &df_schema))
        .collect::<DfResult<Vec<_>>>()?;
    Ok((projection, physical))
}

/// Scan `provider` with `key` first, then `extra`, then the columns `exprs` read; the exprs
/// as physical expressions over the scan's schema.
async fn scan_for(
    state: &dyn Session,
    provider: &Arc<dyn TableProvider>,
    key: &str,
    extra: &[&str],
    exprs: &[Expr],
) -> DfResult<(Arc<dyn ExecutionPlan>, Tests)> {
    let (projection, physical) = projection_for(state, provider, key, extra, exprs)?;
    let plan = provider.scan(state, Some(&projection), &[], None).await?;
    Ok((plan, physical))
}

/// [`scan_for`] with `partitions` partitions instead of the session's, where given.
async fn scan_partitioned(
    state: &dyn Session,
    partitions: Option<usize>,
    provider: &Arc<dyn TableProvider>,
    key: &str,
    extra: &[&str],
    exprs: &[Expr],
) -> DfResult<(Arc<dyn ExecutionPlan>, Tests)> {
    let session = state.as_any().downcast_ref::<SessionState>();
    match (partitions, session) {
        (Some(n), Some(s)) if n != s.config().target_partitions() => {
            let config = s.config().clone().with_target_partitions(n);
            let wider = SessionStateBuilder::new_from_existing(s.clone())
                .with_config(config)
                .build();
            scan_for(&wider, provider, key, extra, exprs).await
        }
        _ => scan_for(state, provider, key, extra, exprs).await,
    }
}

#[async_trait]
impl TableProvider for PerRaySelection {
    fn schema(&self) -> SchemaRef {
        Arc::clone(&self.schema)
    }

    fn table_type(&self) -> TableType {
        TableType::Temporary
    }

    async fn scan(
        &self,
        state: &dyn Session,
        _projection: Option<&[usize]>,
        _filters: &[Expr],
        _limit: Option<usize>,
    ) -> DfResult<Arc<dyn ExecutionPlan>> {
        let mut children = Vec::new();
        let mut summary = Vec::new();
        let index = self.index();
        if !self.layout.driven && !self.layout.on_paths {
            let extra: &[&str] = if index.is_some() { &["path"] } else { &[] };
            let (rays, tests) = scan_for(
                state,
                &self.tables.rays,
                "ray_id",
                extra,
                &self.layout.summary,
            )
            .await?;
            children.push(self.restricted(rays, None, state)?);
            summary = tests;
        }
        let mut inputs = Vec::new();
        for ((table, rows), automata) in self.layout.counted.iter().zip(&self.layout.automata) {
            let provider = match table {
                Input::Hits => &self.tables.hits,
                _ => &self.tables.segments,
            };
            // Rows are read for the rays the index leaves undecided only: a map the index
            // covers whole is not scanned (not even planned: a plan of a listing table has
            // read every file's footer, a request each on a store).
            let undecided = match (table, index) {
                (Input::Segments, Some(cover)) => !cover.unindexed.is_empty(),
                _ => true,
            };
            let (plan, tests) = if undecided {
                let (plan, tests) = scan_for(state, provider, "ray_id", &[], rows).await?;
                (Some(plan), tests)
            } else {
                (
                    None,
                    projection_for(state, provider, "ray_id", &[], rows)?.1,
                )
            };
            let (paths, child) = match (table, index) {
                (Input::Segments, Some(cover)) => {
                    let (paths, path_tests) = scan_partitioned(
                        state,
                        self.tables.paths_partitions,
                        &self.tables.paths,
                        "path",
                        &[],
                        rows,
                    )
                    .await?;
                    let side = PathSide {
                        plan: paths,
                        tests: path_tests,
                        automata: automata.clone(),
                        tree: self.layout.on_paths.then(|| {
                            Arc::new((self.layout.tree.clone(), self.layout.slots.clone()))
                        }),
                        hits: None,
                        values: Arc::new(tokio::sync::OnceCell::new()),
                    };
                    let child = plan
                        .map(|plan| self.restricted(plan, Some(&cover.unindexed), state))
                        .transpose()?;
                    (Some(side), child)
                }
                _ => (
                    None,
                    plan.map(|p| self.restricted(p, None, state)).transpose()?,
                ),
            };
            let child = child.map(|c| {
                children.push(c);
                children.len() - 1
            });
            inputs.push(CountedInput {
                child,
                tests,
                paths,
                automata: automata.clone(),
            });
        }
        let parts = match index {
            Some(c) if self.layout.on_paths => c
                .parts
                .iter()
                .filter(|p| {
                    let span = p.ray_span();
                    self.within.as_ref().is_none_or(|w| {
                        span.is_some_and(|(a, b)| w.iter().any(|&(x, y)| x <= b && a <= y))
                    })
                })
                .cloned()
                .collect(),
            _ => Vec::new(),
        };
        Ok(Arc::new(PerRayExec::new(
            children,
            summary,
            inputs,
            parts,
            self.layout.clone(),
            self.text.clone(),
        )?))
    }
}

/// One counted input of the evaluator.
#[derive(Debug, Clone)]
struct CountedInput {
    /// Which child scans the input's rows; `None` where no row is read because the path
    /// index decides every ray.
    child: Option<usize>,
    /// The row tests, over the child's schema.
    tests: Vec<Arc<dyn PhysicalExpr>>,
    /// For `segments` on an indexed map: the same tests on the path tables.
    paths: Option<PathSide>,
    automata: Vec<AutomatonRun>,
}

/// The path tables' side of an indexed `segments` input. Not a child of the plan: the
/// tables are small (at most one path per 256 rays of a part), so they are read whole,
/// once per query, by the first partition that needs them.
#[derive(Debug, Clone)]
struct PathSide {
    plan: Arc<dyn ExecutionPlan>,
    tests: Vec<Arc<dyn PhysicalExpr>>,
    automata: Vec<AutomatonRun>,
    /// The whole tree and its slots, where the layout is decided on the paths.
    tree: Option<Arc<(Tree, Vec<Slot>)>>,
    /// What each path's rays registered, for [`Slot::PathHits`].
    hits: Option<Arc<PathHits>>,
    values: Arc<tokio::sync::OnceCell<Arc<PathValues>>>,
}

/// Per path key: for each detector its rays registered on, how many of them did and the
/// fewest and most times one did (from the path flux tables).
type PathHits = HashMap<u64, Vec<(u16, u64, u32, u32)>>;

/// The value of a detector leaf (`count` hits on `detector`) for every ray of a path of
/// `rays` rays, where the path's hit counts settle it: each ray has 0 hits (if fewer than
/// all registered) or between the fewest and the most. `None` where they do not.
fn path_hits_value(
    hits: Option<&PathHits>,
    key: u64,
    rays: u64,
    detector: u16,
    count: Count,
) -> Option<bool> {
    let row = hits?
        .get(&key)
        .and_then(|v| v.iter().find(|h| h.0 == detector));
    let Some(&(_, hit_rays, fewest, most)) = row else {
        return Some(count.holds(0));
    };
    // Counts are an interval: true on both ends is true between.
    let some_without = hit_rays < rays;
    let zero = count.holds(0);
    let inside = count.holds(u64::from(fewest)) && count.holds(u64::from(most));
    let outside = u64::from(most) < u64::from(count.min) || count.max.is_some_and(|m| fewest > m);
    if inside && (!some_without || zero) {
        Some(true)
    } else if outside && (!some_without || !zero) {
        Some(false)
    } else {
        None
    }
}

/// A tree's value on one path where every leaf's is known (`leaf(slot)`), in Kleene's
/// logic: `None` where an unknown leaf decides it.
fn eval_path_known(tree: &Tree, leaf: &impl Fn(usize) -> Option<bool>) -> Option<bool> {
    match tree {
        Tree::Const(b) => Some(*b),
        Tree::Leaf(i) => leaf(*i),
        Tree::Not(a) => eval_path_known(a, leaf).map(|v| !v),
        Tree::And(args) | Tree::Or(args) => {
            // One argument of this value decides; else unknown if one is unknown.
            let decides = matches!(tree, Tree::Or(_));
            let mut out = Some(!decides);
            for a in args {
                match eval_path_known(a, leaf) {
                    Some(v) if v == decides => return Some(decides),
                    None => out = None,
                    Some(_) => {}
                }
            }
            out
        }
    }
}

/// Each unique path's count per row test, by part.
#[derive(Debug, Default)]
struct PathValues {
    /// By part key (`run << 24 | part`).
    parts: HashMap<u64, PartValues>,
    tests: usize,
    automata: usize,
    paths: usize,
}

#[derive(Debug, Default)]
struct PartValues {
    /// `counts[local * tests + t]`.
    counts: Vec<u32>,
    /// `states[local * automata + k]`: automaton `k` after the path's last step.
    states: Vec<u64>,
    /// Whether the table has path `local`.
    present: Vec<bool>,
    /// Whether the tree selects path `local` (layouts decided on the paths): 1 yes, 0 no,
    /// 2 no such path, 3 not settled by the path (a detector leaf whose hits differ between
    /// the path's rays).
    selected: Vec<u8>,
    /// The table's ray count of path `local`, where the scan read `rays`.
    rays: Vec<u64>,
}

impl PathSide {
    async fn values(&self, context: &Arc<TaskContext>) -> DfResult<Arc<PathValues>> {
        let values = self
            .values
            .get_or_try_init(|| async {
                let batches =
                    datafusion::physical_plan::collect(Arc::clone(&self.plan), Arc::clone(context))
                        .await?;
                let tests = self.tests.len();
                let automata = self.automata.len();
                let mut out = PathValues {
                    tests,
                    automata,
                    ..PathValues::default()
                };
                for b in &batches {
                    let keys = b.column(0).as_primitive::<UInt64Type>().values();
                    let rays = b
                        .schema()
                        .index_of("rays")
                        .ok()
                        .map(|i| b.column(i).as_primitive::<UInt64Type>().clone());
                    let masks = self
                        .tests
                        .iter()
                        .map(|t| as_mask(t.evaluate(b)?.into_array(b.num_rows())?))
                        .collect::<DfResult<Vec<_>>>()?;
                    // Per automaton, the positions each row matches (from the set bits of its
                    // atoms' masks); per test, the mask as plain bools.
                    let matched: Vec<Vec<u64>> = self
                        .automata
                        .iter()
                        .map(|a| a.matched(&masks, b.num_rows()))
                        .collect();
                    let bools: Vec<Vec<bool>> =
                        masks.iter().map(|m| m.values().iter().collect()).collect();
                    let mut current: Option<(u64, &mut PartValues)> = None;
                    for (r, &key) in keys.iter().enumerate() {
                        let part = key >> 24;
                        let local = (key & 0xFF_FFFF) as usize;
                        let values = match current.take() {
                            Some((p, v)) if p == part => v,
                            _ => out.parts.entry(part).or_default(),
                        };
                        if values.present.len() <= local {
                            values.present.resize(local + 1, false);
                            values.counts.resize((local + 1) * tests, 0);
                            values.states.resize((local + 1) * automata, 0);
                        }
                        if let Some(counts) = &rays {
                            if values.rays.len() <= local {
                                values.rays.resize(local + 1, 0);
                            }
                            values.rays[local] = counts.value(r);
                        }
                        if !values.present[local] {
                            values.present[local] = true;
                            for (k, a) in self.automata.iter().enumerate() {
                                values.states[local * automata + k] = a.automaton.start();
                            }
                        }
                        for (t, m) in bools.iter().enumerate() {
                            values.counts[local * tests + t] += u32::from(m[r]);
                        }
                        // A path's rows come in step order (the table is sorted by path, seg).
                        for (k, a) in self.automata.iter().enumerate() {
                            let s = &mut values.states[local * automata + k];
                            *s = a.automaton.step(*s, matched[k][r]);
                        }
                        current = Some((part, values));
                    }
                }
                if let Some(t) = &self.tree {
                    let (tree, slots) = t.as_ref();
                    let hits = self.hits.as_deref();
                    for (&part, pv) in out.parts.iter_mut() {
                        pv.selected = (0..pv.present.len())
                            .map(|local| {
                                if !pv.present[local] {
                                    return 2;
                                }
                                let key = part << 24 | local as u64;
                                let rays = pv.rays.get(local).copied().unwrap_or(0);
                                let value = eval_path_known(tree, &|i| match &slots[i] {
                                    Slot::Counted { row, count, .. } => {
                                        Some(count.holds(u64::from(pv.counts[local * tests + row])))
                                    }
                                    Slot::Automaton { k, .. } => Some(
                                        self.automata[*k]
                                            .automaton
                                            .accepts(pv.states[local * automata + k]),
                                    ),
                                    Slot::Summary(_) => Some(false),
                                    Slot::PathHits { detector, count } => {
                                        path_hits_value(hits, key, rays, *detector, *count)
                                    }
                                });
                                value.map_or(3, u8::from)
                            })
                            .collect();
                    }
                }
                out.paths = out
                    .parts
                    .values()
                    .map(|p| p.present.iter().filter(|x| **x).count())
                    .sum();
                Ok::<_, DataFusionError>(Arc::new(out))
            })
            .await?;
        Ok(Arc::clone(values))
    }
}

/// Replace the counts of the rays that have a path key with their path's counts. `rows_read`:
/// the input's rows were read for the rays without one (their chunk was scanned).
fn apply_paths(
    counts: &mut [Vec<u32>],
    states: &mut [Vec<u64>],
    ids: &[u64],
    keys: &arrow_array::UInt64Array,
    values: &PathValues,
    rows_read: bool,
) -> DfResult<()> {
    let n = values.tests;
    let mut cached: Option<(u64, Option<&PartValues>)> = None;
    for (i, &id) in ids.iter().enumerate() {
        let part_values = if keys.is_valid(i) {
            let part = keys.value(i) >> 24;
            match cached {
                Some((p, v)) if p == part => v,
                _ => {
                    let v = values.parts.get(&part);
                    cached = Some((part, v));
                    v
                }
            }
        } else {
            None
        };
        let Some(pv) = part_values else {
            if rows_read {
                continue;
            }
            return internal_err!(
                "per-ray evaluator: ray {id} has no path in the path tables and its segments were not read"
            );
        };
        let local = (keys.value(i) & 0xFF_FFFF) as usize;
        if !pv.present.get(local).copied().unwrap_or(false) {
            return Err(DataFusionError::Execution(format!(
                "ray {id}: its path key {} is not in its part's path table (damaged map? `raymap verify` checks it)",
                keys.value(i)
            )));
        }
        for (t, c) in counts.iter_mut().enumerate().take(n) {
            c[i] = pv.counts[local * n + t];
        }
        let na = values.automata;
        for (k, s) in states.iter_mut().enumerate().take(na) {
            s[i] = pv.states[local * na + k];
        }
    }
    Ok(())
}

/// The rays of a part that the tree selects, by their paths' values (a tree decided on the
/// paths; every ray has a key).
fn select_part(part: &raymap_format::Part, values: &PathValues) -> DfResult<Option<Selected>> {
    let keys = part
        .path_keys()
        .map_err(|e| DataFusionError::External(Box::new(e)))?;
    let n = keys.keys.len();
    let mut words = vec![0u64; n.div_ceil(64)];
    let mut cached: Option<(u64, &[u8])> = None;
    for (i, &key) in keys.keys.iter().enumerate() {
        let part = key >> 24;
        let table = match cached {
            Some((p, t)) if p == part => t,
            _ => {
                let t = values
                    .parts
                    .get(&part)
                    .filter(|_| key != raymap_format::reader::NO_KEY)
                    .map_or(&[][..], |v| &v.selected[..]);
                cached = Some((part, t));
                t
            }
        };
        match table.get((key & 0xFF_FFFF) as usize) {
            Some(&v) if v <= 1 => words[i >> 6] |= u64::from(v) << (i & 63),
            _ => {
                return Err(DataFusionError::Execution(format!(
                    "ray {}: no path for its key in the path tables (damaged map? `raymap verify` checks it)",
                    keys.id(i)
                )));
            }
        }
    }
    let bits = arrow_buffer::Buffer::from_vec(words);
    let mask = BooleanArray::new(BooleanBuffer::new(bits, 0, n), None);
    if mask.true_count() == 0 {
        return Ok(None);
    }
    Ok(Some(match keys.ids {
        None => Selected::Mask {
            first: keys.first,
            mask,
        },
        Some(ids) => {
            let ids: ArrayRef = Arc::new(arrow_array::UInt64Array::from(ids));
            Selected::Ids(filter(&ids, &mask)?)
        }
    }))
}

/// A tree decided on the paths: every part's keys read on blocking tasks, `threads` at a
/// time, their selections taken in part order.
fn on_paths_source(
    parts: &[raymap_format::Part],
    side: &PathSide,
    context: &Arc<TaskContext>,
    threads: usize,
) -> Source {
    let permits = Arc::new(tokio::sync::Semaphore::new(threads.max(1)));
    let mut receivers = Vec::with_capacity(parts.len());
    let mut tasks = Vec::with_capacity(parts.len());
    for part in parts {
        let (tx, rx) = tokio::sync::mpsc::channel(1);
        let (part, side, context, permits) = (
            part.clone(),
            side.clone(),
            Arc::clone(context),
            Arc::clone(&permits),
        );
        tasks.push(SpawnedTask::spawn(async move {
            let result = async {
                let values = side.values(&context).await?;
                let _permit = permits
                    .acquire_owned()
                    .await
                    .map_err(|e| DataFusionError::External(Box::new(e)))?;
                SpawnedTask::spawn_blocking(move || select_part(&part, &values))
                    .join()
                    .await
                    .map_err(|e| DataFusionError::External(Box::new(e)))?
            }
            .await;
            if let Some(r) = result.transpose() {
                let _ = tx.send(r).await;
            }
        }));
        receivers.push(rx);
    }
    Source::Tasks {
        receivers,
        current: 0,
        _tasks: tasks,
    }
}

/// The evaluator operator. Child 0 is `rays` (unless the layout is `driven` by its one
/// counted input); the counted inputs' scans follow, where they read rows.
#[derive(Debug)]
pub struct PerRayExec {
    children: Vec<Arc<dyn ExecutionPlan>>,
    summary: Vec<Arc<dyn PhysicalExpr>>,
    inputs: Vec<CountedInput>,
    /// The map's parts, for a tree decided on the paths (which has no child).
    parts: Vec<raymap_format::Part>,
    layout: Layout,
    text: String,
    properties: Arc<PlanProperties>,
}

impl PerRayExec {
    fn new(
        children: Vec<Arc<dyn ExecutionPlan>>,
        summary: Vec<Arc<dyn PhysicalExpr>>,
        inputs: Vec<CountedInput>,
        parts: Vec<raymap_format::Part>,
        layout: Layout,
        text: String,
    ) -> DfResult<PerRayExec> {
        let schema = selection_schema();
        let mut eq = EquivalenceProperties::new(Arc::clone(&schema));
        eq.add_ordering([PhysicalSortExpr::new_default(Arc::new(
            datafusion::physical_expr::expressions::Column::new("ray_id", 0),
        ))]);
        // One output partition: the input partitions run in parallel inside (see `execute`).
        let properties = PlanProperties::new(
            eq,
            Partitioning::UnknownPartitioning(1),
            EmissionType::Incremental,
            Boundedness::Bounded,
        );
        Ok(PerRayExec {
            children,
            summary,
            inputs,
            parts,
            layout,
            text,
            properties: Arc::new(properties),
        })
    }

    fn ray_id_of(child: &Arc<dyn ExecutionPlan>) -> DfResult<Arc<dyn PhysicalExpr>> {
        datafusion::physical_expr::expressions::col("ray_id", child.schema().as_ref())
    }
}

impl DisplayAs for PerRayExec {
    fn fmt_as(&self, _t: DisplayFormatType, f: &mut fmt::Formatter) -> fmt::Result {
        let list = |e: &[Arc<dyn PhysicalExpr>]| {
            e.iter()
                .map(|x| x.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        };
        write!(f, "PerRayExec: summary=[{}]", list(&self.summary))?;
        if self.layout.driven {
            write!(f, ", driven by counted 1 (rays not read)")?;
        }
        for (i, input) in self.inputs.iter().enumerate() {
            write!(f, ", counted {}=[{}]", i + 1, list(&input.tests))?;
            if input.paths.is_some() {
                let rows = match input.child {
                    Some(_) => "segments read for the rays without a path key",
                    None => "segments not read",
                };
                write!(f, " decided per path by the path index ({rows})")?;
                if self.layout.on_paths {
                    write!(f, ", the whole tree once per path (rays.path read)")?;
                }
            }
        }
        write!(f, ", tree={}", self.text)
    }
}

impl ExecutionPlan for PerRayExec {
    fn name(&self) -> &str {
        "PerRayExec"
    }

    fn properties(&self) -> &Arc<PlanProperties> {
        &self.properties
    }

    fn children(&self) -> Vec<&Arc<dyn ExecutionPlan>> {
        self.children.iter().collect()
    }

    fn required_input_distribution(&self) -> Vec<Distribution> {
        // The same ray on the same partition in every input, as a merge join needs.
        self.children
            .iter()
            .map(|c| match Self::ray_id_of(c) {
                Ok(e) => Distribution::KeyPartitioned(vec![e]),
                Err(_) => Distribution::UnspecifiedDistribution,
            })
            .collect()
    }

    fn required_input_ordering(&self) -> Vec<Option<OrderingRequirements>> {
        self.children
            .iter()
            .map(|c| {
                let e = Self::ray_id_of(c).ok()?;
                let ordering = LexOrdering::new([PhysicalSortExpr::new_default(e)])?;
                Some(OrderingRequirements::new(ordering.into()))
            })
            .collect()
    }

    fn maintains_input_order(&self) -> Vec<bool> {
        vec![true; self.children.len()]
    }

    fn benefits_from_input_partitioning(&self) -> Vec<bool> {
        vec![false; self.children.len()]
    }

    fn apply_expressions(
        &self,
        f: &mut dyn FnMut(&Arc<dyn PhysicalExpr>) -> DfResult<TreeNodeRecursion>,
    ) -> DfResult<TreeNodeRecursion> {
        let paths = self
            .inputs
            .iter()
            .filter_map(|i| i.paths.as_ref())
            .flat_map(|p| p.tests.iter());
        let rows = self.inputs.iter().flat_map(|i| i.tests.iter());
        for e in self.summary.iter().chain(rows).chain(paths) {
            if f(e)? == TreeNodeRecursion::Stop {
                return Ok(TreeNodeRecursion::Stop);
            }
        }
        Ok(TreeNodeRecursion::Continue)
    }

    fn with_new_children(
        self: Arc<Self>,
        children: Vec<Arc<dyn ExecutionPlan>>,
    ) -> DfResult<Arc<dyn ExecutionPlan>> {
        if children.len() != self.children.len() {
            return internal_err!("PerRayExec: wrong number of children");
        }
        Ok(Arc::new(PerRayExec::new(
            children,
            self.summary.clone(),
            self.inputs.clone(),
            self.parts.clone(),
            self.layout.clone(),
            self.text.clone(),
        )?))
    }

    fn execute(
        &self,
        partition: usize,
        context: Arc<TaskContext>,
    ) -> DfResult<SendableRecordBatchStream> {
        if partition != 0 {
            return internal_err!("PerRayExec has one output partition, not {partition}");
        }
        if self.layout.on_paths {
            let Some(side) = self.inputs.first().and_then(|i| i.paths.as_ref()) else {
                return internal_err!("per-ray evaluator: a tree on the paths without them");
            };
            let threads = context.session_config().target_partitions();
            let out = Output {
                source: on_paths_source(&self.parts, side, &context, threads),
                target: 1,
                schema: selection_schema(),
            };
            let stream = futures::stream::unfold(out, |mut out| async move {
                out.next_batch().await.transpose().map(|b| (b, out))
            });
            return Ok(Box::pin(RecordBatchStreamAdapter::new(
                selection_schema(),
                stream,
            )));
        }
        let inputs = self.children[0].output_partitioning().partition_count();
        let source = if inputs == 1 {
            Source::Walk(Box::new(self.walk(0, &context)?))
        } else {
            // Every input partition on its own task; their selections in partition order
            // (which is ray-id order). A merge that pulled on demand (as
            // SortPreservingMergeExec does) would let a later partition wait until every
            // earlier one had finished: range partitions never interleave. So later
            // partitions run ahead, and what they hold is small: a selection is sent as one
            // bit per ray of its `rays` batch (about 6 MB for all of 50 M rays).
            let mut receivers = Vec::with_capacity(inputs);
            let mut tasks = Vec::with_capacity(inputs);
            for p in 0..inputs {
                let mut walk = self.walk(p, &context)?;
                let (tx, rx) = tokio::sync::mpsc::channel(RUN_AHEAD);
                tasks.push(SpawnedTask::spawn(async move {
                    loop {
                        let next = walk.next_selected().await.transpose();
                        let end = !matches!(next, Some(Ok(_)));
                        if let Some(b) = next
                            && tx.send(b).await.is_err()
                        {
                            break;
                        }
                        if end {
                            break;
                        }
                    }
                }));
                receivers.push(rx);
            }
            Source::Tasks {
                receivers,
                current: 0,
                _tasks: tasks,
            }
        };
        let out = Output {
            source,
            target: 1,
            schema: selection_schema(),
        };
        let stream = futures::stream::unfold(out, |mut out| async move {
            out.next_batch().await.transpose().map(|b| (b, out))
        });
        Ok(Box::pin(RecordBatchStreamAdapter::new(
            selection_schema(),
            stream,
        )))
    }
}

/// Selections a partition may hold before the output takes them: at most this many `rays`
/// batches (of 8,192 rays on maps from the tracer: 1 KB each as a mask).
const RUN_AHEAD: usize = 1 << 14;

/// The selected rays of one `rays` batch.
enum Selected {
    /// `mask[i]`: ray `first + i` is selected (the batch's ids had no gap).
    Mask { first: u64, mask: BooleanArray },
    /// The selected ids.
    Ids(ArrayRef),
}

impl Selected {
    fn len(&self) -> usize {
        match self {
            Selected::Mask { mask, .. } => mask.true_count(),
            Selected::Ids(ids) => ids.len(),
        }
    }

    fn ids(&self) -> ArrayRef {
        match self {
            Selected::Mask { first, mask } => Arc::new(
                mask.values()
                    .set_indices()
                    .map(|i| first + i as u64)
                    .collect::<arrow_array::UInt64Array>(),
            ),
            Selected::Ids(ids) => Arc::clone(ids),
        }
    }
}

/// Where the output's selections come from.
enum Source {
    /// The one input partition, walked on the output's task.
    Walk(Box<Walk>),
    /// Each input partition's task, taken in partition order.
    Tasks {
        receivers: Vec<tokio::sync::mpsc::Receiver<DfResult<Selected>>>,
        current: usize,
        /// Held so that dropping the output (at a limit, or on an error) stops the tasks.
        _tasks: Vec<SpawnedTask<()>>,
    },
}

impl Source {
    async fn next(&mut self) -> DfResult<Option<Selected>> {
        match self {
            Source::Walk(walk) => walk.next_selected().await,
            Source::Tasks {
                receivers, current, ..
            } => {
                while *current < receivers.len() {
                    if let Some(s) = receivers[*current].recv().await {
                        return s.map(Some);
                    }
                    *current += 1;
                }
                Ok(None)
            }
        }
    }
}

/// The output: selections as batches of ids.
struct Output {
    source: Source,
    /// Ids wanted in the next batch.
    target: usize,
    schema: SchemaRef,
}

impl Output {
    /// The next batch of selected ids; `None` at the end. Batches grow from the first ids
    /// found (so `--limit` answers early) to [`BATCH_ROWS`] ids.
    async fn next_batch(&mut self) -> DfResult<Option<RecordBatch>> {
        let mut parts: Vec<ArrayRef> = Vec::new();
        let mut rows = 0;
        while rows < self.target {
            let Some(s) = self.source.next().await? else {
                break;
            };
            rows += s.len();
            parts.push(s.ids());
        }
        self.target = (self.target * 4).min(BATCH_ROWS);
        if parts.is_empty() {
            return Ok(None);
        }
        let refs: Vec<&dyn Array> = parts.iter().map(|a| a.as_ref()).collect();
        let ids = datafusion::arrow::compute::concat(&refs)?;
        Ok(Some(RecordBatch::try_new(
            Arc::clone(&self.schema),
            vec![ids],
        )?))
    }
}

use crate::tables::BATCH_ROWS;

impl PerRayExec {
    /// The state of input partition `partition`, streams opened.
    fn walk(&self, partition: usize, context: &Arc<TaskContext>) -> DfResult<Walk> {
        let rays = if self.layout.driven {
            None
        } else {
            Some(self.children[0].execute(partition, Arc::clone(context))?)
        };
        let path_column = match &rays {
            Some(r) if self.inputs.iter().any(|i| i.paths.is_some()) => {
                Some(r.schema().index_of("path")?)
            }
            _ => None,
        };
        let counted = self
            .inputs
            .iter()
            .map(|input| {
                let stream = input
                    .child
                    .map(|c| self.children[c].execute(partition, Arc::clone(context)))
                    .transpose()?;
                Ok(Counted {
                    rows_read: stream.is_some(),
                    stream,
                    tests: input.tests.clone(),
                    paths: input.paths.clone(),
                    automata: input.automata.clone(),
                    states: Vec::new(),
                    pending: None,
                    counts: Vec::new(),
                })
            })
            .collect::<DfResult<Vec<_>>>()?;
        Ok(Walk {
            context: Arc::clone(context),
            path_column,
            rays,
            summary: self.summary.clone(),
            counted,
            layout: self.layout.clone(),
            done: false,
            carry: None,
        })
    }
}

/// One counted input of a running partition.
struct Counted {
    stream: Option<SendableRecordBatchStream>,
    /// Whether the input has a scan (an indexed `segments` input without one reads no row).
    rows_read: bool,
    tests: Vec<Arc<dyn PhysicalExpr>>,
    paths: Option<PathSide>,
    automata: Vec<AutomatonRun>,
    /// `states[k][ray]`: automaton `k` after the ray's rows so far.
    states: Vec<Vec<u64>>,
    /// The rest of a batch whose rows belong to later rays.
    pending: Option<RecordBatch>,
    /// `counts[test][ray]` for the current rays batch.
    counts: Vec<Vec<u32>>,
}

impl Counted {
    async fn next_input(&mut self) -> DfResult<Option<RecordBatch>> {
        if let Some(b) = self.pending.take() {
            return Ok(Some(b));
        }
        let Some(stream) = self.stream.as_mut() else {
            return Ok(None);
        };
        match stream.next().await {
            Some(b) => Ok(Some(b?)),
            None => {
                self.stream = None;
                Ok(None)
            }
        }
    }

    /// Count the rows of the rays `ids` (ascending, a whole batch of `rays`).
    async fn count(&mut self, ids: &[u64]) -> DfResult<()> {
        self.counts.clear();
        self.counts.resize(self.tests.len(), vec![0; ids.len()]);
        self.states = self
            .automata
            .iter()
            .map(|a| vec![a.automaton.start(); ids.len()])
            .collect();
        let (Some(&first), Some(&last)) = (ids.first(), ids.last()) else {
            return Ok(());
        };
        let mut pos: Vec<u32> = Vec::new();
        while let Some(batch) = self.next_input().await? {
            let rows = batch
                .column(0)
                .as_primitive::<UInt64Type>()
                .values()
                .clone();
            if rows.is_empty() {
                continue;
            }
            if rows[0] < first {
                return out_of_step(rows[0]);
            }
            let split = rows.partition_point(|&id| id <= last);
            let (mine, rest) = if split < batch.num_rows() {
                (
                    batch.slice(0, split),
                    Some(batch.slice(split, batch.num_rows() - split)),
                )
            } else {
                (batch, None)
            };
            if mine.num_rows() > 0 {
                let rows = &rows[..split];
                let mut matched = Vec::with_capacity(self.tests.len());
                for t in &self.tests {
                    let m = as_mask(t.evaluate(&mine)?.into_array(mine.num_rows())?)?;
                    matched.push(m);
                }
                if !self.automata.is_empty() || matched.iter().any(|m| m.true_count() > 0) {
                    // Ids without gaps (the usual case): a row's ray is at `id - first`, and
                    // every row lies in [first, last] (checked above); otherwise merge.
                    let contiguous = last - first == ids.len() as u64 - 1;
                    if !contiguous {
                        ray_positions(rows, ids, &mut pos)?;
                    }
                    let at = |r: usize| {
                        if contiguous {
                            (rows[r] - first) as usize
                        } else {
                            pos[r] as usize
                        }
                    };
                    for (m, counts) in matched.iter().zip(&mut self.counts) {
                        for r in m.values().set_indices() {
                            counts[at(r)] += 1;
                        }
                    }
                    // Every row, in order (a ray's rows are sorted by `seg`).
                    for (a, states) in self.automata.iter().zip(&mut self.states) {
                        let positions = a.matched(&matched, rows.len());
                        for (r, &p) in positions.iter().enumerate() {
                            let s = &mut states[at(r)];
                            *s = a.automaton.step(*s, p);
                        }
                    }
                }
            }
            if let Some(rest) = rest {
                self.pending = Some(rest);
                break;
            }
        }
        Ok(())
    }
}

fn out_of_step<T>(id: u64) -> DfResult<T> {
    internal_err!(
        "per-ray evaluator: a row of ray {id} has no ray in `rays` on this partition (inputs out of step)"
    )
}

/// `pos[r]`: the index in `ids` of row `r`'s ray. Both ascending; every row's ray is in `ids`.
fn ray_positions(rows: &[u64], ids: &[u64], pos: &mut Vec<u32>) -> DfResult<()> {
    pos.clear();
    pos.reserve(rows.len());
    let mut k = 0usize;
    for &id in rows {
        while k < ids.len() && ids[k] < id {
            k += 1;
        }
        if k == ids.len() || ids[k] != id {
            return out_of_step(id);
        }
        pos.push(k as u32);
    }
    Ok(())
}

/// A boolean result as a mask without nulls (null counts as false, as in a SQL filter).
fn as_mask(a: ArrayRef) -> DfResult<BooleanArray> {
    let b = a
        .as_boolean_opt()
        .ok_or_else(|| DataFusionError::Internal("a leaf test is not boolean".into()))?;
    Ok(if b.null_count() > 0 {
        prep_null_mask_filter(b)
    } else {
        b.clone()
    })
}

/// One running partition.
struct Walk {
    context: Arc<TaskContext>,
    /// The `path` column of the `rays` batches, where an input is decided by the index.
    path_column: Option<usize>,
    /// `None` when the layout is driven by its counted input.
    rays: Option<SendableRecordBatchStream>,
    summary: Vec<Arc<dyn PhysicalExpr>>,
    counted: Vec<Counted>,
    layout: Layout,
    done: bool,
    /// Driven walks: the last ray of the previous batch and its counts per test, which the
    /// next batch may continue.
    carry: Option<(u64, Vec<u32>)>,
}

impl Walk {
    /// The selection of the next `rays` batch that selects any ray; `None` at the end (and
    /// after an error).
    async fn next_selected(&mut self) -> DfResult<Option<Selected>> {
        if self.done {
            return Ok(None);
        }
        let next = if self.layout.driven {
            self.next_driven().await
        } else {
            self.next_inner().await
        };
        if !matches!(next, Ok(Some(_))) {
            self.done = true;
        }
        next
    }

    /// A driven walk: rays are the runs of equal `ray_id` in the counted input.
    async fn next_driven(&mut self) -> DfResult<Option<Selected>> {
        loop {
            let Some(batch) = self.counted[0].next_input().await? else {
                // The last ray.
                let Some((id, counts)) = self.carry.take() else {
                    return Ok(None);
                };
                self.counted[0].counts = counts.into_iter().map(|n| vec![n]).collect();
                let keep = as_mask(Arc::new(self.eval(&self.layout.tree, &[], 1)?))?;
                return Ok((keep.value(0))
                    .then(|| Selected::Ids(Arc::new(arrow_array::UInt64Array::from(vec![id])))));
            };
            if batch.num_rows() == 0 {
                continue;
            }
            let rows = batch
                .column(0)
                .as_primitive::<UInt64Type>()
                .values()
                .clone();
            let tests = &self.counted[0].tests;
            let masks = tests
                .iter()
                .map(|t| as_mask(t.evaluate(&batch)?.into_array(batch.num_rows())?))
                .collect::<DfResult<Vec<_>>>()?;
            // The tree is false for a ray without matching rows, so only rays with a matching
            // row are counted: runs of equal ids among the matching rows.
            let any = masks
                .iter()
                .map(|m| m.values().clone())
                .reduce(|a, b| &a | &b)
                .unwrap_or_else(|| BooleanBuffer::new_unset(batch.num_rows()));
            let mut run_ids: Vec<u64> = Vec::new();
            let mut counts: Vec<Vec<u32>> = vec![Vec::new(); tests.len()];
            for r in any.set_indices() {
                let id = rows[r];
                match run_ids.last() {
                    Some(&last) if last == id => {}
                    Some(&last) if last > id => return out_of_step(id),
                    _ => {
                        run_ids.push(id);
                        counts.iter_mut().for_each(|c| c.push(0));
                    }
                }
                for (m, c) in masks.iter().zip(&mut counts) {
                    if m.value(r)
                        && let Some(n) = c.last_mut()
                    {
                        *n += 1;
                    }
                }
            }
            if run_ids.is_empty() {
                continue;
            }
            // The carried ray either continues in this batch or was complete.
            let mut ids = Vec::with_capacity(run_ids.len());
            let mut done_counts: Vec<Vec<u32>> = vec![Vec::new(); tests.len()];
            if let Some((id, carried)) = self.carry.take() {
                if id == run_ids[0] {
                    for (c, n) in counts.iter_mut().zip(carried) {
                        c[0] += n;
                    }
                } else if id < run_ids[0] {
                    ids.push(id);
                    for (d, n) in done_counts.iter_mut().zip(carried) {
                        d.push(n);
                    }
                } else {
                    return out_of_step(run_ids[0]);
                }
            }
            let last = run_ids.len() - 1;
            self.carry = Some((run_ids[last], counts.iter().map(|c| c[last]).collect()));
            ids.extend_from_slice(&run_ids[..last]);
            for (d, c) in done_counts.iter_mut().zip(&counts) {
                d.extend_from_slice(&c[..last]);
            }
            if ids.is_empty() {
                continue;
            }
            let n = ids.len();
            self.counted[0].counts = done_counts;
            let keep = as_mask(Arc::new(self.eval(&self.layout.tree, &[], n)?))?;
            if keep.true_count() == 0 {
                continue;
            }
            let ids: ArrayRef = Arc::new(arrow_array::UInt64Array::from(ids));
            return Ok(Some(Selected::Ids(filter(&ids, &keep)?)));
        }
    }

    async fn next_inner(&mut self) -> DfResult<Option<Selected>> {
        loop {
            let Some(rays) = self.rays.as_mut() else {
                return Ok(None);
            };
            let Some(batch) = rays.next().await.transpose()? else {
                self.rays = None;
                // Rows left in a counted input have no ray.
                for c in &mut self.counted {
                    while let Some(b) = c.next_input().await? {
                        if b.num_rows() > 0 {
                            let id = b.column(0).as_primitive::<UInt64Type>().value(0);
                            return out_of_step(id);
                        }
                    }
                }
                return Ok(None);
            };
            if batch.num_rows() == 0 {
                continue;
            }
            let ids = batch.column(0).as_primitive::<UInt64Type>();
            for c in &mut self.counted {
                c.count(ids.values()).await?;
                if let (Some(side), Some(k)) = (&c.paths, self.path_column) {
                    let values = side.values(&self.context).await?;
                    let keys = batch.column(k).as_primitive::<UInt64Type>();
                    apply_paths(
                        &mut c.counts,
                        &mut c.states,
                        ids.values(),
                        keys,
                        &values,
                        c.rows_read,
                    )?;
                }
            }
            let summary = self
                .summary
                .iter()
                .map(|e| {
                    let a = e.evaluate(&batch)?.into_array(batch.num_rows())?;
                    a.as_boolean_opt().cloned().ok_or_else(|| {
                        DataFusionError::Internal("a summary test is not boolean".into())
                    })
                })
                .collect::<DfResult<Vec<_>>>()?;
            let keep = self.eval(&self.layout.tree, &summary, batch.num_rows())?;
            let keep = as_mask(Arc::new(keep))?;
            if keep.true_count() == 0 {
                continue;
            }
            let (first, last) = (ids.value(0), ids.value(ids.len() - 1));
            if last - first == ids.len() as u64 - 1 {
                return Ok(Some(Selected::Mask { first, mask: keep }));
            }
            let ids: ArrayRef = Arc::new(ids.clone());
            return Ok(Some(Selected::Ids(filter(&ids, &keep)?)));
        }
    }

    fn eval(&self, tree: &Tree, summary: &[BooleanArray], n: usize) -> DfResult<BooleanArray> {
        Ok(match tree {
            Tree::Const(b) => BooleanArray::from(vec![*b; n]),
            Tree::Leaf(i) => match &self.layout.slots[*i] {
                Slot::Summary(k) => summary[*k].clone(),
                Slot::Counted { input, row, count } => self.counted[*input].counts[*row]
                    .iter()
                    .map(|&c| Some(count.holds(u64::from(c))))
                    .collect(),
                Slot::Automaton { input, k } => {
                    let a = &self.counted[*input].automata[*k].automaton;
                    self.counted[*input].states[*k]
                        .iter()
                        .map(|&s| Some(a.accepts(s)))
                        .collect()
                }
                Slot::PathHits { .. } => {
                    return internal_err!(
                        "per-ray evaluator: a detector leaf of a tree decided on the paths"
                    );
                }
            },
            Tree::Not(a) => not(&self.eval(a, summary, n)?)?,
            Tree::And(args) => {
                let mut acc = BooleanArray::from(vec![true; n]);
                for a in args {
                    acc = and_kleene(&acc, &self.eval(a, summary, n)?)?;
                }
                acc
            }
            Tree::Or(args) => {
                let mut acc = BooleanArray::from(vec![false; n]);
                for a in args {
                    acc = or_kleene(&acc, &self.eval(a, summary, n)?)?;
                }
                acc
            }
        })
    }
}

/// Columns of an expression, for tests of the layout.
#[cfg(test)]
fn columns(e: &Expr) -> Vec<String> {
    let mut v: Vec<String> = e.column_refs().iter().map(|c| c.name.clone()).collect();
    v.sort();
    v
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::criteria::BoundPlace;

    #[test]
    fn a_repeated_leaf_has_one_slot_and_inputs_are_grouped() {
        let refr = Leaf::Vertices {
            mask: Some(8),
            place: BoundPlace {
                object: Some(0),
                ..BoundPlace::default()
            },
            count: Count { min: 2, max: None },
        };
        let hit = Leaf::Hits {
            detector: 0,
            region: None,
            count: Count { min: 2, max: None },
        };
        let node = Node::And(vec![
            Node::Leaf(refr.clone()),
            Node::Not(Box::new(Node::Leaf(refr))),
            Node::Leaf(hit),
            Node::Leaf(Leaf::Source(1)),
        ]);
        let l = Layout::new(&node, true, IndexUse::No);
        assert_eq!(l.slots.len(), 3);
        assert_eq!(l.summary.len(), 1);
        assert_eq!(columns(&l.summary[0]), ["source"]);
        assert_eq!(l.counted.len(), 2);
        assert_eq!(l.counted[0].0, Input::Segments);
        assert_eq!(columns(&l.counted[0].1[0]), ["events", "object"]);
        assert_eq!(l.counted[1].0, Input::Hits);
    }

    #[test]
    fn row_positions_follow_both_sorted_lists_and_refuse_strays() {
        let mut pos = Vec::new();
        ray_positions(&[3, 3, 5, 9, 9, 9], &[3, 4, 5, 9], &mut pos).expect("aligned");
        assert_eq!(pos, [0, 0, 2, 3, 3, 3]);
        assert!(ray_positions(&[3, 6], &[3, 4, 5, 9], &mut pos).is_err());
        assert!(ray_positions(&[10], &[3, 4, 5, 9], &mut pos).is_err());
    }
}
