//! `raymap paths`: the selected rays grouped by their sequence of (events, object, face), the
//! most important light paths first, each with a criterion that selects exactly its rays,
//! as stray-light tools list ray paths.

use std::collections::HashMap;
use std::path::Path;

use anyhow::Result;
use raymap_format::detector::{SavedSample, detector_grid};
use raymap_format::{RayRecord, event_names};

use crate::export::for_each_selected;
use crate::outln;
use crate::query::{OpenArgs, open};

#[derive(Debug)]
pub struct PathsArgs<'a> {
    pub map: &'a Path,
    pub criterion: Option<&'a str>,
    pub top: usize,
    pub detector: Option<&'a str>,
    pub json: bool,
    pub open: OpenArgs,
}

/// One vertex of a path: event bits, object, face.
type Step = (u32, Option<u16>, Option<u16>);

#[derive(Debug, Default, Clone, Copy)]
struct Tally {
    rays: u64,
    /// Flux onto the detector, as an estimate over every traced ray (W).
    detector_w: f64,
}

pub fn paths(a: PathsArgs<'_>) -> Result<()> {
    let selector = open(a.map, a.open)?;
    let manifest = selector.map().manifest();
    let dict = &manifest.scene;
    let detector = match a.detector {
        Some(name) => Some(name.to_string()),
        None if dict.detectors.len() == 1 => Some(dict.detectors[0].name.clone()),
        None => None,
    };
    // The detector's accumulated flux: the whole the shares are of. Also checks the name.
    let (det_id, det_total) = match &detector {
        Some(name) => {
            let g = detector_grid(selector.map(), name)?;
            let id = dict.detectors.iter().position(|d| &d.name == name);
            (id.map(|i| i as u16), g.totals().flux_w)
        }
        None => (None, 0.0),
    };
    // Saved hits scaled to an estimate over every traced ray, as `detector --where` does.
    let sample = SavedSample::new(manifest);
    let mut groups: HashMap<Vec<Step>, Tally> = HashMap::new();
    let mut selected = 0u64;
    for_each_selected(&selector, a.criterion, None, |ray: &RayRecord| {
        let key: Vec<Step> = ray
            .vertices
            .iter()
            .map(|v| (v.events, v.object, v.face))
            .collect();
        let t = groups.entry(key).or_default();
        t.rays += 1;
        if let Some(d) = det_id {
            let f: f64 = ray
                .hits
                .iter()
                .filter(|h| h.detector == d)
                .map(|h| f64::from(h.flux))
                .sum();
            t.detector_w += f * sample.weight(ray.id);
        }
        selected += 1;
        Ok(())
    })?;
    let mut list: Vec<(Vec<Step>, Tally)> = groups.into_iter().collect();
    list.sort_by(|x, y| {
        y.1.detector_w
            .total_cmp(&x.1.detector_w)
            .then(y.1.rays.cmp(&x.1.rays))
            .then(x.0.cmp(&y.0))
    });
    let distinct = list.len();
    list.truncate(a.top);

    let criterion_of = |steps: &[Step]| -> String {
        let named: Vec<(Vec<&str>, Option<&str>, Option<&str>)> = steps
            .iter()
            .map(|&(events, object, face)| {
                let o = object.and_then(|o| dict.objects.get(usize::from(o)));
                let f = o.zip(face).and_then(|(o, f)| o.faces.get(usize::from(f)));
                (
                    event_names(events),
                    o.map(|o| o.name.as_str()),
                    f.map(|f| f.name.as_str()),
                )
            })
            .collect();
        raymap_sql::criteria::path_text(&named)
    };
    if a.json {
        let rows: Vec<serde_json::Value> = list
            .iter()
            .map(|(steps, t)| {
                serde_json::json!({
                    "rays": t.rays,
                    "detector_flux_w": detector.as_ref().map(|_| t.detector_w),
                    "detector_share": (det_total > 0.0).then(|| t.detector_w / det_total),
                    "vertices": steps.len(),
                    "criterion": criterion_of(steps),
                })
            })
            .collect();
        outln!(
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({
                "where": a.criterion,
                "detector": detector,
                "detector_flux_w": det_total,
                "selected_rays": selected,
                "distinct_paths": distinct,
                "paths": rows,
            }))?
        );
        return Ok(());
    }
    outln!(
        "{selected} rays{} follow {distinct} distinct paths; the top {}{}:",
        a.criterion.map_or(String::new(), |c| format!(" where {c}")),
        list.len(),
        match &detector {
            Some(d) => format!(" by flux onto {d} ({det_total:.6e} W in all)"),
            None => " by ray count (no detector: name one with --detector)".to_string(),
        }
    );
    for (i, (steps, t)) in list.iter().enumerate() {
        let share = if selected > 0 {
            100.0 * t.rays as f64 / selected as f64
        } else {
            0.0
        };
        let flux = match &detector {
            Some(_) => format!(
                ", {:.6e} W = {:.2}% of the detector's flux",
                t.detector_w,
                if det_total > 0.0 {
                    100.0 * t.detector_w / det_total
                } else {
                    0.0
                }
            ),
            None => String::new(),
        };
        outln!(
            "{:>3}. {} rays ({share:.2}%){flux}, {} vertices",
            i + 1,
            t.rays,
            steps.len()
        );
        outln!("     {}", criterion_of(steps));
    }
    Ok(())
}
