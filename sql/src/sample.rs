//! A sample of a selection small enough to draw, read from as few chunks as it needs.
//!
//! Every chunk of a run is traced with its own random stream, so its rays are independent
//! draws of the same light: the selected rays of any set of chunks are as honest a sample of
//! the selection as an even spread over all ids, and they are read from a few row groups
//! instead of all of them. The sample takes the same share of every run's saved rays (its
//! first chunks), so that a map of several runs (scenes appended with other sources or seeds)
//! is sampled in proportion to each run's rays, finds the selected rays there (the criterion
//! evaluated on those row groups only), and keeps each run's first ones by id, up to the limit.

use crate::criteria::Node;
use crate::error::Result;
use crate::select::Selector;
use arrow_array::cast::AsArray;
use arrow_array::types::UInt64Type;
use raymap_format::Table;

/// The rays to draw, and how they were drawn.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Sample {
    /// The rays, ascending.
    #[serde(skip)]
    pub ids: Vec<u64>,
    /// Rays the criterion selects in the whole map.
    pub selected: u64,
    /// The share of every run's saved rays (its first chunks) in which the selected rays were
    /// looked for: 1 where the whole map was.
    pub fraction_of_each_run: f64,
    /// Chunks read, and the map's chunks.
    pub chunks_read: usize,
    pub chunks: usize,
    /// Selected rays in the chunks read; the sample is the first of them by id, run by run.
    pub selected_in_chunks_read: u64,
}

impl Sample {
    /// What a limit left out, as the exports say it (`N of M selected rays: ...`); `None`
    /// where the sample holds every selected ray.
    pub fn shortfall(&self) -> Option<String> {
        ((self.ids.len() as u64) < self.selected).then(|| {
            format!(
                "{} of {} selected rays: {}",
                self.ids.len(),
                self.selected,
                self.description()
            )
        })
    }

    /// One line for the answer's header.
    pub fn description(&self) -> String {
        if self.ids.len() as u64 >= self.selected {
            return "every selected ray".to_string();
        }
        format!(
            "a sample of whole chunks: of the {} selected rays in the first {:.4}% of every \
             run's saved rays ({} of {} chunks), the first {} by id (the rays of a chunk \
             are independent draws, as good a sample as any)",
            self.selected_in_chunks_read,
            100.0 * self.fraction_of_each_run,
            self.chunks_read,
            self.chunks,
            self.ids.len()
        )
    }
}

/// [`sample`] of the selection of `criterion`, counted first (every saved ray when `None`).
pub fn draw(selector: &Selector, criterion: Option<&Node>, limit: usize) -> Result<Sample> {
    let selected = match criterion {
        Some(node) => crate::on_paths::count(selector, node)?,
        None => selector.map().ray_count(),
    };
    sample(selector, criterion, selected, limit)
}

/// Up to `limit` of the `selected` rays of `criterion` (every saved ray when `None`):
/// all of them when they are no more than `limit`, else a sample of whole chunks: each run
/// gives rays in proportion to its selected rays (estimated from its chunks read).
pub fn sample(
    selector: &Selector,
    criterion: Option<&Node>,
    selected: u64,
    limit: usize,
) -> Result<Sample> {
    let map = selector.map();
    let runs = chunks_by_run(map);
    let chunks = map.chunks().len();
    if limit == 0 {
        return Ok(Sample {
            ids: Vec::new(),
            selected,
            fraction_of_each_run: 0.0,
            chunks_read: 0,
            chunks,
            selected_in_chunks_read: 0,
        });
    }
    if selected <= limit as u64 {
        let ids = ids_of(selector, criterion, None)?;
        return Ok(Sample {
            selected_in_chunks_read: ids.len() as u64,
            ids,
            selected,
            fraction_of_each_run: 1.0,
            chunks_read: chunks,
            chunks,
        });
    }
    // A quarter more than the limit's share, so that one round usually suffices.
    let mut fraction = (1.25 * limit as f64 / selected as f64).min(1.0);
    loop {
        let taken = first_chunks(&runs, fraction);
        let mut ranges: Vec<(u64, u64)> = Vec::new();
        for t in &taken {
            match ranges.last_mut() {
                Some(r) if r.1 + 1 >= t.first => r.1 = t.last,
                _ => ranges.push((t.first, t.last)),
            }
        }
        let ids = ids_of(selector, criterion, Some(&ranges))?;
        // Each run's ids (the runs' ranges ascend), and its selected rays estimated from
        // the share of its rays read.
        let mut per_run: Vec<&[u64]> = Vec::with_capacity(taken.len());
        let mut rest = &ids[..];
        for t in &taken {
            let end = rest.partition_point(|&id| id <= t.last);
            let (mine, after) = rest.split_at(end);
            per_run.push(mine);
            rest = after;
        }
        let estimates: Vec<f64> = taken
            .iter()
            .zip(&per_run)
            .map(|(t, ids)| ids.len() as f64 * t.run_rays as f64 / t.rays.max(1) as f64)
            .collect();
        let quotas = apportion(limit.min(ids.len()), &estimates);
        let short = quotas.iter().zip(&per_run).any(|(&q, ids)| q > ids.len());
        if (ids.len() >= limit && !short) || fraction >= 1.0 {
            let mut shown = Vec::with_capacity(limit);
            // Each run's first selected rays by id: as fair as any other choice that does
            // not look at the rays (a run's rays are independent draws in id order), and
            // they lie in the fewest chunks, which is what drawing them decodes.
            for (&q, ids) in quotas.iter().zip(&per_run) {
                shown.extend_from_slice(&ids[..q.min(ids.len())]);
            }
            return Ok(Sample {
                ids: shown,
                selected,
                fraction_of_each_run: fraction,
                chunks_read: taken.iter().map(|t| t.chunks).sum(),
                chunks,
                selected_in_chunks_read: ids.len() as u64,
            });
        }
        // Fewer than needed (the selection is denser elsewhere): a larger share, by at
        // least half again, so that the rounds end.
        let wanted = fraction * 1.25 * limit as f64 / ids.len().max(1) as f64;
        fraction = wanted.max(fraction * 1.5).min(1.0);
    }
}

/// `total` split in proportion to `weights`, by largest remainders (the parts sum to
/// `total` where some weight is positive).
fn apportion(total: usize, weights: &[f64]) -> Vec<usize> {
    let sum: f64 = weights.iter().sum();
    if sum <= 0.0 {
        return vec![0; weights.len()];
    }
    let exact: Vec<f64> = weights.iter().map(|w| total as f64 * w / sum).collect();
    let mut parts: Vec<usize> = exact.iter().map(|x| x.floor() as usize).collect();
    let mut order: Vec<usize> = (0..weights.len()).collect();
    order.sort_by(|&a, &b| (exact[b] - exact[b].floor()).total_cmp(&(exact[a] - exact[a].floor())));
    let short = total.saturating_sub(parts.iter().sum());
    for &i in order.iter().take(short) {
        parts[i] += 1;
    }
    parts
}

/// A chunk: its first and last ray id and its saved rays.
type Chunk = (u64, u64, u64);

/// Per run, its chunks in id order.
fn chunks_by_run(map: &raymap_format::RayMap) -> Vec<Vec<Chunk>> {
    let mut runs: Vec<(u32, Vec<Chunk>)> = Vec::new();
    for c in map.chunks() {
        let part = &map.parts()[c.part];
        let rows = part
            .file(Table::Rays)
            .row_groups
            .get(c.row_group)
            .map_or(0, |g| g.rows);
        match runs.last_mut() {
            Some((run, list)) if *run == part.run => list.push((c.first_ray, c.last_ray, rows)),
            _ => runs.push((part.run, vec![(c.first_ray, c.last_ray, rows)])),
        }
    }
    runs.into_iter().map(|(_, l)| l).collect()
}

/// A run's first chunks: their id range, chunks and saved rays, and the run's saved rays.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Taken {
    first: u64,
    last: u64,
    chunks: usize,
    rays: u64,
    run_rays: u64,
}

/// Every run's first chunks holding `fraction` of its saved rays (at least one chunk).
fn first_chunks(runs: &[Vec<Chunk>], fraction: f64) -> Vec<Taken> {
    let mut out = Vec::with_capacity(runs.len());
    for chunks in runs {
        let (Some(&(first, ..)), true) = (chunks.first(), fraction > 0.0) else {
            continue;
        };
        let run_rays: u64 = chunks.iter().map(|c| c.2).sum();
        let need = ((fraction * run_rays as f64).ceil() as u64).max(1);
        let mut t = Taken {
            first,
            last: first,
            chunks: 0,
            rays: 0,
            run_rays,
        };
        for &(_, last, rows) in chunks {
            t.last = last;
            t.chunks += 1;
            t.rays += rows;
            if t.rays >= need {
                break;
            }
        }
        out.push(t);
    }
    out
}

/// The selected ids, ascending, in `ranges` (the whole map when `None`).
fn ids_of(
    selector: &Selector,
    criterion: Option<&Node>,
    ranges: Option<&[(u64, u64)]>,
) -> Result<Vec<u64>> {
    let plan = match (criterion, ranges) {
        (Some(node), None) => selector.plan(node, None)?,
        (Some(node), Some(r)) => selector.plan_within(node, r)?,
        (None, Some([])) => return Ok(Vec::new()),
        (None, r) => {
            let inside = r.map_or(String::new(), |r| {
                let terms: Vec<String> = r
                    .iter()
                    .map(|(a, b)| format!("ray_id BETWEEN {a} AND {b}"))
                    .collect();
                format!(" WHERE {}", terms.join(" OR "))
            });
            selector.sql_plan(&format!("SELECT ray_id FROM rays{inside} ORDER BY ray_id"))?
        }
    };
    let mut ids = Vec::new();
    selector.for_each_batch(plan, |b| {
        ids.extend_from_slice(b.column(0).as_primitive::<UInt64Type>().values());
        Ok(())
    })?;
    Ok(ids)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_run_gives_the_same_share_of_its_rays() {
        // Run 0: four chunks of 100 rays; run 1: two chunks of 50 (ids 400..500).
        let runs = vec![
            vec![
                (0, 99, 100),
                (100, 199, 100),
                (200, 299, 100),
                (300, 399, 100),
            ],
            vec![(400, 449, 50), (450, 499, 50)],
        ];
        let spans = |f: f64| -> Vec<(u64, u64, usize)> {
            first_chunks(&runs, f)
                .iter()
                .map(|t| (t.first, t.last, t.chunks))
                .collect()
        };
        assert_eq!(spans(0.25), vec![(0, 99, 1), (400, 449, 1)]);
        assert_eq!(spans(0.5), vec![(0, 199, 2), (400, 449, 1)]);
        // At least one chunk of every run, however small the share.
        assert_eq!(spans(1e-9), vec![(0, 99, 1), (400, 449, 1)]);
        assert_eq!(spans(1.0), vec![(0, 399, 4), (400, 499, 2)]);
        assert_eq!(first_chunks(&runs, 0.5)[1].run_rays, 100);
    }

    #[test]
    fn quotas_follow_the_weights_and_sum_to_the_total() {
        assert_eq!(apportion(10, &[2.0, 1.0, 1.0]), vec![5, 3, 2]);
        assert_eq!(apportion(7, &[1.0, 0.0]), vec![7, 0]);
        assert_eq!(apportion(3, &[0.0, 0.0]), vec![0, 0]);
        let q = apportion(1000, &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]);
        assert_eq!(q.iter().sum::<usize>(), 1000);
        for (k, &x) in q.iter().enumerate() {
            let exact = 1000.0 * (k + 1) as f64 / 28.0;
            assert!((x as f64 - exact).abs() < 1.0, "{x} {exact}");
        }
    }
}
