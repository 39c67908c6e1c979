//! The criterion parser and binder on mutated and random input: an error or a tree, never a
//! panic. Every run tries `CASES` inputs of each kind.

mod common;

use proptest::prelude::*;

const CASES: u32 = 2000;

fn check(input: &str) {
    let dict = common::dictionary();
    if let Ok(c) = raymap_sql::parse_any(input) {
        let _ = c.bind(&dict, input);
        // The JSON form of anything that parses reads back to the same tree.
        let back = raymap_sql::Criterion::from_json(&c.to_json()).expect("own JSON");
        assert_eq!(back.to_json(), c.to_json());
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: CASES, ..ProptestConfig::default() })]

    /// Valid criteria with bytes replaced, inserted or cut.
    #[test]
    fn mutated_criteria(text in common::criterion(), edits in prop::collection::vec((any::<prop::sample::Index>(), 0u8..3, prop::sample::select(b"()|,.#=<>!\"' az09-_".to_vec())), 1..4)) {
        let mut bytes = text.into_bytes();
        for (at, kind, b) in edits {
            if bytes.is_empty() {
                break;
            }
            let i = at.index(bytes.len());
            match kind {
                0 => bytes[i] = b,
                1 => bytes.insert(i, b),
                _ => { bytes.truncate(i); }
            }
        }
        check(&String::from_utf8_lossy(&bytes));
    }

    /// Arbitrary text, multi-byte characters included.
    #[test]
    fn random_text(text in "\\PC{0,60}") {
        check(&text);
    }

    /// JSON-ish input.
    #[test]
    fn random_json(text in "\\{[\"a-z:,\\[\\]{} 0-9.-]{0,60}") {
        check(&text);
    }
}
