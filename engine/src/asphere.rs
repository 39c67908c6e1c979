//! Rotationally symmetric lens surfaces: spheres, conics and even aspheres (Zemax
//! "STANDARD" and "EVENASPH"), intersected exactly in f64.
//!
//! The sag of a profile at radial distance `r` from its vertex is
//!
//! ```text
//! z(r) = c r^2 / (1 + sqrt(1 - (1 + k) c^2 r^2)) + a1 r^2 + a2 r^4 + ... + a8 r^16
//! ```
//!
//! with `c = 1 / radius` (0 for a flat base), conic constant `k` and the aspheric
//! coefficients `a1..a8`. A profile with `k = 0` and no aspheric term is a sphere and is
//! intersected in closed form by the lens (`shapes.rs`); every other profile goes through
//! [`Profile::intersect`]:
//!
//! 1. the ray is clipped to the cylinder `r <= clear` and to the slab of z that the sag can
//!    reach there (both bounds certified, see [`Profile::bounds`]);
//! 2. a branch-and-bound search over that interval, leftmost first, discards a piece only
//!    when `|f(a)| + |f(b)| > L (b - a)`, where `f(t)` is the ray's height above the surface
//!    and `L` a certified bound of `|f'|`: no root is ever discarded, so a ray that grazes the
//!    surface and crosses it twice within a micrometre still finds the first crossing;
//! 3. the first piece with a sign change is refined by the Illinois method with bisection
//!    steps, down to adjacent f64 values.

use glam::DVec3;

/// One surface of a lens element, about its vertex, in the element's frame (axis +z).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Profile {
    /// Signed radius of curvature of the base (positive: centre on the +z side); `None`
    /// for a flat base.
    pub radius: Option<f64>,
    /// Conic constant `k` (0 sphere, -1 paraboloid, < -1 hyperboloid, in (-1, 0) prolate and
    /// > 0 oblate ellipsoid).
    pub conic: f64,
    /// Coefficients of `r^2, r^4, ..., r^16`.
    pub aspheric: [f64; 8],
    /// Semi-diameter of the optical surface (the clear aperture).
    pub clear: f64,
}

impl Profile {
    /// A sphere (or flat) of semi-diameter `clear`.
    pub fn spherical(radius: Option<f64>, clear: f64) -> Profile {
        Profile {
            radius,
            conic: 0.0,
            aspheric: [0.0; 8],
            clear,
        }
    }

    /// Whether the profile is a sphere or a plane (closed-form intersection).
    pub fn is_spherical(&self) -> bool {
        self.conic == 0.0 && self.aspheric.iter().all(|a| *a == 0.0)
    }

    /// Curvature of the base, 1/mm.
    pub fn curvature(&self) -> f64 {
        self.radius.map_or(0.0, |r| 1.0 / r)
    }

    /// Whether the conic is defined out to `r` (`(1 + k) c^2 r^2 <= 1`).
    pub fn defined_at(&self, r: f64) -> bool {
        let c = self.curvature();
        (1.0 + self.conic) * c * c * r * r <= 1.0
    }

    /// Sag at squared radial distance `r2`.
    pub fn sag(&self, r2: f64) -> f64 {
        let c = self.curvature();
        let q = 1.0 - (1.0 + self.conic) * c * c * r2;
        let base = if c == 0.0 {
            0.0
        } else {
            c * r2 / (1.0 + q.max(0.0).sqrt())
        };
        base + poly(&self.aspheric, r2) * r2
    }

    /// `dz/dr / r` at squared radial distance `r2`: the normal is `(-g x, -g y, 1)`
    /// normalised (for a surface bounding material on its +z side, negated).
    pub fn slope_over_r(&self, r2: f64) -> f64 {
        let c = self.curvature();
        let q = (1.0 - (1.0 + self.conic) * c * c * r2).max(f64::MIN_POSITIVE);
        let mut g = c / q.sqrt();
        // d/dr of a_i r^(2i), divided by r: 2 i a_i r^(2i - 2).
        let mut p = 1.0;
        for (i, a) in self.aspheric.iter().enumerate() {
            g += 2.0 * (i as f64 + 1.0) * a * p;
            p *= r2;
        }
        g
    }

    /// Unit normal at local point `p` of the surface with vertex at `z = zv`, pointing to
    /// +z when `plus_z` (else to -z).
    pub fn normal(&self, p: DVec3, plus_z: bool) -> DVec3 {
        let g = self.slope_over_r(p.x * p.x + p.y * p.y);
        let n = DVec3::new(-g * p.x, -g * p.y, 1.0).normalize_or_zero();
        if plus_z { n } else { -n }
    }

    /// Certified bounds within the clear aperture: `(max |sag|, max |dz/dr|)`. Each term of
    /// the sag and of its slope grows in magnitude with `r` (the conic's for every `k`), so
    /// the sum of the terms' magnitudes at `r = clear` bounds them.
    pub fn bounds(&self) -> (f64, f64) {
        let rr = self.clear;
        let r2 = rr * rr;
        let c = self.curvature();
        let q = (1.0 - (1.0 + self.conic) * c * c * r2).max(0.0);
        let mut sag = if c == 0.0 {
            0.0
        } else {
            (c * r2 / (1.0 + q.sqrt())).abs()
        };
        let mut slope = if c == 0.0 {
            0.0
        } else if q > 0.0 {
            (c * rr / q.sqrt()).abs()
        } else {
            f64::INFINITY
        };
        let mut p = r2;
        for (i, a) in self.aspheric.iter().enumerate() {
            sag += (a * p).abs();
            slope += (2.0 * (i as f64 + 1.0) * a * p / rr.max(f64::MIN_POSITIVE)).abs();
            p *= r2;
        }
        (sag, slope)
    }

    /// The first `t` in `(t_min, t_max)` where the ray `o + t d` meets the profile with its
    /// vertex at `z = zv`, within the clear aperture.
    pub fn intersect(&self, o: DVec3, d: DVec3, zv: f64, t_min: f64, t_max: f64) -> Option<f64> {
        let (sag_bound, slope_bound) = self.bounds();
        let clear = self.clear;
        // 1. Inside the cylinder r <= clear.
        let qa = d.x * d.x + d.y * d.y;
        let qb = o.x * d.x + o.y * d.y;
        let qc = o.x * o.x + o.y * o.y - clear * clear;
        let (mut ta, mut tb) = if qa == 0.0 {
            if qc > 0.0 {
                return None;
            }
            (t_min, t_max)
        } else {
            let disc = qb * qb - qa * qc;
            if disc < 0.0 {
                return None;
            }
            let s = disc.sqrt();
            ((-qb - s) / qa, (-qb + s) / qa)
        };
        // 2. Inside the slab the sag can reach (a hair wider for the rounding of `sag`).
        let margin = 1e-9 * (1.0 + sag_bound + zv.abs());
        let (z0, z1) = (zv - sag_bound - margin, zv + sag_bound + margin);
        if d.z == 0.0 {
            if o.z < z0 || o.z > z1 {
                return None;
            }
        } else {
            let (s0, s1) = ((z0 - o.z) / d.z, (z1 - o.z) / d.z);
            ta = ta.max(s0.min(s1));
            tb = tb.min(s0.max(s1));
        }
        ta = ta.max(t_min);
        tb = tb.min(t_max);
        if ta >= tb || ta.is_nan() || tb.is_nan() {
            return None;
        }
        let f = |t: f64| {
            let x = o.x + t * d.x;
            let y = o.y + t * d.y;
            let r2 = x * x + y * y;
            (o.z + t * d.z - zv) - self.sag(r2)
        };
        let lipschitz = d.z.abs() + slope_bound * qa.sqrt();
        if !lipschitz.is_finite() {
            return None;
        }
        first_root(&f, ta, tb, lipschitz).filter(|&t| {
            let x = o.x + t * d.x;
            let y = o.y + t * d.y;
            t > t_min && t < t_max && x * x + y * y <= clear * clear
        })
    }
}

/// `a1 + a2 r2 + a3 r2^2 + ...` (Horner).
fn poly(a: &[f64; 8], r2: f64) -> f64 {
    a.iter().rev().fold(0.0, |acc, &c| acc * r2 + c)
}

/// The first root of `f` in `[ta, tb]`, where `|f'| <= lipschitz`.
fn first_root(f: &impl Fn(f64) -> f64, ta: f64, tb: f64, lipschitz: f64) -> Option<f64> {
    // Pieces narrower than this with a sign change are refined directly: three crossings
    // within 1/1024 of the span would mean a surface wavier than any lens.
    let refine_below = (tb - ta) / 1024.0;
    // Below this width a piece that cannot be excluded is a tangency (a touch, no crossing).
    let finest = 1e-12 * (1.0 + ta.abs().max(tb.abs()));
    let mut stack = vec![(ta, tb, f(ta), f(tb))];
    while let Some((a, b, fa, fb)) = stack.pop() {
        if fa == 0.0 {
            return Some(a);
        }
        let change = (fa < 0.0) != (fb < 0.0);
        if !change && fa.abs() + fb.abs() > lipschitz * (b - a) {
            continue;
        }
        if change && b - a <= refine_below {
            return Some(illinois(f, a, b, fa, fb));
        }
        if b - a <= finest {
            if change {
                return Some(illinois(f, a, b, fa, fb));
            }
            continue;
        }
        let m = 0.5 * (a + b);
        let fm = f(m);
        // Leftmost first: push the right half, then the left.
        stack.push((m, b, fm, fb));
        stack.push((a, m, fa, fm));
    }
    None
}

/// Refines a bracketed root (`fa`, `fb` of opposite signs) to adjacent f64 values: the
/// Illinois variant of regula falsi, with a bisection step whenever a step does not halve
/// the bracket.
fn illinois(f: &impl Fn(f64) -> f64, mut a: f64, mut b: f64, mut fa: f64, mut fb: f64) -> f64 {
    let mut side = 0i8;
    for _ in 0..100 {
        let width = b - a;
        let mut m = (a * fb - b * fa) / (fb - fa);
        if !(m > a && m < b) {
            m = 0.5 * (a + b);
        }
        if m <= a || m >= b {
            break;
        }
        let fm = f(m);
        if fm == 0.0 {
            return m;
        }
        if (fm < 0.0) == (fa < 0.0) {
            a = m;
            fa = fm;
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            b = m;
            fb = fm;
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
        if b - a > 0.5 * width {
            let mid = 0.5 * (a + b);
            if mid <= a || mid >= b {
                break;
            }
            let fmid = f(mid);
            if (fmid < 0.0) == (fa < 0.0) {
                a = mid;
                fa = fmid;
            } else {
                b = mid;
                fb = fmid;
            }
            side = 0;
        }
    }
    if fa.abs() <= fb.abs() { a } else { b }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sphere_t(o: DVec3, d: DVec3, zv: f64, r: f64, clear: f64) -> Option<f64> {
        // The first root of |p - (0, 0, zv + r)| = |r| on the vertex side, within `clear`.
        let c = DVec3::new(0.0, 0.0, zv + r);
        let oc = o - c;
        let b = oc.dot(d);
        let disc = b * b - (oc.dot(oc) - r * r);
        if disc < 0.0 {
            return None;
        }
        [-b - disc.sqrt(), -b + disc.sqrt()].into_iter().find(|&t| {
            let p = o + t * d;
            t > 1e-7 && (p.z - c.z) * r < 0.0 && p.x * p.x + p.y * p.y <= clear * clear
        })
    }

    /// `intersect` never checks `is_spherical`, so on spheres it runs the general search:
    /// it agrees with the closed form to 1e-12 mm, hits and misses alike.
    #[test]
    fn general_path_matches_closed_form_on_spheres() {
        let mut seed = 7u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for &r in &[22.0, -30.0, 10.5, -8.2] {
            let p = Profile::spherical(Some(r), 8.0);
            let mut hits = 0;
            for _ in 0..5000 {
                let o = DVec3::new(rnd() * 20.0 - 10.0, rnd() * 20.0 - 10.0, -15.0);
                let target = DVec3::new(rnd() * 16.0 - 8.0, rnd() * 16.0 - 8.0, rnd() * 4.0 - 2.0);
                let d = (target - o).normalize_or_zero();
                let want = sphere_t(o, d, 1.5, r, 8.0);
                let got = p.intersect(o, d, 1.5, 1e-7, f64::INFINITY);
                match (want, got) {
                    (Some(w), Some(g)) => {
                        hits += 1;
                        assert!((w - g).abs() < 1e-12 * (1.0 + w), "R {r}: {g} vs {w}");
                    }
                    (None, None) => {}
                    _ => panic!("R {r}, o {o}, d {d}: closed form {want:?}, iteration {got:?}"),
                }
            }
            assert!(hits > 1000, "{hits}");
        }
    }

    /// Grazing rays: a ray tangent to a sphere at height h, lowered by 1e-9 mm, crosses it
    /// twice a few micrometres apart; the first crossing is found.
    #[test]
    fn grazing_rays_find_both_crossings() {
        let r: f64 = 20.0;
        // Conic with a tiny k so the general path runs on a near-sphere.
        let p = Profile {
            radius: Some(r),
            conic: 1e-15,
            aspheric: [0.0; 8],
            clear: 15.0,
        };
        for h in [2.0, 6.0, 12.0] {
            // A ray in the yz plane tangent to the profile's circle at height h.
            let phi = (h / r).asin();
            let point = DVec3::new(0.0, r * phi.sin(), r - r * phi.cos());
            let tangent = DVec3::new(0.0, phi.cos(), phi.sin());
            let inward = DVec3::new(0.0, -phi.sin(), phi.cos());
            let o = point - 5.0 * tangent + 1e-9 * inward;
            let t = p
                .intersect(o, tangent, 0.0, 1e-7, f64::INFINITY)
                .expect("grazing hit");
            let closed = sphere_t(o, tangent, 0.0, r, 15.0).expect("closed form");
            assert!((t - closed).abs() < 1e-6, "h {h}: {t} vs {closed}");
            assert!(t < 5.0, "the first of the two crossings");
        }
    }

    #[test]
    fn paraboloid_normal_and_sag() {
        // k = -1: z = r^2 / (2 R).
        let p = Profile {
            radius: Some(50.0),
            conic: -1.0,
            aspheric: [0.0; 8],
            clear: 30.0,
        };
        for r in [0.0, 5.0, 20.0, 30.0] {
            assert!((p.sag(r * r) - r * r / 100.0).abs() < 1e-13);
        }
        let n = p.normal(DVec3::new(10.0, 0.0, 1.0), false);
        let want = DVec3::new(10.0 / 50.0, 0.0, -1.0).normalize_or_zero();
        assert!((n - want).length() < 1e-14);
        let (sag, slope) = p.bounds();
        assert!((sag - 9.0).abs() < 1e-12 && (slope - 0.6).abs() < 1e-12);
    }
}
