//! The ray map's own Parquet column encoder for its tables: columns of primitives and lists
//! of non-null primitives (`colours.channels`), no structs or maps.
//!
//! parquet-rs's `ArrowWriter` is general: it computes definition levels value by value,
//! re-checks page sizes every mini-batch, keeps a dictionary behind a generic interner and
//! creates a zstd context per column chunk. Measured on the lens map (docs/performance.md),
//! that costs ~134 ns per segment row, more than half the time of tracing the ray. This
//! encoder writes the same encodings, chosen by the same [`WriterProperties`]
//! ([`crate::schema::writer_properties`]), straight from the Arrow arrays of a chunk:
//!
//! - definition levels are the validity bitmap itself (one bit-packed run, or one RLE run
//!   when a column has no nulls); a list's repetition and definition levels come from its
//!   offsets and validity;
//! - DELTA_BINARY_PACKED, BYTE_STREAM_SPLIT, PLAIN and dictionary (PLAIN dictionary page,
//!   RLE/bit-packed hybrid indices) are written by tight loops over the value slices;
//! - each column chunk is one data page (a flat column's more when it holds over
//!   [`PAGE_ROWS`] rows), and a zstd context lives as long as the writer.
//!
//! Page headers are written by [`crate::page`], with each page's CRC-32 (parquet-rs's page
//! writer leaves that field empty); column-chunk metadata, the offset index and the footer
//! by parquet-rs (`SerializedRowGroupWriter::append_column`), so the files are the same
//! standard Parquet that every reader takes, with column-chunk min/max statistics as before. Tests check every column type, nulls, edge values and page splits
//! against parquet-rs's own reader and statistics (`format/tests/encoder.rs`), and pyarrow.
//!
//! Each encoding is its own `#[inline(never)]` function so that a profile of a trace names
//! where the writer's time goes.

use std::io::Write;
use std::sync::Arc;

use arrow_array::types::ArrowPrimitiveType;
use arrow_array::{Array, ArrayRef, RecordBatch};
use arrow_schema::{DataType, SchemaRef};
use parquet::basic::{Compression, Encoding, EncodingMask, SortOrder, Type as PhysicalType};
use parquet::column::writer::ColumnCloseResult;
use parquet::errors::{ParquetError, Result};
use parquet::file::metadata::KeyValue;
use parquet::file::metadata::{ColumnChunkMetaData, OffsetIndexBuilder};
use parquet::file::properties::{EnabledStatistics, WriterProperties};
use parquet::file::statistics::{Statistics, ValueStatistics};
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::types::ColumnDescPtr;

use crate::page::{PAGE_CRC_KEY, PAGE_CRC_VALUE, PageKind, write_page};

/// Whether writers put each page's CRC-32 in its header: always, unless the environment sets
/// `RAYMAP_PAGE_CRC=off`, which exists only to write the same map without checksums for the
/// benchmark of what checking costs (`benches/crc.py`); such a map reads as one written
/// before checksums, and `raymap info` lists its parts as unchecked.
pub fn page_crc_enabled() -> bool {
    static ON: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *ON.get_or_init(|| std::env::var("RAYMAP_PAGE_CRC").map_or(true, |v| v != "off"))
}

/// Rows per data page at most; a chunk's column is one page below this.
pub const PAGE_ROWS: usize = 1 << 20;

/// A dictionary is given up for PLAIN values past this many distinct values.
const DICTIONARY_LIMIT: usize = 1 << 16;

/// DELTA_BINARY_PACKED layout: values per block and miniblocks per block.
const DELTA_BLOCK: usize = 128;
const DELTA_MINIBLOCKS: usize = 4;
const DELTA_MINIBLOCK: usize = DELTA_BLOCK / DELTA_MINIBLOCKS;

/// A physical value as the encoder handles it: the 4 bytes of an INT32 or FLOAT, or the 8
/// of an INT64. Four-byte columns (most of ours) go through every pass at half the memory
/// traffic and twice the vector lanes of a common 64-bit form.
trait Phys: Copy + Send + Sync + 'static {
    const BYTES: usize;
    /// The bits, zero-extended.
    fn raw(self) -> u64;
    /// The signed value of the physical type.
    fn value(self) -> i64;
    /// `b - a` in the physical type's wrapping arithmetic, sign-extended.
    fn delta(a: Self, b: Self) -> i64;
    /// `d - min` in the physical type's wrapping arithmetic, as an unsigned number.
    fn offset(d: i64, min: i64) -> u64;
}

impl Phys for u32 {
    const BYTES: usize = 4;
    fn raw(self) -> u64 {
        u64::from(self)
    }
    fn value(self) -> i64 {
        i64::from(self as i32)
    }
    fn delta(a: Self, b: Self) -> i64 {
        i64::from((b as i32).wrapping_sub(a as i32))
    }
    fn offset(d: i64, min: i64) -> u64 {
        u64::from((d as i32).wrapping_sub(min as i32) as u32)
    }
}

impl Phys for u64 {
    const BYTES: usize = 8;
    fn raw(self) -> u64 {
        self
    }
    fn value(self) -> i64 {
        self as i64
    }
    fn delta(a: Self, b: Self) -> i64 {
        (b as i64).wrapping_sub(a as i64)
    }
    fn offset(d: i64, min: i64) -> u64 {
        d.wrapping_sub(min) as u64
    }
}

/// How one column is written, from the writer properties.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Delta,
    Split,
    Plain,
    Dictionary,
}

/// How values compare for the column-chunk statistics.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Order {
    Signed,
    Unsigned,
    Float,
}

#[derive(Debug)]
struct ColumnPlan {
    descr: ColumnDescPtr,
    kind: Kind,
    compression: Compression,
    statistics: bool,
    /// 8-byte physical values (INT64), else 4 (INT32, FLOAT).
    wide: bool,
    order: Order,
    /// A list of non-null primitive items (repetition levels; one page per column chunk).
    list: bool,
}

/// Writes a Parquet file of primitive and list-of-primitive columns, one row group per
/// [`FlatWriter::write`], with the encodings and compression that `props` names per column.
#[derive(Debug)]
pub struct FlatWriter<W: Write + Send> {
    file: SerializedFileWriter<W>,
    schema: SchemaRef,
    plans: Vec<ColumnPlan>,
    scratch: Scratch,
    page_rows: usize,
    /// Write each page's CRC-32 in its header (always, but for the benchmark of the cost of
    /// checking, which needs the same map without them).
    crc: bool,
}

impl<W: Write + Send> FlatWriter<W> {
    /// A writer of `schema`'s batches into `sink`. Fails for a column type or a compression
    /// this encoder does not write (nested columns, codecs other than zstd or none).
    pub fn try_new(sink: W, schema: SchemaRef, props: WriterProperties) -> Result<Self> {
        Self::try_new_reusing(sink, schema, props, None)
    }

    /// [`FlatWriter::try_new`] with the buffers (and zstd context, at the same level) of a
    /// writer closed by [`FlatWriter::into_inner_and_buffers`], so that a new file starts
    /// with memory already sized and mapped instead of growing and page-faulting its own.
    pub fn try_new_reusing(
        sink: W,
        schema: SchemaRef,
        mut props: WriterProperties,
        buffers: Option<EncoderBuffers>,
    ) -> Result<Self> {
        let descr = parquet::arrow::ArrowSchemaConverter::new()
            .with_coerce_types(props.coerce_types())
            .convert(&schema)?;
        parquet::arrow::add_encoded_arrow_schema_to_metadata(&schema, &mut props);
        let mut plans = Vec::with_capacity(schema.fields().len());
        if descr.num_columns() != schema.fields().len() {
            return Err(ParquetError::NYI(
                "the flat writer takes no struct or map columns".to_string(),
            ));
        }
        let mut zstd_level = None;
        for (i, field) in schema.fields().iter().enumerate() {
            let col = descr.column(i);
            // Settings are looked up by the leaf's path, as parquet-rs does (a list's items
            // are `name.list.item`).
            let path = col.path().clone();
            let (leaf, list) = match field.data_type() {
                DataType::List(item) if !item.is_nullable() && col.max_rep_level() == 1 => {
                    (item.data_type(), true)
                }
                dt if col.max_rep_level() == 0 => (dt, false),
                dt => {
                    return Err(ParquetError::NYI(format!(
                        "the flat writer does not write column `{}` of type {dt}",
                        field.name()
                    )));
                }
            };
            let (wide, order) = match (leaf, col.physical_type()) {
                (DataType::Int64 | DataType::UInt64, PhysicalType::INT64)
                | (
                    DataType::Int8
                    | DataType::Int16
                    | DataType::Int32
                    | DataType::UInt8
                    | DataType::UInt16
                    | DataType::UInt32,
                    PhysicalType::INT32,
                ) => (
                    col.physical_type() == PhysicalType::INT64,
                    if col.sort_order() == SortOrder::UNSIGNED {
                        Order::Unsigned
                    } else {
                        Order::Signed
                    },
                ),
                (DataType::Float32, PhysicalType::FLOAT) => (false, Order::Float),
                (DataType::Float64, PhysicalType::DOUBLE) => (true, Order::Float),
                (dt, _) => {
                    return Err(ParquetError::NYI(format!(
                        "the flat writer does not write column `{}` of type {dt}",
                        field.name()
                    )));
                }
            };
            let kind = match props.encoding(&path) {
                Some(Encoding::DELTA_BINARY_PACKED) if order != Order::Float => Kind::Delta,
                Some(Encoding::BYTE_STREAM_SPLIT) => Kind::Split,
                Some(Encoding::PLAIN) => Kind::Plain,
                None if props.dictionary_enabled(&path) => Kind::Dictionary,
                None => Kind::Plain,
                Some(e) => {
                    return Err(ParquetError::NYI(format!(
                        "the flat writer does not write {e} for column `{}`",
                        field.name()
                    )));
                }
            };
            let compression = props.compression(&path);
            match compression {
                Compression::UNCOMPRESSED => {}
                Compression::ZSTD(level) => match zstd_level {
                    None => zstd_level = Some(level.compression_level()),
                    Some(l) if l == level.compression_level() => {}
                    Some(_) => {
                        return Err(ParquetError::NYI(
                            "the flat writer takes one zstd level per file".to_string(),
                        ));
                    }
                },
                other => {
                    return Err(ParquetError::NYI(format!(
                        "the flat writer does not compress with {other}"
                    )));
                }
            }
            plans.push(ColumnPlan {
                descr: col,
                kind,
                compression,
                statistics: props.statistics_enabled(&path) != EnabledStatistics::None,
                wide,
                order,
                list,
            });
        }
        let mut scratch = buffers.map_or_else(|| Scratch::new(None, None), |b| b.0);
        if scratch.zstd_level != zstd_level {
            scratch.zstd = match zstd_level {
                Some(level) => Some(zstd::bulk::Compressor::new(level).map_err(|e| {
                    ParquetError::General(format!("cannot start a zstd compressor: {e}"))
                })?),
                None => None,
            };
            scratch.zstd_level = zstd_level;
        }
        let mut file = SerializedFileWriter::new(sink, descr.root_schema_ptr(), Arc::new(props))?;
        let crc = page_crc_enabled();
        if crc {
            file.append_key_value_metadata(KeyValue::new(
                PAGE_CRC_KEY.to_string(),
                PAGE_CRC_VALUE.to_string(),
            ));
        }
        Ok(FlatWriter {
            file,
            schema,
            plans,
            scratch,
            page_rows: PAGE_ROWS,
            crc,
        })
    }

    /// Cut the pages of flat columns every `rows` rows instead of [`PAGE_ROWS`] (tests of page
    /// splits).
    pub fn with_page_rows(mut self, rows: usize) -> Self {
        self.page_rows = rows.max(1);
        self
    }

    /// Write `batch` as one row group (nothing for an empty batch).
    pub fn write(&mut self, batch: &RecordBatch) -> Result<()> {
        if batch.schema().fields() != self.schema.fields() {
            return Err(ParquetError::General(
                "batch schema differs from the writer's".to_string(),
            ));
        }
        if batch.num_rows() == 0 {
            return Ok(());
        }
        let mut rg = self.file.next_row_group()?;
        for (plan, array) in self.plans.iter().zip(batch.columns()) {
            let (bytes, close) = self.scratch.column(plan, array, self.page_rows, self.crc)?;
            rg.append_column(&bytes, close)?;
            // The chunk's buffer serves the next column (no copy: nothing else holds it).
            self.scratch.chunk = Vec::from(bytes);
        }
        rg.close()?;
        Ok(())
    }

    /// Write the footer and give back the sink.
    pub fn into_inner(self) -> Result<W> {
        self.file.into_inner()
    }

    /// Write the footer and give back the sink and the buffers, for
    /// [`FlatWriter::try_new_reusing`].
    pub fn into_inner_and_buffers(self) -> Result<(W, EncoderBuffers)> {
        Ok((self.file.into_inner()?, EncoderBuffers(self.scratch)))
    }
}

/// The working memory of a closed [`FlatWriter`] (value, index, level and page buffers,
/// dictionary tables, zstd context), for the next writer.
#[derive(Debug)]
pub struct EncoderBuffers(Scratch);

/// Buffers kept from column to column, so a chunk allocates (and page-faults) nothing new.
struct Scratch {
    zstd: Option<zstd::bulk::Compressor<'static>>,
    zstd_level: Option<i32>,
    /// The non-null values of the column as their physical bits, for 4- and 8-byte columns.
    bits32: Vec<u32>,
    bits64: Vec<u64>,
    /// Dictionary index of each non-null value.
    indices: Vec<u32>,
    /// Repetition and definition levels of a list column.
    rep: Vec<u32>,
    def: Vec<u32>,
    dict: Dictionary,
    /// The uncompressed page being built, and its compressed form.
    page: Vec<u8>,
    packed: Vec<u8>,
    /// The column chunk's pages with their headers.
    chunk: Vec<u8>,
}

impl std::fmt::Debug for Scratch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Scratch")
            .field("zstd", &self.zstd.is_some())
            .finish_non_exhaustive()
    }
}

impl Scratch {
    fn new(zstd: Option<zstd::bulk::Compressor<'static>>, zstd_level: Option<i32>) -> Self {
        Scratch {
            zstd,
            zstd_level,
            bits32: Vec::new(),
            bits64: Vec::new(),
            indices: Vec::new(),
            rep: Vec::new(),
            def: Vec::new(),
            dict: Dictionary::default(),
            page: Vec::new(),
            packed: Vec::new(),
            chunk: Vec::new(),
        }
    }

    /// Encode one column chunk: its pages in a buffer, and the metadata that
    /// `append_column` takes.
    fn column(
        &mut self,
        plan: &ColumnPlan,
        array: &ArrayRef,
        page_rows: usize,
        crc: bool,
    ) -> Result<(bytes::Bytes, ColumnCloseResult)> {
        let items;
        let values = if plan.list {
            let list = array
                .as_any()
                .downcast_ref::<arrow_array::ListArray>()
                .ok_or_else(|| ParquetError::General("a list column is not a list".to_string()))?;
            items = list_levels(
                list,
                plan.descr.max_def_level(),
                &mut self.rep,
                &mut self.def,
            )?;
            &items
        } else {
            array
        };
        if plan.wide {
            let mut bits = std::mem::take(&mut self.bits64);
            let out = physical_bits64(values, &mut bits)
                .and_then(|()| self.column_of(plan, array, page_rows, crc, &bits));
            self.bits64 = bits;
            out
        } else {
            let mut bits = std::mem::take(&mut self.bits32);
            let out = physical_bits32(values, &mut bits)
                .and_then(|()| self.column_of(plan, array, page_rows, crc, &bits));
            self.bits32 = bits;
            out
        }
    }

    fn column_of<P: Phys>(
        &mut self,
        plan: &ColumnPlan,
        array: &ArrayRef,
        page_rows: usize,
        crc: bool,
        bits: &[P],
    ) -> Result<(bytes::Bytes, ColumnCloseResult)> {
        let rows = array.len();
        let max_def = plan.descr.max_def_level();
        let nulls = if plan.list {
            self.def
                .iter()
                .filter(|&&d| d < u32::from(max_def as u8))
                .count()
        } else {
            array.null_count()
        };
        // One pass for the signed range, which both the statistics and the dictionary use.
        let range = (plan.kind == Kind::Dictionary
            || (plan.statistics && plan.order != Order::Float))
            .then(|| signed_range(bits))
            .flatten();
        let statistics = plan
            .statistics
            .then(|| statistics(plan, bits, nulls as u64, range));

        let mut kind = plan.kind;
        if kind == Kind::Dictionary {
            self.dict.build(bits, range, &mut self.indices);
            if self.dict.values.len() > DICTIONARY_LIMIT || bits.is_empty() {
                kind = Kind::Plain;
            }
        }
        let data_encoding = match kind {
            Kind::Delta => Encoding::DELTA_BINARY_PACKED,
            Kind::Split => Encoding::BYTE_STREAM_SPLIT,
            Kind::Plain => Encoding::PLAIN,
            Kind::Dictionary => Encoding::RLE_DICTIONARY,
        };
        let mut encodings = vec![data_encoding];
        if plan.descr.max_def_level() > 0 {
            encodings.push(Encoding::RLE);
        }

        let mut sink = std::mem::take(&mut self.chunk);
        sink.clear();
        let mut uncompressed_total = 0i64;
        let mut compressed_total = 0i64;
        let mut dictionary_offset = None;
        let mut data_offset = None;
        let mut offsets = OffsetIndexBuilder::new();
        {
            if kind == Kind::Dictionary {
                encodings.push(Encoding::PLAIN);
                self.page.clear();
                plain(&mut self.page, &self.dict.values, P::BYTES);
                let size = self.page.len();
                let values = self.dict.values.len() as u32;
                let stored = self.compress(plan.compression)?;
                let spec = write_page(
                    &mut sink,
                    PageKind::Dictionary {
                        values,
                        encoding: Encoding::PLAIN,
                    },
                    size,
                    stored,
                    crc,
                );
                dictionary_offset = Some(spec.offset as i64);
                uncompressed_total += spec.uncompressed as i64;
                compressed_total += spec.compressed as i64;
            }
            let mut value_start = 0;
            let mut row = 0;
            // A list column is one page: its pages would have to end on row starts.
            let page_rows = if plan.list { rows } else { page_rows };
            while row < rows {
                let n = page_rows.min(rows - row);
                self.page.clear();
                let (levels, values) = if plan.list {
                    let def_width = bit_width(max_def as u64);
                    level_section(&mut self.page, |out| rle_hybrid(out, &self.rep, 1));
                    level_section(&mut self.page, |out| rle_hybrid(out, &self.def, def_width));
                    (self.rep.len(), bits.len())
                } else {
                    let slice = array.slice(row, n);
                    if max_def > 0 {
                        definition_levels(&mut self.page, &slice);
                    }
                    (n, n - slice.null_count())
                };
                let range = value_start..value_start + values;
                match kind {
                    Kind::Delta => delta_binary_packed(&mut self.page, &bits[range]),
                    Kind::Split => byte_stream_split(&mut self.page, &bits[range]),
                    Kind::Plain => plain(&mut self.page, &bits[range], P::BYTES),
                    Kind::Dictionary => {
                        let width = bit_width(self.dict.values.len().saturating_sub(1) as u64);
                        self.page.push(width);
                        rle_hybrid(&mut self.page, &self.indices[range], width);
                    }
                }
                let size = self.page.len();
                let stored = self.compress(plan.compression)?;
                let spec = write_page(
                    &mut sink,
                    PageKind::Data {
                        values: levels as u32,
                        encoding: data_encoding,
                        def_levels: Encoding::RLE,
                        rep_levels: Encoding::RLE,
                    },
                    size,
                    stored,
                    crc,
                );
                data_offset.get_or_insert(spec.offset as i64);
                offsets.append_offset_and_size(spec.offset as i64, spec.compressed as i32);
                offsets.append_row_count(n as i64);
                uncompressed_total += spec.uncompressed as i64;
                compressed_total += spec.compressed as i64;
                value_start += values;
                row += n;
            }
        }
        let mut meta = ColumnChunkMetaData::builder(plan.descr.clone())
            .set_compression(plan.compression)
            .set_encodings_mask(EncodingMask::new_from_encodings(encodings.iter()))
            .set_total_compressed_size(compressed_total)
            .set_total_uncompressed_size(uncompressed_total)
            .set_num_values(if plan.list { self.rep.len() } else { rows } as i64)
            .set_data_page_offset(data_offset.unwrap_or(0))
            .set_dictionary_page_offset(dictionary_offset);
        if let Some(s) = statistics {
            meta = meta.set_statistics(s);
        }
        let bytes = bytes::Bytes::from(sink);
        let close = ColumnCloseResult {
            bytes_written: bytes.len() as u64,
            rows_written: rows as u64,
            metadata: meta.build()?,
            bloom_filter: None,
            column_index: None,
            offset_index: Some(offsets.build()),
        };
        Ok((bytes, close))
    }

    /// The page in `self.page`, compressed as the column says, and its uncompressed size.
    #[inline(never)]
    fn compress(&mut self, compression: Compression) -> Result<&[u8]> {
        let size = self.page.len();
        match (compression, self.zstd.as_mut()) {
            (Compression::ZSTD(_), Some(z)) => {
                self.packed.clear();
                self.packed.reserve(zstd::zstd_safe::compress_bound(size));
                z.compress_to_buffer(&self.page, &mut self.packed)
                    .map_err(|e| ParquetError::General(format!("zstd: {e}")))?;
                Ok(&self.packed)
            }
            _ => Ok(&self.page),
        }
    }
}

/// The non-null values of `array`, converted by `f`.
fn gather<T: ArrowPrimitiveType, O>(
    array: &ArrayRef,
    out: &mut Vec<O>,
    f: impl Fn(T::Native) -> O,
) {
    let a = array
        .as_any()
        .downcast_ref::<arrow_array::PrimitiveArray<T>>()
        .expect("type checked when the writer was made");
    out.clear();
    out.reserve(a.len());
    match a.nulls().filter(|n| n.null_count() > 0) {
        None => out.extend(a.values().iter().map(|&v| f(v))),
        Some(nulls) => out.extend(nulls.valid_indices().map(|i| f(a.values()[i]))),
    }
}

/// The non-null values of a 4-byte column as their INT32 or FLOAT bits.
#[inline(never)]
fn physical_bits32(array: &ArrayRef, out: &mut Vec<u32>) -> Result<()> {
    use arrow_array::types::*;
    match array.data_type() {
        DataType::Int8 => gather::<Int8Type, _>(array, out, |v| i32::from(v) as u32),
        DataType::Int16 => gather::<Int16Type, _>(array, out, |v| i32::from(v) as u32),
        DataType::Int32 => gather::<Int32Type, _>(array, out, |v| v as u32),
        DataType::UInt8 => gather::<UInt8Type, _>(array, out, u32::from),
        DataType::UInt16 => gather::<UInt16Type, _>(array, out, u32::from),
        // u32 is stored as the i32 of the same bits.
        DataType::UInt32 => gather::<UInt32Type, _>(array, out, |v| v),
        DataType::Float32 => gather::<Float32Type, _>(array, out, f32::to_bits),
        dt => {
            return Err(ParquetError::General(format!(
                "the flat writer got a {dt} column as 4-byte values"
            )));
        }
    }
    Ok(())
}

/// The non-null values of an 8-byte column as their INT64 or DOUBLE bits.
#[inline(never)]
fn physical_bits64(array: &ArrayRef, out: &mut Vec<u64>) -> Result<()> {
    use arrow_array::types::*;
    match array.data_type() {
        DataType::Int64 => gather::<Int64Type, _>(array, out, |v| v as u64),
        DataType::UInt64 => gather::<UInt64Type, _>(array, out, |v| v),
        DataType::Float64 => gather::<Float64Type, _>(array, out, f64::to_bits),
        dt => {
            return Err(ParquetError::General(format!(
                "the flat writer got a {dt} column as 8-byte values"
            )));
        }
    }
    Ok(())
}

/// Column-chunk min/max (in the column's sort order) and null count.
#[inline(never)]
fn statistics<P: Phys>(
    plan: &ColumnPlan,
    bits: &[P],
    nulls: u64,
    range: Option<(i64, i64)>,
) -> Statistics {
    let nulls = Some(nulls);
    if bits.is_empty() {
        return match (plan.order, P::BYTES == 8) {
            (Order::Float, false) => {
                Statistics::Float(ValueStatistics::new(None, None, None, nulls, false))
            }
            (Order::Float, true) => {
                Statistics::Double(ValueStatistics::new(None, None, None, nulls, false))
            }
            (order, true) => Statistics::Int64(
                ValueStatistics::new(None, None, None, nulls, false)
                    .with_backwards_compatible_min_max(order == Order::Signed),
            ),
            (order, false) => Statistics::Int32(
                ValueStatistics::new(None, None, None, nulls, false)
                    .with_backwards_compatible_min_max(order == Order::Signed),
            ),
        };
    }
    // Branch-free folds over the whole slice, which the compiler vectorizes.
    match (plan.order, P::BYTES == 8) {
        (Order::Float, true) => double_statistics(bits, nulls),
        (Order::Float, false) => {
            // NaN left out; -0.0 below +0.0 (IEEE 754 total order), as parquet-rs writes.
            // The total-order key of a float is its bits with the magnitude bits flipped when
            // negative; NaNs are the keys beyond the infinities'.
            let key = |b: u32| {
                let i = b as i32;
                i ^ (((i >> 31) as u32) >> 1) as i32
            };
            let (kmin, kmax) = (
                key(f32::NEG_INFINITY.to_bits()),
                key(f32::INFINITY.to_bits()),
            );
            let (lo, hi) = bits.iter().fold((i32::MAX, i32::MIN), |(lo, hi), &b| {
                let k = key(b.raw() as u32);
                let ok = k >= kmin && k <= kmax;
                (
                    lo.min(if ok { k } else { i32::MAX }),
                    hi.max(if ok { k } else { i32::MIN }),
                )
            });
            let nans = bits
                .iter()
                .filter(|b| f32::from_bits(b.raw() as u32).is_nan())
                .count() as u64;
            let (lo, hi) = if lo <= hi {
                (
                    Some(f32::from_bits(key(lo as u32) as u32)),
                    Some(f32::from_bits(key(hi as u32) as u32)),
                )
            } else {
                // Only NaNs: parquet-rs then writes the first as both min and max, with the
                // NaN count telling readers what they are.
                let first = f32::from_bits(bits[0].raw() as u32);
                (Some(first), Some(first))
            };
            Statistics::Float(
                ValueStatistics::new(lo, hi, None, nulls, false).with_nan_count(Some(nans)),
            )
        }
        (order, wide) => {
            // Unsigned order equals signed order when no value has its sign bit set, so the
            // signed range (also the dictionary's) serves both then.
            let (lo, hi) = match range.or_else(|| signed_range(bits)) {
                Some(r) if order == Order::Signed || r.0 >= 0 => r,
                _ if wide => (
                    bits.iter().map(|b| b.raw()).fold(u64::MAX, u64::min) as i64,
                    bits.iter().map(|b| b.raw()).fold(0, u64::max) as i64,
                ),
                _ => (
                    i64::from(bits.iter().map(|b| b.raw() as u32).fold(u32::MAX, u32::min) as i32),
                    i64::from(bits.iter().map(|b| b.raw() as u32).fold(0, u32::max) as i32),
                ),
            };
            let signed = order == Order::Signed;
            if wide {
                Statistics::Int64(
                    ValueStatistics::new(Some(lo), Some(hi), None, nulls, false)
                        .with_backwards_compatible_min_max(signed),
                )
            } else {
                Statistics::Int32(
                    ValueStatistics::new(Some(lo as i32), Some(hi as i32), None, nulls, false)
                        .with_backwards_compatible_min_max(signed),
                )
            }
        }
    }
}

/// [`statistics`] of a non-empty DOUBLE column: the FLOAT fold in 64 bits.
fn double_statistics<P: Phys>(bits: &[P], nulls: Option<u64>) -> Statistics {
    let key = |b: u64| {
        let i = b as i64;
        i ^ (((i >> 63) as u64) >> 1) as i64
    };
    let (kmin, kmax) = (
        key(f64::NEG_INFINITY.to_bits()),
        key(f64::INFINITY.to_bits()),
    );
    let (lo, hi) = bits.iter().fold((i64::MAX, i64::MIN), |(lo, hi), &b| {
        let k = key(b.raw());
        let ok = k >= kmin && k <= kmax;
        (
            lo.min(if ok { k } else { i64::MAX }),
            hi.max(if ok { k } else { i64::MIN }),
        )
    });
    let nans = bits
        .iter()
        .filter(|b| f64::from_bits(b.raw()).is_nan())
        .count() as u64;
    let (lo, hi) = if lo <= hi {
        (
            Some(f64::from_bits(key(lo as u64) as u64)),
            Some(f64::from_bits(key(hi as u64) as u64)),
        )
    } else {
        let first = f64::from_bits(bits[0].raw());
        (Some(first), Some(first))
    };
    Statistics::Double(ValueStatistics::new(lo, hi, None, nulls, false).with_nan_count(Some(nans)))
}

/// The smallest and largest values in the physical type's signed order, `None` when empty.
fn signed_range<P: Phys>(bits: &[P]) -> Option<(i64, i64)> {
    if bits.is_empty() {
        return None;
    }
    // Folded in the physical width, which the compiler vectorizes best.
    Some(if P::BYTES == 4 {
        (
            i64::from(
                bits.iter()
                    .map(|b| b.value() as i32)
                    .fold(i32::MAX, i32::min),
            ),
            i64::from(
                bits.iter()
                    .map(|b| b.value() as i32)
                    .fold(i32::MIN, i32::max),
            ),
        )
    } else {
        (
            bits.iter().map(|b| b.value()).fold(i64::MAX, i64::min),
            bits.iter().map(|b| b.value()).fold(i64::MIN, i64::max),
        )
    })
}

/// First-appearance dictionary of 64-bit keys: open addressing, generation-stamped slots so
/// that starting a new column clears nothing.
#[derive(Default)]
struct Dictionary {
    values: Vec<u64>,
    keys: Vec<u64>,
    slots: Vec<u32>,
    stamps: Vec<u32>,
    stamp: u32,
    shift: u32,
    /// Values within [`DIRECT_SPAN`] of the column's minimum: `(generation << 32) | index`
    /// at `value - min`, one array lookup per value instead of a hash probe.
    direct: Vec<u64>,
    direct_generation: u64,
}

/// Columns whose values span less than this (16-bit ids, bit sets of few bits) take the
/// direct-mapped dictionary.
const DIRECT_SPAN: i128 = 1 << 16;

impl Dictionary {
    /// Index every value; `range` is the values' [`signed_range`].
    #[inline(never)]
    fn build<P: Phys>(&mut self, bits: &[P], range: Option<(i64, i64)>, indices: &mut Vec<u32>) {
        self.values.clear();
        indices.clear();
        indices.reserve(bits.len());
        if let Some((lo, hi)) = range
            && i128::from(hi) - i128::from(lo) < DIRECT_SPAN
        {
            self.build_direct(bits, lo, indices);
            return;
        }
        self.next_generation();
        let mut last: Option<(u64, u32)> = None;
        for b in bits.iter().map(|b| b.raw()) {
            let idx = match last {
                Some((k, i)) if k == b => i,
                _ => {
                    let i = self.insert(b);
                    last = Some((b, i));
                    i
                }
            };
            indices.push(idx);
            if self.values.len() > DICTIONARY_LIMIT {
                return; // the caller falls back to PLAIN
            }
        }
    }

    fn build_direct<P: Phys>(&mut self, bits: &[P], lo: i64, indices: &mut Vec<u32>) {
        if self.direct.is_empty() {
            self.direct = vec![0; DIRECT_SPAN as usize];
        }
        self.direct_generation += 1;
        if self.direct_generation >= 1 << 32 {
            self.direct.iter_mut().for_each(|e| *e = 0);
            self.direct_generation = 1;
        }
        let generation = self.direct_generation << 32;
        // Locals, a fixed-length table and a masked index (a no-op: the values span less
        // than DIRECT_SPAN from `lo`) let the loop keep everything in registers, with no
        // bounds check and no capacity check per value.
        const MASK: usize = DIRECT_SPAN as usize - 1;
        let direct = &mut self.direct[..=MASK];
        let values = &mut self.values;
        indices.extend(bits.iter().map(|&b| {
            let e = &mut direct[b.value().wrapping_sub(lo) as usize & MASK];
            if *e & !0xFFFF_FFFF != generation {
                *e = generation | values.len() as u64;
                values.push(b.raw());
            }
            *e as u32
        }));
    }

    fn next_generation(&mut self) {
        if self.slots.is_empty() {
            self.resize(1 << 10);
        }
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.stamps.iter_mut().for_each(|s| *s = 0);
            self.stamp = 1;
        }
    }

    fn resize(&mut self, capacity: usize) {
        self.keys = vec![0; capacity];
        self.slots = vec![0; capacity];
        self.stamps = vec![0; capacity];
        self.shift = 64 - capacity.trailing_zeros();
        self.stamp = 1;
        for (i, &v) in self.values.iter().enumerate() {
            let mut s = self.slot_of(v);
            while self.stamps[s] == self.stamp {
                s = (s + 1) & (capacity - 1);
            }
            self.keys[s] = v;
            self.slots[s] = i as u32;
            self.stamps[s] = self.stamp;
        }
    }

    fn slot_of(&self, key: u64) -> usize {
        (key.wrapping_mul(0x9E37_79B9_7F4A_7C15) >> self.shift) as usize
    }

    fn insert(&mut self, key: u64) -> u32 {
        let mask = self.keys.len() - 1;
        let mut s = self.slot_of(key);
        loop {
            if self.stamps[s] != self.stamp {
                let i = self.values.len() as u32;
                self.values.push(key);
                self.keys[s] = key;
                self.slots[s] = i;
                self.stamps[s] = self.stamp;
                if self.values.len() * 2 > self.keys.len() {
                    self.resize(self.keys.len() * 2);
                }
                return i;
            }
            if self.keys[s] == key {
                return self.slots[s];
            }
            s = (s + 1) & mask;
        }
    }
}

/// Bits needed for `max`.
fn bit_width(max: u64) -> u8 {
    (64 - max.leading_zeros()) as u8
}

fn uleb128(out: &mut Vec<u8>, mut v: u64) {
    while v >= 0x80 {
        out.push((v as u8) | 0x80);
        v >>= 7;
    }
    out.push(v as u8);
}

fn zigzag(v: i64) -> u64 {
    ((v << 1) ^ (v >> 63)) as u64
}

/// PLAIN: little-endian values, `bytes` (4 or 8) each.
#[inline(never)]
fn plain<P: Phys>(out: &mut Vec<u8>, bits: &[P], bytes: usize) {
    out.reserve(bits.len() * bytes);
    for b in bits {
        out.extend_from_slice(&b.raw().to_le_bytes()[..bytes]);
    }
}

/// BYTE_STREAM_SPLIT: byte k of every value, for k = 0.., one stream after another.
#[inline(never)]
fn byte_stream_split<P: Phys>(out: &mut Vec<u8>, bits: &[P]) {
    let n = bits.len();
    let start = out.len();
    out.resize(start + n * P::BYTES, 0);
    let streams = &mut out[start..];
    for (k, stream) in streams
        .chunks_exact_mut(n.max(1))
        .enumerate()
        .take(P::BYTES)
    {
        for (dst, b) in stream.iter_mut().zip(bits) {
            *dst = (b.raw() >> (8 * k)) as u8;
        }
    }
}

/// The levels of a list column (repetition 0 at a row's first item, 1 after; definition
/// `max_def` for an item, one less for an empty list, two less for a null one) and its
/// items, those of null rows left out.
fn list_levels(
    list: &arrow_array::ListArray,
    max_def: i16,
    rep: &mut Vec<u32>,
    def: &mut Vec<u32>,
) -> Result<ArrayRef> {
    let max_def = u32::from(max_def as u16);
    rep.clear();
    def.clear();
    let offsets = list.value_offsets();
    let mut contiguous = true;
    for i in 0..list.len() {
        let (a, b) = (offsets[i] as usize, offsets[i + 1] as usize);
        if list.is_null(i) {
            rep.push(0);
            def.push(max_def.saturating_sub(2));
            contiguous &= a == b;
        } else if a == b {
            rep.push(0);
            def.push(max_def - 1);
        } else {
            rep.push(0);
            rep.extend(std::iter::repeat_n(1, b - a - 1));
            def.extend(std::iter::repeat_n(max_def, b - a));
        }
    }
    let (first, last) = (offsets[0] as usize, offsets[list.len()] as usize);
    if contiguous {
        return Ok(list.values().slice(first, last - first));
    }
    let keep: Vec<u32> = (0..list.len())
        .filter(|&i| list.is_valid(i))
        .flat_map(|i| offsets[i] as u32..offsets[i + 1] as u32)
        .collect();
    arrow_select::take::take(list.values(), &arrow_array::UInt32Array::from(keep), None)
        .map_err(|e| ParquetError::General(format!("list items: {e}")))
}

/// A level section of a version 1 page: a 4-byte length, then what `body` writes.
fn level_section(out: &mut Vec<u8>, body: impl FnOnce(&mut Vec<u8>)) {
    let len_at = out.len();
    out.extend_from_slice(&[0; 4]);
    body(out);
    let len = (out.len() - len_at - 4) as u32;
    out[len_at..len_at + 4].copy_from_slice(&len.to_le_bytes());
}

/// Definition levels of a flat nullable column in a version 1 page: a 4-byte length, then
/// one RLE run of 1 when nothing is null, else the validity bitmap as one bit-packed run.
#[inline(never)]
fn definition_levels(out: &mut Vec<u8>, array: &dyn Array) {
    level_section(out, |out| validity_levels(out, array));
}

fn validity_levels(out: &mut Vec<u8>, array: &dyn Array) {
    let n = array.len();
    match array.nulls().filter(|nulls| nulls.null_count() > 0) {
        None => {
            uleb128(out, (n as u64) << 1);
            out.push(1);
        }
        Some(nulls) => {
            let groups = n.div_ceil(8);
            uleb128(out, ((groups as u64) << 1) | 1);
            let bitmap = nulls.inner().sliced();
            let bytes = &bitmap.as_slice()[..groups];
            out.extend_from_slice(bytes);
            if !n.is_multiple_of(8) {
                // Bits past the last value are padding; keep them zero so the file
                // depends on the values alone.
                let last = out.len() - 1;
                out[last] &= (1u8 << (n % 8)) - 1;
            }
        }
    }
}

/// Appends `count` values of `width` bits each, least significant bit first.
struct BitPacker<'a> {
    out: &'a mut Vec<u8>,
    acc: u128,
    bits: u32,
}

impl<'a> BitPacker<'a> {
    fn new(out: &'a mut Vec<u8>) -> Self {
        BitPacker {
            out,
            acc: 0,
            bits: 0,
        }
    }

    fn put(&mut self, v: u64, width: u8) {
        self.acc |= u128::from(v) << self.bits;
        self.bits += u32::from(width);
        while self.bits >= 8 {
            self.out.push(self.acc as u8);
            self.acc >>= 8;
            self.bits -= 8;
        }
    }

    fn flush(self) {
        if self.bits > 0 {
            self.out.push(self.acc as u8);
        }
    }
}

/// The RLE / bit-packing hybrid of Parquet: runs of 8 or more equal values as RLE runs, the
/// rest bit-packed in groups of 8 (the last group padded with zeros).
///
/// Runs are looked for 8 values at a time: where the 8 values from a run's start are not all
/// equal, no run of 8 starts before the last change among them, so the scan jumps there.
/// Scanning value by value mispredicted a branch at every short run's end, which made this
/// the largest part of encoding the `rays` table.
#[inline(never)]
fn rle_hybrid(out: &mut Vec<u8>, values: &[u32], width: u8) {
    let n = values.len();
    let mut literal_start = 0;
    // Always the start of a run of equal values.
    let mut i = 0;
    while i + 8 <= n {
        let w = &values[i..i + 8];
        // Bit k set where value k differs from value k - 1.
        let changes = (1..8).fold(0u32, |m, k| m | (u32::from(w[k] != w[k - 1]) << k));
        if changes != 0 {
            i += (31 - changes.leading_zeros()) as usize;
            continue;
        }
        let v = w[0];
        let mut j = i + 8;
        while j < n && values[j] == v {
            j += 1;
        }
        // Literal runs hold whole groups of 8: top up the pending ones from this run.
        let pad = (8 - (i - literal_start) % 8) % 8;
        if j - i - pad >= 8 {
            let split = i + pad;
            if split > literal_start {
                bit_packed_run(out, &values[literal_start..split], width);
            }
            uleb128(out, ((j - split) as u64) << 1);
            let bytes = usize::from(width).div_ceil(8);
            out.extend_from_slice(&v.to_le_bytes()[..bytes]);
            literal_start = j;
        }
        i = j;
    }
    if literal_start < n {
        bit_packed_run(out, &values[literal_start..], width);
    }
}

fn bit_packed_run(out: &mut Vec<u8>, values: &[u32], width: u8) {
    let groups = values.len().div_ceil(8);
    uleb128(out, ((groups as u64) << 1) | 1);
    pack_groups(
        out,
        values.iter().map(|&v| u64::from(v)),
        values.len(),
        width,
    );
}

/// Bit-packs `n` values of `width` bits each (each must fit), least significant bit first,
/// in whole groups of 8 (the last padded with zeros): a group is exactly `width` bytes, so
/// up to 16 bits it is gathered in one register and appended at once.
#[inline(always)]
fn pack_groups(out: &mut Vec<u8>, mut values: impl Iterator<Item = u64>, n: usize, width: u8) {
    let w = u32::from(width);
    if w == 0 {
        return;
    }
    let groups = n.div_ceil(8);
    if w > 16 {
        let mut p = BitPacker::new(out);
        for _ in 0..groups * 8 {
            p.put(values.next().unwrap_or(0), width);
        }
        p.flush();
        return;
    }
    out.reserve(groups * usize::from(width));
    for _ in 0..groups {
        let mut acc = 0u128;
        for j in 0..8 {
            acc |= u128::from(values.next().unwrap_or(0)) << (j * w);
        }
        out.extend_from_slice(&acc.to_le_bytes()[..usize::from(width)]);
    }
}

/// DELTA_BINARY_PACKED with blocks of 128 values in 4 miniblocks, deltas in the physical
/// type's wrapping arithmetic (i32 for INT32, i64 for INT64).
#[inline(never)]
fn delta_binary_packed<P: Phys>(out: &mut Vec<u8>, bits: &[P]) {
    uleb128(out, DELTA_BLOCK as u64);
    uleb128(out, DELTA_MINIBLOCKS as u64);
    uleb128(out, bits.len() as u64);
    let Some(&first) = bits.first() else {
        uleb128(out, 0);
        return;
    };
    uleb128(out, zigzag(first.value()));
    let mut deltas = [0i64; DELTA_BLOCK];
    let mut k = 1;
    while k < bits.len() {
        let m = DELTA_BLOCK.min(bits.len() - k);
        for (j, d) in deltas[..m].iter_mut().enumerate() {
            *d = P::delta(bits[k + j - 1], bits[k + j]);
        }
        let block = &deltas[..m];
        let min = block.iter().copied().min().unwrap_or(0);
        uleb128(out, zigzag(min));
        let mut widths = [0u8; DELTA_MINIBLOCKS];
        for (w, mb) in widths.iter_mut().zip(block.chunks(DELTA_MINIBLOCK)) {
            let max = mb.iter().map(|&d| P::offset(d, min)).max().unwrap_or(0);
            *w = bit_width(max);
        }
        out.extend_from_slice(&widths);
        for (&w, mb) in widths.iter().zip(block.chunks(DELTA_MINIBLOCK)) {
            if w == 0 {
                continue;
            }
            // A miniblock is whole groups of 8, padded with zeros.
            pack_groups(
                out,
                mb.iter().map(|&d| P::offset(d, min)),
                DELTA_MINIBLOCK,
                w,
            );
        }
        k += m;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rle_hybrid_runs_and_groups() {
        // 3 literals topped up to a group of 8 from the run of 13, then an RLE run of 8.
        let mut v = vec![1u32, 2, 3];
        v.extend(std::iter::repeat_n(7, 13));
        let mut out = Vec::new();
        rle_hybrid(&mut out, &v, 3);
        // header: 1 group, bit-packed; 8 values x 3 bits = 3 bytes; then RLE (8 << 1), value 7.
        assert_eq!(out[0], 0b11);
        assert_eq!(out.len(), 1 + 3 + 1 + 1);
        assert_eq!(&out[4..], &[16, 7]);
        // A run too short to leave 8 after topping up the literals stays bit-packed.
        let mut short = vec![1u32, 2, 3];
        short.extend(std::iter::repeat_n(7, 10));
        let mut out2 = Vec::new();
        rle_hybrid(&mut out2, &short, 3);
        assert_eq!(out2[0], (2 << 1) | 1);
        assert_eq!(out2.len(), 1 + 6);
        // 1, 2, 3, 7, 7, 7, 7, 7 packed LSB first, 3 bits each.
        let mut acc = 0u32;
        for (i, &x) in [1u32, 2, 3, 7, 7, 7, 7, 7].iter().enumerate() {
            acc |= x << (3 * i);
        }
        assert_eq!(&out[1..4], &acc.to_le_bytes()[..3]);
    }

    /// The value-by-value scan that `rle_hybrid` replaced: at each run's start, find its end.
    fn rle_hybrid_by_value(out: &mut Vec<u8>, values: &[u32], width: u8) {
        let n = values.len();
        let (mut literal_start, mut i) = (0, 0);
        while i < n {
            let v = values[i];
            let mut j = i + 1;
            while j < n && values[j] == v {
                j += 1;
            }
            let pad = (8 - (i - literal_start) % 8) % 8;
            if j - i >= 8 && j - i - pad >= 8 {
                let split = i + pad;
                if split > literal_start {
                    bit_packed_run(out, &values[literal_start..split], width);
                }
                uleb128(out, ((j - split) as u64) << 1);
                out.extend_from_slice(&v.to_le_bytes()[..usize::from(width).div_ceil(8)]);
                literal_start = j;
            }
            i = j;
        }
        if literal_start < n {
            bit_packed_run(out, &values[literal_start..], width);
        }
    }

    #[test]
    fn rle_hybrid_jumps_give_the_same_bytes_as_a_scan_by_value() {
        // Runs of 1..20 equal values (short ones common), from a fixed pseudo-random stream.
        let mut state = 0x2545_F491_4F6C_DD1Du64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        for case in 0..2000 {
            let mut values = Vec::new();
            let len = (next() % 200) as usize;
            while values.len() < len {
                let r = next();
                let run = if r % 4 == 0 { 8 + r % 12 } else { 1 + r % 7 } as usize;
                let v = (next() % 5) as u32;
                values.extend(std::iter::repeat_n(v, run.min(len - values.len())));
            }
            let (mut fast, mut slow) = (Vec::new(), Vec::new());
            rle_hybrid(&mut fast, &values, 3);
            rle_hybrid_by_value(&mut slow, &values, 3);
            assert_eq!(fast, slow, "case {case}: {values:?}");
        }
    }

    #[test]
    fn delta_header_and_constant_steps() {
        let bits: Vec<u64> = (100..=105).collect();
        let mut out = Vec::new();
        delta_binary_packed(&mut out, &bits);
        // 128, 4, 6 values, zigzag(100) = 200 (two bytes), min delta zigzag(1) = 2,
        // four zero widths and no miniblock bodies.
        assert_eq!(out, vec![0x80, 0x01, 4, 6, 0xC8, 0x01, 2, 0, 0, 0, 0]);
    }
}
