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

use crate::criteria::{BoundPlace, Count, Leaf, Node};
use crate::error::Result;
use crate::evaluate::PerRaySelection;
use crate::register::{CriterionPlan, MapTables};
use datafusion::catalog::TableProvider;
use datafusion::datasource::provider_as_source;
use datafusion::functions::expr_fn::coalesce;
use datafusion::functions_aggregate::expr_fn::{count, sum};
use datafusion::logical_expr::{
    Expr, JoinType, LogicalPlan, LogicalPlanBuilder, Operator, binary_expr, col, lit, when,
};
use raymap_format::{face_bit, id_bit};
use std::sync::Arc;

/// Which input decides a leaf.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Input {
    Rays,
    Segments,
    Hits,
}

/// The leaf as a test on the `rays` summary columns, where the summary decides it. `faces`:
/// the map's `rays` files all have the `faces` mask (format 1.2). `q` qualifies the columns
/// (none when empty).
pub(crate) fn rays_test(leaf: &Leaf, q: &str, faces: bool) -> Option<Expr> {
    let c = |name: &str| {
        if q.is_empty() {
            col(name)
        } else {
            col(format!("{q}.{name}"))
        }
    };
    match leaf {
        Leaf::Source(s) => Some(c("source").eq(lit(*s))),
        Leaf::Vertices { mask, place, count } => {
            if place.is_anywhere() {
                return Some(match mask {
                    None => count_test(c("segments"), *count),
                    Some(m) if count.min <= 1 && count.max.is_none() => bits(c("events"), *m),
                    Some(_) => return None,
                });
            }
            let only_object = BoundPlace {
                object: place.object,
                ..BoundPlace::default()
            };
            let at_least_once = count.max.is_none() && count.min <= 1;
            let object_face = BoundPlace {
                face: place.face,
                ..only_object.clone()
            };
            match (mask, place.object, place.face) {
                (None, Some(o), None) if *place == only_object && o < 63 && at_least_once => {
                    Some(bits64(c("objects"), id_bit(o)))
                }
                // Crossed a face of one of the first 8 objects (faces 0..=6 have their own
                // bit): the per-ray mask decides it without the segments.
                (None, Some(o), Some(f))
                    if faces && *place == object_face && f < 7 && at_least_once =>
                {
                    face_bit(o, f).map(|b| bits64(c("faces"), b))
                }
                _ => None,
            }
        }
        Leaf::Hits {
            detector,
            region: None,
            count,
        } if *detector < 63 && count.min <= 1 && count.max.is_none() => {
            Some(bits64(c("detectors"), id_bit(*detector)))
        }
        Leaf::Hits { .. } | Leaf::Path(_) => None,
    }
}

pub(crate) fn input_of(leaf: &Leaf, faces: bool) -> Input {
    match leaf {
        _ if rays_test(leaf, "r", faces).is_some() => Input::Rays,
        Leaf::Vertices { .. } | Leaf::Path(_) => Input::Segments,
        Leaf::Hits { .. } => Input::Hits,
        Leaf::Source(_) => Input::Rays,
    }
}

fn bits(column: Expr, mask: u32) -> Expr {
    binary_expr(column, Operator::BitwiseAnd, lit(mask)).not_eq(lit(0u32))
}

fn bits64(column: Expr, mask: u64) -> Expr {
    binary_expr(column, Operator::BitwiseAnd, lit(mask)).not_eq(lit(0u64))
}

fn count_test(n: Expr, count: Count) -> Expr {
    let low = n.clone().gt_eq(lit(i64::from(count.min)));
    match count.max {
        Some(max) => low.and(n.lt_eq(lit(i64::from(max)))),
        None => low,
    }
}

/// The row test of a vertex leaf on `segments` columns.
fn vertex_row(mask: Option<u32>, place: &BoundPlace) -> Expr {
    let mut terms = Vec::new();
    if let Some(m) = mask {
        terms.push(bits(col("events"), m));
    }
    if let Some(o) = place.object {
        terms.push(col("object").eq(lit(o)));
    }
    if let Some(f) = place.face {
        terms.push(col("face").eq(lit(f)));
    }
    if let Some(t) = place.triangle {
        terms.push(col("triangle").eq(lit(t)));
    }
    if let Some(m) = place.medium {
        terms.push(col("medium").eq(lit(m)));
    }
    if let Some(pairs) = &place.faces {
        let any = pairs
            .iter()
            .map(|(o, f)| col("object").eq(lit(*o)).and(col("face").eq(lit(*f))))
            .reduce(Expr::or)
            .unwrap_or(lit(false));
        terms.push(any);
    }
    terms.into_iter().reduce(Expr::and).unwrap_or(lit(true))
}

/// The rows of `segments` that are their path step: `seg = k` and step k's exact events,
/// object and face.
fn path_rows(steps: &[crate::criteria::BoundStep]) -> Expr {
    steps
        .iter()
        .enumerate()
        .map(|(k, s)| {
            let seg = u16::try_from(k).unwrap_or(u16::MAX);
            let mut e = col("seg").eq(lit(seg)).and(col("events").eq(lit(s.events)));
            e = e.and(match s.object {
                Some(o) => col("object").eq(lit(o)),
                None => col("object").is_null(),
            });
            if let Some(f) = s.face {
                e = e.and(col("face").eq(lit(f)));
            }
            e
        })
        .reduce(Expr::or)
        .unwrap_or(lit(false))
}

/// The row test of a detector leaf on `hits` columns.
fn hit_row(leaf: &Leaf) -> Expr {
    let Leaf::Hits {
        detector, region, ..
    } = leaf
    else {
        return lit(false);
    };
    let on = col("detector").eq(lit(*detector));
    match region {
        None => on,
        Some(r) => on.and(crate::udf::in_region().call(vec![
            col("u"),
            col("v"),
            lit(crate::udf::region_text(r)),
        ])),
    }
}

/// The row test of a leaf that `segments` or `hits` decides: which rows it counts.
pub(crate) fn row_test(leaf: &Leaf) -> Expr {
    match leaf {
        Leaf::Vertices { mask, place, .. } => vertex_row(*mask, place),
        Leaf::Path(steps) => path_rows(steps),
        Leaf::Hits { .. } => hit_row(leaf),
        Leaf::Source(_) => lit(false),
    }
}

/// How many counted rows make a counted leaf true.
pub(crate) fn leaf_count(leaf: &Leaf) -> Count {
    match leaf {
        Leaf::Vertices { count, .. } | Leaf::Hits { count, .. } => *count,
        // Each `seg` occurs once per ray: all steps matched iff n rows did.
        Leaf::Path(steps) => {
            let n = u32::try_from(steps.len()).unwrap_or(u32::MAX);
            Count {
                min: n,
                max: Some(n),
            }
        }
        Leaf::Source(_) => Count::default(),
    }
}

/// Kleene evaluation: `known` gives a leaf's value where it is fixed.
fn kleene(node: &Node, known: &impl Fn(&Leaf) -> Option<bool>) -> Option<bool> {
    match node {
        Node::Const(b) => Some(*b),
        Node::Leaf(l) => known(l),
        Node::Not(a) => kleene(a, known).map(|b| !b),
        Node::And(args) => {
            let vals: Vec<_> = args.iter().map(|a| kleene(a, known)).collect();
            if vals.contains(&Some(false)) {
                Some(false)
            } else if vals.iter().all(|v| *v == Some(true)) {
                Some(true)
            } else {
                None
            }
        }
        Node::Or(args) => {
            let vals: Vec<_> = args.iter().map(|a| kleene(a, known)).collect();
            if vals.contains(&Some(true)) {
                Some(true)
            } else if vals.iter().all(|v| *v == Some(false)) {
                Some(false)
            } else {
                None
            }
        }
    }
}

/// Whether the tree is surely false for a ray without rows in `of` (that input's counts
/// all zero, the other leaves unknown), by three-valued evaluation.
pub(crate) fn false_without_rows(node: &Node, of: Input, faces: bool) -> bool {
    kleene(node, &|l: &Leaf| match l {
        Leaf::Vertices { count, .. } if of == Input::Segments && input_of(l, faces) == of => {
            Some(count.holds(0))
        }
        Leaf::Path(_) if of == Input::Segments => Some(false),
        Leaf::Hits { count, .. } if of == Input::Hits && input_of(l, faces) == of => {
            Some(count.holds(0))
        }
        _ => None,
    }) == Some(false)
}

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
    let any = rows.iter().cloned().reduce(Expr::or).unwrap_or(lit(false));
    let aggs: Vec<Expr> = if rows.len() == 1 {
        vec![count(lit(1u8)).alias("c0")]
    } else {
        rows.iter()
            .enumerate()
            .map(|(i, r)| {
                Ok(sum(when(r.clone(), lit(1i64)).otherwise(lit(0i64))?).alias(format!("c{i}")))
            })
            .collect::<Result<_>>()?
    };
    Ok(scan(table, provider)?
        .filter(any)?
        .aggregate(vec![col("ray_id")], aggs)?
        .alias(alias)?
        .build()?)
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

/// [`compile`] with the ids in the given order.
pub fn compile_in(
    node: &Node,
    tables: &MapTables,
    limit: Option<usize>,
    order: Order,
) -> Result<LogicalPlan> {
    let per_ray = match tables.plan {
        CriterionPlan::Joins => false,
        CriterionPlan::PerRay => true,
        CriterionPlan::Auto => !crate::evaluate::hits_decide_alone(node, tables.ray_faces),
    };
    if !per_ray {
        return compile_joins(node, tables, limit, order);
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

/// [`compile`] with DataFusion's operators: aggregates of the counted tables, merge-joined.
fn compile_joins(
    node: &Node,
    tables: &MapTables,
    limit: Option<usize>,
    order: Order,
) -> Result<LogicalPlan> {
    let mut seg: Vec<&Leaf> = Vec::new();
    let mut hit: Vec<&Leaf> = Vec::new();
    let mut uses_rays = false;
    let faces = tables.ray_faces;
    let input_of = |l: &Leaf| input_of(l, faces);
    for leaf in node.leaves() {
        match input_of(leaf) {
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
            counts("segments", &tables.segments, &rows, "s")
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
