//! Coating materials: complex refractive index `n + ik` against wavelength.
//!
//! The built-in set, each with its published source (all through the refractiveindex.info
//! database, CC0; the tables are in `data/`, thinned to at most ~150 rows between 0.19 and
//! 2.6 um where the source is denser):
//!
//! | name | model | source |
//! |---|---|---|
//! | MgF2 | Sellmeier, 0.2-7 um | Dodge, Appl. Opt. 23, 1980 (1984), ordinary ray |
//! | SiO2 | Sellmeier, 0.21-6.7 um | Malitson, JOSA 55, 1205 (1965), fused silica |
//! | Al2O3 | Sellmeier, 0.2-5 um | Malitson & Dodge, JOSA 62, 1405 (1972), ordinary ray |
//! | HfO2 | Cauchy, 0.2-2 um | Al-Kuhaili, Opt. Mat. 27, 383 (2004), e-beam film |
//! | TiO2 | n, k table | Siefke et al., Adv. Opt. Mater. 4, 1780 (2016), ALD film |
//! | Ta2O5 | n, k table | Gao, Lemarchand, Lequime, Opt. Express 20, 15734 (2012), film |
//! | ZrO2 | n, k table | Synowicki & Tiwald, Thin Solid Films 455, 248 (2004), bulk |
//! | Al | n, k table | Rakic, Appl. Opt. 34, 4755 (1995) |
//! | Ag, Au, Cu | n, k table | Johnson & Christy, Phys. Rev. B 6, 4370 (1972) |
//!
//! Tables are interpolated linearly in wavelength, for `n` and `k` apart; a wavelength
//! outside a material's range is refused when the scene loads (see `scene`).

use num_complex::Complex64;

/// How a material's index depends on wavelength.
#[derive(Debug, Clone, PartialEq)]
pub enum Dispersion {
    /// `n^2 = 1 + sum b_i l^2 / (l^2 - c_i^2)`, `l` and `c_i` in um (refractiveindex.info's
    /// formula 1).
    Sellmeier { b: Vec<f64>, c: Vec<f64> },
    /// `n = a + sum coef_i l^power_i`, `l` in um (formula 5).
    Cauchy { a: f64, terms: Vec<(f64, f64)> },
    /// Measured `n` and `k` at wavelengths `um` (increasing).
    Table {
        um: Vec<f64>,
        n: Vec<f64>,
        k: Vec<f64>,
    },
}

/// A named coating material.
#[derive(Debug, Clone, PartialEq)]
pub struct Material {
    pub name: String,
    /// Where its constants come from (a citation, or the user's file).
    pub source: String,
    pub dispersion: Dispersion,
    /// The wavelengths it is valid for, nm.
    pub range_nm: (f64, f64),
}

impl Material {
    /// The complex index `n + ik` at `nm` (clamped to the material's range; the scene
    /// refuses wavelengths outside it).
    pub fn index(&self, nm: f64) -> Complex64 {
        let l = nm.clamp(self.range_nm.0, self.range_nm.1) / 1000.0;
        match &self.dispersion {
            Dispersion::Sellmeier { b, c } => {
                let l2 = l * l;
                let n2 = 1.0
                    + b.iter()
                        .zip(c)
                        .map(|(b, c)| b * l2 / (l2 - c * c))
                        .sum::<f64>();
                Complex64::new(n2.max(0.0).sqrt(), 0.0)
            }
            Dispersion::Cauchy { a, terms } => Complex64::new(
                a + terms.iter().map(|(c, p)| c * l.powf(*p)).sum::<f64>(),
                0.0,
            ),
            Dispersion::Table { um, n, k } => {
                let i = um.partition_point(|x| *x < l).clamp(1, um.len().max(2) - 1);
                if um.len() == 1 {
                    return Complex64::new(n[0], k[0]);
                }
                let f = ((l - um[i - 1]) / (um[i] - um[i - 1])).clamp(0.0, 1.0);
                Complex64::new(
                    n[i - 1] + f * (n[i] - n[i - 1]),
                    k[i - 1] + f * (k[i] - k[i - 1]),
                )
            }
        }
    }

    /// A table material from rows of (nm, n, k), checked: at least one row, wavelengths
    /// increasing, `n > 0`, `k >= 0`, all finite.
    pub fn from_rows(
        name: &str,
        source: &str,
        rows: &[(f64, f64, f64)],
    ) -> std::result::Result<Material, String> {
        if rows.is_empty() {
            return Err("a material table needs at least one row of wavelength, n, k".into());
        }
        for (i, (nm, n, k)) in rows.iter().enumerate() {
            if !(nm.is_finite() && *nm > 0.0 && n.is_finite() && *n > 0.0 && k.is_finite())
                || *k < 0.0
            {
                return Err(format!(
                    "row {}: wavelength {nm} nm, n {n}, k {k}: wavelengths and n must be positive, k >= 0, all finite",
                    i + 1
                ));
            }
            if i > 0 && rows[i - 1].0 >= *nm {
                return Err(format!(
                    "row {}: wavelengths must increase ({} nm after {} nm)",
                    i + 1,
                    nm,
                    rows[i - 1].0
                ));
            }
        }
        Ok(Material {
            name: name.into(),
            source: source.into(),
            dispersion: Dispersion::Table {
                um: rows.iter().map(|r| r.0 / 1000.0).collect(),
                n: rows.iter().map(|r| r.1).collect(),
                k: rows.iter().map(|r| r.2).collect(),
            },
            range_nm: (rows[0].0, rows[rows.len() - 1].0),
        })
    }
}

/// The names of the built-in materials.
pub const BUILTIN: [&str; 11] = [
    "MgF2", "SiO2", "Al2O3", "HfO2", "TiO2", "Ta2O5", "ZrO2", "Al", "Ag", "Au", "Cu",
];

fn table(name: &str, text: &str) -> Material {
    let source = text
        .lines()
        .next()
        .unwrap_or("")
        .trim_start_matches('#')
        .trim()
        .to_string();
    let rows: Vec<(f64, f64, f64)> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f64> = l
                .split_whitespace()
                .map(|x| x.parse().expect("built-in table"))
                .collect();
            (v[0] * 1000.0, v[1], v[2])
        })
        .collect();
    Material::from_rows(name, &source, &rows).expect("built-in table")
}

/// The built-in material `name` (exact spelling, as in [`BUILTIN`]).
pub fn builtin(name: &str) -> Option<Material> {
    let sellmeier = |source: &str, range: (f64, f64), bc: [f64; 6]| Material {
        name: name.into(),
        source: source.into(),
        dispersion: Dispersion::Sellmeier {
            b: vec![bc[0], bc[2], bc[4]],
            c: vec![bc[1], bc[3], bc[5]],
        },
        range_nm: range,
    };
    Some(match name {
        "MgF2" => sellmeier(
            "M. J. Dodge, Refractive properties of magnesium fluoride, Appl. Opt. 23, 1980-1985 (1984), ordinary ray",
            (200.0, 7000.0),
            [0.48755108, 0.04338408, 0.39875031, 0.09461442, 2.3120353, 23.793604],
        ),
        "SiO2" => sellmeier(
            "I. H. Malitson, Interspecimen comparison of the refractive index of fused silica, J. Opt. Soc. Am. 55, 1205-1208 (1965)",
            (210.0, 6700.0),
            [0.6961663, 0.0684043, 0.4079426, 0.1162414, 0.8974794, 9.896161],
        ),
        "Al2O3" => sellmeier(
            "I. H. Malitson and M. J. Dodge, Refractive index and birefringence of synthetic sapphire, J. Opt. Soc. Am. 62, 1405 (1972), ordinary ray",
            (200.0, 5000.0),
            [1.4313493, 0.0726631, 0.65054713, 0.1193242, 5.3414021, 18.028251],
        ),
        "HfO2" => Material {
            name: name.into(),
            source: "M. F. Al-Kuhaili, Optical properties of hafnium oxide thin films and their application in energy-efficient windows, Opt. Mat. 27, 383-387 (2004), e-beam film".into(),
            dispersion: Dispersion::Cauchy {
                a: 1.875,
                terms: vec![(6.28e-3, -2.0), (5.80e-4, -4.0)],
            },
            range_nm: (200.0, 2000.0),
        },
        "TiO2" => table(name, include_str!("data/TiO2.txt")),
        "Ta2O5" => table(name, include_str!("data/Ta2O5.txt")),
        "ZrO2" => table(name, include_str!("data/ZrO2.txt")),
        "Al" => table(name, include_str!("data/Al.txt")),
        "Ag" => table(name, include_str!("data/Ag.txt")),
        "Au" => table(name, include_str!("data/Au.txt")),
        "Cu" => table(name, include_str!("data/Cu.txt")),
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_builtin_loads_and_gives_its_published_values() {
        for name in BUILTIN {
            let m = builtin(name).expect(name);
            let mid = m.index(550.0);
            assert!(mid.re > 0.0 && mid.im >= 0.0, "{name}: {mid}");
            assert!(!m.source.is_empty());
        }
        // Values printed by refractiveindex.info for these sources.
        let at = |name: &str, nm: f64| builtin(name).expect("built in").index(nm);
        assert!((at("SiO2", 587.6).re - 1.4585).abs() < 1e-4);
        assert!((at("MgF2", 550.0).re - 1.3786).abs() < 1e-3);
        assert!((at("Al2O3", 587.6).re - 1.7682).abs() < 1e-3);
        // Johnson & Christy's Ag at 0.5486 um: 0.06 + 3.586i (a row of the table).
        let ag = at("Ag", 548.6);
        assert!(
            (ag.re - 0.06).abs() < 1e-9 && (ag.im - 3.586).abs() < 1e-9,
            "{ag}"
        );
        assert!(builtin("Unobtainium").is_none());
    }
}
