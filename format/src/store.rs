//! Where a map's files live: a local directory, or an object store named by a URL
//! (`s3://bucket/prefix`).
//!
//! The format reads and writes through plain paths. A path that starts with `SCHEME://` is
//! an object URL: its reads go to the [`Remote`] registered for that scheme (the `raymap-store`
//! crate registers `s3` through the `object_store` crate), so that this crate needs no
//! network or async code of its own. An object store has no directories and no rename; the
//! map's commit rules are kept by the order of writes instead ([`crate::upload`]): the manifest of an
//! unfinished run first, each part's `rays` object after its other tables, the finished
//! manifest last.

use std::io::Read;
use std::ops::Range;
use std::path::Path;
use std::sync::{Arc, RwLock};

use bytes::Bytes;
use parquet::file::reader::{ChunkReader, Length};

use crate::error::{Error, Result};

/// An object store, addressed by full URLs (`s3://bucket/key`). Implemented outside this
/// crate; calls block until the store answers.
pub trait Remote: Send + Sync + std::fmt::Debug {
    /// The names and sizes of the objects directly under `dir` (a URL, no trailing slash),
    /// in any order.
    fn list(&self, dir: &str) -> std::io::Result<Vec<(String, u64)>>;
    /// The size of the object, `None` where there is none.
    fn size(&self, url: &str) -> std::io::Result<Option<u64>>;
    /// Bytes `range` of the object.
    fn get_range(&self, url: &str, range: Range<u64>) -> std::io::Result<Bytes>;
    /// Create or replace the object with `bytes` (atomically: readers see all or nothing).
    fn put(&self, url: &str, bytes: Bytes) -> std::io::Result<()>;
    /// Copy an object inside the store, without the bytes passing through this machine.
    fn copy(&self, from: &str, to: &str) -> std::io::Result<()>;
    /// Remove the object (none there is not an error).
    fn delete(&self, url: &str) -> std::io::Result<()>;
}

type Registry = Vec<(String, Arc<dyn Remote>)>;
static REMOTES: RwLock<Registry> = RwLock::new(Vec::new());

/// Make URLs `SCHEME://...` go to `remote` (replacing an earlier registration).
pub fn register(scheme: &str, remote: Arc<dyn Remote>) {
    let mut r = REMOTES.write().unwrap_or_else(|e| e.into_inner());
    r.retain(|(s, _)| s != scheme);
    r.push((scheme.to_string(), remote));
}

/// The URL scheme of `path` (`s3` of `s3://b/k`), where it is a URL.
pub fn scheme(path: &Path) -> Option<&str> {
    let s = path.to_str()?;
    let (scheme, _) = s.split_once("://")?;
    let ok = scheme.len() >= 2
        && scheme.starts_with(|c: char| c.is_ascii_alphabetic())
        && scheme
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '+' | '-' | '.'));
    ok.then_some(scheme)
}

/// How many parts an upload or a merge with a store sends side by side: a store answers
/// many requests at once far faster than one after another.
pub(crate) const AT_ONCE: usize = 8;

/// How many requests a reader keeps in flight to a store while it opens a map (footers) or
/// verifies it (parts): `RAYMAP_STORE_REQUESTS`, default 64. A store answers hundreds of
/// requests at once; each one waits its round-trip time, so a map of many files opens in a
/// few round trips instead of one per file.
pub fn requests_in_flight() -> usize {
    static N: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *N.get_or_init(|| {
        std::env::var("RAYMAP_STORE_REQUESTS")
            .ok()
            .and_then(|v| v.parse().ok())
            .filter(|&n| n > 0)
            .unwrap_or(64)
    })
}

/// `work(i)` for every `i` in `0..n` on at most `workers` threads taking the next `i` as
/// they finish, the results in the order of `i`. For work that waits on a store (requests)
/// or on the CPU (decoding) with no order of its own.
pub fn parallel_map<T: Send>(n: usize, workers: usize, work: impl Fn(usize) -> T + Sync) -> Vec<T> {
    let workers = workers.clamp(1, n.max(1));
    if workers == 1 {
        return (0..n).map(work).collect();
    }
    let next = std::sync::atomic::AtomicUsize::new(0);
    let mut out: Vec<(usize, T)> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..workers)
            .map(|_| {
                s.spawn(|| {
                    let mut done = Vec::new();
                    loop {
                        let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        if i >= n {
                            return done;
                        }
                        done.push((i, work(i)));
                    }
                })
            })
            .collect();
        handles
            .into_iter()
            // A worker that panicked lost its results; they are the caller's bug, not
            // damage, and the panic is passed on.
            .flat_map(|h| h.join().unwrap_or_else(|p| std::panic::resume_unwind(p)))
            .collect()
    });
    out.sort_by_key(|(i, _)| *i);
    out.into_iter().map(|(_, t)| t).collect()
}

/// `work(i)` for every `i` in `0..n`, [`AT_ONCE`] side by side where `side_by_side`, one
/// after another otherwise. `each` takes the results in the order of `i`, a window of
/// [`AT_ONCE`] at a time (so that order-dependent sums stay as one thread makes them), and
/// the first error in that order stops the work after its window.
pub(crate) fn in_windows<T: Send>(
    n: usize,
    side_by_side: bool,
    work: impl Fn(usize) -> Result<T> + Sync,
    mut each: impl FnMut(T) -> Result<()>,
) -> Result<()> {
    let window = if side_by_side { AT_ONCE } else { 1 };
    for start in (0..n).step_by(window) {
        let end = (start + window).min(n);
        let done: Vec<Result<T>> = if end - start == 1 {
            vec![work(start)]
        } else {
            let work = &work;
            std::thread::scope(|s| {
                let handles: Vec<_> = (start..end).map(|i| s.spawn(move || work(i))).collect();
                handles
                    .into_iter()
                    .map(|h| {
                        h.join()
                            .unwrap_or_else(|_| Err(Error::invalid("a worker thread panicked")))
                    })
                    .collect()
            })
        };
        for d in done {
            each(d?)?;
        }
    }
    Ok(())
}

/// Whether `path` names an object store location instead of a local file.
pub fn is_remote(path: &Path) -> bool {
    scheme(path).is_some()
}

/// The store of a URL path with the URL as a string; `None` for a local path.
fn remote_of(path: &Path) -> Result<Option<(Arc<dyn Remote>, String)>> {
    let Some(scheme) = scheme(path) else {
        return Ok(None);
    };
    let r = REMOTES.read().unwrap_or_else(|e| e.into_inner());
    match r.iter().find(|(s, _)| s == scheme) {
        Some((_, remote)) => Ok(Some((
            remote.clone(),
            path.to_string_lossy().trim_end_matches('/').to_string(),
        ))),
        None => Err(Error::invalid(format!(
            "{}: this raymap cannot read `{scheme}://` locations{}",
            path.display(),
            if r.is_empty() {
                " (build it with `--features s3` for S3 and S3-compatible stores)".to_string()
            } else {
                format!(
                    "; it knows {}",
                    r.iter()
                        .map(|(s, _)| format!("{s}://"))
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            }
        ))),
    }
}

/// A file to read: local, or an object read by ranges as the Parquet reader asks for them.
#[derive(Debug)]
pub enum Source {
    Local(std::fs::File),
    Remote(RemoteFile),
}

/// An object of known size in a [`Remote`], with the block last fetched.
#[derive(Debug, Clone)]
pub struct RemoteFile {
    remote: Arc<dyn Remote>,
    url: String,
    len: u64,
    /// `(offset, bytes)` of the last block fetched. The Parquet reader asks for each column
    /// chunk of a row group in turn, and the chunks lie side by side: one request of a block
    /// answers the next ones (measured on moto: `raymap verify` of a 4 M-ray lens map took
    /// 255 s with a request per column chunk).
    block: Arc<std::sync::Mutex<Option<(u64, Bytes)>>>,
}

/// The least a read of an object fetches.
const FETCH_BLOCK: u64 = 8 << 20;
/// The least a read that ends at the end of an object fetches (a Parquet footer: its length
/// is in the last 8 bytes, the footer itself right before them).
const FETCH_TAIL: u64 = 256 << 10;

impl RemoteFile {
    fn new(remote: Arc<dyn Remote>, url: String, len: u64) -> RemoteFile {
        RemoteFile {
            remote,
            url,
            len,
            block: Arc::default(),
        }
    }

    /// Bytes `range`, from the block fetched last where it holds them; otherwise a block
    /// of at least [`FETCH_BLOCK`] from the range's start (at least [`FETCH_TAIL`] before
    /// the end for a read of the object's end) is fetched and kept.
    fn get(&self, range: Range<u64>) -> std::io::Result<Bytes> {
        let mut block = self.block.lock().unwrap_or_else(|e| e.into_inner());
        if let Some((at, bytes)) = block.as_ref()
            && range.start >= *at
            && range.end <= at + bytes.len() as u64
        {
            let from = usize::try_from(range.start - at).unwrap_or(usize::MAX);
            let to = usize::try_from(range.end - at).unwrap_or(usize::MAX);
            return Ok(bytes.slice(from..to));
        }
        let fetch = if range.end == self.len {
            self.len
                .saturating_sub(FETCH_TAIL.max(range.end - range.start))..self.len
        } else {
            range.start..(range.start + FETCH_BLOCK).max(range.end).min(self.len)
        };
        let bytes = self.remote.get_range(&self.url, fetch.clone())?;
        let from = usize::try_from(range.start - fetch.start).unwrap_or(usize::MAX);
        let to = usize::try_from(range.end - fetch.start).unwrap_or(usize::MAX);
        if to > bytes.len() {
            return Err(std::io::Error::new(
                std::io::ErrorKind::UnexpectedEof,
                format!("{}: {} bytes where {to} were asked", self.url, bytes.len()),
            ));
        }
        let out = bytes.slice(from..to);
        *block = Some((fetch.start, bytes));
        Ok(out)
    }
}

/// Open `path` for reading; a missing file is an [`Error::Io`] of kind `NotFound`.
pub fn open(path: &Path) -> Result<Source> {
    match remote_of(path)? {
        None => std::fs::File::open(path)
            .map(Source::Local)
            .map_err(|e| Error::io(path, e)),
        Some((remote, url)) => match remote.size(&url).map_err(|e| Error::io(path, e))? {
            Some(len) => Ok(Source::Remote(RemoteFile::new(remote, url, len))),
            None => Err(Error::io(path, std::io::ErrorKind::NotFound.into())),
        },
    }
}

/// Open `path`, whose size a listing gave: an object is then opened without asking the
/// store for its size again.
pub fn open_sized(path: &Path, size: u64) -> Result<Source> {
    match remote_of(path)? {
        None => open(path),
        Some((remote, url)) => Ok(Source::Remote(RemoteFile::new(remote, url, size))),
    }
}

/// Open `path` for reading, `None` where it does not exist.
pub fn open_if_exists(path: &Path) -> Result<Option<Source>> {
    match open(path) {
        Ok(s) => Ok(Some(s)),
        Err(Error::Io { source, .. }) if source.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(e),
    }
}

impl Source {
    /// The whole file (`path` names it in errors).
    pub fn read_all(&self, path: &Path) -> Result<Bytes> {
        let len = match self {
            Source::Local(f) => f.metadata().map_err(|e| Error::io(path, e))?.len(),
            Source::Remote(r) => r.len,
        };
        let n = usize::try_from(len)
            .map_err(|_| Error::invalid(format!("{}: too large", path.display())))?;
        self.get_bytes(0, n)
            .map_err(|e| Error::corrupt(path, e.to_string()))
    }
}

impl Length for Source {
    fn len(&self) -> u64 {
        match self {
            Source::Local(f) => Length::len(f),
            Source::Remote(r) => r.len,
        }
    }
}

/// A reader of an object from an offset on, fetching it a block at a time.
#[derive(Debug)]
pub struct RemoteRead {
    file: RemoteFile,
    pos: u64,
    block: Bytes,
}

/// How much of an object one sequential read fetches.
const READ_BLOCK: u64 = 8 << 20;

impl Read for RemoteRead {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        if self.block.is_empty() {
            if self.pos >= self.file.len {
                return Ok(0);
            }
            let end = (self.pos + READ_BLOCK).min(self.file.len);
            self.block = self.file.get(self.pos..end)?;
            self.pos = end;
        }
        let n = buf.len().min(self.block.len());
        buf[..n].copy_from_slice(&self.block[..n]);
        self.block = self.block.slice(n..);
        Ok(n)
    }
}

/// Either reader of a [`Source`].
#[derive(Debug)]
pub enum SourceRead {
    Local(std::io::BufReader<std::fs::File>),
    Remote(RemoteRead),
}

impl Read for SourceRead {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        match self {
            SourceRead::Local(r) => r.read(buf),
            SourceRead::Remote(r) => r.read(buf),
        }
    }
}

impl ChunkReader for Source {
    type T = SourceRead;

    fn get_read(&self, start: u64) -> parquet::errors::Result<SourceRead> {
        match self {
            Source::Local(f) => f.get_read(start).map(SourceRead::Local),
            Source::Remote(r) => Ok(SourceRead::Remote(RemoteRead {
                file: r.clone(),
                pos: start.min(r.len),
                block: Bytes::new(),
            })),
        }
    }

    fn get_bytes(&self, start: u64, length: usize) -> parquet::errors::Result<Bytes> {
        match self {
            Source::Local(f) => f.get_bytes(start, length),
            Source::Remote(r) => {
                let end = start.saturating_add(length as u64);
                if end > r.len {
                    return Err(parquet::errors::ParquetError::EOF(format!(
                        "{length} bytes at {start} of a {}-byte object",
                        r.len
                    )));
                }
                r.get(start..end)
                    .map_err(|e| parquet::errors::ParquetError::External(Box::new(e)))
            }
        }
    }
}

/// The whole file at `path`, `None` where it does not exist.
pub fn read_if_exists(path: &Path) -> Result<Option<Bytes>> {
    match open_if_exists(path)? {
        Some(s) => s.read_all(path).map(Some),
        None => Ok(None),
    }
}

/// Whether a file exists at `path`.
pub fn exists(path: &Path) -> Result<bool> {
    match remote_of(path)? {
        None => Ok(path.exists()),
        Some((remote, url)) => Ok(remote.size(&url).map_err(|e| Error::io(path, e))?.is_some()),
    }
}

/// Whether `path` is a directory, or a prefix with objects under it.
pub fn is_dir(path: &Path) -> Result<bool> {
    match remote_of(path)? {
        None => Ok(path.is_dir()),
        Some((remote, url)) => {
            // The objects of a map lie one level down (`rays/part-...`) or at its top.
            let top = remote.list(&url).map_err(|e| Error::io(path, e))?;
            Ok(!top.is_empty())
        }
    }
}

/// The names in `dir`, sorted; none for a missing directory or an empty prefix.
pub fn list_names(dir: &Path) -> Result<Vec<String>> {
    match remote_of(dir)? {
        None => crate::files::list_names(dir),
        Some(_) => Ok(list_sizes(dir)?.into_iter().map(|(n, _)| n).collect()),
    }
}

/// The names in `dir` with their sizes, sorted by name; none for a missing directory.
pub fn list_sizes(dir: &Path) -> Result<Vec<(String, u64)>> {
    match remote_of(dir)? {
        None => crate::files::list_names(dir)?
            .into_iter()
            .filter_map(|n| {
                let p = dir.join(&n);
                match std::fs::metadata(&p) {
                    Ok(m) => Some(Ok((n, m.len()))),
                    // Gone since the listing (a writer's temporary file renamed).
                    Err(e) if e.kind() == std::io::ErrorKind::NotFound => None,
                    Err(e) => Some(Err(Error::io(&p, e))),
                }
            })
            .collect(),
        Some((remote, url)) => {
            let mut names = remote.list(&url).map_err(|e| Error::io(dir, e))?;
            names.sort();
            Ok(names)
        }
    }
}

/// Create or replace the file at `path` with `bytes`: locally a temporary file renamed into
/// place, remotely one put.
pub fn write(path: &Path, bytes: Bytes) -> Result<()> {
    match remote_of(path)? {
        None => {
            let dir = path.parent().unwrap_or(Path::new("."));
            std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
            let name = path
                .file_name()
                .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
            let tmp = dir.join(crate::files::tmp_name(&name));
            crate::files::write_synced(&tmp, &bytes)?;
            std::fs::rename(&tmp, path).map_err(|e| Error::io(path, e))?;
            crate::files::sync_dir(dir)
        }
        Some((remote, url)) => remote.put(&url, bytes).map_err(|e| Error::io(path, e)),
    }
}

/// Remove the file at `path` (none there is not an error).
pub fn remove(path: &Path) -> Result<()> {
    match remote_of(path)? {
        None => match std::fs::remove_file(path) {
            Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(Error::io(path, e)),
            _ => Ok(()),
        },
        Some((remote, url)) => remote.delete(&url).map_err(|e| Error::io(path, e)),
    }
}

/// Make `to` a copy of `from` without re-encoding it: a hard link (or a copy) between local
/// files, a copy inside the store between objects of one store, the bytes otherwise.
pub fn link(from: &Path, to: &Path) -> Result<()> {
    match (remote_of(from)?, remote_of(to)?) {
        (None, None) => {
            if std::fs::hard_link(from, to).is_ok() {
                return Ok(());
            }
            std::fs::copy(from, to)
                .map(|_| ())
                .map_err(|e| Error::io(to, e))
        }
        (Some((a, fu)), Some((b, tu))) if Arc::ptr_eq(&a, &b) => {
            a.copy(&fu, &tu).map_err(|e| Error::io(to, e))
        }
        _ => {
            let bytes = open(from)?.read_all(from)?;
            write(to, bytes)
        }
    }
}
