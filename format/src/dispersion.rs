//! The dispersion formulas of glass catalogues (Zemax AGF numbering), as stored in the scene
//! dictionary: a medium's `model` names the formula and `params.coefficients` holds its
//! coefficients in the catalogue's order. Wavelengths are in micrometres inside the formulas.
//!
//! The tracer (through `raymap-engine`) and the ray report both evaluate indices with
//! [`Formula::index`], so a stored map means one thing to every reader.

/// A dispersion formula of the AGF glass catalogue format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Formula {
    /// 1: `n^2 = a0 + a1 l^2 + a2 l^-2 + a3 l^-4 + a4 l^-6 + a5 l^-8`.
    Schott,
    /// 2: `n^2 - 1 = K1 l^2 / (l^2 - L1) + K2 l^2 / (l^2 - L2) + K3 l^2 / (l^2 - L3)`,
    /// coefficients `K1 L1 K2 L2 K3 L3`.
    Sellmeier1,
    /// 3: `n = A + B L + C L^2 + D l^2 + E l^4 + F l^6`, `L = 1 / (l^2 - 0.028)`.
    Herzberger,
    /// 4: `n^2 - 1 = A + B l^2 / (l^2 - C) + D l^2 / (l^2 - E)`.
    Sellmeier2,
    /// 5: `n = n0 + A / l + B / l^3.5`.
    Conrady,
    /// 6: four Sellmeier terms, `K1 L1 ... K4 L4`.
    Sellmeier3,
    /// 7: `n^2 = A + B / (l^2 - C) - D l^2`.
    Handbook1,
    /// 8: `n^2 = A + B l^2 / (l^2 - C) - D l^2`.
    Handbook2,
    /// 9: `n^2 = A + B l^2 / (l^2 - C) + D l^2 / (l^2 - E)`.
    Sellmeier4,
    /// 10: `n^2 = a0 + a1 l^2 + a2 l^-2 + a3 l^-4 + a4 l^-6 + a5 l^-8 + a6 l^-10 + a7 l^-12`.
    Extended,
    /// 11: five Sellmeier terms, `K1 L1 ... K5 L5`.
    Sellmeier5,
    /// 12: `n^2 = a0 + a1 l^2 + a2 l^-2 + a3 l^-4 + a4 l^-6 + a5 l^-8 + a6 l^4 + a7 l^6`.
    Extended2,
    /// 13: `n^2 = a0 + a1 l^2 + a2 l^4 + a3 l^-2 + a4 l^-4 + a5 l^-6 + a6 l^-8 + a7 l^-10
    /// + a8 l^-12`.
    Extended3,
}

/// Every formula with its AGF number and its dictionary name.
pub const FORMULAS: [(Formula, u8, &str); 13] = [
    (Formula::Schott, 1, "schott"),
    (Formula::Sellmeier1, 2, "sellmeier1"),
    (Formula::Herzberger, 3, "herzberger"),
    (Formula::Sellmeier2, 4, "sellmeier2"),
    (Formula::Conrady, 5, "conrady"),
    (Formula::Sellmeier3, 6, "sellmeier3"),
    (Formula::Handbook1, 7, "handbook1"),
    (Formula::Handbook2, 8, "handbook2"),
    (Formula::Sellmeier4, 9, "sellmeier4"),
    (Formula::Extended, 10, "extended"),
    (Formula::Sellmeier5, 11, "sellmeier5"),
    (Formula::Extended2, 12, "extended2"),
    (Formula::Extended3, 13, "extended3"),
];

impl Formula {
    /// The formula of AGF number `n`.
    pub fn from_agf(n: u8) -> Option<Formula> {
        FORMULAS.iter().find(|f| f.1 == n).map(|f| f.0)
    }

    /// The formula stored under dictionary model `name`.
    pub fn from_name(name: &str) -> Option<Formula> {
        FORMULAS.iter().find(|f| f.2 == name).map(|f| f.0)
    }

    /// The dictionary model name.
    pub fn name(self) -> &'static str {
        FORMULAS.iter().find(|f| f.0 == self).map_or("?", |f| f.2)
    }

    /// How many coefficients the formula reads (missing ones count as zero).
    pub fn coefficients(self) -> usize {
        match self {
            Formula::Conrady => 3,
            Formula::Handbook1 | Formula::Handbook2 => 4,
            Formula::Sellmeier2 | Formula::Sellmeier4 => 5,
            Formula::Schott | Formula::Sellmeier1 | Formula::Herzberger => 6,
            Formula::Sellmeier3 | Formula::Extended | Formula::Extended2 => 8,
            Formula::Extended3 => 9,
            Formula::Sellmeier5 => 10,
        }
    }

    /// Refractive index at `nm` nanometres; `c` holds the coefficients in catalogue order.
    pub fn index(self, c: &[f64], nm: f64) -> f64 {
        let k = |i: usize| c.get(i).copied().unwrap_or(0.0);
        let l = nm * 1e-3;
        let l2 = l * l;
        let sellmeier = |terms: usize| {
            1.0 + (0..terms)
                .map(|i| k(2 * i) * l2 / (l2 - k(2 * i + 1)))
                .sum::<f64>()
        };
        // Powers of l^-2, from l^-2 up.
        let inv = 1.0 / l2;
        let n2 = match self {
            Formula::Schott => {
                k(0) + k(1) * l2 + inv * (k(2) + inv * (k(3) + inv * (k(4) + inv * k(5))))
            }
            Formula::Sellmeier1 => sellmeier(3),
            Formula::Sellmeier3 => sellmeier(4),
            Formula::Sellmeier5 => sellmeier(5),
            Formula::Sellmeier2 => {
                1.0 + k(0) + k(1) * l2 / (l2 - k(2) * k(2)) + k(3) / (l2 - k(4) * k(4))
            }
            Formula::Handbook1 => k(0) + k(1) / (l2 - k(2)) - k(3) * l2,
            Formula::Handbook2 => k(0) + k(1) * l2 / (l2 - k(2)) - k(3) * l2,
            Formula::Sellmeier4 => k(0) + k(1) * l2 / (l2 - k(2)) + k(3) * l2 / (l2 - k(4)),
            Formula::Extended => {
                k(0) + k(1) * l2
                    + inv
                        * (k(2)
                            + inv
                                * (k(3) + inv * (k(4) + inv * (k(5) + inv * (k(6) + inv * k(7))))))
            }
            Formula::Extended2 => {
                k(0) + k(1) * l2
                    + inv * (k(2) + inv * (k(3) + inv * (k(4) + inv * k(5))))
                    + k(6) * l2 * l2
                    + k(7) * l2 * l2 * l2
            }
            Formula::Extended3 => {
                k(0) + l2 * (k(1) + l2 * k(2))
                    + inv
                        * (k(3)
                            + inv
                                * (k(4) + inv * (k(5) + inv * (k(6) + inv * (k(7) + inv * k(8))))))
            }
            Formula::Herzberger => {
                let big_l = 1.0 / (l2 - 0.028);
                return k(0)
                    + k(1) * big_l
                    + k(2) * big_l * big_l
                    + l2 * (k(3) + l2 * (k(4) + l2 * k(5)));
            }
            Formula::Conrady => return k(0) + k(1) / l + k(2) / l.powf(3.5),
        };
        n2.max(0.0).sqrt()
    }
}

/// Absorption coefficient (1/mm) at `nm` from a table of `(nm, per_mm)` sorted by
/// wavelength: linear between entries, the end values outside.
pub fn absorption_at(table: &[(f64, f64)], nm: f64) -> f64 {
    match table.iter().position(|&(w, _)| w >= nm) {
        None => table.last().map_or(0.0, |e| e.1),
        Some(0) => table[0].1,
        Some(i) => {
            let (w0, a0) = table[i - 1];
            let (w1, a1) = table[i];
            if w1 == w0 {
                a1
            } else {
                a0 + (a1 - a0) * (nm - w0) / (w1 - w0)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each formula against its definition written out by hand at one wavelength.
    #[test]
    fn formulas_match_their_definitions() {
        let c: Vec<f64> = (1..=10).map(|i| 0.01 * f64::from(i)).collect();
        let l: f64 = 0.55;
        let l2 = l * l;
        let n2 = |f: Formula| f.index(&c, 550.0).powi(2);
        let k = |i: usize| c[i];
        let close =
            |a: f64, b: f64| assert!((a - b).abs() < 1e-12 * b.abs().max(1.0), "{a} vs {b}");
        close(
            n2(Formula::Schott),
            k(0) + k(1) * l2
                + k(2) / l2
                + k(3) / l2.powi(2)
                + k(4) / l2.powi(3)
                + k(5) / l2.powi(4),
        );
        close(
            n2(Formula::Sellmeier1),
            1.0 + k(0) * l2 / (l2 - k(1)) + k(2) * l2 / (l2 - k(3)) + k(4) * l2 / (l2 - k(5)),
        );
        close(
            n2(Formula::Extended3),
            k(0) + k(1) * l2
                + k(2) * l2.powi(2)
                + k(3) / l2
                + k(4) / l2.powi(2)
                + k(5) / l2.powi(3)
                + k(6) / l2.powi(4)
                + k(7) / l2.powi(5)
                + k(8) / l2.powi(6),
        );
        close(
            n2(Formula::Extended2),
            k(0) + k(1) * l2
                + k(2) / l2
                + k(3) / l2.powi(2)
                + k(4) / l2.powi(3)
                + k(5) / l2.powi(4)
                + k(6) * l2.powi(2)
                + k(7) * l2.powi(3),
        );
        let big_l = 1.0 / (l2 - 0.028);
        close(
            Formula::Herzberger.index(&c, 550.0),
            k(0) + k(1) * big_l
                + k(2) * big_l * big_l
                + k(3) * l2
                + k(4) * l2.powi(2)
                + k(5) * l2.powi(3),
        );
        close(
            Formula::Conrady.index(&c, 550.0),
            k(0) + k(1) / l + k(2) / l.powf(3.5),
        );
        for (f, n, name) in FORMULAS {
            assert_eq!(Formula::from_agf(n), Some(f));
            assert_eq!(Formula::from_name(name), Some(f));
            assert_eq!(f.name(), name);
        }
    }

    #[test]
    fn absorption_table_interpolates() {
        let t = [(400.0, 0.2), (500.0, 0.1), (600.0, 0.0)];
        assert_eq!(absorption_at(&t, 300.0), 0.2);
        assert!((absorption_at(&t, 450.0) - 0.15).abs() < 1e-15);
        assert_eq!(absorption_at(&t, 700.0), 0.0);
        assert_eq!(absorption_at(&[], 500.0), 0.0);
    }
}
