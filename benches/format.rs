//! Ray-map write/read throughput and bytes per segment on a synthetic ray population shaped
//! like a lens objective's: 9 vertex rows per ray, spectral with 10 wavelengths (white at
//! emission, one wavelength after the first refraction), ~5% of segments with a detector hit,
//! vertices on a stack of spherical surfaces, normals implied by the face geometry.
//!
//! `cargo bench --bench format` prints the storage table first, then criterion's timings.

use std::path::Path;

use criterion::{Criterion, Throughput, criterion_group};
use raymap_engine::rng::Rng;
use raymap_format::{
    ChunkBuilder, ColourChange, ColourSpace, Event, Hit, Manifest, MapWriter, RayMap, RayRecord,
    RunInfo, SceneDictionary, Table, Vertex,
};

const WAVELENGTHS: usize = 10;
const VERTICES: usize = 9;

/// Ray `id` of the population, deterministic.
fn synthetic_ray(id: u64, rng: &mut Rng) -> RayRecord {
    let mut r = RayRecord {
        id,
        source: (id % 3) as u16,
        flux_emitted: 1e-6,
        ..Default::default()
    };
    // A beam of radius 10 mm, 2 degrees off axis, through 8 surfaces spaced 6 mm apart with
    // radii of curvature +-40 mm.
    let (mut x, mut y) = (20.0 * rng.uniform() - 10.0, 20.0 * rng.uniform() - 10.0);
    let (mut dx, dy) = (0.035, 0.0);
    for k in 0..VERTICES {
        let z = if k == 0 {
            -10.0
        } else {
            let rc = if k % 2 == 1 { 40.0 } else { -40.0 };
            let r2 = x * x + y * y;
            6.0 * k as f64 + rc - rc.signum() * (rc * rc - r2).max(0.0).sqrt()
        };
        let last = k == VERTICES - 1;
        let events = match k {
            0 => Event::Emitted.bit(),
            _ if last => {
                if rng.uniform() < 0.5 {
                    Event::SurfaceAbsorption.bit()
                } else {
                    Event::LeftScene.bit()
                }
            }
            1 => Event::Refraction.bit() | Event::Dispersion.bit(),
            _ if rng.uniform() < 0.05 => Event::SpecularReflection.bit(),
            _ => Event::Refraction.bit(),
        };
        r.vertices.push(Vertex {
            object: (k > 0).then_some(((k - 1) / 2) as u16),
            face: (k > 0).then_some(((k - 1) % 2) as u16),
            triangle: None,
            position: [x as f32, y as f32, z as f32],
            normal: None,
            events,
            medium: (k % 2) as u16,
            flux: 1e-6,
        });
        // Refraction bends the ray towards the axis a little.
        dx -= 0.002 * x / 10.0;
        x += 6.0 * dx + 0.01 * (rng.uniform() - 0.5);
        y += 6.0 * (dy - 0.002 * y / 10.0) + 0.01 * (rng.uniform() - 0.5);
    }
    r.colours.push(ColourChange {
        seg: 0,
        channels: vec![6554; WAVELENGTHS],
    });
    let mut one = vec![0u16; WAVELENGTHS];
    one[(rng.uniform() * WAVELENGTHS as f64) as usize] = 65535;
    r.colours.push(ColourChange {
        seg: 1,
        channels: one,
    });
    // 5% of segments carry a hit: on average 0.45 per ray, mostly the last segment.
    let mut seg = 0;
    while seg < VERTICES as u16 - 1 {
        if rng.uniform() < 0.05 {
            let (u, v) = (rng.uniform(), rng.uniform());
            r.hits.push(Hit {
                seg,
                detector: 0,
                cell: [(u * 256.0) as u16, (v * 256.0) as u16],
                cos: raymap_format::quant::quantize_unit((0.95 + 0.05 * rng.uniform()) as f32),
                uv: [
                    raymap_format::quant::quantize_unit(u as f32),
                    raymap_format::quant::quantize_unit(v as f32),
                ],
                flux: 1e-6,
            });
        }
        seg += 1;
    }
    r
}

fn population(n: u64) -> Vec<RayRecord> {
    let mut rng = Rng::for_chunk(1, 0);
    (0..n).map(|i| synthetic_ray(i, &mut rng)).collect()
}

fn write(root: &Path, rays: &[RayRecord], quantum: Option<f32>) {
    write_threads(root, rays, quantum, 1)
}

/// Write the map with `threads` writers, each encoding and compressing its own parts.
fn write_threads(root: &Path, rays: &[RayRecord], quantum: Option<f32>, threads: usize) {
    let _ = std::fs::remove_dir_all(root);
    let colour = ColourSpace::Spectral {
        wavelengths_nm: (0..WAVELENGTHS).map(|i| 420.0 + 30.0 * i as f32).collect(),
    };
    let info = RunInfo::new(colour, 1, rays.len() as u64);
    let (chunk_rays, part_chunks) = (info.chunk_rays as usize, info.part_chunks as usize);
    let w = MapWriter::create(
        root,
        Manifest::new(SceneDictionary::default(), "bench"),
        info,
    )
    .expect("create");
    let parts: Vec<&[RayRecord]> = rays.chunks(chunk_rays * part_chunks).collect();
    std::thread::scope(|s| {
        for t in 0..threads {
            let (w, parts) = (&w, &parts);
            std::thread::Builder::new()
                .name(format!("bench-writer-{t}"))
                .spawn_scoped(s, move || {
                    let mut b = ChunkBuilder::new(WAVELENGTHS);
                    b.set_position_quantum(quantum).expect("quantum");
                    for (p, part_rays) in parts.iter().enumerate().filter(|(p, _)| p % threads == t)
                    {
                        let mut part = w.part(p as u32).expect("part");
                        for chunk in part_rays.chunks(chunk_rays) {
                            for r in chunk {
                                b.push(r).expect("push");
                            }
                            part.write_chunk(&b.finish().expect("finish"))
                                .expect("write");
                        }
                        part.finish().expect("commit");
                    }
                })
                .expect("spawn");
        }
    });
    w.finish(rays.len() as u64, Default::default())
        .expect("finish");
}

fn storage_report(rays: &[RayRecord]) {
    let dir = tempfile::tempdir().expect("tmp");
    let segments: u64 = rays.iter().map(|r| r.vertices.len() as u64).sum();
    println!(
        "storage: {} rays, {segments} segment rows, spectral {WAVELENGTHS} wavelengths",
        rays.len()
    );
    // Scene size ~60 mm: 1e-6 of it is 6e-5 mm, rounded down to 2^-15 = 3.05e-5 mm.
    for (label, quantum) in [
        ("f32 positions", None),
        ("positions quantized to 1e-6 of 60 mm", Some(6e-5f32)),
    ] {
        let root = dir.path().join("m");
        write(&root, rays, quantum);
        let map = RayMap::open(&root).expect("open");
        let mut total = 0u64;
        let mut line = Vec::new();
        for t in Table::ALL {
            let bytes: u64 = map.parts().iter().map(|p| p.file(t).bytes).sum();
            total += bytes;
            line.push(format!(
                "{} {:.3}",
                t.name(),
                bytes as f64 / segments as f64
            ));
        }
        println!(
            "  {label}: {:.3} bytes/segment in all ({})",
            total as f64 / segments as f64,
            line.join(", ")
        );
        let mut cols: Vec<(String, i64)> = Vec::new();
        for t in Table::ALL {
            for p in map.parts() {
                for rg in p.file(t).metadata().row_groups() {
                    for c in rg.columns() {
                        let name = format!("{}.{}", t.name(), c.column_path().string());
                        match cols.iter_mut().find(|x| x.0 == name) {
                            Some(x) => x.1 += c.compressed_size(),
                            None => cols.push((name, c.compressed_size())),
                        }
                    }
                }
            }
        }
        cols.sort_by_key(|c| -c.1);
        let top: Vec<String> = cols
            .iter()
            .take(10)
            .map(|(n, b)| format!("{n} {:.3}", *b as f64 / segments as f64))
            .collect();
        println!("    largest columns (bytes/segment): {}", top.join(", "));
    }
}

fn benches(c: &mut Criterion) {
    let rays = population(80_000);
    let segments: u64 = rays.iter().map(|r| r.vertices.len() as u64).sum();
    let dir = tempfile::tempdir().expect("tmp");
    let mut g = c.benchmark_group("format");
    g.sample_size(10);
    g.throughput(Throughput::Elements(segments));
    g.bench_function("encode_chunks_in_memory", |b| {
        let mut builder = ChunkBuilder::new(WAVELENGTHS);
        b.iter(|| {
            for chunk in rays.chunks(8192) {
                for r in chunk {
                    builder.push(r).expect("push");
                }
                std::hint::black_box(builder.finish().expect("finish"));
            }
        })
    });
    let root = dir.path().join("w");
    g.bench_function("write_map_1_thread", |b| {
        b.iter(|| write(&root, &rays, None))
    });
    g.bench_function("write_map_2_threads", |b| {
        b.iter(|| write_threads(&root, &rays, None, 2))
    });
    write(&root, &rays, None);
    g.bench_function("read_decode_all_rays", |b| {
        b.iter(|| {
            let map = RayMap::open(&root).expect("open");
            std::hint::black_box(
                map.rays()
                    .map(|r| r.expect("ray").vertices.len())
                    .sum::<usize>(),
            )
        })
    });
    g.bench_function("read_two_segment_columns", |b| {
        b.iter(|| {
            let map = RayMap::open(&root).expect("open");
            let mut n = 0;
            for p in map.parts() {
                for batch in map
                    .read(Table::Segments, p, None, Some(&["object", "events"]))
                    .expect("read")
                {
                    n += batch.num_rows();
                }
            }
            std::hint::black_box(n)
        })
    });
    g.finish();
}

criterion_group!(group, benches);

fn main() {
    storage_report(&population(200_000));
    group();
    criterion::Criterion::default()
        .configure_from_args()
        .final_summary();
}
