//! Coatings on faces, and the materials of their layers.
//!
//! - [`materials`]: the built-in coating materials (dielectrics and metals, each with its
//!   source) and users' own tables;
//! - [`film`]: the characteristic-matrix method for a stack of layers;
//! - this file: the coating kinds a scene names (ideal, stack, measured table) and how each
//!   gives the s and p amplitudes of a ray's interface.

pub mod film;
pub mod materials;

use num_complex::Complex64;

use crate::optics::Amplitudes;
pub use film::Layer;
pub use materials::Material;

/// One layer of a stack: a material (index into the scene's coating materials) and its
/// physical thickness.
#[derive(Debug, Clone, PartialEq)]
pub struct StackLayer {
    pub material: u16,
    pub thickness_nm: f64,
}

/// Measured powers over a grid of wavelength and angle of incidence.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredTable {
    /// Increasing wavelengths (nm) and angles (degrees, in the medium the light comes from).
    pub nm: Vec<f64>,
    pub deg: Vec<f64>,
    /// `[Rs, Rp, Ts, Tp]` at `(nm[i], deg[j])`, row-major by wavelength.
    pub values: Vec<[f64; 4]>,
}

impl MeasuredTable {
    /// `[Rs, Rp, Ts, Tp]` interpolated bilinearly at `nm` and `deg` (clamped to the grid).
    pub fn at(&self, nm: f64, deg: f64) -> [f64; 4] {
        fn bracket(xs: &[f64], x: f64) -> (usize, usize, f64) {
            if xs.len() == 1 || x <= xs[0] {
                return (0, 0, 0.0);
            }
            let i = xs.partition_point(|v| *v < x);
            if i >= xs.len() {
                return (xs.len() - 1, xs.len() - 1, 0.0);
            }
            (i - 1, i, (x - xs[i - 1]) / (xs[i] - xs[i - 1]))
        }
        let (i0, i1, f) = bracket(&self.nm, nm);
        let (j0, j1, g) = bracket(&self.deg, deg);
        let w = self.deg.len();
        let v = |i: usize, j: usize| self.values[i * w + j];
        let mut out = [0.0; 4];
        for (k, o) in out.iter_mut().enumerate() {
            let a = v(i0, j0)[k] * (1.0 - g) + v(i0, j1)[k] * g;
            let b = v(i1, j0)[k] * (1.0 - g) + v(i1, j1)[k] * g;
            *o = a * (1.0 - f) + b * f;
        }
        out
    }
}

/// What a coating is.
#[derive(Debug, Clone, PartialEq)]
pub enum CoatingKind {
    /// Reflects `r` and transmits `t` of the power, for s and p alike; `1 - r - t` is
    /// absorbed.
    Ideal { r: f64, t: f64 },
    /// Layers in the order seen from the outside medium (the side the face's normal points
    /// to); light from inside meets them reversed.
    Stack { layers: Vec<StackLayer> },
    /// Measured Rs, Rp, Ts, Tp (the same from either side; phases as [`Amplitudes::ideal`]).
    Table(MeasuredTable),
}

/// A named coating.
#[derive(Debug, Clone, PartialEq)]
pub struct Coating {
    pub name: String,
    pub kind: CoatingKind,
}

impl Coating {
    /// The layers' complex indices and thicknesses at `nm`, in the order seen from outside.
    pub fn layers_at(&self, materials: &[Material], nm: f64) -> Vec<Layer> {
        match &self.kind {
            CoatingKind::Stack { layers } => layers
                .iter()
                .map(|l| Layer {
                    n: materials[usize::from(l.material)].index(nm),
                    thickness_nm: l.thickness_nm,
                })
                .collect(),
            _ => Vec::new(),
        }
    }
}

/// A coating made ready for one wavelength: what the tracer evaluates at each hit.
#[derive(Debug, Clone, PartialEq)]
pub enum Prepared {
    Ideal {
        r: f64,
        t: f64,
    },
    Stack {
        layers: Vec<Layer>,
        reversed: Vec<Layer>,
    },
    Table {
        table: MeasuredTable,
        nm: f64,
    },
}

impl Prepared {
    /// `coating` at `nm`.
    pub fn new(coating: &Coating, materials: &[Material], nm: f64) -> Prepared {
        match &coating.kind {
            CoatingKind::Ideal { r, t } => Prepared::Ideal { r: *r, t: *t },
            CoatingKind::Stack { .. } => {
                let layers = coating.layers_at(materials, nm);
                let mut reversed = layers.clone();
                reversed.reverse();
                Prepared::Stack { layers, reversed }
            }
            CoatingKind::Table(t) => Prepared::Table {
                table: t.clone(),
                nm,
            },
        }
    }

    /// The amplitudes of the coated interface from the medium of index `n_in` into `n_out`
    /// at the angle whose cosine is `cos_i`; `from_outside` says which way the layers are
    /// met; `nm` is the wavelength in vacuum.
    pub fn amplitudes(
        &self,
        n_in: f64,
        n_out: Complex64,
        cos_i: f64,
        from_outside: bool,
        nm: f64,
    ) -> Amplitudes {
        match self {
            Prepared::Ideal { r, t } => Amplitudes::ideal(*r, *t),
            Prepared::Stack { layers, reversed } => film::stack(
                n_in,
                if from_outside { layers } else { reversed },
                n_out,
                cos_i,
                nm,
            ),
            Prepared::Table { table, nm } => {
                let deg = cos_i.clamp(0.0, 1.0).acos().to_degrees();
                let [rs, rp, ts, tp] = table.at(*nm, deg);
                let mut a = Amplitudes::ideal(rs, ts);
                a.rp = Complex64::new(rp.max(0.0).sqrt(), 0.0);
                a.tp = Complex64::new(tp.max(0.0).sqrt(), 0.0);
                a.r_p = rp;
                a.t_p = tp;
                a
            }
        }
    }
}
