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
use parquet::basic::{Compression, ZstdLevel};
use parquet::file::properties::{EnabledStatistics, WriterProperties};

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
    let t = raymap_format::Table::from_name(&table).expect("a ray table name");
    let ours = raymap_format::schema::writer_properties(t, &schema, Vec::new());
    let zstd1 = Some(Compression::ZSTD(
        ZstdLevel::try_new(1).expect("zstd level"),
    ));
    let plain = Some(Compression::UNCOMPRESSED);
    let none = Some(EnabledStatistics::None);
    let cases = [
        (
            "the format's (zstd 3, dictionaries, chunk statistics)",
            ours.clone(),
        ),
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
