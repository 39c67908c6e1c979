//! Thin films against an independent implementation: raymap's characteristic-matrix code
//! (`coating::film`) and the `tmm` package (PyPI) compute the s and p amplitudes and powers
//! of the same random stacks; they agree to 1e-9.

use num_complex::Complex64;
use raymap_engine::coating::film::{Layer, stack};
use raymap_engine::rng::Rng;

#[test]
fn random_stacks_agree_with_the_tmm_package() {
    let mut rng = Rng::for_chunk(31, 0);
    let mut cases = Vec::new();
    for i in 0..400 {
        // A fifth of the stacks have one layer (`film::stack` sums those in closed form).
        let count = if i % 5 == 2 {
            1
        } else {
            1 + (rng.uniform() * 9.0) as usize
        };
        // Every fourth stack lossless on a glass (the real-arithmetic path of `stack`).
        let lossless = i % 4 == 1;
        let layers: Vec<Layer> = (0..count)
            .map(|_| {
                if !lossless && rng.uniform() < 0.2 {
                    // A metal film, thin enough to let light through (opaque films are
                    // capped the same way in both: see `film::MAX_DECAY`).
                    Layer {
                        n: Complex64::new(0.05 + rng.uniform() * 2.0, 1.0 + rng.uniform() * 6.0),
                        thickness_nm: 2.0 + rng.uniform() * 30.0,
                    }
                } else {
                    Layer {
                        n: Complex64::new(
                            1.3 + rng.uniform() * 1.2,
                            if lossless { 0.0 } else { rng.uniform() * 0.01 },
                        ),
                        thickness_nm: 5.0 + rng.uniform() * 300.0,
                    }
                }
            })
            .collect();
        let n_in = if i % 2 == 0 { 1.0 } else { 1.5 };
        let n_out = match i % 3 {
            // A bulk metal (a coated mirror), or a glass.
            0 if !lossless => Complex64::new(0.1 + rng.uniform(), 2.0 + rng.uniform() * 6.0),
            _ => Complex64::new(1.4 + rng.uniform() * 0.6, 0.0),
        };
        let deg = rng.uniform() * 85.0;
        let nm = 400.0 + rng.uniform() * 400.0;
        let a = stack(n_in, &layers, n_out, deg.to_radians().cos(), nm);
        let c = |z: Complex64| serde_json::json!([z.re, z.im]);
        cases.push(serde_json::json!({
            "n_in": n_in,
            "layers": layers.iter().map(|l| [l.n.re, l.n.im, l.thickness_nm]).collect::<Vec<_>>(),
            "n_out": c(n_out),
            "deg": deg,
            "nm": nm,
            "rs": c(a.rs), "rp": c(a.rp), "ts": c(a.ts), "tp": c(a.tp),
            "R_s": a.r_s, "R_p": a.r_p, "T_s": a.t_s, "T_p": a.t_p,
        }));
    }
    let dir = tempfile::tempdir().expect("tmp");
    let file = dir.path().join("cases.json");
    std::fs::write(&file, serde_json::to_vec(&cases).expect("json")).expect("write");
    let script =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/scripts/tmm_compare.py");
    let o = std::process::Command::new("python3")
        .arg(&script)
        .arg(&file)
        .arg("1e-9")
        .output()
        .expect("python3 must be installed (see README)");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(o.status.success(), "{text}");
    assert!(text.contains("400 stacks"), "{text}");
    println!("{text}");
}
