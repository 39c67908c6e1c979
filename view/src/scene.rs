//! The scene as the pictures and the glTF export draw it: the map's saved geometry
//! (`geometry.parquet`) and its detectors' rectangles (from the manifest).

use glam::DVec3;
use raymap_format::Manifest;
use raymap_format::geometry::Facet;

use crate::colour;

/// What a triangle belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Owner {
    Object(u16),
    Detector(u16),
}

/// One triangle to draw.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Triangle {
    pub owner: Owner,
    /// The owner as one number, to tell neighbours apart.
    pub object: u32,
    pub corners: [DVec3; 3],
    pub colour: [u8; 3],
}

impl Triangle {
    /// Unit normal by the winding (zero for a degenerate triangle).
    pub fn normal(&self) -> DVec3 {
        let [a, b, c] = self.corners;
        (b - a).cross(c - a).normalize_or_zero()
    }
}

/// Colour of detectors in pictures and glTF.
pub const DETECTOR_COLOUR: [u8; 3] = [60, 200, 120];

/// The scene's drawable surfaces.
#[derive(Debug, Clone, Default)]
pub struct SceneGeometry {
    pub facets: Vec<Facet>,
    /// Name of each owner, for glTF nodes.
    pub objects: Vec<String>,
    pub detectors: Vec<(String, [DVec3; 4])>,
    /// Points that the framing includes besides the surfaces: the sources' positions.
    pub points: Vec<DVec3>,
    /// The scene's bounding sphere, used to frame a map without geometry.
    pub bounds: Option<(DVec3, f64)>,
    /// Whether the map had saved geometry (older maps do not).
    pub has_geometry: bool,
}

impl SceneGeometry {
    /// The geometry of a map: `facets` as read from its `geometry.parquet` (`None`: the map
    /// predates it, only detectors are drawn).
    pub fn new(manifest: &Manifest, facets: Option<Vec<Facet>>) -> SceneGeometry {
        let scene = &manifest.scene;
        let v = DVec3::from_array;
        SceneGeometry {
            has_geometry: facets.is_some(),
            facets: facets.unwrap_or_default(),
            objects: scene.objects.iter().map(|o| o.name.clone()).collect(),
            detectors: scene
                .detectors
                .iter()
                .map(|d| {
                    let (o, u, w) = (v(d.origin), v(d.u_axis), v(d.v_axis));
                    (d.name.clone(), [o, o + u, o + u + w, o + w])
                })
                .collect(),
            points: scene
                .sources
                .iter()
                .filter_map(|s| {
                    let p = s.params.get("position")?.as_array()?;
                    let c: Vec<f64> = p.iter().filter_map(serde_json::Value::as_f64).collect();
                    (c.len() == 3).then(|| DVec3::new(c[0], c[1], c[2]))
                })
                .collect(),
            bounds: Some((v(scene.bounds.center), scene.bounds.radius)),
        }
    }

    /// Every triangle: objects' facets in their object's colour, then two per detector.
    pub fn triangles(&self) -> Vec<Triangle> {
        let mut out: Vec<Triangle> = self
            .facets
            .iter()
            .map(|f| Triangle {
                owner: Owner::Object(f.object),
                object: u32::from(f.object),
                corners: f.corners.map(|c| DVec3::from_array(c.map(f64::from))),
                colour: colour::category(usize::from(f.object)),
            })
            .collect();
        for (i, (_, q)) in self.detectors.iter().enumerate() {
            let id = u16::try_from(i).unwrap_or(u16::MAX);
            for corners in [[q[0], q[1], q[2]], [q[0], q[2], q[3]]] {
                out.push(Triangle {
                    owner: Owner::Detector(id),
                    object: 0x1_0000 + u32::from(id),
                    corners,
                    colour: DETECTOR_COLOUR,
                });
            }
        }
        out
    }

    /// Axis-aligned bounds of everything drawn; the scene's sphere when there is nothing.
    pub fn bounds(&self) -> (DVec3, DVec3) {
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        let triangles = self.triangles();
        if !triangles.is_empty() {
            for c in triangles
                .iter()
                .flat_map(|t| t.corners)
                .chain(self.points.iter().copied())
            {
                lo = lo.min(c);
                hi = hi.max(c);
            }
        }
        if lo.x.is_finite() {
            let pad = (hi - lo).max_element() * 0.04;
            return (lo - DVec3::splat(pad), hi + DVec3::splat(pad));
        }
        match self.bounds {
            Some((c, r)) => (c - DVec3::splat(r), c + DVec3::splat(r)),
            None => (DVec3::splat(-1.0), DVec3::splat(1.0)),
        }
    }
}
