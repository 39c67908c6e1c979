//! Resolution of `[[surfaces]]`: what each kind of surface needs, checked.

use glam::DVec3;
use toml::Spanned;

use super::coatings::Library;
use super::context::{Ctx, lookup};
use super::model::SurfaceKind;
use super::raw::RawSurface;
use crate::coating::CoatingKind;
use crate::error::{Result, unknown};

/// The surface kinds a scene may name.
pub(super) const KINDS: [&str; 8] = [
    "fresnel",
    "mirror",
    "lambertian",
    "absorber",
    "transparent",
    "mixture",
    "polarizer",
    "waveplate",
];

/// The kind of surface `s`; `lib` resolves metals and coatings by name.
pub(super) fn resolve_surface(
    ctx: &Ctx,
    s: &Spanned<RawSurface>,
    lib: &mut Library,
) -> Result<SurfaceKind> {
    let span = s.span();
    let s = s.get_ref();
    let kind = s.kind.get_ref().as_str();
    // Keys that only some kinds take.
    let only = |present: bool, key: &str, kinds: &str| -> Result<()> {
        if present {
            ctx.err(
                span.clone(),
                format!("`{key}` applies to {kinds}, not to a `{kind}` surface"),
            )
        } else {
            Ok(())
        }
    };
    if kind != "mirror" {
        only(s.metal.is_some(), "metal", "mirrors")?;
        only(
            s.coating.is_some(),
            "coating",
            "metal mirrors (faces take `coating` on the object)",
        )?;
    }
    if kind != "polarizer" {
        only(s.axis.is_some(), "axis", "polarizers")?;
    }
    if kind != "waveplate" {
        only(s.fast_axis.is_some(), "fast_axis", "wave plates")?;
        only(
            s.retardance_waves.is_some(),
            "retardance_waves",
            "wave plates",
        )?;
    }
    let axis = |v: &Option<Spanned<[f64; 3]>>, what: &str| -> Result<DVec3> {
        match v {
            Some(a) => ctx.unit_vector(a, what),
            None => Ok(DVec3::X),
        }
    };
    Ok(match kind {
        "fresnel" => SurfaceKind::Fresnel,
        "mirror" => match (&s.metal, &s.reflectance) {
            (Some(_), Some(r)) => {
                return ctx.err(
                    r.span(),
                    "a mirror has a `reflectance` or a `metal`, not both",
                );
            }
            (Some(m), None) => {
                let metal = lib.material(ctx, m)?;
                let coating = match &s.coating {
                    None => None,
                    Some(c) => {
                        let names: Vec<&str> =
                            lib.coatings.iter().map(|c| c.name.as_str()).collect();
                        let id = lookup(ctx, "coating", c, &names)?;
                        if !matches!(
                            lib.coatings[usize::from(id)].kind,
                            CoatingKind::Stack { .. }
                        ) {
                            return ctx.err(c.span(), "a metal mirror's coating must be a `stack` (its layers lie on the metal)");
                        }
                        Some(id)
                    }
                };
                SurfaceKind::MetalMirror { metal, coating }
            }
            (None, _) => {
                if let Some(c) = &s.coating {
                    return ctx.err(
                        c.span(),
                        "a mirror's `coating` lies on a `metal`: name the metal too",
                    );
                }
                SurfaceKind::Mirror {
                    reflectance: ctx.fraction(s.reflectance.as_ref(), "reflectance", span)?,
                }
            }
        },
        "lambertian" => SurfaceKind::Lambertian {
            reflectance: ctx.fraction(s.reflectance.as_ref(), "reflectance", span)?,
        },
        "absorber" => SurfaceKind::Absorber,
        "transparent" => SurfaceKind::Transparent,
        "mixture" => {
            let (sp, di, tr) = (
                s.specular.unwrap_or(0.0),
                s.diffuse.unwrap_or(0.0),
                s.transmit.unwrap_or(0.0),
            );
            if [sp, di, tr].iter().any(|x| !(0.0..=1.0).contains(x)) || sp + di + tr > 1.0 + 1e-12 {
                return ctx.err(span, "mixture probabilities `specular`, `diffuse`, `transmit` must each be in [0, 1] and sum to at most 1 (the rest is absorbed)");
            }
            SurfaceKind::Mixture {
                specular: sp,
                diffuse: di,
                transmit: tr,
            }
        }
        "polarizer" => SurfaceKind::Polarizer {
            axis: axis(&s.axis, "axis")?,
        },
        "waveplate" => {
            let Some(w) = &s.retardance_waves else {
                return ctx.err(
                    span,
                    "a wave plate needs `retardance_waves` (0.25: quarter-wave, 0.5: half-wave)",
                );
            };
            if !w.get_ref().is_finite() {
                return ctx.err(w.span(), "`retardance_waves` must be finite");
            }
            SurfaceKind::WavePlate {
                fast_axis: axis(&s.fast_axis, "fast_axis")?,
                waves: *w.get_ref(),
            }
        }
        other => return ctx.err(s.kind.span(), unknown("surface kind", other, &KINDS)),
    })
}
