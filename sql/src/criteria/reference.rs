//! The plain evaluator: rebuild each ray and test the tree in Rust.
//!
//! It exists to prove the compiled plans right (property tests compare the two on random
//! maps and criteria); it is not how `raymap select` runs. It shares nothing with the
//! compiler but the bound tree and [`region_contains`].

use super::{Leaf, Node, region_contains};
use crate::error::Result;
use raymap_format::{RayMap, RayRecord};

/// Whether one ray satisfies the tree.
pub fn matches(node: &Node, ray: &RayRecord) -> bool {
    node.eval(&mut |leaf| match leaf {
        Leaf::Source(s) => ray.source == *s,
        Leaf::Vertices { mask, place, count } => {
            let n = ray
                .vertices
                .iter()
                .filter(|v| mask.is_none_or(|m| v.events & m != 0))
                .filter(|v| place.contains(v.object, v.face, v.triangle, v.medium))
                .count();
            count.holds(n as u64)
        }
        Leaf::Hits {
            detector,
            region,
            count,
        } => {
            let n = ray
                .hits
                .iter()
                .filter(|h| h.detector == *detector)
                .filter(|h| region.is_none_or(|r| region_contains(&r, h.uv[0], h.uv[1])))
                .count();
            count.holds(n as u64)
        }
        Leaf::Pattern(p) => {
            let vertices: Vec<_> = ray
                .vertices
                .iter()
                .map(|v| (v.events, v.object, v.face, v.medium))
                .collect();
            p.matches(&vertices)
        }
        Leaf::Path(steps) => {
            steps.len() == ray.vertices.len()
                && steps
                    .iter()
                    .zip(&ray.vertices)
                    .all(|(s, v)| s.matches(v.events, v.object, v.face))
        }
    })
}

/// Ids of every ray of the map that satisfies the tree, ascending.
pub fn select(map: &RayMap, node: &Node) -> Result<Vec<u64>> {
    let mut out = Vec::new();
    for ray in map.rays() {
        let ray = ray?;
        if matches(node, &ray) {
            out.push(ray.id);
        }
    }
    Ok(out)
}
