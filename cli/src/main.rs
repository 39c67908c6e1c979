//! `raymap`: trace scenes into ray maps and inspect them.
//!
//! A thin layer: arguments are parsed and validated here, the work is done by the
//! `raymap-engine` and `raymap-format` libraries, and errors become exit codes
//! (1: the input or the map is wrong, 2: bad command line, from clap).

mod detector;
mod export;
mod info;
mod paths;
mod query;
mod upload;

use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::{Parser, Subcommand, ValueEnum};
use raymap_engine::ray_states::PolarizationState;
use raymap_engine::{ColourMode, Scene, TraceOptions};

#[derive(Parser, Debug)]
#[command(
    name = "raymap",
    version,
    about = "Trace light, save every ray, ask how it got there"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum Colour {
    Rgb,
    Spectral,
    Auto,
}

fn shard(s: &str) -> Result<raymap_format::shard::ShardInfo, String> {
    let (k, n) = s
        .split_once('/')
        .ok_or_else(|| format!("`{s}`: expected K/N, for example 0/4"))?;
    let index: u32 = k
        .trim()
        .parse()
        .map_err(|_| format!("`{k}` is not a shard number"))?;
    let count: u32 = n
        .trim()
        .parse()
        .map_err(|_| format!("`{n}` is not a shard count"))?;
    if count == 0 || index >= count {
        return Err(format!("shard {index} of {count}: K runs from 0 to N - 1"));
    }
    Ok(raymap_format::shard::ShardInfo { index, count })
}

fn colour_by(s: &str) -> Result<raymap_view::ColourBy, String> {
    raymap_view::ColourBy::parse(s)
        .ok_or_else(|| format!("`{s}`: expected natural, source, event, object, flux or ray"))
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum GeometryArg {
    Outline,
    Shaded,
    None,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Trace a scene by forward Monte Carlo and save the rays into a ray map.
    Trace {
        /// Scene file (TOML).
        scene: PathBuf,
        /// Ray map directory to create (or to append to, with --append); default: the
        /// scene's `[simulation] output`.
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// Rays to trace (default: the scene's [simulation] rays).
        #[arg(long)]
        rays: Option<u64>,
        /// Save the histories of the first N rays only (detectors still see all rays).
        #[arg(long)]
        save: Option<u64>,
        /// Stop starting new chunks after this many seconds.
        #[arg(long)]
        time_limit: Option<f64>,
        /// Tracing threads (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
        /// Random seed (default: the scene's for a new map; for --append, one derived from the
        /// scene's and the run's first ray id, so that the run draws new samples). Chunk c of
        /// the run draws from the stream (seed, c).
        #[arg(long)]
        seed: Option<u64>,
        /// Colour mode (default: the scene's; `auto` is spectral when a medium is dispersive).
        #[arg(long, value_enum)]
        colour: Option<Colour>,
        /// Continue an existing map of the same scene with new ray ids.
        #[arg(long)]
        append: bool,
        /// Trace only these light sources (comma-separated names; default: the scene's choice).
        #[arg(long, value_delimiter = ',')]
        sources: Option<Vec<String>>,
        /// Trace only these objects.
        #[arg(long, value_delimiter = ',')]
        objects: Option<Vec<String>>,
        /// Register only on these detectors.
        #[arg(long, value_delimiter = ',')]
        detectors: Option<Vec<String>>,
        /// Store positions snapped to this fraction of the scene's size (e.g. 1e-6), rounded
        /// down to a power of two in mm; smaller maps, still plain f32 columns.
        #[arg(long, value_name = "FRACTION")]
        position_quantum: Option<f64>,
        /// Trace shard K of N of the run (K from 0): the parts p with p % N == K, into a map
        /// of their own; `raymap merge` joins the N shards into the map one machine would
        /// have traced (docs/distributed.md).
        #[arg(long, value_name = "K/N", value_parser = shard)]
        shard: Option<raymap_format::shard::ShardInfo>,
    },
    /// Join the shards of a run (`trace --shard K/N`) into one map: part files linked (or
    /// copied across file systems, never re-encoded), detector grids summed in part order,
    /// so the result equals the single-machine trace file for file.
    Merge {
        /// The shard maps, every K from 0 to N - 1, in any order.
        #[arg(required = true)]
        shards: Vec<PathBuf>,
        /// The merged map to create.
        #[arg(short, long)]
        output: PathBuf,
    },
    /// Describe a ray map: rays, segments, parts, bytes per table and per segment, scene.
    Info {
        map: PathBuf,
        #[arg(long)]
        json: bool,
    },
    /// Every event along one ray: points, lengths, objects and faces, media and their index at
    /// the ray's wavelength, colour, flux, detector hits, and its polarization state on each
    /// segment where the map stores it (`[simulation] save_polarization`).
    Report {
        map: PathBuf,
        ray_id: u64,
        #[arg(long)]
        json: bool,
        /// Trace the ray again from its scene (the map's own) to show its polarization
        /// state on each segment (for maps that do not store it, or unquantized).
        #[arg(long, value_name = "SCENE")]
        scene: Option<PathBuf>,
    },
    /// A detector's irradiance grid from the accumulated results of every finished run (or
    /// from the saved hits of selected rays, with --where), with totals (flux, peak, mean,
    /// uniformity).
    Detector {
        map: PathBuf,
        name: String,
        /// `text` (totals), `csv` (one row per cell) or `json` (totals and grid).
        #[arg(long, value_enum, default_value = "text")]
        format: detector::GridFormat,
        /// Also write the grid: `.png` (false colour with a colour bar in W/m^2), `.csv` or
        /// `.parquet` (one row per cell); repeatable.
        #[arg(short, long, value_name = "FILE")]
        output: Vec<PathBuf>,
        /// A region in relative coordinates, `rect(u0, v0, u1, v1)` or `ellipse(cu, cv, ru, rv)`:
        /// its flux and share are printed and its outline drawn (repeatable).
        #[arg(long)]
        region: Vec<String>,
        /// Only the light of the rays that satisfy this criterion, from their saved hits
        /// (scaled to the same estimate as the accumulated grid).
        #[arg(long = "where", value_name = "CRITERION")]
        criterion: Option<String>,
        #[command(flatten)]
        open: query::OpenArgs,
    },
    /// Export the selected rays' trajectories: `.parquet` (decoded, one row per vertex),
    /// `.gltf`/`.glb` (lines with the scene's surfaces), `.png`/`.svg` (a picture with legend).
    Export {
        map: PathBuf,
        /// Output file; its extension picks the kind.
        #[arg(short, long)]
        output: PathBuf,
        /// Only the rays that satisfy this criterion (see docs/criteria.md); default: all.
        #[arg(long = "where", value_name = "CRITERION")]
        criterion: Option<String>,
        /// At most this many rays (the first ones by ray id).
        #[arg(long)]
        limit: Option<usize>,
        /// Segment colours: the ray's own, or by source, event, object, flux or ray.
        #[arg(long, default_value = "natural", value_parser = colour_by)]
        colour_by: raymap_view::ColourBy,
        /// Pictures: orthographic view along an axis, `x`, `y`, `z`, `-x`, `-y`, `-z`.
        #[arg(long, default_value = "x", allow_hyphen_values = true)]
        view: String,
        /// Pictures: a perspective camera at X,Y,Z (with --target) instead of --view.
        #[arg(long, value_delimiter = ',', num_args = 3, allow_hyphen_values = true)]
        camera: Option<Vec<f64>>,
        /// Where the camera looks (default: the scene's centre).
        #[arg(long, value_delimiter = ',', num_args = 3, allow_hyphen_values = true)]
        target: Option<Vec<f64>>,
        /// Pictures: the scene's surfaces as outlines, shaded, or not at all.
        #[arg(long, value_enum, default_value = "outline")]
        geometry: GeometryArg,
        /// Pictures: size in pixels, WIDTHxHEIGHT.
        #[arg(long, default_value = "1600x900")]
        size: String,
        /// Pictures: opacity of each ray line, 0..1 (overlapping rays add up).
        #[arg(long, default_value_t = 0.5)]
        ray_alpha: f64,
        #[command(flatten)]
        open: query::OpenArgs,
    },
    /// Group the (selected) rays by their sequence of events, objects and faces and list the
    /// most important light paths, each with a criterion that selects exactly its rays.
    Paths {
        map: PathBuf,
        /// Only the rays that satisfy this criterion; default: all saved rays.
        #[arg(long = "where", value_name = "CRITERION")]
        criterion: Option<String>,
        /// How many paths to list.
        #[arg(long, default_value_t = 10)]
        top: usize,
        /// Rank by flux onto this detector (default: the scene's only detector, else the first
        /// detector the criterion asks rays to reach; with none of these, by ray count).
        #[arg(long)]
        detector: Option<String>,
        #[arg(long)]
        json: bool,
        /// Rebuild every selected ray instead of reading the path index (slower; the
        /// reference the index is tested against).
        #[arg(long)]
        decode: bool,
        /// Also say where the flux comes from: the path flux tables (format 1.7) or the hits.
        #[arg(long)]
        explain: bool,
        #[command(flatten)]
        open: query::OpenArgs,
    },
    /// Run SQL over a ray map. Tables: segments, colours, hits, rays, paths, polarization
    /// (where the map stores states), detector_results, and the scene dictionary (sources,
    /// objects, faces, media, surfaces, detectors, wavelengths, runs, events); helpers
    /// has_event, event_names, dequant, in_region, select_rays.
    Sql {
        map: PathBuf,
        query: String,
        #[arg(long, value_enum, default_value = "table")]
        format: query::TableFormat,
        /// Write the result to a Parquet file instead of printing it.
        #[arg(short, long, value_name = "OUT.parquet")]
        output: Option<PathBuf>,
        #[command(flatten)]
        open: query::OpenArgs,
    },
    /// Select the rays whose history satisfies a criterion (text syntax or JSON; see
    /// docs/criteria.md) and print their ids.
    Select {
        map: PathBuf,
        criterion: String,
        /// Stop once this many rays are found (the first ones by ray id).
        #[arg(long)]
        limit: Option<usize>,
        /// Print only how many rays were selected.
        #[arg(long)]
        count: bool,
        /// Print the logical and physical plans instead of running them.
        #[arg(long)]
        explain: bool,
        /// Write the selected ids to a Parquet file (one column, ray_id).
        #[arg(short, long, value_name = "IDS.parquet")]
        output: Option<PathBuf>,
        /// Print the criterion's JSON form, the counts and the ids as JSON.
        #[arg(long)]
        json: bool,
        /// Print the criterion as SQL for another engine (`duckdb`, `postgres`, `spark`) instead of
        /// running it (over the path index where the map has one; docs/criteria.md).
        #[arg(long, value_name = "DIALECT")]
        sql: Option<String>,
        /// Select among the parts p with p % N == K only (K from 0): one share of a selection
        /// run as N jobs, on N machines; the N shares' ids together are the whole selection
        /// (a ray never spans parts). docs/distributed.md.
        #[arg(long, value_name = "K/N", value_parser = shard)]
        parts: Option<raymap_format::shard::ShardInfo>,
        #[command(flatten)]
        open: query::OpenArgs,
    },
    /// Serve a ray map (or a directory of ray maps) to the browser viewer and to scripts: a
    /// local HTTP API (docs/api.md) and an interactive page. Prints the URL with its token.
    Serve {
        /// A ray map, or a directory whose ray maps are all served (new ones are picked up).
        map: PathBuf,
        /// Port to listen on (0: any free port).
        #[arg(long, default_value_t = 7340)]
        port: u16,
        /// Address to listen on; anything but loopback exposes the map to the network.
        #[arg(long, default_value = "127.0.0.1")]
        bind: std::net::IpAddr,
        /// Open the viewer in the default browser.
        #[arg(long)]
        open: bool,
        /// Requests that may do work at once; the others wait.
        #[arg(long, default_value_t = 4)]
        slots: usize,
        /// A served map's scene (repeatable): a ray's report then shows its polarization
        /// state on each segment, traced again as `raymap report --scene` does, for the
        /// maps traced from one of these scenes.
        #[arg(long, value_name = "SCENE")]
        scene: Vec<PathBuf>,
        #[command(flatten)]
        query: query::OpenArgs,
    },
    /// Write a scene from a Zemax sequential lens file (.zmx, ASCII or UTF-16): the
    /// elements as solid lenses with their surfaces, apertures, glasses and coatings, its
    /// mirrors, every field as a source aimed at the entrance pupil, a detector at the image
    /// surface (docs/import.md).
    Import {
        /// The lens file.
        lens: PathBuf,
        /// Scene file to write (refused if it exists).
        #[arg(short, long)]
        output: PathBuf,
        /// Add a black housing tube around the elements and paint their edges black: a
        /// stray-light scene.
        #[arg(long)]
        housing: bool,
        /// Rays of the scene's [simulation] (default 200,000).
        #[arg(long)]
        rays: Option<u64>,
        /// Replace a glass of the file: `--glass B270=N-K5` (repeatable).
        #[arg(long, value_name = "FROM=TO")]
        glass: Vec<String>,
        /// Shrink an element whose surfaces cross inside its diameter until its edge is
        /// 0.1 mm thick (each change is reported): the default; kept for older scripts.
        #[arg(long, hide = true)]
        fit_edges: bool,
        /// Refuse a lens file with an element whose surfaces cross inside its diameter,
        /// instead of shrinking it (with a note) until its edge is 0.1 mm thick.
        #[arg(long, conflicts_with = "fit_edges")]
        exact_edges: bool,
        /// Width of the square image detector in mm (default: 2.4 times the image surface's
        /// semi-diameter, at least 1 mm).
        #[arg(long)]
        detector_size: Option<f64>,
        /// Refuse a lens file with a keyword the importer does not know (default: note it,
        /// with its line, and go on).
        #[arg(long)]
        strict: bool,
        /// Only these fields of the file become sources (1-based: `--fields 1,3`; default
        /// every field).
        #[arg(long, value_delimiter = ',', value_name = "N,N,...")]
        fields: Vec<usize>,
        /// How much wider than the entrance pupil each field's beam is, as a fraction (default
        /// 0.05): the aperture stop, not the beam, then decides what passes.
        #[arg(long)]
        overfill: Option<f64>,
        /// A Zemax coating file to look the file's coatings up in (repeatable; before the
        /// coating file the lens file names, which is used when it is next to it).
        #[arg(long, value_name = "FILE")]
        coating_file: Vec<PathBuf>,
        /// A coating of the file as a quarter-wave layer of a built-in coating material at
        /// the primary wavelength, or left off: `--coating THORC=MgF2`, `--coating AR=bare`.
        #[arg(long, value_name = "NAME=KIND")]
        coating: Vec<String>,
        /// Leave every coating the file names off (uncoated Fresnel faces).
        #[arg(long)]
        bare: bool,
        /// The black paint (housing, stops, element edges) scatters as this ABg data instead
        /// of reflecting 5 % Lambertian, its scatter aimed at the image (the data is copied
        /// beside the scene).
        #[arg(long, value_name = "NAME")]
        paint_abg: Option<String>,
        /// An ABg data file to look --paint-abg up in (repeatable; before the ABg data file
        /// the lens file names, which is used when it is next to it).
        #[arg(long, value_name = "FILE")]
        abg_file: Vec<PathBuf>,
    },
    /// List the coating materials raymap has built in, or the materials and coatings of a
    /// Zemax coating file (`COATING.DAT`), as `glasses` does for glass.
    Coatings {
        /// A Zemax coating file.
        file: Option<PathBuf>,
    },
    /// List the built-in glasses: raymap's own and the vendors' catalogues, with n_d and V_d.
    Glasses {
        /// Only this catalogue (SCHOTT, OHARA, HOYA, CDGM, SUMITA, HIKARI, or an .agf file).
        #[arg(long)]
        catalogue: Option<String>,
    },
    /// Read every byte of a ray map and report damaged parts.
    Verify {
        map: PathBuf,
        /// Also remove the files a killed trace left (half-written, never committed parts),
        /// which other Parquet readers would otherwise pick up. Only while nothing writes.
        #[arg(long)]
        repair: bool,
    },
}

/// `println!` that ends the program quietly when stdout is closed (`raymap info | head`).
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        if let Err(e) = writeln!(std::io::stdout(), $($arg)*) {
            if e.kind() == std::io::ErrorKind::BrokenPipe {
                std::process::exit(0);
            }
            return Err(e.into());
        }
    }};
}
pub(crate) use outln;

fn main() -> ExitCode {
    let cli = Cli::parse();
    // `s3://bucket/prefix` maps, for every command that reads or writes one.
    raymap_store::install();
    match run(cli) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {}", error_chain(&e));
            ExitCode::from(1)
        }
    }
}

/// The error and its causes, outermost first, joined by ": " as `{:#}` does, but without a
/// cause whose text an outer message already shows: our errors and DataFusion's print their
/// source in their own message, and `{:#}` repeated it once per level of the chain.
fn error_chain(e: &anyhow::Error) -> String {
    let mut out = String::new();
    for cause in e.chain() {
        let text = cause.to_string();
        if out.contains(text.as_str()) {
            continue;
        }
        if !out.is_empty() {
            out += ": ";
        }
        out += &text;
    }
    out
}

fn run(cli: Cli) -> Result<ExitCode> {
    match cli.command {
        Command::Trace {
            scene,
            output,
            rays,
            save,
            time_limit,
            threads,
            seed,
            colour,
            append,
            position_quantum,
            sources,
            objects,
            detectors,
            shard,
        } => {
            let mut scene = Scene::load(&scene)?;
            let Some(output) = output.or_else(|| scene.simulation.output.clone()) else {
                anyhow::bail!(
                    "{}: no output: give -o MAP or set `output` in [simulation]",
                    scene.path.display()
                );
            };
            scene
                .select(sources.as_deref(), objects.as_deref(), detectors.as_deref())
                .with_context(|| format!("choosing what to trace in {}", scene.path.display()))?;
            for w in &scene.warnings {
                eprintln!("warning: {w}");
            }
            if threads == Some(0) {
                anyhow::bail!("--threads must be at least 1");
            }
            if let Some(t) = time_limit
                && !(t.is_finite() && t > 0.0)
            {
                anyhow::bail!("--time-limit must be a positive number of seconds");
            }
            let opts = TraceOptions {
                rays,
                save,
                seed,
                threads,
                colour: colour.map(|c| match c {
                    Colour::Rgb => ColourMode::Rgb,
                    Colour::Spectral => ColourMode::Spectral,
                    Colour::Auto => ColourMode::Auto,
                }),
                time_limit_s: time_limit,
                append,
                no_save: false,
                position_quantum,
                progress: std::io::stderr().is_terminal(),
                on_warning: Some(|w| eprintln!("warning: {w}")),
                shard,
                control: None,
            };
            // Into an object store: traced into a local staging map, then uploaded in the
            // order that keeps the map's commit rules (`raymap_format::store::upload`).
            let staging = if raymap_format::store::is_remote(&output) {
                Some(upload::staging(&output, append)?)
            } else {
                None
            };
            let traced_to = staging.as_ref().map_or(output.as_path(), |s| s.map());
            let s = raymap_engine::trace(&scene, traced_to, &opts).with_context(|| {
                format!("tracing {} into {}", scene.path.display(), output.display())
            })?;
            let bytes = match &staging {
                Some(st) => {
                    let sent = st.upload(&output)?;
                    outln!(
                        "uploaded {} objects ({} bytes) to {}",
                        sent.objects,
                        sent.bytes,
                        output.display()
                    );
                    sent.bytes
                }
                None => info::dir_bytes(&output),
            };
            outln!(
                "traced {} of {} rays ({}) in {:.2} s: {:.0} rays/s; saved {} rays, {} segment rows ({:.2} per ray), {} detector hits",
                s.rays_traced,
                s.rays_requested,
                s.colour,
                s.seconds,
                s.rays_traced as f64 / s.seconds.max(1e-9),
                s.rays_saved,
                s.segment_rows,
                s.segment_rows as f64 / s.rays_saved.max(1) as f64,
                s.hits,
            );
            if s.segment_rows > 0 {
                outln!(
                    "ray map {}: {} bytes on disk, {:.2} bytes per segment row",
                    output.display(),
                    bytes,
                    bytes as f64 / s.segment_rows as f64
                );
            }
            let ends: Vec<String> = raymap_engine::tracer::TERMINALS
                .iter()
                .zip(s.ends)
                .map(|(e, n)| format!("{} {n}", e.name()))
                .collect();
            outln!("rays ended: {}", ends.join(", "));
            if append && seed.is_none() {
                outln!(
                    "seed {} (new samples: derived from the scene's seed {} and first ray id {})",
                    s.seed,
                    scene.simulation.seed,
                    s.first_ray_id
                );
            } else {
                outln!("seed {}", s.seed);
            }
            if s.non_finite > 0 {
                eprintln!(
                    "warning: {} rays reached a non-finite position or direction and were ended at their last finite vertex (path_limit); please report the scene",
                    s.non_finite
                );
            }
            for &di in &scene.simulation.detectors {
                if s.detector_flux_w[usize::from(di)] == 0.0 {
                    eprintln!(
                        "warning: detector `{}` received no light: is it outside the scene, behind an opaque object, or facing away?",
                        scene.detectors[usize::from(di)].name
                    );
                }
            }
            for (d, f) in scene.detectors.iter().zip(&s.detector_flux_w) {
                outln!("detector {}: {:.6e} W", d.name, f);
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Info { map, json } => {
            info::info(&map, json)?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Report {
            map,
            ray_id,
            json,
            scene,
        } => {
            let m = raymap_format::RayMap::open(&map)?;
            let Some(r) = raymap_format::report::report(&m, ray_id)? else {
                anyhow::bail!("{}", raymap_format::report::not_saved(&m, &map, ray_id));
            };
            // Traced again from the scene given, else as the map stores them (maps traced
            // with `save_polarization`).
            let states = match &scene {
                Some(path) => Some(report_polarization(&m, path, &r)?),
                None => raymap_format::report::stored_states(&m, ray_id)?,
            };
            if json {
                // Serialized as the report itself (f32 values keep their shortest form).
                #[derive(serde::Serialize)]
                struct WithStates<'a> {
                    #[serde(flatten)]
                    report: &'a raymap_format::report::RayReport,
                    #[serde(skip_serializing_if = "Option::is_none")]
                    polarization: Option<&'a Vec<PolarizationState>>,
                }
                let out = WithStates {
                    report: &r,
                    polarization: states.as_ref(),
                };
                outln!("{}", serde_json::to_string_pretty(&out)?);
            } else {
                outln!("{r}");
                if let Some(states) = &states {
                    outln!(
                        "polarization after each vertex (azimuth from world x projected across the ray, toward d x x):"
                    );
                    for s in states {
                        outln!(
                            "  {:>4}  azimuth {:>8.3} deg  ellipticity {:>7.3} deg  Stokes ({:.4}, {:.4}, {:.4})",
                            s.vertex,
                            s.azimuth_deg,
                            s.ellipticity_deg,
                            s.stokes[0],
                            s.stokes[1],
                            s.stokes[2]
                        );
                    }
                }
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Detector {
            map,
            name,
            format,
            output,
            region,
            criterion,
            open,
        } => {
            detector::detector(detector::DetectorArgs {
                map: &map,
                name: &name,
                format,
                outputs: &output,
                regions: &region,
                criterion: criterion.as_deref(),
                open,
            })?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Paths {
            map,
            criterion,
            top,
            detector,
            json,
            decode,
            explain,
            open,
        } => {
            paths::paths(paths::PathsArgs {
                map: &map,
                criterion: criterion.as_deref(),
                top,
                detector: detector.as_deref(),
                json,
                decode,
                explain,
                open,
            })?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Export {
            map,
            output,
            criterion,
            limit,
            colour_by,
            view,
            camera,
            target,
            geometry,
            size,
            ray_alpha,
            open,
        } => {
            let parse_size = || -> Option<(usize, usize)> {
                let (w, h) = size.split_once('x')?;
                let (w, h) = (w.trim().parse().ok()?, h.trim().parse().ok()?);
                (16..=16384).contains(&w).then_some(())?;
                (16..=16384).contains(&h).then_some((w, h))
            };
            let Some((width, height)) = parse_size() else {
                anyhow::bail!(
                    "--size {size}: expected WIDTHxHEIGHT in pixels, each 16 to 16384, like 1600x900"
                );
            };
            if !(ray_alpha > 0.0 && ray_alpha <= 1.0) {
                anyhow::bail!("--ray-alpha {ray_alpha}: expected an opacity in (0, 1]");
            }
            let view = match (camera, target) {
                (Some(eye), target) => {
                    let eye = [eye[0], eye[1], eye[2]];
                    let target = match target {
                        Some(t) => [t[0], t[1], t[2]],
                        None => {
                            let m = raymap_format::RayMap::open(&map)?;
                            m.manifest().scene.bounds.center
                        }
                    };
                    if eye == target {
                        anyhow::bail!("--camera and --target are the same point");
                    }
                    raymap_view::View::Camera { eye, target }
                }
                (None, Some(_)) => anyhow::bail!("--target needs --camera X,Y,Z"),
                (None, None) => raymap_view::View::axis(&view).ok_or_else(|| {
                    anyhow::anyhow!(
                        "--view {view}: expected x, y, z, -x, -y or -z (or --camera X,Y,Z)"
                    )
                })?,
            };
            let title = match &criterion {
                Some(c) => format!("{}: {c}", map.display()),
                None => format!("{}: all rays", map.display()),
            };
            export::export(export::ExportArgs {
                map: &map,
                criterion: criterion.as_deref(),
                limit,
                output: &output,
                colour_by,
                picture: raymap_view::PictureOptions {
                    view,
                    width,
                    height,
                    geometry: match geometry {
                        GeometryArg::Outline => raymap_view::Geometry::Outline,
                        GeometryArg::Shaded => raymap_view::Geometry::Shaded,
                        GeometryArg::None => raymap_view::Geometry::None,
                    },
                    ray_alpha,
                    title,
                },
                open,
            })?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Sql {
            map,
            query,
            format,
            output,
            open,
        } => {
            query::sql(&map, &query, format, output.as_deref(), open)?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Select {
            map,
            criterion,
            limit,
            count,
            explain,
            output,
            json,
            sql,
            parts,
            open,
        } => {
            if let Some(dialect) = sql {
                if parts.is_some() {
                    anyhow::bail!(
                        "--parts selects a share of the parts here; --sql prints a query over the whole map"
                    );
                }
                let s = query::open(&map, open)?;
                let node = s.bind(&criterion)?;
                outln!("{}", s.portable_sql(&node, &dialect)?);
                return Ok(ExitCode::SUCCESS);
            }
            query::select(query::SelectArgs {
                map: &map,
                criterion: &criterion,
                limit,
                count,
                explain,
                output: output.as_deref(),
                json,
                parts,
                open,
            })?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Serve {
            map,
            port,
            bind,
            open,
            slots,
            scene,
            query,
        } => {
            if !bind.is_loopback() {
                eprintln!(
                    "warning: --bind {bind}: the map and its API are reachable from other machines (with the token); loopback (127.0.0.1) is the default"
                );
            }
            let options = raymap_serve::Options {
                path: map.clone(),
                bind,
                port,
                token: std::env::var("RAYMAP_TOKEN").ok(),
                query: query::options(query)?,
                skip_damaged: query.skip_damaged,
                slots,
                ray_states: serve_states(&scene)?,
            };
            raymap_serve::run(options, |l| {
                if l.maps == 0 {
                    eprintln!(
                        "note: {} holds no ray map yet; maps written into it are served as they appear",
                        map.display()
                    );
                }
                println!("serving {} at {}", map.display(), l.url);
                println!("token {}", l.token);
                use std::io::Write as _;
                let _ = std::io::stdout().flush();
                if open {
                    let opener = if cfg!(target_os = "macos") {
                        "open"
                    } else {
                        "xdg-open"
                    };
                    if let Err(e) = std::process::Command::new(opener).arg(&l.url).spawn() {
                        eprintln!(
                            "warning: could not open a browser ({opener}: {e}); open {} yourself",
                            l.url
                        );
                    }
                }
            })?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Import {
            lens,
            output,
            housing,
            rays,
            glass,
            fit_edges: _,
            exact_edges,
            detector_size,
            strict,
            fields,
            overfill,
            coating_file,
            coating,
            bare,
            paint_abg,
            abg_file,
        } => {
            if let Some(o) = overfill
                && !(o.is_finite() && o >= 0.0)
            {
                anyhow::bail!("--overfill {o}: a fraction of at least 0 (0.05 is 5 % wider)");
            }
            if let Some(d) = detector_size
                && !(d.is_finite() && d > 0.0)
            {
                anyhow::bail!("--detector-size {d}: a positive width in mm");
            }
            if output.exists() {
                anyhow::bail!(
                    "{} exists; remove it or choose another --output",
                    output.display()
                );
            }
            let glasses = glass
                .iter()
                .map(|g| {
                    g.split_once('=')
                        .map(|(a, b)| (a.trim().to_owned(), b.trim().to_owned()))
                        .ok_or_else(|| anyhow::anyhow!("--glass {g}: expected FROM=TO"))
                })
                .collect::<Result<Vec<_>>>()?;
            let options = raymap_import::Options {
                housing,
                rays,
                glasses,
                fit_edges: !exact_edges,
                detector_size,
                strict,
                fields,
                overfill,
                coating_files: coating_file,
                coatings: coating
                    .iter()
                    .map(|c| {
                        let (name, kind) = c.split_once('=').ok_or_else(|| {
                            anyhow::anyhow!("--coating {c}: expected NAME=KIND (a built-in coating material such as MgF2, or bare)")
                        })?;
                        let kind = kind.trim();
                        if !kind.eq_ignore_ascii_case("bare")
                            && raymap_engine::coating::materials::builtin(kind).is_none()
                        {
                            anyhow::bail!(
                                "--coating {c}: {} (or `bare`)",
                                raymap_format::names::unknown_among_many(
                                    "coating material",
                                    kind,
                                    &raymap_engine::coating::materials::BUILTIN
                                )
                            );
                        }
                        Ok((name.trim().to_owned(), kind.to_owned()))
                    })
                    .collect::<Result<Vec<_>>>()?,
                bare,
                paint_abg,
                abg_files: abg_file,
            };
            let imported = raymap_import::import(&lens, &output, &options)?;
            for n in &imported.notes {
                eprintln!("note: {}: {n}", lens.display());
            }
            // The files the scene reads first (measured coating tables, ABg data), none
            // overwritten.
            let beside = output.parent().unwrap_or(std::path::Path::new("."));
            for (name, _) in &imported.files {
                if beside.join(name).exists() {
                    anyhow::bail!(
                        "{} exists (a file the scene reads: a coating table, ABg data); remove it or choose another --output directory",
                        beside.join(name).display()
                    );
                }
            }
            for (name, text) in &imported.files {
                std::fs::write(beside.join(name), text)
                    .map_err(|e| anyhow::anyhow!("{}: {e}", beside.join(name).display()))?;
            }
            std::fs::write(&output, &imported.toml)
                .map_err(|e| anyhow::anyhow!("{}: {e}", output.display()))?;
            outln!(
                "wrote {} ({} lens elements, {} mirrors, {} sources{})",
                output.display(),
                imported.elements,
                imported.mirrors,
                imported.sources,
                if imported.notes.is_empty() {
                    String::new()
                } else {
                    format!("; {} notes above", imported.notes.len())
                }
            );
            Ok(ExitCode::SUCCESS)
        }
        Command::Coatings { file } => {
            match file {
                None => {
                    outln!("material\tn at 550 nm\tk at 550 nm\tsource");
                    for name in raymap_engine::coating::materials::BUILTIN {
                        if let Some(m) = raymap_engine::coating::materials::builtin(name) {
                            let z = m.index(550.0);
                            outln!("{name}\t{:.4}\t{:.4}\t{}", z.re, z.im, m.source);
                        }
                    }
                }
                Some(f) => {
                    let c = raymap_import::coating_file::read(&f)?;
                    outln!("kind\tname\tline\twhat");
                    for m in &c.materials {
                        let (a, b) = (m.rows[0].0, m.rows[m.rows.len() - 1].0);
                        outln!(
                            "material\t{}\t{}\t{} rows, {a} to {b} um",
                            m.name,
                            m.line,
                            m.rows.len()
                        );
                    }
                    for k in &c.coatings {
                        use raymap_import::coating_file::Kind;
                        let what = match &k.kind {
                            Kind::Stack(l) => format!(
                                "{} layers: {}",
                                l.len(),
                                l.iter()
                                    .map(|l| format!(
                                        "{} {}{}",
                                        l.material,
                                        l.thickness,
                                        if l.absolute { " um" } else { " waves" }
                                    ))
                                    .collect::<Vec<_>>()
                                    .join(", ")
                            ),
                            Kind::Ideal {
                                transmittance,
                                reflectance,
                            } => format!("ideal, T {transmittance}, R {reflectance}"),
                            Kind::Table(blocks) => format!(
                                "measured table: {} angles, {} wavelengths",
                                blocks.len(),
                                blocks.first().map_or(0, |b| b.1.len())
                            ),
                            Kind::Unsupported(why) => format!("not built: {why}"),
                        };
                        outln!("coating\t{}\t{}\t{what}", k.name, k.line);
                    }
                }
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Glasses { catalogue } => {
            use raymap_engine::glass::{Catalogue, vendor, vendor_catalogues};
            let loaded;
            let cats: Vec<&Catalogue> = match &catalogue {
                None => {
                    outln!("catalogue\tglass\tn_d\tV_d\tformula");
                    for name in raymap_engine::media::CATALOGUE {
                        if let Some(m) = raymap_engine::media::catalogue(name) {
                            let nd = m.index(raymap_engine::media::D_LINE_NM);
                            let vd = (nd - 1.0) / (m.index(486.1327) - m.index(656.2725));
                            outln!("raymap\t{name}\t{nd:.6}\t{vd:.2}\t{}", m.name());
                        }
                    }
                    vendor_catalogues().iter().collect()
                }
                Some(c) => {
                    outln!("catalogue\tglass\tn_d\tV_d\tformula");
                    if let Some(v) = vendor(c) {
                        vec![v]
                    } else {
                        loaded = Catalogue::load(std::path::Path::new(c))?;
                        vec![&loaded]
                    }
                }
            };
            for c in cats {
                for g in &c.glasses {
                    outln!(
                        "{}\t{}\t{:.6}\t{:.2}\t{}",
                        c.name,
                        g.name,
                        g.n_d,
                        g.v_d,
                        g.formula.name()
                    );
                }
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Merge { shards, output } => {
            let m = raymap_format::shard::merge(&shards, &output)?;
            outln!(
                "merged {} shards into {}: {} parts, {} files linked, {} rays traced",
                m.shards,
                output.display(),
                m.parts,
                m.files,
                m.rays_traced
            );
            Ok(ExitCode::SUCCESS)
        }
        Command::Verify { map, repair } => {
            if repair {
                for p in raymap_format::MapWriter::remove_uncommitted(&map)? {
                    outln!("removed {}", p.display());
                }
            }
            let m = raymap_format::RayMap::open_with(
                &map,
                raymap_format::OpenOptions {
                    skip_damaged: true,
                    ..Default::default()
                },
            )?;
            let (found, rays) = m.verify();
            let problems: Vec<String> = m
                .damaged()
                .iter()
                .chain(&found)
                .map(ToString::to_string)
                .collect();
            for u in m.uncommitted() {
                outln!(
                    "note: {} belongs to a part that was never committed (a killed writer); readers ignore it",
                    u.display()
                );
            }
            for r in &m.manifest().runs {
                if let Some(sh) = r.shard {
                    outln!(
                        "note: run {} is shard {} of {}: the other shards' parts are not in this map (`raymap merge` joins them)",
                        r.run,
                        sh.index,
                        sh.count
                    );
                }
            }
            if problems.is_empty() {
                outln!("ok: {} parts, {rays} rays read back whole", m.parts().len());
                Ok(ExitCode::SUCCESS)
            } else {
                for p in &problems {
                    outln!("damaged: {p}");
                }
                outln!(
                    "{} damaged part(s); {rays} rays in the other parts read back whole",
                    problems.len()
                );
                Ok(ExitCode::from(1))
            }
        }
    }
}

/// The server's ray states from the scene files given to `serve --scene` (loaded now, so
/// that a wrong one is refused at start): each map's rays are traced again from the scene
/// that is its own.
fn serve_states(scenes: &[PathBuf]) -> anyhow::Result<Option<raymap_serve::RayStates>> {
    if scenes.is_empty() {
        return Ok(None);
    }
    let scenes = scenes
        .iter()
        .map(|p| Scene::load(p))
        .collect::<Result<Vec<_>, _>>()?;
    let names = scenes
        .iter()
        .map(|s| s.path.display().to_string())
        .collect::<Vec<_>>()
        .join(", ");
    Ok(Some(raymap_serve::RayStates(std::sync::Arc::new(
        move |m: &raymap_format::RayMap, r: &raymap_format::report::RayReport| {
            let scene = scenes
                .iter()
                .find(|s| raymap_engine::ray_states::is_scene_of(s, m.manifest()))
                .ok_or_else(|| {
                    format!(
                        "this map was traced from none of the scenes given to --scene ({names}): names, geometry or materials differ"
                    )
                })?;
            raymap_engine::ray_states::polarization_states(scene, m.manifest(), r)
                .map_err(|e| e.to_string())
                .and_then(|states| serde_json::to_value(states).map_err(|e| e.to_string()))
        },
    ))))
}

/// Re-trace the ray of report `r` (of map `m`) from the scene file `scene` (which must be
/// the map's) and give the state after each vertex.
fn report_polarization(
    m: &raymap_format::RayMap,
    scene: &std::path::Path,
    r: &raymap_format::report::RayReport,
) -> anyhow::Result<Vec<PolarizationState>> {
    let scene = raymap_engine::Scene::load(scene)?;
    Ok(raymap_engine::ray_states::polarization_states(
        &scene,
        m.manifest(),
        r,
    )?)
}
