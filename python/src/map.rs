//! `raymap.open(...)`: a ray map opened for queries, one Python object per map. Every
//! method releases the GIL while the engine works and answers Ctrl-C (see [`crate::work`]).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use pyo3::prelude::*;
use raymap_format::detector::Region;
use raymap_sql::{QueryOptions, Selector};

use crate::arrow::{Array, Stream};
use crate::error;
use crate::work::interruptible;

/// A ray map opened for queries (`raymap.open`).
#[pyclass(frozen, module = "raymap._raymap", name = "RayMap")]
#[derive(Debug)]
pub struct RayMap {
    selector: Arc<Selector>,
    path: PathBuf,
}

/// The error of a job that reads the map and then builds results (trajectories).
enum Fail {
    Sql(raymap_sql::Error),
    View(raymap_view::Error),
}

impl From<raymap_sql::Error> for Fail {
    fn from(e: raymap_sql::Error) -> Fail {
        Fail::Sql(e)
    }
}

impl From<raymap_view::Error> for Fail {
    fn from(e: raymap_view::Error) -> Fail {
        Fail::View(e)
    }
}

impl From<Fail> for PyErr {
    fn from(e: Fail) -> PyErr {
        match e {
            Fail::Sql(e) => error::sql(e),
            Fail::View(e) => error::view(e),
        }
    }
}

/// A detector's totals (JSON text), irradiance, flux and standard error grids, and picture
/// (PNG bytes).
type DetectorParts = (String, Array, Array, Array, Vec<u8>);

/// `raymap.open(path, threads=None, memory_limit_mib=None, skip_damaged=False)`.
#[pyfunction]
#[pyo3(signature = (path, threads = None, memory_limit_mib = None, skip_damaged = false))]
pub fn open(
    py: Python<'_>,
    path: PathBuf,
    threads: Option<usize>,
    memory_limit_mib: Option<usize>,
    skip_damaged: bool,
) -> PyResult<RayMap> {
    if threads == Some(0) {
        return Err(error::message("threads must be at least 1"));
    }
    if memory_limit_mib == Some(0) {
        return Err(error::message("memory_limit_mib must be at least 1 MiB"));
    }
    let options = QueryOptions {
        partitions: threads.unwrap_or(0),
        memory_limit: memory_limit_mib.map_or(raymap_sql::tables::DEFAULT_MEMORY_LIMIT, |m| {
            m.saturating_mul(1 << 20)
        }),
        ..QueryOptions::default()
    };
    let p = path.clone();
    let selector = interruptible(py, move || -> PyResult<Selector> {
        let map = raymap_format::RayMap::open_with(
            &p,
            raymap_format::OpenOptions {
                skip_damaged,
                parts: None,
            },
        )
        .map_err(error::format)?;
        Selector::new(map, options).map_err(error::sql)
    })??;
    Ok(RayMap {
        selector: Arc::new(selector),
        path,
    })
}

impl RayMap {
    /// Run `job` on the selector on a worker thread (the GIL released, Ctrl-C answered).
    fn run<T: Send + 'static>(
        &self,
        py: Python<'_>,
        job: impl FnOnce(&Selector) -> PyResult<T> + Send + 'static,
    ) -> PyResult<T> {
        let s = Arc::clone(&self.selector);
        interruptible(py, move || job(&s))?
    }
}

/// A criterion, where one is given, bound against the map.
fn bind(s: &Selector, criterion: Option<&str>) -> PyResult<Option<raymap_sql::Node>> {
    criterion.map(|c| s.bind(c)).transpose().map_err(error::sql)
}

fn regions(texts: &[String]) -> PyResult<Vec<Region>> {
    texts
        .iter()
        .map(|r| Region::parse(r).map_err(error::format))
        .collect()
}

#[pymethods]
impl RayMap {
    /// The map's path (or `s3://` URL).
    #[getter]
    fn path(&self) -> PathBuf {
        self.path.clone()
    }

    /// Saved rays the queries see.
    #[getter]
    fn rays(&self) -> u64 {
        self.selector.map().ray_count()
    }

    /// What `raymap info --json` prints, as JSON text.
    fn _info(&self, py: Python<'_>) -> PyResult<String> {
        let path = self.path.clone();
        self.run(py, move |s| {
            let d = raymap_format::describe::describe(s.map(), &path).map_err(error::format)?;
            Ok(d.to_json(s.map(), &path).to_string())
        })
    }

    /// The scene dictionary (names of sources, objects and faces, media, detectors), as JSON
    /// text.
    fn _scene(&self) -> PyResult<String> {
        serde_json::to_string(&self.selector.map().manifest().scene)
            .map_err(|e| error::message(e.to_string()))
    }

    /// The criterion's JSON form, bound against the map.
    fn _criterion(&self, criterion: &str) -> PyResult<String> {
        let c = raymap_sql::parse_any(criterion).map_err(error::sql)?;
        c.bind(&self.selector.map().manifest().scene, criterion)
            .map_err(error::sql)?;
        Ok(c.to_json())
    }

    /// The ids of the rays that satisfy `criterion`, ascending (the first `limit` by id).
    #[pyo3(signature = (criterion, limit = None))]
    fn select(&self, py: Python<'_>, criterion: String, limit: Option<usize>) -> PyResult<Array> {
        self.run(py, move |s| {
            let node = s.bind(&criterion).map_err(error::sql)?;
            Ok(crate::arrow::ids(
                s.select(&node, limit).map_err(error::sql)?,
            ))
        })
    }

    /// How many rays satisfy `criterion` (at most `limit`).
    #[pyo3(signature = (criterion, limit = None))]
    fn count(&self, py: Python<'_>, criterion: String, limit: Option<usize>) -> PyResult<u64> {
        self.run(py, move |s| {
            let node = s.bind(&criterion).map_err(error::sql)?;
            match limit {
                // From the path index where it decides the tree.
                None => raymap_sql::on_paths::count(s, &node).map_err(error::sql),
                Some(_) => s.count(&node, limit).map_err(error::sql),
            }
        })
    }

    /// The logical and physical plans of the selection, as `raymap select --explain` prints.
    #[pyo3(signature = (criterion, limit = None))]
    fn explain(&self, py: Python<'_>, criterion: String, limit: Option<usize>) -> PyResult<String> {
        self.run(py, move |s| {
            let node = s.bind(&criterion).map_err(error::sql)?;
            let plan = s.plan(&node, limit).map_err(error::sql)?;
            Ok(s.explain(plan).map_err(error::sql)?.trim_end().to_string())
        })
    }

    /// The criterion as SQL for another engine (`duckdb`, `postgres`, `spark`).
    fn portable_sql(&self, py: Python<'_>, criterion: String, dialect: String) -> PyResult<String> {
        self.run(py, move |s| {
            let node = s.bind(&criterion).map_err(error::sql)?;
            s.portable_sql(&node, &dialect).map_err(error::sql)
        })
    }

    /// A SQL query's result as a stream of Arrow record batches, pulled as the consumer
    /// reads them.
    fn _sql(&self, py: Python<'_>, query: String) -> PyResult<Stream> {
        let s = Arc::clone(&self.selector);
        let stream = interruptible(py, move || -> PyResult<_> {
            let plan = s.sql_plan(&query).map_err(error::sql)?;
            s.stream(plan).map_err(error::sql)
        })??;
        Ok(Stream::new(Box::new(stream)))
    }

    /// The selected rays' trajectories, one row per vertex (the columns of `raymap export
    /// X.parquet`, docs/export.md); with `limit`, the sample of whole chunks the export takes.
    #[pyo3(signature = (criterion = None, limit = None))]
    fn _trajectories(
        &self,
        py: Python<'_>,
        criterion: Option<String>,
        limit: Option<usize>,
    ) -> PyResult<(Stream, String)> {
        self.run(py, move |s| {
            let map = s.map();
            let names = raymap_view::table::Names::new(map.manifest());
            let node = bind(s, criterion.as_deref())?;
            let prepare = |b| -> Result<_, Fail> {
                let rows = raymap_view::rows::ChunkRows::new(map.manifest(), b)?;
                Ok(raymap_view::table::chunk_batch(&rows, &names)?)
            };
            let mut batches = Vec::new();
            let add = |b: arrow_array::RecordBatch| -> Result<(), Fail> {
                if b.num_rows() > 0 {
                    batches.push(b);
                }
                Ok(())
            };
            let sample =
                raymap_sql::rays::for_each_chunk_up_to(s, node.as_ref(), limit, prepare, add)?;
            let note = sample.and_then(|s| s.shortfall()).unwrap_or_default();
            Ok((
                Stream::of_batches(raymap_view::table::trajectory_schema(), batches),
                note,
            ))
        })
    }

    /// Every event along one ray, as `raymap report --json` prints it (JSON text).
    #[pyo3(signature = (ray_id, scene = None))]
    fn _report(&self, py: Python<'_>, ray_id: u64, scene: Option<PathBuf>) -> PyResult<String> {
        let path = self.path.clone();
        self.run(py, move |s| {
            let r = raymap_format::report::report(s.map(), ray_id).map_err(error::format)?;
            let Some(r) = r else {
                return Err(error::message(raymap_format::report::not_saved(
                    s.map(),
                    &path,
                    ray_id,
                )));
            };
            // With the map's scene, the polarization state after each vertex, traced again
            // (`raymap report --scene`); without, as the map stores them, where it does.
            let polarization = match &scene {
                Some(scene) => {
                    let scene = raymap_engine::Scene::load(scene).map_err(error::engine)?;
                    Some(
                        raymap_engine::ray_states::polarization_states(
                            &scene,
                            s.map().manifest(),
                            &r,
                        )
                        .map_err(error::engine)?,
                    )
                }
                None => {
                    raymap_format::report::stored_states(s.map(), ray_id).map_err(error::format)?
                }
            };
            // Serialized as the report itself, so that its f32 values print as the CLI's.
            #[derive(serde::Serialize)]
            struct WithStates<'a> {
                #[serde(flatten)]
                report: &'a raymap_format::report::RayReport,
                #[serde(skip_serializing_if = "Option::is_none")]
                polarization: Option<Vec<raymap_format::report::PolarizationState>>,
            }
            serde_json::to_string(&WithStates {
                report: &r,
                polarization,
            })
            .map_err(|e| error::message(e.to_string()))
        })
    }

    /// The light paths, as `raymap paths --json` prints them (JSON text).
    #[pyo3(signature = (top = 10, criterion = None, detector = None, decode = false))]
    fn _paths(
        &self,
        py: Python<'_>,
        top: usize,
        criterion: Option<String>,
        detector: Option<String>,
        decode: bool,
    ) -> PyResult<String> {
        self.run(py, move |s| {
            let node = bind(s, criterion.as_deref())?;
            let l = raymap_sql::paths::path_list(
                s,
                &raymap_sql::paths::PathQuery {
                    criterion: node.as_ref(),
                    top,
                    detector: detector.as_deref(),
                    decode,
                },
            )
            .map_err(error::sql)?;
            let mut v = serde_json::to_value(&l).map_err(|e| error::message(e.to_string()))?;
            v["where"] = serde_json::json!(criterion);
            Ok(v.to_string())
        })
    }

    /// A detector's grid (`raymap detector --format json`'s totals as JSON text, and the
    /// irradiance, flux and standard error grids, rows by `v`), and its picture.
    #[pyo3(signature = (name, criterion = None, region = Vec::new()))]
    fn _detector(
        &self,
        py: Python<'_>,
        name: String,
        criterion: Option<String>,
        region: Vec<String>,
    ) -> PyResult<DetectorParts> {
        let rs = regions(&region)?;
        self.run(py, move |s| {
            let g = match &criterion {
                Some(c) => raymap_sql::detector::selected_grid(s, &name, c).map_err(error::sql)?,
                None => {
                    raymap_format::detector::detector_grid(s.map(), &name).map_err(error::format)?
                }
            };
            // The picture `raymap detector -o X.png` writes: false colour, a colour bar in W/m^2,
            // the regions outlined.
            let mut png = Vec::new();
            raymap_view::detector_image(&g, &rs)
                .write_png(&mut png)
                .map_err(error::view)?;
            let named: Vec<(&str, Region)> = region.iter().map(String::as_str).zip(rs).collect();
            let json = g.to_json(criterion.as_deref(), &named).to_string();
            let [nx, ny] = g.resolution.map(usize::from);
            Ok((
                json,
                crate::arrow::grid(g.irradiance(), ny, nx),
                crate::arrow::grid(g.flux_w.clone(), ny, nx),
                crate::arrow::grid(g.std_error_w.clone(), ny, nx),
                png,
            ))
        })
    }

    /// Write the selected rays to `output` as `raymap export` does (`.parquet`, `.gltf`,
    /// `.glb`, `.png`, `.svg`); returns what was written, as the CLI says it.
    #[pyo3(signature = (output, criterion = None, limit = None))]
    fn export(
        &self,
        py: Python<'_>,
        output: PathBuf,
        criterion: Option<String>,
        limit: Option<usize>,
    ) -> PyResult<String> {
        let path = self.path.clone();
        self.run(py, move |s| {
            export(s, &path, &output, criterion.as_deref(), limit)
        })
    }
}

/// `raymap export`'s defaults: the natural colours, a view along +x, 1600x900, the map's
/// path and the criterion as the title.
fn export(
    s: &Selector,
    path: &Path,
    output: &Path,
    criterion: Option<&str>,
    limit: Option<usize>,
) -> PyResult<String> {
    use raymap_view::export::{Exporter, Kind};

    // The extension picks the kind; an unknown one is refused before anything is read.
    Kind::of(output).map_err(error::view)?;
    let map = s.map();
    let facets = raymap_format::geometry::read_geometry(map.root()).map_err(error::format)?;
    let scene = raymap_view::SceneGeometry::new(map.manifest(), facets);
    let mut out = Exporter::create(
        output,
        map.manifest(),
        &scene,
        raymap_view::ColourBy::Natural,
        raymap_view::PictureOptions {
            title: match criterion {
                Some(c) => format!("{}: {c}", path.display()),
                None => format!("{}: all rays", path.display()),
            },
            ..raymap_view::PictureOptions::default()
        },
    )
    .map_err(error::view)?;
    let node = bind(s, criterion)?;
    let preparer = out.preparer();
    let prepare = |b| -> Result<_, Fail> { Ok(preparer.prepare(b)?) };
    let add = |chunk| -> Result<(), Fail> { Ok(out.add(chunk)?) };
    raymap_sql::rays::for_each_chunk_up_to(s, node.as_ref(), limit, prepare, add)?;
    let done = out.finish().map_err(error::view)?;
    Ok(format!(
        "exported {} rays ({} segments) to {} ({})",
        done.rays,
        done.segments,
        output.display(),
        done.what
    ))
}
