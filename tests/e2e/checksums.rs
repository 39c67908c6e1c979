//! Page checksums (format 1.5): every page of every table that a trace writes carries the
//! CRC-32 of its stored bytes, and one flipped bit in any page of any table is found by
//! `verify` and by the format's reader, each naming the file, the row group and the column;
//! so does a SQL query that reads the page (one over a constant column chunk is answered
//! from the footer's statistics and reads no page).
//!
//! The flips land in a page's stored bytes (what the CRC covers), found by walking the page
//! headers with the small Thrift reader below, independent of the writer's code. One test
//! shows that the CRC is what catches them: with the CRC forged to match, a flip decodes to
//! wrong but plausible values, which is what today's files without checksums would return.

use std::ops::Range;
use std::path::{Path, PathBuf};

use raymap_format::shard::ShardInfo;
use raymap_format::{RayMap, Table};

use super::example;

/// The lens example, 6,000 rays in 3 parts of 4 chunks, traced into `dir/NAME`; `shard`
/// traces shard 0 of 2 (which writes the per-part detector grids too).
fn traced(dir: &Path, name: &str, shard: Option<ShardInfo>) -> PathBuf {
    let scene = example(
        "examples/lens.toml",
        &[(
            "rays = 500000",
            "rays = 6000\nchunk_rays = 500\npart_chunks = 4",
        )],
    );
    let out = dir.join(name);
    let options = raymap_engine::TraceOptions {
        shard,
        ..Default::default()
    };
    raymap_engine::trace(&scene, &out, &options).expect("trace");
    out
}

/// Every Parquet file of a map, sorted.
fn parquet_files(root: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).expect("read dir") {
            let p = e.expect("entry").path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "parquet") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// One page of a file, as its header says.
#[derive(Debug, Clone)]
struct PageAt {
    row_group: usize,
    /// The column's path (`x`, `channels.list.item`).
    column: String,
    /// The stored (compressed) bytes the CRC covers.
    data: Range<usize>,
    /// The CRC field's varint bytes and value.
    crc: Option<(Range<usize>, i32)>,
}

/// Thrift compact protocol, read only as far as page headers need.
struct Compact<'a> {
    b: &'a [u8],
    at: usize,
}

impl Compact<'_> {
    fn byte(&mut self) -> u8 {
        let v = self.b[self.at];
        self.at += 1;
        v
    }

    fn varint(&mut self) -> u64 {
        let mut v = 0u64;
        for shift in (0..64).step_by(7) {
            let b = self.byte();
            v |= u64::from(b & 0x7f) << shift;
            if b & 0x80 == 0 {
                break;
            }
        }
        v
    }

    fn zigzag(&mut self) -> i64 {
        let v = self.varint();
        ((v >> 1) as i64) ^ -((v & 1) as i64)
    }

    /// Skip a value of compact type `t`.
    fn skip(&mut self, t: u8) {
        match t {
            1 | 2 => {}
            3 => self.at += 1,
            4..=6 => {
                self.varint();
            }
            7 => self.at += 8,
            8 => {
                let n = self.varint() as usize;
                self.at += n;
            }
            9 | 10 => {
                let h = self.byte();
                let n = match h >> 4 {
                    15 => self.varint() as usize,
                    n => usize::from(n),
                };
                for _ in 0..n {
                    self.skip(h & 0x0f);
                }
            }
            12 => {
                let mut last = 0i16;
                while let Some((_, t)) = self.field(&mut last) {
                    self.skip(t);
                }
            }
            other => panic!("thrift type {other} in a page header"),
        }
    }

    /// The next field's id and type, `None` at the struct's end.
    fn field(&mut self, last: &mut i16) -> Option<(i16, u8)> {
        let h = self.byte();
        if h == 0 {
            return None;
        }
        let id = match h >> 4 {
            0 => self.zigzag() as i16,
            d => *last + i16::from(d),
        };
        *last = id;
        Some((id, h & 0x0f))
    }
}

/// The page header at `at`: its length, the stored size and the CRC field.
fn page_header(bytes: &[u8], at: usize) -> (usize, usize, Option<(Range<usize>, i32)>) {
    let mut c = Compact { b: bytes, at };
    let (mut size, mut crc) = (None, None);
    let mut last = 0i16;
    while let Some((id, t)) = c.field(&mut last) {
        match (id, t) {
            (3, 5) => size = Some(c.zigzag() as usize),
            (4, 5) => {
                let start = c.at;
                let v = c.zigzag() as i32;
                crc = Some((start..c.at, v));
            }
            (_, t) => c.skip(t),
        }
    }
    (c.at - at, size.expect("compressed_page_size"), crc)
}

/// Every page of `file`, walked from each column chunk's first page to its end.
fn pages(file: &Path) -> Vec<PageAt> {
    use parquet::file::reader::FileReader;
    let bytes = std::fs::read(file).expect("read");
    let reader = parquet::file::serialized_reader::SerializedFileReader::new(bytes::Bytes::from(
        bytes.clone(),
    ))
    .expect("footer");
    let mut out = Vec::new();
    for (g, rg) in reader.metadata().row_groups().iter().enumerate() {
        for c in rg.columns() {
            let start = c.dictionary_page_offset().unwrap_or(c.data_page_offset()) as usize;
            let end = start + c.compressed_size() as usize;
            let mut at = start;
            while at < end {
                let (header, size, crc) = page_header(&bytes, at);
                let data = at + header..at + header + size;
                at = data.end;
                out.push(PageAt {
                    row_group: g,
                    column: c.column_path().string(),
                    data,
                    crc,
                });
            }
            assert_eq!(at, end, "{}: pages fill the column chunk", file.display());
        }
    }
    out
}

/// Whether the footer says the page's column chunk holds a single value and no null, or only
/// nulls: DataFusion answers such a column from the statistics without reading its pages.
fn constant_chunk(file: &Path, page: &PageAt) -> bool {
    use parquet::file::reader::FileReader;
    let r = parquet::file::serialized_reader::SerializedFileReader::new(
        std::fs::File::open(file).expect("open"),
    )
    .expect("footer");
    let rg = r.metadata().row_group(page.row_group);
    rg.columns()
        .iter()
        .find(|c| c.column_path().string() == page.column)
        .and_then(|c| Some((c.num_values(), c.statistics()?)))
        .is_some_and(|(values, s)| {
            let all_null = s.null_count_opt() == Some(values as u64);
            let one_value = s.null_count_opt() == Some(0)
                && s.min_bytes_opt().is_some()
                && s.min_bytes_opt() == s.max_bytes_opt();
            all_null || one_value
        })
}

fn flip(file: &Path, byte: usize, bit: u8) {
    let mut b = std::fs::read(file).expect("read");
    b[byte] ^= 1 << bit;
    std::fs::write(file, b).expect("write");
}

/// A small deterministic generator (SplitMix64).
struct Gen(u64);
impl Gen {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

#[test]
fn every_page_of_every_table_carries_its_crc() {
    let dir = tempfile::tempdir().expect("tmp");
    let maps = [
        traced(dir.path(), "lens.raymap", None),
        traced(
            dir.path(),
            "shard.raymap",
            Some(ShardInfo { index: 0, count: 2 }),
        ),
    ];
    let mut kinds = std::collections::BTreeSet::new();
    for root in &maps {
        let map = RayMap::open(root).expect("open");
        for p in map.parts() {
            for t in Table::ALL {
                assert!(p.file(t).page_checksums(), "{}", p.file(t).path.display());
            }
        }
        for file in parquet_files(root) {
            let rel = file.strip_prefix(root).expect("prefix");
            kinds.insert(rel.components().next().map(|c| c.as_os_str().to_owned()));
            let bytes = std::fs::read(&file).expect("read");
            let pages = pages(&file);
            assert!(!pages.is_empty(), "{}", file.display());
            for p in pages {
                let (_, crc) = p
                    .crc
                    .clone()
                    .unwrap_or_else(|| panic!("{}: {p:?} has no CRC", file.display()));
                assert_eq!(
                    crc as u32,
                    crc32fast::hash(&bytes[p.data.clone()]),
                    "{}: {p:?}",
                    file.display()
                );
            }
        }
    }
    // Every kind of table a map holds was among them.
    let names: Vec<String> = kinds
        .iter()
        .flatten()
        .map(|k| k.to_string_lossy().into_owned())
        .collect();
    for want in [
        "rays",
        "segments",
        "colours",
        "hits",
        "paths",
        "path_flux",
        "detector_results",
        "detector_parts",
        "geometry.parquet",
    ] {
        assert!(names.iter().any(|n| n == want), "{want} in {names:?}");
    }
}

/// What a read of the damaged page says, per kind of file.
fn read_that_page(root: &Path, file: &Path, page: &PageAt) -> Result<(), String> {
    let rel = file.strip_prefix(root).expect("prefix");
    let top = rel
        .components()
        .next()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .unwrap_or_default();
    let map = RayMap::open(root).map_err(|e| e.to_string())?;
    match top.as_str() {
        "detector_results" => map.detector_results().map(|_| ()),
        "geometry.parquet" => raymap_format::geometry::read_geometry(root).map(|_| ()),
        "detector_parts" => raymap_format::shard::read_part_cells(file).map(|_| ()),
        "paths" => raymap_format::reader::read_path_table(file).map(|_| ()),
        "path_flux" => raymap_format::reader::read_path_flux(file).map(|_| ()),
        table => {
            let t = Table::from_name(table).expect("a table directory");
            let part = map
                .parts()
                .iter()
                .find(|p| p.file(t).path == file)
                .expect("the file's part");
            let column = page.column.split('.').next().expect("a column");
            map.read(t, part, Some(vec![page.row_group]), Some(&[column]))
                .map(|_| ())
        }
    }
    .map_err(|e| e.to_string())
}

/// A SQL query over the table that reads every page of it, as `raymap sql` runs it (`None`
/// for files that are not one of the four ray tables).
fn query_that_page(root: &Path, file: &Path) -> Option<Result<(), String>> {
    let rel = file.strip_prefix(root).expect("prefix");
    let table = rel.components().next()?.as_os_str().to_string_lossy();
    let t = Table::from_name(&table)?;
    let map = RayMap::open(root).ok()?;
    let sel = raymap_sql::Selector::new(map, raymap_sql::QueryOptions::default()).ok()?;
    let columns: Vec<String> = t
        .schema()
        .fields()
        .iter()
        .map(|f| match f.data_type() {
            arrow_schema::DataType::List(_) => format!("sum(cardinality({}))", f.name()),
            // A sum, not a count: DataFusion answers a count from the footer's statistics
            // without reading a page.
            _ => format!("sum(CAST({} AS DOUBLE))", f.name()),
        })
        .collect();
    let sql = format!("SELECT {} FROM {}", columns.join(", "), t.name());
    Some(
        sel.sql_plan(&sql)
            .and_then(|plan| sel.collect(plan))
            .map(|_| ())
            .map_err(|e| e.to_string()),
    )
}

fn names_the_page(msg: &str, file: &Path, page: &PageAt) -> bool {
    let name = file.file_name().expect("name").to_string_lossy();
    msg.contains(name.as_ref())
        && msg.contains(&format!("row group {}", page.row_group))
        && msg.contains(&format!("`{}`", page.column))
}

#[test]
fn a_flipped_bit_in_any_page_is_found_and_named() {
    let dir = tempfile::tempdir().expect("tmp");
    let roots = [
        traced(dir.path(), "lens.raymap", None),
        traced(
            dir.path(),
            "shard.raymap",
            Some(ShardInfo { index: 0, count: 2 }),
        ),
    ];
    // Files grouped by kind, so that every kind is hit by many seeds.
    let mut by_kind: std::collections::BTreeMap<String, Vec<(usize, PathBuf)>> = Default::default();
    for (r, root) in roots.iter().enumerate() {
        for f in parquet_files(root) {
            let rel = f.strip_prefix(root).expect("prefix");
            let kind = rel
                .components()
                .next()
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .unwrap_or_default();
            by_kind.entry(kind).or_default().push((r, f));
        }
    }
    let kinds: Vec<_> = by_kind.into_iter().collect();
    let seeds: u64 = std::env::var("RAYMAP_CRC_SEEDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(96);
    for seed in 0..seeds {
        let mut g = Gen(seed ^ 0x5EED);
        let (kind, files) = &kinds[seed as usize % kinds.len()];
        let (r, file) = &files[g.below(files.len())];
        let root = &roots[*r];
        let pages = pages(file);
        let page = pages[g.below(pages.len())].clone();
        let byte = page.data.start + g.below(page.data.len());
        let bit = g.below(8) as u8;
        let what = format!(
            "seed {seed}: {kind} {} row group {} column {} byte {byte} bit {bit}",
            file.display(),
            page.row_group,
            page.column
        );
        flip(file, byte, bit);

        let map = RayMap::open(root).unwrap_or_else(|e| panic!("{what}: opens: {e}"));
        let (problems, _) = map.verify();
        assert_eq!(problems.len(), 1, "{what}: verify: {problems:?}");
        let msg = problems[0].to_string();
        assert!(names_the_page(&msg, file, &page), "{what}: verify: {msg}");

        let read = read_that_page(root, file, &page);
        let msg = read.expect_err(&format!("{what}: a read of the page must fail"));
        assert!(names_the_page(&msg, file, &page), "{what}: read: {msg}");

        // A SQL query over the table fails too, naming the page, unless DataFusion never
        // reads it: a column chunk whose statistics say it holds one value and no null
        // (`rays.flux_final` of a lens without absorption) or only nulls (`segments.triangle`
        // on analytic faces) is answered from the footer, and its damage cannot change the
        // answer.
        if let Some(q) = query_that_page(root, file) {
            match q {
                Err(msg) => assert!(names_the_page(&msg, file, &page), "{what}: query: {msg}"),
                Ok(()) => assert!(
                    constant_chunk(file, &page),
                    "{what}: a query that reads the page must fail"
                ),
            }
        }
        flip(file, byte, bit);
    }
    // The flips are undone: the maps verify clean.
    for root in &roots {
        let (problems, _) = RayMap::open(root).expect("open").verify();
        assert!(problems.is_empty(), "{problems:?}");
    }
}

/// With its CRC forged to match, a flipped bit in a position page decodes to a wrong but
/// plausible ray: the damage that files without checksums hide. The same flip with the CRC
/// as written is found.
#[test]
fn only_the_crc_sees_a_flip_that_decodes() {
    let dir = tempfile::tempdir().expect("tmp");
    let root = traced(dir.path(), "lens.raymap", None);
    let map = RayMap::open(&root).expect("open");
    let part = &map.parts()[0];
    let file = part.file(Table::Segments).path.clone();
    let before = map
        .read(Table::Segments, part, Some(vec![0]), Some(&["x"]))
        .expect("read");
    drop(map);
    let pristine = std::fs::read(&file).expect("read");
    let page = pages(&file)
        .into_iter()
        .find(|p| p.row_group == 0 && p.column == "x")
        .expect("the x page of row group 0");
    let (crc_at, _) = page.crc.clone().expect("crc");
    let mut g = Gen(7);
    let mut silent = None;
    for _ in 0..400 {
        let byte = page.data.start + g.below(page.data.len());
        let bit = g.below(8) as u8;
        let mut b = pristine.clone();
        b[byte] ^= 1 << bit;
        // Forge: the CRC of the damaged bytes, where its varint keeps its length.
        let forged = crc32fast::hash(&b[page.data.clone()]) as i32;
        let z = ((forged << 1) ^ (forged >> 31)) as u32;
        let mut v = Vec::new();
        let mut x = u64::from(z);
        while x >= 0x80 {
            v.push((x as u8) | 0x80);
            x >>= 7;
        }
        v.push(x as u8);
        if v.len() != crc_at.len() {
            continue;
        }
        b[crc_at.clone()].copy_from_slice(&v);
        std::fs::write(&file, &b).expect("write");
        let map = RayMap::open(&root).expect("open");
        let part = &map.parts()[0];
        if let Ok(after) = map.read(Table::Segments, part, Some(vec![0]), Some(&["x"]))
            && after != before
        {
            silent = Some((byte, bit));
            break;
        }
    }
    let (byte, bit) =
        silent.expect("a flip that decodes to other positions once its CRC is forged");
    let mut b = pristine.clone();
    b[byte] ^= 1 << bit;
    std::fs::write(&file, &b).expect("write");
    let map = RayMap::open(&root).expect("open");
    let err = map
        .read(
            Table::Segments,
            &map.parts()[0],
            Some(vec![0]),
            Some(&["x"]),
        )
        .expect_err("the CRC as written finds the flip");
    assert!(names_the_page(&err.to_string(), &file, &page), "{err}");
    let (problems, _) = map.verify();
    assert_eq!(problems.len(), 1, "{problems:?}");
}
