//! Compiled plans against the reference evaluator, on random maps and random criteria,
//! with filter pushdown on and off and with 1 and 2 partitions.

mod common;

use proptest::prelude::*;
use raymap_sql::criteria::reference;
use raymap_sql::{QueryOptions, Selector};

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn compiled_plans_select_what_the_reference_selects(
        rays in common::rays(300),
        chunk in prop::sample::select(vec![16u32, 50, 1000]),
        criteria in prop::collection::vec(common::criterion(), 6),
    ) {
        let dir = tempfile::tempdir().expect("tempdir");
        let map = common::write_map(dir.path(), &rays, chunk, 2);
        let mut selectors = Vec::new();
        for (partitions, pushdown) in [(1, false), (2, true), (2, false), (1, true)] {
            let map = raymap_format::RayMap::open(map.root()).expect("open");
            selectors.push(Selector::new(map, QueryOptions { partitions, pushdown, ..QueryOptions::default() }).expect("selector"));
        }
        for text in &criteria {
            let node = selectors[0].bind(text).expect("bind");
            let expected = reference::select(&map, &node).expect("reference");
            for s in &selectors {
                let got = s.select(&node, None).expect("select");
                prop_assert_eq!(&got, &expected, "criterion {}", text);
            }
            // --limit: the first n selected ids.
            let n = expected.len() / 2 + 1;
            let got = selectors[1].select(&node, Some(n)).expect("select");
            prop_assert_eq!(&got[..], &expected[..n.min(expected.len())], "limit {} of {}", n, text);
        }
    }
}
