//! Where the writer's time goes: re-encode the row groups of an existing ray map's table in
//! memory with several Parquet writer settings, then each column alone with the format's
//! own settings, and print nanoseconds and bytes per row (best of 3, or of `WRITER_COSTS_REPEATS`), for parquet-rs's
//! `ArrowWriter` and the format's own encoder side by side.
//!
//! `cargo run --release -p raymap-format --example writer_costs -- MAP [PARTS] [TABLE]`
//! (PARTS: how many part files to load, default 4; TABLE: default `segments`). With
//! `WRITER_COSTS_FLAT_ONLY=1` only the format's encoder runs (for profiling it alone).

use std::time::Instant;

use arrow_array::RecordBatch;
use parquet::arrow::ArrowWriter;
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use parquet::basic::{Compression, ZstdLevel};
use parquet::file::properties::{EnabledStatistics, WriterProperties};
use raymap_format::encode::FlatWriter;

/// Rows per batch, about a traced chunk's (8,192 rays of ~8 vertices), so that the encoders
/// see the row group sizes a trace writes.
const CHUNK_ROWS: usize = 65_536;

/// The rows of the first `parts` files of a table directory, in batches of [`CHUNK_ROWS`].
fn load(dir: &str, parts: usize) -> Vec<Vec<RecordBatch>> {
    let mut names: Vec<_> = std::fs::read_dir(dir)
        .expect("table directory")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "parquet"))
        .collect();
    names.sort();
    names
        .into_iter()
        .take(parts)
        .map(|p| {
            let f = std::fs::File::open(&p).expect("part file");
            ParquetRecordBatchReaderBuilder::try_new(f)
                .expect("parquet")
                .with_batch_size(CHUNK_ROWS)
                .build()
                .expect("reader")
                .map(|b| b.expect("batch"))
                .collect()
        })
        .collect()
}

/// The format's own settings of `table` with compression, statistics or dictionaries changed
/// (`None`: as the format has them).
fn variant(
    ours: &WriterProperties,
    compression: Option<Compression>,
    stats: Option<EnabledStatistics>,
    dictionary: Option<bool>,
) -> WriterProperties {
    let mut b = ours.clone().into_builder();
    if let Some(c) = compression {
        b = b.set_compression(c);
    }
    if let Some(s) = stats {
        b = b.set_statistics_enabled(s);
    }
    if let Some(d) = dictionary {
        b = b.set_dictionary_enabled(d);
    }
    b.build()
}

/// Runs per measurement (`WRITER_COSTS_REPEATS`, default 3); the best is kept.
fn repeats() -> usize {
    std::env::var("WRITER_COSTS_REPEATS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(3)
}

/// Best of [`repeats`]: nanoseconds and bytes per row of writing every part with `p`, by parquet-rs's
/// `ArrowWriter` or (`flat`) the format's own encoder; `None` where the encoder does not
/// take the table (a list column).
fn measure(
    data: &[Vec<RecordBatch>],
    p: &WriterProperties,
    rows: usize,
    flat: bool,
) -> Option<(f64, f64)> {
    let schema = data[0][0].schema();
    let mut best = f64::MAX;
    let mut bytes = 0;
    for _ in 0..repeats() {
        let t = Instant::now();
        bytes = 0;
        for part in data {
            let sink = Vec::with_capacity(8 << 20);
            if flat {
                let mut w = FlatWriter::try_new(sink, schema.clone(), p.clone()).ok()?;
                for b in part {
                    w.write(b).expect("write");
                }
                bytes += w.into_inner().expect("close").len();
            } else {
                if std::env::var_os("WRITER_COSTS_FLAT_ONLY").is_some() {
                    return None;
                }
                let mut w =
                    ArrowWriter::try_new(sink, schema.clone(), Some(p.clone())).expect("writer");
                for b in part {
                    w.write(b).expect("write");
                    w.flush().expect("flush");
                }
                bytes += w.into_inner().expect("close").len();
            }
        }
        best = best.min(t.elapsed().as_secs_f64());
    }
    Some((best * 1e9 / rows as f64, bytes as f64 / rows as f64))
}

fn cell(m: Option<(f64, f64)>) -> String {
    m.map_or_else(
        || "| - | - ".to_string(),
        |(ns, b)| format!("| {ns:.1} | {b:.2} "),
    )
}

/// Nanoseconds per segment row of turning decoded rays back into a chunk's record batches
/// (`ChunkBuilder::push` for each ray, `finish`, then `recycle` as the tracer does), best of [`repeats`] over the first 16 chunks.
fn push_cost(root: &str) -> f64 {
    let map = raymap_format::RayMap::open(root).expect("ray map");
    let mut chunks = Vec::new();
    let mut channels = 0;
    for c in map.chunks().iter().take(16) {
        let batches = map.read_chunk(c).expect("chunk");
        channels = batches.channels;
        chunks.push(raymap_format::record::decode_rays(&batches, root.as_ref()).expect("rays"));
    }
    let rows: usize = chunks.iter().flatten().map(|r| r.vertices.len()).sum();
    let mut b = raymap_format::ChunkBuilder::new(channels);
    let mut best = f64::MAX;
    for _ in 0..repeats() {
        let t = Instant::now();
        for rays in &chunks {
            for r in rays {
                b.push(r).expect("push");
            }
            // As the tracer does: the written batches' buffers serve the next chunk.
            let batches = std::hint::black_box(b.finish().expect("finish"));
            b.recycle(batches);
        }
        best = best.min(t.elapsed().as_secs_f64());
    }
    best * 1e9 / rows as f64
}

fn main() {
    let mut args = std::env::args().skip(1);
    let root = args
        .next()
        .expect("usage: writer_costs MAP [PARTS] [TABLE]");
    let parts: usize = args.next().map_or(4, |s| s.parse().expect("PARTS"));
    let table = args.next().unwrap_or_else(|| "segments".into());
    if table == "segments" {
        println!(
            "building the chunk's columns (ChunkBuilder::push + finish): {:.1} ns per segment row",
            push_cost(&root)
        );
    }
    let data = load(&format!("{root}/{table}"), parts);
    let rows: usize = data.iter().flatten().map(RecordBatch::num_rows).sum();
    println!(
        "{table}: {rows} rows, {} row groups",
        data.iter().map(Vec::len).sum::<usize>()
    );
    let schema = data[0][0].schema();
    let t = raymap_format::Table::from_name(&table).expect("a ray table name");
    let ours = raymap_format::schema::writer_properties(t, &schema, Vec::new());
    let zstd1 = Some(Compression::ZSTD(
        ZstdLevel::try_new(1).expect("zstd level"),
    ));
    let zstd3 = Some(Compression::ZSTD(
        ZstdLevel::try_new(3).expect("zstd level"),
    ));
    let plain = Some(Compression::UNCOMPRESSED);
    let none = Some(EnabledStatistics::None);
    let cases = [
        (
            "the format's (zstd level ZSTD_LEVEL, dictionaries, chunk statistics)",
            ours.clone(),
        ),
        ("zstd 3", variant(&ours, zstd3, None, None)),
        ("zstd 1", variant(&ours, zstd1, None, None)),
        ("zstd 1, no statistics", variant(&ours, zstd1, none, None)),
        (
            "zstd 1, no dictionaries",
            variant(&ours, zstd1, None, Some(false)),
        ),
        ("uncompressed", variant(&ours, plain, None, None)),
        (
            "uncompressed, no dictionaries, no statistics",
            variant(&ours, plain, none, Some(false)),
        ),
    ];
    println!(
        "| settings | ArrowWriter ns/row | bytes/row | format's encoder ns/row | bytes/row |\n|---|---|---|---|---|"
    );
    for (name, p) in &cases {
        let arrow = measure(&data, p, rows, false);
        let flat = measure(&data, p, rows, true);
        let name = name.replace("ZSTD_LEVEL", &raymap_format::schema::ZSTD_LEVEL.to_string());
        println!("| {name} {}{}|", cell(arrow), cell(flat));
    }
    println!(
        "\n| column (the format's settings) | ArrowWriter ns/row | bytes/row | format's encoder ns/row | bytes/row |\n|---|---|---|---|---|"
    );
    for (i, field) in schema.fields().iter().enumerate() {
        let one: Vec<Vec<RecordBatch>> = data
            .iter()
            .map(|part| {
                part.iter()
                    .map(|b| b.project(&[i]).expect("project"))
                    .collect()
            })
            .collect();
        let arrow = measure(&one, &cases[0].1, rows, false);
        let flat = measure(&one, &cases[0].1, rows, true);
        println!("| {} {}{}|", field.name(), cell(arrow), cell(flat));
    }
}
