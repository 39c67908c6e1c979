//! The malformed-scene corpus: one test per class of mistake, each asserting the message and
//! its `FILE:LINE:COLUMN`, no panic, and nothing written.

mod common;

use common::{example, raymap, text};

/// Trace `scene` (the text of `bad.toml`) and expect exit 1 with `at` and `what` in the message.
fn rejected(scene: &str, at: &str, what: &str) {
    let dir = tempfile::tempdir().expect("tmp");
    let path = dir.path().join("bad.toml");
    std::fs::write(&path, scene).expect("write");
    let out = dir.path().join("out.raymap");
    let o = raymap(&[
        "trace",
        path.to_str().expect("utf8"),
        "-o",
        out.to_str().expect("utf8"),
        "--rays",
        "1000",
    ]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(1), "{t}");
    assert!(
        t.contains(at) && t.contains(what),
        "expected `{at}` and `{what}` in: {t}"
    );
    assert!(!t.contains("panicked"), "{t}");
    assert!(!out.exists(), "a rejected scene writes nothing");
}

/// The prism example with one text replaced (which must occur in it).
fn prism_with(from: &str, to: &str) -> String {
    let s = std::fs::read_to_string(example("prism.toml")).expect("prism example");
    assert!(s.contains(from), "the prism example has `{from}`");
    s.replacen(from, to, 1)
}

macro_rules! bad_scene {
    ($($name:ident: $scene:expr, $at:expr, $what:expr;)*) => {
        $(#[test] fn $name() { rejected(&$scene, $at, $what); })*
    };
}

bad_scene! {
    toml_syntax: "[simulation\n", "bad.toml:1:12", "unclosed table";
    unknown_key: "name = \"x\"\nrays = 5\n", "bad.toml:2:1", "unknown field `rays`";
    unknown_glass_with_suggestion: "[[media]]\nname = \"g\"\nglass = \"N-BK8\"\n", "bad.toml:3:9", "did you mean `N-BK7`";
    unknown_medium_reference: "[[objects]]\nname = \"o\"\nshape = \"sphere\"\nradius = 1.0\nmedium = \"glas\"\n[[media]]\nname = \"glass\"\nn = 1.5\n", "bad.toml:5:10", "did you mean `glass`";
    nan_radius: "[[objects]]\nname = \"o\"\nshape = \"sphere\"\nradius = nan\n", "bad.toml:4:10", "positive finite";
    wrong_unit: prism_with("unit = \"mm\"", "unit = \"inch\""), "bad.toml:4:8", "unit `inch` is not supported; scenes are in `mm`";
    missing_mesh: "name = \"m\"\n[[objects]]\nname = \"o\"\nshape = \"mesh\"\nfile = \"nothere.obj\"\n", "bad.toml:5:8", "nothere.obj not found";
    lens_wider_than_its_sphere: "[[objects]]\nname = \"o\"\nshape = \"lens\"\nr1 = 5.0\nr2 = -5.0\nthickness = 1.0\ndiameter = 16.0\n", "bad.toml:4:6", "radius 5 mm is not larger than the semi-diameter 8 mm";
    lens_of_zero_thickness: "[[objects]]\nname = \"o\"\nshape = \"lens\"\nr1 = 5.0\nr2 = -5.0\nthickness = 0.0\ndiameter = 4.0\n", "bad.toml:6:13", "`thickness` must be a positive finite number, not 0";
    flat_box: "[[objects]]\nname = \"o\"\nshape = \"box\"\nsize = [1.0, 0.0, 1.0]\n", "bad.toml:4:8", "`size` must be 3 positive numbers";
    duplicate_object_name: "[[objects]]\nname = \"o\"\nshape = \"box\"\nsize = [1.0, 1.0, 1.0]\n[[objects]]\nname = \"o\"\nshape = \"sphere\"\nradius = 1.0\n", "bad.toml:6:8", "two objects are named `o`";
    negative_power: prism_with("power_w = 1.0", "power_w = -1.0"), "bad.toml:27:11", "power_w must be a positive number of watts, not -1";
    zero_detector_cells: prism_with("resolution = [120, 40]", "resolution = [0, 40]"), "bad.toml:36:14", "resolution must be 1..=65535 cells each way";
    zero_direction: prism_with("direction = [0.943660, 0.330913, 0.0]", "direction = [0.0, 0.0, 0.0]"), "bad.toml:24:13", "direction must not be the zero vector";
    empty_source_selection: prism_with("[simulation]", "[simulation]\nsources = []"), "bad.toml", "the simulation selects no light source";
}
