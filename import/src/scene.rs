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
//! - Every field (or those of `--fields`) is a source: a collimated beam a little wider than
//!   the entrance pupil for an object at infinity, else a cone from the object point that
//!   overfills the pupil, each aimed at the pupil by its real chief ray through the stop's
//!   centre (`crate::pupil`, `crate::chief`). Wavelengths and weights become the spectrum.
//! - A detector lies at the image surface, 1.2 times the image surface's diameter.
//! - `--housing`: a black tube around the elements and black lens edges.

use std::fmt::Write as _;
use std::path::Path;

use glam::{DMat3, DVec3};
use raymap_engine::asphere::{Profile, QTerms, Toroid};
use raymap_engine::glass::{VENDORS, alias, vendor, vendor_catalogues};
use raymap_engine::media::{CATALOGUE, D_LINE_NM, IndexModel, catalogue};
use raymap_engine::shapes::Window;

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
    /// 0.1 mm thick (reported per element) instead of refusing the file (the command line's
    /// default; `--exact-edges` refuses).
    pub fit_edges: bool,
    /// Width of the square image detector, mm (default: 2.4 times the image surface's
    /// semi-diameter, at least 1 mm).
    pub detector_size: Option<f64>,
    /// Refuse a file with a keyword the importer does not know, instead of noting it.
    pub strict: bool,
    /// The fields (1-based) that become sources; empty: every field.
    pub fields: Vec<usize>,
    /// How much wider than the entrance pupil each beam is (default [`OVERFILL`]).
    pub overfill: Option<f64>,
    /// Zemax coating files to look coatings up in, before the one the lens file names.
    pub coating_files: Vec<std::path::PathBuf>,
    /// Coatings by name: `(name in the file, a built-in coating material for a quarter-wave
    /// layer at the primary wavelength, or "bare")`.
    pub coatings: Vec<(String, String)>,
    /// Leave every coating the file names off.
    pub bare: bool,
    /// The black paint (housing, stops, element edges) scatters as this ABg data (from
    /// `abg_files`, then the ABg data file the lens file names next to it) instead of
    /// reflecting 5 % Lambertian; its scatter is aimed at the image detector.
    pub paint_abg: Option<String>,
    /// ABg data files to look `paint_abg` up in, before the one the lens file names.
    pub abg_files: Vec<std::path::PathBuf>,
}

/// The default margin of a beam over the entrance pupil: 5 %.
pub const OVERFILL: f64 = 0.05;

/// Where an imported medium's index comes from.
#[derive(Debug, Clone, PartialEq)]
enum Origin {
    /// raymap's built-in glasses.
    BuiltIn,
    /// A built-in vendor catalogue.
    Catalogue(String),
    /// A model glass (`GLAS ___BLANK`): n_d and V_d (0: a constant index).
    Model { nd: f64, vd: f64 },
}

/// The surface kind of imported mirrors.
const MIRROR_SURFACE: &str = "aluminium";

/// The edge thickness `fit_edges` leaves, mm.
pub const FITTED_EDGE_MM: f64 = 0.1;

/// The written scene and what it leaves out.
#[derive(Debug, Clone)]
pub struct Imported {
    pub toml: String,
    pub notes: Vec<Note>,
    /// The lens elements written (one per glass between two surfaces).
    pub elements: usize,
    /// The mirrors in air written.
    pub mirrors: usize,
    /// The sources written (one per field).
    pub sources: usize,
    /// Files the scene reads (measured coating tables), to be written beside it: names
    /// relative to the scene, and their text.
    pub files: Vec<(String, String)>,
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
    if imported.files.is_empty() {
        raymap_engine::Scene::parse(scene_path, &imported.toml).map_err(Error::Scene)?;
    } else {
        // The files the scene reads, in a directory of their own for the check.
        let dir = std::env::temp_dir().join(format!(
            "raymap-import-{}-{}",
            std::process::id(),
            std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map_or(0, |d| d.as_nanos())
        ));
        let io = |source: std::io::Error| Error::Io {
            path: dir.clone(),
            source,
        };
        std::fs::create_dir_all(&dir).map_err(io)?;
        let checked = (|| {
            for (name, text) in &imported.files {
                std::fs::write(dir.join(name), text).map_err(io)?;
            }
            let name = scene_path
                .file_name()
                .unwrap_or(std::ffi::OsStr::new("scene.toml"));
            raymap_engine::Scene::parse(&dir.join(name), &imported.toml).map_err(Error::Scene)
        })();
        let _ = std::fs::remove_dir_all(&dir);
        checked?;
    }
    Ok(imported)
}

/// A mirror in air, a thin asphere at the surface's vertex.
struct Mirror<'a> {
    name: String,
    surface: &'a Surface,
    /// The surface's number.
    index: usize,
    profile: Profile,
    /// Radius of the central hole (0: none).
    hole: f64,
    /// The decentred part of the surface that exists (`OBDC` with `CLAP` or `SQAP`).
    window: Option<Window>,
    /// A toroid's radius of rotation (the profile is its curve in the y-z plane).
    toroid: Option<f64>,
}

/// Whether surfaces `a` and `b` (with their frames) are the same surface in space: the way
/// out of a Mangin mirror.
fn coincide(a: &Surface, fa: &(DVec3, DMat3), b: &Surface, fb: &(DVec3, DMat3)) -> bool {
    let scale = 1.0 + fa.0.length().max(fb.0.length());
    (fa.0 - fb.0).length() <= 1e-9 * scale
        && (fa.1 - fb.1)
            .to_cols_array()
            .iter()
            .all(|x| x.abs() <= 1e-12)
        && a.kind == b.kind
        && a.curvature == b.curvature
        && a.conic == b.conic
        && a.parm == b.parm
        && a.qbfs == b.qbfs
}

struct Element<'a> {
    name: String,
    /// The element's surfaces in the order of increasing local z (the file's order
    /// reversed where light travels towards -z, after an odd number of reflections).
    front: &'a Surface,
    back: &'a Surface,
    /// Axial thickness, mm (the file's thickness, positive).
    thickness: f64,
    medium: String,
    position: DVec3,
    rotation: DMat3,
    aperture: f64,
    /// The two surfaces as built (clear semi-diameters may be fitted).
    fp: Profile,
    bp: Profile,
    /// The radius of a central hole through the element (0: none), inferred where a later
    /// pass of the beam goes through it on the axis (a Mangin primary's relay).
    bore: f64,
}

/// The surface's profile: for a toroid, its curve in the y-z plane (the radius of rotation
/// is [`toroid_radius`]).
fn profile(s: &Surface) -> Profile {
    let mut aspheric = [0.0; 8];
    if s.kind == "EVENASPH" {
        aspheric = s.parm;
    } else if s.kind == "TOROIDAL" {
        aspheric[..7].copy_from_slice(&s.parm[1..]);
    }
    Profile {
        radius: (s.curvature != 0.0).then(|| 1.0 / s.curvature),
        conic: s.conic,
        aspheric,
        // Bounded out to where the chief-ray search looks (1.5 times the clear radius).
        qbfs: s
            .qbfs
            .filter(|q| q.terms() > 0)
            .map(|q| QTerms::new(q, 1.5 * s.semi_diameter)),
        clear: s.semi_diameter,
    }
}

/// A toroid's radius of rotation (`PARM 1`; 0 is an infinite one, a cylinder).
fn toroid_radius(s: &Surface) -> Option<f64> {
    (s.kind == "TOROIDAL").then(|| {
        if s.parm[0] == 0.0 {
            f64::INFINITY
        } else {
            s.parm[0]
        }
    })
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

/// Adds the note `message` unless an equal one is there (a glass named on many surfaces).
fn note_once(notes: &mut Vec<Note>, line: usize, message: String) {
    if !notes.iter().any(|n| n.message == message) {
        notes.push(Note {
            line,
            message,
            unknown: false,
        });
    }
}

/// Where a glass of the file is found: `(raymap name, catalogue)`; `None` catalogue for
/// raymap's built-in glasses.
fn find_glass(
    path: &Path,
    lens: &Lens,
    name: &str,
    line: usize,
    options: &Options,
    notes: &mut Vec<Note>,
) -> Result<(String, Origin)> {
    if let Some(rest) = name.strip_prefix(crate::zmx::MODEL_GLASS) {
        let v: Vec<f64> = rest
            .split_whitespace()
            .filter_map(|w| w.parse().ok())
            .collect();
        let [nd, vd] = v[..] else {
            return Err(Error::Lens {
                path: path.to_path_buf(),
                line,
                message: "a model glass needs n_d and V_d".into(),
            });
        };
        let message = if vd == 0.0 {
            format!("a model glass of constant index {nd} (V_d 0)")
        } else {
            format!(
                "a model glass (n_d {nd}, V_d {vd}) by Buchdahl's model with Robb and Mercado's coefficients (as rayoptics reads it); the design tools' own model glass differs away from the d line"
            )
        };
        note_once(notes, line, message);
        return Ok((format!("model_{nd}_{vd}"), Origin::Model { nd, vd }));
    }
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
            return Ok((g.name.clone(), Origin::Catalogue((*v).to_owned())));
        }
    }
    if catalogue(wanted).is_some() {
        return Ok((wanted.to_owned(), Origin::BuiltIn));
    }
    if let Some(a) = alias(wanted) {
        let message = format!(
            "glass {wanted}: {}; {} is used{}",
            a.why,
            a.glass,
            a.catalogue.map_or(String::new(), |c| format!(" ({c})"))
        );
        note_once(notes, line, message);
        let origin = a
            .catalogue
            .map_or(Origin::BuiltIn, |c| Origin::Catalogue(c.to_owned()));
        return Ok((a.glass, origin));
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

/// The coatings of the elements' faces and the scene text that defines them.
struct Coated {
    /// `[[materials]]` and `[[coatings]]`.
    toml: String,
    /// Per element, the coating of its front and back face.
    faces: Vec<[Option<String>; 2]>,
    /// Files the coatings read (measured tables): names relative to the scene, and text.
    files: Vec<(String, String)>,
}

/// Resolves the `COAT` of every element face: `--bare`, `--coating NAME=KIND`, Zemax's `I.x`
/// shorthand, then the coating files (`--coating-file`, then the file's `COFN` next to the
/// lens file). The design tools list layers from the incident medium, reversed from glass to
/// air (so from the air side); raymap lists them from outside the element, so a cemented
/// face that light reaches from inside is written reversed. What stays unresolved is bare,
/// and a note names it and the options.
#[allow(clippy::too_many_arguments)] // the parts of the import the coatings depend on
fn coat_faces(
    path: &Path,
    lens: &Lens,
    elements: &[Element],
    after: &[Option<(String, usize)>],
    resolved: &[(String, String, Origin)],
    options: &Options,
    primary_nm: f64,
    notes: &mut Vec<Note>,
) -> Result<Coated> {
    use crate::coating_file::{self, CoatingFile, Kind};
    let mut out = Coated {
        toml: String::new(),
        faces: vec![[None, None]; elements.len()],
        files: Vec::new(),
    };
    let named: Vec<(usize, usize, &Surface)> = elements
        .iter()
        .enumerate()
        .flat_map(|(ei, e)| [(ei, 0, e.front), (ei, 1, e.back)])
        .filter(|(_, _, s)| s.coating.is_some())
        .collect();
    if named.is_empty() {
        return Ok(out);
    }
    let list = |names: &mut Vec<String>| {
        names.sort();
        names.dedup();
        names.join(", ")
    };
    if options.bare {
        let mut names: Vec<String> = named
            .iter()
            .filter_map(|(_, _, s)| s.coating.as_ref().map(|c| c.0.clone()))
            .collect();
        notes.push(Note {
            line: 0,
            message: format!(
                "--bare: the coatings the file names ({}) are left off; those faces are uncoated Fresnel interfaces",
                list(&mut names)
            ),
            unknown: false,
        });
        return Ok(out);
    }
    let mut files: Vec<CoatingFile> = Vec::new();
    for f in &options.coating_files {
        files.push(coating_file::read(f)?);
    }
    let mut missing_file = None;
    if let Some((name, line)) = &lens.coating_file {
        let beside = path.parent().unwrap_or(Path::new(".")).join(name);
        if beside.is_file() {
            files.push(coating_file::read(&beside)?);
        } else {
            missing_file = Some((name.clone(), *line));
        }
    }
    // The traced wavelengths, which the coating materials must cover.
    let mut lo = D_LINE_NM;
    let mut hi = D_LINE_NM;
    for w in &lens.wavelengths {
        lo = lo.min(w.0 * 1000.0);
        hi = hi.max(w.0 * 1000.0);
    }
    let mut written: Vec<String> = Vec::new();
    let mut unresolved: Vec<(String, usize)> = Vec::new();
    for (ei, fi, s) in named {
        let Some((name, line)) = &s.coating else {
            continue;
        };
        let k = s.number;
        if s.mirror {
            notes.push(Note {
                line: *line,
                message: format!(
                    "surface {k}: coating {name} on a mirror is not built: the mirror is bare aluminium"
                ),
                unknown: false,
            });
            continue;
        }
        // The design tools list a coating's layers from the incident medium, except from
        // glass to air, where they reverse it so that the list runs from the air side: the
        // order is raymap's (from outside the element) but on a cemented face that light
        // reaches from inside the element.
        let medium_of = |g: Option<&(String, usize)>| {
            g.and_then(|g| resolved.iter().find(|r| r.0 == g.0).map(|r| r.1.as_str()))
        };
        let before = medium_of(k.checked_sub(1).and_then(|b| after[b].as_ref()));
        let reversed = before == Some(elements[ei].medium.as_str()) && after[k].is_some();
        let mapped = options
            .coatings
            .iter()
            .find(|(from, _)| from.eq_ignore_ascii_case(name));
        let scene_name = if let Some((_, kind)) = mapped {
            if kind.eq_ignore_ascii_case("bare") {
                continue;
            }
            if !written.contains(name) {
                let _ = writeln!(
                    out.toml,
                    "# Coating {name} (--coating {name}={kind}): a quarter-wave layer of {kind} at {primary_nm} nm.\n[[coatings]]\nname = {name:?}\nkind = \"stack\"\nreference_nm = {}\nlayers = [{{ material = {kind:?}, waves = 0.25 }}]\n",
                    f(primary_nm)
                );
                written.push(name.clone());
            }
            name.clone()
        } else if let Some(t) = coating_file::ideal_shorthand(name) {
            if !written.contains(name) {
                out.toml += &ideal_toml(name, t, 1.0 - t, "Zemax's ideal coating shorthand");
                written.push(name.clone());
            }
            name.clone()
        } else if let Some((file, c)) = files
            .iter()
            .find_map(|fl| fl.coating(name).map(|c| (fl, c)))
        {
            let stem = file
                .path
                .file_stem()
                .map_or("coatings".into(), |x| x.to_string_lossy().into_owned());
            let source = format!("{}:{}", file.path.display(), c.line);
            // The scene's comments name the coating file without the directory it was read
            // from, so that a scene does not depend on where the import ran.
            let coating_file = file.path.file_name().map_or_else(
                || file.path.display().to_string(),
                |n| n.to_string_lossy().into_owned(),
            );
            let shown = format!("{coating_file}:{}", c.line);
            match &c.kind {
                Kind::Unsupported(why) => {
                    return Err(Error::Lens {
                        path: path.to_path_buf(),
                        line: *line,
                        message: format!("surface {k}: coating {name}: {why} ({source})"),
                    });
                }
                Kind::Table(blocks) => {
                    if !written.contains(name) {
                        // Rows nm, deg, Rs, Rp, Ts, Tp by wavelength; the end wavelengths'
                        // values carried out to the traced ones.
                        let lens_stem = path
                            .file_stem()
                            .map_or("lens".into(), |x| x.to_string_lossy().into_owned());
                        let file_name = format!(
                            "{lens_stem}.{}.table",
                            name.replace(|c: char| !c.is_ascii_alphanumeric() && c != '-', "_")
                        );
                        let nm: Vec<f64> = blocks[0].1.iter().map(|r| r[0] * 1000.0).collect();
                        let mut text =
                            format!("# Coating {name} of {shown}: nm, deg, Rs, Rp, Ts, Tp\n");
                        let grid = padded(
                            &nm,
                            (lo, hi),
                            &format!("coating {name} ({source})"),
                            *line,
                            notes,
                        );
                        for (nm, i) in grid {
                            for (deg, rows) in blocks {
                                let r = rows[i];
                                let _ = writeln!(
                                    text,
                                    "{} {} {} {} {} {}",
                                    f(nm),
                                    f(*deg),
                                    f(r[1]),
                                    f(r[2]),
                                    f(r[3]),
                                    f(r[4])
                                );
                            }
                        }
                        let _ = writeln!(
                            out.toml,
                            "# Coating {name} of {shown}, measured (the table file beside this scene).\n[[coatings]]\nname = {name:?}\nkind = \"table\"\nfile = {file_name:?}\n"
                        );
                        out.files.push((file_name, text));
                        written.push(name.clone());
                    }
                    name.clone()
                }
                Kind::Ideal {
                    transmittance,
                    reflectance,
                } => {
                    if !written.contains(name) {
                        out.toml += &ideal_toml(
                            name,
                            *transmittance,
                            *reflectance,
                            &format!("of {source}"),
                        );
                        written.push(name.clone());
                    }
                    name.clone()
                }
                Kind::Stack(layers) => {
                    let scene_name = if reversed {
                        format!("{name} (reversed)")
                    } else {
                        name.clone()
                    };
                    if !written.contains(&scene_name) {
                        let mut ls: Vec<String> = Vec::new();
                        for l in layers {
                            let mat = format!("{stem}:{}", l.material.to_ascii_uppercase());
                            if !written.contains(&mat) {
                                let m = file.material(&l.material).ok_or_else(|| Error::Lens {
                                    path: path.to_path_buf(),
                                    line: *line,
                                    message: format!(
                                        "coating {name}: material {} is not in {}",
                                        l.material,
                                        file.path.display()
                                    ),
                                })?;
                                let nm: Vec<f64> = m.rows.iter().map(|r| r.0 * 1000.0).collect();
                                let what = format!(
                                    "coating material {} ({})",
                                    l.material,
                                    file.path.display()
                                );
                                let rows: Vec<(f64, f64, f64)> =
                                    padded(&nm, (lo, hi), &what, *line, notes)
                                        .into_iter()
                                        .map(|(w, i)| (w, m.rows[i].1, m.rows[i].2))
                                        .collect();
                                let col = |j: usize| {
                                    rows.iter()
                                        .map(|r| f([r.0, r.1, r.2][j]))
                                        .collect::<Vec<_>>()
                                        .join(", ")
                                };
                                let _ = writeln!(
                                    out.toml,
                                    "# Coating material {} of {}.\n[[materials]]\nname = {mat:?}\nnm = [{}]\nn = [{}]\nk = [{}]\n",
                                    l.material,
                                    coating_file,
                                    col(0),
                                    col(1),
                                    col(2)
                                );
                                written.push(mat.clone());
                            }
                            ls.push(if l.absolute {
                                format!(
                                    "{{ material = {mat:?}, thickness_nm = {} }}",
                                    f(l.thickness * 1000.0)
                                )
                            } else {
                                format!("{{ material = {mat:?}, waves = {} }}", f(l.thickness))
                            });
                        }
                        if reversed {
                            ls.reverse();
                        }
                        let _ = writeln!(
                            out.toml,
                            "# Coating {name} of {shown}{}.\n[[coatings]]\nname = {scene_name:?}\nkind = \"stack\"\nreference_nm = {}\nlayers = [{}]\n",
                            if reversed {
                                ", its layers in the order seen from outside the element"
                            } else {
                                ""
                            },
                            f(primary_nm),
                            ls.join(", ")
                        );
                        written.push(scene_name.clone());
                    }
                    scene_name
                }
            }
        } else {
            unresolved.push((name.clone(), k));
            continue;
        };
        out.faces[ei][fi] = Some(scene_name);
    }
    if !unresolved.is_empty() {
        let mut names: Vec<String> = unresolved.iter().map(|u| u.0.clone()).collect();
        let surfaces: Vec<String> = unresolved.iter().map(|u| u.1.to_string()).collect();
        let first = unresolved[0].0.clone();
        notes.push(Note {
            line: missing_file.as_ref().map_or(0, |m| m.1),
            message: format!(
                "coatings {} (surfaces {}) are not resolved{}: those faces are bare Fresnel interfaces. Give --coating-file FILE, --coating {first}=MgF2 (a quarter-wave layer of a built-in coating material) or --bare to choose",
                list(&mut names),
                surfaces.join(", "),
                match &missing_file {
                    Some((n, _)) => format!(" ({n}, which the file names, is not next to it)"),
                    None => String::new(),
                }
            ),
            unknown: false,
        });
    }
    Ok(out)
}

/// An `ideal` coating's scene text.
fn ideal_toml(name: &str, transmittance: f64, reflectance: f64, what: &str) -> String {
    format!(
        "# Coating {name}, {what}.\n[[coatings]]\nname = {name:?}\nkind = \"ideal\"\ntransmittance = {}\nreflectance = {}\n\n",
        f(transmittance),
        f(reflectance)
    )
}

/// The wavelengths (nm, increasing) of a tabulated coating quantity, carried out to the
/// traced range `(lo, hi)` (1 nm beyond it) by repeating the end values, as the design tools
/// extrapolate: `(nm, index of the tabulated row)`, and a note where it was carried.
fn padded(
    nm: &[f64],
    (lo, hi): (f64, f64),
    what: &str,
    line: usize,
    notes: &mut Vec<Note>,
) -> Vec<(f64, usize)> {
    let (first, last) = (nm[0], nm[nm.len() - 1]);
    let (low, high) = (first > lo - 1.0, last < hi + 1.0);
    if low || high {
        notes.push(Note {
            line,
            message: format!(
                "{what} is tabulated from {first} to {last} nm: its end values are used out to the traced {lo} to {hi} nm, as the design tools extrapolate"
            ),
            unknown: false,
        });
    }
    let mut grid: Vec<(f64, usize)> = Vec::with_capacity(nm.len() + 2);
    if low {
        grid.push((lo - 1.0, 0));
    }
    grid.extend(nm.iter().copied().zip(0..));
    if high {
        grid.push((hi + 1.0, nm.len() - 1));
    }
    grid
}

/// The index of an imported medium at `nm`.
fn index_at(name: &str, origin: &Origin, nm: f64) -> f64 {
    match origin {
        Origin::BuiltIn => catalogue(name).map_or(1.0, |m| m.index(nm)),
        Origin::Catalogue(c) => vendor(c)
            .and_then(|c| c.glass(name))
            .map_or(1.0, |g| g.index(nm)),
        Origin::Model { nd, vd } if *vd == 0.0 => *nd,
        Origin::Model { nd, vd } => IndexModel::model_glass(*nd, *vd).index(nm),
    }
}

/// The entrance pupil's semi-diameter: the file's `ENPD`, or from `FNUM` (object at
/// infinity) or `OBNA` (finite object), else the stop's semi-diameter imaged (`FLOA`).
fn pupil_radius(lens: &Lens, fo: &crate::pupil::FirstOrder, object_distance: f64, n0: f64) -> f64 {
    match (&lens.pupil_diameter, &lens.aperture) {
        (Some(epd), _) if *epd > 0.0 => epd / 2.0,
        (_, Some((key, value, _)))
            if key == "FNUM"
                && *value > 0.0
                && fo.efl.is_finite()
                && object_distance.is_infinite() =>
        {
            fo.efl / (2.0 * value)
        }
        (_, Some((key, value, _)))
            if key == "OBNA" && *value > 0.0 && object_distance.is_finite() =>
        {
            (object_distance + fo.pupil_z) * (value / n0).clamp(0.0, 0.999_999).asin().tan()
        }
        _ => fo.pupil_radius,
    }
}

/// A surface's profile for the real-ray searches: out to `clear`, within where the surface
/// exists (a sphere short of its hemisphere, a conic short of its limit).
fn search_profile(s: &Surface, clear: f64) -> Profile {
    let mut p = profile(s);
    p.clear = clear;
    if let Some(r) = p.radius
        && p.is_spherical()
    {
        p.clear = p.clear.min(0.999 * r.abs());
    }
    let q = (1.0 + p.conic) * p.curvature() * p.curvature();
    if !p.is_spherical() && q > 0.0 {
        p.clear = p.clear.min(0.999 / q.sqrt());
    }
    p
}

/// Semi-diameters the file leaves to the design tool (`DIAM` absent or 0 on a surface of an
/// element, a mirror, the stop or the image), computed as the design tools' automatic
/// semi-diameters are: the largest distance from the axis at which the real rays of every
/// field meet the surface, each field's chief ray aimed through the stop's centre and 64
/// rays through the rim of the paraxial entrance pupil around where the chief ray crosses
/// its plane. A coaxial
/// system with fields given as angles (object at infinity) or object heights only; `None`
/// where every such surface has its semi-diameter.
fn automatic_semi_diameters(
    path: &Path,
    lens: &Lens,
    options: &Options,
) -> Result<Option<(Lens, Note)>> {
    let surfaces = &lens.surfaces;
    let last = surfaces.len() - 1;
    let glass_after = |k: usize| surfaces[k].glass.is_some() && !surfaces[k].mirror;
    let needs: Vec<usize> = (1..=last)
        .filter(|&k| {
            let s = &surfaces[k];
            s.kind != "COORDBRK"
                && s.semi_diameter <= 0.0
                && (k == last || s.stop || s.mirror || glass_after(k) || glass_after(k - 1))
        })
        .collect();
    if needs.is_empty() {
        return Ok(None);
    }
    match computed_semi_diameters(path, lens, options, &needs) {
        Ok(computed) => Ok(Some(computed)),
        // Where only the image has none and it cannot be computed (a folded system), the
        // image detector is sized as without it (`--detector-size` sets it).
        Err(_) if needs == [last] => Ok(None),
        Err(e) => Err(e),
    }
}

/// [`automatic_semi_diameters`] of the surfaces `needs`.
fn computed_semi_diameters(
    path: &Path,
    lens: &Lens,
    options: &Options,
    needs: &[usize],
) -> Result<(Lens, Note)> {
    let surfaces = &lens.surfaces;
    let last = surfaces.len() - 1;
    let first_need = needs[0];
    let lens_err = |message: String| Error::Lens {
        path: path.to_path_buf(),
        line: surfaces[first_need].line,
        message: format!(
            "surface {first_need} has no semi-diameter (DIAM) and {message}: give the file's DIAM"
        ),
    };
    if surfaces
        .iter()
        .any(|s| s.breaks_axis(false) || s.kind == "TOROIDAL")
    {
        return Err(lens_err(
            "automatic semi-diameters are computed only for coaxial systems without toroids".into(),
        ));
    }
    // The medium after each surface at the primary wavelength (after a mirror, the one
    // before it); glass errors are the main pass's, so its notes are dropped here.
    let primary_nm = lens.primary_um.map_or(D_LINE_NM, |w| w * 1000.0);
    let mut scratch = Vec::new();
    let mut n_after = vec![1.0; surfaces.len()];
    for (k, s) in surfaces.iter().enumerate() {
        n_after[k] = if s.mirror && k > 0 {
            n_after[k - 1]
        } else if let Some((glass, line)) = &s.glass {
            let (name, origin) = find_glass(path, lens, glass, *line, options, &mut scratch)?;
            index_at(&name, &origin, primary_nm)
        } else {
            1.0
        };
    }
    let stop = (1..last).find(|&k| surfaces[k].stop).unwrap_or(1);
    let index = |k: usize| n_after[k];
    let Some(fo) = crate::pupil::first_order(lens, stop, &index) else {
        return Err(lens_err("the system has no paraxial entrance pupil".into()));
    };
    let object_distance = surfaces[0].thickness;
    let pupil_r = pupil_radius(lens, &fo, object_distance, index(0));
    if pupil_r.is_nan() || pupil_r <= 0.0 {
        return Err(lens_err(
            "the entrance pupil has no size (FLOA with a stop of no semi-diameter)".into(),
        ));
    }
    let pupil_c = DVec3::new(0.0, 0.0, fo.pupil_z);
    // Surfaces are searched out to a generous radius: four times the pupil and the largest
    // semi-diameter the file gives.
    let given = surfaces.iter().map(|s| s.semi_diameter).fold(0.0, f64::max);
    let reach = 4.0 * (pupil_r + given);
    let mut z = 0.0;
    let mut steps = Vec::new();
    let mut step_of = vec![usize::MAX; surfaces.len()];
    for (k, s) in surfaces.iter().enumerate().skip(1) {
        let mut wide = s.clone();
        if wide.semi_diameter <= 0.0 {
            wide.semi_diameter = reach;
        }
        step_of[k] = steps.len();
        steps.push((
            z,
            search_profile(&wide, reach.max(wide.semi_diameter)),
            s.mirror,
            index(k),
        ));
        z += s.thickness;
    }
    let first_z = steps
        .iter()
        .map(|s| s.0 - s.1.bounds().0)
        .fold(fo.pupil_z, f64::min);
    let z_start = first_z - 5.0;
    let Some(sequence) = crate::chief::Sequence::new(steps, step_of[stop], index(0)) else {
        return Err(lens_err("its stop is not in the sequence".into()));
    };
    let fields: Vec<(f64, f64)> = if lens.fields.is_empty() {
        vec![(0.0, 0.0)]
    } else {
        lens.fields
            .iter()
            .zip(lens.field_weights.iter().chain(std::iter::repeat(&1.0)))
            .filter(|(_, w)| **w > 0.0)
            .map(|(f, _)| *f)
            .collect()
    };
    let mut widest = vec![0.0f64; surfaces.len()];
    const RIM: usize = 64;
    // Ray j's offset in the pupil's plane from the chief ray's crossing: the rim, then the
    // chief ray itself (j = RIM).
    let rim = |j: usize| {
        if j == RIM {
            DVec3::ZERO
        } else {
            let a = std::f64::consts::TAU * j as f64 / RIM as f64;
            DVec3::new(pupil_r * a.cos(), pupil_r * a.sin(), 0.0)
        }
    };
    for (i, &field) in fields.iter().enumerate() {
        let unaimed = || lens_err(format!("the chief ray of field {} cannot be aimed", i + 1));
        let traced: Vec<Option<Vec<DVec3>>> = if object_distance.is_infinite() {
            let (ax, ay) = match lens.field_type {
                _ if field == (0.0, 0.0) => (0.0, 0.0),
                0 => (field.0.to_radians(), field.1.to_radians()),
                t => {
                    return Err(lens_err(format!(
                        "field type {t} with an object at infinity (field angles, FTYP 0, are supported)"
                    )));
                }
            };
            let Some(d) = DVec3::new(ax.tan(), ay.tan(), 1.0).try_normalize() else {
                return Err(lens_err(format!(
                    "field {}'s angles give no direction",
                    i + 1
                )));
            };
            let guess = pupil_c + d * ((z_start - pupil_c.z) / d.z);
            let Some(centre) = sequence.aim_collimated(d, z_start, guess) else {
                return Err(unaimed());
            };
            // The beam's rim: the entrance pupil's circle in its plane, around where the
            // chief ray crosses it, as the design tools fill the pupil.
            let crossing = centre + d * ((pupil_c.z - centre.z) / d.z);
            (0..=RIM)
                .map(|j| {
                    let q = crossing + rim(j);
                    sequence.trace(q + d * ((z_start - q.z) / d.z), d)
                })
                .collect()
        } else {
            let (hx, hy) = match lens.field_type {
                _ if field == (0.0, 0.0) => (0.0, 0.0),
                1 => field,
                t => {
                    return Err(lens_err(format!(
                        "field type {t} with a finite object (object heights, FTYP 1, are supported)"
                    )));
                }
            };
            let p = DVec3::new(hx, hy, -object_distance);
            let Some(d) = sequence.aim_from_point(p, pupil_c) else {
                return Err(unaimed());
            };
            // Where the chief ray crosses the pupil's plane: the rim is around it there.
            let centre = p + d * ((pupil_c.z - p.z) / d.z);
            (0..=RIM)
                .map(|j| {
                    let d = (centre + rim(j) - p).try_normalize()?;
                    sequence.trace(p, d)
                })
                .collect()
        };
        for (j, pts) in traced.iter().enumerate() {
            let Some(pts) = pts else {
                return Err(lens_err(format!(
                    "ray {j} of field {}'s beam (the pupil's rim) misses a surface or is totally reflected",
                    i + 1
                )));
            };
            for &k in needs {
                let q = pts[step_of[k]];
                widest[k] = widest[k].max(q.x.hypot(q.y));
            }
        }
    }
    let mut out = lens.clone();
    let mut parts = Vec::new();
    for &k in needs {
        // A hair wider than the widest ray, so that the rays themselves pass.
        let r = widest[k] * (1.0 + 1e-9) + 1e-9;
        out.surfaces[k].semi_diameter = r;
        parts.push(format!("{k}: {r:.4}"));
    }
    let note = Note {
        line: surfaces[first_need].line,
        message: format!(
            "semi-diameters the file does not give (DIAM), computed as the design tools' automatic ones: the widest of each field's aimed chief ray and {RIM} rays through the rim of the paraxial entrance pupil ({pupil_r:.4} mm) around it, mm: {}",
            parts.join(", ")
        ),
        unknown: false,
    };
    Ok((out, note))
}

/// Writes the scene of `lens` (read from `path`).
pub fn write(path: &Path, lens: &Lens, options: &Options) -> Result<Imported> {
    let automatic = automatic_semi_diameters(path, lens, options)?;
    let lens = automatic.as_ref().map_or(lens, |a| &a.0);
    let lens_err = |line: usize, message: String| Error::Lens {
        path: path.to_path_buf(),
        line,
        message,
    };
    let mut notes = lens.notes.clone();
    notes.extend(automatic.as_ref().map(|a| a.1.clone()));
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
    // The medium after each surface: its glass, or after a mirror the medium before it.
    let mut after: Vec<Option<(String, usize)>> = Vec::with_capacity(surfaces.len());
    for (k, s) in surfaces.iter().enumerate() {
        let m = if s.mirror && k > 0 {
            after[k - 1].clone()
        } else {
            s.glass.clone()
        };
        after.push(m);
    }
    // Elements: a glass after surface k means surfaces k and k + 1 bound a solid.
    let mut elements: Vec<Element> = Vec::new();
    let mut media: Vec<(String, Origin)> = Vec::new();
    // The file's glass names with the medium each became.
    let mut resolved: Vec<(String, String, Origin)> = Vec::new();
    for k in 1..last {
        let s = &surfaces[k];
        let Some((glass, gline)) = &after[k] else {
            continue;
        };
        let next = &surfaces[k + 1];
        if s.mirror {
            // Reflected inside glass (a Mangin or back-surface mirror): the way out must be
            // the surface the light came in by, so the solid is the one already built.
            let back_in =
                k >= 2 && coincide(&surfaces[k - 1], &frames[k - 1], next, &frames[k + 1]);
            if back_in && after[k - 1].as_ref().map(|g| &g.0) == Some(glass) {
                continue;
            }
            return Err(lens_err(
                next.line,
                format!(
                    "surface {}: light reflected inside glass {glass} by the mirror at surface {k} leaves through a surface other than the one it entered by (surface {}): not imported",
                    next.number,
                    k - 1
                ),
            ));
        }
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
        if s.thickness == 0.0 {
            return Err(lens_err(
                s.line,
                format!("surface {k}: glass {glass} with thickness 0 (elements need a thickness)"),
            ));
        }
        let (name, cat) = find_glass(path, lens, glass, *gline, options, &mut notes)?;
        resolved.push((glass.clone(), name.clone(), cat.clone()));
        if !media.iter().any(|m| m.0 == name) {
            media.push((name.clone(), cat));
        }
        for (surf, what) in [(s, "front"), (next, "back")] {
            if surf.kind == "TOROIDAL" {
                return Err(lens_err(
                    surf.line,
                    format!(
                        "surface {}: a toroidal {what} of a lens element is not imported (toroidal mirrors in air are)",
                        surf.number
                    ),
                ));
            }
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
        // Light towards -z (after an odd number of mirrors): the solid is the same, its
        // front vertex the file's later surface.
        let (front, back, at) = if s.thickness > 0.0 {
            (s, next, k)
        } else {
            (next, s, k + 1)
        };
        elements.push(Element {
            name: format!("L{}", elements.len() + 1),
            front,
            back,
            thickness: s.thickness.abs(),
            medium: name,
            position: frames[at].0,
            rotation: frames[k].1,
            aperture,
            fp: profile(front),
            bp: profile(back),
            bore: 0.0,
        });
    }
    // Mirrors in air: thin aspheres at their vertices.
    let mut mirrors: Vec<Mirror> = Vec::new();
    for k in 1..last {
        let s = &surfaces[k];
        if !s.mirror || after[k].is_some() {
            continue;
        }
        if s.semi_diameter <= 0.0 {
            return Err(lens_err(
                s.line,
                format!("surface {k}: the mirror needs a semi-diameter (DIAM)"),
            ));
        }
        let mut p = profile(s);
        let (dx, dy) = s.aperture_decentre;
        let decentred = dx != 0.0 || dy != 0.0;
        let mut hole: f64 = 0.0;
        let mut window = None;
        match (s.rectangle, s.clap) {
            (Some((hx, hy)), _) => {
                window = Some(Window {
                    center: [dx, dy],
                    half: [hx, hy],
                    round: false,
                })
            }
            (None, Some((inner, outer))) if decentred => {
                window = Some(Window {
                    center: [dx, dy],
                    half: [outer, outer],
                    round: true,
                });
                if inner > 0.0 {
                    notes.push(Note {
                        line: s.line,
                        message: format!(
                            "surface {k}: the inner radius {inner} mm of a decentred CLAP is not built"
                        ),
                        unknown: false,
                    });
                }
            }
            (None, Some((inner, outer))) => {
                if outer > 0.0 {
                    p.clear = p.clear.min(outer);
                }
                hole = inner.max(0.0);
            }
            (None, None) => {}
        }
        if let Some((inner, outer)) = s.obscuration {
            if inner == 0.0 && !decentred && window.is_none() {
                hole = hole.max(outer);
            } else {
                notes.push(Note {
                    line: s.line,
                    message: format!(
                        "surface {k}: the obscuration (OBSC {inner} {outer}) is not built"
                    ),
                    unknown: false,
                });
            }
        }
        if let Some(w) = &window {
            p.clear = w.reach();
        }
        if !p.defined_at(p.clear)
            || (p.is_spherical() && p.radius.is_some_and(|r| r.abs() <= p.clear))
        {
            return Err(lens_err(
                s.line,
                format!(
                    "surface {k}: the mirror's surface is not defined out to {} mm from its axis",
                    p.clear
                ),
            ));
        }
        if hole >= p.clear {
            return Err(lens_err(
                s.line,
                format!(
                    "surface {k}: the mirror's hole ({hole} mm) is not smaller than its semi-diameter ({} mm)",
                    p.clear
                ),
            ));
        }
        let toroid = toroid_radius(s);
        if let Some(radius) = toroid
            && !(Toroid { profile: p, radius }).defined()
        {
            return Err(lens_err(
                s.line,
                format!(
                    "surface {k}: the toroid (radius of rotation {radius} mm) is not defined out to {} mm from its axis",
                    p.clear
                ),
            ));
        }
        mirrors.push(Mirror {
            name: format!("M{}", mirrors.len() + 1),
            surface: s,
            index: k,
            profile: p,
            hole,
            window,
            toroid,
        });
    }
    // Apertures of refracting surfaces are not built: the clear semi-diameter is. A central
    // obscuration (`OBSC 0 r`) on a surface with air on one side is: a black disc of radius
    // r in that air, just clear of the surface (the design tools block those rays at the
    // surface itself; the disc blocks them 1 um past the surface's farthest point within r).
    let mut obscurations: Vec<(usize, f64, DVec3, DMat3)> = Vec::new();
    for (k, s) in surfaces.iter().enumerate() {
        if s.mirror && after[k].is_none() {
            continue;
        }
        let mut obsc = s.obscuration.is_some();
        if let Some((0.0, r)) = s.obscuration
            && !s.mirror
            && k > 0
            && k < last
            && r > 0.0
        {
            // The air after the surface lies towards +z of its frame where light leaves it
            // forwards (positive thickness), else towards -z; the air before, the other way.
            let forwards = if s.thickness >= 0.0 { 1.0 } else { -1.0 };
            let side = match (after[k - 1].is_none(), after[k].is_none()) {
                (_, true) => Some(forwards),
                (true, false) => Some(-forwards),
                (false, false) => None,
            };
            let p = profile(s);
            if let Some(side) = side
                && p.defined_at(r)
            {
                let reach = (0..=64)
                    .map(|i| p.sag((r * f64::from(i) / 64.0).powi(2)) * side)
                    .fold(0.0, f64::max);
                let (v, rot) = frames[k];
                obscurations.push((
                    k,
                    r,
                    v + rot * DVec3::new(0.0, 0.0, side * (reach + 1e-3)),
                    rot,
                ));
                obsc = false;
            }
        }
        for (what, given) in [
            ("CLAP", s.clap.is_some()),
            ("SQAP", s.rectangle.is_some()),
            ("OBSC", obsc),
        ] {
            if given {
                notes.push(Note {
                    line: s.line,
                    message: format!(
                        "surface {k}: the aperture {what} is built only on mirrors; DIAM is the clear semi-diameter"
                    ),
                    unknown: false,
                });
            }
        }
    }
    if elements.is_empty() && mirrors.is_empty() {
        return Err(lens_err(
            0,
            "the system has no glass between two surfaces and no mirror: nothing to build".into(),
        ));
    }
    // One mechanical diameter per cemented group, so that the shared faces match.
    let groups = {
        let mut groups = Vec::new();
        let mut k = 0;
        while k < elements.len() {
            let mut j = k;
            while j + 1 < elements.len()
                && (std::ptr::eq(elements[j].back, elements[j + 1].front)
                    || std::ptr::eq(elements[j].front, elements[j + 1].back))
            {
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
        raymap_engine::shapes::thinnest(&clip(&e.fp), &clip(&e.bp), e.thickness, a)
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
                        "surfaces {}-{}: the element is {t:.4} mm thick at {r:.3} mm from the axis (an edge thinner than zero): check DIAM, MEMA and DISZ (without --exact-edges the importer shrinks it)",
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
                        "surfaces {}-{}: diameter {:.3} mm shrunk to {:.3} mm, where the edge is {FITTED_EDGE_MM} mm thick (the file's surfaces cross inside it; --exact-edges refuses)",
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

    // A later pass of the beam through a mirror or an element (the image behind a
    // Cassegrain's primary): the design tools trace surfaces in sequence and need no hole,
    // a physical scene does. A pass through the middle of a mirror cuts a hole as wide as
    // the beam there; any other pass is refused or noted.
    let path_points: Vec<(usize, DVec3, f64)> = (1..=last)
        .filter(|&k| surfaces[k].kind != "COORDBRK")
        .map(|k| (k, frames[k].0, surfaces[k].semi_diameter))
        .collect();
    // Where the beam from a to b crosses the plane through `v` across `axis` displaced by
    // `dz(beam)` (a surface's sag at the beam's radius): `(fraction, distance of the beam's
    // centre from v, the beam's radius)`. The radius is the larger of the two
    // semi-diameters interpolated at the vertex plane and at the sag: a bound, since every
    // ray's distance from the line is convex along it.
    let crossing = |a: (usize, DVec3, f64),
                    b: (usize, DVec3, f64),
                    v: DVec3,
                    rot: DMat3,
                    dz: &dyn Fn(f64) -> f64|
     -> Option<(DVec3, f64)> {
        let axis = rot * DVec3::Z;
        let along = (b.1 - a.1).dot(axis);
        if along == 0.0 {
            return None;
        }
        let at = |z: f64| ((v - a.1).dot(axis) + z) / along;
        let s0 = at(0.0);
        if !(s0 > 0.0 && s0 < 1.0) {
            return None;
        }
        let beam = |s: f64| a.2 + s.clamp(0.0, 1.0) * (b.2 - a.2);
        let b0 = beam(s0);
        let radius = b0.max(beam(at(dz(b0))));
        let x = a.1 + s0 * (b.1 - a.1) - v;
        Some((rot.transpose() * x, radius))
    };
    // The path's segments run between the vertices, the beam's axis only in a coaxial
    // system; an off-axis one is left as the file builds it.
    let coaxial = surfaces.iter().all(|s| !s.breaks_axis(false))
        && mirrors.iter().all(|m| m.window.is_none());
    if !coaxial && !mirrors.is_empty() {
        notes.push(Note {
            line: 0,
            message: "the system is not coaxial: no holes or obscurations are inferred where later passes of the beam cross a mirror".into(),
            unknown: false,
        });
    }
    for m in mirrors.iter_mut().filter(|_| coaxial) {
        let (v, rot) = frames[m.index];
        let p = m.profile;
        for w in path_points.windows(2) {
            let (a, b) = (w[0], w[1]);
            if a.0 == m.index || b.0 == m.index {
                continue;
            }
            let Some((x, beam)) = crossing(a, b, v, rot, &|r: f64| p.sag(r * r)) else {
                continue;
            };
            let rho = x.x.hypot(x.y);
            let inside = match &m.window {
                Some(w) => Window {
                    half: [w.half[0] + beam, w.half[1] + beam],
                    ..*w
                }
                .contains(x.x, x.y),
                None => rho < p.clear + beam,
            };
            if !inside {
                continue;
            }
            if b.0 < m.index {
                notes.push(Note {
                    line: m.surface.line,
                    message: format!(
                        "surface {}: the mirror stands in the beam from surface {} to {} (an obscuration, as in the real system)",
                        m.index, a.0, b.0
                    ),
                    unknown: false,
                });
                continue;
            }
            if rho <= 1e-9 * (1.0 + v.length()) && m.window.is_none() {
                let hole = beam * 1.001;
                if hole >= p.clear {
                    return Err(lens_err(
                        m.surface.line,
                        format!(
                            "surface {}: the beam from surface {} to {} crosses the mirror {beam:.4} mm wide, wider than the mirror",
                            m.index, a.0, b.0
                        ),
                    ));
                }
                if hole > m.hole {
                    notes.push(Note {
                        line: m.surface.line,
                        message: format!(
                            "surface {}: a central hole of radius {hole:.4} mm, where the beam from surface {} to {} crosses the mirror (the file gives none; the semi-diameters of {} and {} bound the beam)",
                            m.index, a.0, b.0, a.0, b.0
                        ),
                        unknown: false,
                    });
                    m.hole = hole;
                }
            } else {
                notes.push(Note {
                    line: m.surface.line,
                    message: format!(
                        "surface {}: the beam from surface {} to {} may cross the mirror {rho:.3} mm from its axis; no hole is cut",
                        m.index, a.0, b.0
                    ),
                    unknown: false,
                });
            }
        }
    }
    for e in elements.iter_mut().filter(|_| coaxial) {
        let (v, rot) = (e.position, e.rotation);
        let own = [e.front.number, e.back.number];
        for w in path_points.windows(2) {
            let (a, b) = (w[0], w[1]);
            if own.contains(&a.0) || own.contains(&b.0) {
                continue;
            }
            for (plane, p) in [(0.0, &e.fp), (e.thickness, &e.bp)] {
                let Some((x, beam)) = crossing(
                    a,
                    b,
                    v + rot * DVec3::new(0.0, 0.0, plane),
                    rot,
                    &|r: f64| p.sag((r * r).min(p.clear * p.clear)),
                ) else {
                    continue;
                };
                if x.x.hypot(x.y) >= e.aperture + beam {
                    continue;
                }
                if b.0 < e.front.number.min(e.back.number) {
                    notes.push(Note {
                        line: surfaces[a.0].line,
                        message: format!(
                            "surfaces {}-{}: element {} (surfaces {}-{}) stands in the beam (an obscuration, as in the real system)",
                            a.0, b.0, e.name, e.front.number, e.back.number
                        ),
                        unknown: false,
                    });
                    break;
                }
                // A later pass along the axis: a central hole as wide as the beam there,
                // as a Mangin primary has for its relay (the file, sequential, gives none).
                let (rho, clear) = (x.x.hypot(x.y), e.fp.clear.min(e.bp.clear));
                let bore = beam * 1.001;
                if rho > 1e-9 * (1.0 + v.length()) || bore >= clear {
                    return Err(lens_err(
                        surfaces[a.0].line,
                        format!(
                            "surfaces {}-{}: the beam passes through element {} (surfaces {}-{}) {rho:.3} mm from its axis and {beam:.3} mm wide, where no central hole inside its clear semi-diameter {clear:.3} mm lets it pass",
                            a.0, b.0, e.name, e.front.number, e.back.number
                        ),
                    ));
                }
                if bore > e.bore {
                    notes.push(Note {
                        line: surfaces[a.0].line,
                        message: format!(
                            "element {} (surfaces {}-{}) gets a central hole of radius {bore:.4} mm, where the beam from surface {} to {} passes through it (the file gives none; the semi-diameters of {} and {} bound the beam)",
                            e.name, e.front.number, e.back.number, a.0, b.0, a.0, b.0
                        ),
                        unknown: false,
                    });
                    e.bore = bore;
                }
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
                && !s.mirror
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
    let primary_nm = lens.primary_um.map_or(D_LINE_NM, |w| w * 1000.0);
    let coated = coat_faces(
        path, lens, &elements, &after, &resolved, options, primary_nm, &mut notes,
    )?;
    let folded = surfaces.iter().any(|s| s.mirror);
    if folded && options.housing {
        notes.push(Note {
            line: 0,
            message:
                "the system has mirrors: --housing paints the lens edges black but builds no tube"
                    .into(),
            unknown: false,
        });
    }
    // The header (its notes are written last, when all are known), then the scene.
    let mut head = String::new();
    let file = path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    );
    let _ = writeln!(
        head,
        "# Imported by `raymap import` from {file}{}.",
        if lens.name.is_empty() {
            String::new()
        } else {
            format!(" ({})", lens.name)
        }
    );
    let _ = writeln!(
        head,
        "# Elements are solid lenses L1, L2, ...{} in the order of the file's surfaces; edit freely.",
        if folded {
            " and mirrors M1, M2, ..."
        } else {
            ""
        }
    );
    let mut t = String::new();
    let stem = path
        .file_stem()
        .map_or("lens".into(), |s| s.to_string_lossy().into_owned());
    let _ = writeln!(t, "name = {:?}\nunit = \"mm\"\n", stem);
    for (name, origin) in &media {
        let _ = match origin {
            Origin::Model { nd, vd: 0.0 } => {
                writeln!(t, "[[media]]\nname = {name:?}\nn = {}", f(*nd))
            }
            Origin::Model { nd, vd } => writeln!(
                t,
                "[[media]]\nname = {name:?}\nmodel_glass = [{}, {}]",
                f(*nd),
                f(*vd)
            ),
            Origin::BuiltIn => writeln!(t, "[[media]]\nname = {name:?}\nglass = {name:?}"),
            Origin::Catalogue(c) => writeln!(
                t,
                "[[media]]\nname = {name:?}\nglass = {name:?}\ncatalogue = {c:?}"
            ),
        };
        t.push('\n');
    }
    t.push_str(&coated.toml);
    let mut files = coated.files;
    let painted = options.housing || !stops.is_empty() || !obscurations.is_empty();
    match &options.paint_abg {
        Some(name) if !painted => {
            return Err(lens_err(
                0,
                format!(
                    "--paint-abg {name}: the scene has no black paint to scatter (the file has no stop; add --housing)"
                ),
            ));
        }
        Some(name) => {
            let (file_name, text, source) = paint_abg_file(path, lens, options, name)?;
            let _ = writeln!(
                t,
                "# Black paint: ABg data {name} of {source} (the file beside this scene), its scatter aimed at the image.\n[[surfaces]]\nname = \"black_paint\"\nkind = \"absorber\"\nscatter = [{{ model = \"abg_file\", file = {file_name:?}, name = {name:?}, toward = [\"image\"] }}]\n"
            );
            files.push((file_name, text));
        }
        None if painted => {
            let _ = writeln!(
                t,
                "[[surfaces]]\nname = \"black_paint\"\nkind = \"lambertian\"\nreflectance = 0.05\n"
            );
        }
        None => {}
    }
    if folded {
        let _ = writeln!(
            t,
            "# Mirrors are bare aluminium, as the design tools take an uncoated mirror.\n[[surfaces]]\nname = \"{MIRROR_SURFACE}\"\nkind = \"mirror\"\nmetal = \"Al\"\n"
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
        if let Some(q) = p.qbfs {
            let list: Vec<String> = q.q.coefficients[..q.q.terms()]
                .iter()
                .map(|a| f(*a))
                .collect();
            let _ = write!(
                out,
                ", qbfs = [{}], norm_radius = {}",
                list.join(", "),
                f(q.q.norm_radius)
            );
        }
        let _ = write!(out, ", clear_diameter = {} }}", f(2.0 * p.clear));
        out
    };
    for (ei, e) in elements.iter().enumerate() {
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
            f(e.thickness),
            f(2.0 * e.aperture),
            v3(e.position)
        );
        if e.bore > 0.0 {
            let _ = writeln!(t, "hole_radius = {}", f(e.bore));
        }
        if e.rotation != DMat3::IDENTITY {
            let [a, b, c] = euler_deg(e.rotation);
            let _ = writeln!(t, "rotate_deg = [{}, {}, {}]", f(a), f(b), f(c));
        }
        let mut faces: Vec<String> = Vec::new();
        if options.housing {
            faces.push("edge = \"black_paint\"".into());
            if e.bore > 0.0 {
                faces.push("bore = \"black_paint\"".into());
            }
        }
        for (face, surf) in [("front", e.front), ("back", e.back)] {
            if surf.mirror {
                faces.push(format!("{face} = \"{MIRROR_SURFACE}\""));
            }
        }
        if !faces.is_empty() {
            let _ = writeln!(t, "faces = {{ {} }}", faces.join(", "));
        }
        let on: Vec<String> = ["front", "back"]
            .iter()
            .zip(&coated.faces[ei])
            .filter_map(|(face, c)| c.as_ref().map(|c| format!("{face} = {c:?}")))
            .collect();
        if !on.is_empty() {
            let _ = writeln!(t, "coatings = {{ {} }}", on.join(", "));
        }
        t.push('\n');
    }
    for m in &mirrors {
        let s = m.surface;
        let _ = writeln!(
            t,
            "# Surface {} of the lens file (line {}): a mirror{}{}",
            m.index,
            s.line,
            if s.comment.is_empty() {
                String::new()
            } else {
                format!(", {}", s.comment)
            },
            if s.stop { "; the aperture stop" } else { "" }
        );
        let _ = writeln!(
            t,
            "[[objects]]\nname = {:?}\nshape = \"asphere\"\nprofile = {}",
            m.name,
            profile_toml(&m.profile)
        );
        if m.hole > 0.0 {
            let _ = writeln!(t, "hole_radius = {}", f(m.hole));
        }
        if let Some(r) = m.toroid {
            let _ = writeln!(t, "rotation_radius = {}", f(r));
        }
        if let Some(w) = &m.window {
            let size = if w.round {
                format!("radius = {}", f(w.half[0]))
            } else {
                format!("size = [{}, {}]", f(2.0 * w.half[0]), f(2.0 * w.half[1]))
            };
            let _ = writeln!(
                t,
                "window = {{ center = [{}, {}], {size} }}",
                f(w.center[0]),
                f(w.center[1])
            );
        }
        let (pos, rot) = frames[m.index];
        let _ = writeln!(t, "position = {}", v3(pos));
        if rot != DMat3::IDENTITY {
            let [a, b, c] = euler_deg(rot);
            let _ = writeln!(t, "rotate_deg = [{}, {}, {}]", f(a), f(b), f(c));
        }
        let _ = writeln!(t, "surface = \"{MIRROR_SURFACE}\"\n");
    }
    // The first surface with an aperture (a coordinate break has none) and where it is.
    let (_, first) = surfaces
        .iter()
        .enumerate()
        .skip(1)
        .find(|(_, s)| s.kind != "COORDBRK" && s.semi_diameter > 0.0)
        .unwrap_or((1, &surfaces[1]));
    let image = &surfaces[last];
    let (image_pos, image_rot) = frames[last];
    // The light reaches the image along its axis, or against it after an odd number of
    // reflections.
    let reflections = surfaces[1..last].iter().filter(|s| s.mirror).count();
    let axis = image_rot * DVec3::Z * if reflections % 2 == 1 { -1.0 } else { 1.0 };
    let z_min = elements
        .iter()
        .map(|e| e.position.z)
        .fold(f64::INFINITY, f64::min);
    let z_max = elements
        .iter()
        .map(|e| e.position.z + e.thickness)
        .fold(f64::NEG_INFINITY, f64::max);
    let housing_r = elements.iter().map(|e| e.aperture).fold(0.0, f64::max) * 1.05 + 0.5;
    if options.housing && !folded {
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
    for (n, &(k, r, pos, rot)) in obscurations.iter().enumerate() {
        let _ = writeln!(
            t,
            "# The central obscuration of surface {k} (OBSC, line {}).\n[[objects]]\nname = \"{}\"\nshape = \"disc\"\nradius = {}\nposition = {}\nsurface = \"black_paint\"",
            surfaces[k].line,
            if obscurations.len() == 1 {
                "obscuration".to_owned()
            } else {
                format!("obscuration{}", n + 1)
            },
            f(r),
            v3(pos)
        );
        if rot != DMat3::IDENTITY {
            let [a, b, c] = euler_deg(rot);
            let _ = writeln!(t, "rotate_deg = [{}, {}, {}]", f(a), f(b), f(c));
        }
        t.push('\n');
    }
    // The sources: one per field, each filling the entrance pupil.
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
    // First-order optics at the primary wavelength.
    let index = |k: usize| -> f64 {
        after[k].as_ref().map_or(1.0, |(g, _)| {
            resolved
                .iter()
                .find(|r| &r.0 == g)
                .map_or(1.0, |(_, name, origin)| index_at(name, origin, primary_nm))
        })
    };
    let stop = (1..last).find(|&k| surfaces[k].stop).unwrap_or(1);
    let fo = crate::pupil::first_order(lens, stop, &index);
    // Real rays for the chief rays, where the system is coaxial throughout.
    // Real rays are aimed through rotationally symmetric systems only.
    let moved = surfaces
        .iter()
        .any(|s| s.breaks_axis(false) || s.kind == "TOROIDAL");
    let sequence = if fo.is_some() && !moved {
        let real: Vec<usize> = (1..=last)
            .filter(|&k| surfaces[k].kind != "COORDBRK")
            .collect();
        let steps = real
            .iter()
            .map(|&k| {
                // Searched a little beyond the clear aperture, where the surface exists.
                let clear = (1.5 * surfaces[k].semi_diameter).max(1.0);
                let p = search_profile(&surfaces[k], clear);
                (frames[k].0.z, p, surfaces[k].mirror, index(k))
            })
            .collect();
        real.iter()
            .position(|&k| k == stop)
            .and_then(|at| crate::chief::Sequence::new(steps, at, index(0)))
    } else {
        None
    };
    let mut aimed = 0usize;
    let mut unaimed: Vec<usize> = Vec::new();
    let overfill = options.overfill.unwrap_or(OVERFILL);
    // The entrance pupil: centre (in the frame of surface 1) and semi-diameter.
    let (pupil_c, pupil_r) = match fo {
        Some(fo) => {
            let r = pupil_radius(lens, &fo, object_distance, index(0));
            notes.push(Note {
                line: surfaces[stop].line,
                message: format!(
                    "the entrance pupil (paraxial, at {primary_nm} nm, stop on surface {stop}): {:.4} mm behind surface 1, semi-diameter {:.4} mm{}; each field's beam is aimed at its centre and {:.0} % wider (--overfill)",
                    fo.pupil_z,
                    r,
                    match &lens.aperture {
                        Some((key, value, _)) if lens.pupil_diameter.is_none() && key != "FLOA" => format!(" (from {key} {value})"),
                        _ if lens.pupil_diameter.is_some() => " (ENPD)".to_owned(),
                        _ => " (the stop's semi-diameter imaged)".to_owned(),
                    },
                    100.0 * overfill
                ),
                unknown: false,
            });
            (DVec3::new(0.0, 0.0, fo.pupil_z), r)
        }
        None => {
            let r = match lens.pupil_diameter {
                Some(epd) if epd > 0.0 => epd / 2.0,
                _ => first.semi_diameter,
            };
            notes.push(Note {
                line: 0,
                message: format!(
                    "no paraxial pupil (the system is not coaxial): each field's beam is aimed at the first vertex, {r} mm in radius, {:.0} % wider (--overfill)",
                    100.0 * overfill
                ),
                unknown: false,
            });
            (DVec3::ZERO, r)
        }
    };
    let chosen: Vec<usize> = if options.fields.is_empty() {
        (1..=lens.fields.len().max(1)).collect()
    } else {
        options.fields.clone()
    };
    for &k in &chosen {
        if k == 0 || k > lens.fields.len().max(1) {
            return Err(lens_err(
                lens.field_type_line,
                format!(
                    "--fields {k}: the file has {} fields (numbered from 1)",
                    lens.fields.len().max(1)
                ),
            ));
        }
    }
    // The beams start 5 mm before the first surface they could meet: the first lens
    // surface, a secondary mirror standing in front of it, or the pupil.
    let lowest = (1..=last)
        .filter(|&k| surfaces[k].kind != "COORDBRK" && surfaces[k].semi_diameter > 0.0)
        .map(|k| frames[k].0.z - profile(&surfaces[k]).bounds().0)
        .fold(-sag_front, f64::min)
        .min(pupil_c.z);
    let z_start = lowest - 5.0;
    let real_height_note = |notes: &mut Vec<Note>| {
        note_once(
            notes,
            lens.field_type_line,
            "field type 3 (real image height): no real chief ray was found to land at the height; the field is placed by the paraxial focal length or magnification".to_owned(),
        );
    };
    let mut sources = 0;
    for &k in &chosen {
        let field = lens.fields.get(k - 1).copied().unwrap_or((0.0, 0.0));
        let weight = lens.field_weights.get(k - 1).copied().unwrap_or(1.0);
        if weight <= 0.0 {
            notes.push(Note {
                line: lens.field_type_line,
                message: format!("field {k} has weight {weight}: no source"),
                unknown: false,
            });
            continue;
        }
        sources += 1;
        let ft = lens.field_type;
        let _ = writeln!(
            t,
            "# Field {k} of the lens file ({} {}, {}), weight {weight}.",
            f(field.0),
            f(field.1),
            match ft {
                0 => "degrees",
                1 => "object height, mm",
                2 => "paraxial image height, mm",
                _ => "real image height, mm",
            }
        );
        if object_distance.is_infinite() {
            let (ax, ay) = match ft {
                0 => (field.0.to_radians(), field.1.to_radians()),
                2 | 3 if fo.is_some_and(|fo| fo.efl.is_finite()) => {
                    let efl = fo.map_or(1.0, |fo| fo.efl);
                    let h = field.0.hypot(field.1);
                    let azimuth = DVec3::new(field.0, field.1, 0.0) / h.max(f64::MIN_POSITIVE);
                    let paraxial = (h / efl).atan();
                    // A real image height: the angle whose real chief ray lands there.
                    let real = (ft == 3 && h > 0.0)
                        .then(|| {
                            sequence.as_ref()?.angle_for_height(
                                h,
                                azimuth,
                                paraxial,
                                z_start,
                                &|d| pupil_c + d * ((z_start - pupil_c.z) / d.z),
                            )
                        })
                        .flatten();
                    if ft == 3 && h > 0.0 && real.is_none() {
                        real_height_note(&mut notes);
                    }
                    let theta = real.unwrap_or(paraxial);
                    (
                        (azimuth.x * theta.tan()).atan(),
                        (azimuth.y * theta.tan()).atan(),
                    )
                }
                _ if field == (0.0, 0.0) => (0.0, 0.0),
                other => {
                    return Err(lens_err(
                        lens.field_type_line,
                        format!(
                            "field type {other} with an object at infinity: field angles (FTYP 0) and, for a coaxial system, image heights (2, 3) are imported"
                        ),
                    ));
                }
            };
            let d = DVec3::new(ax.tan(), ay.tan(), 1.0);
            let Some(d) = d.try_normalize() else {
                return Err(lens_err(
                    lens.field_type_line,
                    format!(
                        "field {k}'s angles ({}, {}) give no direction",
                        field.0, field.1
                    ),
                ));
            };
            let paraxial = pupil_c + d * ((z_start - pupil_c.z) / d.z);
            let real = sequence
                .as_ref()
                .and_then(|q| q.aim_collimated(d, z_start, paraxial));
            if real.is_some() {
                aimed += 1;
            } else {
                unaimed.push(k);
            }
            let position = real.unwrap_or(paraxial);
            let _ = writeln!(
                t,
                "[[sources]]\nname = \"field{k}\"\nkind = \"beam\"\nposition = {}\ndirection = {}\nup = [0.0, 1.0, 0.0]\nradius = {}\npower_w = {}\nspectrum = {spectrum}\n",
                v3(position),
                v3(d),
                f(pupil_r * (1.0 + overfill)),
                f(weight)
            );
        } else {
            let (hx, hy) = match ft {
                // On the axis whatever the field type (a rotationally symmetric system images
                // the axis onto itself).
                _ if field == (0.0, 0.0) => (0.0, 0.0),
                0 => {
                    let reach = object_distance + pupil_c.z;
                    (
                        reach * field.0.to_radians().tan(),
                        reach * field.1.to_radians().tan(),
                    )
                }
                1 => field,
                2 | 3 if fo.is_some_and(|fo| fo.magnification != 0.0) => {
                    let m = fo.map_or(1.0, |fo| fo.magnification);
                    let h = field.0.hypot(field.1);
                    let azimuth = DVec3::new(field.0, field.1, 0.0) / h.max(f64::MIN_POSITIVE);
                    let real = (ft == 3 && h > 0.0)
                        .then(|| {
                            sequence.as_ref()?.height_for_height(
                                h,
                                azimuth,
                                h / m,
                                -object_distance,
                                pupil_c,
                            )
                        })
                        .flatten();
                    if ft == 3 && h > 0.0 && real.is_none() {
                        real_height_note(&mut notes);
                    }
                    let y = real.unwrap_or(h / m);
                    (azimuth.x * y, azimuth.y * y)
                }
                other => {
                    return Err(lens_err(
                        lens.field_type_line,
                        format!(
                            "field type {other} (an image height) needs a coaxial system to find the object point"
                        ),
                    ));
                }
            };
            let p = DVec3::new(hx, hy, -object_distance);
            // The cone around the chief ray, out to the widest point of the pupil's rim
            // about where the chief ray crosses the pupil's plane.
            let real = sequence.as_ref().and_then(|q| q.aim_from_point(p, pupil_c));
            if real.is_some() {
                aimed += 1;
            } else {
                unaimed.push(k);
            }
            let axis = real.unwrap_or_else(|| (pupil_c - p).normalize_or(DVec3::Z));
            let centre = p + axis * ((pupil_c.z - p.z) / axis.z);
            let r = pupil_r * (1.0 + overfill);
            let half = (0..64)
                .map(|i| {
                    let a = std::f64::consts::TAU * f64::from(i) / 64.0;
                    let q = centre + DVec3::new(r * a.cos(), r * a.sin(), 0.0);
                    (q - p).normalize_or(axis).dot(axis).clamp(-1.0, 1.0).acos()
                })
                .fold(0.0, f64::max)
                .to_degrees()
                .min(89.0);
            let _ = writeln!(
                t,
                "[[sources]]\nname = \"field{k}\"\nkind = \"spot\"\nposition = {}\ndirection = {}\nhalf_angle_deg = {}\npower_w = {}\nspectrum = {spectrum}\n",
                v3(p),
                v3(axis),
                f(half),
                f(weight)
            );
        }
    }
    if aimed > 0 {
        notes.push(Note {
            line: surfaces[stop].line,
            message: format!(
                "{aimed} of {sources} fields aimed by real rays: each chief ray crosses the stop's centre (surface {stop}) to 1e-9 mm"
            ),
            unknown: false,
        });
    }
    if sequence.is_some() && !unaimed.is_empty() {
        notes.push(Note {
            line: surfaces[stop].line,
            message: format!(
                "fields {unaimed:?}: no real chief ray through the stop's centre was found; aimed at the paraxial pupil's centre"
            ),
            unknown: false,
        });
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
    for n in &notes {
        let _ = writeln!(head, "# Note, {n}");
    }
    Ok(Imported {
        toml: head + &t,
        notes,
        elements: elements.len(),
        mirrors: mirrors.len(),
        sources,
        files,
    })
}

/// The ABg data `name` for the black paint: looked up in `--abg-file`s, then in the ABg data
/// file the lens file names (`COFN`) when it is next to it; the data block as a file for
/// beside the scene (its name, text) and where it came from.
fn paint_abg_file(
    path: &Path,
    lens: &Lens,
    options: &Options,
    name: &str,
) -> Result<(String, String, String)> {
    let mut searched: Vec<std::path::PathBuf> = options.abg_files.clone();
    if let Some((f, _)) = &lens.abg_file {
        let beside = path.parent().unwrap_or(Path::new(".")).join(f);
        if beside.is_file() {
            searched.push(beside);
        }
    }
    let mut known: Vec<String> = Vec::new();
    for file in &searched {
        let data = raymap_engine::scene::read_abg_file(file).map_err(Error::Data)?;
        if let Some(d) = data.iter().find(|d| d.name == name) {
            let mut text = format!(
                "! ABg data {name} of {}, as raymap import copied it.\nNAME {name} {}\n",
                file.display(),
                d.measured_nm
                    .map_or("0".into(), |nm| f((nm * 1e6).round() / 1e9))
            );
            // By angle of incidence, as the files list them (the rows are held by cosine).
            for &(cos_i, a, b, g) in d.rows.iter().rev() {
                let deg = (cos_i.clamp(-1.0, 1.0).acos().to_degrees() * 1e9).round() / 1e9;
                let _ = writeln!(text, "{} {} {} {}", f(deg), f(a), f(b), f(g));
            }
            let stem = path
                .file_stem()
                .map_or("lens".into(), |x| x.to_string_lossy().into_owned());
            return Ok((
                format!("{stem}-{name}.abg"),
                text,
                file.display().to_string(),
            ));
        }
        known.extend(data.into_iter().map(|d| d.name));
    }
    let message = if searched.is_empty() {
        match &lens.abg_file {
            Some((f, _)) => format!(
                "--paint-abg {name}: the ABg data file the lens file names ({f}) is not next to it; give one with --abg-file"
            ),
            None => format!("--paint-abg {name}: no ABg data file: give one with --abg-file"),
        }
    } else {
        let refs: Vec<&str> = known.iter().map(String::as_str).collect();
        format!(
            "--paint-abg: {} (in {})",
            raymap_format::names::unknown("ABg data", name, &refs),
            searched
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        )
    };
    Err(Error::Lens {
        path: path.to_path_buf(),
        line: lens.abg_file.as_ref().map_or(0, |x| x.1),
        message,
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

    /// A Mangin primary (glass in front, silvered at the back) whose image lies behind it:
    /// the beam from the secondary to the image passes through the element along its axis,
    /// so the element gets a central hole as wide as that beam there (the file gives none).
    /// A beam wider than the element's clear aperture is refused with its line. The central
    /// obscuration the file gives on the element's front is built as a black disc.
    #[test]
    fn a_later_pass_through_a_lens_element_bores_it() {
        let mangin = |secondary: f64| {
            format!(
                "MODE SEQ\nENPD 50\nSURF 0\n  DISZ INFINITY\nSURF 1\n  CURV -0.005\n  DISZ 5\n  GLAS N-BK7\n  DIAM 30\n  OBSC 0 10\nSURF 2\n  STOP\n  CURV -0.0033\n  DISZ -5\n  GLAS MIRROR\n  DIAM 30\nSURF 3\n  CURV -0.005\n  DISZ -60\n  DIAM 30\nSURF 4\n  CURV -0.001\n  DISZ 80\n  GLAS MIRROR\n  DIAM {secondary}\nSURF 5\n  DIAM 3\n"
            )
        };
        let path = Path::new("mangin.zmx");
        let lens = crate::zmx::parse(path, &mangin(8.0)).expect("parses");
        let out = write(path, &lens, &Options::default()).expect("writes");
        let t = &out.toml;
        // The beam's semi-diameter falls linearly from 8 at the secondary (z = -60) to 3 at
        // the image (z = 20): 4.25 mm at the element's front vertex (z = 0), plus 0.1 %.
        assert!(t.contains("hole_radius = 4.25"), "{t}");
        let notes: Vec<&str> = out.notes.iter().map(|n| n.message.as_str()).collect();
        assert!(
            notes
                .iter()
                .any(|n| n
                    .starts_with("element L1 (surfaces 1-2) gets a central hole of radius 4.25")),
            "{notes:?}"
        );
        // The central obscuration on the front (air before it): a black disc of radius 10
        // in that air, 1 um in front of the surface's farthest point within 10 mm (its sag
        // there, 200 - sqrt(200^2 - 10^2) = 0.250156 mm).
        assert!(
            t.contains("name = \"obscuration\"\nshape = \"disc\"\nradius = 10.0\nposition = [0.0, 0.0, -0.251156"),
            "{t}"
        );
        raymap_engine::Scene::parse(Path::new("mangin.toml"), t).expect("the scene loads");
        let lens = crate::zmx::parse(path, &mangin(120.0)).expect("parses");
        let e = write(path, &lens, &Options::default()).expect_err("refused");
        assert!(
            e.to_string().contains(
                "where no central hole inside its clear semi-diameter 30.000 mm lets it pass"
            ),
            "{e}"
        );
    }

    /// Semi-diameters the file leaves out are computed only where real rays can be aimed
    /// (a coaxial system): a tilted one is refused with the line of the first such surface,
    /// unless only the image lacks one (it is then sized as without it).
    #[test]
    fn automatic_semi_diameters_need_a_coaxial_system() {
        let text = "MODE SEQ\nENPD 4\nSURF 0\n  DISZ INFINITY\nSURF 1\n  TYPE COORDBRK\n  PARM 3 10\n  DISZ 0\nSURF 2\n  CURV 0.02\n  DISZ 3\n  GLAS N-BK7\nSURF 3\n  CURV -0.02\n  DISZ 40\n  DIAM 5\nSURF 4\n  DIAM 1\n";
        let path = Path::new("tilted.zmx");
        let lens = crate::zmx::parse(path, text).expect("parses");
        let e = write(path, &lens, &Options::default()).expect_err("refused");
        assert!(
            e.to_string().contains(":9: surface 2 has no semi-diameter (DIAM) and automatic semi-diameters are computed only for coaxial systems"),
            "{e}"
        );
        let text = text
            .replace("  GLAS N-BK7\n", "  GLAS N-BK7\n  DIAM 5\n")
            .replace("SURF 4\n  DIAM 1\n", "SURF 4\n");
        let lens = crate::zmx::parse(path, &text).expect("parses");
        let out = write(path, &lens, &Options::default()).expect("only the image lacks DIAM");
        assert!(
            !out.notes
                .iter()
                .any(|n| n.message.contains("semi-diameters the file does not give"))
        );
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
