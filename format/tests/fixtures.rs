//! Maps written by earlier versions of the format stay readable: each version's fixture is
//! committed under `tests/data/<version>/` and compared with the rays that made it.
//!
//! The fixture of the current version is written by `regenerate_fixture` (ignored; run it
//! by hand with `cargo test -p raymap-format --test fixtures -- --ignored` only when a *new*
//! format version is introduced, into a new directory; never overwrite an old one).

use std::path::{Path, PathBuf};

use raymap_format::*;

fn fixture_dir(version: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(version)
        .join("small.raymap")
}

/// The rays of the fixture: 12 RGB rays then 8 spectral rays (an appended run), with hits,
/// colour changes, a single-wavelength colour, null and stored normals.
fn fixture_rays(run: usize) -> Vec<RayRecord> {
    let (n, channels, first) = if run == 0 {
        (12u64, 3usize, 0u64)
    } else {
        (8, 5, 12)
    };
    (0..n)
        .map(|i| {
            let id = first + i;
            let k = id as f32;
            let v0 = Vertex {
                object: None,
                face: None,
                triangle: None,
                position: [k, 0.5, -1.0],
                normal: None,
                events: Event::Emitted.bit(),
                medium: 0,
                flux: 0.25,
            };
            let v1 = Vertex {
                object: Some(1),
                face: Some(2),
                triangle: Some(id as u32),
                position: [k, 1.5, 2.0],
                normal: Some([0, -32767, 0]),
                events: Event::Refraction.bit() | Event::Dispersion.bit(),
                medium: 1,
                flux: 0.25,
            };
            let v2 = Vertex {
                object: None,
                face: None,
                triangle: None,
                position: [k, 3.0, 50.0],
                normal: Some([0, 23170, 23170]),
                events: Event::LeftScene.bit(),
                medium: 0,
                flux: 0.25,
            };
            let mut white = vec![65535 / channels as u16; channels];
            white[0] += 1;
            let mut one = vec![0u16; channels];
            one[(id as usize) % channels] = u16::MAX;
            RayRecord {
                id,
                source: (id % 2) as u16,
                flux_emitted: 0.25,
                vertices: vec![v0, v1, v2],
                colours: vec![
                    ColourChange {
                        seg: 0,
                        channels: white,
                    },
                    ColourChange {
                        seg: 1,
                        channels: one,
                    },
                ],
                hits: if id % 3 == 0 {
                    vec![Hit {
                        seg: 1,
                        detector: 0,
                        cell: [id as u16, 2],
                        cos: 60000,
                        uv: [1000, 2000],
                        flux: 0.25,
                    }]
                } else {
                    vec![]
                },
            }
        })
        .collect()
}

#[test]
#[ignore = "writes the current version's fixture; run by hand for a new format version"]
fn regenerate_fixture() -> Result<()> {
    let root = fixture_dir(FORMAT_VERSION);
    let _ = std::fs::remove_dir_all(&root);
    std::fs::create_dir_all(root.parent().expect("parent")).map_err(|e| Error::InvalidInput {
        detail: e.to_string(),
    })?;
    for run in 0..2 {
        let rays = fixture_rays(run);
        let colour = if run == 0 {
            ColourSpace::Rgb
        } else {
            ColourSpace::Spectral {
                wavelengths_nm: vec![450.0, 500.0, 550.0, 600.0, 650.0],
            }
        };
        let mut info = RunInfo::new(colour.clone(), 5, rays.len() as u64);
        info.chunk_rays = 4;
        info.part_chunks = 2;
        let w = if run == 0 {
            MapWriter::create(
                &root,
                Manifest::new(SceneDictionary::default(), "fixture"),
                info,
            )?
        } else {
            MapWriter::append(&root, info, |_, _| Ok(()))?
        };
        let mut b = ChunkBuilder::new(colour.channels());
        for (p, part) in rays.chunks(8).enumerate() {
            let mut pw = w.part(p as u32)?;
            for chunk in part.chunks(4) {
                for r in chunk {
                    b.push(r)?;
                }
                pw.write_chunk(&b.finish()?)?;
            }
            pw.finish()?;
        }
        w.finish(rays.len() as u64, Default::default())?;
    }
    Ok(())
}

#[test]
fn version_1_0_fixture_reads_back_exactly() -> Result<()> {
    let map = RayMap::open(fixture_dir("1.0"))?;
    assert_eq!(map.manifest().version, Version { major: 1, minor: 0 });
    assert_eq!(map.manifest().runs.len(), 2);
    let expected: Vec<RayRecord> = fixture_rays(0).into_iter().chain(fixture_rays(1)).collect();
    let got: Vec<RayRecord> = map.rays().collect::<Result<_>>()?;
    assert_eq!(got, expected);
    let (problems, rays) = map.verify();
    assert!(problems.is_empty(), "{problems:?}");
    assert_eq!(rays, 20);
    Ok(())
}
