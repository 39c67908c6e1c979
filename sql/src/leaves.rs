//! A criterion's leaf as tests on the map's tables: which input decides it (the `rays`
//! summary alone, or the rows of `segments` or `hits` it counts), the row test, how many
//! counted rows make it true, and whether a tree is surely false for a ray without rows in
//! an input. Both plans build on these: the joins of [`crate::compile`] and the per-ray
//! evaluator of [`crate::evaluate`].

use crate::criteria::{BoundPlace, Count, Leaf, Node};
use datafusion::logical_expr::{Expr, Operator, binary_expr, cast, col, lit};
use raymap_format::{face_bit, id_bit};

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
        Leaf::Hits { .. } | Leaf::Path(_) | Leaf::Pattern(_) => None,
    }
}

pub(crate) fn input_of(leaf: &Leaf, faces: bool) -> Input {
    match leaf {
        _ if rays_test(leaf, "r", faces).is_some() => Input::Rays,
        Leaf::Vertices { .. } | Leaf::Path(_) | Leaf::Pattern(_) => Input::Segments,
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

pub(crate) fn count_test(n: Expr, count: Count) -> Expr {
    let low = n.clone().gt_eq(lit(i64::from(count.min)));
    match count.max {
        Some(max) => low.and(n.lt_eq(lit(i64::from(max)))),
        None => low,
    }
}

/// The row test of a vertex leaf on `segments` columns (`all`: every bit of the mask).
fn vertex_row(mask: Option<u32>, all: bool, place: &BoundPlace) -> Expr {
    let mut terms = Vec::new();
    match mask {
        Some(m) if all => {
            terms.push(binary_expr(col("events"), Operator::BitwiseAnd, lit(m)).eq(lit(m)))
        }
        Some(m) => terms.push(bits(col("events"), m)),
        None => {}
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
        Some(r) => on.and(region_test(r)),
    }
}

/// `region_contains` on the stored `u`, `v` (u16 over 0..1) as plain arithmetic in f64, the
/// same operations in the same order, so that other engines run it from the SQL text too
/// (`Selector::portable_sql`).
fn region_test(r: &raymap_format::detector::Region) -> Expr {
    use datafusion::arrow::datatypes::DataType;
    use raymap_format::detector::Region;
    let unit = |c: &str| cast(col(c), DataType::Float64) / lit(65535.0f64);
    match *r {
        Region::Rect { u0, v0, u1, v1 } => unit("u")
            .gt_eq(lit(u0))
            .and(unit("u").lt_eq(lit(u1)))
            .and(unit("v").gt_eq(lit(v0)))
            .and(unit("v").lt_eq(lit(v1))),
        Region::Ellipse { cu, cv, ru, rv } => {
            let du = (unit("u") - lit(cu)) / lit(ru);
            let dv = (unit("v") - lit(cv)) / lit(rv);
            (du.clone() * du + dv.clone() * dv).lt_eq(lit(1.0f64))
        }
    }
}

/// The row test of a leaf that `segments` or `hits` decides: which rows it counts.
pub(crate) fn row_test(leaf: &Leaf) -> Expr {
    match leaf {
        Leaf::Vertices { mask, place, .. } => vertex_row(*mask, false, place),
        Leaf::Path(steps) => path_rows(steps),
        Leaf::Hits { .. } => hit_row(leaf),
        // A path expression tests its atoms row by row (`atom_test`) in an automaton.
        Leaf::Source(_) | Leaf::Pattern(_) => lit(false),
    }
}

/// The row test of one atom of a path expression on `segments` (or path table) columns.
pub(crate) fn atom_test(atom: &crate::criteria::Atom) -> Expr {
    vertex_row(atom.mask, atom.all, &atom.place)
}

/// Whether a leaf that `segments` decides is a function of the ray's path steps (events,
/// object, face, medium of each vertex), so that a path table decides it: every such leaf
/// but one on a mesh triangle.
pub(crate) fn path_decides(leaf: &Leaf) -> bool {
    match leaf {
        Leaf::Vertices { place, .. } => place.triangle.is_none(),
        Leaf::Path(_) | Leaf::Pattern(_) => true,
        Leaf::Source(_) | Leaf::Hits { .. } => false,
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
        Leaf::Source(_) | Leaf::Pattern(_) => Count::default(),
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
