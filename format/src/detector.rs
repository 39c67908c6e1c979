//! Detector results of a map, combined over its runs: the irradiance grid with standard
//! errors and the totals an engineer reads first (flux, peak, mean, uniformity).

use arrow_array::cast::AsArray;
use arrow_array::types::{Float64Type, UInt16Type, UInt32Type};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::reader::RayMap;

/// One detector's grid, all channels summed, combined over the finished runs.
#[derive(Debug, Clone, Serialize)]
pub struct DetectorGrid {
    pub detector: String,
    pub resolution: [u16; 2],
    /// Width and height, mm.
    pub size_mm: [f64; 2],
    /// Rays traced by the runs combined.
    pub rays_traced: u64,
    /// Per cell, row-major (`cell_y * nx + cell_x`): flux (W) and its standard error (W).
    pub flux_w: Vec<f64>,
    pub std_error_w: Vec<f64>,
    /// Standard error of the detector's total flux (cells are not independent: a ray lands
    /// in one cell or another, so this is not the sum of the cells' variances).
    pub total_std_error_w: f64,
}

/// Totals of a grid.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct DetectorTotals {
    pub flux_w: f64,
    pub flux_std_error_w: f64,
    pub peak_irradiance_w_m2: f64,
    pub mean_irradiance_w_m2: f64,
    pub min_irradiance_w_m2: f64,
    /// min / max irradiance over the cells (1: perfectly uniform).
    pub uniformity_min_max: f64,
    /// min / mean irradiance over the cells.
    pub uniformity_min_mean: f64,
}

impl DetectorGrid {
    /// Area of one cell, m^2.
    pub fn cell_area_m2(&self) -> f64 {
        self.size_mm[0] * self.size_mm[1] * 1e-6
            / (f64::from(self.resolution[0]) * f64::from(self.resolution[1]))
    }

    /// Irradiance of each cell, W/m^2.
    pub fn irradiance(&self) -> Vec<f64> {
        let a = self.cell_area_m2();
        self.flux_w.iter().map(|f| f / a).collect()
    }

    pub fn totals(&self) -> DetectorTotals {
        let e = self.irradiance();
        let flux: f64 = self.flux_w.iter().sum();
        let peak = e.iter().copied().fold(0.0, f64::max);
        let min = e.iter().copied().fold(f64::INFINITY, f64::min);
        let mean = if e.is_empty() {
            0.0
        } else {
            e.iter().sum::<f64>() / e.len() as f64
        };
        DetectorTotals {
            flux_w: flux,
            flux_std_error_w: self.total_std_error_w,
            peak_irradiance_w_m2: peak,
            mean_irradiance_w_m2: mean,
            min_irradiance_w_m2: if min.is_finite() { min } else { 0.0 },
            uniformity_min_max: if peak > 0.0 { min / peak } else { 0.0 },
            uniformity_min_mean: if mean > 0.0 { min / mean } else { 0.0 },
        }
    }
}

/// The finished runs and their traced ray counts.
type FinishedRuns = Vec<(u32, u64)>;

/// Per run: the flux and second moment of each cell, summed over channels.
type RunSums = std::collections::BTreeMap<u32, (Vec<f64>, Vec<f64>)>;

/// An empty grid of the detector named `name` (error: the names there are), its id, and
/// the finished runs with their traced ray counts.
fn empty_grid(map: &RayMap, name: &str) -> Result<(usize, DetectorGrid, FinishedRuns)> {
    let dict = &map.manifest().scene;
    let Some(id) = dict.detectors.iter().position(|d| d.name == name) else {
        let names: Vec<&str> = dict.detectors.iter().map(|d| d.name.as_str()).collect();
        return Err(Error::InvalidInput {
            detail: format!(
                "no detector `{name}` in {} (detectors: {})",
                map.root().display(),
                if names.is_empty() {
                    "none".to_string()
                } else {
                    names.join(", ")
                }
            ),
        });
    };
    let d = &dict.detectors[id];
    let len = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let [nx, ny] = d.resolution;
    let cells = usize::from(nx) * usize::from(ny);
    let runs: Vec<(u32, u64)> = map
        .manifest()
        .runs
        .iter()
        .filter(|r| r.complete)
        .map(|r| (r.run, r.rays_traced.unwrap_or(0)))
        .collect();
    let total: u64 = runs.iter().map(|r| r.1).sum();
    let grid = DetectorGrid {
        detector: d.name.clone(),
        resolution: d.resolution,
        size_mm: [len(d.u_axis), len(d.v_axis)],
        rays_traced: total,
        flux_w: vec![0.0; cells],
        std_error_w: vec![0.0; cells],
        total_std_error_w: 0.0,
    };
    Ok((id, grid, runs))
}

/// Combine per-run sums into the grid: run r's estimate weighted by `a_r` (its share of the
/// traced rays), its variance `a_r^2 (sq - flux^2 / n_r)` over its `n_r` sampled rays.
fn combine(grid: &mut DetectorGrid, per_run: RunSums, weight: impl Fn(u32) -> Option<(f64, u64)>) {
    let cells = grid.flux_w.len();
    let mut total_var = 0.0;
    let mut var = vec![0.0; cells];
    for (run, (flux, sq)) in per_run {
        let Some((a, n)) = weight(run) else {
            continue;
        };
        if n == 0 {
            continue;
        }
        let n = n as f64;
        let (f, m2) = (flux.iter().sum::<f64>(), sq.iter().sum::<f64>());
        total_var += a * a * (m2 - f * f / n).max(0.0);
        for c in 0..cells {
            grid.flux_w[c] += a * flux[c];
            var[c] += a * a * (sq[c] - flux[c] * flux[c] / n).max(0.0);
        }
    }
    grid.std_error_w = var.iter().map(|v| v.sqrt()).collect();
    grid.total_std_error_w = total_var.sqrt();
}

/// The grid of the detector named `name`, combined over every finished run: each run's flux
/// estimate is weighted by its share of the traced rays, and so is its variance
/// (`flux_sq - flux^2 / N` per run, the sample variance of the sum of hit weights).
pub fn detector_grid(map: &RayMap, name: &str) -> Result<DetectorGrid> {
    let (id, mut grid, runs) = empty_grid(map, name)?;
    let total: u64 = runs.iter().map(|r| r.1).sum();
    let nx = usize::from(grid.resolution[0]);
    let cells = grid.flux_w.len();
    // Per run and cell: the flux and `flux_sq` summed over channels. `flux_sq` holds
    // sum_i w_i^2 c_ik, so its channel sum is the second moment sum_i w_i^2 of the cell's
    // total exactly (the colours c_i sum to 1).
    let mut per_run = RunSums::new();
    for batch in map.detector_results()? {
        let run = batch.column(0).as_primitive::<UInt32Type>();
        let det = batch.column(1).as_primitive::<UInt16Type>();
        let cx = batch.column(2).as_primitive::<UInt16Type>();
        let cy = batch.column(3).as_primitive::<UInt16Type>();
        let flux = batch.column(5).as_primitive::<Float64Type>();
        let flux_sq = batch.column(6).as_primitive::<Float64Type>();
        for i in 0..batch.num_rows() {
            if usize::from(det.value(i)) != id {
                continue;
            }
            let c = usize::from(cy.value(i)) * nx + usize::from(cx.value(i));
            if c >= cells {
                return Err(Error::Corrupt {
                    path: map.root().join(crate::files::DETECTOR_RESULTS_DIR),
                    detail: format!(
                        "cell ({}, {}) outside detector `{name}`",
                        cx.value(i),
                        cy.value(i)
                    ),
                });
            }
            let e = per_run
                .entry(run.value(i))
                .or_insert_with(|| (vec![0.0; cells], vec![0.0; cells]));
            e.0[c] += flux.value(i);
            e.1[c] += flux_sq.value(i);
        }
    }
    combine(&mut grid, per_run, |run| {
        let &(_, n) = runs.iter().find(|r| r.0 == run)?;
        (total > 0).then(|| (n as f64 / total as f64, n))
    });
    Ok(grid)
}

/// A detector's grid from the saved hits of chosen rays (`raymap detector --where`): what
/// part of the image comes from the selected light paths, on the same scale as
/// [`detector_grid`]. Each finished run's saved rays are the first `S` of its `N` traced
/// rays, an unbiased sample, so their hits are scaled by `rays_requested / S` (the weights
/// carry `P / rays_requested`) and the runs combined as in [`detector_grid`]; the variance
/// is that of a sum over `S` rays. With every saved ray selected and every ray saved, the
/// result equals the accumulated grid (up to the hits' f32 flux).
#[derive(Debug, Clone)]
pub struct SelectedGrid {
    id: u16,
    grid: DetectorGrid,
    sample: SavedSample,
    per_run: RunSums,
}

/// A finished run's saved rays as a sample of its traced rays.
#[derive(Debug, Clone, Copy)]
struct SampledRun {
    run: u32,
    /// Its saved ray ids: `first..end`.
    first: u64,
    end: u64,
    /// `rays_requested / saved`: a saved hit's weight (`P / rays_requested`) times this is the
    /// run's estimate from its saved rays.
    per_saved: f64,
    saved: u64,
    /// The run's share of every finished run's traced rays (how runs combine).
    share: f64,
}

/// The saved rays of a map's finished runs as an unbiased sample of every traced ray: each
/// run saves its first `S` of `N` rays. What `detector --where` and `raymap paths` scale saved
/// hits by, so that their fluxes are on the accumulated grid's scale.
#[derive(Debug, Clone)]
pub struct SavedSample {
    runs: Vec<SampledRun>,
}

impl SavedSample {
    pub fn new(manifest: &crate::Manifest) -> SavedSample {
        let finished = || manifest.runs.iter().filter(|r| r.complete);
        let total: u64 = finished().map(|r| r.rays_traced.unwrap_or(0)).sum();
        let runs = finished()
            .map(|r| {
                let traced = r.rays_traced.unwrap_or(0);
                let saved = r.save_limit.min(traced);
                SampledRun {
                    run: r.run,
                    first: r.first_ray_id,
                    end: r.first_ray_id + saved,
                    per_saved: if saved > 0 {
                        r.rays_requested as f64 / saved as f64
                    } else {
                        0.0
                    },
                    saved,
                    share: if total > 0 {
                        traced as f64 / total as f64
                    } else {
                        0.0
                    },
                }
            })
            .collect();
        SavedSample { runs }
    }

    fn run_of(&self, ray_id: u64) -> Option<&SampledRun> {
        self.runs
            .iter()
            .find(|r| r.first <= ray_id && ray_id < r.end)
    }

    /// The factor that turns a saved hit's flux on ray `ray_id` into its part of the estimate
    /// over every traced ray of every finished run; 0 for rays outside them.
    pub fn weight(&self, ray_id: u64) -> f64 {
        self.run_of(ray_id).map_or(0.0, |r| r.share * r.per_saved)
    }
}

/// A selection's total flux onto one detector, from sums of its saved hits' flux and
/// squares (per ray, or per path of the path index), on the scale of [`SelectedGrid`]'s
/// totals: the same estimate over every traced ray, with its standard error.
#[derive(Debug, Clone)]
pub struct SelectedTotal {
    sample: SavedSample,
    /// Per run: scaled sums of `w` and `w^2`.
    per_run: std::collections::BTreeMap<u32, (f64, f64)>,
}

impl SelectedTotal {
    pub fn new(manifest: &crate::Manifest) -> SelectedTotal {
        SelectedTotal {
            sample: SavedSample::new(manifest),
            per_run: Default::default(),
        }
    }

    /// Add the sums over some saved hits (of `w` and of `w^2`) of rays of the run that ray
    /// `ray_id` belongs to; hits of rays outside finished runs are left out, as
    /// [`SelectedGrid::add`] leaves them.
    pub fn add(&mut self, ray_id: u64, flux: f64, flux_sq: f64) {
        let Some(r) = self.sample.run_of(ray_id) else {
            return;
        };
        let e = self.per_run.entry(r.run).or_default();
        e.0 += r.per_saved * flux;
        e.1 += r.per_saved * r.per_saved * flux_sq;
    }

    /// The total (W) and its standard error (W), combined over the runs as
    /// [`SelectedGrid::finish`] combines them.
    pub fn finish(&self) -> (f64, f64) {
        let (mut total, mut var) = (0.0, 0.0);
        for (run, &(f, m2)) in &self.per_run {
            let Some(r) = self.sample.runs.iter().find(|r| r.run == *run) else {
                continue;
            };
            if r.share <= 0.0 || r.saved == 0 {
                continue;
            }
            total += r.share * f;
            var += r.share * r.share * (m2 - f * f / r.saved as f64).max(0.0);
        }
        (total, var.sqrt())
    }
}

impl SelectedGrid {
    pub fn new(map: &RayMap, name: &str) -> Result<SelectedGrid> {
        let (id, grid, _) = empty_grid(map, name)?;
        Ok(SelectedGrid {
            id: u16::try_from(id).unwrap_or(u16::MAX),
            grid,
            sample: SavedSample::new(map.manifest()),
            per_run: RunSums::new(),
        })
    }

    /// The detector's id in the map's dictionary.
    pub fn detector_id(&self) -> u16 {
        self.id
    }

    /// Add one saved hit of a selected ray on this detector. Hits of rays outside finished
    /// runs are left out, as the accumulated results leave those runs out.
    pub fn add(&mut self, ray_id: u64, cell: [u16; 2], flux: f32) -> Result<()> {
        let Some(&SampledRun {
            run,
            per_saved: scale,
            ..
        }) = self.sample.run_of(ray_id)
        else {
            return Ok(());
        };
        let [nx, ny] = self.grid.resolution;
        if cell[0] >= nx || cell[1] >= ny {
            return Err(Error::invalid(format!(
                "hit of ray {ray_id} in cell ({}, {}) outside detector `{}`",
                cell[0], cell[1], self.grid.detector
            )));
        }
        let cells = self.grid.flux_w.len();
        let c = usize::from(cell[1]) * usize::from(nx) + usize::from(cell[0]);
        let e = self
            .per_run
            .entry(run)
            .or_insert_with(|| (vec![0.0; cells], vec![0.0; cells]));
        let w = scale * f64::from(flux);
        e.0[c] += w;
        e.1[c] += w * w;
        Ok(())
    }

    pub fn finish(mut self) -> DetectorGrid {
        let sample = &self.sample;
        combine(&mut self.grid, std::mem::take(&mut self.per_run), |run| {
            let r = sample.runs.iter().find(|r| r.run == run)?;
            (r.share > 0.0).then_some((r.share, r.saved))
        });
        self.grid
    }
}

/// A region of a detector in its relative coordinates (u, v in [0, 1]): the syntax that
/// `raymap detector --region` takes and that criteria will take for detector regions.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Region {
    /// `rect(u0, v0, u1, v1)`: corners.
    Rect { u0: f64, v0: f64, u1: f64, v1: f64 },
    /// `ellipse(cu, cv, ru, rv)`: centre and radii.
    Ellipse { cu: f64, cv: f64, ru: f64, rv: f64 },
}

impl Region {
    /// Parse `rect(u0, v0, u1, v1)` or `ellipse(cu, cv, ru, rv)`. Errors give the 1-based
    /// column of the problem.
    pub fn parse(text: &str) -> Result<Region> {
        let bad = |col: usize, msg: &str| Error::InvalidInput {
            detail: format!("region `{text}`, column {col}: {msg}"),
        };
        let t = text.trim_start();
        let lead = text.len() - t.len();
        let open = t.find('(').ok_or_else(|| {
            bad(
                lead + 1,
                "expected `rect(u0, v0, u1, v1)` or `ellipse(cu, cv, ru, rv)`",
            )
        })?;
        let name = t[..open].trim();
        if !t.trim_end().ends_with(')') {
            return Err(bad(text.trim_end().len() + 1, "missing `)`"));
        }
        let inner = &t[open + 1..t.trim_end().len() - 1];
        let mut nums = Vec::new();
        let mut col = lead + open + 2;
        for part in inner.split(',') {
            let v: f64 = part.trim().parse().map_err(|_| {
                bad(
                    col + part.len() - part.trim_start().len(),
                    &format!("`{}` is not a number", part.trim()),
                )
            })?;
            if !v.is_finite() {
                return Err(bad(col, "numbers must be finite"));
            }
            nums.push(v);
            col += part.len() + 1;
        }
        if nums.len() != 4 {
            return Err(bad(
                lead + open + 2,
                &format!("{} numbers given, 4 expected", nums.len()),
            ));
        }
        match name {
            "rect" => {
                let (u0, u1) = (nums[0].min(nums[2]), nums[0].max(nums[2]));
                let (v0, v1) = (nums[1].min(nums[3]), nums[1].max(nums[3]));
                Ok(Region::Rect { u0, v0, u1, v1 })
            }
            "ellipse" => {
                if nums[2] <= 0.0 || nums[3] <= 0.0 {
                    return Err(bad(lead + open + 2, "ellipse radii must be positive"));
                }
                Ok(Region::Ellipse {
                    cu: nums[0],
                    cv: nums[1],
                    ru: nums[2],
                    rv: nums[3],
                })
            }
            other => Err(bad(
                lead + 1,
                &format!("unknown region `{other}`; use `rect` or `ellipse`"),
            )),
        }
    }

    /// Why the region is not usable (for regions that come from JSON, not from [`Region::parse`]).
    pub fn problem(&self) -> Option<&'static str> {
        let nums = match *self {
            Region::Rect { u0, v0, u1, v1 } => [u0, v0, u1, v1],
            Region::Ellipse { cu, cv, ru, rv } => [cu, cv, ru, rv],
        };
        if nums.iter().any(|x| !x.is_finite()) {
            return Some("numbers must be finite");
        }
        match *self {
            Region::Rect { u0, v0, u1, v1 } if u0 > u1 || v0 > v1 => {
                Some("a rect needs u0 <= u1 and v0 <= v1")
            }
            Region::Ellipse { ru, rv, .. } if ru <= 0.0 || rv <= 0.0 => {
                Some("ellipse radii must be positive")
            }
            _ => None,
        }
    }

    /// Whether the relative point (u, v) is inside.
    pub fn contains(&self, u: f64, v: f64) -> bool {
        match *self {
            Region::Rect { u0, v0, u1, v1 } => (u0..=u1).contains(&u) && (v0..=v1).contains(&v),
            Region::Ellipse { cu, cv, ru, rv } => {
                ((u - cu) / ru).powi(2) + ((v - cv) / rv).powi(2) <= 1.0
            }
        }
    }
}

impl DetectorGrid {
    /// The grid as `raymap detector --format json` prints it (and the server answers): the
    /// criterion it is of (`None`: all rays), totals, each region's flux and share, the grid
    /// and its irradiance.
    pub fn to_json(
        &self,
        criterion: Option<&str>,
        regions: &[(&str, Region)],
    ) -> serde_json::Value {
        serde_json::json!({
            "where": criterion,
            "totals": self.totals(),
            "regions": regions.iter().map(|(text, r)| {
                let (f, share) = self.region_flux(r);
                serde_json::json!({ "region": text, "shape": r, "flux_w": f, "share": share })
            }).collect::<Vec<_>>(),
            "grid": self,
            "irradiance_w_m2": self.irradiance(),
        })
    }
}

/// Sub-cells per cell side used to split cells cut by a region's edge.
pub const REGION_SUBSAMPLES: usize = 16;

impl DetectorGrid {
    /// Flux (W) inside `region` and its share of the detector's flux. Cells cut by the edge
    /// contribute the fraction of their area inside (estimated on a 16 x 16 sub-grid; flux is
    /// taken as uniform within a cell).
    pub fn region_flux(&self, region: &Region) -> (f64, f64) {
        let [nx, ny] = self.resolution.map(usize::from);
        let n = REGION_SUBSAMPLES;
        let mut inside = 0.0;
        for cy in 0..ny {
            for cx in 0..nx {
                let f = self.flux_w[cy * nx + cx];
                if f == 0.0 {
                    continue;
                }
                let mut k = 0;
                for a in 0..n {
                    for b in 0..n {
                        let u = (cx as f64 + (a as f64 + 0.5) / n as f64) / nx as f64;
                        let v = (cy as f64 + (b as f64 + 0.5) / n as f64) / ny as f64;
                        k += usize::from(region.contains(u, v));
                    }
                }
                inside += f * k as f64 / (n * n) as f64;
            }
        }
        let total: f64 = self.flux_w.iter().sum();
        (inside, if total > 0.0 { inside / total } else { 0.0 })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regions_parse_and_errors_point_at_the_column() {
        assert_eq!(
            Region::parse("rect(0.1, 0.2, 0.5, 0.6)").expect("rect"),
            Region::Rect {
                u0: 0.1,
                v0: 0.2,
                u1: 0.5,
                v1: 0.6
            }
        );
        assert_eq!(
            Region::parse(" ellipse(0.5,0.5,0.1,0.2) ").expect("e"),
            Region::Ellipse {
                cu: 0.5,
                cv: 0.5,
                ru: 0.1,
                rv: 0.2
            }
        );
        let e = Region::parse("rect(0.1, x, 0.5, 0.6)")
            .expect_err("x")
            .to_string();
        assert!(
            e.contains("column 11") && e.contains("`x` is not a number"),
            "{e}"
        );
        let e = Region::parse("circle(0.5, 0.5, 0.1, 0.1)")
            .expect_err("name")
            .to_string();
        assert!(e.contains("unknown region `circle`"), "{e}");
        assert!(
            Region::parse("rect(0, 0, 1)")
                .expect_err("3")
                .to_string()
                .contains("3 numbers given")
        );
        assert!(Region::parse("ellipse(0.5, 0.5, 0, 0.1)").is_err());
    }

    #[test]
    fn region_flux_of_a_uniform_grid_is_its_area_share() {
        let grid = DetectorGrid {
            detector: "d".into(),
            resolution: [10, 10],
            size_mm: [1.0, 1.0],
            rays_traced: 1,
            flux_w: vec![1.0; 100],
            std_error_w: vec![0.0; 100],
            total_std_error_w: 0.0,
        };
        let (f, share) = grid.region_flux(&Region::Rect {
            u0: 0.0,
            v0: 0.0,
            u1: 0.5,
            v1: 1.0,
        });
        assert!((f - 50.0).abs() < 1e-9 && (share - 0.5).abs() < 1e-12);
        // A circle of radius 0.25: area pi/16, to the sub-grid's resolution.
        let (_, share) = grid.region_flux(&Region::Ellipse {
            cu: 0.5,
            cv: 0.5,
            ru: 0.25,
            rv: 0.25,
        });
        assert!(
            (share - std::f64::consts::PI / 16.0).abs() < 2e-3,
            "{share}"
        );
    }
}
