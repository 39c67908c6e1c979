//! What a ray report shows that the map does not store: the polarization state on each
//! segment, from the ray traced again ([`crate::tracer::retrace`]) out of the map's own
//! scene. Used by `raymap report --scene` and by the server's ray report.

use glam::DVec3;
use raymap_format::Manifest;
use raymap_format::report::RayReport;

use crate::dictionary::dictionary;
use crate::error::{Error, Result};
use crate::polarization::frame;
use crate::scene::Scene;
use crate::tracer::retrace;

/// A ray's polarization state after one vertex (on the segment that starts there; after
/// the last, on the arriving one). A ray is a pure state: its degree of polarization is 1.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PolarizationState {
    pub vertex: usize,
    /// The ellipse's azimuth from world x projected across the segment, toward `d x x`.
    pub azimuth_deg: f64,
    /// `atan` of the minor over the major axis, signed by the sense of turning (+45 is
    /// circular, turning from x toward `d x x`).
    pub ellipticity_deg: f64,
    /// Normalized Stokes `S1, S2, S3` in the same frame.
    pub stokes: [f64; 3],
}

/// Whether `scene` is the one the map of `manifest` was traced from (names, geometry and
/// materials as its dictionary records them).
pub fn is_scene_of(scene: &Scene, manifest: &Manifest) -> bool {
    dictionary(scene) == manifest.scene
}

/// Trace the ray of `report` (a ray of the map of `manifest`) again from `scene` and give
/// its state after each vertex. The history traced again must be the stored one (refused
/// otherwise, as is a scene that is not the map's).
pub fn polarization_states(
    scene: &Scene,
    manifest: &Manifest,
    report: &RayReport,
) -> Result<Vec<PolarizationState>> {
    let ray_id = report.ray_id;
    let stored: Vec<[f32; 3]> = report.vertices.iter().map(|v| v.position).collect();
    let refuse = |message: String| Error::Settings { message };
    if !is_scene_of(scene, manifest) {
        return Err(refuse(format!(
            "{}: not the scene this map was traced from (names, geometry or materials differ)",
            scene.path.display()
        )));
    }
    let run = manifest
        .runs
        .iter()
        .find(|run| ray_id >= run.first_ray_id && ray_id < run.first_ray_id + run.rays_requested)
        .ok_or_else(|| refuse(format!("ray {ray_id} is in no run of this map")))?;
    let (rec, fields) = retrace(scene, run, ray_id)?;
    let again: Vec<[f32; 3]> = rec.vertices.iter().map(|v| v.position).collect();
    if stored != again || fields.len() != rec.vertices.len() {
        return Err(refuse(format!(
            "ray {ray_id} traced again from {} does not follow its stored history (was the map traced with another version or options?)",
            scene.path.display()
        )));
    }
    let p = |q: [f32; 3]| DVec3::from_array(q.map(f64::from));
    Ok(fields
        .iter()
        .enumerate()
        .map(|(i, f)| {
            // The direction of the segment that starts here (the arriving one at the end).
            let (a, b) = if i + 1 < stored.len() {
                (i, i + 1)
            } else {
                (i.saturating_sub(1), i)
            };
            let d = (p(stored[b]) - p(stored[a])).normalize_or_zero();
            let (x, y) = frame(d, DVec3::X);
            let s = f.stokes(x, y);
            let s0 = s[0].max(f64::MIN_POSITIVE);
            PolarizationState {
                vertex: i,
                azimuth_deg: 0.5 * s[2].atan2(s[1]).to_degrees(),
                ellipticity_deg: 0.5 * (s[3] / s0).clamp(-1.0, 1.0).asin().to_degrees(),
                stokes: [s[1] / s0, s[2] / s0, s[3] / s0],
            }
        })
        .collect())
}
