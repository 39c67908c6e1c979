//! What every step of resolution shares: the file being read, located errors, checked
//! values, name lookups.

use std::path::Path;

use glam::DVec3;
use toml::Spanned;

use crate::error::{Error, Result, unknown};

pub(super) struct Ctx<'a> {
    pub(super) path: &'a Path,
    pub(super) text: &'a str,
}

impl Ctx<'_> {
    pub(super) fn err<T>(&self, span: std::ops::Range<usize>, msg: impl Into<String>) -> Result<T> {
        Err(Error::scene(self.path, self.text, Some(span), msg))
    }

    pub(super) fn finite<const N: usize>(
        &self,
        v: &Spanned<[f64; N]>,
        what: &str,
    ) -> Result<[f64; N]> {
        if v.get_ref().iter().all(|x| x.is_finite()) {
            Ok(*v.get_ref())
        } else {
            self.err(v.span(), format!("{what} must be finite numbers"))
        }
    }

    pub(super) fn positive(
        &self,
        v: Option<&Spanned<f64>>,
        what: &str,
        entry: std::ops::Range<usize>,
    ) -> Result<f64> {
        match v {
            None => self.err(entry, format!("missing `{what}`")),
            Some(s) if s.get_ref().is_finite() && *s.get_ref() > 0.0 => Ok(*s.get_ref()),
            Some(s) => self.err(
                s.span(),
                format!(
                    "`{what}` must be a positive finite number, not {}",
                    s.get_ref()
                ),
            ),
        }
    }

    pub(super) fn unit_vector(&self, v: &Spanned<[f64; 3]>, what: &str) -> Result<DVec3> {
        let a = self.finite(v, what)?;
        DVec3::from_array(a).try_normalize().map_or_else(
            || self.err(v.span(), format!("{what} must not be the zero vector")),
            Ok,
        )
    }

    pub(super) fn fraction(
        &self,
        v: Option<&Spanned<f64>>,
        what: &str,
        entry: std::ops::Range<usize>,
    ) -> Result<f64> {
        match v {
            None => self.err(entry, format!("missing `{what}`")),
            Some(s) if (0.0..=1.0).contains(s.get_ref()) => Ok(*s.get_ref()),
            Some(s) => self.err(
                s.span(),
                format!("`{what}` must be between 0 and 1, not {}", s.get_ref()),
            ),
        }
    }
}

pub(super) fn lookup(ctx: &Ctx, kind: &str, name: &Spanned<String>, names: &[&str]) -> Result<u16> {
    match names.iter().position(|n| *n == name.get_ref().as_str()) {
        Some(i) => Ok(i as u16),
        None => ctx.err(name.span(), unknown(kind, name.get_ref(), names)),
    }
}

pub(super) fn unique<'a>(
    ctx: &Ctx,
    kind: &str,
    names: impl Iterator<Item = &'a Spanned<String>>,
) -> Result<()> {
    let mut seen = std::collections::HashSet::new();
    for n in names {
        if n.get_ref().is_empty() {
            return ctx.err(n.span(), format!("a {kind} needs a non-empty name"));
        }
        if !seen.insert(n.get_ref().clone()) {
            return ctx.err(n.span(), format!("two {kind}s are named `{}`", n.get_ref()));
        }
    }
    Ok(())
}

/// An orthonormal pair spanning the plane perpendicular to `n`, with `v` as close to `up` as
/// possible (any `up` not parallel to `n`).
pub(super) fn plane_axes(
    ctx: &Ctx,
    n: DVec3,
    up: Option<&Spanned<[f64; 3]>>,
) -> Result<(DVec3, DVec3)> {
    let upv = match up {
        Some(u) => ctx.unit_vector(u, "up")?,
        None if n.y.abs() < 0.9 => DVec3::Y,
        None => DVec3::Z,
    };
    let Some(u) = upv.cross(n).try_normalize() else {
        let span = up.map_or(0..0, |u| u.span());
        return ctx.err(span, "`up` must not be parallel to the normal/direction");
    };
    Ok((u, n.cross(u)))
}
