//! The criterion language: an AND/OR/NOT tree of optical events along one ray.
//!
//! Two equal forms of one tree ([`Criterion`]): the text syntax of the command line
//! ([`parse`]) and JSON for programs (serde). Both name things as the scene dictionary does;
//! [`Criterion::bind`] resolves the names to ids and yields a [`Node`] tree of three kinds of
//! leaves, which is what the compiler ([`crate::compile`]) and the reference evaluator
//! ([`reference`]) work on. Grammar and examples: `docs/criteria.md`.

mod parse;
pub mod pattern;
pub mod reference;

pub use parse::{parse, path_text, quote_name};

use crate::error::{Error, Result};
use raymap_format::detector::Region;
use raymap_format::{Event, SceneDictionary, event_bit, names};
use serde::{Deserialize, Serialize};

/// A criterion as the user wrote it: names, not ids.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Criterion {
    And(Vec<Criterion>),
    Or(Vec<Criterion>),
    Not(Box<Criterion>),
    /// Emitted by the named light source.
    Source(Name),
    /// Vertices where one of `events` happened (any event when empty) at `at`, counted.
    Event(EventPredicate),
    /// Vertices on the place (any event), counted: "crossed the face".
    Crossed(PlacePredicate),
    /// Registrations on a detector, optionally inside a region, counted.
    Detected(DetectedPredicate),
    /// The ray's terminal event is one of `events`, optionally at a place.
    Ended(EndedPredicate),
    /// The ray's whole history, vertex by vertex: exactly these steps, in this order.
    Path(Vec<Step>),
    /// The ray's whole history matches a path expression (a regular expression over its
    /// vertices).
    Pattern(Pattern),
}

/// A path expression: a regular expression whose letters are vertex tests.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Pattern {
    /// Any one vertex.
    Any,
    /// One vertex that passes the step's test.
    Step(PatternStep),
    /// These, one after the other.
    Seq(Vec<Pattern>),
    /// One of these.
    Alt(Vec<Pattern>),
    /// `min` to `max` repetitions (`max` open when absent).
    Repeat(Repeat),
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Repeat {
    pub of: Box<Pattern>,
    #[serde(default)]
    pub min: u32,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max: Option<u32>,
}

/// A vertex test of a path expression: one of `events` (all of them with `all`; any event
/// when empty) at `at`. Object and face names may hold `*` (any run of characters); a
/// detector named as the object of `detected` means "registered there".
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PatternStep {
    #[serde(default)]
    pub events: Vec<Name>,
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub all: bool,
    #[serde(default, skip_serializing_if = "Place::is_empty")]
    pub at: Place,
}

/// One vertex of a path: exactly these events (all of them, no others), on this object and
/// face (`at` empty: on no object, as an emission in the open, a bulk event or an exit).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Step {
    pub events: Vec<Name>,
    #[serde(default, skip_serializing_if = "Place::is_empty")]
    pub at: Place,
}

/// A name from the scene dictionary, with where it was typed (text form only).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Name {
    pub text: String,
    /// 0-based byte offset in the text criterion.
    pub at: Option<usize>,
}

impl Name {
    pub fn new(text: impl Into<String>) -> Name {
        Name {
            text: text.into(),
            at: None,
        }
    }
}

impl Serialize for Name {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.serialize_str(&self.text)
    }
}

impl<'de> Deserialize<'de> for Name {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Name, D::Error> {
        String::deserialize(d).map(Name::new)
    }
}

/// Where on the ray's path: every given field must match the vertex.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Place {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub object: Option<Name>,
    /// A face of `object`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub face: Option<Name>,
    /// A triangle of `face` (meshes), as stored in `segments.triangle`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub triangle: Option<u32>,
    /// Faces whose surface (optical properties) is this one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub surface: Option<Name>,
    /// The medium of the segment that starts at the vertex.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub medium: Option<Name>,
}

impl Place {
    pub fn is_empty(&self) -> bool {
        *self == Place::default()
    }
}

/// How many times: `min <= n <= max` (`max` open when absent). Default: at least once.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Count {
    pub min: u32,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max: Option<u32>,
}

impl Default for Count {
    fn default() -> Count {
        Count { min: 1, max: None }
    }
}

impl Count {
    pub fn holds(&self, n: u64) -> bool {
        n >= u64::from(self.min) && self.max.is_none_or(|m| n <= u64::from(m))
    }

    fn is_default(&self) -> bool {
        *self == Count::default()
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EventPredicate {
    /// Event names (`specular`, `tir`, ...); a vertex counts when it has any of them.
    pub events: Vec<Name>,
    #[serde(default, skip_serializing_if = "Place::is_empty")]
    pub at: Place,
    #[serde(default, skip_serializing_if = "Count::is_default")]
    pub count: Count,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlacePredicate {
    pub at: Place,
    #[serde(default, skip_serializing_if = "Count::is_default")]
    pub count: Count,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DetectedPredicate {
    pub detector: Name,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub region: Option<Region>,
    #[serde(default, skip_serializing_if = "Count::is_default")]
    pub count: Count,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EndedPredicate {
    /// Terminal event names: absorbed, bulk_absorbed, left, path_limit, roulette.
    pub events: Vec<Name>,
    #[serde(default, skip_serializing_if = "Place::is_empty")]
    pub at: Place,
}

/// A bound tree: names resolved to ids, sugar removed. Leaves are of three kinds.
#[derive(Debug, Clone, PartialEq)]
pub enum Node {
    And(Vec<Node>),
    Or(Vec<Node>),
    Not(Box<Node>),
    Const(bool),
    Leaf(Leaf),
}

#[derive(Debug, Clone, PartialEq)]
pub enum Leaf {
    /// `rays.source = id` (also every segment's `source`).
    Source(u16),
    /// The number of vertex rows matching `mask` (any bit; all rows when `None`) and
    /// `place` satisfies `count`.
    Vertices {
        mask: Option<u32>,
        place: BoundPlace,
        count: Count,
    },
    /// The number of hit rows on `detector` (inside `region`) satisfies `count`.
    Hits {
        detector: u16,
        region: Option<Region>,
        count: Count,
    },
    /// Vertex `k` matches step `k` for every step (the vertex count is a separate leaf).
    Path(Vec<BoundStep>),
    /// The vertices, in order, are a word of the automaton over these atoms.
    Pattern(BoundPattern),
}

/// A path expression with ids: its atoms (vertex tests) and its automaton.
#[derive(Debug, Clone, PartialEq)]
pub struct BoundPattern {
    pub atoms: Vec<Atom>,
    pub automaton: std::sync::Arc<pattern::Automaton>,
}

/// A vertex test of a path expression.
#[derive(Debug, Clone, PartialEq)]
pub struct Atom {
    /// Event bits (`None`: any vertex).
    pub mask: Option<u32>,
    /// All of `mask`'s bits, not any one.
    pub all: bool,
    pub place: BoundPlace,
}

impl Atom {
    /// Whether a vertex with these columns passes the test.
    pub fn matches(
        &self,
        events: u32,
        object: Option<u16>,
        face: Option<u16>,
        medium: u16,
    ) -> bool {
        let e = match self.mask {
            None => true,
            Some(m) if self.all => events & m == m,
            Some(m) => events & m != 0,
        };
        e && self.place.contains(object, face, None, medium)
    }
}

impl BoundPattern {
    /// Whether a ray's vertices (events, object, face, medium) match.
    pub fn matches(&self, vertices: &[(u32, Option<u16>, Option<u16>, u16)]) -> bool {
        self.automaton
            .run(vertices.len(), self.atoms.len(), |v, a| {
                let (e, o, f, m) = vertices[v];
                self.atoms[a].matches(e, o, f, m)
            })
    }
}

/// A path step with ids: the exact event bit set, the object (`None`: no object) and the
/// face (`None` with an object: any of its faces).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BoundStep {
    pub events: u32,
    pub object: Option<u16>,
    pub face: Option<u16>,
}

impl BoundStep {
    /// Whether a vertex with these columns is this step.
    pub fn matches(&self, events: u32, object: Option<u16>, face: Option<u16>) -> bool {
        events == self.events && object == self.object && (self.face.is_none() || face == self.face)
    }
}

/// A place with ids. `faces` lists the (object, face) pairs allowed by a surface filter.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BoundPlace {
    pub object: Option<u16>,
    pub face: Option<u16>,
    pub triangle: Option<u32>,
    pub faces: Option<Vec<(u16, u16)>>,
    pub medium: Option<u16>,
}

impl BoundPlace {
    pub fn is_anywhere(&self) -> bool {
        *self == BoundPlace::default()
    }

    /// Whether a vertex with these columns is on the place.
    pub fn contains(
        &self,
        object: Option<u16>,
        face: Option<u16>,
        triangle: Option<u32>,
        medium: u16,
    ) -> bool {
        (self.object.is_none() || self.object == object)
            && (self.face.is_none() || self.face == face)
            && (self.triangle.is_none() || self.triangle == triangle)
            && self.medium.is_none_or(|m| m == medium)
            && self
                .faces
                .as_ref()
                .is_none_or(|pairs| match (object, face) {
                    (Some(o), Some(f)) => pairs.contains(&(o, f)),
                    _ => false,
                })
    }
}

/// The region test used everywhere (SQL helper, compiled plans, reference): the relative
/// position is the stored u16 over 65535, as `docs/format.md` defines it.
pub fn region_contains(region: &Region, u: u16, v: u16) -> bool {
    region.contains(f64::from(u) / 65535.0, f64::from(v) / 65535.0)
}

impl Criterion {
    /// Parse the JSON form.
    pub fn from_json(json: &str) -> Result<Criterion> {
        serde_json::from_str(json).map_err(|e| Error::Criterion {
            input: json.to_string(),
            column: None,
            message: format!("JSON line {}, column {}: {e}", e.line(), e.column()),
        })
    }

    /// The JSON form.
    pub fn to_json(&self) -> String {
        // Serializing plain data with string keys cannot fail.
        serde_json::to_string(self).unwrap_or_default()
    }

    /// Resolve names against the dictionary. `input` is the text the criterion came from,
    /// for error positions.
    pub fn bind(&self, dict: &SceneDictionary, input: &str) -> Result<Node> {
        Binder { dict, input }.bind(self)
    }
}

struct Binder<'a> {
    dict: &'a SceneDictionary,
    input: &'a str,
}

impl Binder<'_> {
    fn err(&self, at: Option<usize>, message: String) -> Error {
        Error::Criterion {
            input: self.input.to_string(),
            column: at.map(|a| self.input[..a.min(self.input.len())].chars().count() + 1),
            message,
        }
    }

    fn lookup<'n>(
        &self,
        kind: &str,
        name: &Name,
        candidates: impl Iterator<Item = &'n str>,
    ) -> Result<u16> {
        let candidates: Vec<&str> = candidates.collect();
        match candidates.iter().position(|c| *c == name.text) {
            Some(i) => {
                u16::try_from(i).map_err(|_| self.err(name.at, format!("{kind} id overflow")))
            }
            None => Err(self.err(name.at, names::unknown(kind, &name.text, &candidates))),
        }
    }

    fn events(&self, events: &[Name], allowed: u32, what: &str) -> Result<u32> {
        let mut mask = 0;
        for e in events {
            mask |= event_bit(&e.text, allowed, what).map_err(|m| self.err(e.at, m))?;
        }
        Ok(mask)
    }

    fn place(&self, p: &Place) -> Result<BoundPlace> {
        let d = self.dict;
        let object = p
            .object
            .as_ref()
            .map(|o| self.lookup("object", o, d.objects.iter().map(|o| o.name.as_str())))
            .transpose()?;
        let face = match (&p.face, object) {
            (Some(f), Some(o)) => {
                let obj = &d.objects[usize::from(o)];
                let id = self
                    .lookup("face", f, obj.faces.iter().map(|f| f.name.as_str()))
                    .map_err(|e| match e {
                        Error::Criterion {
                            input,
                            column,
                            message,
                        } => Error::Criterion {
                            input,
                            column,
                            message: message.replacen(
                                &format!("`{}`", f.text),
                                &format!("`{}` of object `{}`", f.text, obj.name),
                                1,
                            ),
                        },
                        other => other,
                    })?;
                Some(id)
            }
            (Some(f), None) => {
                return Err(self.err(f.at, format!("face `{}` needs an object", f.text)));
            }
            (None, _) => None,
        };
        if p.triangle.is_some() && face.is_none() {
            return Err(self.err(None, "a triangle needs an object and a face".into()));
        }
        let faces = p
            .surface
            .as_ref()
            .map(|s| {
                let id = self.lookup("surface", s, d.surfaces.iter().map(|s| s.name.as_str()))?;
                let mut pairs = Vec::new();
                for (o, obj) in d.objects.iter().enumerate() {
                    for (f, face) in obj.faces.iter().enumerate() {
                        if face.surface == id {
                            pairs.push((o as u16, f as u16));
                        }
                    }
                }
                Ok::<_, Error>(pairs)
            })
            .transpose()?;
        let medium = p
            .medium
            .as_ref()
            .map(|m| self.lookup("medium", m, d.media.iter().map(|m| m.name.as_str())))
            .transpose()?;
        Ok(BoundPlace {
            object,
            face,
            triangle: p.triangle,
            faces,
            medium,
        })
    }

    /// A counted leaf, with the count's trivial cases removed: `>= 0` is always true and
    /// `= 0` is the negation of `>= 1` (so that the summary table can decide it).
    fn counted(&self, leaf: impl Fn(Count) -> Leaf, count: Count) -> Result<Node> {
        if let Some(max) = count.max
            && max < count.min
        {
            return Err(self.err(None, format!("count range {}..{max} is empty", count.min)));
        }
        Ok(match (count.min, count.max) {
            (0, None) => Node::Const(true),
            (0, Some(0)) => Node::Not(Box::new(Node::Leaf(leaf(Count::default())))),
            _ => Node::Leaf(leaf(count)),
        })
    }

    fn bind(&self, c: &Criterion) -> Result<Node> {
        let d = self.dict;
        Ok(match c {
            Criterion::And(args) => Node::And(self.bind_all(args)?),
            Criterion::Or(args) => Node::Or(self.bind_all(args)?),
            Criterion::Not(arg) => Node::Not(Box::new(self.bind(arg)?)),
            Criterion::Source(name) => Node::Leaf(Leaf::Source(self.lookup(
                "source",
                name,
                d.sources.iter().map(|s| s.name.as_str()),
            )?)),
            Criterion::Event(e) => {
                let mask = self.events(&e.events, u32::MAX, "event")?;
                let place = self.place(&e.at)?;
                let mask = (!e.events.is_empty()).then_some(mask);
                self.counted(
                    |count| Leaf::Vertices {
                        mask,
                        place: place.clone(),
                        count,
                    },
                    e.count,
                )?
            }
            Criterion::Crossed(p) => {
                let place = self.place(&p.at)?;
                self.counted(
                    |count| Leaf::Vertices {
                        mask: None,
                        place: place.clone(),
                        count,
                    },
                    p.count,
                )?
            }
            Criterion::Detected(h) => {
                let detector = self.lookup(
                    "detector",
                    &h.detector,
                    d.detectors.iter().map(|d| d.name.as_str()),
                )?;
                if let Some(problem) = h.region.as_ref().and_then(Region::problem) {
                    return Err(self.err(h.detector.at, format!("region: {problem}")));
                }
                self.counted(
                    |count| Leaf::Hits {
                        detector,
                        region: h.region,
                        count,
                    },
                    h.count,
                )?
            }
            Criterion::Ended(e) => {
                if e.events.is_empty() {
                    return Err(self.err(None, "`ended` needs at least one terminal event".into()));
                }
                // Only the terminal vertex carries a terminal bit, so "ended with X at P" is
                // "some vertex has X at P".
                let mask = self.events(&e.events, Event::TERMINAL, "terminal event")?;
                Node::Leaf(Leaf::Vertices {
                    mask: Some(mask),
                    place: self.place(&e.at)?,
                    count: Count::default(),
                })
            }
            Criterion::Path(steps) => {
                if steps.is_empty() {
                    return Err(self.err(None, "a path needs at least one step".into()));
                }
                let n = u32::try_from(steps.len())
                    .map_err(|_| self.err(None, "a path of more than 2^32 steps".into()))?;
                let bound = steps
                    .iter()
                    .map(|s| self.step(s))
                    .collect::<Result<Vec<_>>>()?;
                Node::And(vec![
                    Node::Leaf(Leaf::Vertices {
                        mask: None,
                        place: BoundPlace::default(),
                        count: Count {
                            min: n,
                            max: Some(n),
                        },
                    }),
                    Node::Leaf(Leaf::Path(bound)),
                ])
            }
            Criterion::Pattern(p) => {
                let mut atoms = Vec::new();
                let regex = self.pattern(p, &mut atoms)?;
                let automaton = pattern::Automaton::new(&regex).map_err(|m| self.err(None, m))?;
                Node::Leaf(Leaf::Pattern(BoundPattern {
                    atoms,
                    automaton: std::sync::Arc::new(automaton),
                }))
            }
        })
    }

    fn pattern(&self, p: &Pattern, atoms: &mut Vec<Atom>) -> Result<pattern::Regex> {
        use pattern::Regex;
        let atom = |a: Atom, atoms: &mut Vec<Atom>| {
            let i = match atoms.iter().position(|x| *x == a) {
                Some(i) => i,
                None => {
                    atoms.push(a);
                    atoms.len() - 1
                }
            };
            Regex::Atom(i)
        };
        Ok(match p {
            Pattern::Any => atom(
                Atom {
                    mask: None,
                    all: false,
                    place: BoundPlace::default(),
                },
                atoms,
            ),
            Pattern::Step(step) => atom(self.pattern_step(step)?, atoms),
            Pattern::Seq(items) | Pattern::Alt(items) if items.is_empty() => {
                return Err(self.err(None, "an empty sequence or alternation in a path".into()));
            }
            Pattern::Seq(items) => Regex::Seq(
                items
                    .iter()
                    .map(|i| self.pattern(i, atoms))
                    .collect::<Result<_>>()?,
            ),
            Pattern::Alt(items) => Regex::Alt(
                items
                    .iter()
                    .map(|i| self.pattern(i, atoms))
                    .collect::<Result<_>>()?,
            ),
            Pattern::Repeat(r) => {
                Regex::Repeat(Box::new(self.pattern(&r.of, atoms)?), r.min, r.max)
            }
        })
    }

    fn pattern_step(&self, step: &PatternStep) -> Result<Atom> {
        let d = self.dict;
        let mask = self.events(&step.events, u32::MAX, "event")?;
        let mask = (!step.events.is_empty()).then_some(mask);
        let p = &step.at;
        if p.triangle.is_some() {
            return Err(self.err(
                None,
                "a path step is not on a triangle (paths record objects and faces)".into(),
            ));
        }
        // `detected(NAME)`: vertices do not record which detector registered them, so a
        // step can name one only when it is the scene's only detector.
        if let Some(o) = &p.object
            && mask == Some(Event::Detected.bit())
            && p.face.is_none()
            && !d.objects.iter().any(|x| x.name == o.text)
            && let Some(det) = d.detectors.iter().position(|x| x.name == o.text)
        {
            if d.detectors.len() > 1 {
                return Err(self.err(
                    o.at,
                    format!(
                        "a path step cannot tell detectors apart (vertices record `detected`, not where): write `detected` in the path and `and detected({})` beside it",
                        d.detectors[det].name
                    ),
                ));
            }
            return Ok(Atom {
                mask,
                all: false,
                place: self.place(&Place {
                    object: None,
                    ..p.clone()
                })?,
            });
        }
        let globbed = |n: &Option<Name>| n.as_ref().is_some_and(|n| n.text.contains('*'));
        let place = if globbed(&p.object) || globbed(&p.face) {
            // Name patterns: the (object, face) pairs they match, as a surface filter lists.
            let o = p
                .object
                .as_ref()
                .ok_or_else(|| self.err(None, "a face pattern needs an object".into()))?;
            let mut pairs = Vec::new();
            for (oi, obj) in d.objects.iter().enumerate() {
                if !names::glob_match(&o.text, &obj.name) {
                    continue;
                }
                for (fi, face) in obj.faces.iter().enumerate() {
                    if p.face
                        .as_ref()
                        .is_none_or(|f| names::glob_match(&f.text, &face.name))
                    {
                        pairs.push((oi as u16, fi as u16));
                    }
                }
            }
            if pairs.is_empty() {
                let what = match &p.face {
                    Some(f) => format!("`{}.{}`", o.text, f.text),
                    None => format!("`{}`", o.text),
                };
                let objects: Vec<&str> = d.objects.iter().map(|x| x.name.as_str()).collect();
                return Err(self.err(
                    o.at,
                    format!(
                        "no object face matches {what} (objects: {})",
                        objects.join(", ")
                    ),
                ));
            }
            let mut rest = self.place(&Place {
                object: None,
                face: None,
                ..p.clone()
            })?;
            rest.faces = Some(match rest.faces {
                Some(surface) => pairs.into_iter().filter(|x| surface.contains(x)).collect(),
                None => pairs,
            });
            rest
        } else {
            self.place(p)?
        };
        Ok(Atom {
            mask,
            all: step.all,
            place,
        })
    }

    fn step(&self, step: &Step) -> Result<BoundStep> {
        let p = &step.at;
        if p.surface.is_some() || p.medium.is_some() || p.triangle.is_some() {
            let at = p.surface.as_ref().or(p.medium.as_ref()).and_then(|n| n.at);
            return Err(self.err(
                at,
                "a path step is on an object or an object's face (no surface, medium or triangle)"
                    .into(),
            ));
        }
        if step.events.is_empty() {
            return Err(self.err(None, "a path step needs its events".into()));
        }
        let bound = self.place(p)?;
        Ok(BoundStep {
            events: self.events(&step.events, u32::MAX, "event")?,
            object: bound.object,
            face: bound.face,
        })
    }

    fn bind_all(&self, args: &[Criterion]) -> Result<Vec<Node>> {
        if args.is_empty() {
            return Err(self.err(None, "`and`/`or` needs at least one operand".into()));
        }
        args.iter().map(|a| self.bind(a)).collect()
    }
}

impl Node {
    /// Evaluate with the leaves' truth given by `leaf`.
    pub fn eval(&self, leaf: &mut impl FnMut(&Leaf) -> bool) -> bool {
        match self {
            Node::And(args) => args.iter().all(|a| a.eval(leaf)),
            Node::Or(args) => args.iter().any(|a| a.eval(leaf)),
            Node::Not(a) => !a.eval(leaf),
            Node::Const(b) => *b,
            Node::Leaf(l) => leaf(l),
        }
    }

    /// Every leaf, depth first.
    pub fn leaves(&self) -> Vec<&Leaf> {
        let mut out = Vec::new();
        self.collect_leaves(&mut out);
        out
    }

    fn collect_leaves<'a>(&'a self, out: &mut Vec<&'a Leaf>) {
        match self {
            Node::And(args) | Node::Or(args) => args.iter().for_each(|a| a.collect_leaves(out)),
            Node::Not(a) => a.collect_leaves(out),
            Node::Const(_) => {}
            Node::Leaf(l) => out.push(l),
        }
    }

    /// The detectors that the criterion asks rays to reach (`detected(d)` leaves not under a
    /// `not`, with a count that a ray reaching `d` can meet), in the order written, each once.
    pub fn detectors_reached(&self) -> Vec<u16> {
        let mut out = Vec::new();
        self.collect_reached(false, &mut out);
        out
    }

    fn collect_reached(&self, negated: bool, out: &mut Vec<u16>) {
        match self {
            Node::And(args) | Node::Or(args) => {
                args.iter().for_each(|a| a.collect_reached(negated, out));
            }
            Node::Not(a) => a.collect_reached(!negated, out),
            Node::Const(_) => {}
            Node::Leaf(Leaf::Hits {
                detector, count, ..
            }) => {
                if !negated && count.max.is_none_or(|m| m > 0) && !out.contains(detector) {
                    out.push(*detector);
                }
            }
            Node::Leaf(_) => {}
        }
    }
}
/// Parse a criterion in either form: JSON when it starts with `{`, text otherwise.
pub fn parse_any(input: &str) -> Result<Criterion> {
    if input.trim_start().starts_with('{') {
        Criterion::from_json(input)
    } else {
        parse(input)
    }
}
