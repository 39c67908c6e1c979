//! Ray maps on object storage: `s3://bucket/prefix` locations for every raymap command.
//!
//! The format crate reads and writes through its [`Remote`] trait; this crate implements it
//! for S3 and S3-compatible stores with the `object_store` crate, the client DataFusion uses,
//! and hands the same client to DataFusion ([`object_store_for`]) so that SQL scans read the
//! objects directly. Credentials, region and endpoint come from the usual `AWS_*`
//! environment variables (`AWS_ACCESS_KEY_ID`, `AWS_SECRET_ACCESS_KEY`, `AWS_REGION`,
//! `AWS_ENDPOINT_URL`, `AWS_ALLOW_HTTP` for a plain-HTTP endpoint).
//!
//! The format's calls are blocking; they run on a small runtime of this crate's own, so that
//! a caller inside another runtime (DataFusion's, the server's) can wait on them.

use std::collections::HashMap;
use std::future::Future;
use std::ops::Range;
use std::sync::{Arc, Mutex, OnceLock};
use std::time::Duration;

use bytes::Bytes;
use futures::StreamExt;
use object_store::aws::AmazonS3Builder;
use object_store::path::Path as ObjectPath;
use object_store::{ObjectStore, ObjectStoreExt, PutPayload, RetryConfig};
use raymap_format::store::Remote;

/// The scheme this crate serves.
pub const SCHEME: &str = "s3";

/// Make `s3://` locations readable and writable by the format crate (idempotent).
pub fn install() {
    static ONCE: OnceLock<()> = OnceLock::new();
    ONCE.get_or_init(|| raymap_format::store::register(SCHEME, Arc::new(S3)));
}

/// The client for `bucket`, for DataFusion's object-store registry (`s3://bucket`).
pub fn object_store_for(bucket: &str) -> std::io::Result<Arc<dyn ObjectStore>> {
    client(bucket).map(|c| c as Arc<dyn ObjectStore>)
}

/// `(bucket, key)` of `s3://bucket/key`.
pub fn split_url(url: &str) -> std::io::Result<(&str, &str)> {
    let rest = url
        .strip_prefix("s3://")
        .ok_or_else(|| std::io::Error::other(format!("{url}: not an s3:// location")))?;
    let (bucket, key) = rest.split_once('/').unwrap_or((rest, ""));
    if bucket.is_empty() {
        return Err(std::io::Error::other(format!("{url}: no bucket name")));
    }
    Ok((bucket, key.trim_end_matches('/')))
}

type Client = Arc<object_store::aws::AmazonS3>;

fn client(bucket: &str) -> std::io::Result<Client> {
    static CLIENTS: OnceLock<Mutex<HashMap<String, Client>>> = OnceLock::new();
    let mut clients = CLIENTS
        .get_or_init(Default::default)
        .lock()
        .unwrap_or_else(|e| e.into_inner());
    if let Some(c) = clients.get(bucket) {
        return Ok(c.clone());
    }
    // A few retries, not the default three minutes of them: a store that is down should be
    // an error the user sees soon.
    let retry = RetryConfig {
        max_retries: 4,
        retry_timeout: Duration::from_secs(30),
        ..RetryConfig::default()
    };
    let c = AmazonS3Builder::from_env()
        .with_bucket_name(bucket)
        .with_retry(retry)
        .build()
        .map(Arc::new)
        .map_err(|e| std::io::Error::other(format!("s3://{bucket}: {e}")))?;
    clients.insert(bucket.to_string(), c.clone());
    Ok(c)
}

fn runtime() -> std::io::Result<&'static tokio::runtime::Runtime> {
    static RT: OnceLock<std::io::Result<tokio::runtime::Runtime>> = OnceLock::new();
    RT.get_or_init(|| {
        tokio::runtime::Builder::new_multi_thread()
            .worker_threads(2)
            .thread_name("raymap-s3")
            .enable_all()
            .build()
    })
    .as_ref()
    .map_err(|e| std::io::Error::other(format!("starting the S3 client's runtime: {e}")))
}

/// Run `f` on this crate's runtime and wait for it, from any thread (also from inside
/// another runtime, whose thread then waits like on a blocking read).
fn block<T: Send + 'static>(
    f: impl Future<Output = std::io::Result<T>> + Send + 'static,
) -> std::io::Result<T> {
    let (tx, rx) = std::sync::mpsc::sync_channel(1);
    runtime()?.spawn(async move {
        let _ = tx.send(f.await);
    });
    rx.recv()
        .map_err(|_| std::io::Error::other("the S3 client's runtime stopped"))?
}

fn io(url: &str, e: object_store::Error) -> std::io::Error {
    match e {
        object_store::Error::NotFound { .. } => std::io::Error::new(
            std::io::ErrorKind::NotFound,
            format!("{url}: no such object"),
        ),
        e => std::io::Error::other(e.to_string()),
    }
}

fn locate(url: &str) -> std::io::Result<(Client, ObjectPath)> {
    let (bucket, key) = split_url(url)?;
    let path = ObjectPath::parse(key)
        .map_err(|e| std::io::Error::other(format!("{url}: not an object key: {e}")))?;
    Ok((client(bucket)?, path))
}

/// S3 through `object_store`, one client per bucket.
#[derive(Debug, Default)]
pub struct S3;

impl Remote for S3 {
    fn list(&self, dir: &str) -> std::io::Result<Vec<(String, u64)>> {
        let (c, prefix) = locate(dir)?;
        let url = dir.to_string();
        block(async move {
            let prefix = (!prefix.as_ref().is_empty()).then_some(prefix);
            let listed = c
                .list_with_delimiter(prefix.as_ref())
                .await
                .map_err(|e| io(&url, e))?;
            Ok(listed
                .objects
                .into_iter()
                .filter_map(|m| Some((m.location.filename()?.to_string(), m.size)))
                .collect())
        })
    }

    fn size(&self, url: &str) -> std::io::Result<Option<u64>> {
        let (c, path) = locate(url)?;
        let url = url.to_string();
        block(async move {
            match c.head(&path).await {
                Ok(m) => Ok(Some(m.size)),
                Err(object_store::Error::NotFound { .. }) => Ok(None),
                Err(e) => Err(io(&url, e)),
            }
        })
    }

    fn get_range(&self, url: &str, range: Range<u64>) -> std::io::Result<Bytes> {
        let (c, path) = locate(url)?;
        let url = url.to_string();
        block(async move { c.get_range(&path, range).await.map_err(|e| io(&url, e)) })
    }

    fn put(&self, url: &str, bytes: Bytes) -> std::io::Result<()> {
        let (c, path) = locate(url)?;
        let url = url.to_string();
        block(async move {
            // One request up to 64 MiB; larger files in parts of 16 MiB, sent four at a
            // time (S3 takes up to 5 GiB in one request, but one slow request then holds all).
            if bytes.len() <= 64 << 20 {
                c.put(&path, PutPayload::from(bytes))
                    .await
                    .map(|_| ())
                    .map_err(|e| io(&url, e))
            } else {
                let upload = c.put_multipart(&path).await.map_err(|e| io(&url, e))?;
                let mut w = object_store::WriteMultipart::new_with_chunk_size(upload, 16 << 20);
                for piece in bytes.chunks(16 << 20) {
                    w.wait_for_capacity(4).await.map_err(|e| io(&url, e))?;
                    w.write(piece);
                }
                w.finish().await.map(|_| ()).map_err(|e| io(&url, e))
            }
        })
    }

    fn copy(&self, from: &str, to: &str) -> std::io::Result<()> {
        let (a, src) = locate(from)?;
        let (b, dst) = locate(to)?;
        let (from, to) = (from.to_string(), to.to_string());
        block(async move {
            if Arc::ptr_eq(&a, &b) {
                return a.copy(&src, &dst).await.map_err(|e| io(&to, e));
            }
            // Between buckets: through this machine.
            let bytes = a
                .get(&src)
                .await
                .map_err(|e| io(&from, e))?
                .bytes()
                .await
                .map_err(|e| io(&from, e))?;
            b.put(&dst, PutPayload::from(bytes))
                .await
                .map(|_| ())
                .map_err(|e| io(&to, e))
        })
    }

    fn delete(&self, url: &str) -> std::io::Result<()> {
        let (c, path) = locate(url)?;
        let url = url.to_string();
        block(async move {
            match c.delete(&path).await {
                Ok(()) | Err(object_store::Error::NotFound { .. }) => Ok(()),
                Err(e) => Err(io(&url, e)),
            }
        })
    }
}

/// Every object under `prefix` (recursively), for tests and tools.
pub fn list_all(prefix: &str) -> std::io::Result<Vec<(String, u64)>> {
    let (c, path) = locate(prefix)?;
    let (bucket, _) = split_url(prefix)?;
    let base = format!("s3://{bucket}/");
    let url = prefix.to_string();
    block(async move {
        let prefix = (!path.as_ref().is_empty()).then_some(path);
        let mut s = c.list(prefix.as_ref());
        let mut out = Vec::new();
        while let Some(m) = s.next().await {
            let m = m.map_err(|e| io(&url, e))?;
            out.push((format!("{base}{}", m.location), m.size));
        }
        out.sort();
        Ok(out)
    })
}
