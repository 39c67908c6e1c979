//! `raymap import`: published Zemax lens files traced by raymap and by rayoptics (an
//! independent tool that reads the same files, from PyPI through `.ci/deps`): the real-ray
//! axis crossings within what f32 positions allow and the paraxial focus, per wavelength
//! (`tests/accuracy/rayoptics_compare.py` does the comparing). And bad lens files.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::{raymap, text};

fn lens(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples/lenses")
        .join(name)
}

/// `raymap import LENS -o SCENE` with more arguments.
fn import(lens: &Path, scene: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec![
        "import",
        lens.to_str().expect("utf8"),
        "-o",
        scene.to_str().expect("utf8"),
    ];
    args.extend_from_slice(extra);
    raymap(&args)
}

/// The lens file with glass names replaced, in UTF-8, for both tools.
fn patched(src: &Path, dir: &Path, swaps: &[(&str, &str)]) -> PathBuf {
    let bytes = std::fs::read(src).expect("lens file");
    let mut t = raymap_engine::glass::decode_text(src, &bytes).expect("decodes");
    for (from, to) in swaps {
        t = t.replace(&format!("GLAS {from} "), &format!("GLAS {to} "));
        t = t.replace(&format!("GLAS {from}\r"), &format!("GLAS {to}\r"));
    }
    let out = dir.join(src.file_name().expect("name"));
    std::fs::write(&out, t).expect("write");
    out
}

fn compare(name: &str, swaps: &[(&str, &str)]) -> String {
    let ok = Command::new("python3")
        .args(["-c", "import rayoptics, pyarrow"])
        .status()
        .is_ok_and(|s| s.success());
    assert!(
        ok,
        "python3 cannot import rayoptics and pyarrow: run the README's test command (`.ci/deps` installs them)"
    );
    let dir = tempfile::tempdir().expect("tmp");
    let zmx = patched(&lens(name), dir.path(), swaps);
    let scene = dir.path().join("scene.toml");
    let map = dir.path().join("map.raymap");
    let rays = dir.path().join("rays.parquet");
    let p = |p: &Path| p.to_str().expect("utf8").to_string();
    let o = import(&zmx, &scene, &[]);
    assert!(o.status.success(), "{}", text(&o));
    let o = raymap(&["trace", &p(&scene), "-o", &p(&map), "--rays", "20000"]);
    assert!(o.status.success(), "{}", text(&o));
    let o = raymap(&[
        "export",
        &p(&map),
        "--where",
        "detected(image) and not specular|tir|diffuse",
        "-o",
        &p(&rays),
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let script =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/accuracy/rayoptics_compare.py");
    let o = Command::new("python3")
        .args([p(&script), p(&zmx), p(&rays)])
        .output()
        .expect("python3");
    let out = text(&o);
    assert!(o.status.success(), "{name}: {out}");
    assert!(out.contains("\"failures\": []"), "{out}");
    out
}

#[test]
fn an_aspheric_singlet_focuses_as_rayoptics_traces_it() {
    let out = compare("ACL3026U.zmx", &[("B270", "N-K5")]);
    assert!(out.contains("\"rays\": 300"), "{out}");
}

#[test]
fn a_cemented_achromat_pair_focuses_as_rayoptics_traces_it() {
    let out = compare("edmund-55278-achromat-pair.zmx", &[("BK7", "N-BK7")]);
    // Three wavelengths, each compared.
    assert_eq!(out.matches("\"wavelength_nm\"").count(), 3, "{out}");
}

#[test]
fn a_patent_double_gauss_focuses_as_rayoptics_traces_it() {
    // Its aperture stop is in air: a black disc with a hole of the stop's semi-diameter, and
    // the rays compared are those within the entrance pupil, which pass it.
    let out = compare("us583336-double-gauss.zmx", &[]);
    assert_eq!(out.matches("\"wavelength_nm\"").count(), 3, "{out}");
    let dir = tempfile::tempdir().expect("tmp");
    let scene = dir.path().join("dg.toml");
    let src = lens("us583336-double-gauss.zmx");
    let o = import(&src, &scene, &[]);
    assert!(o.status.success(), "{}", text(&o));
    let t = std::fs::read_to_string(&scene).expect("scene");
    assert!(
        t.contains("name = \"stop\"\nshape = \"disc\"")
            && t.contains("hole_radius = 4.215000499256"),
        "{t}"
    );
}

#[test]
fn utf16_files_and_glass_replacements_import() {
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("a.toml");
    let src = lens("edmund-55278-achromat-pair.zmx");
    let o = import(&src, &out, &[]);
    assert!(!o.status.success());
    let t = text(&o);
    assert!(
        t.contains(":49: unknown glass `BK7`") && t.contains("--glass BK7="),
        "{t}"
    );
    assert!(!out.exists(), "nothing written on error");
    let o = import(&src, &out, &["--glass", "BK7=N-BK7", "--housing"]);
    assert!(o.status.success(), "{}", text(&o));
    let scene = std::fs::read_to_string(&out).expect("scene");
    assert_eq!(scene.matches("shape = \"lens\"").count(), 4, "{scene}");
    assert!(scene.contains("name = \"housing\"") && scene.contains("edge = \"black_paint\""));
    // Unknown keywords are notes with their line, or with --strict the error.
    assert!(
        text(&o).contains("line 2: keyword DBDT not understood; ignored"),
        "{}",
        text(&o)
    );
    let strict = dir.path().join("strict.toml");
    let o = import(&src, &strict, &["--glass", "BK7=N-BK7", "--strict"]);
    assert!(
        !o.status.success()
            && text(&o).contains(
                "edmund-55278-achromat-pair.zmx:2: keyword DBDT not understood (--strict)"
            ),
        "{}",
        text(&o)
    );
    assert!(!strict.exists());
    // A second import refuses to overwrite.
    let o = import(&src, &out, &["--glass", "BK7=N-BK7"]);
    assert!(
        !o.status.success() && text(&o).contains("exists"),
        "{}",
        text(&o)
    );
}

#[test]
fn bad_lens_files_name_their_line() {
    let dir = tempfile::tempdir().expect("tmp");
    let good = std::fs::read_to_string(lens("us583336-double-gauss.zmx")).expect("lens");
    let run = |name: &str, text_of: &str| {
        let f = dir.path().join(name);
        std::fs::write(&f, text_of).expect("write");
        let out = dir.path().join(format!("{name}.toml"));
        let o = import(&f, &out, &[]);
        assert!(!o.status.success(), "{name} imported");
        assert!(!out.exists());
        text(&o)
    };
    // Truncated in the middle of the surfaces.
    let cut = &good[..good.find("SURF 3").expect("surf 3")];
    let t = run("cut.zmx", cut);
    assert!(t.contains("cut.zmx:82:") && t.contains("truncated?"), "{t}");
    // An unknown surface type.
    let t = run(
        "type.zmx",
        &good.replacen("TYPE STANDARD", "TYPE GRID_SAG", 3),
    );
    assert!(t.contains("GRID_SAG") && t.contains("type.zmx:"), "{t}");
    // An edge thinner than zero: a thin element made very wide.
    let t = run("edge.zmx", &good.replacen("DIAM 6.3 1", "DIAM 7.9 1", 1));
    assert!(
        t.contains("edge.zmx:75: surfaces 2-3") && t.contains("thinner than zero"),
        "{t}"
    );
    // A number that is not one.
    let t = run("num.zmx", &good.replacen("DISZ ", "DISZ x", 2));
    assert!(t.contains("is not a number"), "{t}");
}

/// The stray-light example (`examples/achromat-pair.toml`) is what `raymap import` writes
/// from its lens file now, and its strongest ghost is the two-bounce path between the
/// doublets' facing surfaces that the README shows.
#[test]
fn the_stray_light_example_is_the_imported_lens_and_shows_its_ghost() {
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("achromat-pair.toml");
    let src = lens("edmund-55278-achromat-pair.zmx");
    let o = import(
        &src,
        &out,
        &["--glass", "BK7=N-BK7", "--housing", "--detector-size", "10"],
    );
    assert!(o.status.success(), "{}", text(&o));
    let committed = common::example("achromat-pair.toml");
    assert_eq!(
        std::fs::read_to_string(&out).expect("imported"),
        std::fs::read_to_string(&committed).expect("committed"),
        "examples/achromat-pair.toml differs from what raymap import writes now"
    );
    let map = dir.path().join("pair.raymap");
    let o = raymap(&[
        "trace",
        committed.to_str().expect("utf8"),
        "-o",
        map.to_str().expect("utf8"),
        "--rays",
        "100000",
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let o = raymap(&["paths", map.to_str().expect("utf8"), "--top", "2", "--json"]);
    assert!(o.status.success(), "{}", text(&o));
    let paths: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    let ghost = paths["paths"][1]["criterion"]
        .as_str()
        .expect("second path");
    assert_eq!(ghost.matches("specular(").count(), 2, "{ghost}");
    assert!(
        ghost.contains("specular(L3.front)") && ghost.contains("specular(L1.front)"),
        "{ghost}"
    );
}

/// Coordinate breaks (decentres and the three tilts) place the later surfaces where
/// rayoptics places them: the image vertex of a lens behind a break, in the object's frame
/// (rayoptics' global coordinates of the object surface, moved by the object distance, which
/// `raymap import` puts in front of the first surface).
#[test]
fn coordinate_breaks_agree_with_rayoptics() {
    let dir = tempfile::tempdir().expect("tmp");
    let zmx = dir.path().join("cb.zmx");
    let diam = |d: u32| format!("  DIAM {d} 0 0 0 1 \"\"\n");
    let lens_text = format!(
        "MODE SEQ\nUNIT MM X W X CM MR CPMM\nENPD 4\nWAVM 1 0.5875618 1\nXFLN 0\nYFLN 0\nSURF 0\n  TYPE STANDARD\n  DISZ 100\n{}SURF 1\n  TYPE COORDBRK\n  PARM 1 1.5\n  PARM 2 2\n  PARM 3 10\n  PARM 4 -5\n  PARM 5 30\n  DISZ 0\nSURF 2\n  TYPE STANDARD\n  CURV 0.02\n  DISZ 3\n  GLAS N-BK7\n{}SURF 3\n  TYPE STANDARD\n  CURV -0.02\n  DISZ 40\n{}SURF 4\n  TYPE STANDARD\n{}",
        diam(1),
        diam(5),
        diam(5),
        diam(1)
    );
    std::fs::write(&zmx, lens_text).expect("write");
    let scene = dir.path().join("cb.toml");
    let o = import(&zmx, &scene, &[]);
    assert!(o.status.success(), "{}", text(&o));
    let t = std::fs::read_to_string(&scene).expect("scene");
    let center = t
        .lines()
        .find_map(|l| l.strip_prefix("center = ["))
        .expect("detector centre");
    let ours: Vec<f64> = center
        .trim_end_matches(']')
        .split(',')
        .map(|x| x.trim().parse().expect("number"))
        .collect();
    let script = "import sys, pathlib, logging, warnings, numpy as np\nwarnings.filterwarnings('ignore'); logging.disable(logging.CRITICAL)\nfrom rayoptics.zemax.zmxread import read_lens_file\nopm, _ = read_lens_file(pathlib.Path(sys.argv[1]))\ntf = opm['seq_model'].compute_global_coords(0)\np = np.array(tf[4][1]) - np.array([0, 0, 100.0])\nprint(' '.join(repr(float(x)) for x in p))\n";
    let o = Command::new("python3")
        .args(["-c", script, zmx.to_str().expect("utf8")])
        .output()
        .expect("python3");
    assert!(o.status.success(), "rayoptics: {}", text(&o));
    let theirs: Vec<f64> = String::from_utf8_lossy(&o.stdout)
        .split_whitespace()
        .map(|x| x.parse().expect("number"))
        .collect();
    assert_eq!(theirs.len(), 3);
    for k in 0..3 {
        assert!(
            (ours[k] - theirs[k]).abs() < 1e-9,
            "image vertex: raymap {ours:?}, rayoptics {theirs:?}"
        );
    }
    // Not on the axis: the breaks moved it.
    assert!(ours[0].abs() > 1.0 && ours[1].abs() > 1.0, "{ours:?}");
}
