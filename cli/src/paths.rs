//! `raymap paths`: the selected rays grouped by their sequence of events, objects and faces
//! (`raymap_sql::paths`), printed.

use std::path::Path;

use anyhow::Result;

use crate::outln;
use crate::query::{OpenArgs, open};
use raymap_sql::paths::DetectorChosen;

#[derive(Debug)]
pub struct PathsArgs<'a> {
    pub map: &'a Path,
    pub criterion: Option<&'a str>,
    pub top: usize,
    pub detector: Option<&'a str>,
    pub json: bool,
    /// Rebuild every selected ray instead of reading the path index (the reference the
    /// index is tested against).
    pub decode: bool,
    /// Also say where the flux came from.
    pub explain: bool,
    pub open: OpenArgs,
}

pub fn paths(a: PathsArgs<'_>) -> Result<()> {
    let selector = open(a.map, a.open)?;
    let node = a.criterion.map(|c| selector.bind(c)).transpose()?;
    let l = raymap_sql::paths::path_list(
        &selector,
        &raymap_sql::paths::PathQuery {
            criterion: node.as_ref(),
            top: a.top,
            detector: a.detector,
            decode: a.decode,
        },
    )?;
    if a.json {
        let mut v = serde_json::to_value(&l)?;
        v["where"] = serde_json::json!(a.criterion);
        outln!("{}", serde_json::to_string_pretty(&v)?);
        return Ok(());
    }
    let selected = l.selected_rays;
    let detectors = &selector.map().manifest().scene.detectors;
    outln!(
        "{selected} rays{} follow {} distinct paths; the top {}{}:",
        a.criterion.map_or(String::new(), |c| format!(" where {c}")),
        l.distinct_paths,
        l.paths.len(),
        match &l.detector {
            Some(d) if l.detector_chosen == DetectorChosen::NamedByTheCriterion => format!(
                " by flux onto {d}, the detector the criterion names ({:.6e} W in all; \
                 another with --detector)",
                l.detector_flux_w
            ),
            Some(d) => format!(" by flux onto {d} ({:.6e} W in all)", l.detector_flux_w),
            None if l.detector_chosen == DetectorChosen::NoneChosen => format!(
                " by ray count (the scene has {} detectors: name one with --detector {})",
                detectors.len(),
                detectors
                    .iter()
                    .map(|d| d.name.as_str())
                    .collect::<Vec<_>>()
                    .join("|")
            ),
            None => " by ray count (the scene has no detector)".to_string(),
        }
    );
    if a.explain {
        outln!(
            "flux: {}",
            match l.flux_from {
                raymap_sql::paths::FluxFrom::PathFluxTables =>
                    "from the parts' path flux tables (format 1.7); no hit read for the rays with a path key",
                raymap_sql::paths::FluxFrom::Hits => "from the selected rays' saved hits",
                raymap_sql::paths::FluxFrom::NoDetector => "none (no detector)",
            }
        );
    }
    for (i, p) in l.paths.iter().enumerate() {
        let share = if selected > 0 {
            100.0 * p.rays as f64 / selected as f64
        } else {
            0.0
        };
        let flux = match p.detector_flux_w {
            Some(w) => format!(
                ", {w:.6e} W = {:.2}% of the detector's flux",
                100.0 * p.detector_share.unwrap_or(0.0)
            ),
            None => String::new(),
        };
        outln!(
            "{:>3}. {} rays ({share:.2}%){flux}, {} vertices",
            i + 1,
            p.rays,
            p.vertices
        );
        outln!("     {}", p.criterion);
    }
    Ok(())
}
