//! `raymap detector`: a detector's grid, totals and regions, from the accumulated results or
//! from the saved hits of selected rays; printed, or written as PNG, CSV or Parquet.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use anyhow::{Context, Result};
use raymap_format::detector::{DetectorGrid, Region, detector_grid};
use raymap_sql::datafusion::arrow::array::{ArrayRef, Float64Array, RecordBatch, UInt16Array};

use crate::outln;
use crate::query::{OpenArgs, open};

#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum GridFormat {
    Text,
    Csv,
    Json,
}

#[derive(Debug)]
pub struct DetectorArgs<'a> {
    pub map: &'a Path,
    pub name: &'a str,
    pub format: GridFormat,
    pub outputs: &'a [PathBuf],
    pub regions: &'a [String],
    pub criterion: Option<&'a str>,
    pub open: OpenArgs,
}

fn csv(g: &DetectorGrid) -> String {
    let mut out =
        String::from("cell_x,cell_y,u_center,v_center,irradiance_w_m2,flux_w,std_error_w\n");
    let e = g.irradiance();
    let [nx, ny] = g.resolution.map(usize::from);
    for y in 0..ny {
        for x in 0..nx {
            let i = y * nx + x;
            out.push_str(&format!(
                "{x},{y},{},{},{},{},{}\n",
                (x as f64 + 0.5) / nx as f64,
                (y as f64 + 0.5) / ny as f64,
                e[i],
                g.flux_w[i],
                g.std_error_w[i]
            ));
        }
    }
    out
}

/// The grid as one record batch, the same columns as the CSV.
fn grid_batch(g: &DetectorGrid) -> Result<RecordBatch> {
    let [nx, ny] = g.resolution.map(usize::from);
    let cells = nx * ny;
    let xs: Vec<u16> = (0..cells).map(|i| (i % nx) as u16).collect();
    let ys: Vec<u16> = (0..cells).map(|i| (i / nx) as u16).collect();
    let centre = |v: &[u16], n: usize| -> Vec<f64> {
        v.iter().map(|&c| (f64::from(c) + 0.5) / n as f64).collect()
    };
    let columns: Vec<(&str, ArrayRef)> = vec![
        ("cell_x", Arc::new(UInt16Array::from(xs.clone()))),
        ("cell_y", Arc::new(UInt16Array::from(ys.clone()))),
        ("u_center", Arc::new(Float64Array::from(centre(&xs, nx)))),
        ("v_center", Arc::new(Float64Array::from(centre(&ys, ny)))),
        (
            "irradiance_w_m2",
            Arc::new(Float64Array::from(g.irradiance())),
        ),
        ("flux_w", Arc::new(Float64Array::from(g.flux_w.clone()))),
        (
            "std_error_w",
            Arc::new(Float64Array::from(g.std_error_w.clone())),
        ),
    ];
    Ok(RecordBatch::try_from_iter(columns)?)
}

/// Write `path` through a temporary file beside it, renamed when complete.
fn write_atomic(path: &Path, write: impl FnOnce(std::fs::File) -> Result<()>) -> Result<()> {
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("out");
    let tmp = path.with_file_name(format!(".{name}.tmp"));
    let file =
        std::fs::File::create(&tmp).with_context(|| format!("creating {}", tmp.display()))?;
    if let Err(e) = write(file) {
        let _ = std::fs::remove_file(&tmp);
        return Err(e.context(format!("writing {}", path.display())));
    }
    std::fs::rename(&tmp, path).with_context(|| format!("writing {}", path.display()))
}

pub fn detector(a: DetectorArgs<'_>) -> Result<()> {
    for path in a.outputs {
        match path.extension().and_then(|e| e.to_str()) {
            Some("png" | "csv" | "parquet") => {}
            _ => anyhow::bail!(
                "{}: the grid is written as .png (image), .csv or .parquet (numbers); name the file so",
                path.display()
            ),
        }
    }
    let regions = a
        .regions
        .iter()
        .map(|r| Region::parse(r))
        .collect::<Result<Vec<_>, _>>()?;
    let g = match a.criterion {
        Some(c) => raymap_sql::detector::selected_grid(&open(a.map, a.open)?, a.name, c)?,
        None => {
            let map = raymap_format::RayMap::open(a.map)?;
            for (later, earlier) in map.manifest().runs_sharing_a_seed() {
                eprintln!(
                    "warning: runs {earlier} and {later} have the same seed, so run {later} repeats histories of run {earlier}: the standard errors below treat them as independent and are too small"
                );
            }
            detector_grid(&map, a.name)?
        }
    };
    for path in a.outputs {
        match path.extension().and_then(|e| e.to_str()) {
            Some("png") => write_atomic(path, |f| {
                Ok(raymap_view::detector_image(&g, &regions)
                    .write_png(std::io::BufWriter::new(f))?)
            })?,
            Some("csv") => write_atomic(path, |mut f| {
                use std::io::Write as _;
                Ok(f.write_all(csv(&g).as_bytes())?)
            })?,
            _ => write_atomic(path, |f| {
                let batch = grid_batch(&g)?;
                let mut w = parquet::arrow::ArrowWriter::try_new(f, batch.schema(), None)?;
                w.write(&batch)?;
                w.close()?;
                Ok(())
            })?,
        }
    }
    let t = g.totals();
    match a.format {
        GridFormat::Text => {
            outln!(
                "detector {} ({}x{} cells, {} x {} mm), {} rays traced{}",
                g.detector,
                g.resolution[0],
                g.resolution[1],
                g.size_mm[0],
                g.size_mm[1],
                g.rays_traced,
                a.criterion.map_or(String::new(), |c| format!(
                    ", light of the saved rays where {c}"
                ))
            );
            outln!(
                "flux {:.6e} W +- {:.2e} (1 sigma)",
                t.flux_w,
                t.flux_std_error_w
            );
            outln!(
                "irradiance W/m^2: peak {:.6e}, mean {:.6e}, min {:.6e}",
                t.peak_irradiance_w_m2,
                t.mean_irradiance_w_m2,
                t.min_irradiance_w_m2
            );
            outln!(
                "uniformity: min/max {:.4}, min/mean {:.4}",
                t.uniformity_min_max,
                t.uniformity_min_mean
            );
            for (text, r) in a.regions.iter().zip(&regions) {
                let (f, share) = g.region_flux(r);
                outln!(
                    "region {text}: {f:.6e} W, {:.2}% of the detector's flux",
                    100.0 * share
                );
            }
        }
        GridFormat::Csv => outln!("{}", csv(&g).trim_end()),
        GridFormat::Json => {
            let named: Vec<(&str, Region)> = a
                .regions
                .iter()
                .map(String::as_str)
                .zip(regions.iter().copied())
                .collect();
            outln!(
                "{}",
                serde_json::to_string_pretty(&g.to_json(a.criterion, &named))?
            );
        }
    }
    Ok(())
}
