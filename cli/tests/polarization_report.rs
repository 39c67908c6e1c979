//! `raymap report --scene`: the ray traced again from its scene shows its polarization state
//! on each segment, which the map does not store (issue 31).

mod common;

use common::{raymap, text};

const SCENE: &str = r#"
[[surfaces]]
name = "pol45"
kind = "polarizer"
axis = [1.0, 1.0, 0.0]
[[objects]]
name = "p"
shape = "disc"
radius = 10.0
position = [0.0, 0.0, 10.0]
surface = "pol45"
[[sources]]
name = "beam"
kind = "beam"
position = [0.0, 0.0, 0.0]
direction = [0.0, 0.0, 1.0]
radius = 2.0
power_w = 1.0
polarization = { kind = "linear", azimuth_deg = 0.0 }
[simulation]
colour = "rgb"
rays = 40
"#;

#[test]
fn report_shows_the_state_after_each_vertex_from_the_scene() {
    let dir = tempfile::tempdir().expect("tmp");
    let scene = dir.path().join("s.toml");
    std::fs::write(&scene, SCENE).expect("write");
    let map = dir.path().join("m.raymap");
    let s = scene.to_str().expect("utf8");
    let m = map.to_str().expect("utf8");
    let o = raymap(&["trace", s, "-o", m]);
    assert!(o.status.success(), "{}", text(&o));
    // Every ray starts linear along x; one that passes the polarizer leaves along its axis,
    // one that is absorbed ends there.
    let (mut passed, mut absorbed) = (0, 0);
    for id in 0..40 {
        let o = raymap(&["report", m, &id.to_string(), "--scene", s, "--json"]);
        assert!(o.status.success(), "{}", text(&o));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
        let states = v["polarization"].as_array().expect("states");
        assert_eq!(
            states.len(),
            v["vertices"].as_array().expect("vertices").len()
        );
        let az = |i: usize| states[i]["azimuth_deg"].as_f64().expect("azimuth");
        assert!(az(0).abs() < 1e-9, "{v}");
        if states.len() == 3 {
            assert!((az(1) - 45.0).abs() < 1e-9, "{v}");
            assert!(states[1]["ellipticity_deg"].as_f64().expect("chi").abs() < 1e-9);
            passed += 1;
        } else {
            absorbed += 1;
        }
    }
    assert!(passed > 5 && absorbed > 5, "{passed} {absorbed}");
    // The text report prints the same.
    let o = raymap(&["report", m, "0", "--scene", s]);
    assert!(
        text(&o).contains("polarization after each vertex"),
        "{}",
        text(&o)
    );
    // Another scene is refused, by name.
    std::fs::write(&scene, SCENE.replace("radius = 10.0", "radius = 11.0")).expect("write");
    let o = raymap(&["report", m, "0", "--scene", s]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(
        text(&o).contains("not the scene this map was traced from"),
        "{}",
        text(&o)
    );
}
