//! raymap as a Python module, `raymap._raymap`, wrapped by the package `raymap`
//! (python/raymap/): the same libraries as the CLI, called in-process. Results cross as
//! Arrow (`arrow`), errors as exceptions with the CLI's text (`error`), and every call that
//! works releases the GIL and answers Ctrl-C (`work`). docs/python.md.

mod arrow;
mod error;
mod map;
mod work;

use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::Ordering;

use pyo3::prelude::*;
use raymap_engine::{Scene, TraceControl, TraceOptions};

/// `raymap.trace(...)`: trace a scene into a ray map, as `raymap trace` does. `progress` is
/// called with (rays traced, rays in all) about every 50 ms. Ctrl-C stops the run as a time
/// limit does (what was traced is committed, its rays traced short of those requested) and then raises
/// KeyboardInterrupt. Returns the run's summary as JSON text.
#[pyfunction]
#[pyo3(signature = (scene, out = None, rays = None, seed = None, threads = None, append = false, save = None, time_limit = None, progress = None))]
#[allow(clippy::too_many_arguments)]
fn _trace(
    py: Python<'_>,
    scene: PathBuf,
    out: Option<PathBuf>,
    rays: Option<u64>,
    seed: Option<u64>,
    threads: Option<usize>,
    append: bool,
    save: Option<u64>,
    time_limit: Option<f64>,
    progress: Option<Py<PyAny>>,
) -> PyResult<String> {
    if threads == Some(0) {
        return Err(error::message("threads must be at least 1"));
    }
    if let Some(t) = time_limit
        && !(t.is_finite() && t > 0.0)
    {
        return Err(error::message(
            "time_limit must be a positive number of seconds",
        ));
    }
    let scene = Scene::load(&scene).map_err(error::engine)?;
    let Some(out) = out.or_else(|| scene.simulation.output.clone()) else {
        return Err(error::message(format!(
            "{}: no output: give out=MAP or set `output` in [simulation]",
            scene.path.display()
        )));
    };
    if raymap_format::store::is_remote(&out) {
        return Err(error::message(format!(
            "{}: tracing into an object store is done by the CLI (`raymap trace -o s3://...`); trace to a local map here",
            out.display()
        )));
    }
    let control = Arc::new(TraceControl::default());
    let opts = TraceOptions {
        rays,
        save,
        seed,
        threads,
        time_limit_s: time_limit,
        append,
        control: Some(Arc::clone(&control)),
        ..TraceOptions::default()
    };
    let (c_tick, c_stop) = (Arc::clone(&control), Arc::clone(&control));
    let tick = move |py: Python<'_>| -> PyResult<()> {
        if let Some(p) = &progress {
            let (done, total) = (
                c_tick.done.load(Ordering::Relaxed),
                c_tick.total.load(Ordering::Relaxed),
            );
            p.call1(py, (done, total))?;
        }
        Ok(())
    };
    let stop = move || c_stop.stop.store(true, Ordering::Relaxed);
    let path = out.clone();
    let summary = work::waiting(
        py,
        move || {
            raymap_engine::trace(&scene, &path, &opts).map(|s| {
                let names: Vec<String> = scene.detectors.iter().map(|d| d.name.clone()).collect();
                (s, names, scene.warnings.clone())
            })
        },
        tick,
        Some(stop),
    )?;
    let (s, detectors, scene_warnings) = summary.map_err(error::engine)?;
    let ends: serde_json::Map<String, serde_json::Value> = raymap_engine::tracer::TERMINALS
        .iter()
        .zip(s.ends)
        .map(|(e, n)| (e.name().to_string(), serde_json::json!(n)))
        .collect();
    let flux: serde_json::Map<String, serde_json::Value> = detectors
        .iter()
        .zip(&s.detector_flux_w)
        .map(|(d, f)| (d.clone(), serde_json::json!(f)))
        .collect();
    let warnings: Vec<String> = scene_warnings.into_iter().chain(s.warnings).collect();
    Ok(serde_json::json!({
        "map": out, "rays_requested": s.rays_requested, "rays_traced": s.rays_traced,
        "rays_saved": s.rays_saved, "segment_rows": s.segment_rows, "hits": s.hits,
        "seconds": s.seconds, "first_ray_id": s.first_ray_id, "colour": s.colour,
        "seed": s.seed, "ends": ends, "detector_flux_w": flux, "non_finite": s.non_finite,
        "warnings": warnings,
    })
    .to_string())
}

/// An imported scene's text, the importer's notes, and the files it reads (name, text).
type ImportedScene = (String, Vec<String>, Vec<(String, String)>);

/// `raymap.import_zmx(...)`: a scene from a Zemax lens file, as `raymap import` writes it.
/// Returns (scene text, notes, files the scene reads beside it as (name, text)).
#[pyfunction]
#[pyo3(signature = (lens, scene_path, housing = false, rays = None, fields = Vec::new(), glasses = Vec::new(), coating_files = Vec::new(), bare = false, strict = false, overfill = None, detector_size = None, paint_abg = None, abg_files = Vec::new()))]
#[allow(clippy::too_many_arguments)]
fn _import_zmx(
    py: Python<'_>,
    lens: PathBuf,
    scene_path: PathBuf,
    housing: bool,
    rays: Option<u64>,
    fields: Vec<usize>,
    glasses: Vec<(String, String)>,
    coating_files: Vec<PathBuf>,
    bare: bool,
    strict: bool,
    overfill: Option<f64>,
    detector_size: Option<f64>,
    paint_abg: Option<String>,
    abg_files: Vec<PathBuf>,
) -> PyResult<ImportedScene> {
    let options = raymap_import::Options {
        housing,
        rays,
        glasses,
        fit_edges: true,
        detector_size,
        strict,
        fields,
        overfill,
        coating_files,
        coatings: Vec::new(),
        bare,
        paint_abg,
        abg_files,
    };
    let imported = work::interruptible(py, move || {
        raymap_import::import(&lens, &scene_path, &options).map(|i| {
            let notes = i
                .notes
                .iter()
                .map(|n| format!("{}: {n}", lens.display()))
                .collect();
            (i.toml, notes, i.files)
        })
    })?;
    imported.map_err(error::import)
}

/// Serve the map (or a directory of maps) to the viewer on 127.0.0.1, on a free port, from
/// a thread of this process (as `raymap serve` does, until the interpreter exits); returns
/// the viewer's URL with its token. `raymap.notebook.view` shows it in an iframe.
#[pyfunction]
fn _serve(py: Python<'_>, path: PathBuf) -> PyResult<String> {
    let (tx, rx) = std::sync::mpsc::channel::<Result<String, String>>();
    let ready = tx.clone();
    std::thread::Builder::new()
        .name("raymap-serve".into())
        .spawn(move || {
            let options = raymap_serve::Options {
                path,
                bind: std::net::IpAddr::V4(std::net::Ipv4Addr::LOCALHOST),
                port: 0,
                token: None,
                query: raymap_sql::QueryOptions::default(),
                skip_damaged: false,
                slots: 4,
                ray_states: None,
            };
            let served = raymap_serve::run(options, move |l| {
                let _ = ready.send(Ok(l.url.clone()));
            });
            if let Err(e) = served {
                let _ = tx.send(Err(error::chain(&e)));
            }
        })
        .map_err(|e| error::message(format!("starting the viewer's server: {e}")))?;
    match py.detach(move || rx.recv_timeout(std::time::Duration::from_secs(60))) {
        Ok(Ok(url)) => Ok(url),
        Ok(Err(text)) => Err(error::message(text)),
        Err(_) => Err(error::message(
            "the viewer's server did not start within 60 s",
        )),
    }
}

#[pymodule]
fn _raymap(m: &Bound<'_, PyModule>) -> PyResult<()> {
    // `s3://bucket/prefix` maps, as the CLI opens them.
    raymap_store::install();
    let py = m.py();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("RaymapError", py.get_type::<error::RaymapError>())?;
    m.add("CriterionError", py.get_type::<error::CriterionError>())?;
    m.add("MapError", py.get_type::<error::MapError>())?;
    m.add("SceneError", py.get_type::<error::SceneError>())?;
    m.add("QueryError", py.get_type::<error::QueryError>())?;
    m.add_class::<map::RayMap>()?;
    m.add_class::<arrow::Array>()?;
    m.add_class::<arrow::Stream>()?;
    m.add_function(wrap_pyfunction!(map::open, m)?)?;
    m.add_function(wrap_pyfunction!(_trace, m)?)?;
    m.add_function(wrap_pyfunction!(_import_zmx, m)?)?;
    m.add_function(wrap_pyfunction!(_serve, m)?)?;
    Ok(())
}
