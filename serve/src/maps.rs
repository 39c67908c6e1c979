//! The maps a server serves: one map, or every map in a directory, each opened for queries
//! once and opened again when its committed parts change (a trace appending to it, a
//! second map written beside it): what a request sees is the map as last committed.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::SystemTime;

use raymap_format::manifest::MANIFEST_FILE;
use raymap_sql::{QueryOptions, Selector};

use crate::error::{Error, Result};

/// What changes when a map changes: its manifest, and the names of its committed parts
/// (a part counts once its `rays` file exists).
#[derive(Debug, Clone, PartialEq, Eq)]
struct Fingerprint {
    manifest: (Option<SystemTime>, u64),
    rays: Vec<String>,
}

fn fingerprint(map: &Path) -> Result<Fingerprint> {
    use raymap_format::store;
    if store::is_remote(map) {
        // An object store gives sizes, not times: a run that starts, commits or finishes
        // changes the manifest's length or the `rays` objects.
        let manifest = store::list_sizes(map)?
            .into_iter()
            .find(|(n, _)| n == MANIFEST_FILE)
            .map_or(0, |(_, b)| b);
        let rays = store::list_names(&map.join("rays"))?
            .into_iter()
            .filter(|n| n.ends_with(".parquet"))
            .collect();
        return Ok(Fingerprint {
            manifest: (None, manifest),
            rays,
        });
    }
    let m = std::fs::metadata(map.join(MANIFEST_FILE))?;
    let mut rays: Vec<String> = std::fs::read_dir(map.join("rays"))?
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|n| n.ends_with(".parquet"))
        .collect();
    rays.sort();
    Ok(Fingerprint {
        manifest: (m.modified().ok(), m.len()),
        rays,
    })
}

fn is_map(dir: &Path) -> bool {
    dir.join(MANIFEST_FILE).is_file()
}

/// One map in an object store (`s3://bucket/prefix`): served alone, its name the last
/// part of its prefix.
fn remote_map(path: &Path) -> Result<(PathBuf, String)> {
    let url = path.to_string_lossy();
    let url = Path::new(url.trim_end_matches('/'));
    if !raymap_format::store::exists(&url.join(MANIFEST_FILE))? {
        return Err(Error::bad(format!(
            "{}: no ray map there (no {MANIFEST_FILE}); serve one map of an object store at a time",
            url.display()
        )));
    }
    let name = url
        .file_name()
        .and_then(|n| n.to_str())
        .ok_or_else(|| Error::bad(format!("{}: not a usable name", url.display())))?;
    let root = url.parent().unwrap_or(url).to_path_buf();
    if root.to_string_lossy().ends_with(':') {
        return Err(Error::bad(format!(
            "{}: serve a map under a prefix of its bucket (`s3://bucket/NAME`)",
            url.display()
        )));
    }
    Ok((root, name.to_string()))
}

/// The served maps.
#[derive(Debug)]
pub struct Maps {
    /// The directory map names are relative to.
    root: PathBuf,
    /// The map a request without `map` gets.
    default: Option<String>,
    /// Whether only `default` is served (the server was given one map).
    single: bool,
    options: QueryOptions,
    /// Leave damaged parts out instead of failing (`--skip-damaged`).
    skip_damaged: bool,
    open: Mutex<HashMap<String, (Fingerprint, Arc<Selector>)>>,
}

impl Maps {
    /// Serve `path`: a ray map, or a directory whose subdirectories are ray maps.
    pub fn new(path: &Path, options: QueryOptions, skip_damaged: bool) -> Result<Maps> {
        let single = |root: PathBuf, name: String| Maps {
            root,
            default: Some(name),
            single: true,
            options,
            skip_damaged,
            open: Mutex::new(HashMap::new()),
        };
        if raymap_format::store::is_remote(path) {
            let (root, name) = remote_map(path)?;
            return Ok(single(root, name));
        }
        let path = path.canonicalize().map_err(|e| {
            Error::Io(std::io::Error::new(
                e.kind(),
                format!("{}: {e}", path.display()),
            ))
        })?;
        if is_map(&path) {
            let name = path
                .file_name()
                .and_then(|n| n.to_str())
                .ok_or_else(|| Error::bad(format!("{}: not a usable name", path.display())))?
                .to_string();
            let root = path.parent().unwrap_or(&path).to_path_buf();
            return Ok(single(root, name));
        }
        if !path.is_dir() {
            return Err(Error::bad(format!(
                "{}: neither a ray map (no {MANIFEST_FILE}) nor a directory of ray maps",
                path.display()
            )));
        }
        let maps = Maps {
            root: path,
            default: None,
            single: false,
            options,
            skip_damaged,
            open: Mutex::new(HashMap::new()),
        };
        let first = maps.names()?.into_iter().next();
        Ok(Maps {
            default: first,
            ..maps
        })
    }

    /// The names of the maps served now, sorted.
    pub fn names(&self) -> Result<Vec<String>> {
        if self.single {
            return Ok(self.default.iter().cloned().collect());
        }
        let mut names: Vec<String> = std::fs::read_dir(&self.root)?
            .filter_map(|e| {
                let e = e.ok()?;
                let name = e.file_name().into_string().ok()?;
                (!name.starts_with('.') && is_map(&e.path())).then_some(name)
            })
            .collect();
        names.sort();
        Ok(names)
    }

    pub fn default_name(&self) -> Option<&str> {
        self.default.as_deref()
    }

    /// The directory of map `name` (the default map when `None`), checked: a name is one
    /// directory of the served directory, never a path that leaves it.
    fn dir_of(&self, name: Option<&str>) -> Result<(String, PathBuf)> {
        let name = match name {
            Some(n) => n,
            None => self.default.as_deref().ok_or_else(|| {
                Error::status(404, format!("{} holds no ray map yet", self.root.display()))
            })?,
        };
        let plain = !name.is_empty()
            && name != "."
            && name != ".."
            && !name.starts_with('.')
            && !name.contains(['/', '\\', '\0', ':']);
        if !plain {
            return Err(Error::bad(format!(
                "map `{name}`: a map is named by its directory's name, without a path"
            )));
        }
        let known = self.names()?;
        if !known.iter().any(|n| n == name) {
            let close: Vec<&str> = known.iter().map(String::as_str).take(10).collect();
            return Err(Error::status(
                404,
                format!(
                    "map `{name}` is not served here; served: {}",
                    if close.is_empty() {
                        "none".to_string()
                    } else {
                        close.join(", ")
                    }
                ),
            ));
        }
        Ok((name.to_string(), self.root.join(name)))
    }

    /// Map `name` opened for queries, as last committed. Blocks (opening reads footers).
    pub fn get(&self, name: Option<&str>) -> Result<Arc<Selector>> {
        let (name, dir) = self.dir_of(name)?;
        let now = fingerprint(&dir)?;
        if let Some((seen, s)) = self.lock().get(&name)
            && *seen == now
        {
            return Ok(Arc::clone(s));
        }
        let map = raymap_format::RayMap::open_with(
            &dir,
            raymap_format::OpenOptions {
                skip_damaged: self.skip_damaged,
                ..Default::default()
            },
        )?;
        let s = Arc::new(Selector::new(map, self.options)?);
        self.lock().insert(name, (now, Arc::clone(&s)));
        Ok(s)
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, HashMap<String, (Fingerprint, Arc<Selector>)>> {
        // A panic while holding the lock leaves only a cache behind: keep using it.
        self.open.lock().unwrap_or_else(|p| p.into_inner())
    }
}
