//! Where the writer's time goes: re-encode the row groups of an existing ray map's table in
//! memory with several Parquet writer settings, then each column alone with the format's
//! own settings, and print nanoseconds and bytes per row (best of 3).
//!
//! `cargo run --release -p raymap-format --example writer_costs -- MAP [PARTS] [TABLE]`
//! (PARTS: how many part files to load, default 4; TABLE: default `segments`).

use std::time::Instant;

use arrow_array::RecordBatch;
use parquet::arrow::ArrowWriter;
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use parquet::basic::{Compression, Encoding, ZstdLevel};
use parquet::file::properties::{EnabledStatistics, WriterProperties, WriterVersion};
use parquet::schema::types::ColumnPath;

/// The row groups of the first `parts` files of a table directory, one batch per group.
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
                .with_batch_size(1 << 30)
                .build()
                .expect("reader")
                .map(|b| b.expect("batch"))
                .collect()
        })
        .collect()
}

fn props(
    level: i32,
    dictionary: bool,
    stats: EnabledStatistics,
    encodings: &[(&str, Encoding)],
) -> WriterProperties {
    let compression = if level == 0 {
        Compression::UNCOMPRESSED
    } else {
        Compression::ZSTD(ZstdLevel::try_new(level).expect("zstd level"))
    };
    let mut b = WriterProperties::builder()
        .set_writer_version(WriterVersion::PARQUET_1_0)
        .set_compression(compression)
        .set_max_row_group_row_count(None)
        .set_statistics_enabled(stats)
        .set_dictionary_enabled(dictionary);
    for (c, e) in encodings {
        b = b
            .set_column_dictionary_enabled(ColumnPath::from(*c), false)
            .set_column_encoding(ColumnPath::from(*c), *e);
    }
    b.build()
}

/// Best of 3: nanoseconds and bytes per row of writing every part with `p`.
fn measure(data: &[Vec<RecordBatch>], p: &WriterProperties, rows: usize) -> (f64, f64) {
    let schema = data[0][0].schema();
    let mut best = f64::MAX;
    let mut bytes = 0;
    for _ in 0..3 {
        let t = Instant::now();
        bytes = 0;
        for part in data {
            let mut w =
                ArrowWriter::try_new(Vec::with_capacity(8 << 20), schema.clone(), Some(p.clone()))
                    .expect("writer");
            for b in part {
                w.write(b).expect("write");
                w.flush().expect("flush");
            }
            bytes += w.into_inner().expect("close").len();
        }
        best = best.min(t.elapsed().as_secs_f64());
    }
    (best * 1e9 / rows as f64, bytes as f64 / rows as f64)
}

fn main() {
    let mut args = std::env::args().skip(1);
    let root = args
        .next()
        .expect("usage: writer_costs MAP [PARTS] [TABLE]");
    let parts: usize = args.next().map_or(4, |s| s.parse().expect("PARTS"));
    let table = args.next().unwrap_or_else(|| "segments".into());
    let data = load(&format!("{root}/{table}"), parts);
    let rows: usize = data.iter().flatten().map(RecordBatch::num_rows).sum();
    println!(
        "{table}: {rows} rows, {} row groups",
        data.iter().map(Vec::len).sum::<usize>()
    );
    let schema = data[0][0].schema();
    // The format's own choices (format/src/schema.rs).
    let ours: Vec<_> = [
        ("ray_id", Encoding::DELTA_BINARY_PACKED),
        ("seg", Encoding::DELTA_BINARY_PACKED),
        ("triangle", Encoding::DELTA_BINARY_PACKED),
        ("x", Encoding::BYTE_STREAM_SPLIT),
        ("y", Encoding::BYTE_STREAM_SPLIT),
        ("z", Encoding::BYTE_STREAM_SPLIT),
        ("flux", Encoding::BYTE_STREAM_SPLIT),
    ]
    .into_iter()
    .filter(|(c, _)| schema.index_of(c).is_ok())
    .collect();
    use EnabledStatistics::{Chunk, None as NoStats};
    let cases = [
        (
            "the format's (zstd 3, dictionaries, chunk statistics)",
            props(3, true, Chunk, &ours),
        ),
        ("zstd 1", props(1, true, Chunk, &ours)),
        ("zstd 1, no statistics", props(1, true, NoStats, &ours)),
        ("zstd 1, no dictionaries", props(1, false, Chunk, &ours)),
        ("uncompressed", props(0, true, Chunk, &ours)),
        (
            "uncompressed, no dictionaries, no statistics",
            props(0, false, NoStats, &ours),
        ),
    ];
    println!("| settings | ns/row | bytes/row |\n|---|---|---|");
    for (name, p) in &cases {
        let (ns, b) = measure(&data, p, rows);
        println!("| {name} | {ns:.1} | {b:.2} |");
    }
    println!("\n| column (the format's settings) | ns/row | bytes/row |\n|---|---|---|");
    for (i, field) in schema.fields().iter().enumerate() {
        let one: Vec<Vec<RecordBatch>> = data
            .iter()
            .map(|part| {
                part.iter()
                    .map(|b| b.project(&[i]).expect("project"))
                    .collect()
            })
            .collect();
        let (ns, b) = measure(&one, &cases[0].1, rows);
        println!("| {} | {ns:.1} | {b:.2} |", field.name());
    }
}
