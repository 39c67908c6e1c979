//! What the engineer looks at: a detector's irradiance as a false-colour PNG with a colour bar
//! in W/m^2 ([`detector_image`]), and selected trajectories with the scene's geometry as a
//! picture ([`picture`]: PNG or SVG), as glTF ([`gltf`]) or as a decoded Parquet table
//! ([`table`]). Text is drawn in an embedded DejaVu Sans (`view/fonts/`), so no system fonts are
//! needed and a picture's pixels depend on its inputs alone.

pub mod colour;
pub mod export;
mod font;
pub mod gltf;
pub mod paint;
pub mod picture;
pub mod rows;
pub mod scene;
pub mod table;
pub mod trajectories;

pub use paint::{ColourBy, Painter};
pub use picture::{Canvas, Geometry, Picture, PictureOptions, Raster, Svg, View};
pub use scene::SceneGeometry;

use std::io::Write;

use raymap_format::detector::{DetectorGrid, Region};

/// Errors of the view crate.
#[derive(Debug)]
pub enum Error {
    /// Encoding or writing an output failed.
    Output(String),
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Error::Output(m) => write!(f, "{m}"),
        }
    }
}

impl std::error::Error for Error {}

/// An RGB image.
#[derive(Debug, Clone)]
pub struct Image {
    pub width: usize,
    pub height: usize,
    pub rgb: Vec<u8>,
}

impl Image {
    fn new(width: usize, height: usize, background: [u8; 3]) -> Self {
        Image {
            width,
            height,
            rgb: background
                .iter()
                .copied()
                .cycle()
                .take(width * height * 3)
                .collect(),
        }
    }

    fn set(&mut self, x: usize, y: usize, c: [u8; 3]) {
        if x < self.width && y < self.height {
            let i = (y * self.width + x) * 3;
            self.rgb[i..i + 3].copy_from_slice(&c);
        }
    }

    fn rect(&mut self, x: usize, y: usize, w: usize, h: usize, c: [u8; 3]) {
        for yy in y..y + h {
            for xx in x..x + w {
                self.set(xx, yy, c);
            }
        }
    }

    /// `s` with the top of its line at `(x, y)`, `size` pixels high, blended by coverage.
    fn text(&mut self, x: usize, y: usize, s: &str, size: f32, c: [u8; 3]) {
        font::draw(s, x as f32, y as f32, size, |px, py, coverage| {
            let (Ok(px), Ok(py)) = (usize::try_from(px), usize::try_from(py)) else {
                return;
            };
            if px < self.width && py < self.height {
                let i = (py * self.width + px) * 3;
                for (v, c) in self.rgb[i..i + 3].iter_mut().zip(c) {
                    let old = f32::from(*v);
                    *v = (old + (f32::from(c) - old) * coverage).round() as u8;
                }
            }
        });
    }

    /// Encode as PNG into `out`.
    pub fn write_png(&self, out: impl Write) -> Result<(), Error> {
        let mut enc = png::Encoder::new(out, self.width as u32, self.height as u32);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let mut w = enc
            .write_header()
            .map_err(|e| Error::Output(e.to_string()))?;
        w.write_image_data(&self.rgb)
            .map_err(|e| Error::Output(e.to_string()))
    }
}

/// The "inferno" colour map (matplotlib), sampled at nine points and interpolated.
pub fn inferno(t: f64) -> [u8; 3] {
    const P: [[f64; 3]; 9] = [
        [0.0, 0.0, 4.0],
        [31.0, 12.0, 72.0],
        [85.0, 15.0, 109.0],
        [136.0, 34.0, 106.0],
        [186.0, 54.0, 85.0],
        [227.0, 89.0, 51.0],
        [249.0, 140.0, 10.0],
        [249.0, 201.0, 50.0],
        [252.0, 255.0, 164.0],
    ];
    let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) } * 8.0;
    let i = (t.floor() as usize).min(7);
    let f = t - i as f64;
    [0, 1, 2].map(|k| (P[i][k] + f * (P[i + 1][k] - P[i][k])).round() as u8)
}

/// The height of a detector image's labels and title, in pixels (a line, ascent to descent).
const LABEL: f32 = 12.0;
const TITLE: f32 = 20.0;

/// The detector's irradiance as a false-colour image: cell (0, 0) at the bottom left (v up),
/// a colour bar from 0 to the peak on the right, labelled in W/m^2, the title, and the
/// outlines of `regions` (in cyan).
pub fn detector_image(grid: &DetectorGrid, regions: &[Region]) -> Image {
    let [nx, ny] = grid.resolution.map(usize::from);
    let scale = (480 / nx.max(ny)).max(1);
    let (pw, ph) = (nx * scale, ny * scale);
    let (margin, bar_w, label_w) = (16, 20, 90);
    let width = margin + pw + margin + bar_w + 8 + label_w;
    let height = margin * 2 + 20 + ph.max(120);
    let mut img = Image::new(width, height, [255, 255, 255]);
    let e = grid.irradiance();
    let peak = e.iter().copied().fold(0.0, f64::max);
    let top = margin + 20;
    for cy in 0..ny {
        for cx in 0..nx {
            let c = inferno(if peak > 0.0 {
                e[cy * nx + cx] / peak
            } else {
                0.0
            });
            // v grows upwards on the image.
            img.rect(
                margin + cx * scale,
                top + (ny - 1 - cy) * scale,
                scale,
                scale,
                c,
            );
        }
    }
    // Region outlines, sampled densely along their edges.
    let to_px = |u: f64, v: f64| {
        (
            margin as f64 + u * pw as f64,
            top as f64 + (1.0 - v) * ph as f64,
        )
    };
    for r in regions {
        let steps = 4 * (pw + ph);
        for i in 0..steps {
            let s = i as f64 / steps as f64;
            let (u, v) = match *r {
                Region::Rect { u0, v0, u1, v1 } => {
                    let p = 4.0 * s;
                    match p as usize {
                        0 => (u0 + (u1 - u0) * p, v0),
                        1 => (u1, v0 + (v1 - v0) * (p - 1.0)),
                        2 => (u1 - (u1 - u0) * (p - 2.0), v1),
                        _ => (u0, v1 - (v1 - v0) * (p - 3.0)),
                    }
                }
                Region::Ellipse { cu, cv, ru, rv } => {
                    let a = 2.0 * std::f64::consts::PI * s;
                    (cu + ru * a.cos(), cv + rv * a.sin())
                }
            };
            if (0.0..=1.0).contains(&u) && (0.0..=1.0).contains(&v) {
                let (x, y) = to_px(u, v);
                img.rect(x as usize, y as usize, 2, 2, [0, 230, 255]);
            }
        }
    }
    let bx = margin + pw + margin;
    let bar_h = ph.max(120);
    for y in 0..bar_h {
        let c = inferno(1.0 - y as f64 / (bar_h - 1).max(1) as f64);
        img.rect(bx, top + y, bar_w, 1, c);
    }
    let lx = bx + bar_w + 6;
    img.text(lx, top, &format!("{peak:.3e}"), LABEL, [0, 0, 0]);
    img.text(
        lx,
        top + bar_h / 2 - 6,
        &format!("{:.3e}", peak / 2.0),
        LABEL,
        [0, 0, 0],
    );
    img.text(lx, top + bar_h - 12, "0", LABEL, [0, 0, 0]);
    img.text(lx, top + 14, "W/m²", LABEL, [0, 0, 0]);
    let t = grid.totals();
    let title = format!("{}  {:.4e} W", grid.detector, t.flux_w);
    img.text(margin, margin / 2 - 4, &title, TITLE, [0, 0, 0]);
    img
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colour_map_ends_and_monotone_brightness() {
        assert_eq!(inferno(0.0), [0, 0, 4]);
        assert_eq!(inferno(1.0), [252, 255, 164]);
        let lum = |c: [u8; 3]| {
            0.2126 * f64::from(c[0]) + 0.7152 * f64::from(c[1]) + 0.0722 * f64::from(c[2])
        };
        let mut last = -1.0;
        for i in 0..=100 {
            let l = lum(inferno(i as f64 / 100.0));
            assert!(l >= last - 1e-9, "brightness falls at {i}");
            last = l;
        }
    }

    #[test]
    fn image_shows_the_brightest_cell_brightest_and_encodes() {
        let grid = DetectorGrid {
            detector: "d".into(),
            resolution: [4, 2],
            size_mm: [4.0, 2.0],
            rays_traced: 10,
            flux_w: vec![0.0, 1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 8.0],
            std_error_w: vec![0.0; 8],
            total_std_error_w: 0.0,
        };
        let img = detector_image(&grid, &[]);
        let scale = 480 / 4;
        // Cell (3, 1) is the peak: top right of the plot (v up).
        let px = |cx: usize, cy: usize| {
            let (x, y) = (
                16 + cx * scale + scale / 2,
                36 + (1 - cy) * scale + scale / 2,
            );
            let i = (y * img.width + x) * 3;
            [img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]]
        };
        assert_eq!(px(3, 1), inferno(1.0));
        assert_eq!(px(0, 0), inferno(0.0));
        let mut bytes = Vec::new();
        img.write_png(&mut bytes).expect("png");
        assert_eq!(&bytes[1..4], b"PNG");
    }
}
