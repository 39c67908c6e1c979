//! Reflection, refraction and the Fresnel equations for uncoated dielectric interfaces.

use glam::DVec3;

/// Mirror `d` about the plane with unit normal `n` (either orientation).
pub fn reflect(d: DVec3, n: DVec3) -> DVec3 {
    d - 2.0 * d.dot(n) * n
}

/// Unpolarized Fresnel reflectance of a dielectric interface, light going from index `n1`
/// into `n2`, with `cos_i` the cosine of the angle of incidence (>= 0). 1 under TIR.
pub fn fresnel_dielectric(cos_i: f64, n1: f64, n2: f64) -> f64 {
    let cos_i = cos_i.clamp(0.0, 1.0);
    let sin_t = n1 / n2 * (1.0 - cos_i * cos_i).max(0.0).sqrt();
    if sin_t >= 1.0 {
        return 1.0;
    }
    let cos_t = (1.0 - sin_t * sin_t).max(0.0).sqrt();
    let rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t);
    let rp = (n2 * cos_i - n1 * cos_t) / (n2 * cos_i + n1 * cos_t);
    0.5 * (rs * rs + rp * rp)
}

/// Refract unit direction `d` through the interface with unit normal `n` facing the incident
/// side (`d.dot(n) < 0`), from index `n1` into `n2`. `None` under total internal reflection.
pub fn refract(d: DVec3, n: DVec3, n1: f64, n2: f64) -> Option<DVec3> {
    let eta = n1 / n2;
    let cos_i = -d.dot(n);
    let k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
    if k < 0.0 {
        return None;
    }
    Some(eta * d + (eta * cos_i - k.sqrt()) * n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fresnel_known_values() {
        // n = 1.5 from air: R(0) = 0.04, R(45 deg) = 0.0502399, R(80 deg) = 0.3877044.
        let r = |deg: f64| fresnel_dielectric(deg.to_radians().cos(), 1.0, 1.5);
        assert!((r(0.0) - 0.04).abs() < 1e-12);
        assert!((r(45.0) - 0.0502399).abs() < 5e-8);
        assert!((r(80.0) - 0.3877044).abs() < 5e-8);
        // At Brewster's angle the p-wave vanishes: R = rs^2 / 2.
        let brewster = 1.5f64.atan();
        let cos_i = brewster.cos();
        let cos_t = (1.0 - (brewster.sin() / 1.5).powi(2)).sqrt();
        let rs = (cos_i - 1.5 * cos_t) / (cos_i + 1.5 * cos_t);
        assert!((fresnel_dielectric(cos_i, 1.0, 1.5) - rs * rs / 2.0).abs() < 1e-12);
    }

    #[test]
    fn snell_and_total_internal_reflection() {
        let n = DVec3::Z;
        for deg in [0.0f64, 10.0, 30.0, 60.0, 89.0] {
            let th = deg.to_radians();
            let d = DVec3::new(th.sin(), 0.0, -th.cos());
            let t = refract(d, n, 1.0, 1.5).expect("no TIR into the denser medium");
            assert!((t.length() - 1.0).abs() < 1e-12);
            assert!(
                (t.x - th.sin() / 1.5).abs() < 1e-12,
                "Snell: sin t = sin i / n"
            );
        }
        let critical = (1.0f64 / 1.5).asin();
        let at = |th: f64| DVec3::new(th.sin(), 0.0, -th.cos());
        assert!(refract(at(critical - 1e-6), n, 1.5, 1.0).is_some());
        assert!(refract(at(critical + 1e-6), n, 1.5, 1.0).is_none());
        assert_eq!(fresnel_dielectric((critical + 1e-6).cos(), 1.5, 1.0), 1.0);
        assert!(fresnel_dielectric((critical - 1e-3).cos(), 1.5, 1.0) < 1.0);
    }
}
