//! First known answers through the whole pipeline (tracer -> ray map -> reader). The full
//! known-answer suite is issue 6; these guard the pipeline's bookkeeping.

use arrow_array::cast::AsArray;
use raymap_engine::{Scene, TraceOptions, trace};
use raymap_format::{Event, RayMap, Table};

use super::{binomial_sigma, scene};

/// Every ray ends exactly once, with one terminal event, and flux is conserved: the flux that
/// left + was absorbed + was detected-and-stopped equals the flux emitted, per ray and total.
#[test]
fn every_ray_ends_once_and_flux_balances() {
    let s = scene(
        r#"
        [[media]]
        name = "glass"
        n = 1.5
        absorption_per_mm = 0.02
        [[surfaces]]
        name = "grey"
        kind = "lambertian"
        reflectance = 0.5
        [[objects]]
        name = "ball"
        shape = "sphere"
        radius = 5.0
        medium = "glass"
        [[objects]]
        name = "floor"
        shape = "disc"
        radius = 30.0
        position = [0.0, 0.0, -10.0]
        surface = "grey"
        [[sources]]
        name = "lamp"
        kind = "point"
        position = [0.0, 0.0, 8.0]
        power_w = 2.0
        [[detectors]]
        name = "ceiling"
        center = [0.0, 0.0, 20.0]
        normal = [0.0, 0.0, -1.0]
        size = [40.0, 40.0]
        resolution = [8, 8]
        [simulation]
        rays = 20000
        colour = "rgb"
        "#,
    );
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("m");
    let summary = trace(&s, &out, &TraceOptions::default()).expect("trace");
    let map = RayMap::open(&out).expect("open");
    let mut ended = [0u64; 4];
    let mut ended_flux = [0.0f64; 4];
    let mut detected_flux = 0.0f64;
    for r in map.rays() {
        let r = r.expect("ray");
        let last = r.vertices.last().expect("vertex");
        assert_eq!(
            (last.events & Event::TERMINAL).count_ones(),
            1,
            "ray {} terminal {:b}",
            r.id,
            last.events
        );
        for v in &r.vertices[..r.vertices.len() - 1] {
            assert_eq!(
                v.events & Event::TERMINAL,
                0,
                "ray {}: a terminal event before the end",
                r.id
            );
        }
        assert!(r.vertices[0].events & Event::Emitted.bit() != 0);
        let i = [
            Event::LeftScene,
            Event::SurfaceAbsorption,
            Event::BulkAbsorption,
            Event::PathLimit,
        ]
        .iter()
        .position(|e| last.events & e.bit() != 0)
        .expect("a known terminal event");
        ended[i] += 1;
        ended_flux[i] += f64::from(last.flux);
        // Weights are constant along a ray (analog estimator).
        assert!(r.vertices.iter().all(|v| v.flux == r.flux_emitted));
        detected_flux += r.hits.iter().map(|h| f64::from(h.flux)).sum::<f64>();
    }
    assert_eq!(ended.iter().sum::<u64>(), 20_000);
    assert!(ended[0] > 0 && ended[1] > 0 && ended[2] > 0, "{ended:?}");
    // The detector is opaque: its results equal the flux of the saved hits.
    let results: f64 = summary.detector_flux_w.iter().sum();
    assert!(
        (results - detected_flux).abs() < 1e-6 * results.max(1.0),
        "{results} vs {detected_flux}"
    );
    // Total flux emitted is the source power.
    let emitted: f64 = map
        .rays()
        .map(|r| f64::from(r.expect("ray").flux_emitted))
        .sum();
    assert!((emitted - 2.0).abs() < 1e-4, "{emitted}");
    // Energy balance, exact per ray: emitted = absorbed on surfaces (the opaque detector
    // included) + absorbed in the bulk + escaped (+ cut, none here).
    let balance: f64 = ended_flux.iter().sum();
    assert_eq!(ended[3], 0, "no ray reaches the path cap here");
    assert!(
        (balance - emitted).abs() < 1e-9 * emitted,
        "absorbed + escaped {balance} vs emitted {emitted} ({ended_flux:?})"
    );
    assert_eq!(map.row_count(Table::Rays), 20_000);
}

/// Six opaque detectors facing inwards, the faces of a cube of side 20 mm centred on the
/// origin, each `cells` x `cells`: a closed enclosure that registers every ray.
fn detector_cube(cells: u32) -> String {
    let faces = [
        ([1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
        ([-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
        ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),
        ([0.0, -1.0, 0.0], [0.0, 0.0, 1.0]),
        ([0.0, 0.0, 1.0], [0.0, 1.0, 0.0]),
        ([0.0, 0.0, -1.0], [0.0, 1.0, 0.0]),
    ];
    faces
        .iter()
        .enumerate()
        .map(|(i, (n, up))| {
            let c = n.map(|x: f64| -x * 10.0);
            format!(
                "[[detectors]]\nname = \"d{i}\"\ncenter = {c:?}\nnormal = {n:?}\nup = {up:?}\nsize = [20.0, 20.0]\nresolution = [{cells}, {cells}]\n"
            )
        })
        .collect()
}

/// A point source at the centre of a detector cube: the whole flux lands on the six faces,
/// and each face gets 1/6 of it within the binomial standard error.
#[test]
fn point_source_in_a_detector_cube() {
    let mut text = String::from(
        "[[sources]]\nname = \"p\"\nkind = \"point\"\nposition = [0.0, 0.0, 0.0]\npower_w = 1.0\n[simulation]\nrays = 60000\ncolour = \"rgb\"\nsave = 0\n",
    );
    text.push_str(&detector_cube(4));
    let s = scene(&text);
    let dir = tempfile::tempdir().expect("tmp");
    let summary = trace(&s, &dir.path().join("m"), &TraceOptions::default()).expect("trace");
    let total: f64 = summary.detector_flux_w.iter().sum();
    assert!(
        (total - 1.0).abs() < 1e-9,
        "closed cube: all flux detected, got {total}"
    );
    let n: f64 = 60_000.0;
    let p: f64 = 1.0 / 6.0;
    let sigma = (p * (1.0 - p) / n).sqrt();
    for f in &summary.detector_flux_w {
        assert!(
            (f - p).abs() < 4.0 * sigma,
            "face flux {f} vs {p} +- {sigma}"
        );
    }
}

/// The keypad's light-guide mesh is closed with outward normals, and the light guide does
/// what it is for: light enters through the edge, is carried by total internal reflection
/// and leaves at the printed dots, so the detectors over the keys receive flux and most
/// detected rays met the dots.
#[test]
fn keypad_light_guide_guides_light_to_the_keys() {
    let path = super::root().join("examples/keypad/keypad.toml");
    let scene = Scene::load(&path).expect("scene");
    assert!(scene.warnings.is_empty(), "{:?}", scene.warnings);
    let guide = scene
        .objects
        .iter()
        .find(|o| o.name == "light_guide")
        .expect("guide");
    let raymap_engine::shapes::Shape::Mesh { mesh, solid, .. } = &guide.shape else {
        panic!("a mesh")
    };
    assert!(*solid);
    let centre = glam::DVec3::new(0.0, 0.0, 0.5);
    for (t, n) in mesh.triangles.iter().zip(&mesh.normals) {
        let c = (t[0] + t[1] + t[2]) / 3.0;
        assert!(n.dot(c - centre) > 0.0, "inward normal at {c}");
    }
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("k");
    let s = trace(
        &scene,
        &out,
        &TraceOptions {
            rays: Some(20_000),
            ..Default::default()
        },
    )
    .expect("trace");
    assert!(
        s.detector_flux_w.iter().all(|f| *f > 0.0),
        "{:?}",
        s.detector_flux_w
    );
    let map = RayMap::open(&out).expect("open");
    let dots: Vec<u16> = map.manifest().scene.objects[0]
        .faces
        .iter()
        .enumerate()
        .filter(|(_, f)| f.name.starts_with("dots_"))
        .map(|(i, _)| i as u16)
        .collect();
    let (mut detected, mut via_dots, mut tir) = (0, 0, 0);
    for r in map.rays() {
        let r = r.expect("ray");
        if r.hits.is_empty() {
            continue;
        }
        detected += 1;
        if r.vertices
            .iter()
            .any(|v| v.object == Some(0) && v.face.is_some_and(|f| dots.contains(&f)))
        {
            via_dots += 1;
        }
        if r.vertices
            .iter()
            .any(|v| v.events & Event::TotalInternalReflection.bit() != 0)
        {
            tir += 1;
        }
    }
    assert!(detected > 100, "{detected}");
    assert!(
        via_dots * 2 > detected,
        "{via_dots} of {detected} detected rays met the dots"
    );
    assert!(
        tir * 2 > detected,
        "{tir} of {detected} detected rays were guided by TIR"
    );
}

/// Russian roulette keeps the estimate unbiased: in a white diffuse box (long paths), the
/// flux reaching a floor detector agrees between the analog trace and one with aggressive
/// roulette, within 4 combined standard errors; roulette shortens the paths and every ray
/// it ends is counted and marked.
#[test]
fn russian_roulette_is_unbiased_and_counted() {
    let base = r#"
        [[surfaces]]
        name = "white"
        kind = "lambertian"
        reflectance = 0.9
        [[objects]]
        name = "room"
        shape = "box"
        size = [20.0, 20.0, 20.0]
        surface = "white"
        [[sources]]
        name = "p"
        kind = "point"
        position = [0.0, 0.0, 5.0]
        power_w = 1.0
        [[detectors]]
        name = "floor"
        center = [0.0, 0.0, -9.0]
        normal = [0.0, 0.0, 1.0]
        size = [8.0, 8.0]
        resolution = [1, 1]
        [simulation]
        rays = 20000
        colour = "rgb"
        "#;
    let dir = tempfile::tempdir().expect("tmp");
    let mut results = Vec::new();
    for (k, extra) in ["", "roulette_after = 3\nroulette_survival = 0.6\n"]
        .iter()
        .enumerate()
    {
        let s = scene(&format!("{base}{extra}"));
        let out = dir.path().join(format!("m{k}"));
        let summary = trace(&s, &out, &TraceOptions::default()).expect("trace");
        let map = RayMap::open(&out).expect("open");
        let per_ray: Vec<f64> = super::detected_flux_per_ray(&map);
        let n = per_ray.len() as f64;
        let mean = per_ray.iter().sum::<f64>() / n;
        let var = per_ray.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (n - 1.0);
        let rows = map.row_count(Table::Segments);
        results.push((mean * n, (var * n).sqrt(), rows, summary));
    }
    let (analog, rr) = (&results[0], &results[1]);
    let sigma = analog.1.hypot(rr.1);
    assert!(
        (analog.0 - rr.0).abs() < 4.0 * sigma,
        "analog {} vs roulette {} (sigma {sigma})",
        analog.0,
        rr.0
    );
    assert!(
        rr.2 * 2 < analog.2,
        "roulette should shorten paths: {} vs {} rows",
        rr.2,
        analog.2
    );
    let roulette = raymap_engine::tracer::TERMINALS
        .iter()
        .position(|e| *e == Event::Roulette)
        .expect("listed");
    assert_eq!(analog.3.ends[roulette], 0);
    assert!(rr.3.ends[roulette] > 1000, "{:?}", rr.3.ends);
    assert_eq!(rr.3.ends.iter().sum::<u64>(), 20_000);
}

/// A Lambertian emitter on an object's face (an LED die's top): rays start on that face,
/// named in the ray map, uniformly over its area, and leave with the cosine law: the share
/// within a half angle of 30 degrees is sin^2(30 deg) = 1/4, within 4 binomial sigmas.
#[test]
fn lambertian_face_emitter_follows_the_cosine_law() {
    let s = scene(
        r#"
        [[surfaces]]
        name = "black"
        kind = "absorber"
        [[objects]]
        name = "die"
        shape = "box"
        size = [2.0, 1.0, 0.5]
        position = [1.0, 0.0, 0.0]
        rotate_deg = [0.0, 90.0, 0.0]
        surface = "black"
        [[sources]]
        name = "led"
        kind = "surface"
        object = "die"
        face = "+z"
        power_w = 1.0
        [simulation]
        rays = 40000
        colour = "rgb"
        "#,
    );
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("m");
    trace(&s, &out, &TraceOptions::default()).expect("trace");
    let map = RayMap::open(&out).expect("open");
    // rotate 90 deg about y: the die's +z face looks along +x, at x = 1 + 0.25.
    let normal = [1.0f64, 0.0, 0.0];
    let (mut inside, mut n, mut mean_y) = (0u64, 0u64, 0.0f64);
    for r in map.rays() {
        let r = r.expect("ray");
        let v0 = r.vertices[0];
        assert_eq!(
            (v0.object, v0.face),
            (Some(0), Some(5)),
            "emitted from die/+z"
        );
        assert!(
            (f64::from(v0.position[0]) - 1.25).abs() < 1e-5,
            "{:?}",
            v0.position
        );
        // The face spans local x (2 mm, now along world z) and local y (1 mm, world y).
        assert!(v0.position[1].abs() <= 0.5 + 1e-6 && v0.position[2].abs() <= 1.0 + 1e-6);
        mean_y += f64::from(v0.position[2]);
        let last = r.vertices.last().expect("end");
        assert!(
            last.events & Event::LeftScene.bit() != 0,
            "nothing else to hit"
        );
        let d = raymap_format::quant::dequantize_normal(last.normal.expect("exit direction"));
        let cos = f64::from(d[0]) * normal[0];
        assert!(cos > -1e-4, "emitted into the back half-space: {d:?}");
        n += 1;
        if cos > 30f64.to_radians().cos() {
            inside += 1;
        }
    }
    let p = 0.25f64;
    let sigma = binomial_sigma(p, n);
    let share = inside as f64 / n as f64;
    assert!(
        (share - p).abs() < 4.0 * sigma,
        "share within 30 deg: {share} vs {p} +- {sigma}"
    );
    // Uniform over world z in [-1, 1]: mean 0, standard error 1/sqrt(3 n).
    let mean_y = mean_y / n as f64;
    assert!(mean_y.abs() < 4.0 / (3.0 * n as f64).sqrt(), "{mean_y}");
}

/// The ray report's refractive index, computed from the dictionary alone, is the tracer's
/// index at the ray's wavelength; its segment lengths join the stored vertices.
#[test]
fn ray_report_agrees_with_the_tracer() {
    let path = super::root().join("examples/lens.toml");
    let scene = Scene::load(&path).expect("scene");
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("l");
    trace(
        &scene,
        &out,
        &TraceOptions {
            rays: Some(300),
            ..Default::default()
        },
    )
    .expect("trace");
    let map = RayMap::open(&out).expect("open");
    let dict = &map.manifest().scene;
    for (m, entry) in scene.media.iter().zip(&dict.media) {
        for nm in [450.0, 486.1327, 587.5618, 656.2725] {
            assert!(
                (m.index.index(nm) - entry.index_at(nm)).abs() < 1e-12,
                "{} at {nm}",
                m.name
            );
        }
    }
    let mut with_wavelength = 0;
    for id in 0..300 {
        let r = raymap_format::report::report(&map, id)
            .expect("read")
            .expect("saved");
        for v in &r.vertices {
            if let (Some(nm), Some(s)) = (v.wavelength_nm, &v.segment) {
                let m = scene
                    .media
                    .iter()
                    .find(|m| m.name == s.medium)
                    .expect("medium");
                assert!((s.refractive_index - m.index.index(f64::from(nm))).abs() < 1e-12);
                with_wavelength += 1;
            }
        }
        assert!(r.vertices.windows(2).all(|w| {
            w[0].segment
                .as_ref()
                .is_some_and(|s| s.end == w[1].position)
        }));
    }
    assert!(with_wavelength > 300, "{with_wavelength}");
}

/// Detector totals from the results tables: the flux is the sum of the saved hits, its
/// standard error is the sample standard error of the per-ray sum, and two runs combine as
/// their ray-count-weighted mean.
#[test]
fn detector_grid_totals_and_run_combination() {
    let text = r#"
        [[sources]]
        name = "p"
        kind = "point"
        position = [0.0, 0.0, 0.0]
        power_w = 1.0
        [[detectors]]
        name = "top"
        center = [0.0, 0.0, 10.0]
        normal = [0.0, 0.0, -1.0]
        up = [0.0, 1.0, 0.0]
        size = [20.0, 20.0]
        resolution = [5, 5]
        [simulation]
        colour = "rgb"
        chunk_rays = 1000
        part_chunks = 2
        "#;
    // 15 parts, so that parts' detector grids are cleared and reused for later parts.
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("m");
    let s = scene(text);
    trace(
        &s,
        &out,
        &TraceOptions {
            rays: Some(30_000),
            ..Default::default()
        },
    )
    .expect("first");
    let map = RayMap::open(&out).expect("open");
    let g = raymap_format::detector::detector_grid(&map, "top").expect("grid");
    let hits: Vec<f64> = super::detected_flux_per_ray(&map);
    let n = hits.len() as f64;
    let sum: f64 = hits.iter().sum();
    let sample_se = (hits.iter().map(|x| x * x).sum::<f64>() - sum * sum / n).sqrt();
    let t = g.totals();
    assert!((t.flux_w - sum).abs() < 1e-6 * sum, "{} vs {sum}", t.flux_w);
    assert!(
        (t.flux_std_error_w - sample_se).abs() < 1e-3 * sample_se,
        "{} vs {sample_se}",
        t.flux_std_error_w
    );
    // The exact share of a 20 x 20 square at distance 10 seen from a point: the solid angle
    // 4 asin(a b / sqrt((a^2 + d^2)(b^2 + d^2))) with a = b = 10, d = 10, over 4 pi.
    let omega = 4.0 * (100.0f64 / 200.0).asin();
    let expected = omega / (4.0 * std::f64::consts::PI);
    assert!(
        (t.flux_w - expected).abs() < 4.0 * t.flux_std_error_w,
        "{} vs {expected}",
        t.flux_w
    );
    assert!(t.peak_irradiance_w_m2 >= t.mean_irradiance_w_m2 && t.uniformity_min_max <= 1.0);

    // A second run of 10,000 rays: the estimate is the 3:1 weighted mean of the two.
    let second = trace(
        &s,
        &out,
        &TraceOptions {
            rays: Some(10_000),
            seed: Some(2),
            append: true,
            ..Default::default()
        },
    )
    .expect("append");
    let map = RayMap::open(&out).expect("open");
    let both = raymap_format::detector::detector_grid(&map, "top")
        .expect("grid")
        .totals();
    let combined = 0.75 * t.flux_w + 0.25 * second.detector_flux_w[0];
    assert!(
        (both.flux_w - combined).abs() < 1e-9,
        "{} vs {combined}",
        both.flux_w
    );
    assert!(
        raymap_format::detector::detector_grid(&map, "tpo")
            .expect_err("unknown")
            .to_string()
            .contains("detectors: top")
    );
}

/// Spectral mode's single-wavelength selection conserves power per wavelength (issue 6): a
/// white point source (flat spectrum, the default 10 wavelengths) beside an N-BK7 ball, all in
/// a closed cube of opaque detectors. A ray that meets the glass continues with one
/// wavelength, chosen with its share of the ray's power (here 1/10): the detected power per
/// wavelength must equal the emitted 1/10 of the 1 W within 4 standard errors (the selection's
/// binomial spread over the rays that met the glass), and the channels add up to 1 W exactly.
/// A selection by any other rule (the first wavelength, or uniform over the *index* range)
/// would fail it.
#[test]
fn spectral_selection_conserves_power_per_wavelength() {
    let mut text = String::from(
        r#"
        [[media]]
        name = "bk7"
        glass = "N-BK7"
        [[objects]]
        name = "ball"
        shape = "sphere"
        radius = 4.0
        position = [0.0, 0.0, -3.0]
        medium = "bk7"
        [[sources]]
        name = "p"
        kind = "point"
        position = [0.0, 0.0, 2.0]
        power_w = 1.0
        [simulation]
        rays = 40000
        colour = "spectral"
        "#,
    );
    text.push_str(&detector_cube(2));
    let s = scene(&text);
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("m");
    trace(&s, &out, &TraceOptions::default()).expect("trace");
    let map = RayMap::open(&out).expect("open");
    let mut per_channel = vec![0.0f64; 10];
    for b in map.detector_results().expect("results") {
        let ch = b
            .column_by_name("channel")
            .expect("channel")
            .as_primitive::<arrow_array::types::UInt16Type>();
        let flux = b
            .column_by_name("flux")
            .expect("flux")
            .as_primitive::<arrow_array::types::Float64Type>();
        for (c, f) in ch.values().iter().zip(flux.values()) {
            per_channel[usize::from(*c)] += f;
        }
    }
    let (mut n, mut dispersed) = (0u64, 0u64);
    for r in map.rays() {
        let r = r.expect("ray");
        n += 1;
        dispersed += u64::from(
            r.vertices
                .iter()
                .any(|v| v.events & Event::Dispersion.bit() != 0),
        );
    }
    assert_eq!(n, 40_000);
    let total: f64 = per_channel.iter().sum();
    assert!(
        (total - 1.0).abs() < 1e-9,
        "closed cube: {total} W detected"
    );
    // Per ray: w / 10 in each channel if it stayed white, w in one channel (probability 1/10)
    // if it met the glass; the variance per channel is w^2 p_d (1/10)(1 - 1/10) per ray.
    let w = 1.0 / n as f64;
    let p_d = dispersed as f64 / n as f64;
    assert!(p_d > 0.1, "{dispersed} rays met the glass");
    let sigma = w * (n as f64 * p_d * 0.1 * 0.9).sqrt();
    println!("per wavelength (W): {per_channel:.5?}, sigma {sigma:.5}, {dispersed} dispersed");
    for (k, f) in per_channel.iter().enumerate() {
        assert!(
            (f - 0.1).abs() < 4.0 * sigma,
            "wavelength {k}: {f} W vs 0.1 +- {sigma}"
        );
    }
}
