//! Parquet page headers with the page's CRC-32, as the format's encoder writes them.
//!
//! parquet-rs's page writer leaves the header's `crc` field empty. Parquet's spec
//! (`parquet.thrift`, `PageHeader.crc`) defines it as the standard CRC-32 (the polynomial of
//! gzip and zlib, as `crc32fast` computes it) of the page's bytes as stored, after
//! compression, without the header, for data and dictionary pages. The header is a Thrift
//! compact-protocol struct; the few fields the encoder writes are written here by hand:
//!
//! ```text
//! PageHeader { 1: type, 2: uncompressed_page_size, 3: compressed_page_size, 4: crc,
//!              5: DataPageHeader { 1: num_values, 2: encoding, 3: def_enc, 4: rep_enc }
//!            | 7: DictionaryPageHeader { 1: num_values, 2: encoding, 3: is_sorted } }
//! ```
//!
//! Without a CRC the bytes are exactly those of parquet-rs's `SerializedPageWriter` (a test
//! compares them), so a file differs from before only by the four to six bytes of the field.

use std::path::Path;
use std::sync::Arc;

use arrow_array::RecordBatch;
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use parquet::basic::Encoding;
use parquet::file::metadata::{ColumnChunkMetaData, ParquetMetaData};

use crate::error::{Error, Result};
use crate::store;

/// The key-value entry a file whose every page carries its CRC has in its footer, so that a
/// reader can tell checked files from those written before checksums without reading a page.
pub const PAGE_CRC_KEY: &str = "raymap.page_crc";
/// Its value: the checksum, as the Parquet spec names it.
pub const PAGE_CRC_VALUE: &str = "crc32";

/// What a page is, with the fields of its own header.
#[derive(Debug, Clone, Copy)]
pub(crate) enum PageKind {
    Dictionary {
        values: u32,
        encoding: Encoding,
    },
    Data {
        values: u32,
        encoding: Encoding,
        def_levels: Encoding,
        rep_levels: Encoding,
    },
}

/// Where a page went in its column chunk and how big it is, its header included (what the
/// column-chunk metadata and the offset index count).
#[derive(Debug, Clone, Copy)]
pub(crate) struct PageSpan {
    pub offset: u64,
    pub compressed: u64,
    pub uncompressed: u64,
}

/// Append one page (its header, then `data` as stored) to `out`; `uncompressed` is the size
/// of the page before compression. The header carries the CRC of `data` when `crc` is set.
pub(crate) fn write_page(
    out: &mut Vec<u8>,
    kind: PageKind,
    uncompressed: usize,
    data: &[u8],
    crc: bool,
) -> PageSpan {
    let offset = out.len();
    let mut w = Compact::new(out);
    let page_type = match kind {
        PageKind::Data { .. } => 0,
        PageKind::Dictionary { .. } => 2,
    };
    w.i32(1, page_type);
    w.i32(2, uncompressed as i32);
    w.i32(3, data.len() as i32);
    if crc {
        w.i32(4, crc32fast::hash(data) as i32);
    }
    match kind {
        PageKind::Data {
            values,
            encoding,
            def_levels,
            rep_levels,
        } => {
            w.begin_struct(5);
            w.i32(1, values as i32);
            w.i32(2, encoding_id(encoding));
            w.i32(3, encoding_id(def_levels));
            w.i32(4, encoding_id(rep_levels));
            w.end_struct();
        }
        PageKind::Dictionary { values, encoding } => {
            w.begin_struct(7);
            w.i32(1, values as i32);
            w.i32(2, encoding_id(encoding));
            w.bool(3, false);
            w.end_struct();
        }
    }
    w.end_struct();
    let header = out.len() - offset;
    out.extend_from_slice(data);
    PageSpan {
        offset: offset as u64,
        compressed: (header + data.len()) as u64,
        uncompressed: (header + uncompressed) as u64,
    }
}

/// The Thrift enum value of an encoding (`parquet.thrift`): parquet-rs declares the enum
/// with the spec's values.
fn encoding_id(e: Encoding) -> i32 {
    e as i32
}

/// The Thrift compact protocol's struct writing, for i32 and bool fields and nested structs.
struct Compact<'a> {
    out: &'a mut Vec<u8>,
    /// The last field id of each open struct, innermost last.
    last: Vec<i16>,
}

impl<'a> Compact<'a> {
    fn new(out: &'a mut Vec<u8>) -> Self {
        Compact { out, last: vec![0] }
    }

    fn field(&mut self, id: i16, kind: u8) {
        let last = self.last.last_mut().expect("a struct is open");
        let delta = id - *last;
        if (1..=15).contains(&delta) {
            self.out.push(((delta as u8) << 4) | kind);
        } else {
            self.out.push(kind);
            varint(self.out, zigzag(i64::from(id)));
        }
        *last = id;
    }

    fn i32(&mut self, id: i16, v: i32) {
        self.field(id, 5);
        varint(self.out, zigzag(i64::from(v)));
    }

    fn bool(&mut self, id: i16, v: bool) {
        self.field(id, if v { 1 } else { 2 });
    }

    fn begin_struct(&mut self, id: i16) {
        self.field(id, 12);
        self.last.push(0);
    }

    fn end_struct(&mut self) {
        self.out.push(0);
        self.last.pop();
    }
}

fn zigzag(v: i64) -> u64 {
    ((v << 1) ^ (v >> 63)) as u64
}

fn varint(out: &mut Vec<u8>, mut v: u64) {
    while v >= 0x80 {
        out.push((v as u8) | 0x80);
        v >>= 7;
    }
    out.push(v as u8);
}

// Reading: checking pages and reading the small tables.

/// Read every page of the given row groups (all when `None`) of the file at `path` and
/// check it: its CRC-32 where it has one, and that it decompresses. The first damaged page
/// found, as an error naming the file, the row group and the column.
pub(crate) fn check_pages(
    path: &Path,
    bytes: u64,
    meta: &ParquetMetaData,
    row_groups: Option<&[usize]>,
) -> Result<()> {
    let all: Vec<usize> = (0..meta.num_row_groups()).collect();
    let source = Arc::new(store::open_sized(path, bytes)?);
    for &g in row_groups.unwrap_or(&all) {
        let Some(rg) = meta.row_groups().get(g) else {
            continue;
        };
        for column in rg.columns() {
            if let Err(e) = check_column_pages(&source, column, rg.num_rows()) {
                return Err(Error::corrupt(
                    path,
                    format!(
                        "row group {g}, column `{}` (column chunk at byte {}): {}",
                        column.column_path().string(),
                        column
                            .dictionary_page_offset()
                            .unwrap_or(column.data_page_offset()),
                        page_error_text(&e)
                    ),
                ));
            }
        }
    }
    Ok(())
}

/// Every row of a small whole table (detector results and grids, geometry, a path table)
/// read at once; damage (an unreadable footer, a column chunk outside the file, a page whose
/// CRC-32 or compression fails) is an error naming the file, and the row group and column
/// where a page is damaged.
pub(crate) fn read_small_table(path: &Path, file: store::Source) -> Result<Vec<RecordBatch>> {
    let bytes = parquet::file::reader::Length::len(&file);
    let builder = ParquetRecordBatchReaderBuilder::try_new(file)
        .map_err(|e| Error::corrupt(path, format!("unreadable Parquet ({e})")))?;
    let meta = Arc::clone(builder.metadata());
    for (i, rg) in meta.row_groups().iter().enumerate() {
        check_column_chunks(path, i, rg, bytes)?;
    }
    let reader = builder
        .with_batch_size(1 << 20)
        .build()
        .map_err(|e| Error::corrupt(path, format!("unreadable Parquet ({e})")))?;
    let mut out = Vec::new();
    for batch in reader {
        match batch {
            Ok(b) => out.push(b),
            Err(e) => {
                return Err(match check_pages(path, bytes, &meta, None) {
                    Err(located) => located,
                    Ok(()) => Error::corrupt(path, e.to_string()),
                });
            }
        }
    }
    Ok(out)
}

/// Whether a footer says that every page of its file carries its CRC-32.
pub fn footer_says_checksums(meta: &ParquetMetaData) -> bool {
    meta.file_metadata().key_value_metadata().is_some_and(|kv| {
        kv.iter()
            .any(|e| e.key == PAGE_CRC_KEY && e.value.as_deref() == Some(PAGE_CRC_VALUE))
    })
}

/// Every page of one column chunk read, its CRC checked (parquet-rs's `crc` feature) and
/// its bytes decompressed.
fn check_column_pages(
    source: &Arc<store::Source>,
    column: &ColumnChunkMetaData,
    rows: i64,
) -> parquet::errors::Result<()> {
    use parquet::column::page::PageReader;
    let mut pages = parquet::file::serialized_reader::SerializedPageReader::new(
        Arc::clone(source),
        column,
        rows.max(0) as usize,
        None,
    )?;
    while pages.get_next_page()?.is_some() {}
    Ok(())
}

/// A page reader's error in the words of a ray map's damage.
fn page_error_text(e: &impl std::fmt::Display) -> String {
    let text = e.to_string();
    if text.contains("CRC checksum mismatch") {
        "page CRC-32 mismatch: the bytes on disk are not those written".to_string()
    } else {
        format!("unreadable page ({text})")
    }
}
/// The Parquet reader asserts (panics) on column chunks with negative offsets or sizes; a
/// damaged footer must be an error instead. Checks row group `i` against the file's length.
pub(crate) fn check_column_chunks(
    path: &Path,
    i: usize,
    rg: &parquet::file::metadata::RowGroupMetaData,
    bytes: u64,
) -> Result<()> {
    for (c, column) in rg.columns().iter().enumerate() {
        let start = column
            .dictionary_page_offset()
            .unwrap_or(column.data_page_offset());
        let len = column.compressed_size();
        let inside = start >= 0
            && len >= 0
            && column.data_page_offset() >= 0
            && (start as u64)
                .checked_add(len as u64)
                .is_some_and(|end| end <= bytes);
        if !inside {
            return Err(Error::corrupt(
                path,
                format!(
                    "row group {i}, column {c}: column chunk at {start} of {len} bytes lies outside the file's {bytes} bytes"
                ),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use parquet::column::page::{CompressedPage, Page, PageWriter};
    use parquet::file::writer::{SerializedPageWriter, TrackedWrite};

    /// parquet-rs's bytes for the same page, which has no CRC.
    fn reference(page: Page, uncompressed: usize) -> Vec<u8> {
        let mut sink = TrackedWrite::new(Vec::new());
        {
            let mut w = SerializedPageWriter::new(&mut sink);
            w.write_page(CompressedPage::new(page, uncompressed))
                .expect("write");
        }
        sink.into_inner().expect("inner")
    }

    #[test]
    fn without_a_crc_the_header_is_parquet_rs_s_own() {
        let data: Vec<u8> = (0..300u32).map(|i| (i * 7) as u8).collect();
        for (values, uncompressed) in [(0u32, 0usize), (1, 17), (70_000, 1 << 20), (5, 300)] {
            let mut ours = Vec::new();
            write_page(
                &mut ours,
                PageKind::Data {
                    values,
                    encoding: Encoding::DELTA_BINARY_PACKED,
                    def_levels: Encoding::RLE,
                    rep_levels: Encoding::RLE,
                },
                uncompressed,
                &data,
                false,
            );
            let theirs = reference(
                Page::DataPage {
                    buf: bytes::Bytes::from(data.clone()),
                    num_values: values,
                    encoding: Encoding::DELTA_BINARY_PACKED,
                    def_level_encoding: Encoding::RLE,
                    rep_level_encoding: Encoding::RLE,
                    statistics: None,
                },
                uncompressed,
            );
            assert_eq!(ours, theirs, "data page of {values} values");

            let mut ours = Vec::new();
            write_page(
                &mut ours,
                PageKind::Dictionary {
                    values,
                    encoding: Encoding::PLAIN,
                },
                uncompressed,
                &data,
                false,
            );
            let theirs = reference(
                Page::DictionaryPage {
                    buf: bytes::Bytes::from(data.clone()),
                    num_values: values,
                    encoding: Encoding::PLAIN,
                    is_sorted: false,
                },
                uncompressed,
            );
            assert_eq!(ours, theirs, "dictionary page of {values} values");
        }
    }

    #[test]
    fn crc_is_the_zlib_crc32_of_the_stored_bytes() {
        // Known answer: CRC-32 of "123456789" is 0xCBF43926 (the check value of the
        // CRC-32/ISO-HDLC catalogue entry, the one gzip, zlib and Parquet use).
        let data = b"123456789";
        let mut out = Vec::new();
        let span = write_page(
            &mut out,
            PageKind::Data {
                values: 9,
                encoding: Encoding::PLAIN,
                def_levels: Encoding::RLE,
                rep_levels: Encoding::RLE,
            },
            9,
            data,
            true,
        );
        assert_eq!(span.compressed as usize, out.len());
        // The field follows the sizes: header byte 0x15 (delta 1, i32), zigzag varint.
        let crc = 0xCBF4_3926u32 as i32;
        let mut field = vec![0x15];
        varint(&mut field, zigzag(i64::from(crc)));
        assert!(
            out.windows(field.len()).any(|w| w == field.as_slice()),
            "{out:02x?}"
        );
        assert!(out.ends_with(data));
    }
}
