//! The selected rays themselves, rebuilt from the map in ray id order: what exports,
//! `raymap paths --decode` and the server's trajectories and reports are made of.

use crate::criteria::Node;
use crate::error::{Error, Result};
use crate::select::Selector;
use arrow_array::cast::AsArray;
use arrow_array::types::UInt64Type;
use raymap_format::{RayMap, RayRecord};

/// Decodes each chunk of the map once, for ids that come in ascending order.
#[derive(Debug)]
pub struct Rays<'m> {
    map: &'m RayMap,
    chunk: Option<usize>,
    rays: Vec<RayRecord>,
}

impl<'m> Rays<'m> {
    pub fn new(map: &'m RayMap) -> Rays<'m> {
        Rays {
            map,
            chunk: None,
            rays: Vec::new(),
        }
    }

    /// The saved ray `id` (`None` where the map does not hold it). Cheapest when the ids
    /// asked for ascend: each chunk is decoded once.
    pub fn get(&mut self, id: u64) -> Result<Option<&RayRecord>> {
        let chunks = self.map.chunks();
        let c = chunks.partition_point(|c| c.last_ray < id);
        if c >= chunks.len() || chunks[c].first_ray > id {
            return Ok(None);
        }
        if self.chunk != Some(c) {
            self.rays = self.map.chunk_rays(&chunks[c])?;
            self.chunk = Some(c);
        }
        Ok(self
            .rays
            .binary_search_by_key(&id, |r| r.id)
            .ok()
            .map(|i| &self.rays[i]))
    }
}

/// Hand every selected ray (all saved rays without a criterion), in ray id order, to `each`;
/// at most `limit` of them. `each` may stop the walk with its own error.
pub fn for_each_selected<E: From<Error>>(
    selector: &Selector,
    criterion: Option<&Node>,
    limit: Option<usize>,
    mut each: impl FnMut(&RayRecord) -> std::result::Result<(), E>,
) -> std::result::Result<(), E> {
    let map = selector.map();
    match criterion {
        Some(node) => {
            let plan = selector.plan(node, limit)?;
            let mut rays = Rays::new(map);
            selector.try_for_each_batch(plan, |batch| -> std::result::Result<(), E> {
                let ids = batch.column(0).as_primitive::<UInt64Type>();
                for i in 0..ids.len() {
                    if let Some(ray) = rays.get(ids.value(i))? {
                        each(ray)?;
                    }
                }
                Ok(())
            })
        }
        None => {
            let limit = limit.map_or(u64::MAX, |n| n as u64);
            let mut taken = 0u64;
            for chunk in map.chunks() {
                for ray in map.chunk_rays(chunk).map_err(Error::from)? {
                    if taken >= limit {
                        return Ok(());
                    }
                    each(&ray)?;
                    taken += 1;
                }
            }
            Ok(())
        }
    }
}

/// Hand up to `limit` selected rays (all saved rays without a criterion), in ray id order,
/// to `each`: every one where they are no more, else a sample of whole chunks
/// ([`crate::sample`]), which reads those chunks only. What was drawn comes back.
pub fn for_each_sampled<E: From<Error>>(
    selector: &Selector,
    criterion: Option<&Node>,
    limit: usize,
    each: impl FnMut(&RayRecord) -> std::result::Result<(), E>,
) -> std::result::Result<crate::sample::Sample, E> {
    let selected = match criterion {
        Some(node) => selector.count(node, None)?,
        None => selector.map().ray_count(),
    };
    let sample = crate::sample::sample(selector, criterion, selected, limit)?;
    for_each_ray(selector.map(), &sample.ids, each)?;
    Ok(sample)
}

/// Hand the rays `ids` (ascending) to `each`, in id order; ids the map does not hold are
/// skipped. Each chunk is read once, chunks side by side (a window of them at a time, so
/// memory holds a few chunks' rays); where only a few of a chunk's rays are wanted (under a
/// quarter), only their rows are decoded.
pub fn for_each_ray<E: From<Error>>(
    map: &RayMap,
    ids: &[u64],
    mut each: impl FnMut(&RayRecord) -> std::result::Result<(), E>,
) -> std::result::Result<(), E> {
    let chunks = map.chunks();
    let mut jobs: Vec<(usize, &[u64])> = Vec::new();
    let mut rest = ids;
    while let Some(&id) = rest.first() {
        let c = chunks.partition_point(|c| c.last_ray < id);
        let Some(chunk) = chunks.get(c) else {
            break;
        };
        let n = rest.partition_point(|&i| i <= chunk.last_ray);
        let (mine, after) = rest.split_at(n);
        rest = after;
        let mine: &[u64] = &mine[mine.partition_point(|&i| i < chunk.first_ray)..];
        if !mine.is_empty() {
            jobs.push((c, mine));
        }
    }
    let decode = |&(c, mine): &(usize, &[u64])| -> Result<Vec<RayRecord>> {
        let chunk = &chunks[c];
        let span = chunk.last_ray - chunk.first_ray + 1;
        Ok(if (mine.len() as u64) * 4 < span {
            map.chunk_rays_of(chunk, mine)?
        } else {
            let all = map.chunk_rays(chunk)?;
            all.into_iter()
                .filter(|r| mine.binary_search(&r.id).is_ok())
                .collect()
        })
    };
    let workers = if raymap_format::store::is_remote(map.root()) {
        16
    } else {
        std::thread::available_parallelism().map_or(1, |n| n.get())
    };
    for window in jobs.chunks(4 * workers) {
        let decoded =
            raymap_format::store::parallel_map(window.len(), workers, |k| decode(&window[k]));
        for rays in decoded {
            for ray in &rays? {
                each(ray)?;
            }
        }
    }
    Ok(())
}
