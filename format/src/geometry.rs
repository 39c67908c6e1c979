//! The scene's surfaces as triangles, saved beside the rays (`MAP/geometry.parquet`), so that a
//! map can be drawn with its scene by any reader, without the scene files or the tracer.
//!
//! Meshes are stored as loaded; analytic shapes (spheres, lenses, discs, ...) as the tracer's
//! tessellation of them, which is for pictures only: the tracer intersects the exact shapes.
//! One row per triangle, in world coordinates:
//!
//! | column | type | meaning |
//! |---|---|---|
//! | `object`, `face` | u16 | the triangle's object and face (ids as in `segments`) |
//! | `triangle` | u32 | for meshes, the triangle's index in its face (as `segments.triangle`); for analytic faces, the index of the facet |
//! | `x0`, `y0`, `z0`, `x1`, ..., `z2` | f32 | its corners, counter-clockwise seen from outside (solids) or from +normal (thin shapes) |

use std::path::Path;
use std::sync::Arc;

use arrow_array::builder::{Float32Builder, UInt16Builder, UInt32Builder};
use arrow_array::{Array, ArrayRef, Float32Array, RecordBatch, UInt16Array, UInt32Array};
use arrow_schema::{DataType, Field, Schema, SchemaRef};

use crate::error::{Error, Result};

/// The file name of the geometry table inside a map.
pub const GEOMETRY_FILE: &str = "geometry.parquet";

/// One triangle of the scene's surfaces, in world coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Facet {
    pub object: u16,
    pub face: u16,
    pub triangle: u32,
    pub corners: [[f32; 3]; 3],
}

const CORNERS: [&str; 9] = ["x0", "y0", "z0", "x1", "y1", "z1", "x2", "y2", "z2"];

/// Schema of `geometry.parquet`.
pub fn geometry_schema() -> SchemaRef {
    let mut fields = vec![
        Field::new("object", DataType::UInt16, false),
        Field::new("face", DataType::UInt16, false),
        Field::new("triangle", DataType::UInt32, false),
    ];
    fields.extend(CORNERS.map(|c| Field::new(c, DataType::Float32, false)));
    Arc::new(Schema::new(fields))
}

/// The facets as one record batch of [`geometry_schema`].
pub fn geometry_batch(facets: &[Facet]) -> Result<RecordBatch> {
    let mut object = UInt16Builder::with_capacity(facets.len());
    let mut face = UInt16Builder::with_capacity(facets.len());
    let mut triangle = UInt32Builder::with_capacity(facets.len());
    let mut xyz: Vec<Float32Builder> = (0..9)
        .map(|_| Float32Builder::with_capacity(facets.len()))
        .collect();
    for f in facets {
        object.append_value(f.object);
        face.append_value(f.face);
        triangle.append_value(f.triangle);
        for (i, b) in xyz.iter_mut().enumerate() {
            b.append_value(f.corners[i / 3][i % 3]);
        }
    }
    let mut columns: Vec<ArrayRef> = vec![
        Arc::new(object.finish()),
        Arc::new(face.finish()),
        Arc::new(triangle.finish()),
    ];
    columns.extend(xyz.iter_mut().map(|b| Arc::new(b.finish()) as ArrayRef));
    RecordBatch::try_new(geometry_schema(), columns)
        .map_err(|e| Error::invalid(format!("geometry batch: {e}")))
}

/// Read the geometry table of the map at `root`; `None` for maps written before it existed.
pub fn read_geometry(root: &Path) -> Result<Option<Vec<Facet>>> {
    let path = root.join(GEOMETRY_FILE);
    let Some(file) = crate::store::open_if_exists(&path)? else {
        return Ok(None);
    };
    let mut out = Vec::new();
    for batch in crate::page::read_small_table(&path, file)? {
        let column = |name: &str| {
            batch.column_by_name(name).ok_or_else(|| {
                Error::corrupt(
                    &path,
                    format!("not a geometry table: column {name} missing"),
                )
            })
        };
        let typed = |name: &str| -> Result<&dyn Array> { Ok(column(name)?.as_ref()) };
        let mistyped =
            |name: &str| Error::corrupt(&path, format!("column {name} has the wrong type"));
        let object = typed("object")?
            .as_any()
            .downcast_ref::<UInt16Array>()
            .ok_or_else(|| mistyped("object"))?;
        let face = typed("face")?
            .as_any()
            .downcast_ref::<UInt16Array>()
            .ok_or_else(|| mistyped("face"))?;
        let triangle = typed("triangle")?
            .as_any()
            .downcast_ref::<UInt32Array>()
            .ok_or_else(|| mistyped("triangle"))?;
        let xyz = CORNERS
            .iter()
            .map(|c| {
                typed(c)?
                    .as_any()
                    .downcast_ref::<Float32Array>()
                    .ok_or_else(|| mistyped(c))
            })
            .collect::<Result<Vec<_>>>()?;
        for i in 0..batch.num_rows() {
            let p = |k: usize| {
                [
                    xyz[3 * k].value(i),
                    xyz[3 * k + 1].value(i),
                    xyz[3 * k + 2].value(i),
                ]
            };
            out.push(Facet {
                object: object.value(i),
                face: face.value(i),
                triangle: triangle.value(i),
                corners: [p(0), p(1), p(2)],
            });
        }
    }
    Ok(Some(out))
}
