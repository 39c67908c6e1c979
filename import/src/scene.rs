//! A [`Lens`] written as a raymap scene.
//!
//! - Each pair of consecutive surfaces with a glass between them becomes a solid `lens`
//!   object (surfaces, clear and mechanical diameters, glass); a cemented group shares its
//!   inner surfaces, which the tracer meets as one interface. The mechanical diameter of an
//!   element (and of a whole cemented group) is the largest `MEMA`, else the largest `DIAM`,
//!   of its surfaces; a smaller surface has a flat annulus out to it.
//! - Coordinate breaks move and turn every later surface (decentre x, y, then tilts about x,
//!   y, z; order 1 reverses that) in the optical design convention: the tilts about x and
//!   y are left-handed rotations of the local frame, about z right-handed.
//! - The first field is the source: a collimated beam of the entrance pupil's diameter for
//!   an object at infinity (aimed at the first vertex), else a cone from the object point
//!   that fills the first surface. Wavelengths and weights become the spectrum.
//! - A detector lies at the image surface, 1.2 times the image surface's diameter.
//! - `--housing`: a black tube around the elements and black lens edges.

use std::fmt::Write as _;
use std::path::Path;

use glam::{DMat3, DVec3};
use raymap_engine::asphere::Profile;
use raymap_engine::glass::{VENDORS, vendor, vendor_catalogues};
use raymap_engine::media::{CATALOGUE, catalogue};

use crate::Note;
use crate::error::{Error, Result};
use crate::zmx::{Lens, Surface};

/// How to import.
#[derive(Debug, Clone, Default)]
pub struct Options {
    /// Add a black housing tube around the elements and paint their edges black.
    pub housing: bool,
    /// Rays of the scene's `[simulation]` (default 200,000).
    pub rays: Option<u64>,
    /// Glass substitutions `(name in the file, raymap glass)`.
    pub glasses: Vec<(String, String)>,
    /// Shrink the diameters of an element whose surfaces cross inside it until its edge is
    /// 0.1 mm thick (reported per element) instead of refusing the file.
    pub fit_edges: bool,
    /// Width of the square image detector, mm (default: 2.4 times the image surface's
    /// semi-diameter, at least 1 mm).
    pub detector_size: Option<f64>,
    /// Refuse a file with a keyword the importer does not know, instead of noting it.
    pub strict: bool,
}

/// The edge thickness `fit_edges` leaves, mm.
pub const FITTED_EDGE_MM: f64 = 0.1;

/// The written scene and what it leaves out.
#[derive(Debug, Clone)]
pub struct Imported {
    pub toml: String,
    pub notes: Vec<Note>,
    /// The lens elements written (one per glass between two surfaces).
    pub elements: usize,
}

/// Imports the lens file `path`; the scene is checked by loading it as `scene_path`.
pub fn import(path: &Path, scene_path: &Path, options: &Options) -> Result<Imported> {
    let lens = crate::zmx::read(path)?;
    if options.strict
        && let Some(n) = lens.notes.iter().find(|n| n.unknown)
    {
        return Err(Error::Lens {
            path: path.to_path_buf(),
            line: n.line,
            message: format!("{} (--strict)", n.message.trim_end_matches("; ignored")),
        });
    }
    let imported = write(path, &lens, options)?;
    raymap_engine::Scene::parse(scene_path, &imported.toml).map_err(Error::Scene)?;
    Ok(imported)
}

struct Element<'a> {
    name: String,
    front: &'a Surface,
    back: &'a Surface,
    medium: String,
    position: DVec3,
    rotation: DMat3,
    aperture: f64,
    /// The two surfaces as built (clear semi-diameters may be fitted).
    fp: Profile,
    bp: Profile,
}

fn profile(s: &Surface) -> Profile {
    let mut aspheric = [0.0; 8];
    if s.kind == "EVENASPH" {
        aspheric = s.parm;
    }
    Profile {
        radius: (s.curvature != 0.0).then(|| 1.0 / s.curvature),
        conic: s.conic,
        aspheric,
        clear: s.semi_diameter,
    }
}

fn f(x: f64) -> String {
    if x.is_infinite() {
        return if x > 0.0 { "inf".into() } else { "-inf".into() };
    }
    let s = format!("{x:?}");
    if s == "-0.0" { "0.0".into() } else { s }
}

fn v3(v: DVec3) -> String {
    format!("[{}, {}, {}]", f(v.x), f(v.y), f(v.z))
}

/// Rotation `Rz(c) Ry(b) Rx(a)` (the scene's `rotate_deg` order) of `m`, in degrees.
fn euler_deg(m: DMat3) -> [f64; 3] {
    let r = |row: usize, col: usize| m.col(col)[row];
    let b = (-r(2, 0)).clamp(-1.0, 1.0).asin();
    let (a, c) = if r(2, 0).abs() < 1.0 - 1e-12 {
        (r(2, 1).atan2(r(2, 2)), r(1, 0).atan2(r(0, 0)))
    } else {
        ((-r(1, 2)).atan2(r(1, 1)), 0.0)
    };
    [a.to_degrees(), b.to_degrees(), c.to_degrees()]
}

/// Where a glass of the file is found: `(raymap name, catalogue)`; `None` catalogue for
/// raymap's built-in glasses.
fn find_glass(
    path: &Path,
    lens: &Lens,
    name: &str,
    line: usize,
    options: &Options,
) -> Result<(String, Option<String>)> {
    let wanted = options
        .glasses
        .iter()
        .find(|(from, _)| from.eq_ignore_ascii_case(name))
        .map_or(name, |(_, to)| to.as_str());
    let mut order: Vec<&str> = lens
        .catalogues
        .iter()
        .filter_map(|c| VENDORS.iter().find(|v| v.eq_ignore_ascii_case(c)).copied())
        .collect();
    for v in VENDORS {
        if !order.contains(&v) {
            order.push(v);
        }
    }
    for v in &order {
        if let Some(g) = vendor(v).and_then(|c| c.glass(wanted)) {
            return Ok((g.name.clone(), Some((*v).to_owned())));
        }
    }
    if catalogue(wanted).is_some() {
        return Ok((wanted.to_owned(), None));
    }
    let mut names: Vec<&str> = CATALOGUE.to_vec();
    for c in vendor_catalogues() {
        names.extend(c.names());
    }
    let close = raymap_format::names::unknown_among_many("glass", wanted, &names);
    Err(Error::Lens {
        path: path.to_path_buf(),
        line,
        message: format!(
            "{close}: it is in none of the built-in catalogues ({}); name a replacement with --glass {name}=GLASS",
            VENDORS.join(", ")
        ),
    })
}

/// Writes the scene of `lens` (read from `path`).
pub fn write(path: &Path, lens: &Lens, options: &Options) -> Result<Imported> {
    let lens_err = |line: usize, message: String| Error::Lens {
        path: path.to_path_buf(),
        line,
        message,
    };
    let mut notes = lens.notes.clone();
    let surfaces = &lens.surfaces;
    let last = surfaces.len() - 1;
    // Frames: the vertex of every surface and the rotation of its local axes.
    let mut origin = DVec3::ZERO;
    let mut rot = DMat3::IDENTITY;
    let mut frames: Vec<(DVec3, DMat3)> = Vec::with_capacity(surfaces.len());
    for (k, s) in surfaces.iter().enumerate() {
        if s.kind == "COORDBRK" {
            let [dx, dy, tx, ty, tz, order, ..] = s.parm;
            let tilt = |m: DMat3, reverse: bool| {
                // The optical design convention: tilts about x and y are left-handed, about
                // z right-handed (as rayoptics reads Zemax files, `euler2opt`).
                let (x, y, z) = (
                    DMat3::from_rotation_x(-tx.to_radians()),
                    DMat3::from_rotation_y(-ty.to_radians()),
                    DMat3::from_rotation_z(tz.to_radians()),
                );
                if reverse {
                    m * z * y * x
                } else {
                    m * x * y * z
                }
            };
            if order == 0.0 {
                origin += rot * DVec3::new(dx, dy, 0.0);
                rot = tilt(rot, false);
            } else {
                rot = tilt(rot, true);
                origin += rot * DVec3::new(dx, dy, 0.0);
            }
        }
        frames.push((origin, rot));
        if k == 0 {
            // The object: the first surface sits at the origin whatever its distance.
            continue;
        }
        if k < last {
            if !s.thickness.is_finite() {
                return Err(lens_err(
                    s.line,
                    format!("surface {k}: infinite thickness inside the system"),
                ));
            }
            origin += rot * DVec3::new(0.0, 0.0, s.thickness);
        }
    }
    if let Some((glass, gline)) = &surfaces[last].glass {
        return Err(lens_err(
            *gline,
            format!(
                "the last surface ({last}) is followed by glass {glass}: the file ends inside an element (truncated?)"
            ),
        ));
    }
    // Elements: a glass after surface k means surfaces k and k + 1 bound a solid.
    let mut elements: Vec<Element> = Vec::new();
    let mut media: Vec<(String, Option<String>)> = Vec::new();
    for k in 1..last {
        let s = &surfaces[k];
        let Some((glass, gline)) = &s.glass else {
            continue;
        };
        let next = &surfaces[k + 1];
        if s.kind == "COORDBRK" || next.kind == "COORDBRK" {
            return Err(lens_err(
                next.line,
                format!(
                    "surface {}: a coordinate break inside glass (after surface {k}, {glass}) is not imported",
                    next.number
                ),
            ));
        }
        if k + 1 == last {
            return Err(lens_err(
                *gline,
                format!("surface {k}: glass {glass} reaches the image surface (truncated?)"),
            ));
        }
        if s.thickness <= 0.0 {
            return Err(lens_err(
                s.line,
                format!(
                    "surface {k}: glass {glass} with thickness {} mm (elements need a positive thickness)",
                    s.thickness
                ),
            ));
        }
        let (name, cat) = find_glass(path, lens, glass, *gline, options)?;
        if !media.iter().any(|m| m.0 == name) {
            media.push((name.clone(), cat));
        }
        for (surf, what) in [(s, "front"), (next, "back")] {
            if surf.semi_diameter <= 0.0 {
                return Err(lens_err(
                    surf.line,
                    format!(
                        "surface {}: the {what} of an element needs a semi-diameter (DIAM)",
                        surf.number
                    ),
                ));
            }
        }
        let aperture = [s, next]
            .iter()
            .map(|x| x.mechanical.unwrap_or(0.0).max(x.semi_diameter))
            .fold(0.0, f64::max);
        elements.push(Element {
            name: format!("L{}", elements.len() + 1),
            front: s,
            back: next,
            medium: name,
            position: frames[k].0,
            rotation: frames[k].1,
            aperture,
            fp: profile(s),
            bp: profile(next),
        });
    }
    if elements.is_empty() {
        return Err(lens_err(
            0,
            "the system has no glass between two surfaces: nothing to build".into(),
        ));
    }
    // One mechanical diameter per cemented group, so that the shared faces match.
    let groups = {
        let mut groups = Vec::new();
        let mut k = 0;
        while k < elements.len() {
            let mut j = k;
            while j + 1 < elements.len() && std::ptr::eq(elements[j].back, elements[j + 1].front) {
                j += 1;
            }
            groups.push(k..j + 1);
            k = j + 1;
        }
        groups
    };
    for g in &groups {
        let a = elements[g.clone()]
            .iter()
            .map(|e| e.aperture)
            .fold(0.0, f64::max);
        elements[g.clone()].iter_mut().for_each(|e| e.aperture = a);
    }
    // Edges thinner than zero: the surfaces cross inside the element.
    let thinnest = |e: &Element, a: f64| {
        let clip = |p: &Profile| Profile {
            clear: p.clear.min(a),
            ..*p
        };
        raymap_engine::shapes::thinnest(&clip(&e.fp), &clip(&e.bp), e.front.thickness, a)
    };
    for g in &groups {
        let mut fitted = f64::INFINITY;
        for e in &elements[g.clone()] {
            let (t, r) = thinnest(e, e.aperture);
            if t > 0.0 {
                continue;
            }
            if !options.fit_edges {
                return Err(lens_err(
                    e.front.line,
                    format!(
                        "surfaces {}-{}: the element is {t:.4} mm thick at {r:.3} mm from the axis (an edge thinner than zero): check DIAM, MEMA and DISZ, or let --fit-edges shrink it",
                        e.front.number, e.back.number
                    ),
                ));
            }
            // The largest semi-diameter at which the element is FITTED_EDGE_MM thick.
            let (mut lo, mut hi) = (0.0, e.aperture);
            if thinnest(e, lo).0 < FITTED_EDGE_MM {
                return Err(lens_err(
                    e.front.line,
                    format!(
                        "surfaces {}-{}: the element is thinner than {FITTED_EDGE_MM} mm on its axis",
                        e.front.number, e.back.number
                    ),
                ));
            }
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if thinnest(e, mid).0 >= FITTED_EDGE_MM {
                    lo = mid
                } else {
                    hi = mid
                }
            }
            fitted = fitted.min(lo);
        }
        if fitted.is_finite() {
            for e in &mut elements[g.clone()] {
                notes.push(Note {
                    line: e.front.line,
                    message: format!(
                        "surfaces {}-{}: diameter {:.3} mm shrunk to {:.3} mm (--fit-edges), where the edge is {FITTED_EDGE_MM} mm thick",
                        e.front.number, e.back.number, 2.0 * e.aperture, 2.0 * fitted
                    ),
                    unknown: false,
                });
                e.aperture = fitted;
                e.fp.clear = e.fp.clear.min(fitted);
                e.bp.clear = e.bp.clear.min(fitted);
            }
        }
    }
    for e in &elements {
        for (s, p) in [(e.front, e.fp), (e.back, e.bp)] {
            if !p.is_spherical() && !p.defined_at(p.clear) {
                return Err(lens_err(
                    s.line,
                    format!(
                        "surface {}: the conic is not defined out to its semi-diameter {} mm",
                        s.number, p.clear
                    ),
                ));
            }
            if p.is_spherical() && p.radius.is_some_and(|r| r.abs() <= p.clear) {
                return Err(lens_err(
                    s.line,
                    format!(
                        "surface {}: radius {:?} mm is not larger than the semi-diameter {} mm",
                        s.number, p.radius, p.clear
                    ),
                ));
            }
        }
    }

    // An aperture stop in air: a black disc with a hole of the stop's semi-diameter.
    let stops: Vec<(usize, &Surface)> = surfaces
        .iter()
        .enumerate()
        .take(last)
        .skip(1)
        .filter(|(_, s)| {
            s.stop
                && !elements
                    .iter()
                    .any(|e| std::ptr::eq(e.front, *s) || std::ptr::eq(e.back, *s))
        })
        .collect();
    for &(k, s) in &stops {
        if s.semi_diameter <= 0.0 {
            return Err(lens_err(
                s.line,
                format!("surface {k}: the aperture stop has no semi-diameter (DIAM)"),
            ));
        }
    }
    let mut t = String::new();
    let file = path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    );
    let _ = writeln!(
        t,
        "# Imported by `raymap import` from {file}{}.",
        if lens.name.is_empty() {
            String::new()
        } else {
            format!(" ({})", lens.name)
        }
    );
    let _ = writeln!(
        t,
        "# Elements are solid lenses L1, L2, ... in the order of the file's surfaces; edit freely."
    );
    for n in &notes {
        let _ = writeln!(t, "# Note, {n}");
    }
    let stem = path
        .file_stem()
        .map_or("lens".into(), |s| s.to_string_lossy().into_owned());
    let _ = writeln!(t, "name = {:?}\nunit = \"mm\"\n", stem);
    for (name, cat) in &media {
        let _ = writeln!(t, "[[media]]\nname = {name:?}\nglass = {name:?}");
        if let Some(c) = cat {
            let _ = writeln!(t, "catalogue = {c:?}");
        }
        t.push('\n');
    }
    if options.housing || !stops.is_empty() {
        let _ = writeln!(
            t,
            "[[surfaces]]\nname = \"black_paint\"\nkind = \"lambertian\"\nreflectance = 0.05\n"
        );
    }
    let profile_toml = |p: &Profile| -> String {
        let mut out = format!("{{ radius = {}", p.radius.map_or("inf".into(), f));
        if p.conic != 0.0 {
            let _ = write!(out, ", conic = {}", f(p.conic));
        }
        if let Some(n) = p.aspheric.iter().rposition(|a| *a != 0.0) {
            let list: Vec<String> = p.aspheric[..=n].iter().map(|a| f(*a)).collect();
            let _ = write!(out, ", aspheric = [{}]", list.join(", "));
        }
        let _ = write!(out, ", clear_diameter = {} }}", f(2.0 * p.clear));
        out
    };
    for e in &elements {
        let comment = [e.front.comment.as_str(), e.back.comment.as_str()]
            .iter()
            .filter(|c| !c.is_empty())
            .copied()
            .collect::<Vec<_>>()
            .join(" / ");
        let _ = writeln!(
            t,
            "# Surfaces {} and {} of the lens file (lines {} and {}){}{}",
            e.front.number,
            e.back.number,
            e.front.line,
            e.back.line,
            if comment.is_empty() {
                String::new()
            } else {
                format!(": {comment}")
            },
            if e.front.stop {
                "; the front is the aperture stop"
            } else if e.back.stop {
                "; the back is the aperture stop"
            } else {
                ""
            }
        );
        let _ = writeln!(
            t,
            "[[objects]]\nname = {:?}\nshape = \"lens\"\nmedium = {:?}",
            e.name, e.medium
        );
        let _ = writeln!(
            t,
            "front = {}\nback = {}",
            profile_toml(&e.fp),
            profile_toml(&e.bp)
        );
        let _ = writeln!(
            t,
            "thickness = {}\ndiameter = {}\nposition = {}",
            f(e.front.thickness),
            f(2.0 * e.aperture),
            v3(e.position)
        );
        if e.rotation != DMat3::IDENTITY {
            let [a, b, c] = euler_deg(e.rotation);
            let _ = writeln!(t, "rotate_deg = [{}, {}, {}]", f(a), f(b), f(c));
        }
        if options.housing {
            let _ = writeln!(t, "faces = {{ edge = \"black_paint\" }}");
        }
        t.push('\n');
    }
    // The first surface with an aperture (a coordinate break has none) and where it is.
    let (first_k, first) = surfaces
        .iter()
        .enumerate()
        .skip(1)
        .find(|(_, s)| s.kind != "COORDBRK" && s.semi_diameter > 0.0)
        .unwrap_or((1, &surfaces[1]));
    let first_z = frames[first_k].0.z;
    let image = &surfaces[last];
    let (image_pos, image_rot) = frames[last];
    let axis = image_rot * DVec3::Z;
    let z_min = elements
        .iter()
        .map(|e| e.position.z)
        .fold(f64::INFINITY, f64::min);
    let z_max = elements
        .iter()
        .map(|e| e.position.z + e.front.thickness)
        .fold(f64::NEG_INFINITY, f64::max);
    let housing_r = elements.iter().map(|e| e.aperture).fold(0.0, f64::max) * 1.05 + 0.5;
    if options.housing {
        let _ = writeln!(
            t,
            "# Black housing around the elements.\n[[objects]]\nname = \"housing\"\nshape = \"tube\"\nradius = {}\nlength = {}\nposition = [0.0, 0.0, {}]\nsurface = \"black_paint\"\n",
            f(housing_r),
            f(z_max - z_min + 2.0),
            f(z_min - 1.0)
        );
    }
    for (n, &(k, s)) in stops.iter().enumerate() {
        let (pos, rot) = frames[k];
        let _ = writeln!(
            t,
            "# The aperture stop (surface {k}, line {}).\n[[objects]]\nname = \"{}\"\nshape = \"disc\"\nradius = {}\nhole_radius = {}\nposition = {}\nsurface = \"black_paint\"",
            s.line,
            if stops.len() == 1 {
                "stop".to_owned()
            } else {
                format!("stop{}", n + 1)
            },
            f(housing_r.max(s.semi_diameter * 1.05 + 0.5)),
            f(s.semi_diameter),
            v3(pos)
        );
        if rot != DMat3::IDENTITY {
            let [a, b, c] = euler_deg(rot);
            let _ = writeln!(t, "rotate_deg = [{}, {}, {}]", f(a), f(b), f(c));
        }
        t.push('\n');
    }
    // The source: the first field.
    let field = lens.fields.first().copied().unwrap_or((0.0, 0.0));
    let object_distance = surfaces[0].thickness;
    let sag_front = profile(first).bounds().0;
    let wavelengths: Vec<f64> = lens.wavelengths.iter().map(|w| w.0 * 1000.0).collect();
    let weights: Vec<f64> = lens.wavelengths.iter().map(|w| w.1).collect();
    let spectrum = if wavelengths.is_empty() {
        "{ kind = \"flat\" }".to_owned()
    } else {
        format!(
            "{{ kind = \"table\", nm = [{}], values = [{}] }}",
            wavelengths
                .iter()
                .map(|w| f(*w))
                .collect::<Vec<_>>()
                .join(", "),
            weights.iter().map(|w| f(*w)).collect::<Vec<_>>().join(", ")
        )
    };
    let _ = writeln!(t, "# The first field of the lens file.");
    if object_distance.is_infinite() {
        if lens.field_type != 0 {
            return Err(lens_err(
                0,
                format!(
                    "field type {} with an object at infinity: only field angles (FTYP 0) are imported for infinite conjugates",
                    lens.field_type
                ),
            ));
        }
        let d = DVec3::new(field.0.to_radians().tan(), field.1.to_radians().tan(), 1.0);
        let Some(d) = d.try_normalize() else {
            return Err(lens_err(
                0,
                format!(
                    "the first field's angles ({}, {}) degrees give no direction",
                    field.0, field.1
                ),
            ));
        };
        let radius = match lens.pupil_diameter {
            Some(epd) if epd > 0.0 => epd / 2.0,
            _ => first.semi_diameter,
        };
        let back = 5.0 + sag_front;
        let _ = writeln!(
            t,
            "[[sources]]\nname = \"field1\"\nkind = \"beam\"\nposition = {}\ndirection = {}\nup = [0.0, 1.0, 0.0]\nradius = {}\npower_w = 1.0\nspectrum = {spectrum}\n",
            v3(-d * back / d.z),
            v3(d),
            f(radius)
        );
    } else {
        let (hx, hy) = match lens.field_type {
            // On the axis whatever the field type (a rotationally symmetric system images
            // the axis onto itself).
            _ if field == (0.0, 0.0) => (0.0, 0.0),
            0 => (
                object_distance * field.0.to_radians().tan(),
                object_distance * field.1.to_radians().tan(),
            ),
            1 => field,
            other => {
                return Err(lens_err(
                    0,
                    format!(
                        "field type {other} (an image height) is not imported: raymap does not trace back to find the object point"
                    ),
                ));
            }
        };
        let p = DVec3::new(hx, hy, -object_distance);
        let reach = (first.semi_diameter + hx.hypot(hy)) / (object_distance + first_z);
        let half = reach.atan().to_degrees().min(89.0) * 1.05;
        let _ = writeln!(
            t,
            "[[sources]]\nname = \"field1\"\nkind = \"spot\"\nposition = {}\ndirection = [0.0, 0.0, 1.0]\nhalf_angle_deg = {}\npower_w = 1.0\nspectrum = {spectrum}\n",
            v3(p),
            f(half)
        );
    }
    let size = options
        .detector_size
        .unwrap_or((2.4 * image.semi_diameter).max(1.0));
    let _ = writeln!(
        t,
        "# The image surface (surface {last}, line {}).\n[[detectors]]\nname = \"image\"\ncenter = {}\nnormal = {}\nup = [0.0, 1.0, 0.0]\nsize = [{}, {}]\nresolution = [200, 200]\n",
        image.line,
        v3(image_pos),
        v3(-axis),
        f(size),
        f(size)
    );
    let _ = writeln!(
        t,
        "[simulation]\nrays = {}\nseed = 1",
        options.rays.unwrap_or(200_000)
    );
    if !wavelengths.is_empty() {
        let _ = writeln!(
            t,
            "wavelengths_nm = [{}]",
            wavelengths
                .iter()
                .map(|w| f(*w))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    Ok(Imported {
        toml: t,
        notes,
        elements: elements.len(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A coordinate break decentres and tilts every later surface: the element after it sits
    /// at the decentre, turned by the tilt, and the image surface beyond it follows the new
    /// axis.
    #[test]
    fn coordinate_breaks_move_and_turn_what_follows() {
        let text = "MODE SEQ\nENPD 4\nSURF 0\n  DISZ INFINITY\nSURF 1\n  TYPE COORDBRK\n  PARM 1 0\n  PARM 2 2\n  PARM 3 10\n  DISZ 0\nSURF 2\n  CURV 0.02\n  DISZ 3\n  GLAS N-BK7\n  DIAM 5\nSURF 3\n  CURV -0.02\n  DISZ 40\n  DIAM 5\nSURF 4\n  DIAM 1\n";
        let path = Path::new("cb.zmx");
        let lens = crate::zmx::parse(path, text).expect("parses");
        let out = write(path, &lens, &Options::default()).expect("writes");
        let t = &out.toml;
        assert!(
            t.contains("position = [0.0, 2.0, 0.0]\nrotate_deg = [-10.0, 0.0, 0.0]"),
            "{t}"
        );
        // The image vertex: (0, 2, 0) + 43 along the tilted axis, which a (left-handed)
        // tilt of +10 degrees about x turns towards +y, as rayoptics places it.
        let (s, c) = 10f64.to_radians().sin_cos();
        let want = format!("center = {}", v3(DVec3::new(0.0, 2.0 + 43.0 * s, 43.0 * c)));
        assert!(t.contains(&want), "{want} in {t}");
        raymap_engine::Scene::parse(Path::new("cb.toml"), t).expect("the scene loads");
    }

    #[test]
    fn euler_round_trip() {
        for [a, b, c] in [[10.0, -20.0, 30.0], [0.0, 0.0, 0.0], [-45.0, 5.0, 170.0]] {
            let m = DMat3::from_rotation_z(f64::to_radians(c))
                * DMat3::from_rotation_y(f64::to_radians(b))
                * DMat3::from_rotation_x(f64::to_radians(a));
            let [x, y, z] = euler_deg(m);
            assert!((x - a).abs() < 1e-9 && (y - b).abs() < 1e-9 && (z - c).abs() < 1e-9);
        }
    }
}
