//! Pictures of trajectories with the scene: an orthographic view along an axis or a
//! perspective camera, the geometry as outlines or shaded, the rays as anti-aliased lines
//! in their colours, and a legend. Drawn on a [`Canvas`]: a raster (PNG) or SVG.
//!
//! Rays are drawn as they come (nothing is kept per ray), so a picture of millions of rays
//! needs the memory of its pixels only.

use std::collections::HashMap;
use std::io::Write;

use glam::DVec3;

use crate::Error;
use crate::font;
use crate::paint::Painter;
use crate::rows::ChunkRows;
use crate::scene::SceneGeometry;

/// Where the picture looks from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum View {
    /// Orthographic along a world axis (0: x, 1: y, 2: z), from the positive side unless
    /// `negative`. Screen axes: along x, z right and y up; along y, z right and x up; along
    /// z, x right and y up (mirrored for the negative side).
    Axis { axis: usize, negative: bool },
    /// Perspective from `eye` towards `target` (40 degrees vertical field of view).
    Camera { eye: [f64; 3], target: [f64; 3] },
}

impl View {
    /// `x`, `y`, `z`, `-x`, `-y`, `-z`.
    pub fn axis(name: &str) -> Option<View> {
        let (negative, a) = match name.strip_prefix('-') {
            Some(rest) => (true, rest),
            None => (false, name.strip_prefix('+').unwrap_or(name)),
        };
        let axis = match a {
            "x" => 0,
            "y" => 1,
            "z" => 2,
            _ => return None,
        };
        Some(View::Axis { axis, negative })
    }

    fn describe(&self) -> String {
        match self {
            View::Axis { axis, negative } => format!(
                "view along {}{}",
                if *negative { "-" } else { "+" },
                ["x", "y", "z"][*axis]
            ),
            View::Camera { eye, .. } => {
                format!("camera at ({:.0}, {:.0}, {:.0})", eye[0], eye[1], eye[2])
            }
        }
    }
}

/// How the scene's surfaces are drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Geometry {
    /// Edges where faces meet at an angle, and silhouettes.
    #[default]
    Outline,
    /// Semi-transparent shaded surfaces with their outlines.
    Shaded,
    /// Rays only.
    None,
}

/// Picture settings.
#[derive(Debug, Clone)]
pub struct PictureOptions {
    pub view: View,
    pub width: usize,
    pub height: usize,
    pub geometry: Geometry,
    /// Opacity of each ray line (overlapping rays add up).
    pub ray_alpha: f64,
    pub title: String,
}

impl Default for PictureOptions {
    fn default() -> Self {
        PictureOptions {
            view: View::Axis {
                axis: 0,
                negative: false,
            },
            width: 1600,
            height: 900,
            geometry: Geometry::Outline,
            ray_alpha: 0.5,
            title: String::new(),
        }
    }
}

const BACKGROUND: [u8; 3] = [16, 20, 26];
const OUTLINE: [u8; 3] = [170, 180, 195];
const TEXT: [u8; 3] = [235, 235, 235];
/// The height of a picture's legend lines, in pixels (ascent to descent of its font).
const TEXT_SIZE: f64 = 18.0;

/// What a picture is drawn on. Coordinates are pixels, y down.
pub trait Canvas {
    fn polygon(&mut self, points: &[[f64; 2]], colour: [u8; 3], alpha: f64);
    fn line(&mut self, a: [f64; 2], b: [f64; 2], colour: [u8; 3], alpha: f64);
    /// Many lines of one opacity, in order: as many calls of [`Canvas::line`], which a
    /// canvas may draw side by side where the result is the same.
    fn lines(&mut self, lines: &[Line], alpha: f64) {
        for l in lines {
            self.line(l.a, l.b, l.colour, alpha);
        }
    }
    /// Text with its top-left corner at (x, y), 14 pixels high.
    fn text(&mut self, x: f64, y: f64, text: &str, colour: [u8; 3]);
}

/// World to pixels.
#[derive(Debug, Clone, Copy)]
struct Projection {
    right: DVec3,
    up: DVec3,
    forward: DVec3,
    origin: DVec3,
    perspective: bool,
    /// Pixels per scene unit (orthographic) or focal length in pixels (perspective).
    scale: f64,
    centre: [f64; 2],
}

impl Projection {
    fn new(view: View, bounds: (DVec3, DVec3), width: usize, height: usize) -> Projection {
        let centre = [width as f64 / 2.0, height as f64 / 2.0];
        match view {
            View::Axis { axis, negative } => {
                let (mut right, up) = match axis {
                    0 => (DVec3::Z, DVec3::Y),
                    1 => (DVec3::Z, DVec3::X),
                    _ => (DVec3::X, DVec3::Y),
                };
                if negative {
                    right = -right;
                }
                let forward = up.cross(right);
                let (lo, hi) = bounds;
                let size = hi - lo;
                let extent_r = size.dot(right).abs().max(1e-9);
                let extent_u = size.dot(up).abs().max(1e-9);
                let scale = 0.92 * (width as f64 / extent_r).min(height as f64 / extent_u);
                Projection {
                    right,
                    up,
                    forward,
                    origin: (lo + hi) / 2.0,
                    perspective: false,
                    scale,
                    centre,
                }
            }
            View::Camera { eye, target } => {
                let eye = DVec3::from_array(eye);
                let forward = (DVec3::from_array(target) - eye).normalize_or(DVec3::Z);
                let world_up = if forward.y.abs() > 0.99 {
                    DVec3::Z
                } else {
                    DVec3::Y
                };
                let right = forward.cross(world_up).normalize_or(DVec3::X);
                let up = right.cross(forward);
                Projection {
                    right,
                    up,
                    forward,
                    origin: eye,
                    perspective: true,
                    scale: height as f64 / 2.0 / 20f64.to_radians().tan(),
                    centre,
                }
            }
        }
    }

    /// Pixel position and depth; `None` behind a perspective camera.
    fn project(&self, p: DVec3) -> Option<([f64; 2], f64)> {
        let d = p - self.origin;
        let depth = d.dot(self.forward);
        let (x, y) = (d.dot(self.right), d.dot(self.up));
        if self.perspective {
            if depth <= 1e-6 {
                return None;
            }
            let s = self.scale / depth;
            Some(([self.centre[0] + x * s, self.centre[1] - y * s], depth))
        } else {
            Some((
                [
                    self.centre[0] + x * self.scale,
                    self.centre[1] - y * self.scale,
                ],
                depth,
            ))
        }
    }

    /// The direction from the viewer to a point.
    fn view_dir(&self, p: DVec3) -> DVec3 {
        if self.perspective {
            (p - self.origin).normalize_or(self.forward)
        } else {
            self.forward
        }
    }

    /// Clip a world segment against the perspective camera's near plane.
    fn clip_near(&self, a: DVec3, b: DVec3) -> Option<(DVec3, DVec3)> {
        if !self.perspective {
            return Some((a, b));
        }
        let near = 1e-3;
        let (da, db) = (
            (a - self.origin).dot(self.forward) - near,
            (b - self.origin).dot(self.forward) - near,
        );
        match (da > 0.0, db > 0.0) {
            (true, true) => Some((a, b)),
            (false, false) => None,
            (true, false) => Some((a, a + (b - a) * (da / (da - db)))),
            (false, true) => Some((a + (b - a) * (da / (da - db)), b)),
        }
    }
}

/// Clip a 2D segment to the rectangle [0, w] x [0, h] (Liang-Barsky).
fn clip_2d(a: [f64; 2], b: [f64; 2], w: f64, h: f64) -> Option<([f64; 2], [f64; 2])> {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-dx, a[0] + 1.0),
        (dx, w + 1.0 - a[0]),
        (-dy, a[1] + 1.0),
        (dy, h + 1.0 - a[1]),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    (t0 <= t1 && t0.is_finite() && t1.is_finite()).then(|| {
        (
            [a[0] + t0 * dx, a[1] + t0 * dy],
            [a[0] + t1 * dx, a[1] + t1 * dy],
        )
    })
}

/// Ray lines a picture collects before it draws them.
const PENDING_LINES: usize = 1 << 18;

/// A picture in progress: geometry first, then rays as they come, then the legend.
#[derive(Debug)]
pub struct Picture<C: Canvas> {
    /// The canvas, or (`None`) the thread drawing the last batch of lines on it, which hands
    /// it back: the next chunks are projected while a batch is drawn, one batch at a time,
    /// so that the lines keep their order.
    canvas: Option<C>,
    drawing: Option<std::thread::JoinHandle<C>>,
    /// Ray lines not drawn yet: they are handed to the canvas [`PENDING_LINES`] at a time,
    /// so that a canvas that draws side by side waits for its slowest band less often.
    pending: Vec<Line>,
    /// [`PENDING_LINES`], smaller in tests.
    batch: usize,
    projection: Projection,
    options: PictureOptions,
    rays: u64,
    segments: u64,
}

impl<C: Canvas + Send + 'static> Picture<C> {
    /// Start a picture of `scene` (fitted to its geometry and detectors) on `canvas`.
    pub fn new(mut canvas: C, scene: &SceneGeometry, options: PictureOptions) -> Picture<C> {
        let projection =
            Projection::new(options.view, scene.bounds(), options.width, options.height);
        let (w, h) = (options.width as f64, options.height as f64);
        canvas.polygon(&[[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]], BACKGROUND, 1.0);
        let mut picture = Picture {
            canvas: Some(canvas),
            drawing: None,
            pending: Vec::new(),
            batch: PENDING_LINES,
            projection,
            options,
            rays: 0,
            segments: 0,
        };
        picture.draw_scene(scene);
        picture
    }

    fn draw_scene(&mut self, scene: &SceneGeometry) {
        if self.options.geometry == Geometry::None {
            return;
        }
        let p = self.projection;
        let triangles = scene.triangles();
        if self.options.geometry == Geometry::Shaded {
            // Far to near, semi-transparent: the painter's algorithm is enough for see-through
            // surfaces.
            let mut order: Vec<(f64, usize)> = triangles
                .iter()
                .enumerate()
                .filter_map(|(i, t)| {
                    let c = (t.corners[0] + t.corners[1] + t.corners[2]) / 3.0;
                    p.project(c).map(|(_, d)| (d, i))
                })
                .collect();
            order.sort_by(|a, b| b.0.total_cmp(&a.0));
            for (_, i) in order {
                let t = &triangles[i];
                let pts: Option<Vec<[f64; 2]>> = t
                    .corners
                    .iter()
                    .map(|c| p.project(*c).map(|x| x.0))
                    .collect();
                let Some(pts) = pts else { continue };
                let n = t.normal();
                let centroid = (t.corners[0] + t.corners[1] + t.corners[2]) / 3.0;
                let light = 0.35 + 0.65 * n.dot(-p.view_dir(centroid)).abs();
                let c = t.colour.map(|v| (f64::from(v) * light) as u8);
                self.canvas().polygon(&pts, c, 0.22);
            }
        }
        for (a, b) in outline_edges(&triangles, &p) {
            if let (Some((pa, _)), Some((pb, _))) = (p.project(a), p.project(b)) {
                self.clipped_line(pa, pb, OUTLINE, 0.8);
            }
        }
    }

    fn clipped_line(&mut self, a: [f64; 2], b: [f64; 2], colour: [u8; 3], alpha: f64) {
        let (w, h) = (self.options.width as f64, self.options.height as f64);
        if let Some((a, b)) = clip_2d(a, b, w, h) {
            self.canvas().line(a, b, colour, alpha);
        }
    }

    /// Draw a chunk's segments, each in its row's colour ([`Painter::row_colours`]):
    /// projected and clipped here, then handed to the canvas together, which may draw
    /// them side by side ([`Canvas::lines`]).
    pub fn add_chunk(&mut self, rows: &ChunkRows, colours: &[[u8; 3]]) -> Result<(), Error> {
        let p = rows.positions()?;
        let (w, h) = (self.options.width as f64, self.options.height as f64);
        let at = |i: usize| DVec3::new(f64::from(p[0][i]), f64::from(p[1][i]), f64::from(p[2][i]));
        let mut lines = std::mem::take(&mut self.pending);
        for (i, c) in colours.iter().enumerate().take(rows.rows()) {
            if !rows.segment[i] {
                continue;
            }
            let Some((a, b)) = self.projection.clip_near(at(i), at(i + 1)) else {
                continue;
            };
            if let (Some((pa, _)), Some((pb, _))) =
                (self.projection.project(a), self.projection.project(b))
            {
                self.segments += 1;
                if let Some((a, b)) = clip_2d(pa, pb, w, h) {
                    lines.push(Line { a, b, colour: *c });
                }
            }
        }
        if lines.len() >= self.batch {
            let mut canvas = self.take_canvas();
            let alpha = self.options.ray_alpha;
            let drawing = std::thread::Builder::new()
                .name("picture lines".into())
                .spawn(move || {
                    canvas.lines(&lines, alpha);
                    canvas
                })
                .map_err(|e| Error::Output(format!("starting the thread that draws rays: {e}")))?;
            self.drawing = Some(drawing);
        } else {
            self.pending = lines;
        }
        self.rays += rows.rays() as u64;
        Ok(())
    }

    /// Draw the legend (title, colours, view, scale) and hand back the canvas.
    pub fn finish(mut self, painter: &Painter<'_>) -> C {
        let mut canvas = self.take_canvas();
        canvas.lines(&self.pending, self.options.ray_alpha);
        let mut y = 12.0;
        let mut line = |canvas: &mut C, text: &str, swatch: Option<[u8; 3]>| {
            let x = if let Some(c) = swatch {
                canvas.polygon(
                    &[[12.0, y], [34.0, y], [34.0, y + 14.0], [12.0, y + 14.0]],
                    c,
                    1.0,
                );
                42.0
            } else {
                12.0
            };
            canvas.text(x, y, text, TEXT);
            y += 20.0;
        };
        if !self.options.title.is_empty() {
            line(&mut canvas, &self.options.title, None);
        }
        line(
            &mut canvas,
            &format!(
                "{} rays, {} segments, {}",
                self.rays,
                self.segments,
                self.options.view.describe()
            ),
            None,
        );
        for (c, name) in painter.legend() {
            line(&mut canvas, &name, Some(c));
        }
        if !self.projection.perspective {
            // A scale bar of a round length near a fifth of the width.
            let target = self.options.width as f64 / 5.0 / self.projection.scale;
            let step = 10f64.powf(target.log10().floor());
            let len = [1.0, 2.0, 5.0, 10.0]
                .into_iter()
                .map(|m| m * step)
                .rfind(|l| *l <= target)
                .unwrap_or(step);
            let px = len * self.projection.scale;
            let y = self.options.height as f64 - 24.0;
            canvas.polygon(
                &[
                    [12.0, y],
                    [12.0 + px, y],
                    [12.0 + px, y + 4.0],
                    [12.0, y + 4.0],
                ],
                TEXT,
                1.0,
            );
            canvas.text(
                20.0 + px,
                y - 5.0,
                &format!("{} mm", trim_number(len)),
                TEXT,
            );
        }
        canvas
    }

    /// The canvas, once the batch being drawn on it (if any) is done.
    fn take_canvas(&mut self) -> C {
        if let Some(t) = self.drawing.take() {
            return t.join().unwrap_or_else(|e| std::panic::resume_unwind(e));
        }
        self.canvas
            .take()
            .expect("a picture has its canvas or a thread drawing on it")
    }

    fn canvas(&mut self) -> &mut C {
        let c = self.take_canvas();
        self.canvas.insert(c)
    }
}

fn trim_number(x: f64) -> String {
    let s = format!("{x:.6}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// Edges to draw: where the surface ends, where two faces meet at an angle of more than 30
/// degrees, and silhouettes (one side faces the viewer, the other does not).
fn outline_edges(triangles: &[crate::scene::Triangle], p: &Projection) -> Vec<(DVec3, DVec3)> {
    type Key = ([u64; 3], [u64; 3]);
    let key = |a: DVec3, b: DVec3| -> Key {
        let q = |v: DVec3| v.to_array().map(|c| (c as f32).to_bits() as u64);
        let (ka, kb) = (q(a), q(b));
        if ka <= kb { (ka, kb) } else { (kb, ka) }
    };
    let mut edges: HashMap<Key, (DVec3, DVec3, Vec<usize>)> = HashMap::new();
    for (i, t) in triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (t.corners[k], t.corners[(k + 1) % 3]);
            edges
                .entry(key(a, b))
                .or_insert((a, b, Vec::new()))
                .2
                .push(i);
        }
    }
    let cos_feature = 30f64.to_radians().cos();
    let mut out: Vec<(DVec3, DVec3)> = edges
        .into_values()
        .filter(|(a, b, tris)| match tris.as_slice() {
            [i, j] => {
                let (ti, tj) = (&triangles[*i], &triangles[*j]);
                let (ni, nj) = (ti.normal(), tj.normal());
                let d = p.view_dir((*a + *b) / 2.0);
                ti.object != tj.object
                    || ni.dot(nj) < cos_feature
                    || (ni.dot(d) > 0.0) != (nj.dot(d) > 0.0)
            }
            _ => true,
        })
        .map(|(a, b, _)| (a, b))
        .collect();
    // A fixed order, so that the same map gives the same picture: by both ends (edges that
    // share their first end came out in the hash map's order, which differs per process).
    let ends = |e: &(DVec3, DVec3)| [e.0.to_array(), e.1.to_array()].concat();
    out.sort_by(|x, y| {
        ends(x)
            .iter()
            .zip(ends(y))
            .map(|(a, b)| a.total_cmp(&b))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    out
}

/// A line on the canvas, in pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Line {
    pub a: [f64; 2],
    pub b: [f64; 2],
    pub colour: [u8; 3],
}

/// Rows of pixels a thread of [`Raster::lines`] draws: a fixed height, so that the bands,
/// and each pixel's sequence of blends, do not depend on the number of threads. A line is
/// set up once in each band it crosses: 64 rows drew the 500,000 rays of a 5 M-ray lens map
/// 1.2x faster than 16 (2 cores, 1600x900), and 32 or 128 no faster than 64.
const BAND_ROWS: usize = 64;

/// A raster canvas: linear blending in floating point, 8-bit sRGB out. A pixel is four
/// floats (the fourth unused), so that a blend is one vector operation.
#[derive(Debug, Clone)]
pub struct Raster {
    pub width: usize,
    pub height: usize,
    rgb: Vec<[f32; 4]>,
}

impl Raster {
    pub fn new(width: usize, height: usize) -> Raster {
        Raster {
            width,
            height,
            rgb: vec![[0.0; 4]; width * height],
        }
    }

    fn blend(&mut self, x: i64, y: i64, c: [u8; 3], a: f64) {
        Band {
            rgb: &mut self.rgb,
            width: self.width,
            first_row: 0,
            rows: self.height,
        }
        .blend(x, y, c, a);
    }

    /// The pixel at (x, y), 8-bit RGB.
    pub fn pixel(&self, x: usize, y: usize) -> [u8; 3] {
        let p = self.rgb[y * self.width + x];
        [0, 1, 2].map(|k| p[k].round().clamp(0.0, 255.0) as u8)
    }

    /// As an 8-bit RGB image.
    pub fn image(&self) -> crate::Image {
        crate::Image {
            width: self.width,
            height: self.height,
            rgb: self
                .rgb
                .iter()
                .flat_map(|p| [p[0], p[1], p[2]])
                .map(|v| v.round().clamp(0.0, 255.0) as u8)
                .collect(),
        }
    }
}

impl Canvas for Raster {
    fn polygon(&mut self, points: &[[f64; 2]], colour: [u8; 3], alpha: f64) {
        // Fan triangles, filled where the pixel centre is inside.
        for k in 1..points.len().saturating_sub(1) {
            let (a, b, c) = (points[0], points[k], points[k + 1]);
            let (x0, x1) = (a[0].min(b[0]).min(c[0]), a[0].max(b[0]).max(c[0]));
            let (y0, y1) = (a[1].min(b[1]).min(c[1]), a[1].max(b[1]).max(c[1]));
            let x0 = x0.max(0.0).floor() as i64;
            let y0 = y0.max(0.0).floor() as i64;
            let x1 = x1.min(self.width as f64).ceil() as i64;
            let y1 = y1.min(self.height as f64).ceil() as i64;
            let edge = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
                (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
            };
            let area = edge(a, b, c);
            if area == 0.0 {
                continue;
            }
            for y in y0..y1 {
                for x in x0..x1 {
                    let p = [x as f64 + 0.5, y as f64 + 0.5];
                    let (w0, w1, w2) = (edge(b, c, p), edge(c, a, p), edge(a, b, p));
                    let inside = if area > 0.0 {
                        w0 >= 0.0 && w1 >= 0.0 && w2 >= 0.0
                    } else {
                        w0 <= 0.0 && w1 <= 0.0 && w2 <= 0.0
                    };
                    if inside {
                        self.blend(x, y, colour, alpha);
                    }
                }
            }
        }
    }

    fn line(&mut self, a: [f64; 2], b: [f64; 2], colour: [u8; 3], alpha: f64) {
        let mut band = Band {
            rgb: &mut self.rgb,
            width: self.width,
            first_row: 0,
            rows: self.height,
        };
        band.line(a, b, colour, alpha);
    }

    /// The lines drawn in bands of [`BAND_ROWS`] rows side by side: each band draws every
    /// line's pixels in its rows, in the lines' order, so that every pixel is blended
    /// exactly as by one [`Canvas::line`] after another, for any number of threads.
    fn lines(&mut self, lines: &[Line], alpha: f64) {
        use rayon::prelude::*;
        let (width, height) = (self.width, self.height);
        // Each band's lines, in the lines' order: found once here rather than by every band
        // testing every line. A line's steps reach half a pixel past its ends, and its pixels
        // one row below its y: two rows of margin.
        let bands = height.div_ceil(BAND_ROWS);
        let mut of_band: Vec<Vec<u32>> = vec![Vec::new(); bands];
        for (i, l) in lines.iter().enumerate() {
            let (y0, y1) = (l.a[1].min(l.b[1]), l.a[1].max(l.b[1]));
            // A range of bands that holds every band the test below keeps.
            let band_of = |y: f64| ((y / BAND_ROWS as f64).max(0.0) as usize).min(bands - 1);
            for (k, band) in of_band
                .iter_mut()
                .enumerate()
                .take(band_of(y1 + 2.0) + 1)
                .skip(band_of(y0 - 2.0 - BAND_ROWS as f64))
            {
                let first_row = k * BAND_ROWS;
                let rows = BAND_ROWS.min(height - first_row);
                let (lo, hi) = (first_row as f64 - 2.0, (first_row + rows) as f64 + 2.0);
                if y1 >= lo && y0 <= hi {
                    band.push(i as u32);
                }
            }
        }
        self.rgb
            .par_chunks_mut(BAND_ROWS * width)
            .zip(of_band.par_iter())
            .enumerate()
            .for_each(|(k, (rgb, of_band))| {
                let first_row = k * BAND_ROWS;
                let mut band = Band {
                    rgb,
                    width,
                    first_row,
                    rows: BAND_ROWS.min(height - first_row),
                };
                for &i in of_band {
                    let l = &lines[i as usize];
                    band.line(l.a, l.b, l.colour, alpha);
                }
            });
    }

    fn text(&mut self, x: f64, y: f64, text: &str, colour: [u8; 3]) {
        font::draw(
            text,
            x as f32,
            y as f32,
            TEXT_SIZE as f32,
            |px, py, coverage| {
                self.blend(px, py, colour, f64::from(coverage));
            },
        );
    }
}

/// Rows `first_row..first_row + rows` of a raster's pixels, which a line is drawn into
/// where it crosses them.
struct Band<'a> {
    rgb: &'a mut [[f32; 4]],
    width: usize,
    first_row: usize,
    rows: usize,
}

impl Band<'_> {
    fn blend(&mut self, x: i64, y: i64, c: [u8; 3], a: f64) {
        let y = y - self.first_row as i64;
        if x < 0 || y < 0 || x as usize >= self.width || y as usize >= self.rows || a <= 0.0 {
            return;
        }
        let c = [f32::from(c[0]), f32::from(c[1]), f32::from(c[2]), 0.0];
        blend4(&mut self.rgb[y as usize * self.width + x as usize], c, a);
    }

    /// Xiaolin Wu's line: each step along the major axis covers two pixels by distance.
    /// Only the steps whose pixels can fall in the band are walked.
    fn line(&mut self, a: [f64; 2], b: [f64; 2], colour: [u8; 3], alpha: f64) {
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let steep = dy.abs() > dx.abs();
        let (mut a, mut b) = if steep {
            ([a[1], a[0]], [b[1], b[0]])
        } else {
            (a, b)
        };
        if a[0] > b[0] {
            std::mem::swap(&mut a, &mut b);
        }
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let gradient = if dx == 0.0 { 0.0 } else { dy / dx };
        let mut start = a[0].round() as i64;
        let mut end = b[0].round() as i64;
        let (lo, hi) = (self.first_row as i64, (self.first_row + self.rows) as i64);
        if steep {
            // The major axis is the image's rows: the band's rows are the steps.
            start = start.max(lo);
            end = end.min(hi - 1);
        } else if gradient != 0.0 {
            // Steps whose two pixels (floor(y) and the one below) may be in the band.
            let at = |y: f64| a[0] + (y - a[1]) / gradient;
            let (x0, x1) = (at(lo as f64 - 1.0), at(hi as f64));
            let (x0, x1) = (x0.min(x1), x0.max(x1));
            // (Saturating: a nearly flat line meets the band's edges far outside the image.)
            start = start.max((x0.floor() as i64).saturating_sub(1));
            end = end.min((x1.ceil() as i64).saturating_add(1));
        }
        // Only the steps whose pixels can be inside the band's width too.
        let across = if steep {
            self.rows + self.first_row
        } else {
            self.width
        } as i64;
        start = start.max(-1);
        end = end.min(across);
        let c = [
            f32::from(colour[0]),
            f32::from(colour[1]),
            f32::from(colour[2]),
            0.0,
        ];
        let alpha = alpha.min(1.0) as f32;
        let (width, rows, first) = (self.width as i64, self.rows as i64, self.first_row as i64);
        // The minor coordinate of each step in 32.32 fixed point, from the line's own first
        // step: integer steps, so that a step has the same value whichever band walks it
        // (and no floor per step: its integer part is the pixel, its fraction the weight).
        let first_step = a[0].round() as i64;
        let y_first = fixed(a[1] + gradient * (first_step as f64 - a[0]));
        let g = fixed(gradient);
        let at = |x: i64| y_first.wrapping_add(g.wrapping_mul(x - first_step));
        // The pixels of each step: in a steep line the step is a row of the band and the
        // two pixels are neighbours in it; otherwise the step is a column and the pixels
        // are one above the other.
        if steep {
            let (s, e) = (start.max(first), end.min(first + rows - 1));
            let mut y = at(s);
            for x in s..=e {
                let (y0, w1) = (y >> 32, alpha * fraction(y));
                let row = &mut self.rgb
                    [((x - first) * width) as usize..((x - first + 1) * width) as usize];
                if let Some(p) = usize::try_from(y0).ok().and_then(|i| row.get_mut(i)) {
                    blend_f32(p, c, alpha - w1);
                }
                if let Some(p) = usize::try_from(y0 + 1).ok().and_then(|i| row.get_mut(i)) {
                    blend_f32(p, c, w1);
                }
                y = y.wrapping_add(g);
            }
        } else {
            let (s, e) = (start.max(0), end.min(width - 1));
            // Run by run of steps on the same pair of rows (a flat line keeps its rows for
            // many steps): the rows are found once a run, and each step is two blends.
            let scaled = alpha * (1.0 / 4_294_967_296.0);
            let (mut x, mut y) = (s, at(s));
            while x <= e {
                let r0 = (y >> 32) - first;
                let line = (e, g, r0 + first);
                let w = width as usize;
                if r0 >= 0 && r0 + 1 < rows {
                    let (upper, lower) =
                        self.rgb[r0 as usize * w..(r0 as usize + 2) * w].split_at_mut(w);
                    steps_on_rows(&mut x, &mut y, line, scaled, |i: usize, w1: f32| {
                        blend_f32(&mut upper[i], c, alpha - w1);
                        blend_f32(&mut lower[i], c, w1);
                    });
                } else if r0 == rows - 1 {
                    let upper = &mut self.rgb[r0 as usize * w..(r0 as usize + 1) * w];
                    steps_on_rows(&mut x, &mut y, line, scaled, |i: usize, w1: f32| {
                        blend_f32(&mut upper[i], c, alpha - w1)
                    });
                } else if r0 == -1 {
                    let lower = &mut self.rgb[..w];
                    steps_on_rows(&mut x, &mut y, line, scaled, |i: usize, w1: f32| {
                        blend_f32(&mut lower[i], c, w1)
                    });
                } else {
                    steps_on_rows(&mut x, &mut y, line, scaled, |_: usize, _: f32| {});
                }
            }
        }
    }
}

/// Steps `x..` of a flat line while its minor coordinate `y` (32.32 fixed point, advancing by
/// `g` a step) stays on the image row `row`, up to step `end` at most; `step(x, w1)` blends the
/// step's pixels, `w1` being `alpha * fraction(y)` (`scaled` is `alpha / 2^32`: the same
/// product, exactly, as the scale is a power of two). Leaves `x` and `y` at the next step.
#[inline(always)]
fn steps_on_rows(
    x: &mut i64,
    y: &mut i64,
    (end, g, row): (i64, i64, i64),
    scaled: f32,
    mut step: impl FnMut(usize, f32),
) {
    loop {
        step(*x as usize, (*y as u32) as f32 * scaled);
        *y = y.wrapping_add(g);
        *x += 1;
        if *x > end || (*y >> 32) != row {
            return;
        }
    }
}

/// `v` in 32.32 fixed point (a picture's coordinates are far inside its range).
fn fixed(v: f64) -> i64 {
    (v * 4_294_967_296.0).round() as i64
}

/// The fractional part of a 32.32 fixed-point value, in [0, 1] (f32 rounds the largest up).
fn fraction(v: i64) -> f32 {
    (v as u32) as f32 * (1.0 / 4_294_967_296.0)
}

/// `pixel` blended toward `colour` by `a` (in [0, 1]).
#[inline(always)]
fn blend_f32(pixel: &mut [f32; 4], colour: [f32; 4], a: f32) {
    for k in 0..4 {
        pixel[k] += (colour[k] - pixel[k]) * a;
    }
}

/// `pixel` blended toward `colour` by `alpha` (at most 1).
#[inline(always)]
fn blend4(pixel: &mut [f32; 4], colour: [f32; 4], alpha: f64) {
    let a = alpha.min(1.0) as f32;
    for k in 0..4 {
        pixel[k] = pixel[k] * (1.0 - a) + colour[k] * a;
    }
}

/// An SVG canvas, written as it is drawn.
#[derive(Debug)]
pub struct Svg<W: Write> {
    out: W,
    error: Option<std::io::Error>,
}

impl<W: Write> Svg<W> {
    pub fn new(mut out: W, width: usize, height: usize) -> Svg<W> {
        let error = writeln!(
            out,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" viewBox=\"0 0 {width} {height}\">"
        )
        .err();
        Svg { out, error }
    }

    fn put(&mut self, s: std::fmt::Arguments<'_>) {
        if self.error.is_none() {
            self.error = self.out.write_fmt(s).err();
        }
    }

    /// Close the document and hand back the writer.
    pub fn finish(mut self) -> Result<W, Error> {
        self.put(format_args!("</svg>\n"));
        match self.error {
            Some(e) => Err(Error::Output(e.to_string())),
            None => Ok(self.out),
        }
    }
}

fn hex(c: [u8; 3]) -> String {
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

impl<W: Write> Canvas for Svg<W> {
    fn polygon(&mut self, points: &[[f64; 2]], colour: [u8; 3], alpha: f64) {
        let pts: Vec<String> = points
            .iter()
            .map(|p| format!("{:.1},{:.1}", p[0], p[1]))
            .collect();
        self.put(format_args!(
            "<polygon points=\"{}\" fill=\"{}\" fill-opacity=\"{alpha:.2}\"/>\n",
            pts.join(" "),
            hex(colour)
        ));
    }

    fn line(&mut self, a: [f64; 2], b: [f64; 2], colour: [u8; 3], alpha: f64) {
        self.put(format_args!(
            "<line x1=\"{:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"{}\" stroke-opacity=\"{alpha:.2}\"/>\n",
            a[0],
            a[1],
            b[0],
            b[1],
            hex(colour)
        ));
    }

    fn text(&mut self, x: f64, y: f64, text: &str, colour: [u8; 3]) {
        let escaped = text
            .replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;");
        self.put(format_args!(
            "<text x=\"{x:.1}\" y=\"{:.1}\" font-family=\"DejaVu Sans, Verdana, sans-serif\" font-size=\"{:.1}\" fill=\"{}\">{escaped}</text>\n",
            y + TEXT_SIZE * 0.928 / 1.164,
            TEXT_SIZE / 1.164,
            hex(colour)
        ));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A scene of one facet across y -10..10 and z 0..100 (a picture is fitted to it).
    fn plate(manifest: &raymap_format::Manifest) -> SceneGeometry {
        let facet = raymap_format::geometry::Facet {
            object: 0,
            face: 0,
            triangle: 0,
            corners: [[0.0, -10.0, 0.0], [0.0, 10.0, 0.0], [0.0, 10.0, 100.0]],
        };
        SceneGeometry::new(manifest, Some(vec![facet]))
    }

    /// The view from x, rays only, at `ray_alpha`.
    fn side_view(width: usize, height: usize, ray_alpha: f64) -> PictureOptions {
        PictureOptions {
            view: View::axis("x").expect("x"),
            width,
            height,
            geometry: Geometry::None,
            ray_alpha,
            title: String::new(),
        }
    }

    /// Rays drawn batch by batch in the background give the bytes of the same rays drawn in
    /// one batch at the end: the batches are drawn one at a time, in order. (Blending is not
    /// commutative, so an order changed anywhere changes the bytes: the rays fed in reverse
    /// order differ.)
    #[test]
    fn batches_drawn_in_the_background_keep_the_rays_order() {
        use raymap_format::{Event, Manifest, RayRecord, SceneDictionary, Vertex};
        let manifest = Manifest::new(SceneDictionary::default(), "test");
        let scene = plate(&manifest);
        let mut x = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = move || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f32 / (1u64 << 53) as f32
        };
        let rays: Vec<RayRecord> = (0..600u64)
            .map(|id| {
                let n = 2 + (id % 5) as usize;
                let vertices = (0..n)
                    .map(|k| Vertex {
                        object: None,
                        face: None,
                        triangle: None,
                        position: [0.0, 20.0 * next() - 10.0, 100.0 * next()],
                        normal: None,
                        events: if k == 0 {
                            Event::Emitted.bit()
                        } else {
                            Event::LeftScene.bit()
                        },
                        medium: 0,
                        flux: 1.0,
                    })
                    .collect();
                RayRecord {
                    id,
                    source: 0,
                    flux_emitted: 1.0,
                    vertices,
                    colours: vec![],
                    hits: vec![],
                }
            })
            .collect();
        let draw = |rays: &[RayRecord], batch: usize| {
            let mut picture = Picture::new(Raster::new(300, 100), &scene, side_view(300, 100, 0.5));
            picture.batch = batch;
            let mut painter = Painter::new(crate::ColourBy::Ray, &manifest);
            let names = crate::table::Names::new(&manifest);
            for part in rays.chunks(50) {
                let mut chunk = raymap_format::ChunkBuilder::new(3);
                for r in part {
                    chunk.push(r).expect("ray");
                }
                let rows = ChunkRows::new(&manifest, chunk.finish().expect("chunk")).expect("rows");
                let colours = painter.row_colours(&rows, &names).expect("colours");
                picture.add_chunk(&rows, &colours).expect("drawn");
            }
            picture.finish(&painter).image().rgb
        };
        let at_the_end = draw(&rays, usize::MAX);
        let lit = at_the_end.chunks(3).filter(|p| p != &BACKGROUND).count();
        assert!(lit > 10_000, "{lit} of 30,000 pixels drawn");
        assert!(draw(&rays, 100) == at_the_end, "batches of 100 lines");
        assert!(draw(&rays, 1) == at_the_end, "a batch a chunk");
        let mut reversed = rays.clone();
        reversed.reverse();
        for (id, r) in reversed.iter_mut().enumerate() {
            r.id = id as u64;
        }
        assert!(
            draw(&reversed, 100) != at_the_end,
            "the order shows in the bytes"
        );
    }

    /// Lines drawn in bands side by side give the bytes of one line after another: every
    /// kind of line (flat, steep, nearly flat, along a band's edge, past the image).
    #[test]
    fn lines_in_bands_blend_as_one_after_another() {
        let (w, h) = (97, 3 * BAND_ROWS + 19);
        let mut lines = Vec::new();
        let mut state = 12345u64;
        let mut next = |scale: f64| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 11) as f64 / (1u64 << 53) as f64) * scale * 1.4 - 0.2 * scale
        };
        for k in 0..3000 {
            let a = [next(w as f64), next(h as f64)];
            let b = match k % 4 {
                0 => [next(w as f64), next(h as f64)],
                1 => [next(w as f64), a[1] + 1e-9 * next(1.0)],
                2 => [a[0] + 0.3 * next(1.0), next(h as f64)],
                // Ends just short of a band, whose last step reaches past the end.
                _ if k % 8 == 7 => {
                    let edge = (BAND_ROWS * (1 + k % 4)) as f64;
                    short_line_ending_near(&mut lines, edge, k);
                    continue;
                }
                _ => [next(w as f64), (BAND_ROWS as f64) * (k % 5) as f64],
            };
            // The fourth kind is flat along a band's edge.
            let a = if k % 4 == 3 { [a[0], b[1]] } else { a };
            lines.push(Line {
                a,
                b,
                colour: [(k % 251) as u8, (k % 13) as u8 * 19, 200],
            });
        }
        fn short_line_ending_near(lines: &mut Vec<Line>, edge: f64, k: usize) {
            let x = (k % 90) as f64;
            lines.push(Line {
                a: [x + 0.5, edge - 2.55],
                b: [x + 3.5, edge - 1.05],
                colour: [250, 10, (k % 7) as u8],
            });
        }
        let mut one_by_one = Raster::new(w, h);
        for l in &lines {
            one_by_one.line(l.a, l.b, l.colour, 0.4);
        }
        let mut banded = Raster::new(w, h);
        banded.lines(&lines, 0.4);
        let differ = (0..h)
            .flat_map(|y| (0..w).map(move |x| (x, y)))
            .filter(|&(x, y)| {
                one_by_one.pixel(x, y) != banded.pixel(x, y)
                    || one_by_one.rgb[y * w + x] != banded.rgb[y * w + x]
            })
            .take(5)
            .collect::<Vec<_>>();
        assert!(differ.is_empty(), "pixels that differ: {differ:?}");
    }

    #[test]
    fn clipping_keeps_the_inside_part() {
        let (a, b) = clip_2d([-10.0, 5.0], [20.0, 5.0], 10.0, 10.0).expect("crosses");
        assert!((a[0] + 1.0).abs() < 1e-9 && (b[0] - 11.0).abs() < 1e-9);
        assert!(clip_2d([-10.0, -5.0], [-2.0, -5.0], 10.0, 10.0).is_none());
    }

    #[test]
    fn axis_views_put_the_scene_in_the_frame() {
        let bounds = (DVec3::new(-1.0, -2.0, 0.0), DVec3::new(1.0, 2.0, 100.0));
        let p = Projection::new(View::axis("x").expect("x"), bounds, 1000, 500);
        let (lo, _) = p.project(bounds.0).expect("ortho");
        let (hi, _) = p.project(bounds.1).expect("ortho");
        // z runs to the right over 92% of the width; y up.
        assert!((hi[0] - lo[0] - 920.0).abs() < 1e-6, "{lo:?} {hi:?}");
        assert!(hi[1] < lo[1]);
        assert!(View::axis("w").is_none());
    }

    #[test]
    fn a_ray_is_drawn_along_its_projection_and_nowhere_else() {
        use raymap_format::{Event, Manifest, RayRecord, SceneDictionary, Vertex};
        let manifest = Manifest::new(SceneDictionary::default(), "test");
        let scene = plate(&manifest);
        let mut picture = Picture::new(Raster::new(400, 200), &scene, side_view(400, 200, 1.0));
        let v = |z: f32, events: u32| Vertex {
            object: None,
            face: None,
            triangle: None,
            position: [0.0, 5.0, z],
            normal: None,
            events,
            medium: 0,
            flux: 1.0,
        };
        let ray = RayRecord {
            id: 3,
            source: 0,
            flux_emitted: 1.0,
            vertices: vec![
                v(10.0, Event::Emitted.bit()),
                v(90.0, Event::LeftScene.bit()),
            ],
            colours: vec![],
            hits: vec![],
        };
        let mut painter = Painter::new(crate::ColourBy::Ray, &manifest);
        let mut chunk = raymap_format::ChunkBuilder::new(3);
        chunk.push(&ray).expect("ray");
        let rows = ChunkRows::new(&manifest, chunk.finish().expect("chunk")).expect("rows");
        let names = crate::table::Names::new(&manifest);
        let colours = painter.row_colours(&rows, &names).expect("colours");
        picture.add_chunk(&rows, &colours).expect("drawn");
        let p = picture.projection;
        let raster = picture.finish(&painter);
        let at = |y: f64, z: f64| {
            let (px, _) = p.project(DVec3::new(0.0, y, z)).expect("ortho");
            raster.pixel(px[0].round() as usize, px[1].round() as usize)
        };
        let colour = crate::colour::category(3);
        for z in [20.0, 50.0, 80.0] {
            let got = at(5.0, z);
            let close = (0..3).all(|k| (i32::from(got[k]) - i32::from(colour[k])).abs() < 40);
            assert!(close, "z = {z}: {got:?}, ray colour {colour:?}");
            assert_eq!(at(-5.0, z), BACKGROUND, "mirror point z = {z}");
        }
        assert_eq!(at(5.0, 97.0), BACKGROUND, "beyond the ray's end");
    }

    #[test]
    fn a_line_is_drawn_where_it_goes_and_nowhere_else() {
        let mut r = Raster::new(20, 10);
        r.line([2.0, 5.0], [17.0, 5.0], [255, 0, 0], 1.0);
        assert!(r.pixel(10, 5)[0] > 100);
        assert_eq!(r.pixel(10, 1), [0, 0, 0]);
        assert_eq!(r.pixel(19, 5), [0, 0, 0]);
    }
}
