//! Synthetic ray maps with every kind of thing a criterion can name, and random criteria.

#![allow(dead_code)]

use proptest::prelude::*;
use raymap_format::*;
use std::path::Path;

pub const OBJECTS: [(&str, &[&str]); 3] = [
    ("lens", &["front", "back", "edge"]),
    ("barrel", &["inner", "outer"]),
    ("guide", &["top", "bottom"]),
];
pub const SURFACES: [&str; 3] = ["glass", "paint", "mirror"];
/// Surface of each face, in OBJECTS order.
const FACE_SURFACES: [&[u16]; 3] = [&[0, 0, 1], &[1, 1], &[2, 0]];
pub const MEDIA: [&str; 3] = ["air", "N-BK7", "PMMA"];
pub const SOURCES: [&str; 2] = ["led", "lamp"];
pub const DETECTORS: [&str; 2] = ["sensor", "eye"];
pub const NON_TERMINAL: [Event; 8] = [
    Event::SpecularReflection,
    Event::DiffuseReflection,
    Event::Refraction,
    Event::DiffuseTransmission,
    Event::TotalInternalReflection,
    Event::Detected,
    Event::Dispersion,
    Event::PassedThrough,
];
pub const TERMINAL: [Event; 5] = [
    Event::SurfaceAbsorption,
    Event::BulkAbsorption,
    Event::LeftScene,
    Event::PathLimit,
    Event::Roulette,
];

pub fn dictionary() -> SceneDictionary {
    SceneDictionary {
        name: "synthetic".into(),
        unit: "mm".into(),
        sources: SOURCES
            .iter()
            .map(|n| SourceEntry {
                name: n.to_string(),
                kind: "point".into(),
                power_w: 1.0,
                params: Default::default(),
            })
            .collect(),
        objects: OBJECTS
            .iter()
            .zip(FACE_SURFACES)
            .map(|((name, faces), surfaces)| ObjectEntry {
                name: name.to_string(),
                kind: "mesh".into(),
                medium: 1,
                faces: faces
                    .iter()
                    .zip(surfaces)
                    .map(|(f, s)| FaceEntry {
                        name: f.to_string(),
                        surface: *s,
                        coating: None,
                        triangles: 4,
                        geometry: None,
                    })
                    .collect(),
            })
            .collect(),
        media: MEDIA
            .iter()
            .map(|n| MediumEntry {
                name: n.to_string(),
                model: "constant".into(),
                n_d: 1.5,
                absorption_per_mm: 0.0,
                params: Default::default(),
            })
            .collect(),
        surfaces: SURFACES
            .iter()
            .map(|n| SurfaceEntry {
                name: n.to_string(),
                kind: "fresnel".into(),
                params: Default::default(),
            })
            .collect(),
        detectors: DETECTORS
            .iter()
            .map(|n| DetectorEntry {
                name: n.to_string(),
                origin: [0.0; 3],
                u_axis: [1.0, 0.0, 0.0],
                v_axis: [0.0, 1.0, 0.0],
                resolution: [8, 8],
                transparent: true,
            })
            .collect(),
        bounds: Bounds {
            center: [0.0; 3],
            radius: 100.0,
        },
    }
}

/// A vertex on some place (or none), with one or two events.
fn vertex(events: u32, place: Option<(u16, u16, u32)>, medium: u16) -> Vertex {
    Vertex {
        object: place.map(|p| p.0),
        face: place.map(|p| p.1),
        triangle: place.and_then(|p| (p.0 == 2).then_some(p.2)),
        position: [0.0, 0.0, 0.0],
        normal: None,
        events,
        medium,
        flux: 0.5,
    }
}

fn place() -> impl Strategy<Value = Option<(u16, u16, u32)>> {
    prop_oneof![
        1 => Just(None),
        4 => (0..3u16).prop_flat_map(|o| {
            let faces = OBJECTS[usize::from(o)].1.len() as u16;
            (Just(o), 0..faces, 0..4u32).prop_map(Some)
        }),
    ]
}

fn events() -> impl Strategy<Value = u32> {
    prop::collection::vec(0..NON_TERMINAL.len(), 1..3)
        .prop_map(|v| v.into_iter().fold(0, |m, i| m | NON_TERMINAL[i].bit()))
}

/// Quantized positions that often sit on the edges of round-number regions.
fn uv() -> impl Strategy<Value = u16> {
    prop_oneof![
        3 => any::<u16>(),
        1 => prop::sample::select(vec![0u16, 6553, 6554, 16384, 32767, 32768, 49151, 65535]),
    ]
}

pub fn ray(id: u64) -> impl Strategy<Value = RayRecord> {
    (
        0..2u16,
        place(),
        prop::collection::vec((events(), place(), 0..3u16), 0..6),
        (0..TERMINAL.len(), place(), 0..3u16),
        prop::collection::vec((0..2u16, uv(), uv()), 0..4),
    )
        .prop_map(move |(source, start, middle, (t, end, end_medium), hits)| {
            let mut vertices = vec![vertex(Event::Emitted.bit(), start, 0)];
            vertices.extend(middle.into_iter().map(|(e, p, m)| vertex(e, p, m)));
            vertices.push(vertex(TERMINAL[t].bit(), end, end_medium));
            let n = vertices.len() as u16;
            let mut hits: Vec<Hit> = hits
                .into_iter()
                .enumerate()
                .map(|(i, (detector, u, v))| Hit {
                    seg: (i as u16 * 3 + u % 5) % n,
                    detector,
                    cell: [u / 8192, v / 8192],
                    cos: 40000,
                    uv: [u, v],
                    flux: 0.25,
                })
                .collect();
            hits.sort_by_key(|h| h.seg);
            RayRecord {
                id,
                source,
                flux_emitted: 1.0,
                vertices,
                colours: vec![],
                hits,
            }
        })
}

pub fn rays(max: usize) -> impl Strategy<Value = Vec<RayRecord>> {
    prop::collection::vec(ray(0), 1..max).prop_map(|mut v| {
        for (i, r) in v.iter_mut().enumerate() {
            r.id = i as u64;
        }
        v
    })
}

/// Write `rays` (ids 0..n) as a map of parts of `part_chunks` chunks of `chunk_rays`.
pub fn write_map(dir: &Path, rays: &[RayRecord], chunk_rays: u32, part_chunks: u32) -> RayMap {
    write_indexed_map(dir, rays, chunk_rays, part_chunks, |_| None)
}

/// [`write_map`] with a path index in the parts where `cap(part)` gives its table's cap
/// (the others are written as before format 1.3: no table, null `rays.path`).
pub fn write_indexed_map(
    dir: &Path,
    rays: &[RayRecord],
    chunk_rays: u32,
    part_chunks: u32,
    cap: impl Fn(u32) -> Option<usize>,
) -> RayMap {
    let mut run = RunInfo::new(ColourSpace::Rgb, 1, rays.len() as u64);
    run.chunk_rays = chunk_rays;
    run.part_chunks = part_chunks;
    let writer = MapWriter::create(dir, Manifest::new(dictionary(), "test"), run).expect("create");
    let per_part = (chunk_rays * part_chunks) as usize;
    for (p, part_rays) in rays.chunks(per_part).enumerate() {
        let mut part = writer.part(p as u32).expect("part");
        let mut b = ChunkBuilder::new(3);
        if let Some(c) = cap(p as u32) {
            b.start_part_capped(0, p as u32, c);
        }
        for chunk in part_rays.chunks(chunk_rays as usize) {
            for r in chunk {
                b.push(r).expect("push");
            }
            part.write_chunk(&b.finish().expect("finish"))
                .expect("write");
        }
        if let Some(paths) = b.take_paths().expect("paths") {
            part.set_paths(paths);
        }
        part.finish().expect("part finish");
    }
    writer
        .finish(rays.len() as u64, Default::default())
        .expect("finish");
    RayMap::open(dir).expect("open")
}

/// A map of `n` rays made by `ray(id)` one chunk at a time (ids 0..n, no path cap), so that
/// a large map is written without holding its rays.
pub fn write_generated_map(
    dir: &Path,
    n: u64,
    chunk_rays: u32,
    part_chunks: u32,
    ray: impl Fn(u64) -> RayRecord,
) -> RayMap {
    let mut run = RunInfo::new(ColourSpace::Rgb, 1, n);
    run.chunk_rays = chunk_rays;
    run.part_chunks = part_chunks;
    let writer = MapWriter::create(dir, Manifest::new(dictionary(), "test"), run).expect("create");
    let per_part = u64::from(chunk_rays * part_chunks);
    for p in 0..n.div_ceil(per_part) {
        let mut part = writer.part(p as u32).expect("part");
        let mut b = ChunkBuilder::new(3);
        b.start_part_capped(0, p as u32, usize::MAX);
        let ids = p * per_part..((p + 1) * per_part).min(n);
        for from in ids.clone().step_by(chunk_rays as usize) {
            for id in from..(from + u64::from(chunk_rays)).min(ids.end) {
                b.push(&ray(id)).expect("push");
            }
            part.write_chunk(&b.finish().expect("finish"))
                .expect("write");
        }
        if let Some(paths) = b.take_paths().expect("paths") {
            part.set_paths(paths);
        }
        part.finish().expect("part finish");
    }
    writer.finish(n, Default::default()).expect("finish");
    RayMap::open(dir).expect("open")
}

/// Random path expressions (the inside of `path(..)`): steps of event sets at places,
/// object and face name patterns, `any`, repetitions, groups and alternations.
pub fn pattern() -> impl Strategy<Value = String> {
    let event = prop::sample::select(Event::ALL.iter().map(|e| e.name()).collect::<Vec<_>>());
    let events = prop_oneof![
        2 => event.clone().prop_map(|e| e.to_string()),
        1 => prop::collection::vec(event.clone(), 2..3).prop_map(|v| v.join("|")),
        1 => prop::collection::vec(event, 2..3).prop_map(|v| v.join("+")),
    ];
    let object = (0..3usize).prop_flat_map(|o| {
        let (name, faces) = OBJECTS[o];
        let stem: String = name.chars().take(2).collect();
        prop_oneof![
            Just(name.to_string()),
            Just(format!("{stem}*")),
            Just("*".to_string()),
            (0..faces.len()).prop_map(move |f| format!("{name}.{}", faces[f])),
            (0..faces.len()).prop_map(move |f| format!("*.{}", faces[f])),
        ]
    });
    let place = prop_oneof![
        3 => object,
        1 => prop::sample::select(MEDIA.to_vec()).prop_map(|m| format!("medium {m}")),
        1 => prop::sample::select(SURFACES.to_vec()).prop_map(|s| format!("surface {s}")),
    ];
    let step = prop_oneof![
        2 => events.clone(),
        2 => (events, place.clone()).prop_map(|(e, p)| format!("{e}({p})")),
        1 => Just("any".to_string()),
        1 => place.prop_map(|p| format!("any({p})")),
    ];
    let quant = prop_oneof![
        3 => Just(String::new()),
        2 => Just("*".to_string()),
        1 => Just("+".to_string()),
        1 => Just("?".to_string()),
        1 => (0..3u32, 0..3u32).prop_map(|(a, b)| format!("{{{a},{}}}", a + b)),
        1 => (0..3u32).prop_map(|a| format!("{{{a},}}")),
    ];
    let item =
        (step, quant.clone()).prop_map(|(s, q)| if q.is_empty() { s } else { format!("({s}){q}") });
    item.prop_recursive(2, 10, 4, move |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 1..4).prop_map(|v| v.join(", ")),
            // Alternatives in parentheses: inside one step `a | b` is an event set, and
            // `a | b+c` an error (docs/criteria.md).
            (prop::collection::vec(inner.clone(), 2..3), quant.clone()).prop_map(|(v, q)| {
                let alts: Vec<String> = v.iter().map(|a| format!("({a})")).collect();
                format!("({}){q}", alts.join(" | "))
            }),
            (prop::collection::vec(inner, 2..4), quant.clone())
                .prop_map(|(v, q)| format!("({}){q}", v.join(", "))),
        ]
    })
}

/// Random criteria in the text syntax, over the names of [`dictionary`].
pub fn criterion() -> impl Strategy<Value = String> {
    let event = prop::sample::select(
        NON_TERMINAL
            .iter()
            .chain(&[Event::Emitted])
            .map(|e| e.name())
            .collect::<Vec<_>>(),
    );
    let events = prop::collection::vec(event, 1..3).prop_map(|v| v.join("|"));
    // `detected(NAME)` names a detector, so a list of events before a place must not start
    // with `detected`.
    let events_at = events.clone().prop_map(|e| {
        if e.starts_with("detected") {
            format!("passed|{e}")
        } else {
            e
        }
    });
    let object = (0..3usize).prop_flat_map(|o| {
        let (name, faces) = OBJECTS[o];
        prop_oneof![
            Just(name.to_string()),
            (0..faces.len()).prop_map(move |f| format!("{name}.{}", faces[f])),
            (0..faces.len(), 0..4u32).prop_map(move |(f, t)| format!("{name}.{}#{t}", faces[f])),
        ]
    });
    let place = prop_oneof![
        3 => object.clone(),
        1 => prop::sample::select(SURFACES.to_vec()).prop_map(|s| format!("surface {s}")),
        1 => prop::sample::select(MEDIA.to_vec()).prop_map(|m| format!("medium {m}")),
        1 => (object, prop::sample::select(MEDIA.to_vec())).prop_map(|(o, m)| format!("{o}, medium {m}")),
    ];
    let count = prop_oneof![
        3 => Just(String::new()),
        1 => (0..4u32).prop_map(|n| format!(" = {n}")),
        1 => (0..4u32).prop_map(|n| format!(" >= {n}")),
        1 => (0..3u32).prop_map(|n| format!(" <= {n}")),
        1 => (0..3u32).prop_map(|n| format!(" != {n}")),
        1 => (0..2u32, 1..4u32).prop_map(|(a, b)| format!(" in {a}..{}", a + b)),
    ];
    let region = prop_oneof![
        Just(String::new()),
        Just(", rect(0.1, 0.1, 0.5, 0.5)".to_string()),
        Just(", ellipse(0.5, 0.5, 0.25, 0.4)".to_string()),
        Just(", rect(0, 0.25, 1, 0.75)".to_string()),
    ];
    let terminal = prop::sample::select(TERMINAL.iter().map(|e| e.name()).collect::<Vec<_>>());
    let leaf = prop_oneof![
        2 => pattern().prop_map(|p| format!("path({p})")),
        1 => prop::sample::select(SOURCES.to_vec()).prop_map(|s| format!("source({s})")),
        1 => (events.clone(), count.clone()).prop_map(|(e, c)| format!("{e}{c}")),
        1 => (events_at, place.clone(), count.clone()).prop_map(|(e, p, c)| format!("{e}({p}){c}")),
        1 => (place.clone(), count.clone()).prop_map(|(p, c)| format!("crossed({p}){c}")),
        1 => (prop::sample::select(DETECTORS.to_vec()), region, count)
            .prop_map(|(d, r, c)| format!("detected({d}{r}){c}")),
        1 => terminal.clone().prop_map(|t| format!("ended({t})")),
        1 => (terminal, place).prop_map(|(t, p)| format!("ended({t}, {p})")),
    ];
    leaf.prop_recursive(3, 12, 3, |inner| {
        prop_oneof![
            inner.clone().prop_map(|c| format!("not ({c})")),
            prop::collection::vec(inner.clone(), 2..4)
                .prop_map(|v| format!("({})", v.join(" and "))),
            prop::collection::vec(inner, 2..4).prop_map(|v| format!("({})", v.join(" or "))),
        ]
    })
}
