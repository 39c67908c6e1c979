//! A criterion's count and flux from the path index alone (`raymap_sql::on_paths`, format
//! 1.7's path flux tables) against the reference evaluator and the rays' own hits, on
//! random maps and criteria: every path indexed, a cap that leaves rays of some parts
//! without a key, and parts written without an index beside indexed ones.

mod common;

use proptest::prelude::*;
use raymap_format::detector::SelectedGrid;
use raymap_sql::criteria::reference;
use raymap_sql::on_paths::{answer, applies, decides_per_path};
use raymap_sql::{QueryOptions, Selector};

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn the_index_counts_and_sums_what_the_rays_hold(
        rays in common::rays(300),
        chunk in prop::sample::select(vec![16u32, 50]),
        criteria in prop::collection::vec(common::criterion(), 8),
        index in 0..3u8,
    ) {
        // Hit fluxes that differ ray by ray and hit by hit, so that a hit summed into the
        // wrong path shows.
        let mut rays = rays;
        for r in &mut rays {
            for (k, h) in r.hits.iter_mut().enumerate() {
                h.flux = 0.01 + (r.id % 7) as f32 * 0.03 + k as f32 * 0.001;
            }
        }
        let dir = tempfile::tempdir().expect("tempdir");
        // Every path indexed; the last part capped at 2 paths (its rays past them have no
        // key); the first part without a table (as after appending to an older map).
        let parts = (rays.len() as u32).div_ceil(chunk * 2);
        let cap = move |part: u32| match index {
            0 => Some(1000),
            1 => Some(if part + 1 == parts { 2 } else { 1000 }),
            _ => (part > 0).then_some(1000),
        };
        let map = common::write_indexed_map(dir.path(), &rays, chunk, 2, cap);
        let selector = Selector::new(
            raymap_format::RayMap::open(map.root()).expect("open"),
            QueryOptions::default(),
        )
        .expect("selector");
        // A map of one part written without a table has no index at all.
        let spares = selector.tables().index.as_ref().is_some_and(|c| c.spares_most());
        // Criteria the index decides, beside the random ones (most of which name a source
        // or a detector, which it does not).
        let fixed = [
            "refraction(lens) >= 1",
            "specular(barrel) or not tir(guide.top)",
            "path(emitted, any*, specular, any*) and not crossed(lens)",
            // Detector leaves, settled per path where the path's rays all registered alike.
            "detected(sensor)",
            "detected(eye) >= 2 or refraction(lens)",
            "not detected(sensor) and detected(eye) = 0",
        ];
        for text in fixed.iter().map(|t| t.to_string()).chain(criteria.iter().cloned()) {
            let text = &text;
            let node = match selector.bind(text) {
                Ok(node) => node,
                Err(e) if e.to_string().contains("at most 63 steps") => continue,
                Err(e) => panic!("bind {text}: {e}"),
            };
            let got = answer(&selector, &node, true).expect("answer");
            let expected = reference::select(&map, &node).expect("reference");
            // Where the index decides the tree and most rays have a key, it answers; where
            // it answers, it may (a detector leaf, where each path's hits settle it).
            if decides_per_path(&selector, &node) && spares {
                prop_assert!(got.is_some(), "{}", text);
            }
            if got.is_some() {
                prop_assert!(applies(&selector, &node) && spares, "{}", text);
            }
            if fixed[..3].contains(&text.as_str()) {
                prop_assert!(got.is_some() || !spares, "{} is decided per path", text);
            }
            let Some(got) = got else { continue };
            prop_assert_eq!(got.rays, expected.len() as u64, "count of {}", text);
            let flux = got.flux.as_ref().expect("every indexed part has its flux table");
            for (d, name) in common::DETECTORS.iter().enumerate() {
                // The selected rays' own hits, summed here, and the grid `detector --where`
                // builds from `hits`.
                let own: f64 = rays
                    .iter()
                    .filter(|r| expected.binary_search(&r.id).is_ok())
                    .flat_map(|r| &r.hits)
                    .filter(|h| usize::from(h.detector) == d)
                    .map(|h| f64::from(h.flux))
                    .sum();
                let mut grid = SelectedGrid::new(&map, name).expect("grid");
                for r in rays.iter().filter(|r| expected.binary_search(&r.id).is_ok()) {
                    for h in r.hits.iter().filter(|h| usize::from(h.detector) == d) {
                        grid.add(r.id, h.cell, h.flux).expect("add");
                    }
                }
                let totals = grid.finish().totals();
                // Sums of at most a few thousand f64 terms in another order: equal to far
                // better than 1e-12; the error's `m2 - f^2 / n` may lose a few more digits.
                let close = |a: f64, b: f64, rel: f64| (a - b).abs() <= rel * a.abs().max(b.abs()).max(1e-300);
                prop_assert!(close(flux[d].0, own, 1e-12), "{} on {}: {} W, the rays' hits {} W", text, name, flux[d].0, own);
                prop_assert!(close(flux[d].1, totals.flux_std_error_w, 1e-9), "{} on {}: error {} W, the grid's {} W", text, name, flux[d].1, totals.flux_std_error_w);
            }
        }
    }
}
