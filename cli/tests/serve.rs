//! `raymap serve` against the command line, on the shipped lens example: every endpoint
//! answers what the command of the same name prints; bad requests get a 4xx with a clear
//! message and the server goes on serving; clients that go away, 50 requests at once, and a
//! map appended to while served.

mod common;

use common::server::{Server, f32s, u32s, u64s};
use common::{raymap, stdout_line, text, traced_lens};
use serde_json::{Value, json};
use std::path::Path;

const CRITERIA: &[&str] = &[
    "detected(sensor)",
    "refraction(lens1) >= 2 and not tir(lens2)",
    "path(emitted, any*, specular(lens*), any*, specular(lens*), any*, detected(sensor))",
    "detected(sensor, rect(0.4, 0.4, 0.6, 0.6))",
];

fn select_ids(map: &str, c: &str) -> Vec<u64> {
    stdout_line(&raymap(&["select", map, c]))
        .lines()
        .filter(|l| !l.is_empty())
        .map(|l| l.parse().expect("id"))
        .collect()
}

fn cli_json(args: &[&str]) -> Value {
    let o = raymap(args);
    assert!(o.status.success(), "{}", text(&o));
    serde_json::from_slice(&o.stdout).expect("JSON")
}

/// The final values of a streamed count, merged.
fn counted(s: &Server, body: Value) -> Value {
    let r = s.post("/api/count", &body);
    assert_eq!(r.status, 200, "{}", r.text());
    assert_eq!(r.header("content-type"), Some("application/x-ndjson"));
    let mut out = json!({});
    for line in r.lines() {
        assert!(line.get("error").is_none(), "{line}");
        for (k, v) in line.as_object().expect("object") {
            out[k] = v.clone();
        }
    }
    assert_eq!(out["done"], true, "the count ends with done: {out}");
    out
}

/// A count's flux line `n` against `raymap detector sensor --where c` on map `m`: from the
/// path flux tables where the index decides the criterion whole (summed path by path, so
/// equal but for the order of the sum), from the hits otherwise (a detector region).
fn flux_line_is_detector_wheres(n: &Value, m: &str, c: &str) {
    let det = cli_json(&["detector", m, "sensor", "--where", c, "--format", "json"]);
    let per_path = !c.starts_with("detected(sensor,");
    let (f, d) = (
        n["flux"][0]["flux_w"].as_f64().expect("flux"),
        det["totals"]["flux_w"].as_f64().expect("flux"),
    );
    assert!(
        (f - d).abs() <= 1e-12 * d.abs(),
        "{c}: {f} W, `detector --where` {d} W"
    );
    let from = if per_path { "path flux tables" } else { "hits" };
    assert_eq!(n["flux"][0]["from"], from, "{c}");
    assert_eq!(
        n["plan"].as_str().expect("plan").starts_with("path index"),
        per_path,
        "{c}: {}",
        n["plan"]
    );
}

#[test]
fn every_endpoint_answers_what_the_cli_prints() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "20000");
    let m = map.to_str().expect("utf8");
    let s = Server::start(&map);

    // The OpenAPI document lists every route the server has.
    let doc = s.get("/api/openapi.json");
    assert_eq!(doc.status, 200);
    let doc = doc.json();
    for (_, p) in raymap_serve::assets::ROUTES {
        let key = if p.ends_with('/') {
            format!("{p}{{id}}")
        } else {
            p.to_string()
        };
        assert!(doc["paths"].get(&key).is_some(), "{key} is not documented");
    }

    let maps = s.get("/api/maps").json();
    assert_eq!(maps["maps"], json!(["lens.raymap"]));
    let scene = s.get("/api/scene").json();
    let info = cli_json(&["info", m, "--json"]);
    assert_eq!(scene["rays_saved"], info["rays"], "{info}");
    assert_eq!(scene["detectors"][0]["name"], "sensor");

    // Geometry: every saved facet and two triangles per detector.
    let g = s.get("/api/geometry");
    assert_eq!(g.status, 200);
    let (meta, arrays) = g.wire();
    let facets = raymap_format::geometry::read_geometry(&map)
        .expect("geometry")
        .expect("saved");
    assert_eq!(meta["triangles"], facets.len() + 2);
    assert_eq!(f32s(&arrays["positions"]).len(), 9 * (facets.len() + 2));
    assert_eq!(
        f32s(&arrays["positions"])[..9],
        facets[0].corners.concat()[..]
    );

    for c in CRITERIA {
        // check: the same JSON form as `select --json`.
        let checked = s.post("/api/check", &json!({ "criterion": c }));
        assert_eq!(checked.status, 200, "{}", checked.text());
        let cli = cli_json(&["select", m, c, "--count", "--json"]);
        assert_eq!(checked.json()["criterion"], cli["criterion"], "{c}");
        // count: rays, first ids and the flux of `detector --where`.
        let n = counted(&s, json!({ "criterion": c, "ids": 25 }));
        assert_eq!(n["rays"], cli["selected"], "{c}");
        let ids = select_ids(m, c);
        assert_eq!(
            n["ids"],
            json!(ids.iter().take(25).collect::<Vec<_>>()),
            "{c}"
        );
        flux_line_is_detector_wheres(&n, m, c);
        let share = n["flux"][0]["share"].as_f64().expect("share");
        assert!((0.0..=1.0).contains(&share), "{share}");
    }
    // No criterion: every saved ray, all of the detector's flux.
    let all = counted(&s, json!({}));
    assert_eq!(all["rays"], info["rays"]);
    assert_eq!(all["flux"][0]["share"], 1.0);

    trajectories_are_the_maps_vertices(&s, m);
    reports_are_the_clis(&s, m);

    // The detector grid of a selection, as `detector --where`.
    for c in [None, Some(CRITERIA[1])] {
        let mut body = json!({ "name": "sensor", "regions": ["ellipse(0.5, 0.5, 0.2, 0.2)"] });
        let mut args = vec![
            "detector",
            m,
            "sensor",
            "--format",
            "json",
            "--region",
            "ellipse(0.5, 0.5, 0.2, 0.2)",
        ];
        if let Some(c) = c {
            body["criterion"] = json!(c);
            args.extend(["--where", c]);
        }
        let r = s.post("/api/detector", &body);
        assert_eq!(r.status, 200, "{}", r.text());
        assert_eq!(r.json(), cli_json(&args), "{c:?}");
    }

    // The path table, as `paths --json`.
    for c in [None, Some(CRITERIA[0])] {
        let mut body = json!({ "top": 15 });
        let mut args = vec!["paths", m, "--json", "--top", "15"];
        if let Some(c) = c {
            body["criterion"] = json!(c);
            args.extend(["--where", c]);
        }
        let r = s.post("/api/paths", &body);
        assert_eq!(r.status, 200, "{}", r.text());
        assert_eq!(r.json(), cli_json(&args), "{c:?}");
    }

    // SQL, as `sql --format json`, with the row cap.
    let q = "SELECT ray_id, count(*) AS n FROM segments GROUP BY ray_id ORDER BY ray_id LIMIT 40";
    let r = s.post("/api/sql", &json!({ "query": q, "limit": 30 }));
    assert_eq!(r.status, 200, "{}", r.text());
    let r = r.json();
    let cli = cli_json(&["sql", m, q, "--format", "json"]);
    assert_eq!(r["rows"], json!(cli.as_array().expect("rows")[..30]));
    assert_eq!(r["capped"], true);
    assert_eq!(r["columns"][1]["name"], "n");

    // Exports: the same bytes as `raymap export` writes.
    for (format, ext) in [("parquet", "parquet"), ("glb", "glb")] {
        let path = format!(
            "/api/export?format={format}&criterion=refraction%28lens1%29+%3E%3D+2&limit=300&colour_by=object"
        );
        let r = s.get(&path);
        assert_eq!(r.status, 200, "{}", r.text());
        assert!(
            r.header("content-disposition")
                .is_some_and(|d| d.contains(&format!("selection.{ext}")))
        );
        let out = dir.path().join(format!("cli.{ext}"));
        let o = raymap(&[
            "export",
            m,
            "-o",
            out.to_str().expect("utf8"),
            "--where",
            "refraction(lens1) >= 2",
            "--limit",
            "300",
            "--colour-by",
            "object",
        ]);
        assert!(o.status.success(), "{}", text(&o));
        assert!(
            std::fs::read(&out).expect("export") == r.body,
            "{format}: the download differs from `raymap export`"
        );
    }
    // A download by link carries the token in the query.
    let png = s.raw(
        "GET",
        &format!("/api/export?format=png&token={}", s.token),
        &[],
        None,
    );
    assert_eq!(png.status, 200, "{}", png.text());
    assert_eq!(&png.body[1..4], b"PNG");
}

/// Trajectories: the selected ids in order, each ray's vertices as the map holds them, and an
/// sample of the selection when it is larger than the limit.
fn trajectories_are_the_maps_vertices(s: &Server, m: &str) {
    // A common selection (whole chunks decoded) and the sparse ghost paths (only their
    // rows decoded).
    for c in [CRITERIA[2], CRITERIA[1]] {
        vertices_are_the_reports(s, m, c);
    }
    let c = CRITERIA[1];
    let ids = select_ids(m, c);
    // Sampled by whole chunks: 7 of the selection need the first chunk of the one run
    // only; its first selected rays by id. The header says so.
    let limit = 7;
    let r = s.post(
        "/api/trajectories",
        &json!({ "criterion": c, "limit": limit }),
    );
    let (meta, arrays) = r.wire();
    let scene = s.get("/api/scene").json();
    let chunk_rays = scene["runs"][0]["chunk_rays"].as_u64().expect("chunk_rays");
    let in_first: Vec<u64> = ids.iter().copied().filter(|&i| i < chunk_rays).collect();
    assert!(
        in_first.len() > limit,
        "a weak test: {} rays",
        in_first.len()
    );
    assert_eq!(u64s(&arrays["ray_id"]), in_first[..limit]);
    assert_eq!(meta["rays_shown"], limit);
    assert_eq!(meta["rays_selected"], ids.len());
    assert_eq!(meta["sample"]["chunks_read"], 1, "{meta}");
    assert_eq!(meta["sample"]["selected_in_chunks_read"], in_first.len());
    assert!(
        meta["sampling"]
            .as_str()
            .expect("sampling")
            .starts_with("a sample of whole chunks"),
        "{meta}"
    );
    // Every colour mode answers, with its legend.
    for mode in [
        "natural", "source", "event", "object", "flux", "ray", "flux_log", "vertices",
    ] {
        let r = s.post(
            "/api/trajectories",
            &json!({ "criterion": c, "limit": 50, "colour_by": mode }),
        );
        assert_eq!(r.status, 200, "{mode}: {}", r.text());
        let (meta, arrays) = r.wire();
        assert!(
            !meta["legend"].as_array().expect("legend").is_empty(),
            "{mode}"
        );
        assert!(arrays["colours"].iter().any(|&b| b != 0), "{mode}");
        colours_are_the_reports(m, mode, &arrays);
    }
}

/// The colour of every vertex of a trajectories answer (coloured `mode`) is what the ray's
/// own report gives it: the segment that starts there, as the painter colours a report's
/// segments, the last vertex its ray's last segment's colour.
fn colours_are_the_reports(
    m: &str,
    mode: &str,
    arrays: &std::collections::BTreeMap<String, Vec<u8>>,
) {
    use raymap_format::report::{RayReport, report};
    let map = raymap_format::RayMap::open(m).expect("open");
    let manifest = map.manifest();
    let by = raymap_view::ColourBy::parse(mode);
    let mut painter = by.map(|b| raymap_view::Painter::new(b, manifest));
    let ids = u64s(&arrays["ray_id"]);
    let first = u32s(&arrays["first_vertex"]);
    let colours = &arrays["colours"];
    let segment_colours = |painter: &mut Option<raymap_view::Painter<'_>>, r: &RayReport| {
        let nv = r.vertices.len();
        match (painter, mode) {
            (Some(p), _) => p.segment_colours(r),
            (None, "flux_log") => r.vertices[..nv.saturating_sub(1)]
                .iter()
                .map(|v| {
                    let rel = if r.flux_emitted_w > 0.0 {
                        f64::from(v.flux_w / r.flux_emitted_w)
                    } else {
                        0.0
                    };
                    let t = (rel.max(1e-4).log10() + 4.0) / 4.0;
                    raymap_view::inferno(0.1 + 0.9 * t)
                })
                .collect(),
            (None, "vertices") => vec![raymap_view::colour::category(nv); nv.saturating_sub(1)],
            (None, other) => panic!("no colouring {other}"),
        }
    };
    for (k, &id) in ids.iter().enumerate() {
        let r = report(&map, id).expect("read").expect("saved");
        let seg = segment_colours(&mut painter, &r);
        let (a, b) = (first[k] as usize, first[k + 1] as usize);
        assert_eq!(b - a, r.vertices.len(), "ray {id}");
        for v in 0..b - a {
            let want = seg
                .get(v)
                .or_else(|| seg.last())
                .copied()
                .unwrap_or([150, 150, 150]);
            let got = &colours[3 * (a + v)..3 * (a + v) + 3];
            assert_eq!(got, want, "{mode}: ray {id}, vertex {v}");
        }
    }
}

/// Every ray of the selection `c` (under the limit), each with the vertices `raymap report`
/// gives.
fn vertices_are_the_reports(s: &Server, m: &str, c: &str) {
    let ids = select_ids(m, c);
    assert!(!ids.is_empty(), "{c}");
    let r = s.post(
        "/api/trajectories",
        &json!({ "criterion": c, "limit": 20000, "colour_by": "event" }),
    );
    assert_eq!(r.status, 200, "{}", r.text());
    let (meta, arrays) = r.wire();
    assert_eq!(u64s(&arrays["ray_id"]), ids);
    assert_eq!(meta["rays_selected"], ids.len());
    assert_eq!(meta["rays_shown"], ids.len());
    let first = u32s(&arrays["first_vertex"]);
    let positions = f32s(&arrays["positions"]);
    assert_eq!(first.len(), ids.len() + 1);
    assert_eq!(*first.last().expect("end") as usize * 3, positions.len());
    assert_eq!(arrays["colours"].len(), positions.len());
    for k in [0, ids.len() / 3, ids.len() / 2, ids.len() - 1] {
        let report = cli_json(&["report", m, &ids[k].to_string(), "--json"]);
        let want: Vec<f32> = report["vertices"]
            .as_array()
            .expect("vertices")
            .iter()
            .flat_map(|v| {
                v["position"]
                    .as_array()
                    .expect("xyz")
                    .iter()
                    .map(|x| x.as_f64().expect("f") as f32)
                    .collect::<Vec<_>>()
            })
            .collect();
        let (a, b) = (first[k] as usize * 3, first[k + 1] as usize * 3);
        assert_eq!(positions[a..b], want[..], "ray {}", ids[k]);
    }
}

/// A ray's report is `raymap report`'s, JSON and text, plus optics that obey Snell's law.
fn reports_are_the_clis(s: &Server, m: &str) {
    let ids = select_ids(m, "refraction(lens1) >= 2 and detected(sensor)");
    let mut refractions = 0;
    for &id in ids.iter().take(5) {
        let r = s.get(&format!("/api/rays/{id}"));
        assert_eq!(r.status, 200, "{}", r.text());
        let mut r = r.json();
        let optics = r["optics"].take();
        let text_form = r["text"].take();
        let obj = r.as_object_mut().expect("object");
        obj.remove("optics");
        obj.remove("text");
        // Started without --scene: no states, and a note that says how to see them.
        let note = obj.remove("polarization_note").expect("polarization_note");
        assert!(note.as_str().expect("note").contains("--scene"), "{note}");
        assert_eq!(r, cli_json(&["report", m, &id.to_string(), "--json"]));
        let o = raymap(&["report", m, &id.to_string()]);
        assert_eq!(
            text_form.as_str().expect("text").trim_end(),
            String::from_utf8_lossy(&o.stdout).trim_end()
        );
        // Optical path length: sum of length times index, vertex by vertex.
        let vertices = r["vertices"].as_array().expect("vertices");
        let optics = optics.as_array().expect("optics");
        assert_eq!(optics.len(), vertices.len());
        let mut opl = 0.0;
        for (k, v) in vertices.iter().enumerate() {
            if k > 0 {
                let seg = &vertices[k - 1]["segment"];
                opl += seg["length_mm"].as_f64().expect("l")
                    * seg["refractive_index"].as_f64().expect("n");
            }
            let got = optics[k]["optical_path_mm"].as_f64().expect("opl");
            assert!((got - opl).abs() <= 1e-9 * opl.max(1.0), "{got} {opl}");
            // Snell's law at each refraction: n1 sin(incidence) = n2 sin(refraction).
            let events = v["events"].as_array().expect("events");
            if events.iter().any(|e| e == "refraction") && k + 1 < vertices.len() {
                let n1 = optics[k]["index_before"].as_f64().expect("n1");
                let n2 = optics[k]["index_after"].as_f64().expect("n2");
                let i = optics[k]["incidence_deg"]
                    .as_f64()
                    .expect("aoi")
                    .to_radians();
                let d: Vec<f64> = v["segment"]["direction"]
                    .as_array()
                    .expect("d")
                    .iter()
                    .map(|x| x.as_f64().expect("f"))
                    .collect();
                let nrm: Vec<f64> = v["normal"]
                    .as_array()
                    .expect("normal")
                    .iter()
                    .map(|x| x.as_f64().expect("f"))
                    .collect();
                let len = nrm.iter().map(|x| x * x).sum::<f64>().sqrt();
                let cos_t = (d.iter().zip(&nrm).map(|(a, b)| a * b).sum::<f64>() / len).abs();
                let sin_t = (1.0 - cos_t * cos_t).max(0.0).sqrt();
                // Directions come from f32 positions: about 1e-4 relative.
                assert!(
                    (n1 * i.sin() - n2 * sin_t).abs() < 2e-3,
                    "ray {id} vertex {k}: {n1} sin {i} != {n2} sin t ({sin_t})"
                );
                refractions += 1;
            }
        }
    }
    assert!(refractions >= 5, "{refractions} refractions checked");
}

fn assert_error(r: &common::server::Reply, status: u16, words: &[&str]) {
    assert_eq!(r.status, status, "{}", r.text());
    let e = r.json();
    let msg = e["error"].as_str().expect("an error message");
    for w in words {
        assert!(msg.contains(w), "`{w}` not in: {msg}");
    }
}

#[test]
fn bad_requests_get_a_4xx_that_says_why_and_the_server_goes_on() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "3000");
    let m = map.to_str().expect("utf8");
    let s = Server::start(&map);
    let alive = || assert_eq!(s.get("/api/maps").status, 200, "still serving");

    // A malformed criterion: the column the CLI names.
    let bad = "refraction(lens1) >= ";
    let r = s.post("/api/check", &json!({ "criterion": bad }));
    assert_error(&r, 400, &["column"]);
    let cli = text(&raymap(&["select", m, bad]));
    let column = r.json()["column"].as_u64().expect("column");
    assert!(cli.contains(&format!("column {column}")), "{cli}");
    alive();
    // An unknown name, with the close ones.
    let r = s.post("/api/count", &json!({ "criterion": "crossed(lens7)" }));
    assert_error(&r, 400, &["lens7", "lens1"]);
    alive();
    let r = s.post("/api/sql", &json!({ "query": "SELECT nope FROM segments" }));
    assert_error(&r, 400, &["nope"]);
    let r = s.post("/api/sql", &json!({ "query": "SELEC 1" }));
    assert_error(&r, 400, &[]);
    alive();

    // Token, Host and Origin.
    let r = s.raw("GET", "/api/maps", &[], None);
    assert_error(&r, 401, &["token"]);
    let r = s.raw(
        "GET",
        "/api/maps",
        &[("Authorization", "Bearer 0123456789abcdef0123456789abcdef")],
        None,
    );
    assert_error(&r, 401, &["token"]);
    let auth = format!("Bearer {}", s.token);
    let r = s.raw(
        "GET",
        "/api/maps",
        &[("Authorization", &auth), ("Host", "evil.example:80")],
        None,
    );
    assert_error(&r, 403, &["Host"]);
    let r = s.raw(
        "GET",
        "/api/maps",
        &[("Authorization", &auth), ("Origin", "http://evil.example")],
        None,
    );
    assert_error(&r, 403, &["cross-origin"]);
    // The page's own origin is fine.
    let own = format!("http://{}", s.addr);
    let r = s.raw(
        "GET",
        "/api/maps",
        &[("Authorization", &auth), ("Origin", &own)],
        None,
    );
    assert_eq!(r.status, 200, "{}", r.text());
    alive();

    // Huge limits are capped, and say so.
    let r = s.post("/api/trajectories", &json!({ "limit": 1_000_000_000u64 }));
    assert_eq!(r.status, 200, "{}", r.text());
    let (meta, _) = r.wire();
    assert_eq!(meta["limit_capped"], true);
    assert!(meta["rays_shown"].as_u64().expect("n") <= 200_000);
    // And a limit of nothing draws nothing.
    for c in [None, Some(CRITERIA[0])] {
        let r = s.post("/api/trajectories", &json!({ "criterion": c, "limit": 0 }));
        assert_eq!(r.status, 200, "{}", r.text());
        assert_eq!(r.wire().0["rays_shown"], 0);
    }
    let n = counted(&s, json!({ "ids": 1_000_000_000u64, "flux": false }));
    assert_eq!(n["capped"], true);
    assert!(n["ids"].as_array().expect("ids").len() <= 10_000);
    let r = s.post(
        "/api/sql",
        &json!({ "query": "SELECT * FROM segments", "limit": 1_000_000_000u64 }),
    );
    assert_eq!(r.status, 200);
    assert_eq!(r.json()["rows"].as_array().expect("rows").len(), 10_000);
    alive();

    // Maps outside the served one.
    for name in [
        "../lens.raymap",
        "..",
        "/etc",
        "lens.raymap/../../x",
        "%2e%2e",
    ] {
        let r = s.get(&format!("/api/scene?map={name}"));
        assert!(
            r.status == 400 || r.status == 404,
            "{name}: {} {}",
            r.status,
            r.text()
        );
    }
    let r = s.get("/api/scene?map=other.raymap");
    assert_error(&r, 404, &["lens.raymap"]);
    let r = s.get("/api/../../etc/passwd");
    assert!(r.status == 404 || r.status == 400, "{}", r.status);
    alive();

    // Wrong endpoints, methods, bodies, ids and names.
    assert_error(&s.get("/api/nothing"), 404, &["openapi"]);
    let r = s.get("/api/count");
    assert_error(&r, 405, &["POST"]);
    assert_eq!(r.header("allow"), Some("POST"));
    assert_error(
        &s.call("POST", "/api/count", Some("{not json")),
        400,
        &["body"],
    );
    // Found by the fuzzer: serde fills a struct from an array of its fields.
    assert_error(
        &s.call("POST", "/api/paths", Some("[null, null]")),
        400,
        &["object"],
    );
    assert_error(
        &s.post(
            "/api/count",
            &json!({ "criterion": "detected(sensor)", "colour": 1 }),
        ),
        400,
        &["colour"],
    );
    assert_error(
        &s.call("POST", "/api/sql", Some(&"x".repeat(2 << 20))),
        413,
        &["bytes"],
    );
    assert_error(&s.get("/api/rays/99999999"), 404, &["not saved"]);
    assert_error(&s.get("/api/rays/minus-one"), 400, &["ray id"]);
    assert_error(
        &s.post("/api/detector", &json!({ "name": "snsor" })),
        400,
        &["snsor", "sensor"],
    );
    assert_error(
        &s.post("/api/trajectories", &json!({ "colour_by": "rainbow" })),
        400,
        &["rainbow", "flux_log"],
    );
    assert_error(&s.get("/api/export?format=exe"), 400, &["parquet"]);
    alive();

    // A port already taken: a clear error, and the first server goes on.
    let port = s.addr.port().to_string();
    let o = raymap(&["serve", m, "--port", &port]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(
        text(&o).contains(&format!("listening on 127.0.0.1:{port}")),
        "{}",
        text(&o)
    );
    alive();
}

/// A sample of a map of two runs (20,000 rays and 10,000 appended) reads each run's first
/// chunk only and takes each run's rays in proportion to its selected rays, within the
/// binomial error of estimating them from that chunk (issue 29).
#[test]
fn a_sample_of_two_runs_takes_each_in_proportion_from_few_chunks() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "20000");
    let m = map.to_str().expect("utf8");
    let lens = common::example("lens.toml");
    let o = raymap(&[
        "trace",
        lens.to_str().expect("utf8"),
        "-o",
        m,
        "--append",
        "--rays",
        "10000",
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let s = Server::start(&map);
    let scene = s.get("/api/scene").json();
    let chunk = scene["runs"][0]["chunk_rays"].as_u64().expect("chunk_rays");
    let second = scene["runs"][1]["first_ray_id"].as_u64().expect("first id");
    let c = "detected(sensor)";
    let ids = select_ids(m, c);
    let n0 = ids.iter().filter(|&&i| i < second).count() as f64;
    let n1 = ids.len() as f64 - n0;
    let limit = 300;
    let r = s.post(
        "/api/trajectories",
        &json!({ "criterion": c, "limit": limit }),
    );
    assert_eq!(r.status, 200, "{}", r.text());
    let (meta, arrays) = r.wire();
    let shown = u64s(&arrays["ray_id"]);
    assert_eq!(shown.len(), limit);
    assert_eq!(meta["sample"]["chunks_read"], 2, "{meta}");
    for id in &shown {
        assert!(ids.binary_search(id).is_ok(), "ray {id} is not selected");
        assert!(
            *id < chunk || (second..second + chunk).contains(id),
            "ray {id} is outside the runs' first chunks"
        );
    }
    // Run 0's share of the sample against its share of the selection: each run's selected
    // rays are estimated from one chunk of `chunk` rays (binomial), the share rounds to
    // whole rays.
    let k0 = shown.iter().filter(|&&i| i < second).count() as f64;
    let share = n0 / (n0 + n1);
    let rel_var = |n: f64, rays: f64| (1.0 - n / rays) / (chunk as f64 * n / rays);
    let sd = share * (1.0 - share) * (rel_var(n0, second as f64) + rel_var(n1, 10000.0)).sqrt();
    let got = k0 / limit as f64;
    assert!(
        (got - share).abs() <= 4.0 * sd + 1.0 / limit as f64,
        "run 0 has {share:.4} of the selection and {got:.4} of the sample (sd {sd:.4})"
    );
}

#[test]
fn clients_that_go_away_and_fifty_at_once_leave_the_server_serving_in_bounded_memory() {
    use std::io::{Read, Write};
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "20000");
    let s = Server::start(&map);
    // Disconnects in the middle of large answers: a big download, a count's stream.
    for body in [
        None,
        Some(json!({ "criterion": "not detected(sensor)", "ids": 10000 })),
    ] {
        for _ in 0..5 {
            let mut c = std::net::TcpStream::connect(s.addr).expect("connect");
            let req = match &body {
                None => format!(
                    "GET /api/export?format=glb&limit=100000 HTTP/1.1\r\nHost: {}\r\nAuthorization: Bearer {}\r\n\r\n",
                    s.addr, s.token
                ),
                Some(b) => format!(
                    "POST /api/count HTTP/1.1\r\nHost: {}\r\nAuthorization: Bearer {}\r\nContent-Length: {}\r\n\r\n{b}",
                    s.addr,
                    s.token,
                    b.to_string().len()
                ),
            };
            c.write_all(req.as_bytes()).expect("send");
            let mut some = [0u8; 64];
            let _ = c.read(&mut some);
            drop(c);
        }
    }
    assert_eq!(s.get("/api/maps").status, 200);

    // 50 requests at once: every one answered; the server's peak memory stays bounded
    // (slots let 4 work at a time; each answer is capped).
    let before = peak_rss_kib(s.pid());
    let ok = std::sync::atomic::AtomicUsize::new(0);
    std::thread::scope(|scope| {
        for i in 0..50 {
            let s = &s;
            let ok = &ok;
            scope.spawn(move || {
                let r = match i % 3 {
                    0 => s.post(
                        "/api/trajectories",
                        &json!({ "criterion": "detected(sensor)", "limit": 20000 }),
                    ),
                    1 => s.post(
                        "/api/count",
                        &json!({ "criterion": CRITERIA[2], "ids": 1000 }),
                    ),
                    _ => s.post("/api/paths", &json!({ "criterion": CRITERIA[1] })),
                };
                if r.status == 200 {
                    ok.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                }
            });
        }
    });
    assert_eq!(ok.into_inner(), 50);
    let after = peak_rss_kib(s.pid());
    eprintln!("server peak RSS: {before} KiB before, {after} KiB after 50 concurrent requests");
    // Measured (2 cores, 2026-12-16): 70 MB before, 197 MB after, so the four slots at work
    // cost about 125 MB; fifty answers built at once would need about twelve times that.
    assert!(
        after.saturating_sub(before) < 512 * 1024,
        "peak RSS grew from {before} KiB to {after} KiB for 50 requests on a 20,000-ray map: are the slots bounding the work?"
    );
    assert_eq!(s.get("/api/maps").status, 200);
}

fn peak_rss_kib(pid: u32) -> u64 {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).expect("proc status");
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmHWM:"))
        .and_then(|v| v.split_whitespace().next()?.parse().ok())
        .expect("VmHWM")
}

#[test]
fn maps_appended_to_or_added_while_served_are_picked_up() {
    let dir = tempfile::tempdir().expect("tmp");
    let maps = dir.path().join("maps");
    std::fs::create_dir(&maps).expect("mkdir");
    let map = traced_lens(&maps, "3000");
    let s = Server::start(&maps);
    assert_eq!(s.get("/api/maps").json()["maps"], json!(["lens.raymap"]));
    let n0 = counted(
        &s,
        json!({ "criterion": "detected(sensor)", "flux": false }),
    )["rays"]
        .clone();
    // The scene answer and the detector totals are kept while the map is unchanged...
    let scene0 = s.get("/api/scene").json();
    assert_eq!(s.get("/api/scene").json(), scene0);
    let c = "refraction(lens1) >= 2 and not tir(lens2)";
    let f0 = counted(&s, json!({ "criterion": c }))["flux"][0].clone();
    // Append a run: the next request sees it, and what was kept is made again.
    common::trace("lens.toml", &map, &["--rays", "2000", "--append"]);
    let all = counted(&s, json!({ "flux": false }));
    assert_eq!(all["rays"], 5000);
    let scene1 = s.get("/api/scene").json();
    assert_eq!(scene1["rays_saved"], 5000);
    let m = map.to_str().expect("utf8");
    let total =
        cli_json(&["detector", m, "sensor", "--format", "json"])["totals"]["flux_w"].clone();
    assert_eq!(scene1["detectors"][0]["flux_w"], total);
    assert_ne!(
        scene1["detectors"][0]["flux_w"],
        scene0["detectors"][0]["flux_w"]
    );
    let f1 = counted(&s, json!({ "criterion": c }))["flux"][0].clone();
    assert_eq!(f1["detector_flux_w"], total);
    assert_ne!(f1["flux_w"], f0["flux_w"]);
    let d =
        cli_json(&["detector", m, "sensor", "--where", c, "--format", "json"])["totals"]["flux_w"]
            .as_f64()
            .expect("flux");
    let f = f1["flux_w"].as_f64().expect("flux");
    assert!(
        (f - d).abs() <= 1e-12 * d,
        "{f} W, `detector --where` {d} W"
    );
    let n1 = counted(
        &s,
        json!({ "criterion": "detected(sensor)", "flux": false }),
    )["rays"]
        .clone();
    let cli: u64 = stdout_line(&raymap(&[
        "select",
        map.to_str().expect("utf8"),
        "detected(sensor)",
        "--count",
    ]))
    .parse()
    .expect("count");
    assert_eq!(n1, cli);
    assert!(n1.as_u64() > n0.as_u64());
    // A second map in the served directory.
    let second = maps.join("prism.raymap");
    common::trace("prism.toml", &second, &["--rays", "1000"]);
    assert_eq!(
        s.get("/api/maps").json()["maps"],
        json!(["lens.raymap", "prism.raymap"])
    );
    let p = counted(&s, json!({ "map": "prism.raymap", "flux": false }));
    assert_eq!(p["rays"], 1000);
    assert!(Path::new(&second).is_dir());
}

#[test]
fn on_every_address_ip_hosts_are_served_and_names_still_refused() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "1000");
    let s = Server::start_with(&map, &["--bind", "0.0.0.0"]);
    let port = s.addr.port();
    let auth = format!("Bearer {}", s.token);
    for host in [format!("127.0.0.1:{port}"), format!("localhost:{port}")] {
        let r = s.raw(
            "GET",
            "/api/maps",
            &[("Authorization", &auth), ("Host", &host)],
            None,
        );
        assert_eq!(r.status, 200, "{host}: {}", r.text());
    }
    // A name that a rebinding page would use, and another port.
    for host in [format!("evil.example:{port}"), "127.0.0.1:1".to_string()] {
        let r = s.raw(
            "GET",
            "/api/maps",
            &[("Authorization", &auth), ("Host", &host)],
            None,
        );
        assert_error(&r, 403, &["Host"]);
    }
}

#[test]
fn a_damaged_part_is_named_or_left_out_with_skip_damaged() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "40000");
    common::truncate_half(&map.join("segments/part-0000-000001.parquet"));
    let strict = Server::start(&map);
    let r = strict.post("/api/count", &json!({}));
    assert_eq!(r.status, 500, "{}", r.text());
    assert!(
        r.text().contains("part-0000-000001.parquet"),
        "{}",
        r.text()
    );
    assert_eq!(strict.get("/api/maps").status, 200);
    let lenient = Server::start_with(&map, &["--skip-damaged"]);
    let n = counted(&lenient, json!({ "flux": false }));
    assert_eq!(n["rays"], 32768);
}

#[test]
fn a_count_stops_when_its_client_goes_away() {
    use std::io::{BufRead, Write};
    let dir = tempfile::tempdir().expect("tmp");
    let map = dir.path().join("lens.raymap");
    common::trace(
        "lens.toml",
        &map,
        &["--rays", "2000000", "--save", "2000000"],
    );
    // A path expression counted over every segment row on one thread: about a second here,
    // with progress lines every 100 ms while it scans.
    let s = Server::start_with(&map, &["--no-index", "--threads", "1"]);
    let c = "path(emitted, any*, specular(lens*), any*, specular(lens*), any*, detected(sensor))";
    let body = json!({ "criterion": c, "flux": false }).to_string();
    let mut stream = std::net::TcpStream::connect(s.addr).expect("connect");
    stream
        .set_read_timeout(Some(std::time::Duration::from_secs(60)))
        .expect("timeout");
    write!(
        stream,
        "POST /api/count HTTP/1.1\r\nHost: {}\r\nAuthorization: Bearer {}\r\nConnection: close\r\nContent-Length: {}\r\n\r\n{body}",
        s.addr,
        s.token,
        body.len()
    )
    .expect("send");
    let mut r = std::io::BufReader::new(stream);
    let mut line = String::new();
    r.read_line(&mut line).expect("status line");
    assert!(line.starts_with("HTTP/1.1 200"), "{line}");
    let mut progress = false;
    line.clear();
    while r.read_line(&mut line).expect("read") > 0 {
        if line.contains("\"progress\"") {
            progress = true;
            break;
        }
        assert!(
            !line.contains("\"rays\""),
            "the count ended before any progress: {line}"
        );
        line.clear();
    }
    assert!(progress, "no progress line");
    drop(r);
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(20);
    while !s.log().contains("count stopped") && std::time::Instant::now() < deadline {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let log = s.log();
    assert!(log.contains("count stopped"), "the count ran on: {log}");
    // The same count, waited for, still answers, and it took longer than the stopped one ran.
    let n = counted(&s, json!({ "criterion": c, "flux": false }));
    let cli: u64 = stdout_line(&raymap(&[
        "select",
        map.to_str().expect("utf8"),
        c,
        "--count",
    ]))
    .parse()
    .expect("count");
    assert_eq!(n["rays"], cli);
    let stopped_at: f64 = log
        .split("count stopped after ")
        .nth(1)
        .and_then(|t| t.split(' ').next())
        .and_then(|t| t.parse().ok())
        .expect("the stop time");
    let whole = n["seconds"].as_f64().expect("seconds");
    eprintln!("stopped after {stopped_at} s; the whole count takes {whole} s");
    assert!(
        stopped_at < whole,
        "stopped after {stopped_at} s, the whole count takes {whole} s"
    );
}

/// On an importance-sampled map (the stray-light example: ghost sampling and scatter aimed at
/// the sensor) the viewer's flux line is the weighted sum of the selected rays' hits, which
/// the rays' unequal weights make differ from their count times a ray's flux, and equals
/// `detector --where`.
#[test]
fn the_flux_line_of_an_importance_sampled_map_sums_the_rays_weights() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = common::traced_stray(dir.path(), "100000");
    let m = map.to_str().expect("utf8");
    let s = Server::start(&map);
    for c in [
        "specular(lens3.back) and specular(lens1.front)",
        "diffuse(housing) or diffuse_transmission",
    ] {
        let n = counted(&s, json!({ "criterion": c }));
        let ids: std::collections::HashSet<u64> = select_ids(m, c).into_iter().collect();
        let (mut sum, mut weights) = (0.0f64, Vec::new());
        for r in raymap_format::RayMap::open(&map).expect("open").rays() {
            let r = r.expect("ray");
            if ids.contains(&r.id) {
                for h in &r.hits {
                    sum += f64::from(h.flux);
                    weights.push(f64::from(h.flux / r.flux_emitted));
                }
            }
        }
        let flux = n["flux"][0]["flux_w"].as_f64().expect("flux");
        assert!((flux - sum).abs() <= 1e-6 * sum, "{c}: {flux} vs {sum}");
        flux_line_is_detector_wheres(&n, m, c);
        // A count would not give this flux: the ghost's rays carry (R / q)^2 of theirs, the
        // scattered rays weights that differ by orders of magnitude.
        let unweighted: f64 = weights.len() as f64;
        let weighted: f64 = weights.iter().sum();
        let (lo, hi) = weights
            .iter()
            .fold((f64::MAX, 0.0f64), |(l, h), &w| (l.min(w), h.max(w)));
        eprintln!(
            "{c}: {} hits, weights {lo:.3e} .. {hi:.3e}, sum {weighted:.3e}",
            weights.len()
        );
        assert!(weights.len() > 10, "{c}: {} hits", weights.len());
        assert!(
            weighted < 0.1 * unweighted || hi > 100.0 * lo,
            "{c}: weights {lo} .. {hi}"
        );
    }
}

/// With the map's scene (`--scene`), a ray's report carries the polarization state after
/// each vertex that `raymap report --scene` prints; a map traced from none of the scenes
/// given gets a note that says so, and a scene file that does not load stops the server
/// before it serves, naming the file.
#[test]
fn with_its_scene_a_rays_report_shows_its_polarization() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "3000");
    let m = map.to_str().expect("utf8");
    let lens = common::example("lens.toml");
    let lens = lens.to_str().expect("utf8");
    let s = Server::start_with(&map, &["--scene", lens]);
    let ids = select_ids(m, "refraction(lens1) >= 2 and detected(sensor)");
    assert!(ids.len() >= 3, "{ids:?}");
    for &id in ids.iter().take(3) {
        let r = s.get(&format!("/api/rays/{id}"));
        assert_eq!(r.status, 200, "{}", r.text());
        let r = r.json();
        assert!(r.get("polarization_note").is_none(), "{r}");
        let cli = cli_json(&["report", m, &id.to_string(), "--json", "--scene", lens]);
        assert_eq!(r["polarization"], cli["polarization"], "ray {id}");
        let states = r["polarization"].as_array().expect("states");
        assert_eq!(states.len(), r["vertices"].as_array().expect("v").len());
        // Pure states: the normalized Stokes vector has length 1.
        for st in states {
            let v: Vec<f64> = st["stokes"]
                .as_array()
                .expect("stokes")
                .iter()
                .map(|x| x.as_f64().expect("f"))
                .collect();
            let len = v.iter().map(|x| x * x).sum::<f64>().sqrt();
            assert!((len - 1.0).abs() < 1e-9, "ray {id}: {st}");
        }
    }

    let prism = common::example("prism.toml");
    let other = Server::start_with(&map, &["--scene", prism.to_str().expect("utf8")]);
    let r = other.get(&format!("/api/rays/{}", ids[0])).json();
    assert!(r.get("polarization").is_none(), "{r}");
    let note = r["polarization_note"].as_str().expect("note");
    assert!(
        note.contains("prism.toml") && note.contains("none of the scenes"),
        "{note}"
    );

    let bad = dir.path().join("bad.toml");
    std::fs::write(&bad, "[simulation\n").expect("write");
    let o = raymap(&[
        "serve",
        m,
        "--port",
        "0",
        "--scene",
        bad.to_str().expect("utf8"),
    ]);
    assert!(!o.status.success());
    assert!(text(&o).contains("bad.toml"), "{}", text(&o));
}

#[test]
fn a_map_that_stores_its_states_shows_them_without_a_scene() {
    let dir = tempfile::tempdir().expect("tmp");
    let scene = common::lens_storing_states(dir.path());
    let map = dir.path().join("states.raymap");
    let m = map.to_str().expect("utf8");
    let o = raymap(&[
        "trace",
        scene.to_str().expect("utf8"),
        "-o",
        m,
        "--rays",
        "2000",
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let s = Server::start(&map);
    for id in [0u64, 7, 1999] {
        let r = s.get(&format!("/api/rays/{id}"));
        assert_eq!(r.status, 200, "{}", r.text());
        let r = r.json();
        assert!(r.get("polarization_note").is_none(), "{r}");
        let cli = cli_json(&["report", m, &id.to_string(), "--json"]);
        assert!(cli["polarization"].is_array(), "{cli}");
        assert_eq!(r["polarization"], cli["polarization"], "ray {id}");
    }
}
