//! Compiled plans against the reference evaluator, on random maps and random criteria,
//! with filter pushdown on and off, with 1 and 2 partitions, per-ray evaluator and joins, on
//! maps with and without the path index (format 1.3), with parts over its cap, and with
//! parts indexed and parts not (as after appending to a map of an earlier format).

mod common;

use proptest::prelude::*;
use raymap_sql::criteria::reference;
use raymap_sql::{CriterionPlan, QueryOptions, Selector};

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn compiled_plans_select_what_the_reference_selects(
        rays in common::rays(300),
        chunk in prop::sample::select(vec![16u32, 50, 1000]),
        criteria in prop::collection::vec(common::criterion(), 6),
        gaps in any::<bool>(),
        index in 0..4u8,
    ) {
        // Ids with gaps too (as after a damaged part is left out): the evaluator's merge of
        // rows and rays must not rely on consecutive ids.
        let mut rays = rays;
        if gaps {
            for r in &mut rays {
                r.id = 3 * r.id + r.id % 2;
            }
        }
        let dir = tempfile::tempdir().expect("tempdir");
        // No index; every path indexed; a cap of 3 paths a part (most rays past it); even
        // parts indexed with a cap of 4, odd parts without a table.
        let cap = move |part: u32| match index {
            0 => None,
            1 => Some(1000),
            2 => Some(3),
            _ => part.is_multiple_of(2).then_some(4),
        };
        let map = common::write_indexed_map(dir.path(), &rays, chunk, 2, cap);
        prop_assert_eq!(map.parts().iter().any(|p| p.paths.is_some()), index != 0);
        let mut selectors = Vec::new();
        for plan in [CriterionPlan::PerRay, CriterionPlan::Joins] {
            for (partitions, pushdown) in [(1, false), (2, true), (2, false), (1, true)] {
                let map = raymap_format::RayMap::open(map.root()).expect("open");
                // The indexed walk even where most rays are past the cap (the default
                // counts segments there).
                let path_index_always = pushdown;
                selectors.push(Selector::new(map, QueryOptions { partitions, pushdown, plan, path_index_always, ..QueryOptions::default() }).expect("selector"));
            }
        }
        for partitions in [1, 2] {
            let map = raymap_format::RayMap::open(map.root()).expect("open");
            let options = QueryOptions { partitions, plan: CriterionPlan::PerRay, path_index: false, ..QueryOptions::default() };
            selectors.push(Selector::new(map, options).expect("selector"));
        }
        for text in &criteria {
            let node = match selectors[0].bind(text) {
                Ok(node) => node,
                // A random path expression may expand past the automaton's size.
                Err(e) if e.to_string().contains("at most 63 steps") => continue,
                Err(e) => panic!("bind {text}: {e}"),
            };
            let expected = reference::select(&map, &node).expect("reference");
            for s in &selectors {
                let got = s.select(&node, None).expect("select");
                prop_assert_eq!(&got, &expected, "criterion {}", text);
            }
            // The portable SQL (path index included, where the map has one), as text, parsed
            // and run by DataFusion: the same ids. A path expression has none where rays
            // lack a path key.
            match selectors[0].select_portable(&node, "postgres") {
                Ok(got) => prop_assert_eq!(&got, &expected, "portable SQL of {}", text),
                Err(e) => prop_assert!(
                    e.to_string().contains("path expression has portable SQL only"),
                    "portable SQL of {}: {}", text, e
                ),
            }
            for s in [&selectors[1], &selectors[5]] {
                prop_assert_eq!(s.count(&node, None).expect("count"), expected.len() as u64, "count of {}", text);
                // --limit: the first n selected ids.
                let n = expected.len() / 2 + 1;
                let got = s.select(&node, Some(n)).expect("select");
                prop_assert_eq!(&got[..], &expected[..n.min(expected.len())], "limit {} of {}", n, text);
            }
        }
    }
}

/// The `path(..)` text of a ray's own history, with the dictionary's names; with
/// `faces: false` the steps name objects only (any face).
fn path_of(
    dict: &raymap_format::SceneDictionary,
    ray: &raymap_format::RayRecord,
    faces: bool,
) -> String {
    let steps: Vec<(Vec<&str>, Option<&str>, Option<&str>)> = ray
        .vertices
        .iter()
        .map(|v| {
            let o = v.object.and_then(|o| dict.objects.get(usize::from(o)));
            let f = o.zip(v.face).and_then(|(o, f)| o.faces.get(usize::from(f)));
            (
                raymap_format::event_names(v.events),
                o.map(|o| o.name.as_str()),
                f.filter(|_| faces).map(|f| f.name.as_str()),
            )
        })
        .collect();
    raymap_sql::criteria::path_text(&steps)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]

    /// Every ray's own path selects it, and the compiled plan agrees with the reference on
    /// paths, their negation and their combination with other predicates.
    #[test]
    fn path_criteria_select_exactly_their_rays(
        rays in common::rays(200),
        picks in prop::collection::vec(any::<prop::sample::Index>(), 4),
    ) {
        // Near misses: a copy of each picked ray with one more event at one vertex, which
        // its path must not select.
        let mut rays = rays;
        let mut twins = Vec::new();
        for (i, pick) in picks.iter().enumerate() {
            let mut twin = pick.get(&rays).clone();
            let k = i % twin.vertices.len();
            let extra = [raymap_format::Event::Dispersion, raymap_format::Event::SpecularReflection, raymap_format::Event::DiffuseReflection]
                .into_iter()
                .map(|e| e.bit())
                .find(|b| twin.vertices[k].events & b == 0)
                .expect("a free bit");
            twin.vertices[k].events |= extra;
            twin.id = (rays.len() + twins.len()) as u64;
            twins.push((pick.index(rays.len()), twin));
        }
        rays.extend(twins.iter().map(|t| t.1.clone()));
        let dir = tempfile::tempdir().expect("tempdir");
        let map = common::write_map(dir.path(), &rays, 50, 2);
        let selectors: Vec<Selector> = [CriterionPlan::PerRay, CriterionPlan::Joins]
            .into_iter()
            .map(|plan| Selector::new(raymap_format::RayMap::open(map.root()).expect("open"), QueryOptions { plan, ..QueryOptions::default() }).expect("selector"))
            .collect();
        let dict = &map.manifest().scene;
        for (original, twin) in &twins {
            let ray = &rays[*original];
            for text in [
                path_of(dict, ray, true),
                path_of(dict, ray, false),
                format!("not {}", path_of(dict, ray, true)),
                format!("{} or detected(sensor)", path_of(dict, ray, true)),
            ] {
                let node = selectors[0].bind(&text).expect("bind");
                let expected = reference::select(&map, &node).expect("reference");
                let got = selectors[1].select(&node, None).expect("select");
                prop_assert_eq!(&got, &expected, "criterion {} (joins)", text);
                let got = selectors[0].select(&node, None).expect("select");
                prop_assert_eq!(&got, &expected, "criterion {}", text);
                if !text.starts_with("not") {
                    prop_assert!(got.contains(&ray.id), "{} does not select its ray {}", text, ray.id);
                }
                if text.starts_with("path") && !text.contains(" or ") {
                    prop_assert!(!got.contains(&twin.id), "{} selects the near miss {}", text, twin.id);
                }
            }
        }
    }
}

/// The path expression of `docs/criteria.md` in JSON is the text example, and both forms
/// read back to themselves.
#[test]
fn the_documented_path_expression_is_the_same_in_text_and_json() {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/criteria.md"))
        .expect("docs/criteria.md");
    let after = doc
        .split("A path expression in JSON, the two-bounce ghost:")
        .nth(1)
        .expect("the JSON example's heading");
    let json = after
        .split("```json")
        .nth(1)
        .and_then(|b| b.split("```").next())
        .expect("a json block");
    let text =
        "path(emitted, any*, specular(lens*), any*, specular(lens*), any*, detected(sensor))";
    let from_text = raymap_sql::parse(text).expect("text");
    let from_json = raymap_sql::criteria::Criterion::from_json(json).expect("json");
    assert!(
        matches!(from_text, raymap_sql::Criterion::Pattern(_)),
        "{from_text:?}"
    );
    assert_eq!(from_text.to_json(), from_json.to_json());
    let again =
        raymap_sql::criteria::Criterion::from_json(&from_text.to_json()).expect("round trip");
    assert_eq!(again.to_json(), from_text.to_json());
    // An exact path stays exact.
    let exact = raymap_sql::parse(
        "path(emitted, refraction(lens1.front), refraction+dispersion(lens1.back), left)",
    )
    .expect("exact");
    assert!(matches!(exact, raymap_sql::Criterion::Path(_)), "{exact:?}");
}

/// Path expressions the random test once found misparsed: a name pattern that starts with
/// `*`, an alternation after an `a+b` step, and `any` after an event set's `|`.
#[test]
fn path_expressions_that_once_failed_to_parse() {
    for text in [
        "path((dispersion|bulk_absorbed(lens), (any(*.outer))*, absorbed(surface mirror))+)",
        "path((absorbed+detected | path_limit|absorbed)+)",
        "path((roulette_survived|diffuse | any(gu*))*)",
    ] {
        let c = raymap_sql::parse(text).unwrap_or_else(|e| panic!("{text}: {e}"));
        assert!(
            matches!(c, raymap_sql::Criterion::Pattern(_)),
            "{text}: {c:?}"
        );
    }
    let e = raymap_sql::parse("path(specular|diffuse+tir)").expect_err("mixed | and +");
    assert!(e.to_string().contains("not both"), "{e}");
}
