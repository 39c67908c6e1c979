//! The endpoints. Each answers what the CLI command of the same name prints (`select`,
//! `report`, `detector`, `paths`, `sql`, `export`), from the same library calls, so that a
//! script and the viewer see what the command line sees. Work runs on blocking threads
//! behind the server's slots; every answer that can grow is capped.

use std::sync::Arc;
use std::time::Instant;

use hyper::Response;
use raymap_format::Event;
use raymap_format::detector::{DetectorGrid, Region, detector_grid};
use raymap_format::report;
use raymap_sql::Selector;
use raymap_sql::datafusion::arrow::array::RecordBatch;
use raymap_sql::datafusion::arrow::array::cast::AsArray;
use raymap_sql::datafusion::arrow::datatypes::UInt64Type;
use raymap_sql::datafusion::logical_expr::LogicalPlanBuilder;
use raymap_view::rows::ChunkRows;
use raymap_view::trajectories::{VertexColours, ViewerRays};
use raymap_view::{ColourBy, Painter, SceneGeometry};
use serde::Deserialize;
use serde_json::{Value, json};

use crate::error::{Error, Result};
use crate::reply::{self, Body, Query};
use crate::state::State;
use crate::wire::{self, Array};

/// Caps: what one answer may hold at most.
pub const MAX_IDS: usize = 10_000;
/// The most rays one trajectories answer holds: about 15 bytes a vertex, some 24 MB for
/// 200,000 lens rays (8 vertices each); four answers are built at a time.
pub const MAX_TRAJECTORIES: usize = 200_000;
pub const DEFAULT_TRAJECTORIES: usize = 2_000;
pub const MAX_PATHS: usize = 1_000;
pub const MAX_SQL_ROWS: usize = 10_000;
pub const DEFAULT_SQL_ROWS: usize = 1_000;
pub const MAX_EXPORT: usize = 100_000;
pub const DEFAULT_EXPORT: usize = 10_000;

type Answer = Result<Response<Body>>;

/// The words of the criterion language, for completion.
const KEYWORDS: &[&str] = &[
    "and", "or", "not", "source", "crossed", "detected", "ended", "path", "any", "rect", "ellipse",
    "surface", "medium",
];

/// The criterion of a request: absent or blank means every saved ray.
fn criterion_text(c: &Option<String>) -> Option<&str> {
    c.as_deref().map(str::trim).filter(|c| !c.is_empty())
}

fn bind(s: &Selector, c: Option<&str>) -> Result<Option<raymap_sql::Node>> {
    Ok(c.map(|c| s.bind(c)).transpose()?)
}

pub async fn maps(state: Arc<State>) -> Answer {
    let names = state.work(|st| st.maps.names()).await?;
    Ok(reply::json(&json!({
        "maps": names,
        "default": state.maps.default_name(),
    })))
}

/// Detector `name`'s accumulated grid, kept with the opened map (read once per map state).
fn kept_grid(s: &Selector, name: &str) -> Result<Arc<DetectorGrid>> {
    s.kept(&format!("detector grid {name}"), || {
        detector_grid(s.map(), name).map_err(Error::from)
    })
}

pub async fn scene(state: Arc<State>, q: Query) -> Answer {
    let name = q.get("map").map(str::to_string);
    let v = state
        .work(move |st| {
            let s = st.maps.get(name.as_deref())?;
            let answer = s.kept("scene", || scene_answer(st, &s, name.as_deref()))?;
            Ok((*answer).clone())
        })
        .await?;
    Ok(reply::json(&v))
}

/// What `/api/scene` answers for map `name` (the default map when `None`).
fn scene_answer(st: &State, s: &Selector, name: Option<&str>) -> Result<Value> {
    let map = s.map();
    let manifest = map.manifest();
    let facets = raymap_format::geometry::read_geometry(map.root())?;
    let (lo, hi) = SceneGeometry::new(manifest, facets).bounds();
    let mut detectors = Vec::new();
    for d in &manifest.scene.detectors {
        let g = kept_grid(s, &d.name)?;
        detectors.push(json!({
            "name": d.name,
            "resolution": g.resolution,
            "size_mm": g.size_mm,
            "flux_w": g.totals().flux_w,
        }));
    }
    Ok(json!({
        "map": name.or(st.maps.default_name()),
        "scene": manifest.scene,
        "runs": manifest.runs,
        "format_version": manifest.version,
        "rays_saved": map.ray_count(),
        "segments": map.row_count(raymap_format::Table::Segments),
        "parts": map.parts().len(),
        "bounds": { "min": lo.to_array(), "max": hi.to_array() },
        "detectors": detectors,
        // What the viewer colours rays by until the user chooses.
        "colour_by_default": ColourBy::telling_apart(manifest).name(),
        "events": Event::ALL.iter().map(|e| e.name()).collect::<Vec<_>>(),
        "keywords": KEYWORDS,
    }))
}

pub async fn geometry(state: Arc<State>, q: Query) -> Answer {
    let name = q.get("map").map(str::to_string);
    let bytes = state
        .work(move |st| {
            let s = st.maps.get(name.as_deref())?;
            let map = s.map();
            let manifest = map.manifest();
            let facets = raymap_format::geometry::read_geometry(map.root())?;
            let g = SceneGeometry::new(manifest, facets);
            let triangles = g.triangles();
            let mut positions = Vec::with_capacity(triangles.len() * 9);
            let mut owners = Vec::with_capacity(triangles.len());
            for t in &triangles {
                for c in t.corners {
                    positions.extend(c.to_array().map(|x| x as f32));
                }
                owners.push(t.object);
            }
            let (lo, hi) = g.bounds();
            let meta = json!({
                "triangles": triangles.len(),
                "has_geometry": g.has_geometry,
                "objects": g.objects.iter().enumerate().map(|(i, n)| json!({"owner": i, "name": n})).collect::<Vec<_>>(),
                "detectors": g.detectors.iter().enumerate().map(|(i, (n, _))| json!({"owner": 0x1_0000 + i, "name": n})).collect::<Vec<_>>(),
                "bounds": { "min": lo.to_array(), "max": hi.to_array() },
            });
            Ok(wire::encode(
                meta,
                vec![Array::f32("positions", &positions), Array::u32("owner", &owners)],
            ))
        })
        .await?;
    Ok(reply::binary(bytes, "application/octet-stream", None))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CheckRequest {
    #[serde(default)]
    map: Option<String>,
    criterion: String,
}

pub async fn check(state: Arc<State>, r: CheckRequest) -> Answer {
    let v = state
        .work(move |st| {
            let s = st.maps.get(r.map.as_deref())?;
            let c = raymap_sql::parse_any(&r.criterion)?;
            c.bind(&s.map().manifest().scene, &r.criterion)?;
            let json: Value = serde_json::from_str(&c.to_json())
                .map_err(|e| Error::bad(format!("criterion JSON: {e}")))?;
            Ok(json!({ "ok": true, "criterion": json }))
        })
        .await?;
    Ok(reply::json(&v))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CountRequest {
    #[serde(default)]
    map: Option<String>,
    #[serde(default)]
    criterion: Option<String>,
    /// How many of the first ids to send (capped at [`MAX_IDS`]).
    #[serde(default)]
    ids: Option<usize>,
    /// Also the selection's flux onto each detector (reads the hits: slower).
    #[serde(default = "yes")]
    flux: bool,
}

fn yes() -> bool {
    true
}

/// A count streamed as lines of JSON: `progress` while it runs, then `rays`, then `ids` and
/// `flux` when asked, then `done`. A client that goes away (the viewer's user typed on)
/// stops the count at its next progress line.
pub async fn count(state: Arc<State>, r: CountRequest) -> Answer {
    let (tx, rx) = tokio::sync::mpsc::channel::<Value>(16);
    let (ready_tx, ready_rx) = tokio::sync::oneshot::channel::<Result<()>>();
    tokio::spawn(async move {
        let _ = state
            .work(move |st| {
                let start = Instant::now();
                let text = criterion_text(&r.criterion).map(str::to_string);
                let opened = st
                    .maps
                    .get(r.map.as_deref())
                    .and_then(|s| Ok((bind(&s, text.as_deref())?, s)));
                let (node, s) = match opened {
                    Ok(x) => x,
                    Err(e) => {
                        let _ = ready_tx.send(Err(e));
                        return Ok(());
                    }
                };
                let _ = ready_tx.send(Ok(()));
                let send = |v: Value| tx.blocking_send(v).is_ok();
                if let Err(e) = count_lines(&s, node.as_ref(), text.as_deref(), &r, start, &send) {
                    let _ = send(json!({ "error": e.to_string() }));
                }
                Ok(())
            })
            .await;
    });
    match ready_rx.await {
        Ok(Ok(())) => Ok(reply::ndjson(rx)),
        Ok(Err(e)) => Err(e),
        Err(_) => Err(Error::status(503, "the count could not start")),
    }
}

fn count_lines(
    s: &Selector,
    node: Option<&raymap_sql::Node>,
    text: Option<&str>,
    r: &CountRequest,
    start: Instant,
    send: &dyn Fn(Value) -> bool,
) -> Result<()> {
    let map = s.map();
    // A tree the path index decides whole: count and flux from the path tables.
    let indexed = match node {
        Some(node) => raymap_sql::on_paths::answer(s, node, r.flux)?,
        None => None,
    };
    if let (Some(node), Some(a)) = (node, &indexed) {
        s.keep_count(node, a.rays);
    }
    let n = match (node, &indexed) {
        (_, Some(a)) => a.rays,
        (Some(node), None) => {
            let counted = s.count_with_progress(node, |done, of| {
                send(json!({ "progress": { "rows_scanned": done, "rows_to_scan": of } }))
            })?;
            match counted {
                Some(n) => n,
                None => {
                    eprintln!(
                        "count stopped after {:.3} s: the client went away",
                        start.elapsed().as_secs_f64()
                    );
                    return Ok(());
                }
            }
        }
        (None, None) => map.ray_count(),
    };
    if !send(json!({
        "rays": n,
        "rays_saved": map.ray_count(),
        "seconds": start.elapsed().as_secs_f64(),
        "plan": indexed.as_ref().map_or("criterion plan (rays, segments, hits)".to_string(), |a| a.explain()),
    })) {
        return Ok(());
    }
    let want = r.ids.unwrap_or(0).min(MAX_IDS);
    if want > 0 {
        let ids = match node {
            Some(node) => s.select(node, Some(want))?,
            None => all_ids(s, Some(want))?,
        };
        if !send(json!({ "ids": ids, "capped": r.ids.unwrap_or(0) > MAX_IDS })) {
            return Ok(());
        }
    }
    if r.flux {
        let mut flux = Vec::new();
        let from_index = indexed.as_ref().and_then(|a| a.flux.as_ref());
        for (i, d) in map.manifest().scene.detectors.iter().enumerate() {
            let totals = kept_grid(s, &d.name)?.totals();
            let total = totals.flux_w;
            let (selected, error, from) = match (text, from_index) {
                (_, Some(f)) => (f[i].0, f[i].1, "path flux tables"),
                (Some(c), None) => {
                    let t = raymap_sql::detector::selected_grid(s, &d.name, c)?.totals();
                    (t.flux_w, t.flux_std_error_w, "hits")
                }
                (None, None) => (total, totals.flux_std_error_w, "detector results"),
            };
            flux.push(json!({
                "detector": d.name,
                "flux_w": selected,
                "flux_std_error_w": error,
                "detector_flux_w": total,
                "share": if total > 0.0 { selected / total } else { 0.0 },
                "from": from,
            }));
        }
        if !send(json!({ "flux": flux })) {
            return Ok(());
        }
    }
    send(json!({ "done": true, "seconds": start.elapsed().as_secs_f64() }));
    Ok(())
}

/// Every saved ray id, ascending (the first `limit`).
fn all_ids(s: &Selector, limit: Option<usize>) -> Result<Vec<u64>> {
    let mut ids = Vec::new();
    for_each_saved_id(s, |id| {
        ids.push(id);
        limit.is_none_or(|l| ids.len() < l)
    })?;
    Ok(ids)
}

/// Hand every saved ray id, ascending, to `each` until it returns `false`.
fn for_each_saved_id(s: &Selector, each: impl FnMut(u64) -> bool) -> Result<()> {
    let plan = s.sql_plan("SELECT ray_id FROM rays ORDER BY ray_id")?;
    for_each_id(s, plan, each)
}

/// Hand the ids a plan yields (its first column) to `each` until it returns `false`; the
/// query stops there.
fn for_each_id(
    s: &Selector,
    plan: raymap_sql::datafusion::logical_expr::LogicalPlan,
    mut each: impl FnMut(u64) -> bool,
) -> Result<()> {
    s.batches_while(plan, |b: RecordBatch| -> Result<bool> {
        Ok(b.column(0)
            .as_primitive::<UInt64Type>()
            .values()
            .iter()
            .all(|&id| each(id)))
    })
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrajectoriesRequest {
    #[serde(default)]
    map: Option<String>,
    #[serde(default)]
    criterion: Option<String>,
    /// At most this many rays (default [`DEFAULT_TRAJECTORIES`], capped at
    /// [`MAX_TRAJECTORIES`]); a larger selection is sampled by whole chunks
    /// ([`raymap_sql::sample`]).
    #[serde(default)]
    limit: Option<usize>,
    /// `natural`, `source`, `event`, `object`, `flux`, `ray` (as `raymap export`),
    /// `flux_log` or `vertices`.
    #[serde(default)]
    colour_by: Option<String>,
}

/// How vertices are coloured.
#[derive(Debug, Clone, Copy)]
enum Colouring {
    Painter(ColourBy),
    FluxLog,
    Vertices,
}

const COLOUR_MODES: &str = "natural, source, event, object, flux, ray, flux_log or vertices";

fn colouring(s: Option<&str>) -> Result<Colouring> {
    Ok(match s.unwrap_or("natural") {
        "flux_log" => Colouring::FluxLog,
        "vertices" => Colouring::Vertices,
        other => {
            Colouring::Painter(ColourBy::parse(other).ok_or_else(|| {
                Error::bad(format!("colour_by `{other}`: expected {COLOUR_MODES}"))
            })?)
        }
    })
}

/// The selection's trajectories for drawing. When it holds more rays than the limit, a
/// sample of whole chunks is sent (the same share of every run's first chunks, each run's
/// first selected rays there; [`raymap_sql::sample`]), read from those chunks only; the
/// header says so.
pub async fn trajectories(state: Arc<State>, r: TrajectoriesRequest) -> Answer {
    let colour = colouring(r.colour_by.as_deref())?;
    let asked = r.limit.unwrap_or(DEFAULT_TRAJECTORIES);
    let limit = asked.min(MAX_TRAJECTORIES);
    let bytes = state
        .work(move |st| {
            let s = st.maps.get(r.map.as_deref())?;
            let text = criterion_text(&r.criterion);
            let node = bind(&s, text)?;
            let n = match &node {
                Some(node) => raymap_sql::on_paths::count(&s, node)?,
                None => s.map().ray_count(),
            };
            let sample = raymap_sql::sample::sample(&s, node.as_ref(), n, limit)?;
            draw(
                &s,
                &sample,
                colour,
                r.colour_by.as_deref(),
                asked > MAX_TRAJECTORIES,
            )
        })
        .await?;
    Ok(reply::binary(bytes, "application/octet-stream", None))
}

fn draw(
    s: &Selector,
    sample: &raymap_sql::sample::Sample,
    colour: Colouring,
    colour_name: Option<&str>,
    capped: bool,
) -> Result<Vec<u8>> {
    let manifest = s.map().manifest();
    let by = match colour {
        Colouring::Painter(b) => b,
        _ => ColourBy::Natural,
    };
    let mut painter = Painter::new(by, manifest);
    // Columnar, a chunk's rows at a time (decoded side by side), as the exports are.
    let how = match colour {
        Colouring::Painter(b) => VertexColours::By(b),
        Colouring::FluxLog => VertexColours::FluxLog,
        Colouring::Vertices => VertexColours::Vertices,
    };
    let names = raymap_view::table::Names::new(manifest);
    let mut rays = ViewerRays::default();
    // Only the columns drawing reads: no normals, media, faces or hits.
    raymap_sql::rays::for_each_chunk_columns_of(
        s.map(),
        &sample.ids,
        raymap_format::ChunkColumns::DRAWING,
        |b| ChunkRows::new(manifest, b).map_err(Error::from),
        |rows| {
            rays.add_chunk(&rows, how, &mut painter, &names)
                .map_err(Error::from)
        },
    )?;
    let ViewerRays {
        ray_ids,
        first_vertex: first,
        positions,
        colours,
        vertex_counts: counts,
    } = rays;
    let legend: Vec<Value> = match colour {
        Colouring::Painter(_) => painter
            .legend()
            .into_iter()
            .map(|(c, l)| json!({ "colour": c, "label": l }))
            .collect(),
        Colouring::FluxLog => [(0.0, "1e-4 of emitted"), (0.5, "1e-2"), (1.0, "1 (emitted)")]
            .iter()
            .map(|(t, l)| json!({ "colour": raymap_view::inferno(0.1 + 0.9 * t), "label": l }))
            .collect(),
        Colouring::Vertices => counts
            .iter()
            .map(|&n| json!({ "colour": raymap_view::colour::category(n), "label": format!("{n} vertices") }))
            .collect(),
    };
    let meta = json!({
        "rays_selected": sample.selected,
        "rays_shown": ray_ids.len(),
        "sampling": sample.description(),
        "sample": sample,
        "limit_capped": capped,
        // `--skip-damaged`: the parts left out and their saved rays, which no answer sees.
        "damaged_parts": s.map().damaged().len(),
        "rays_left_out_damaged": s.map().rays_left_out(),
        "colour_by": colour_name.unwrap_or("natural"),
        "legend": legend,
    });
    Ok(wire::encode(
        meta,
        vec![
            Array::u64("ray_id", &ray_ids),
            Array::u32("first_vertex", &first),
            Array::f32("positions", &positions),
            Array::u8("colours", colours),
        ],
    ))
}

pub async fn ray(state: Arc<State>, q: Query, id: u64) -> Answer {
    let name = q.get("map").map(str::to_string);
    let v = state
        .work(move |st| {
            let s = st.maps.get(name.as_deref())?;
            let Some(r) = report::report(s.map(), id)? else {
                let chunks = s.map().chunks();
                let range = chunks
                    .first()
                    .zip(chunks.last())
                    .map_or("none".to_string(), |(a, b)| {
                        format!("{}..={}", a.first_ray, b.last_ray)
                    });
                return Err(Error::status(
                    404,
                    format!("ray {id} is not saved in this map (saved ids: {range})"),
                ));
            };
            // Serialized from the report itself, so that its f32 values print as `raymap
            // report --json` prints them (a JSON value in between would widen them to f64).
            #[derive(serde::Serialize)]
            struct RayAnswer<'a> {
                #[serde(flatten)]
                report: &'a report::RayReport,
                optics: Vec<report::VertexOptics>,
                text: String,
                #[serde(skip_serializing_if = "Option::is_none")]
                polarization: Option<serde_json::Value>,
                #[serde(skip_serializing_if = "Option::is_none")]
                polarization_note: Option<String>,
            }
            let stored = report::stored_states(s.map(), id).map_err(Error::Format)?;
            let (polarization, polarization_note) = match (&st.ray_states, stored) {
                // As the map stores them (`save_polarization`): no scene needed.
                (_, Some(states)) => (
                    Some(
                        serde_json::to_value(states)
                            .map_err(|e| Error::Io(std::io::Error::other(e.to_string())))?,
                    ),
                    None,
                ),
                (Some(states), None) => match (states.0)(s.map(), &r) {
                    Ok(v) => (Some(v), None),
                    Err(why) => (None, Some(why)),
                },
                (None, None) => (
                    None,
                    Some(
                        "the map stores no polarization (`[simulation] save_polarization`): `raymap serve --scene SCENE` (the map's own scene) traces a ray again to show it"
                            .to_string(),
                    ),
                ),
            };
            let answer = RayAnswer {
                report: &r,
                optics: r.optics(),
                text: r.to_string(),
                polarization,
                polarization_note,
            };
            serde_json::to_string(&answer)
                .map_err(|e| Error::Io(std::io::Error::other(e.to_string())))
        })
        .await?;
    Ok(reply::json_bytes(200, bytes::Bytes::from(v)))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DetectorRequest {
    #[serde(default)]
    map: Option<String>,
    name: String,
    #[serde(default)]
    criterion: Option<String>,
    /// Regions as `raymap detector --region` takes them: their flux and share come back.
    #[serde(default)]
    regions: Vec<String>,
}

/// A detector's grid and totals: what `raymap detector NAME --format json [--where C]`
/// prints.
pub async fn detector(state: Arc<State>, r: DetectorRequest) -> Answer {
    let v = state
        .work(move |st| {
            let regions = r
                .regions
                .iter()
                .map(|t| Region::parse(t))
                .collect::<Result<Vec<_>, _>>()?;
            let s = st.maps.get(r.map.as_deref())?;
            let text = criterion_text(&r.criterion);
            let g = match text {
                Some(c) => raymap_sql::detector::selected_grid(&s, &r.name, c)?,
                None => (*kept_grid(&s, &r.name)?).clone(),
            };
            let named: Vec<(&str, Region)> =
                r.regions.iter().map(String::as_str).zip(regions).collect();
            Ok(g.to_json(text, &named))
        })
        .await?;
    Ok(reply::json(&v))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PathsRequest {
    #[serde(default)]
    map: Option<String>,
    #[serde(default)]
    criterion: Option<String>,
    #[serde(default)]
    top: Option<usize>,
    #[serde(default)]
    detector: Option<String>,
}

/// The path table: what `raymap paths --json` prints.
pub async fn paths(state: Arc<State>, r: PathsRequest) -> Answer {
    let v = state
        .work(move |st| {
            let s = st.maps.get(r.map.as_deref())?;
            let text = criterion_text(&r.criterion);
            let node = bind(&s, text)?;
            let l = raymap_sql::paths::path_list(
                &s,
                &raymap_sql::paths::PathQuery {
                    criterion: node.as_ref(),
                    top: r.top.unwrap_or(20).min(MAX_PATHS),
                    detector: r.detector.as_deref(),
                    decode: false,
                },
            )?;
            let mut v = serde_json::to_value(&l)
                .map_err(|e| Error::Io(std::io::Error::other(e.to_string())))?;
            v["where"] = json!(text);
            Ok(v)
        })
        .await?;
    Ok(reply::json(&v))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SqlRequest {
    #[serde(default)]
    map: Option<String>,
    query: String,
    #[serde(default)]
    limit: Option<usize>,
}

/// A SQL query's first rows (`raymap sql --format json`), with the columns' names and types.
pub async fn sql(state: Arc<State>, r: SqlRequest) -> Answer {
    let limit = r.limit.unwrap_or(DEFAULT_SQL_ROWS).min(MAX_SQL_ROWS);
    let v = state
        .work(move |st| {
            let s = st.maps.get(r.map.as_deref())?;
            let plan = s.sql_plan(&r.query)?;
            let columns: Vec<Value> = plan
                .schema()
                .fields()
                .iter()
                .map(|f| json!({ "name": f.name(), "type": f.data_type().to_string() }))
                .collect();
            // One row more than shown tells whether there were more.
            let plan = LogicalPlanBuilder::from(plan)
                .limit(0, Some(limit + 1))
                .and_then(|b| b.build())
                .map_err(raymap_sql::Error::from)?;
            let batches = s.collect(plan)?;
            let mut w = raymap_sql::datafusion::arrow::json::ArrayWriter::new(Vec::new());
            for b in &batches {
                w.write(b).map_err(|e| Error::bad(format!("result: {e}")))?;
            }
            w.finish().map_err(|e| Error::bad(format!("result: {e}")))?;
            let buf = w.into_inner();
            let mut rows: Vec<Value> = if buf.is_empty() {
                Vec::new()
            } else {
                serde_json::from_slice(&buf).map_err(|e| Error::bad(format!("result: {e}")))?
            };
            let capped = rows.len() > limit;
            rows.truncate(limit);
            Ok(json!({ "columns": columns, "rows": rows, "row_count": rows.len(), "capped": capped }))
        })
        .await?;
    Ok(reply::json(&v))
}

/// The current selection as a file: `format` is `parquet`, `glb`, `gltf`, `png` or `svg`, as
/// `raymap export --limit` writes them (every selected ray up to `limit`, else a sample of
/// whole chunks).
pub async fn export(state: Arc<State>, q: Query) -> Answer {
    let format = q.get("format").unwrap_or("parquet").to_string();
    let content_type = match format.as_str() {
        "parquet" => "application/vnd.apache.parquet",
        "glb" => "model/gltf-binary",
        "gltf" => "model/gltf+json",
        "png" => "image/png",
        "svg" => "image/svg+xml",
        other => {
            return Err(Error::bad(format!(
                "format `{other}`: expected parquet, glb, gltf, png or svg"
            )));
        }
    };
    let by = q.get("colour_by").unwrap_or("natural");
    let colour_by = ColourBy::parse(by).ok_or_else(|| {
        Error::bad(format!(
            "colour_by `{by}`: expected natural, source, event, object, flux or ray"
        ))
    })?;
    let view = q.get("view").unwrap_or("x");
    let view = raymap_view::View::axis(view)
        .ok_or_else(|| Error::bad(format!("view `{view}`: expected x, y, z, -x, -y or -z")))?;
    let limit = q.number("limit")?.unwrap_or(DEFAULT_EXPORT).min(MAX_EXPORT);
    let name = q.get("map").map(str::to_string);
    let criterion = q.get("criterion").map(str::to_string);
    let fmt = format.clone();
    let bytes = state
        .work(move |st| {
            let s = st.maps.get(name.as_deref())?;
            let text = criterion_text(&criterion);
            let node = bind(&s, text)?;
            let map = s.map();
            let manifest = map.manifest();
            let facets = raymap_format::geometry::read_geometry(map.root())?;
            let scene = SceneGeometry::new(manifest, facets);
            let dir = TempDir::new()?;
            let path = dir.0.join(format!("export.{fmt}"));
            let picture = raymap_view::PictureOptions {
                view,
                title: format!(
                    "{}: {}",
                    name.as_deref().or(st.maps.default_name()).unwrap_or("map"),
                    text.unwrap_or("all rays")
                ),
                ..Default::default()
            };
            let mut out =
                raymap_view::export::Exporter::create(&path, manifest, &scene, colour_by, picture)?;
            let preparer = out.preparer();
            raymap_sql::rays::for_each_chunk_up_to(
                &s,
                node.as_ref(),
                Some(limit),
                |b| preparer.prepare(b).map_err(Error::from),
                |chunk| out.add(chunk).map_err(Error::from),
            )?;
            out.finish()?;
            Ok(std::fs::read(&path)?)
        })
        .await?;
    Ok(reply::binary(
        bytes,
        content_type,
        Some(&format!("selection.{format}")),
    ))
}

/// A private directory for one export, removed when dropped.
struct TempDir(std::path::PathBuf);

impl TempDir {
    fn new() -> Result<TempDir> {
        let tag = crate::state::new_token()?;
        let dir = std::env::temp_dir().join(format!("raymap-serve-{tag}"));
        std::fs::create_dir(&dir)?;
        Ok(TempDir(dir))
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}
