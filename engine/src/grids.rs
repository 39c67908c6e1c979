//! A run's detector sums while tracing: flux, flux squared and hit counts per cell and
//! channel, per part and for the run, added in part order.

use crate::scene::Scene;

/// Accumulated detector grids: `[detector][cell_y][cell_x][channel]`.
#[derive(Debug, Clone)]
pub struct DetectorGrids {
    pub channels: usize,
    pub grids: Vec<Grid>,
}

/// One detector's sums.
#[derive(Debug, Clone)]
pub struct Grid {
    pub resolution: [u16; 2],
    pub flux: Vec<f64>,
    pub flux_sq: Vec<f64>,
    pub hits: Vec<u64>,
    /// Cells registered on since the last reset (each once, first registration first), and
    /// a flag per cell: a part's grid is added and cleared cell by cell over these alone,
    /// not over the whole grid (40,000 cells x 7 channels on the lens sensor, against a few
    /// thousand cells hit per part).
    touched: Vec<u32>,
    is_touched: Vec<bool>,
}

impl DetectorGrids {
    pub(crate) fn new(scene: &Scene, channels: usize) -> Self {
        let grids = scene
            .detectors
            .iter()
            .map(|d| {
                let n = usize::from(d.resolution[0]) * usize::from(d.resolution[1]) * channels;
                Grid {
                    resolution: d.resolution,
                    flux: vec![0.0; n],
                    flux_sq: vec![0.0; n],
                    hits: vec![0; n],
                    touched: Vec::new(),
                    is_touched: vec![false; n / channels.max(1)],
                }
            })
            .collect();
        DetectorGrids { channels, grids }
    }

    /// Add `other`'s sums. Only its touched cells can be non-zero, and adding the zeros of
    /// the others would change nothing (no sum here is ever -0.0), so the result is the
    /// same as adding every cell.
    pub(crate) fn add(&mut self, other: &DetectorGrids) {
        let ch = self.channels;
        for (a, b) in self.grids.iter_mut().zip(&other.grids) {
            for &cell in &b.touched {
                let base = cell as usize * ch;
                for i in base..base + ch {
                    a.flux[i] += b.flux[i];
                    a.flux_sq[i] += b.flux_sq[i];
                    a.hits[i] += b.hits[i];
                }
            }
        }
    }

    /// Back to all zeros, clearing only the touched cells, for the next part.
    pub(crate) fn reset(&mut self) {
        let ch = self.channels;
        for g in &mut self.grids {
            for &cell in &g.touched {
                let base = cell as usize * ch;
                g.flux[base..base + ch].fill(0.0);
                g.flux_sq[base..base + ch].fill(0.0);
                g.hits[base..base + ch].fill(0);
                g.is_touched[cell as usize] = false;
            }
            g.touched.clear();
        }
    }
}

impl DetectorGrids {
    /// The touched cells, as a shard saves a part's grid (`raymap_format::shard`).
    pub(crate) fn part_cells(&self) -> Vec<raymap_format::shard::PartCell> {
        let ch = self.channels;
        let mut out = Vec::new();
        for (d, g) in self.grids.iter().enumerate() {
            for &cell in &g.touched {
                for k in 0..ch {
                    let i = cell as usize * ch + k;
                    out.push(raymap_format::shard::PartCell {
                        detector: d as u16,
                        cell,
                        channel: k as u16,
                        flux: g.flux[i],
                        flux_sq: g.flux_sq[i],
                        hits: g.hits[i],
                    });
                }
            }
        }
        out
    }
}

impl Grid {
    /// Note that `cell` (`cell_y * nx + cell_x`) is registered on, once per reset.
    pub(crate) fn touch(&mut self, cell: usize) {
        if !self.is_touched[cell] {
            self.is_touched[cell] = true;
            self.touched.push(cell as u32);
        }
    }
}
