//! A bound criterion tree as a DataFusion logical plan that yields the selected `ray_id`s.
//!
//! Two plans, the same rays ([`CriterionPlan`]). By default one operator of our own,
//! [`crate::evaluate`], walks the inputs below side by side and decides the tree ray by ray.
//! The other is DataFusion's operators only, described here.
//!
//! The plan has at most three inputs, each read once:
//! - `rays` (the per-ray summary, ~1/9 of the segment rows) decides the leaves it can alone:
//!   the source, "some event X anywhere", "met object o", "registered on detector d", the
//!   number of vertices;
//! - `segments`, filtered to the rows that match *some* vertex leaf and grouped by `ray_id`,
//!   gives each ray's count per vertex leaf (rows that match no leaf count for none, so the
//!   filter is exact and makes selective criteria cheap);
//! - `hits`, the same for detector leaves (with regions).
//!
//! The inputs are joined on `ray_id`: an inner join where the tree is false whenever that
//! input's counts are all zero (three-valued evaluation with the other leaves unknown),
//! otherwise a left join from `rays` with missing counts read as 0 (this is how `not` over
//! rays with no rows works). Every scan is declared sorted and range-partitioned by `ray_id`,
//! so the grouping stays within a partition.

use crate::criteria::{Leaf, Node};
use crate::error::Result;
use crate::evaluate::PerRaySelection;
use crate::leaves::{
    Input, count_test, false_without_rows, input_of, leaf_count, path_decides, rays_test, row_test,
};
use crate::tables::{CriterionPlan, IndexCoverage, MapTables};
use datafusion::catalog::TableProvider;
use datafusion::datasource::provider_as_source;
use datafusion::functions::expr_fn::coalesce;
use datafusion::functions_aggregate::expr_fn::{count, sum};
use datafusion::logical_expr::{Expr, JoinType, LogicalPlan, LogicalPlanBuilder, col, lit, when};
use std::sync::Arc;

fn tree_expr(node: &Node, leaf: &impl Fn(&Leaf) -> Expr) -> Expr {
    match node {
        Node::Const(b) => lit(*b),
        Node::Leaf(l) => leaf(l),
        Node::Not(a) => !tree_expr(a, leaf),
        Node::And(args) => args
            .iter()
            .map(|a| tree_expr(a, leaf))
            .reduce(Expr::and)
            .unwrap_or(lit(true)),
        Node::Or(args) => args
            .iter()
            .map(|a| tree_expr(a, leaf))
            .reduce(Expr::or)
            .unwrap_or(lit(false)),
    }
}

fn scan(name: &str, table: &Arc<dyn TableProvider>) -> Result<LogicalPlanBuilder> {
    Ok(LogicalPlanBuilder::scan(
        name,
        provider_as_source(Arc::clone(table)),
        None,
    )?)
}

/// Per-ray counts of `rows` (one test per leaf) over one table, aliased `alias`:
/// columns `ray_id`, `c0`, `c1`, ...
fn counts(
    table: &str,
    provider: &Arc<dyn TableProvider>,
    rows: &[Expr],
    alias: &str,
) -> Result<LogicalPlan> {
    Ok(counts_by(table, provider, rows, "ray_id", None)?
        .alias(alias)?
        .build()?)
}

/// The aggregates of [`counts`], one per row test: `c0`, `c1`, ...
fn count_columns(rows: &[Expr]) -> Result<Vec<Expr>> {
    if rows.len() == 1 {
        return Ok(vec![count(lit(1u8)).alias("c0")]);
    }
    rows.iter()
        .enumerate()
        .map(|(i, r)| {
            Ok(sum(when(r.clone(), lit(1i64)).otherwise(lit(0i64))?).alias(format!("c{i}")))
        })
        .collect()
}

/// Counts of `rows` over `table` grouped by `key`, of the rows that also pass `only`.
fn counts_by(
    table: &str,
    provider: &Arc<dyn TableProvider>,
    rows: &[Expr],
    key: &str,
    only: Option<Expr>,
) -> Result<LogicalPlanBuilder> {
    let mut any = rows.iter().cloned().reduce(Expr::or).unwrap_or(lit(false));
    if let Some(only) = only {
        any = any.and(only);
    }
    Ok(scan(table, provider)?
        .filter(any)?
        .aggregate(vec![col(key)], count_columns(rows)?)?)
}

/// What the portable SQL takes from the map's path index (format 1.3), made when the SQL
/// is: it holds for the map as it is then.
#[derive(Debug, Clone)]
struct PortableIndex {
    /// Inclusive ray-id ranges that the path tables do not decide: counted on `segments`.
    unindexed: Vec<(u64, u64)>,
    /// Each path expression of the tree with the keys of the paths it matches.
    patterns: Vec<(Leaf, Vec<u64>)>,
}

/// Per-ray counts of `rows` from the path index, aliased `s` like [`counts`]: each indexed
/// ray gets its path's counts (`paths` grouped by `path`, joined to `rays` on `path`), the
/// rays of unindexed ranges their counts on `segments`. The two sets of rays are disjoint.
fn indexed_counts(tables: &MapTables, rows: &[Expr], index: &PortableIndex) -> Result<LogicalPlan> {
    let unindexed = |c: &str| {
        index
            .unindexed
            .iter()
            .map(|(a, b)| col(c).between(lit(*a), lit(*b)))
            .reduce(Expr::or)
    };
    let per_path = counts_by("paths", &tables.paths, rows, "path", None)?
        .alias("pc")?
        .build()?;
    let mut keyed = scan("rays", &tables.rays)?.alias("rk")?;
    if let Some(u) = unindexed("rk.ray_id") {
        keyed = keyed.filter(!u)?;
    }
    let mut columns = vec![col("rk.ray_id").alias("ray_id")];
    columns.extend((0..rows.len()).map(|i| col(format!("pc.c{i}")).alias(format!("c{i}"))));
    let mut all = keyed
        .join(
            per_path,
            JoinType::Inner,
            (vec!["rk.path"], vec!["pc.path"]),
            None,
        )?
        .project(columns)?;
    if let Some(u) = unindexed("ray_id") {
        // The columns in order by name: a UNION matches them by position, and the unparser
        // writes an aggregate's group column after its aggregates.
        let mut columns = vec![col("ray_id")];
        columns.extend((0..rows.len()).map(|i| col(format!("c{i}"))));
        let rest = counts_by("segments", &tables.segments, rows, "ray_id", Some(u))?
            .project(columns)?
            .build()?;
        all = all.union(rest)?;
    }
    Ok(all.alias("s")?.build()?)
}

/// The keys of the paths each path expression of `node` matches, from every part's table.
fn pattern_keys(node: &Node, cover: &IndexCoverage) -> Result<Vec<(Leaf, Vec<u64>)>> {
    let mut out: Vec<(Leaf, Vec<u64>)> = Vec::new();
    for leaf in node.leaves() {
        if matches!(leaf, Leaf::Pattern(_)) && !out.iter().any(|(l, _)| l == leaf) {
            out.push((leaf.clone(), Vec::new()));
        }
    }
    if out.is_empty() {
        return Ok(out);
    }
    for table in cover.parts.iter().filter_map(|p| p.path_table()) {
        for p in table? {
            let steps: Vec<_> = p
                .steps
                .iter()
                .map(|s| (s.events, s.object, s.face, s.medium))
                .collect();
            for (leaf, keys) in &mut out {
                if let Leaf::Pattern(pattern) = leaf
                    && pattern.matches(&steps)
                {
                    keys.push(p.key);
                }
            }
        }
    }
    Ok(out)
}

/// In what order a plan yields the selected ids.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Order {
    /// Ascending; with a limit, the first `limit` selected ids.
    Ascending,
    /// As the partitions produce them: for counting, which needs no order (with a limit,
    /// some `limit` of the selected ids).
    Any,
}

/// Compile the tree to a plan with one column, `ray_id` (u64), ascending; with `limit`,
/// the first `limit` selected ids. `tables.plan` picks the per-ray evaluator or joins.
pub fn compile(node: &Node, tables: &MapTables, limit: Option<usize>) -> Result<LogicalPlan> {
    compile_in(node, tables, limit, Order::Ascending)
}

/// The tree as DataFusion's operators only (the `joins` plan, ids ascending), for turning
/// into SQL that other engines run. Where the map has a path index and every `segments`
/// leaf is a function of the path, the counts come from the path tables (`paths`, joined to
/// `rays` on `path`) and `segments` is read only for the rays the index leaves out. Path
/// expressions are decided here, on every path of the index, and become `rays.path IN
/// (keys)`: they need an index that covers every ray.
pub fn compile_portable(node: &Node, tables: &MapTables) -> Result<LogicalPlan> {
    let faces = tables.ray_faces;
    let cover = tables.index.as_deref().filter(|c| c.any_table);
    let decidable = node
        .leaves()
        .iter()
        .all(|l| input_of(l, faces) != Input::Segments || path_decides(l));
    let patterns = node.leaves().iter().any(|l| matches!(l, Leaf::Pattern(_)));
    let refuse = |message: String| {
        Err(crate::error::Error::Criterion {
            input: String::new(),
            column: None,
            message,
        })
    };
    let index = match cover {
        Some(c) if decidable => {
            if patterns && !c.unindexed.is_empty() {
                return refuse(format!(
                    "a path expression has portable SQL only where the path index covers every ray; {} rays of this map are past their part's path cap",
                    c.rays_in_unindexed_chunks()
                ));
            }
            Some(PortableIndex {
                unindexed: c.unindexed.clone(),
                patterns: pattern_keys(node, c)?,
            })
        }
        _ if patterns => {
            return refuse(
                "a path expression has portable SQL only on a map with a path index (format 1.3 and later), which this map lacks; exact paths (`raymap paths` criteria) need none".into(),
            );
        }
        _ => None,
    };
    compile_joins(node, tables, None, Order::Ascending, index.as_ref())
}

/// The plan with every test of a u64 bit mask (`x & m`, `m` a u64 literal) done on the
/// mask's two's-complement i64 instead: `CAST(CASE WHEN d >= 2^63 THEN d - 2^64 ELSE d END
/// AS BIGINT) & m` with `d = CAST(x AS DECIMAL(20,0))`. Exact for every u64 value, and it
/// runs where unsigned 64-bit integers are read as DECIMAL(20,0) (Spark).
pub fn signed_masks(plan: LogicalPlan) -> Result<LogicalPlan> {
    use datafusion::arrow::datatypes::DataType;
    use datafusion::common::ScalarValue;
    use datafusion::common::tree_node::{Transformed, TreeNode};
    use datafusion::logical_expr::{BinaryExpr, Operator, cast};
    let rewrite = |e: Expr| -> datafusion::common::Result<Transformed<Expr>> {
        match e {
            Expr::BinaryExpr(BinaryExpr {
                left,
                op: Operator::BitwiseAnd,
                right,
            }) if matches!(*right, Expr::Literal(ScalarValue::UInt64(Some(_)), _)) => {
                let Expr::Literal(ScalarValue::UInt64(Some(m)), _) = *right else {
                    unreachable!("matched above")
                };
                let d = cast(*left, DataType::Decimal128(20, 0));
                let two63 = Expr::Literal(ScalarValue::Decimal128(Some(1i128 << 63), 20, 0), None);
                let two64 = Expr::Literal(ScalarValue::Decimal128(Some(1i128 << 64), 21, 0), None);
                let signed = when(d.clone().gt_eq(two63), d.clone() - two64).otherwise(d)?;
                let masked = Expr::BinaryExpr(BinaryExpr::new(
                    Box::new(cast(signed, DataType::Int64)),
                    Operator::BitwiseAnd,
                    Box::new(lit(m as i64)),
                ));
                Ok(Transformed::yes(masked))
            }
            Expr::BinaryExpr(BinaryExpr { left, op, right })
                if op == Operator::NotEq
                    && matches!(*right, Expr::Literal(ScalarValue::UInt64(Some(0)), _))
                    && matches!(
                        *left,
                        Expr::BinaryExpr(BinaryExpr {
                            op: Operator::BitwiseAnd,
                            ..
                        })
                    ) =>
            {
                // `(x & m) <> 0` with the left already rewritten to i64: compare to i64 0.
                Ok(Transformed::yes(Expr::BinaryExpr(BinaryExpr::new(
                    left,
                    op,
                    Box::new(lit(0i64)),
                ))))
            }
            other => Ok(Transformed::no(other)),
        }
    };
    let plan =
        plan.transform_up_with_subqueries(|p| p.map_expressions(|e| e.transform_up(rewrite)))?;
    Ok(plan.data)
}

/// [`compile`] with the ids in the given order.
pub fn compile_in(
    node: &Node,
    tables: &MapTables,
    limit: Option<usize>,
    order: Order,
) -> Result<LogicalPlan> {
    // A path expression runs an automaton over each ray's rows, which only the per-ray
    // evaluator does: such a tree runs there whatever the plan.
    let pattern = node.leaves().iter().any(|l| matches!(l, Leaf::Pattern(_)));
    let per_ray = match tables.plan {
        CriterionPlan::Joins => pattern,
        CriterionPlan::PerRay => true,
        CriterionPlan::Auto => !crate::evaluate::hits_decide_alone(node, tables.ray_faces),
    };
    if !per_ray {
        return compile_joins(node, tables, limit, order, None);
    }
    let selection = Arc::new(PerRaySelection::new(node, tables));
    let mut builder = LogicalPlanBuilder::scan("selection", provider_as_source(selection), None)?;
    if order == Order::Ascending {
        builder = builder.sort(vec![col("ray_id").sort(true, false)])?;
    }
    if let Some(n) = limit {
        builder = builder.limit(0, Some(n))?;
    }
    Ok(builder.build()?)
}

/// The tree's selection among the rays of `ranges` only (inclusive id ranges, ascending, not
/// touching), ids ascending: the per-ray evaluator with every scan pruned to the ranges' row
/// groups, whatever the map's plan (it decides any tree), so that a sample of a few chunks
/// reads a few chunks.
pub fn compile_within(
    node: &Node,
    tables: &MapTables,
    ranges: &[(u64, u64)],
) -> Result<LogicalPlan> {
    let selection = Arc::new(PerRaySelection::new(node, tables).within(ranges.to_vec()));
    let inside = ranges
        .iter()
        .map(|&(a, b)| col("ray_id").between(lit(a), lit(b)))
        .reduce(Expr::or)
        .unwrap_or(lit(false));
    Ok(
        LogicalPlanBuilder::scan("selection", provider_as_source(selection), None)?
            .filter(inside)?
            .sort(vec![col("ray_id").sort(true, false)])?
            .build()?,
    )
}

/// [`compile`] with DataFusion's operators: aggregates of the counted tables, merge-joined;
/// with `index`, the `segments` counts from the path index ([`indexed_counts`]) and path
/// expressions as tests of `rays.path`.
fn compile_joins(
    node: &Node,
    tables: &MapTables,
    limit: Option<usize>,
    order: Order,
    index: Option<&PortableIndex>,
) -> Result<LogicalPlan> {
    let mut seg: Vec<&Leaf> = Vec::new();
    let mut hit: Vec<&Leaf> = Vec::new();
    let mut uses_rays = false;
    let faces = tables.ray_faces;
    let input_of = |l: &Leaf| input_of(l, faces);
    let on_path_key = |l: &Leaf| index.is_some() && matches!(l, Leaf::Pattern(_));
    for leaf in node.leaves() {
        match input_of(leaf) {
            _ if on_path_key(leaf) => uses_rays = true,
            Input::Rays => uses_rays = true,
            Input::Segments if !seg.contains(&leaf) => seg.push(leaf),
            Input::Hits if !hit.contains(&leaf) => hit.push(leaf),
            _ => {}
        }
    }
    // Whether the tree is surely false when every count of `inputs` is zero.
    let needs_rows = |of: Input| {
        !match of {
            Input::Segments => &seg,
            _ => &hit,
        }
        .is_empty()
            && false_without_rows(node, of, faces)
    };
    let (seg_inner, hit_inner) = (needs_rows(Input::Segments), needs_rows(Input::Hits));

    let seg_plan = (!seg.is_empty())
        .then(|| {
            let rows: Vec<Expr> = seg.iter().map(|l| row_test(l)).collect();
            match index {
                Some(index) => indexed_counts(tables, &rows, index),
                None => counts("segments", &tables.segments, &rows, "s"),
            }
        })
        .transpose()?;
    let hit_plan = (!hit.is_empty())
        .then(|| {
            let rows: Vec<Expr> = hit.iter().map(|l| row_test(l)).collect();
            counts("hits", &tables.hits, &rows, "h")
        })
        .transpose()?;
    let rays_plan =
        || -> Result<LogicalPlan> { Ok(scan("rays", &tables.rays)?.alias("r")?.build()?) };

    // The base input and the joins; `outer` inputs are left-joined (counts may be missing).
    let join = |b: LogicalPlanBuilder, key: &str, right: LogicalPlan, q: &str, kind: JoinType| {
        b.join(
            right,
            kind,
            (vec![format!("{key}.ray_id")], vec![format!("{q}.ray_id")]),
            None,
        )
    };
    let (mut builder, key, seg_outer, hit_outer) = match (&seg_plan, &hit_plan) {
        (Some(s), _) if seg_inner => (LogicalPlanBuilder::from(s.clone()), "s", false, !hit_inner),
        (_, Some(h)) if hit_inner => (LogicalPlanBuilder::from(h.clone()), "h", true, false),
        _ => (LogicalPlanBuilder::from(rays_plan()?), "r", true, true),
    };
    if let Some(s) = seg_plan.filter(|_| key != "s") {
        builder = join(builder, key, s, "s", JoinType::Left)?;
    }
    if let Some(h) = hit_plan.filter(|_| key != "h") {
        let kind = if hit_inner {
            JoinType::Inner
        } else {
            JoinType::Left
        };
        builder = join(builder, key, h, "h", kind)?;
    }
    if uses_rays && key != "r" {
        builder = join(builder, key, rays_plan()?, "r", JoinType::Inner)?;
    }

    let leaf_expr = |l: &Leaf| -> Expr {
        if let Some((_, keys)) = index.and_then(|x| x.patterns.iter().find(|(p, _)| p == l)) {
            return if keys.is_empty() {
                lit(false)
            } else {
                col("r.path").in_list(keys.iter().map(|k| lit(*k)).collect(), false)
            };
        }
        match input_of(l) {
            Input::Rays => rays_test(l, "r", faces).unwrap_or(lit(false)),
            Input::Segments | Input::Hits => {
                let (list, q, outer) = if input_of(l) == Input::Segments {
                    (&seg, "s", seg_outer)
                } else {
                    (&hit, "h", hit_outer)
                };
                let i = list.iter().position(|x| *x == l).unwrap_or(0);
                let c = col(format!("{q}.c{i}"));
                let n = if outer {
                    coalesce(vec![c, lit(0i64)])
                } else {
                    c
                };
                count_test(n, leaf_count(l))
            }
        }
    };
    let filter = tree_expr(node, &leaf_expr);
    let key_col = col(format!("{key}.ray_id"));
    builder = builder
        .filter(filter)?
        .project(vec![key_col.clone().alias("ray_id")])?;
    if order == Order::Ascending {
        builder = builder.sort(vec![col("ray_id").sort(true, false)])?;
    }
    if let Some(n) = limit {
        builder = builder.limit(0, Some(n))?;
    }
    Ok(builder.build()?)
}
