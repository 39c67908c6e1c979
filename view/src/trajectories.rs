//! The viewer's trajectories from chunks' rows ([`ChunkRows`]): per ray its id and vertices,
//! per vertex its position and the colour of the segment that starts there (the last
//! vertex takes its ray's last segment's colour). Columnar, as the exports are: no per-ray
//! report is built, so the server's `/api/trajectories` costs what reading the rows costs.

use std::collections::BTreeSet;

use arrow_array::{Float32Array, UInt64Array};

use crate::rows::{ChunkRows, column};
use crate::table::Names;
use crate::{ColourBy, Error, Painter};

/// How the viewer colours a vertex.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VertexColours {
    /// As the exports colour a segment ([`Painter::row_colours`]).
    By(ColourBy),
    /// The flux the ray carries at the vertex over the flux it was emitted with, on a log
    /// scale of four decades (1e-4 and below darkest).
    FluxLog,
    /// By the number of vertices of the ray.
    Vertices,
}

/// The colour of a ray with no segment.
const NO_SEGMENT: [u8; 3] = [150, 150, 150];

/// Trajectories gathered a chunk at a time, in the chunks' order.
#[derive(Debug, Clone)]
pub struct ViewerRays {
    pub ray_ids: Vec<u64>,
    /// Where each ray's vertices start, and after the last the number of vertices.
    pub first_vertex: Vec<u32>,
    /// x, y, z of each vertex.
    pub positions: Vec<f32>,
    /// r, g, b of each vertex.
    pub colours: Vec<u8>,
    /// The vertex counts met ([`VertexColours::Vertices`]'s legend).
    pub vertex_counts: BTreeSet<usize>,
}

impl Default for ViewerRays {
    fn default() -> Self {
        ViewerRays {
            ray_ids: Vec::new(),
            first_vertex: vec![0],
            positions: Vec::new(),
            colours: Vec::new(),
            vertex_counts: BTreeSet::new(),
        }
    }
}

impl ViewerRays {
    /// Add a chunk's rays (its rows in ray and vertex order).
    pub fn add_chunk(
        &mut self,
        rows: &ChunkRows,
        how: VertexColours,
        painter: &mut Painter<'_>,
        names: &Names,
    ) -> Result<(), Error> {
        let n = rows.rows();
        let s = &rows.batches.segments;
        let ids = column::<UInt64Array>(s, "ray_id")?.values();
        let p = rows.positions()?;
        let row_colour: Vec<[u8; 3]> = match how {
            VertexColours::By(_) => painter.row_colours(rows, names)?,
            VertexColours::FluxLog => {
                let flux = column::<Float32Array>(s, "flux")?.values();
                let emitted = rows.emitted()?;
                (0..n)
                    .map(|i| {
                        let e = emitted[rows.ray[i] as usize];
                        let rel = if e > 0.0 { f64::from(flux[i] / e) } else { 0.0 };
                        let t = (rel.max(1e-4).log10() + 4.0) / 4.0;
                        crate::inferno(0.1 + 0.9 * t)
                    })
                    .collect()
            }
            VertexColours::Vertices => Vec::new(),
        };
        self.positions.reserve(3 * n);
        self.colours.reserve(3 * n);
        let mut start = 0;
        while start < n {
            // The ray's rows: `start..=end`, the last one starting no segment.
            let mut end = start;
            while end + 1 < n && rows.segment[end] {
                end += 1;
            }
            let vertices = end - start + 1;
            let category = (how == VertexColours::Vertices).then(|| {
                self.vertex_counts.insert(vertices);
                crate::colour::category(vertices)
            });
            for k in start..=end {
                self.positions.extend([p[0][k], p[1][k], p[2][k]]);
                let c = match category {
                    Some(c) if vertices > 1 => c,
                    Some(_) => NO_SEGMENT,
                    None if k < end => row_colour[k],
                    None if k > start => row_colour[k - 1],
                    None => NO_SEGMENT,
                };
                self.colours.extend(c);
            }
            self.ray_ids.push(ids[start]);
            self.first_vertex
                .push(u32::try_from(self.positions.len() / 3).unwrap_or(u32::MAX));
            start = end + 1;
        }
        Ok(())
    }
}
