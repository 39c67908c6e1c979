//! Malformed criteria and SQL, one test per class of mistake: each message names the column
//! (with a caret) or the known tables and columns, and the close names; nothing panics.

mod common;

use common::{raymap, text, traced_lens};
use std::sync::OnceLock;

/// One small traced lens map shared by the tests of this binary.
fn map() -> &'static str {
    static MAP: OnceLock<(tempfile::TempDir, String)> = OnceLock::new();
    &MAP.get_or_init(|| {
        let dir = tempfile::tempdir().expect("tmp");
        let m = traced_lens(dir.path(), "500")
            .to_str()
            .expect("utf8")
            .to_string();
        (dir, m)
    })
    .1
}

fn rejected(args: &[&str], expected: &[&str]) {
    let mut all = vec![args[0], map()];
    all.extend_from_slice(&args[1..]);
    let o = raymap(&all);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(1), "{t}");
    for e in expected {
        assert!(t.contains(e), "expected `{e}` in: {t}");
    }
    assert!(!t.contains("panicked"), "{t}");
}

macro_rules! bad {
    ($($name:ident: [$($arg:expr),*] => [$($want:expr),*];)*) => {
        $(#[test] fn $name() { rejected(&[$($arg),*], &[$($want),*]); })*
    };
}

bad! {
    unknown_object: ["select", "crossed(lens4)"] => ["column 9", "unknown object `lens4`", "did you mean `lens1`", "known: lens1, lens2, lens3, housing"];
    unknown_face: ["select", "refraction(lens1.side)"] => ["column 18", "unknown face `side` of object `lens1`", "known: front, back, edge"];
    misspelt_event: ["select", "refractoin(lens1)"] => ["column 1", "did you mean `refraction`"];
    not_a_terminal_event: ["select", "ended(specular)"] => ["column 7", "unknown terminal event `specular`", "known: absorbed"];
    trailing_and: ["select", "tir and"] => ["column 8", "found the end"];
    count_not_a_number: ["select", "tir >= x"] => ["column 8", "expected a count, found `x`"];
    never_true_count: ["select", "tir < 0"] => ["column 5", "`< 0` is never true"];
    empty_count_range: ["select", "tir in 3..1"] => ["column 5", "count range 3..1 is empty"];
    unknown_region: ["select", "detected(sensor, circle(0.5, 0.5, 0.1))"] => ["column 18", "unknown region `circle`", "ellipse(cu, cv, ru, rv)"];
    negative_ellipse_radius: ["select", "detected(sensor, ellipse(0.5, 0.5, -0.1, 0.1))"] => ["column 18", "region: ellipse radii must be positive"];
    unclosed_quote: ["select", "crossed('lens1)"] => ["column 9", "unclosed quote"];
    stray_character: ["select", "tir & specular"] => ["column 5", "unexpected character `&`"];
    unknown_detector: ["select", "detected(eye)"] => ["column 10", "unknown detector `eye`", "known: sensor"];
    unknown_source: ["select", "source(lamp)"] => ["column 8", "unknown source `lamp`", "known: white_beam"];
    empty_path: ["select", "path()"] => ["column 6", "expected an event name"];
    bad_json: ["select", "{\"crossed\": {\"at\": {\"objekt\": \"lens1\"}}}"] => ["objekt"];
    sql_unknown_table: ["sql", "SELECT * FROM segmentz"] => ["table 'datafusion.public.segmentz' not found", "tables and columns:", "segments("];
    sql_unknown_column: ["sql", "SELECT nope FROM rays"] => ["No field named nope", "rays.ray_id"];
    sql_syntax: ["sql", "SELEC 1"] => ["found: SELEC at Line: 1, Column: 1"];
    sql_bad_criterion_inside: ["sql", "SELECT count(*) FROM select_rays('crossed(lens9)')"] => ["column 9", "unknown object `lens9`"];
}

/// DataFusion's message is printed once, not once per level of the error chain (issue 21).
#[test]
fn sql_error_is_printed_once() {
    let o = raymap(&["sql", map(), "SELECT nope FROM rays"]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(1), "{t}");
    assert_eq!(t.matches("No field named nope").count(), 1, "{t}");
    assert_eq!(
        t.lines().filter(|l| l.starts_with("error: ")).count(),
        1,
        "{t}"
    );
}

/// `select --count` runs a plan without the sort that listing ids needs (issue 21); the
/// count is the same.
#[test]
fn count_plans_no_sort() {
    for criterion in ["refraction(lens1) >= 2 and not tir", "detected(sensor)"] {
        let explain = |count: bool| {
            let mut args = vec!["select", map(), criterion, "--explain"];
            if count {
                args.push("--count");
            }
            let o = raymap(&args);
            assert!(o.status.success(), "{}", text(&o));
            String::from_utf8_lossy(&o.stdout).into_owned()
        };
        assert!(explain(false).contains("Sort"), "{}", explain(false));
        assert!(!explain(true).contains("Sort"), "{}", explain(true));
        let ids = raymap(&["select", map(), criterion]);
        let n = raymap(&["select", map(), criterion, "--count"]);
        assert_eq!(
            String::from_utf8_lossy(&ids.stdout)
                .lines()
                .count()
                .to_string(),
            String::from_utf8_lossy(&n.stdout).trim()
        );
    }
}
