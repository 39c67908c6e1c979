//! The format's own column encoder (`raymap_format::encode::FlatWriter`) against parquet-rs's
//! `ArrowWriter` as the reference: for random columns of every type it writes (nulls, edge
//! values, sorted and random runs), every encoding it takes, with and without zstd and with
//! pages cut short, the file must read back to the same values, and its column-chunk
//! statistics must be those the reference writer computes. pyarrow, a second reader with
//! its own decoders, must read the same table and statistics from both files.

use std::sync::Arc;

use arrow_array::{
    Array, ArrayRef, Float32Array, Float64Array, Int8Array, Int16Array, Int32Array, Int64Array,
    RecordBatch, UInt8Array, UInt16Array, UInt32Array, UInt64Array,
};
use arrow_schema::{DataType, Field, Schema, SchemaRef};
use bytes::Bytes;
use parquet::arrow::ArrowWriter;
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use parquet::basic::{Compression, Encoding, ZstdLevel};
use parquet::file::properties::{EnabledStatistics, WriterProperties, WriterVersion};
use parquet::file::reader::{FileReader, SerializedFileReader};
use parquet::schema::types::ColumnPath;
use proptest::prelude::*;
use raymap_format::encode::FlatWriter;

/// A small deterministic generator (SplitMix64), so a failing case is its seed.
struct Gen(u64);

impl Gen {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    fn below(&mut self, n: u64) -> u64 {
        self.next() % n.max(1)
    }
}

/// `rows` values as raw 64-bit patterns in one of several shapes: constant, few distinct,
/// sorted with small and large steps, uniformly random, or the type's extremes.
fn shape(g: &mut Gen, rows: usize) -> Vec<u64> {
    let mode = g.below(6);
    let mut v = Vec::with_capacity(rows);
    let base = g.next();
    let mut acc = g.next();
    for _ in 0..rows {
        v.push(match mode {
            0 => base,
            1 => base.wrapping_add(g.below(5)),
            2 => {
                acc = acc.wrapping_add(g.below(3));
                acc
            }
            3 => {
                acc = acc.wrapping_add(if g.below(50) == 0 { g.next() } else { 1 });
                acc
            }
            4 => g.next(),
            _ => [
                0,
                1,
                u64::MAX,
                u64::MAX >> 1,
                1 << 63,
                1 << 31,
                (1 << 31) - 1,
            ][g.below(7) as usize],
        });
    }
    v
}

fn validity(g: &mut Gen, rows: usize, nullable: bool) -> Option<Vec<bool>> {
    if !nullable {
        return None;
    }
    let p = [0, 1, 10, 50, 90, 100][g.below(6) as usize];
    Some((0..rows).map(|_| g.below(100) >= p).collect())
}

fn float_of(bits: u64, g: &mut Gen) -> f32 {
    match g.below(12) {
        0 => f32::NAN,
        1 => 0.0,
        2 => -0.0,
        3 => f32::INFINITY,
        4 => f32::NEG_INFINITY,
        5 => (bits % 1000) as f32 * 0.25,
        _ => {
            let f = f32::from_bits(bits as u32);
            if f.is_nan() { 1.5 } else { f }
        }
    }
}

/// A column of `dt` from raw patterns (truncated to the type).
fn column(dt: &DataType, bits: &[u64], valid: Option<Vec<bool>>, g: &mut Gen) -> ArrayRef {
    macro_rules! prim {
        ($arr:ty, $t:ty) => {{
            let values: Vec<Option<$t>> = bits
                .iter()
                .enumerate()
                .map(|(i, &b)| valid.as_ref().is_none_or(|v| v[i]).then_some(b as $t))
                .collect();
            Arc::new(<$arr>::from(values)) as ArrayRef
        }};
    }
    match dt {
        DataType::Int8 => prim!(Int8Array, i8),
        DataType::Int16 => prim!(Int16Array, i16),
        DataType::Int32 => prim!(Int32Array, i32),
        DataType::Int64 => prim!(Int64Array, i64),
        DataType::UInt8 => prim!(UInt8Array, u8),
        DataType::UInt16 => prim!(UInt16Array, u16),
        DataType::UInt32 => prim!(UInt32Array, u32),
        DataType::UInt64 => prim!(UInt64Array, u64),
        DataType::Float32 => {
            let values: Vec<Option<f32>> = bits
                .iter()
                .enumerate()
                .map(|(i, &b)| {
                    let f = float_of(b, g);
                    valid.as_ref().is_none_or(|v| v[i]).then_some(f)
                })
                .collect();
            Arc::new(Float32Array::from(values))
        }
        DataType::Float64 => {
            let values: Vec<Option<f64>> = bits
                .iter()
                .enumerate()
                .map(|(i, &b)| {
                    // The f32 patterns widened, and raw 64-bit patterns (NaNs replaced).
                    let f = match g.below(2) {
                        0 => f64::from(float_of(b, g)),
                        _ => {
                            let f = f64::from_bits(b);
                            if f.is_nan() { -2.5 } else { f }
                        }
                    };
                    valid.as_ref().is_none_or(|v| v[i]).then_some(f)
                })
                .collect();
            Arc::new(Float64Array::from(values))
        }
        other => unreachable!("no generator for {other}"),
    }
}

const TYPES: [DataType; 10] = [
    DataType::Int8,
    DataType::Int16,
    DataType::Int32,
    DataType::Int64,
    DataType::UInt8,
    DataType::UInt16,
    DataType::UInt32,
    DataType::UInt64,
    DataType::Float32,
    DataType::Float64,
];

/// A random schema of `columns` columns and the writer settings to write it with.
fn settings(seed: u64, columns: usize) -> (SchemaRef, WriterProperties) {
    let mut g = Gen(seed);
    let mut fields = Vec::new();
    let compression = match g.below(3) {
        0 => Compression::UNCOMPRESSED,
        l => Compression::ZSTD(ZstdLevel::try_new(l as i32 * 2 - 1).expect("level")),
    };
    let mut props = WriterProperties::builder()
        .set_writer_version(WriterVersion::PARQUET_1_0)
        .set_compression(compression)
        .set_max_row_group_row_count(None)
        .set_statistics_enabled(EnabledStatistics::Chunk);
    for c in 0..columns {
        let dt = TYPES[g.below(TYPES.len() as u64) as usize].clone();
        let nullable = g.below(2) == 0;
        let name = format!("c{c}");
        // A quarter of the columns are lists of non-null items (as `colours.channels`).
        let list = g.below(4) == 0;
        let path = if list {
            ColumnPath::new(vec![name.clone(), "list".into(), "item".into()])
        } else {
            ColumnPath::from(name.as_str())
        };
        let float = matches!(dt, DataType::Float32 | DataType::Float64);
        props = match g.below(if float { 3 } else { 4 }) {
            0 => props.set_column_dictionary_enabled(path, true),
            1 => props
                .set_column_dictionary_enabled(path.clone(), false)
                .set_column_encoding(path, Encoding::PLAIN),
            2 => props
                .set_column_dictionary_enabled(path.clone(), false)
                .set_column_encoding(path, Encoding::BYTE_STREAM_SPLIT),
            _ => props
                .set_column_dictionary_enabled(path.clone(), false)
                .set_column_encoding(path, Encoding::DELTA_BINARY_PACKED),
        };
        let dt = if list {
            DataType::List(Arc::new(Field::new("item", dt, false)))
        } else {
            dt
        };
        fields.push(Field::new(name, dt, nullable));
    }
    (Arc::new(Schema::new(fields)), props.build())
}

/// `rows` random rows of `schema`.
fn data(schema: &SchemaRef, seed: u64, rows: usize) -> RecordBatch {
    let mut g = Gen(seed);
    let arrays = schema
        .fields()
        .iter()
        .map(|f| {
            let valid = validity(&mut g, rows, f.is_nullable());
            match f.data_type() {
                DataType::List(item) => {
                    // 0-4 items a row; null rows hold none.
                    let mut offsets = vec![0i32];
                    for i in 0..rows {
                        let n = if valid.as_ref().is_none_or(|v| v[i]) {
                            g.below(5)
                        } else {
                            0
                        };
                        offsets.push(offsets[i] + n as i32);
                    }
                    let items = offsets[rows] as usize;
                    let bits = shape(&mut g, items);
                    let values = column(item.data_type(), &bits, None, &mut g);
                    let nulls = valid.map(arrow_buffer::NullBuffer::from);
                    Arc::new(arrow_array::ListArray::new(
                        item.clone(),
                        arrow_buffer::OffsetBuffer::new(offsets.into()),
                        values,
                        nulls,
                    )) as ArrayRef
                }
                dt => {
                    let bits = shape(&mut g, rows);
                    column(dt, &bits, valid, &mut g)
                }
            }
        })
        .collect();
    RecordBatch::try_new(schema.clone(), arrays).expect("batch")
}

fn write_flat(batches: &[RecordBatch], props: &WriterProperties, page_rows: usize) -> Bytes {
    let mut w = FlatWriter::try_new(Vec::new(), batches[0].schema(), props.clone())
        .expect("flat writer")
        .with_page_rows(page_rows);
    for b in batches {
        w.write(b).expect("write");
    }
    Bytes::from(w.into_inner().expect("close"))
}

fn write_reference(batches: &[RecordBatch], props: &WriterProperties) -> Bytes {
    let mut out = Vec::new();
    let mut w = ArrowWriter::try_new(&mut out, batches[0].schema(), Some(props.clone()))
        .expect("arrow writer");
    for b in batches {
        if b.num_rows() > 0 {
            w.write(b).expect("write");
            w.flush().expect("flush");
        }
    }
    w.close().expect("close");
    Bytes::from(out)
}

fn read(bytes: &Bytes) -> Vec<RecordBatch> {
    ParquetRecordBatchReaderBuilder::try_new(bytes.clone())
        .expect("parquet")
        .with_batch_size(1 << 20)
        .build()
        .expect("reader")
        .map(|b| b.expect("batch"))
        .collect()
}

/// Floats as their bits, so that NaN compares equal to itself.
fn comparable(a: &ArrayRef) -> ArrayRef {
    if let Some(l) = a.as_any().downcast_ref::<arrow_array::ListArray>() {
        let values = comparable(l.values());
        let item = Arc::new(Field::new("item", values.data_type().clone(), false));
        return Arc::new(arrow_array::ListArray::new(
            item,
            l.offsets().clone(),
            values,
            l.nulls().cloned(),
        ));
    }
    if let Some(f) = a.as_any().downcast_ref::<Float64Array>() {
        return Arc::new(
            f.iter()
                .map(|v| v.map(f64::to_bits))
                .collect::<arrow_array::UInt64Array>(),
        );
    }
    match a.as_any().downcast_ref::<Float32Array>() {
        Some(f) => Arc::new(
            f.iter()
                .map(|v| v.map(f32::to_bits))
                .collect::<UInt32Array>(),
        ),
        None => a.clone(),
    }
}

fn same_rows(written: &[RecordBatch], read: &[RecordBatch]) -> Result<(), TestCaseError> {
    let schema = written[0].schema();
    let concat = |bs: &[RecordBatch]| {
        arrow_select::concat::concat_batches(&schema, bs.iter()).expect("concat")
    };
    let (a, b) = (concat(written), concat(read));
    prop_assert_eq!(a.num_rows(), b.num_rows());
    for (i, (x, y)) in a.columns().iter().zip(b.columns()).enumerate() {
        prop_assert_eq!(
            comparable(x).to_data(),
            comparable(y).to_data(),
            "column {}",
            i
        );
    }
    Ok(())
}

fn same_statistics(flat: &Bytes, reference: &Bytes) -> Result<(), TestCaseError> {
    let f = SerializedFileReader::new(flat.clone()).expect("flat file");
    let r = SerializedFileReader::new(reference.clone()).expect("reference file");
    let (fm, rm) = (f.metadata(), r.metadata());
    prop_assert_eq!(fm.num_row_groups(), rm.num_row_groups());
    for g in 0..fm.num_row_groups() {
        let (fg, rg) = (fm.row_group(g), rm.row_group(g));
        prop_assert_eq!(fg.num_rows(), rg.num_rows());
        for c in 0..fg.num_columns() {
            let (fs, rs) = (fg.column(c).statistics(), rg.column(c).statistics());
            let fs = fs.expect("flat statistics");
            let rs = rs.expect("reference statistics");
            prop_assert_eq!(
                fs.min_bytes_opt(),
                rs.min_bytes_opt(),
                "min of column {}",
                c
            );
            prop_assert_eq!(
                fs.max_bytes_opt(),
                rs.max_bytes_opt(),
                "max of column {}",
                c
            );
            prop_assert_eq!(
                fs.null_count_opt(),
                rs.null_count_opt(),
                "nulls of column {}",
                c
            );
            prop_assert_eq!(fg.column(c).num_values(), rg.column(c).num_values());
            prop_assert_eq!(fg.column(c).compression(), rg.column(c).compression());
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 500, .. ProptestConfig::default() })]

    #[test]
    fn flat_writer_matches_the_reference(
        seed in any::<u64>(),
        groups in prop::collection::vec(0usize..700, 1..4),
        columns in 1usize..6,
        page_rows in prop_oneof![Just(usize::MAX), 1usize..300],
    ) {
        let (schema, props) = settings(seed, columns);
        let batches: Vec<RecordBatch> = groups
            .iter()
            .enumerate()
            .map(|(i, &rows)| data(&schema, seed ^ (i as u64 + 1), rows))
            .collect();
        let flat = write_flat(&batches, &props, page_rows);
        let reference = write_reference(&batches, &props);
        let nonempty: Vec<RecordBatch> =
            batches.iter().filter(|b| b.num_rows() > 0).cloned().collect();
        if !nonempty.is_empty() {
            same_rows(&nonempty, &read(&flat))?;
        }
        same_statistics(&flat, &reference)?;
    }
}

/// pyarrow (C++ decoders, not parquet-rs's) reads the same rows and statistics from the flat
/// writer's file as from the reference writer's, for 40 random files with pages cut short,
/// with its own check of the flat writer's page CRC-32s on.
#[test]
fn pyarrow_reads_what_the_reference_reads() {
    let dir = tempfile::tempdir().expect("tmp");
    let mut files = Vec::new();
    for seed in 0..40u64 {
        let (schema, props) = settings(seed * 7919, 6);
        let batches: Vec<RecordBatch> = (0..3)
            .map(|i| {
                data(
                    &schema,
                    seed * 31 + i,
                    50 + (seed as usize * 37 + i as usize * 101) % 900,
                )
            })
            .collect();
        let flat = dir.path().join(format!("flat-{seed}.parquet"));
        let reference = dir.path().join(format!("ref-{seed}.parquet"));
        std::fs::write(&flat, write_flat(&batches, &props, 64 + seed as usize * 13))
            .expect("write");
        std::fs::write(&reference, write_reference(&batches, &props)).expect("write");
        files.push((flat, reference));
    }
    let script = r#"
import sys
import pyarrow as pa, pyarrow.parquet as pq
def view(k):
    if pa.types.is_float32(k.type):
        return k.view(pa.uint32())
    if pa.types.is_float64(k.type):
        return k.view(pa.uint64())
    if pa.types.is_list(k.type) and pa.types.is_float32(k.type.value_type):
        return k.view(pa.list_(pa.field("item", pa.uint32(), nullable=False)))
    if pa.types.is_list(k.type) and pa.types.is_float64(k.type.value_type):
        return k.view(pa.list_(pa.field("item", pa.uint64(), nullable=False)))
    return k
def bits(t):
    cols = [pa.chunked_array([view(k) for k in c.chunks]) if len(c.chunks) else c for c in t.columns]
    return pa.table(cols, names=t.column_names)
args = sys.argv[1:]
for flat, ref in zip(args[::2], args[1::2]):
    # The flat writer's pages carry CRC-32s; pyarrow checks them here.
    a, b = pq.read_table(flat, page_checksum_verification=True), pq.read_table(ref)
    assert a.schema.equals(b.schema), (flat, a.schema, b.schema)
    assert bits(a).equals(bits(b)), flat
    ma, mb = pq.ParquetFile(flat).metadata, pq.ParquetFile(ref).metadata
    assert ma.num_row_groups == mb.num_row_groups, flat
    for g in range(ma.num_row_groups):
        for c in range(ma.num_columns):
            sa, sb = ma.row_group(g).column(c).statistics, mb.row_group(g).column(c).statistics
            assert (sa.has_min_max, sa.null_count) == (sb.has_min_max, sb.null_count), (flat, g, c)
            if sa.has_min_max:
                same = lambda x, y: x == y or (x != x and y != y)
                assert same(sa.min, sb.min) and same(sa.max, sb.max), (flat, g, c, sa, sb)
print("pyarrow ok", len(args) // 2)
"#;
    let mut cmd = std::process::Command::new("python3");
    cmd.args(["-c", script]);
    for (f, r) in &files {
        cmd.arg(f).arg(r);
    }
    let o = cmd
        .output()
        .expect("python3 must be installed (see README)");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(o.status.success(), "pyarrow: {text}");
    assert!(text.contains("pyarrow ok 40"), "{text}");
}
