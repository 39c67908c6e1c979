//! Triangle meshes (Wavefront OBJ, STL): loading, validation, BVH, watertight intersection.
//!
//! The BVH is obvhs's compressed wide BVH, built over triangle boxes padded by a relative
//! 1e-6 (so that the f32 traversal can never cull a box that the f64 test would hit), and
//! each candidate triangle is tested in f64 with the watertight algorithm of Woop, Benthin
//! and Wald (JCGT 2013): a ray through an edge or vertex shared by two triangles hits at
//! least one of them, so rays cannot leak through a closed mesh.

use std::collections::HashMap;
use std::path::Path;

use glam::{DVec3, Vec3A};
use obvhs::aabb::Aabb;
use obvhs::cwbvh::CwBvh;
use obvhs::ray::{Ray, RayHit};

/// A mesh in world coordinates with its BVH.
pub struct Mesh {
    pub triangles: Vec<[DVec3; 3]>,
    /// Unit geometric normal per triangle, `(v1 - v0) x (v2 - v0)` (outward for a solid with
    /// counter-clockwise winding seen from outside).
    pub normals: Vec<DVec3>,
    /// Face (group) of each triangle.
    pub face_of: Vec<u16>,
    /// Index of each triangle within its face, as stored in `segments.triangle`.
    pub index_in_face: Vec<u32>,
    bvh: CwBvh,
}

impl std::fmt::Debug for Mesh {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Mesh({} triangles)", self.triangles.len())
    }
}

impl Clone for Mesh {
    fn clone(&self) -> Self {
        Mesh::build(self.triangles.clone(), self.face_of.clone())
    }
}

impl PartialEq for Mesh {
    fn eq(&self, other: &Self) -> bool {
        self.triangles == other.triangles && self.face_of == other.face_of
    }
}

/// What loading found: triangles (local coordinates) with their group, the group names, and
/// the triangles dropped as degenerate.
#[derive(Debug, Clone)]
pub struct RawMesh {
    pub triangles: Vec<[DVec3; 3]>,
    pub face_of: Vec<u16>,
    pub face_names: Vec<String>,
    pub dropped_degenerate: usize,
}

/// Load an OBJ (groups `g`/objects `o` become faces) or STL (one face) file.
pub fn load(path: &Path) -> Result<RawMesh, String> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let mut raw = match ext.as_deref() {
        Some("obj") => load_obj(path)?,
        Some("stl") => load_stl(path)?,
        _ => {
            return Err(format!(
                "{}: unknown mesh format (use .obj or .stl)",
                path.display()
            ));
        }
    };
    // Drop zero-area and non-finite triangles: they cannot be hit and have no normal.
    let mut keep_t = Vec::with_capacity(raw.triangles.len());
    let mut keep_f = Vec::with_capacity(raw.triangles.len());
    for (t, f) in raw.triangles.iter().zip(&raw.face_of) {
        let n = (t[1] - t[0]).cross(t[2] - t[0]);
        if t.iter().all(|v| v.is_finite()) && n.length_squared() > 0.0 {
            keep_t.push(*t);
            keep_f.push(*f);
        } else {
            raw.dropped_degenerate += 1;
        }
    }
    raw.triangles = keep_t;
    raw.face_of = keep_f;
    if raw.triangles.is_empty() {
        return Err(format!("{}: no usable triangles", path.display()));
    }
    Ok(raw)
}

fn load_obj(path: &Path) -> Result<RawMesh, String> {
    let opts = tobj::LoadOptions {
        triangulate: true,
        single_index: false,
        ..Default::default()
    };
    let (models, _) =
        tobj::load_obj(path, &opts).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut raw = RawMesh {
        triangles: Vec::new(),
        face_of: Vec::new(),
        face_names: Vec::new(),
        dropped_degenerate: 0,
    };
    for m in models {
        let face = match raw.face_names.iter().position(|n| *n == m.name) {
            Some(i) => i,
            None => {
                raw.face_names.push(m.name.clone());
                raw.face_names.len() - 1
            }
        };
        let p = &m.mesh.positions;
        let vertex = |i: u32| -> Result<DVec3, String> {
            let i = i as usize * 3;
            p.get(i..i + 3)
                .map(|v| DVec3::new(f64::from(v[0]), f64::from(v[1]), f64::from(v[2])))
                .ok_or_else(|| {
                    format!(
                        "{}: group `{}` refers to a missing vertex",
                        path.display(),
                        m.name
                    )
                })
        };
        for tri in m.mesh.indices.chunks(3) {
            if tri.len() == 3 {
                raw.triangles
                    .push([vertex(tri[0])?, vertex(tri[1])?, vertex(tri[2])?]);
                raw.face_of.push(face as u16);
            }
        }
    }
    if raw.face_names.len() > usize::from(u16::MAX) {
        return Err(format!("{}: more than 65535 groups", path.display()));
    }
    Ok(raw)
}

fn load_stl(path: &Path) -> Result<RawMesh, String> {
    let mut f = std::fs::File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let stl = stl_io::read_stl(&mut f)
        .map_err(|e| format!("{}: not a readable STL file: {e}", path.display()))?;
    let v = |i: usize| -> Result<DVec3, String> {
        stl.vertices
            .get(i)
            .map(|p| DVec3::new(f64::from(p[0]), f64::from(p[1]), f64::from(p[2])))
            .ok_or_else(|| format!("{}: a triangle refers to a missing vertex", path.display()))
    };
    let mut raw = RawMesh {
        triangles: Vec::new(),
        face_of: Vec::new(),
        face_names: vec!["surface".into()],
        dropped_degenerate: 0,
    };
    for t in &stl.faces {
        raw.triangles
            .push([v(t.vertices[0])?, v(t.vertices[1])?, v(t.vertices[2])?]);
        raw.face_of.push(0);
    }
    Ok(raw)
}

/// Edges used by other than exactly two triangles (a closed, manifold mesh has none), and
/// the mesh's signed volume (positive when the winding is outward).
pub fn closure(triangles: &[[DVec3; 3]]) -> (usize, f64) {
    let key = |p: DVec3| (p.x.to_bits(), p.y.to_bits(), p.z.to_bits());
    type Point = (u64, u64, u64);
    let mut edges: HashMap<(Point, Point), i32> = HashMap::new();
    let mut volume = 0.0;
    for t in triangles {
        for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
            let (ka, kb) = (key(a), key(b));
            let k = if ka < kb { (ka, kb) } else { (kb, ka) };
            *edges.entry(k).or_insert(0) += 1;
        }
        volume += t[0].dot(t[1].cross(t[2])) / 6.0;
    }
    (edges.values().filter(|&&n| n != 2).count(), volume)
}

impl Mesh {
    /// Build from world-space triangles.
    pub fn build(triangles: Vec<[DVec3; 3]>, face_of: Vec<u16>) -> Mesh {
        let normals = triangles
            .iter()
            .map(|t| (t[1] - t[0]).cross(t[2] - t[0]).normalize_or_zero())
            .collect();
        let mut counts: HashMap<u16, u32> = HashMap::new();
        let index_in_face = face_of
            .iter()
            .map(|f| {
                let c = counts.entry(*f).or_insert(0);
                *c += 1;
                *c - 1
            })
            .collect();
        let aabbs: Vec<Aabb> = triangles
            .iter()
            .map(|t| {
                let lo = t[0].min(t[1]).min(t[2]);
                let hi = t[0].max(t[1]).max(t[2]);
                let pad = (hi - lo)
                    .max_element()
                    .max(lo.abs().max(hi.abs()).max_element())
                    * 1e-6
                    + 1e-9;
                Aabb::new(
                    Vec3A::new(
                        (lo.x - pad) as f32,
                        (lo.y - pad) as f32,
                        (lo.z - pad) as f32,
                    ),
                    Vec3A::new(
                        (hi.x + pad) as f32,
                        (hi.y + pad) as f32,
                        (hi.z + pad) as f32,
                    ),
                )
            })
            .collect();
        let bvh = obvhs::cwbvh::builder::build_cwbvh(
            &aabbs,
            obvhs::BvhBuildParams::medium_build(),
            &mut std::time::Duration::default(),
        );
        Mesh {
            triangles,
            normals,
            face_of,
            index_in_face,
            bvh,
        }
    }

    /// Nearest triangle hit with `t` in `(t_min, t_max)`: `(t, triangle)`.
    pub fn intersect(&self, o: DVec3, d: DVec3, t_min: f64, t_max: f64) -> Option<(f64, usize)> {
        // The f32 traversal culls a triangle met within ~1e-6 of the origin's scale (a ray
        // leaving one face of a box next to its edge, 3e-5 mm from the next face: issue 31's
        // stability run found it). It starts `back` behind the origin instead: culling only,
        // every candidate is tested in f64 from the true origin.
        let back = 1e-4 * (1.0 + o.abs().max_element());
        let start = o - back * d;
        let ray = Ray::new(
            Vec3A::new(start.x as f32, start.y as f32, start.z as f32),
            Vec3A::new(d.x as f32, d.y as f32, d.z as f32),
            0.0,
            if t_max.is_finite() {
                ((t_max + back) * (1.0 + 1e-6)) as f32 + 1e-6
            } else {
                f32::INFINITY
            },
        );
        let mut best: Option<(f64, usize)> = None;
        let mut hit = RayHit::none();
        self.bvh.ray_traverse(ray, &mut hit, |_, id| {
            let tri = self.bvh.primitive_indices[id] as usize;
            match watertight(o, d, &self.triangles[tri]) {
                Some(t) if t > t_min && t < t_max && best.is_none_or(|b| t < b.0) => {
                    best = Some((t, tri));
                    // Widen a little: the f32 traversal must not cull a slightly nearer f64 hit.
                    ((t + back) * (1.0 + 1e-6)) as f32 + 1e-6
                }
                _ => f32::INFINITY,
            }
        });
        best
    }
}

/// Watertight ray/triangle intersection (Woop, Benthin, Wald 2013) in f64: the distance
/// `t` along `d` (any sign), or `None` when the ray's line misses the triangle.
pub fn watertight(o: DVec3, d: DVec3, tri: &[DVec3; 3]) -> Option<f64> {
    let ad = d.abs();
    let kz = if ad.x > ad.y {
        if ad.x > ad.z { 0 } else { 2 }
    } else if ad.y > ad.z {
        1
    } else {
        2
    };
    let mut kx = (kz + 1) % 3;
    let mut ky = (kx + 1) % 3;
    if d[kz] < 0.0 {
        std::mem::swap(&mut kx, &mut ky);
    }
    let (sx, sy, sz) = (d[kx] / d[kz], d[ky] / d[kz], 1.0 / d[kz]);
    let a = tri[0] - o;
    let b = tri[1] - o;
    let c = tri[2] - o;
    let (ax, ay) = (a[kx] - sx * a[kz], a[ky] - sy * a[kz]);
    let (bx, by) = (b[kx] - sx * b[kz], b[ky] - sy * b[kz]);
    let (cx, cy) = (c[kx] - sx * c[kz], c[ky] - sy * c[kz]);
    let u = cx * by - cy * bx;
    let v = ax * cy - ay * cx;
    let w = bx * ay - by * ax;
    if (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0) {
        return None;
    }
    let det = u + v + w;
    if det == 0.0 {
        return None;
    }
    let t = (u * sz * a[kz] + v * sz * b[kz] + w * sz * c[kz]) / det;
    Some(t)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube() -> Vec<[DVec3; 3]> {
        let v = |x: f64, y: f64, z: f64| DVec3::new(x, y, z);
        let c = [
            v(-1., -1., -1.),
            v(1., -1., -1.),
            v(1., 1., -1.),
            v(-1., 1., -1.),
            v(-1., -1., 1.),
            v(1., -1., 1.),
            v(1., 1., 1.),
            v(-1., 1., 1.),
        ];
        let quads = [
            [0, 3, 2, 1],
            [4, 5, 6, 7],
            [0, 1, 5, 4],
            [2, 3, 7, 6],
            [1, 2, 6, 5],
            [0, 4, 7, 3],
        ];
        quads
            .iter()
            .flat_map(|q| [[c[q[0]], c[q[1]], c[q[2]]], [c[q[0]], c[q[2]], c[q[3]]]])
            .collect()
    }

    #[test]
    fn cube_is_closed_and_outward() {
        let (open, volume) = closure(&cube());
        assert_eq!(open, 0);
        assert!((volume - 8.0).abs() < 1e-12);
        let mut t = cube();
        t.pop();
        assert_eq!(closure(&t).0, 3);
    }

    /// Rays from the centre aimed exactly at vertices, edge midpoints and face centres all
    /// hit the cube at the right distance: no leak through shared edges.
    #[test]
    fn no_leaks_through_edges_and_vertices() {
        let tris = cube();
        let n = tris.len();
        let mesh = Mesh::build(tris, vec![0; n]);
        let mut targets = Vec::new();
        for x in [-1.0, 0.0, 1.0] {
            for y in [-1.0, 0.0, 1.0] {
                for z in [-1.0, 0.0, 1.0] {
                    if (x, y, z) != (0.0, 0.0, 0.0) {
                        targets.push(DVec3::new(x, y, z));
                    }
                }
            }
        }
        for origin in [DVec3::ZERO, DVec3::new(0.1, -0.2, 0.3)] {
            for t in &targets {
                let d = (*t - origin).normalize_or_zero();
                let (dist, tri) = mesh
                    .intersect(origin, d, 1e-9, f64::INFINITY)
                    .unwrap_or_else(|| panic!("leak towards {t}"));
                let p = origin + dist * d;
                assert!(
                    (p.abs().max_element() - 1.0).abs() < 1e-9,
                    "hit {p} not on the cube (tri {tri})"
                );
            }
        }
    }
}
#[cfg(test)]
mod near_origin {
    use super::*;

    /// A ray that leaves a box's -x face 2.6e-5 mm from its edge with the -z face must meet
    /// the -z face (3.8e-5 mm on): the f32 traversal culled it before it started behind the
    /// origin, and the ray left the closed mirror box (a ray of
    /// `mirror_enclosures_keep_every_ray_for_thousands_of_bounces`, seed 3).
    #[test]
    fn the_bvh_finds_a_face_next_to_the_origin() {
        let h = DVec3::new(30.0, 20.0, 10.0);
        let n = 4;
        let mut tris = Vec::new();
        for axis in 0..3 {
            for sign in [-1.0, 1.0] {
                let w =
                    DVec3::from_array(std::array::from_fn(|i| if i == axis { sign } else { 0.0 }));
                let u = DVec3::from_array(std::array::from_fn(|i| {
                    if i == (axis + 1) % 3 { 1.0 } else { 0.0 }
                }));
                let v = w.cross(u);
                let at = |i: usize, j: usize| {
                    let (a, b) = (
                        i as f64 / n as f64 * 2.0 - 1.0,
                        j as f64 / n as f64 * 2.0 - 1.0,
                    );
                    (w + a * u + b * v) * h
                };
                for i in 0..n {
                    for j in 0..n {
                        tris.push([at(i, j), at(i + 1, j), at(i + 1, j + 1)]);
                        tris.push([at(i, j), at(i + 1, j + 1), at(i, j + 1)]);
                    }
                }
            }
        }
        let m = Mesh::build(tris.clone(), vec![0; tris.len()]);
        let d = DVec3::new(27.085, 17.247, -29.906).normalize_or_zero();
        for dz in [-1e-5, 0.0, 1e-5, 2e-5] {
            let o = DVec3::new(-30.0, -7.601285, -9.999974 + dz);
            let brute = tris
                .iter()
                .enumerate()
                .filter_map(|(i, t)| watertight(o, d, t).filter(|t| *t > 1e-6).map(|t| (t, i)))
                .min_by(|a, b| a.0.total_cmp(&b.0));
            assert!(brute.is_some_and(|b| b.0 < 1e-4));
            assert_eq!(m.intersect(o, d, 1e-6, f64::INFINITY), brute, "dz {dz}");
        }
    }
}
