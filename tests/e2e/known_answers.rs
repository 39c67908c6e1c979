//! Known answers traced through the whole pipeline (tracer -> ray map -> reader), each with
//! its formula; Monte Carlo tolerances are 4 standard errors of the estimator. Geometric
//! answers are measured from the stored f32 positions (about 4e-6 mm at 100 mm), so angles
//! are checked to 1e-5 degrees and axis crossings to 1e-4 mm.

use raymap_engine::{TraceOptions, trace};
use raymap_format::{Event, RayMap};

use super::{binomial_sigma, ended, scene};

fn traced(text: &str, rays: u64) -> (tempfile::TempDir, RayMap, raymap_engine::TraceSummary) {
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("m");
    let s = trace(
        &scene(text),
        &out,
        &TraceOptions {
            rays: Some(rays),
            ..Default::default()
        },
    )
    .expect("trace");
    let map = RayMap::open(&out).expect("open");
    (dir, map, s)
}

fn v(p: [f32; 3]) -> glam::DVec3 {
    glam::DVec3::new(f64::from(p[0]), f64::from(p[1]), f64::from(p[2]))
}

/// The uncoated slab (n = 1.5168, 5 mm thick, 40 mm wide) in a beam at normal incidence with
/// a detector behind it, every length times `k`, moved `shift` mm along x.
fn slab_scene(k: f64, shift: f64, colour: &str, seed: u64) -> String {
    format!(
        r#"
        [[media]]
        name = "glass"
        n = 1.5168
        [[objects]]
        name = "slab"
        shape = "box"
        size = [{a}, {a}, {t}]
        position = [{shift}, 0.0, 0.0]
        medium = "glass"
        [[sources]]
        name = "beam"
        kind = "beam"
        position = [{shift}, 0.0, {src}]
        direction = [0.0, 0.0, 1.0]
        radius = {r}
        power_w = 1.0
        spectrum = {{ kind = "flat" }}
        [[detectors]]
        name = "behind"
        center = [{shift}, 0.0, {det}]
        normal = [0.0, 0.0, -1.0]
        size = [{a}, {a}]
        resolution = [1, 1]
        [simulation]
        colour = "{colour}"
        seed = {seed}
        save = 0
        "#,
        a = 40.0 * k,
        t = 5.0 * k,
        r = 5.0 * k,
        src = -10.0 * k,
        det = 10.0 * k,
    )
}

/// An uncoated slab at normal incidence with all multiple reflections: with
/// R = ((n - 1) / (n + 1))^2 the transmittance is (1 - R) / (1 + R) = 2n / (n^2 + 1);
/// n = 1.5168 gives T = 0.919083.
#[test]
fn uncoated_slab_transmits_0_919083() {
    let (_d, _map, s) = traced(&slab_scene(1.0, 0.0, "rgb", 1), 200_000);
    let t = s.detector_flux_w[0];
    let expected = 2.0 * 1.5168 / (1.5168f64 * 1.5168 + 1.0);
    assert!((expected - 0.919083).abs() < 1e-6);
    let sigma = (expected * (1.0 - expected) / 200_000.0).sqrt();
    assert!(
        (t - expected).abs() < 4.0 * sigma,
        "T = {t}, expected {expected} +- {sigma}"
    );
}

/// The slab traced as `runs` runs of `n` rays into one map (later runs appended without a
/// seed, as `raymap trace --append` does): the detector's combined flux and its standard
/// error as the map reports them (`raymap detector`).
fn slab_in_runs(seed: u64, n: u64, runs: usize) -> (f64, f64) {
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("m");
    let scene = scene(&slab_scene(1.0, 0.0, "rgb", seed));
    for run in 0..runs {
        let s = trace(
            &scene,
            &out,
            &TraceOptions {
                rays: Some(n),
                append: run > 0,
                ..Default::default()
            },
        )
        .expect("trace");
        assert!(s.warnings.is_empty(), "{:?}", s.warnings);
    }
    let map = RayMap::open(&out).expect("open");
    let grid = raymap_format::detector::detector_grid(&map, "behind").expect("grid");
    (grid.flux_w.iter().sum(), grid.total_std_error_w)
}

/// Issue 21: a map traced as 2 x N rays in two runs gives the detector result of one 2N-ray
/// run within error, and its standard error is that of 2N rays (1 / sqrt(2N)), not of N.
#[test]
fn two_appended_runs_equal_one_run_of_twice_the_rays() {
    let n = 20_000;
    let expected = 2.0 * 1.5168 / (1.5168f64 * 1.5168 + 1.0);
    let (two, two_se) = slab_in_runs(7, n, 2);
    let (half, half_se) = slab_in_runs(7, n, 1);
    let (whole, whole_se) = slab_in_runs(7, 2 * n, 1);
    eprintln!("2 x N: {two} +- {two_se}; 2N: {whole} +- {whole_se}; N: {half} +- {half_se}");
    // Had the second run repeated the first's histories, the combined estimate would be the
    // first run's to the last bit.
    assert_ne!(two, half, "the appended run adds new samples");
    // The standard errors come from each map's own sums: sample standard deviations of
    // N = 20,000 near-Bernoulli weights (p = 0.92), each good to ~1.1 %, so 5 % is 3 to 4
    // of their standard errors.
    assert!(
        (two_se / whole_se - 1.0).abs() < 0.05,
        "2 x N: {two_se}, 2N: {whole_se}"
    );
    assert!(
        (half_se / two_se / 2f64.sqrt() - 1.0).abs() < 0.05,
        "N: {half_se}, 2 x N: {two_se}"
    );
    // The 2N run shares its first N rays with the first run (same seed and chunks), so the
    // two estimates are correlated and the independent-sum tolerance is conservative.
    let sigma = (two_se * two_se + whole_se * whole_se).sqrt();
    assert!(
        (two - whole).abs() < 4.0 * sigma,
        "2 x N: {two}, 2N: {whole} +- {sigma}"
    );
    for (t, se) in [(two, two_se), (whole, whole_se), (half, half_se)] {
        assert!(
            (t - expected).abs() < 4.0 * se,
            "{t} +- {se}, exact {expected}"
        );
    }
}

/// The standard error of appended runs is true, not only small: over 100 independent maps of
/// two appended 500-ray runs, the combined estimates' squared deviations from the exact
/// transmittance in units of their reported standard errors sum to a chi-square with 100
/// degrees of freedom. Had the second run repeated the first's histories (issue 21), the
/// true variance would be twice the reported one and the sum ~200.
#[test]
fn appended_runs_standard_error_is_the_estimates_real_spread() {
    let expected = 2.0 * 1.5168 / (1.5168f64 * 1.5168 + 1.0);
    let k = 100;
    let chi2: f64 = (1..=k)
        .map(|seed| {
            let (t, se) = slab_in_runs(seed, 500, 2);
            ((t - expected) / se).powi(2)
        })
        .sum();
    // Wilson-Hilferty quantiles of chi-square(k) at 0.1 % and 99.9 % (z = 3.09).
    let q = |z: f64| {
        let k = k as f64;
        k * (1.0 - 2.0 / (9.0 * k) + z * (2.0 / (9.0 * k)).sqrt()).powi(3)
    };
    eprintln!("appended runs: chi-square {chi2:.1} for {k} maps");
    assert!(
        (q(-3.09)..q(3.09)).contains(&chi2),
        "chi-square {chi2} outside [{}, {}] for {k} maps",
        q(-3.09),
        q(3.09)
    );
}

/// A 60 degree N-BK7 prism at minimum deviation for each Fraunhofer line: incidence
/// asin(n sin 30 deg) and deviation 2 asin(n sin 30 deg) - 60 deg: F 39.138109, d 38.646699,
/// C 38.429137 degrees. Each run traces its line alone (a one-wavelength spectral run) and
/// measures the deviation of every ray refracted twice.
#[test]
fn prism_minimum_deviation_per_line() {
    let n_of = |nm: f64| {
        raymap_engine::media::catalogue("N-BK7")
            .expect("glass")
            .index(nm)
    };
    for (nm, deviation) in [
        (486.1327, 39.138109),
        (587.5618, 38.646699),
        (656.2725, 38.429137),
    ] {
        let n = n_of(nm);
        let incidence = (n * 0.5f64).asin();
        // Entry face normal (-cos 30, sin 30): the beam comes from the lower left, rising by
        // incidence - 30 deg from +x.
        let rise = incidence - 30f64.to_radians();
        let (dx, dy) = (rise.cos(), rise.sin());
        let text = format!(
            r#"
            [[media]]
            name = "N-BK7"
            glass = "N-BK7"
            [[objects]]
            name = "prism"
            shape = "prism"
            apex_deg = 60.0
            side = 30.0
            height = 20.0
            medium = "N-BK7"
            [[sources]]
            name = "beam"
            kind = "beam"
            position = [{px}, {py}, 0.0]
            direction = [{dx}, {dy}, 0.0]
            up = [0.0, 0.0, 1.0]
            radius = 1.0
            power_w = 1.0
            [simulation]
            colour = "spectral"
            wavelengths_nm = [{nm}]
            "#,
            px = -30.0 * dx,
            py = -30.0 * dy,
        );
        let (_d, map, _) = traced(&text, 5000);
        let mut measured = 0;
        for r in map.rays() {
            let r = r.expect("ray");
            let ev: Vec<u32> = r.vertices.iter().map(|x| x.events).collect();
            if !(ev.len() == 4
                && ev[1] & Event::Refraction.bit() != 0
                && ev[2] & Event::Refraction.bit() != 0)
            {
                continue; // a Fresnel reflection on the way
            }
            let out = (v(r.vertices[3].position) - v(r.vertices[2].position)).normalize_or_zero();
            let dev = (out.x * dx + out.y * dy)
                .clamp(-1.0, 1.0)
                .acos()
                .to_degrees();
            assert!(
                (dev - deviation).abs() < 1e-5,
                "{nm} nm: deviation {dev}, expected {deviation}"
            );
            measured += 1;
        }
        assert!(measured > 4000, "{measured} rays refracted twice");
    }
}

/// Thick biconvex singlet, R1 = 50, R2 = -50, t = 5 mm, n = 1.5168: paraxial back focal
/// length 47.536224 mm (thick-lens formula). Rays of small height cross the axis there; rays
/// higher up cross earlier (spherical aberration), and the crossing of every ray agrees with
/// an exact ray trace by Snell's law done here in closed form.
#[test]
fn singlet_focus_and_real_ray_crossings() {
    let n = 1.5168f64;
    let (r1, r2, t) = (50.0f64, -50.0f64, 5.0f64);
    let power = (n - 1.0) * (1.0 / r1 - 1.0 / r2 + (n - 1.0) * t / (n * r1 * r2));
    let f = 1.0 / power;
    let bfl = f * (1.0 - (n - 1.0) * t / (n * r1));
    // 47.536227 by this formula; the figure quoted in the issue, 47.536224, agrees to 3e-6 mm.
    assert!((bfl - 47.536224).abs() < 5e-6, "{bfl}");
    let lens = |radius: f64| {
        format!(
            r#"
            [[media]]
            name = "glass"
            n = 1.5168
            [[objects]]
            name = "singlet"
            shape = "lens"
            r1 = 50.0
            r2 = -50.0
            thickness = 5.0
            diameter = 30.0
            medium = "glass"
            [[sources]]
            name = "beam"
            kind = "beam"
            position = [0.0, 0.0, -10.0]
            direction = [0.0, 0.0, 1.0]
            radius = {radius}
            power_w = 1.0
            [simulation]
            colour = "rgb"
            "#
        )
    };
    // Exact meridional trace of a ray at height h through both spheres.
    let exact = |h: f64| -> f64 {
        let d0 = glam::DVec3::Z;
        let c1 = glam::DVec3::new(0.0, 0.0, r1);
        let z1 = r1 - (r1 * r1 - h * h).sqrt();
        let p1 = glam::DVec3::new(0.0, h, z1);
        let n1 = (p1 - c1) / r1; // outward
        let d1 = raymap_engine::optics::refract(d0, n1, 1.0, n).expect("refracts");
        let c2 = glam::DVec3::new(0.0, 0.0, t + r2);
        let oc = p1 - c2;
        let b = oc.dot(d1);
        let s = -b + (b * b - (oc.dot(oc) - r2 * r2)).sqrt();
        let p2 = p1 + s * d1;
        let n2 = -(p2 - c2) / r2; // outward
        let d2 = raymap_engine::optics::refract(d1, -n2, n, 1.0).expect("refracts");
        p2.z - p2.y / d2.y * d2.z
    };
    for radius in [0.01, 8.0] {
        let (_d, map, _) = traced(&lens(radius), 3000);
        let mut checked = 0;
        for r in map.rays() {
            let r = r.expect("ray");
            if r.vertices.len() != 4
                || r.vertices[2].events & Event::Refraction.bit() == 0
                || r.vertices[1].events & Event::Refraction.bit() == 0
            {
                continue;
            }
            let (a, b) = (v(r.vertices[2].position), v(r.vertices[3].position));
            let h = v(r.vertices[0].position).truncate().length();
            if h < 1e-9 {
                continue;
            }
            // Where the ray meets the axis (in the plane through the axis and the ray).
            let d = b - a;
            let radial = |p: glam::DVec3| {
                p.truncate().length()
                    * p.truncate()
                        .dot(v(r.vertices[0].position).truncate())
                        .signum()
            };
            let s = radial(a) / (radial(a) - radial(b));
            let z = a.z + s * d.z;
            let expected = exact(h);
            assert!(
                (z - expected).abs() < 1e-4,
                "h {h}: crossing {z}, exact {expected}"
            );
            if radius < 1.0 {
                assert!(
                    (z - (t + bfl)).abs() < 2e-3,
                    "paraxial crossing {z} vs {}",
                    t + bfl
                );
            }
            checked += 1;
        }
        assert!(checked > 2500, "{checked}");
    }
}

/// A light pipe guides every ray it accepts: a rod of n = 1.5 lit 30 degrees off its axis
/// (19.5 degrees inside, meeting the walls at 70.5 degrees, beyond the critical 41.8) loses
/// no ray through its side walls: every wall event is a total internal reflection.
#[test]
fn light_pipe_guides_every_accepted_ray() {
    let (_d, map, _) = traced(
        r#"
        [[media]]
        name = "rod_glass"
        n = 1.5
        [[objects]]
        name = "rod"
        shape = "box"
        size = [2.0, 2.0, 100.0]
        medium = "rod_glass"
        [[sources]]
        name = "beam"
        kind = "beam"
        position = [0.0, -1.1547, -52.0]
        direction = [0.0, 0.5, 0.8660254]
        radius = 0.5
        power_w = 1.0
        [simulation]
        colour = "rgb"
        "#,
        20_000,
    );
    let (mut accepted, mut tir) = (0, 0);
    for r in map.rays() {
        let r = r.expect("ray");
        // Accepted: refracted into the rod through its entry face (-z, face 4).
        if !(r.vertices.len() > 1
            && r.vertices[1].face == Some(4)
            && r.vertices[1].events & Event::Refraction.bit() != 0)
        {
            continue;
        }
        accepted += 1;
        for x in &r.vertices[2..] {
            if matches!(x.face, Some(0..=3)) && x.object == Some(0) {
                assert_eq!(
                    x.events,
                    Event::TotalInternalReflection.bit(),
                    "ray {} left through a wall",
                    r.id
                );
                tir += 1;
            }
        }
    }
    assert!(accepted > 18_000, "{accepted}");
    assert!(
        tir > accepted * 10,
        "{tir} reflections for {accepted} rays: the rod guides by TIR"
    );
}

/// View factor between coaxial parallel discs (Incropera, table 13.2): with R_i = r_i / L,
/// S = 1 + (1 + R_j^2) / R_i^2, F_ij = (S - sqrt(S^2 - 4 (R_j / R_i)^2)) / 2. A Lambertian
/// disc of radius 1 mm emits towards an absorbing disc of radius 2 mm, 2 mm away, and back:
/// the share of rays absorbed there is F_12 = 0.468871 and F_21 = 0.117218, within 4
/// binomial sigmas, and reciprocity A_1 F_12 = A_2 F_21 holds within the combined error.
#[test]
fn coaxial_discs_exchange_their_view_factor() {
    fn share(r_from: f64, r_to: f64, gap: f64, rays: u64) -> (f64, f64) {
        let text = format!(
            r#"
            [[surfaces]]
            name = "black"
            kind = "absorber"
            [[objects]]
            name = "from"
            shape = "disc"
            radius = {r_from}
            surface = "black"
            [[objects]]
            name = "to"
            shape = "disc"
            radius = {r_to}
            position = [0.0, 0.0, {gap}]
            surface = "black"
            [[sources]]
            name = "glow"
            kind = "surface"
            object = "from"
            face = "surface"
            power_w = 1.0
            [simulation]
            rays = {rays}
            colour = "rgb"
            "#
        );
        let s = scene(&text);
        let dir = tempfile::tempdir().expect("tmp");
        let out = dir.path().join("m");
        trace(&s, &out, &TraceOptions::default()).expect("trace");
        let map = RayMap::open(&out).expect("open");
        let (mut hit, mut n) = (0u64, 0u64);
        for r in map.rays() {
            let r = r.expect("ray");
            let last = r.vertices.last().expect("end");
            if last.events & Event::SurfaceAbsorption.bit() != 0 && last.object == Some(1) {
                hit += 1;
            }
            n += 1;
        }
        assert_eq!(n, rays);
        let p = hit as f64 / n as f64;
        (p, binomial_sigma(p, n))
    }
    let exact = |ri: f64, rj: f64, l: f64| {
        let (ri, rj) = (ri / l, rj / l);
        let s = 1.0 + (1.0 + rj * rj) / (ri * ri);
        (s - (s * s - 4.0 * (rj / ri).powi(2)).sqrt()) / 2.0
    };
    let (f12, f21) = (exact(1.0, 2.0, 2.0), exact(2.0, 1.0, 2.0));
    assert!((f12 - 0.468871).abs() < 1e-6 && (f21 - 0.117218).abs() < 1e-6);
    let (m12, s12) = share(1.0, 2.0, 2.0, 40000);
    let (m21, s21) = share(2.0, 1.0, 2.0, 40000);
    println!(
        "F12 {m12:.6} +- {s12:.6} (exact {f12:.6}), F21 {m21:.6} +- {s21:.6} (exact {f21:.6})"
    );
    assert!((m12 - f12).abs() < 4.0 * s12, "F12 {m12} +- {s12} vs {f12}");
    assert!((m21 - f21).abs() < 4.0 * s21, "F21 {m21} +- {s21} vs {f21}");
    // Reciprocity: A1 F12 = A2 F21 with A2 = 4 A1.
    let diff = m12 - 4.0 * m21;
    let sigma = (s12 * s12 + 16.0 * s21 * s21).sqrt();
    assert!(
        diff.abs() < 4.0 * sigma,
        "A1 F12 - A2 F21 = {diff} +- {sigma}"
    );
}

/// RGB and spectral runs of a non-dispersive scene estimate the same thing: the uncoated
/// slab (constant n = 1.5168) traced with a flat spectrum over the default 10 wavelengths
/// transmits T = 0.919083 too, within 4 sigma of the exact value and of the RGB run.
#[test]
fn rgb_and_spectral_agree_on_a_non_dispersive_slab() {
    // Different seeds: two independent estimates, compared by their errors.
    let slab = |colour: &str, seed: u64| slab_scene(1.0, 0.0, colour, seed);
    let n = 100_000u64;
    let (_d1, _m1, rgb) = traced(&slab("rgb", 7), n);
    let (_d2, m2, spectral) = traced(&slab("spectral", 8), n);
    assert_eq!(m2.manifest().runs[0].colour.name(), "spectral");
    let exact = 2.0 * 1.5168 / (1.5168f64 * 1.5168 + 1.0);
    let sigma = binomial_sigma(exact, n);
    let (t_rgb, t_spec) = (rgb.detector_flux_w[0], spectral.detector_flux_w[0]);
    println!("T rgb {t_rgb:.6}, spectral {t_spec:.6}, exact {exact:.6} +- {sigma:.6}");
    assert!(
        (t_spec - exact).abs() < 4.0 * sigma,
        "spectral T = {t_spec}"
    );
    assert!((t_rgb - exact).abs() < 4.0 * sigma, "rgb T = {t_rgb}");
    assert!(
        (t_rgb - t_spec).abs() < 4.0 * std::f64::consts::SQRT_2 * sigma,
        "rgb {t_rgb} vs spectral {t_spec}"
    );
}

/// An isotropic point source 2 mm above the centre of an absorbing disc of radius 2 mm: the
/// disc subtends the solid angle 2 pi (1 - h / sqrt(h^2 + a^2)), so it absorbs the share
/// (1 - 1/sqrt(2)) / 2 = 0.146447 of the rays, within 4 binomial sigmas; and the absorption
/// points spread over the disc as the inverse-square and cosine laws say: the share inside
/// radius 1 mm is (1 - h / sqrt(h^2 + 1)) / (1 - h / sqrt(h^2 + a^2)) = 0.360448.
#[test]
fn point_source_over_a_disc() {
    let rays = 40_000u64;
    let (_d, map, _s) = traced(
        r#"
        [[surfaces]]
        name = "black"
        kind = "absorber"
        [[objects]]
        name = "disc"
        shape = "disc"
        radius = 2.0
        position = [0.0, 0.0, 2.0]
        surface = "black"
        [[sources]]
        name = "p"
        kind = "point"
        position = [0.0, 0.0, 0.0]
        power_w = 1.0
        [simulation]
        colour = "rgb"
        "#,
        rays,
    );
    let (mut on, mut inner, mut n) = (0u64, 0u64, 0u64);
    for r in map.rays() {
        let r = r.expect("ray");
        n += 1;
        let last = r.vertices.last().expect("end");
        if last.object == Some(0) && last.events & Event::SurfaceAbsorption.bit() != 0 {
            on += 1;
            let [x, y, _] = last.position.map(f64::from);
            if x * x + y * y < 1.0 {
                inner += 1;
            }
        }
    }
    let cap = |a: f64| 1.0 - 2.0 / (4.0 + a * a).sqrt();
    let p = cap(2.0) / 2.0;
    assert!((p - 0.146447).abs() < 1e-6);
    assert_eq!(n, rays, "every ray saved");
    let share = on as f64 / n as f64;
    let sigma = binomial_sigma(p, n);
    assert!(
        (share - p).abs() < 4.0 * sigma,
        "disc share {share} vs {p} +- {sigma}"
    );
    let q = cap(1.0) / cap(2.0);
    assert!((q - 0.360448).abs() < 1e-6);
    let inner_share = inner as f64 / on as f64;
    let sigma = binomial_sigma(q, on);
    println!("disc {share:.6} (exact {p:.6}), inner {inner_share:.6} +- {sigma:.6} (exact {q:.6})");
    assert!(
        (inner_share - q).abs() < 4.0 * sigma,
        "inner share {inner_share} vs {q} +- {sigma}"
    );
}

/// Scale and translation: the uncoated slab scaled by 1e-6 ... 1e6 and moved 1e5 mm away
/// transmits the same share (dimensionless results do not depend on the scene's size or
/// place): with one seed, every variant traces the same rays, so T agrees to 1e-9 of the
/// unscaled run, and the unscaled run is within 4 sigma of 0.919083.
#[test]
fn the_slab_does_not_care_about_scale_or_place() {
    let slab = |k: f64, shift: f64| slab_scene(k, shift, "rgb", 1);
    let n = 20_000u64;
    let t = |k: f64, shift: f64| traced(&slab(k, shift), n).2.detector_flux_w[0];
    let base = t(1.0, 0.0);
    let exact = 2.0 * 1.5168 / (1.5168f64 * 1.5168 + 1.0);
    let sigma = binomial_sigma(exact, n);
    assert!((base - exact).abs() < 4.0 * sigma, "T = {base}");
    for (k, shift) in [(1e-6, 0.0), (1e-3, 0.0), (1e3, 0.0), (1e6, 0.0), (1.0, 1e5)] {
        let v = t(k, shift);
        println!("scale {k:e}, moved {shift:e}: T = {v:.9} (unscaled {base:.9})");
        assert!(
            (v - base).abs() < 1e-9,
            "scale {k}, moved {shift}: T = {v} vs {base}"
        );
    }
}

/// The integrating sphere of the tests below: R = 50 mm, Lambertian wall of reflectance 0.95,
/// an absorbing port disc spanning the rim of the cap cos(a) = 0.96 (2% of the area), a lamp
/// at the centre aimed away from the port; `simulation` adds lines to `[simulation]`.
fn integrating_sphere(simulation: &str) -> String {
    format!(
        r#"
        [[surfaces]]
        name = "white"
        kind = "lambertian"
        reflectance = 0.95
        [[surfaces]]
        name = "black"
        kind = "absorber"
        [[objects]]
        name = "wall"
        shape = "sphere"
        radius = 50.0
        medium = "air"
        surface = "white"
        [[objects]]
        name = "port"
        shape = "disc"
        radius = 14.0
        position = [0.0, 0.0, 48.0]
        surface = "black"
        [[sources]]
        name = "lamp"
        kind = "spot"
        position = [0.0, 0.0, 0.0]
        direction = [0.0, 0.0, -1.0]
        half_angle_deg = 30.0
        power_w = 1.0
        [simulation]
        colour = "rgb"
                {simulation}
        "#
    )
}

/// Per ray, the share of its emitted power absorbed by the port (object 1): its weight
/// there over its emitted flux, 0 for rays ended elsewhere.
fn port_shares(map: &RayMap) -> Vec<f64> {
    map.rays()
        .map(|r| {
            let r = r.expect("ray");
            let last = r.vertices.last().expect("end");
            let at_port =
                last.object == Some(1) && last.events & Event::SurfaceAbsorption.bit() != 0;
            if at_port {
                f64::from(last.flux) / f64::from(r.flux_emitted)
            } else {
                0.0
            }
        })
        .collect()
}

/// Russian roulette and the path-length cap on the integrating sphere (issue 6: measure their
/// bias where long paths matter). Roulette from the 3rd vertex on with survival q = 0.97 must
/// leave the weighted escape estimate within 4 of its standard errors of the exact 0.275362,
/// and the sum of all final weights (power absorbed anywhere) within 4 standard errors of the
/// emitted power. (q must exceed the sphere's per-bounce continuation rho (1 - f) = 0.931:
/// each roulette step multiplies a path's second moment by that over q, so with q = 0.5, or
/// the default 0.9, the estimator's variance is infinite: measured 0.2035 +- "0.0300" and
/// absorbed power 0.66 +- "0.05", the sample errors meaningless.) The cap is biased by design: with
/// `max_vertices = K` a ray reaches the port only after at most K - 2 reflections, so the
/// escape fraction becomes rho f (1 - (rho (1 - f))^(K-2)) / (1 - rho (1 - f)) (0.119944 for
/// K = 10), and rho^(K-1) (1 - f)^(K-2) of the rays are cut; both must hold within 4 sigma.
#[test]
fn roulette_is_unbiased_and_the_path_cap_bias_is_as_predicted() {
    let rays = 40_000u64;
    let (rho, f) = (0.95f64, 0.02f64);
    let exact = rho * f / (1.0 - rho * (1.0 - f));
    let mean_sd = |x: &[f64]| {
        let n = x.len() as f64;
        let m = x.iter().sum::<f64>() / n;
        let var = x.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / (n - 1.0);
        (m, (var / n).sqrt())
    };

    let (_d, map, s) = traced(
        &integrating_sphere("roulette_after = 3\n        roulette_survival = 0.97"),
        rays,
    );
    let (share, se) = mean_sd(&port_shares(&map));
    let killed = ended(&s, "roulette");
    println!(
        "roulette: escape {share:.6} +- {se:.6} (exact {exact:.6}), {killed} rays ended by it"
    );
    assert!(killed > rays / 4, "roulette ended only {killed} rays");
    assert!(
        (share - exact).abs() < 4.0 * se,
        "roulette biased: {share} vs {exact} +- {se}"
    );
    // Every unit of emitted power ends absorbed somewhere (nothing leaves a closed sphere):
    // the final weights of rays not ended by roulette add up to it, within error.
    let absorbed: Vec<f64> = map
        .rays()
        .map(|r| {
            let r = r.expect("ray");
            let last = r.vertices.last().expect("end");
            if last.events & Event::Roulette.bit() != 0 {
                0.0
            } else {
                f64::from(last.flux) / f64::from(r.flux_emitted)
            }
        })
        .collect();
    let (total, se_total) = mean_sd(&absorbed);
    println!("roulette: absorbed power {total:.6} +- {se_total:.6} of 1");
    assert!(
        (total - 1.0).abs() < 4.0 * se_total,
        "power {total} +- {se_total}"
    );

    let k = 10i32;
    let (_d, map, s) = traced(&integrating_sphere(&format!("max_vertices = {k}")), rays);
    let capped = exact * (1.0 - (rho * (1.0 - f)).powi(k - 2));
    let cut = rho.powi(k - 1) * (1.0 - f).powi(k - 2);
    assert!((capped - 0.119944).abs() < 1e-6, "{capped}");
    let share = port_shares(&map).iter().sum::<f64>() / rays as f64;
    let cut_share = ended(&s, "path_limit") as f64 / rays as f64;
    let sigma = |p: f64| binomial_sigma(p, rays);
    println!(
        "cap {k}: escape {share:.6} (predicted {capped:.6} +- {:.6}, bias {:.6}); cut {cut_share:.6} (predicted {cut:.6})",
        sigma(capped),
        capped - exact
    );
    assert!(
        (share - capped).abs() < 4.0 * sigma(capped),
        "capped escape {share} vs {capped}"
    );
    assert!(
        (cut_share - cut).abs() < 4.0 * sigma(cut),
        "cut {cut_share} vs {cut}"
    );
}

/// An integrating sphere: wall reflectance 0.95 (Lambertian), a port of 2% of the wall's area
/// (an absorbing disc spanning the rim of the cap cos(a) = 0.96: a ray from the wall towards
/// the cap crosses the disc, so the disc stands for the hole), a lamp aimed away from the
/// port. Every reflection reaches the port with probability f (the sphere's uniform
/// exchange), so the escape fraction is rho f / (1 - rho (1 - f)) = 0.275362, within 4
/// binomial sigmas. No ray may leave through the wall: before the sphere's normal was
/// normalised by the hit point's own distance, rounding grew with every bounce (1e-7 mm after
/// 40 reflections) and one ray in 40,000 at this seed got out.
#[test]
fn integrating_sphere_escape_fraction() {
    let rays = 40_000u64;
    let (_d, map, _s) = traced(&integrating_sphere(""), rays);
    let (mut port, mut wall, mut leaked, mut n) = (0u64, 0u64, 0u64, 0u64);
    for r in map.rays() {
        let r = r.expect("ray");
        n += 1;
        let last = r.vertices.last().expect("end");
        if last.events & Event::SurfaceAbsorption.bit() != 0 {
            match last.object {
                Some(1) => port += 1,
                Some(0) => wall += 1,
                _ => {}
            }
        } else if last.events & Event::LeftScene.bit() != 0 {
            leaked += 1;
        }
    }
    assert_eq!(n, rays);
    assert_eq!(leaked, 0, "rays leaked through the sphere's wall");
    assert_eq!(port + wall, n, "every ray ends on the port or on the wall");
    let (rho, f) = (0.95f64, 0.02f64);
    let exact = rho * f / (1.0 - rho * (1.0 - f));
    assert!((exact - 0.275362).abs() < 1e-6);
    let share = port as f64 / n as f64;
    let sigma = binomial_sigma(exact, n);
    println!("escape {share:.6} +- {sigma:.6} (exact {exact:.6})");
    assert!(
        (share - exact).abs() < 4.0 * sigma,
        "escape {share} vs {exact} +- {sigma}"
    );
}

/// A parabolic mirror (z = r^2 / 4f, f = 50 mm, 60 mm across) in an axis-parallel beam: every
/// reflected ray passes through the focus (0, 0, f) exactly (the paraboloid's defining
/// property), so each ray's line after its one reflection must pass within 1e-4 mm of it
/// (the f32 storage of the two points that define the line costs ~1e-5 mm), and the hit must
/// lie on the surface. Rays 2 deg off axis must not focus there (coma): a test that would
/// pass for any surface would fail this.
#[test]
fn parabolic_mirror_focuses_axis_parallel_rays() {
    let scene = |tilt_deg: f64| {
        let (s, c) = tilt_deg.to_radians().sin_cos();
        format!(
            r#"
            [[surfaces]]
            name = "silver"
            kind = "mirror"
            reflectance = 1.0
            [[objects]]
            name = "mirror"
            shape = "paraboloid"
            focal_length = 50.0
            diameter = 60.0
            surface = "silver"
            [[sources]]
            name = "beam"
            kind = "beam"
            position = [0.0, 0.0, 100.0]
            direction = [{s}, 0.0, -{c}]
            radius = 29.0
            power_w = 1.0
            [simulation]
            colour = "rgb"
            "#
        )
    };
    let focus = glam::DVec3::new(0.0, 0.0, 50.0);
    let miss = |text: &str| {
        let (_d, map, _s) = traced(text, 2_000);
        let mut worst: f64 = 0.0;
        let mut n = 0;
        for r in map.rays() {
            let r = r.expect("ray");
            let p = &r.vertices;
            if p.len() == 2 {
                continue; // missed the mirror (only the tilted beam does)
            }
            assert_eq!(p.len(), 3, "ray {}: one reflection then out", r.id);
            assert!(p[1].events & Event::SpecularReflection.bit() != 0);
            let (a, b) = (v(p[1].position), v(p[2].position));
            // On the surface: z = r^2 / 4f.
            let on = (a.x * a.x + a.y * a.y) / 200.0 - a.z;
            assert!(on.abs() < 1e-4, "ray {}: hit {a} off the paraboloid", r.id);
            let d = (b - a).normalize_or_zero();
            let w = focus - a;
            worst = worst.max((w - w.dot(d) * d).length());
            n += 1;
        }
        (worst, n)
    };
    let (on_axis, n) = miss(&scene(0.0));
    assert_eq!(n, 2_000, "every ray of the beam meets the mirror");
    println!("axis-parallel: worst distance from the focus {on_axis:.2e} mm");
    assert!(on_axis < 1e-4, "worst {on_axis} mm from the focus");
    let (tilted, _) = miss(&scene(2.0));
    println!("2 deg off axis: worst distance from the focus {tilted:.3} mm");
    assert!(tilted > 1.0, "an off-axis beam focused too: {tilted} mm");
}

/// A Lambertian disc emitter (radius a = 5 mm, 1 W) and a detector 10 mm away, 20 mm square
/// in 4 x 4 cells. The irradiance of a Lambertian disc of radiance L at distance d and radius
/// rho off its axis is (pi L / 2) (1 - (d^2 + rho^2 - a^2) / sqrt((d^2 + rho^2 + a^2)^2 -
/// 4 a^2 rho^2)), on the axis pi L a^2 / (a^2 + d^2) (Modest, Radiative Heat Transfer); each
/// cell's exact flux is that integrated over the cell (400 x 400 midpoints: converged to
/// 1e-6), and each measured cell must be within 4 of its standard errors. The four central
/// cells touch the axis: the on-axis irradiance times their area would overstate them by 22 %,
/// which is why bins are compared with their integrals.
#[test]
fn lambertian_disc_irradiance_on_and_off_axis() {
    let (a, d, p) = (5.0f64, 10.0f64, 1.0f64);
    let rays = 400_000u64;
    let (_dir, map, _s) = traced(
        r#"
        [[sources]]
        name = "led"
        kind = "lambertian"
        position = [0.0, 0.0, 0.0]
        direction = [0.0, 0.0, 1.0]
        radius = 5.0
        power_w = 1.0
        [[detectors]]
        name = "screen"
        center = [0.0, 0.0, 10.0]
        normal = [0.0, 0.0, -1.0]
        size = [20.0, 20.0]
        resolution = [4, 4]
        [simulation]
        colour = "rgb"
        save = 0
        "#,
        rays,
    );
    let radiance = p / (std::f64::consts::PI * std::f64::consts::PI * a * a);
    let e = |rho: f64| {
        let s = d * d + rho * rho + a * a;
        std::f64::consts::FRAC_PI_2
            * radiance
            * (1.0 - (d * d + rho * rho - a * a) / (s * s - 4.0 * a * a * rho * rho).sqrt())
    };
    let on_axis = std::f64::consts::PI * radiance * a * a / (a * a + d * d);
    assert!((e(0.0) - on_axis).abs() < 1e-12 * on_axis);
    let grid = raymap_format::detector::detector_grid(&map, "screen").expect("grid");
    let (w, m) = (5.0, 400);
    let mut worst: f64 = 0.0;
    for cy in 0..4 {
        for cx in 0..4 {
            let (x0, y0) = (-10.0 + w * cx as f64, -10.0 + w * cy as f64);
            let h = w / m as f64;
            let mut exact = 0.0;
            for i in 0..m {
                for j in 0..m {
                    let (x, y) = (x0 + (i as f64 + 0.5) * h, y0 + (j as f64 + 0.5) * h);
                    exact += e(x.hypot(y)) * h * h;
                }
            }
            let k = cy * 4 + cx;
            let (got, se) = (grid.flux_w[k], grid.std_error_w[k]);
            let z = (got - exact) / se;
            worst = worst.max(z.abs());
            assert!(
                z.abs() < 4.0,
                "cell ({cx}, {cy}): {got} W vs exact {exact} +- {se} ({z:.2} sigma)"
            );
            if (1..=2).contains(&cx) && (1..=2).contains(&cy) {
                let centre_value = on_axis * w * w;
                assert!(
                    centre_value > 1.2 * exact,
                    "the irradiance falls off the axis"
                );
                println!(
                    "central cell: {got:.6} W, exact integral {exact:.6}, on-axis irradiance x area {centre_value:.6}"
                );
            }
        }
    }
    println!("worst cell {worst:.2} sigma");
}

/// A vendor glass's internal transmittance is its absorption by wavelength: a 10 mm slab of
/// SCHOTT N-SF57 at normal incidence, one wavelength per run. With the internal
/// transmittance T of 10 mm (SCHOTT's table: 0.732999 at 400 nm, 0.990736 at 700 nm) and
/// R = ((n - 1) / (n + 1))^2 at each face, a ray that enters is absorbed in the bulk with
/// probability (1 - T) / (1 - R T) (absorbed on a pass, or reflected and the same again), so
/// the absorbed fraction of the beam is (1 - R) (1 - T) / (1 - R T).
#[test]
fn a_catalogue_glass_absorbs_by_its_internal_transmittance() {
    let glass = raymap_engine::glass::vendor("SCHOTT")
        .and_then(|c| c.glass("N-SF57"))
        .expect("SCHOTT N-SF57");
    for (nm, t) in [(400.0, 0.732999), (700.0, 0.990736)] {
        let text = format!(
            r#"
            [[media]]
            name = "flint"
            glass = "N-SF57"
            catalogue = "SCHOTT"
            [[objects]]
            name = "slab"
            shape = "box"
            size = [40.0, 40.0, 10.0]
            medium = "flint"
            [[sources]]
            name = "beam"
            kind = "beam"
            position = [0.0, 0.0, -10.0]
            direction = [0.0, 0.0, 1.0]
            radius = 5.0
            power_w = 1.0
            [simulation]
            colour = "spectral"
            wavelengths_nm = [{nm}]
            save = 0
            "#
        );
        let n_rays = 200_000;
        let (_d, _map, s) = traced(&text, n_rays);
        let n = glass.index(nm);
        let r = ((n - 1.0) / (n + 1.0)).powi(2);
        let expected = (1.0 - r) * (1.0 - t) / (1.0 - r * t);
        let got = ended(&s, "bulk_absorbed") as f64 / n_rays as f64;
        let sigma = binomial_sigma(expected, n_rays);
        assert!(
            (got - expected).abs() < 4.0 * sigma,
            "{nm} nm: absorbed {got}, expected {expected} +- {sigma}"
        );
    }
}

/// A lens surface written as an asphere with every term zero is the spherical surface: the
/// lens example with its first element in `front`/`back` tables traces to the same files,
/// byte for byte, as with `r1`/`r2`.
#[test]
fn a_sphere_written_as_an_asphere_traces_bit_for_bit() {
    let root = super::root();
    let text = std::fs::read_to_string(root.join("examples/lens.toml")).expect("lens example");
    let tables = text.replacen(
        "r1 = 22.0\nr2 = -435.0\n",
        "front = { radius = 22.0, conic = 0.0, aspheric = [0.0, 0.0, 0.0], clear_diameter = 16.0 }\nback = { radius = -435.0, conic = 0.0 }\n",
        1,
    );
    assert_ne!(text, tables, "the example's first element moved");
    let dir = tempfile::tempdir().expect("tmp");
    let mut maps = Vec::new();
    for (k, t) in [&text, &tables].into_iter().enumerate() {
        let out = dir.path().join(format!("m{k}"));
        let opts = TraceOptions {
            rays: Some(30_000),
            ..Default::default()
        };
        trace(&scene(t), &out, &opts).expect("trace");
        maps.push(super::files(&out));
    }
    assert!(maps[0].len() > 4);
    assert_eq!(maps[0], maps[1]);
}
