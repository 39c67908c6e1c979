//! Tracing throughput with saving on and off, side by side (the saving overhead is their
//! ratio), and the hot paths under it: lens intersection and direction sampling.
//!
//! `cargo bench --bench trace`; the examples are the shipped `examples/*.toml`.

use std::path::Path;

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use glam::DVec3;
use raymap_engine::rng::Rng;
use raymap_engine::sampling::{sample_cosine_hemisphere, sample_uniform_sphere};
use raymap_engine::shapes::Shape;
use raymap_engine::{Scene, TraceOptions, trace};

const RAYS: u64 = 200_000;

fn traces(c: &mut Criterion) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = tempfile::tempdir().expect("tmp");
    for example in ["lens", "prism", "keypad/keypad"] {
        let scene = Scene::load(&root.join(format!("examples/{example}.toml"))).expect("scene");
        let name = example.rsplit('/').next().unwrap_or(example);
        let mut g = c.benchmark_group(format!("trace_{name}"));
        g.sample_size(10);
        g.throughput(Throughput::Elements(RAYS));
        for (label, no_save) in [
            ("saving_off_2_threads", true),
            ("saving_on_2_threads", false),
        ] {
            let out = dir.path().join(format!("{name}-{label}"));
            g.bench_function(label, |b| {
                b.iter_batched(
                    || {
                        let _ = std::fs::remove_dir_all(&out);
                    },
                    |()| {
                        let opts = TraceOptions {
                            rays: Some(RAYS),
                            threads: Some(2),
                            no_save,
                            ..Default::default()
                        };
                        trace(&scene, &out, &opts).expect("trace")
                    },
                    BatchSize::PerIteration,
                )
            });
        }
        g.finish();
    }
}

fn hot_paths(c: &mut Criterion) {
    let mut g = c.benchmark_group("hot_paths");
    let n = 100_000u64;
    g.throughput(Throughput::Elements(n));
    let lens = Shape::Lens {
        r1: Some(22.0),
        r2: Some(-435.0),
        thickness: 3.26,
        aperture: 8.0,
    };
    let mut rng = Rng::for_chunk(1, 0);
    let rays: Vec<(DVec3, DVec3)> = (0..n)
        .map(|_| {
            let [a, b] = rng.uniform2();
            let o = DVec3::new(16.0 * a - 8.0, 16.0 * b - 8.0, -10.0);
            (o, DVec3::new(0.0, 0.0349, 0.9994))
        })
        .collect();
    g.bench_function("lens_intersect", |b| {
        b.iter(|| {
            rays.iter()
                .filter_map(|(o, d)| lens.intersect(*o, *d, 1e-6, f64::INFINITY))
                .count()
        })
    });
    g.bench_function("sample_uniform_sphere", |b| {
        let mut rng = Rng::for_chunk(2, 0);
        b.iter(|| {
            (0..n)
                .map(|_| sample_uniform_sphere(rng.uniform2()).z)
                .sum::<f64>()
        })
    });
    g.bench_function("sample_cosine_hemisphere", |b| {
        let mut rng = Rng::for_chunk(3, 0);
        b.iter(|| {
            (0..n)
                .map(|_| sample_cosine_hemisphere(rng.uniform2()).z)
                .sum::<f64>()
        })
    });
    g.finish();
}

criterion_group!(benches, traces, hot_paths);
criterion_main!(benches);
