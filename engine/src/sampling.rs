//! Sampling routines, each with its pdf. `u` is uniform on `[0, 1)^2`; pdfs of directions are
//! with respect to solid angle (1/sr), pdfs of points with respect to area.

use std::f64::consts::PI;

use glam::DVec3;

/// Uniform direction on the unit sphere.
pub fn sample_uniform_sphere(u: [f64; 2]) -> DVec3 {
    let z = 1.0 - 2.0 * u[0];
    let r = (1.0 - z * z).max(0.0).sqrt();
    let phi = 2.0 * PI * u[1];
    DVec3::new(r * phi.cos(), r * phi.sin(), z)
}

/// Pdf of [`sample_uniform_sphere`]: 1/(4 pi).
pub fn uniform_sphere_pdf() -> f64 {
    1.0 / (4.0 * PI)
}

/// Uniform direction in the cone of half angle `acos(cos_max)` around +z.
pub fn sample_uniform_cone(u: [f64; 2], cos_max: f64) -> DVec3 {
    let z = 1.0 - u[0] * (1.0 - cos_max);
    let r = (1.0 - z * z).max(0.0).sqrt();
    let phi = 2.0 * PI * u[1];
    DVec3::new(r * phi.cos(), r * phi.sin(), z)
}

/// Pdf of [`sample_uniform_cone`] inside the cone (zero outside).
pub fn uniform_cone_pdf(cos_max: f64) -> f64 {
    1.0 / (2.0 * PI * (1.0 - cos_max))
}

/// Cosine-weighted direction on the hemisphere around +z (Malley: a disc point lifted).
pub fn sample_cosine_hemisphere(u: [f64; 2]) -> DVec3 {
    let d = sample_concentric_disc(u);
    DVec3::new(
        d[0],
        d[1],
        (1.0 - d[0] * d[0] - d[1] * d[1]).max(0.0).sqrt(),
    )
}

/// Pdf of [`sample_cosine_hemisphere`] for a direction with `cos_theta` to +z.
pub fn cosine_hemisphere_pdf(cos_theta: f64) -> f64 {
    cos_theta.max(0.0) / PI
}

/// Uniform point on the unit disc (Shirley-Chiu concentric map); pdf 1/pi per unit area.
pub fn sample_concentric_disc(u: [f64; 2]) -> [f64; 2] {
    let (a, b) = (2.0 * u[0] - 1.0, 2.0 * u[1] - 1.0);
    if a == 0.0 && b == 0.0 {
        return [0.0, 0.0];
    }
    let (r, theta) = if a.abs() > b.abs() {
        (a, PI / 4.0 * (b / a))
    } else {
        (b, PI / 2.0 - PI / 4.0 * (a / b))
    };
    [r * theta.cos(), r * theta.sin()]
}

/// An orthonormal frame `(t, b)` completing unit vector `n` (Duff et al. 2017).
pub fn frame(n: DVec3) -> (DVec3, DVec3) {
    let sign = 1.0f64.copysign(n.z);
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    (
        DVec3::new(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x),
        DVec3::new(b, sign + n.y * n.y * a, -n.y),
    )
}

/// `local` (z along `n`) in world coordinates.
pub fn to_world(local: DVec3, n: DVec3) -> DVec3 {
    let (t, b) = frame(n);
    t * local.x + b * local.y + n * local.z
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Rng;

    /// Chi-square statistic of `counts` against `expected` (bins with expectation < 5 are
    /// pooled), and its degrees of freedom.
    fn chi_square(counts: &[f64], expected: &[f64]) -> (f64, usize) {
        let (mut chi, mut dof, mut pool_c, mut pool_e) = (0.0, 0usize, 0.0, 0.0);
        for (&c, &e) in counts.iter().zip(expected) {
            if e < 5.0 {
                pool_c += c;
                pool_e += e;
            } else {
                chi += (c - e) * (c - e) / e;
                dof += 1;
            }
        }
        if pool_e > 0.0 {
            chi += (pool_c - pool_e) * (pool_c - pool_e) / pool_e;
            dof += 1;
        }
        (chi, dof - 1)
    }

    /// Upper 1e-4 tail bound of chi-square with `dof` degrees of freedom (Wilson-Hilferty).
    fn chi_square_limit(dof: usize) -> f64 {
        let k = dof as f64;
        let z = 3.719; // one-sided p = 1e-4
        k * (1.0 - 2.0 / (9.0 * k) + z * (2.0 / (9.0 * k)).sqrt()).powi(3)
    }

    /// Bin sampled directions over (cos theta, phi) and compare with the pdf integrated over
    /// each bin (midpoint rule on a fine sub-grid).
    fn check_directions(sample: impl Fn([f64; 2]) -> DVec3, pdf: impl Fn(DVec3) -> f64) {
        let (nt, np, n) = (20usize, 20usize, 400_000usize);
        let mut counts = vec![0.0; nt * np];
        let mut rng = Rng::for_chunk(42, 0);
        for _ in 0..n {
            let d = sample(rng.uniform2());
            assert!((d.length() - 1.0).abs() < 1e-9);
            let ct = ((d.z + 1.0) / 2.0 * nt as f64).min(nt as f64 - 1.0) as usize;
            let phi = d.y.atan2(d.x).rem_euclid(2.0 * PI);
            let cp = (phi / (2.0 * PI) * np as f64).min(np as f64 - 1.0) as usize;
            counts[ct * np + cp] += 1.0;
        }
        // Fine in z, where a pdf may jump (a cone's edge): the midpoint rule's error in a bin
        // that holds the jump is at most 1/(2 sub_z) of the bin, far below its noise.
        let (sub_z, sub_phi) = (1024, 4);
        let mut expected = vec![0.0; nt * np];
        for i in 0..nt {
            for j in 0..np {
                let mut acc = 0.0;
                for a in 0..sub_z {
                    for b in 0..sub_phi {
                        let z =
                            -1.0 + 2.0 * (i as f64 + (a as f64 + 0.5) / sub_z as f64) / nt as f64;
                        let phi =
                            2.0 * PI * (j as f64 + (b as f64 + 0.5) / sub_phi as f64) / np as f64;
                        let r = (1.0 - z * z).sqrt();
                        acc += pdf(DVec3::new(r * phi.cos(), r * phi.sin(), z));
                    }
                }
                // Solid angle of a bin: (2/nt) * (2 pi/np).
                expected[i * np + j] = acc / (sub_z * sub_phi) as f64
                    * (2.0 / nt as f64)
                    * (2.0 * PI / np as f64)
                    * n as f64;
            }
        }
        let (chi, dof) = chi_square(&counts, &expected);
        assert!(
            chi < chi_square_limit(dof),
            "chi-square {chi} with {dof} dof"
        );
    }

    #[test]
    fn uniform_sphere_matches_pdf() {
        check_directions(sample_uniform_sphere, |_| uniform_sphere_pdf());
    }

    #[test]
    fn cone_matches_pdf() {
        let cos_max = (30f64).to_radians().cos();
        check_directions(
            |u| sample_uniform_cone(u, cos_max),
            |d| {
                if d.z >= cos_max {
                    uniform_cone_pdf(cos_max)
                } else {
                    0.0
                }
            },
        );
    }

    #[test]
    fn cosine_hemisphere_matches_pdf() {
        check_directions(sample_cosine_hemisphere, |d| cosine_hemisphere_pdf(d.z));
    }

    #[test]
    fn concentric_disc_is_uniform() {
        // Rings of equal area must get equal counts.
        let (rings, n) = (10usize, 200_000usize);
        let mut counts = vec![0.0; rings];
        let mut rng = Rng::for_chunk(3, 0);
        for _ in 0..n {
            let p = sample_concentric_disc(rng.uniform2());
            let r2 = p[0] * p[0] + p[1] * p[1];
            assert!(r2 <= 1.0 + 1e-12);
            counts[((r2 * rings as f64) as usize).min(rings - 1)] += 1.0;
        }
        let expected = vec![n as f64 / rings as f64; rings];
        let (chi, dof) = chi_square(&counts, &expected);
        assert!(chi < chi_square_limit(dof), "chi-square {chi}");
    }

    #[test]
    fn frame_is_orthonormal() {
        let mut rng = Rng::for_chunk(5, 0);
        for _ in 0..1000 {
            let n = sample_uniform_sphere(rng.uniform2());
            let (t, b) = frame(n);
            assert!(t.dot(n).abs() < 1e-12 && b.dot(n).abs() < 1e-12 && t.dot(b).abs() < 1e-12);
            assert!((t.length() - 1.0).abs() < 1e-12 && (b.length() - 1.0).abs() < 1e-12);
        }
    }
}
