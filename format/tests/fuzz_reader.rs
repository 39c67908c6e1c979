//! Mutated part files never panic the reader: opening and verifying a map whose files had
//! random bytes overwritten, inserted or cut either works or names the damaged file.
//! A bounded proptest run (CI-sized); failing inputs are kept by proptest under
//! `proptest-regressions/` next to this file.

use std::path::Path;

use proptest::prelude::*;
use raymap_format::*;

fn small_map(root: &Path) {
    let mut info = RunInfo::new(ColourSpace::Rgb, 1, 40);
    info.chunk_rays = 10;
    info.part_chunks = 2;
    let w = MapWriter::create(
        root,
        Manifest::new(SceneDictionary::default(), "fuzz"),
        info,
    )
    .expect("create");
    let mut b = ChunkBuilder::new(3);
    for p in 0..2u32 {
        let mut part = w.part(p).expect("part");
        for c in 0..2u64 {
            for i in 0..10u64 {
                let id = u64::from(p) * 20 + c * 10 + i;
                let v = Vertex {
                    object: Some(1),
                    face: Some(0),
                    triangle: None,
                    position: [id as f32, 1.0, 2.0],
                    normal: None,
                    events: 1,
                    medium: 0,
                    flux: 1.0,
                };
                b.push(&RayRecord {
                    id,
                    source: 0,
                    flux_emitted: 1.0,
                    vertices: vec![
                        v,
                        Vertex {
                            events: Event::LeftScene.bit(),
                            normal: Some([0, 0, 32767]),
                            ..v
                        },
                    ],
                    colours: vec![ColourChange {
                        seg: 0,
                        channels: vec![30000, 20000, 15535],
                    }],
                    hits: if i % 3 == 0 {
                        vec![Hit {
                            seg: 0,
                            detector: 0,
                            cell: [1, 1],
                            cos: 1,
                            uv: [2, 3],
                            flux: 1.0,
                        }]
                    } else {
                        vec![]
                    },
                })
                .expect("push");
            }
            part.write_chunk(&b.finish().expect("finish"))
                .expect("write");
        }
        part.finish().expect("commit");
    }
    w.finish(40, Default::default()).expect("finish");
}

#[derive(Debug, Clone)]
enum Mutation {
    Overwrite { at: usize, bytes: Vec<u8> },
    Truncate { keep: usize },
    Insert { at: usize, bytes: Vec<u8> },
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), prop::collection::vec(any::<u8>(), 1..16))
            .prop_map(|(at, bytes)| Mutation::Overwrite { at, bytes }),
        any::<usize>().prop_map(|keep| Mutation::Truncate { keep }),
        (any::<usize>(), prop::collection::vec(any::<u8>(), 1..8))
            .prop_map(|(at, bytes)| Mutation::Insert { at, bytes }),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn mutated_files_never_panic(table in 0usize..4, part in 0u32..2, muts in prop::collection::vec(mutation(), 1..4)) {
        let dir = tempfile::tempdir().map_err(|e| TestCaseError::fail(e.to_string()))?;
        let root = dir.path().join("m");
        small_map(&root);
        let t = Table::ALL[table];
        let path = root.join(t.name()).join(format!("part-0000-{part:06}.parquet"));
        let mut bytes = std::fs::read(&path).map_err(|e| TestCaseError::fail(e.to_string()))?;
        for m in muts {
            match m {
                Mutation::Overwrite { at, bytes: b } => {
                    let at = at % bytes.len();
                    for (i, x) in b.iter().enumerate() {
                        if let Some(y) = bytes.get_mut(at + i) { *y = *x; }
                    }
                }
                Mutation::Truncate { keep } => bytes.truncate(keep % bytes.len()),
                Mutation::Insert { at, bytes: b } => {
                    let at = at % (bytes.len() + 1);
                    bytes.splice(at..at, b);
                }
            }
            if bytes.is_empty() { break; }
        }
        std::fs::write(&path, &bytes).map_err(|e| TestCaseError::fail(e.to_string()))?;
        // Must not panic; errors must name the file.
        match RayMap::open_with(&root, OpenOptions { skip_damaged: true, ..OpenOptions::default() }) {
            Ok(map) => {
                let (problems, _) = map.verify();
                for p in problems.iter().chain(map.damaged()) {
                    prop_assert!(p.to_string().contains("part-0000-"), "{p}");
                }
            }
            Err(e) => prop_assert!(e.to_string().contains("part-0000-"), "{e}"),
        }
    }
}
