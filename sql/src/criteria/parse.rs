//! The text syntax (grammar in `docs/criteria.md`):
//!
//! ```text
//! criterion := or
//! or        := and { "or" and }
//! and       := unary { "and" unary }
//! unary     := "not" unary | "(" criterion ")" | predicate
//! predicate := "source" "(" name ")"
//!            | "crossed" "(" place ")" [count]
//!            | "detected" "(" name [ "," region ] ")" [count]
//!            | "ended" "(" events [ "," place ] ")"
//!            | "path" "(" alt ")"
//!            | events [ "(" place ")" ] [count]
//! alt       := seq { "|" seq }
//! seq       := piece { "," piece }
//! piece     := ( "(" alt ")" | "any" [ "(" gplace ")" ] | step ) [ repeat ]
//! repeat    := "*" | "+" | "?" | "{" integer [ "," [ integer ] ] "}"
//! step      := event ( { "|" event } | { "+" event } ) [ "(" gplace ")" ]
//! gplace    := gitem { "," gitem }
//! gitem     := "surface" name | "medium" name | glob [ "." glob ]
//! glob      := name or "*" pieces that touch: lens*, *.front, l*s1
//! events    := event { "|" event }
//! place     := item { "," item }
//! item      := "surface" name | "medium" name | name [ "." name [ "#" integer ] ]
//! count     := ( "=" | "!=" | ">=" | "<=" | ">" | "<" ) integer | "in" integer ".." integer
//! region    := ( "rect" | "ellipse" ) "(" number "," number "," number "," number ")"
//! name      := identifier | "quoted string"
//! ```

use super::{
    Count, Criterion, DetectedPredicate, EndedPredicate, EventPredicate, Name, Pattern,
    PatternStep, Place, PlacePredicate, Repeat,
};
use crate::error::{Error, Result};
use raymap_format::detector::Region;

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Ident(String),
    Str(String),
    Num(String),
    Punct(&'static str),
    End,
}

struct Lexer;

const PUNCT: [&str; 19] = [
    "..", "==", "!=", ">=", "<=", "(", ")", ",", ".", "#", "|", "=", ">", "<", "+", "*", "?", "{",
    "}",
];

impl Lexer {
    fn lex(input: &str) -> Result<Vec<(Tok, usize)>> {
        let bytes = input.as_bytes();
        let mut out = Vec::new();
        let mut i = 0;
        let err = |at: usize, message: String| Error::Criterion {
            input: input.to_string(),
            column: Some(input[..at].chars().count() + 1),
            message,
        };
        while i < bytes.len() {
            let c = bytes[i];
            if c.is_ascii_whitespace() {
                i += 1;
            } else if c.is_ascii_alphabetic() || c == b'_' {
                let start = i;
                while i < bytes.len()
                    && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_' || bytes[i] == b'-')
                {
                    i += 1;
                }
                out.push((Tok::Ident(input[start..i].to_string()), start));
            } else if c.is_ascii_digit()
                || (c == b'-' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit))
            {
                let start = i;
                i += 1;
                while i < bytes.len() {
                    let b = bytes[i];
                    // A '.' belongs to the number only when a digit follows ("1..3" is a range).
                    let decimal = b == b'.' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit);
                    let exponent = (b == b'e' || b == b'E')
                        && bytes
                            .get(i + 1)
                            .is_some_and(|n| n.is_ascii_digit() || *n == b'-');
                    if b.is_ascii_digit() || decimal {
                        i += 1;
                    } else if exponent {
                        i += 2;
                    } else {
                        break;
                    }
                }
                out.push((Tok::Num(input[start..i].to_string()), start));
            } else if c == b'"' || c == b'\'' {
                let start = i;
                let close = input[i + 1..]
                    .find(c as char)
                    .ok_or_else(|| err(start, "unclosed quote".into()))?;
                out.push((Tok::Str(input[i + 1..i + 1 + close].to_string()), start));
                i += close + 2;
            } else if let Some(p) = PUNCT.iter().find(|p| input[i..].starts_with(**p)) {
                out.push((Tok::Punct(p), i));
                i += p.len();
            } else {
                let ch = input[i..].chars().next().unwrap_or('?');
                return Err(err(i, format!("unexpected character `{ch}`")));
            }
        }
        out.push((Tok::End, input.len()));
        Ok(out)
    }
}

/// A `(group)` without a repetition is its content.
fn unwrap_group(p: Pattern) -> Pattern {
    match p {
        Pattern::Seq(mut items) if items.len() == 1 => items.remove(0),
        other => other,
    }
}

/// The steps of a path written without any pattern element (no `any`, group, repetition,
/// alternation, event set, name pattern, surface or medium): the exact path of
/// [`Criterion::Path`], whose steps are exactly their events, as before path expressions.
fn exact_steps(p: &Pattern) -> Option<Vec<super::Step>> {
    let one = |p: &Pattern| match p {
        Pattern::Step(s)
            if (s.all || s.events.len() == 1)
                && s.at.surface.is_none()
                && s.at.medium.is_none()
                && s.at.triangle.is_none()
                && [&s.at.object, &s.at.face]
                    .iter()
                    .all(|n| n.as_ref().is_none_or(|n| !n.text.contains('*'))) =>
        {
            Some(super::Step {
                events: s.events.clone(),
                at: s.at.clone(),
            })
        }
        _ => None,
    };
    match p {
        Pattern::Seq(items) => items.iter().map(one).collect(),
        p => one(p).map(|s| vec![s]),
    }
}

/// A name as the text syntax reads it back: bare when it is an identifier, else quoted.
pub fn quote_name(name: &str) -> String {
    let mut chars = name.chars();
    let ident = chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    if ident
        && !matches!(
            name.to_ascii_lowercase().as_str(),
            "and" | "or" | "not" | "in"
        )
    {
        name.to_string()
    } else if name.contains('"') {
        format!("'{name}'")
    } else {
        format!("\"{name}\"")
    }
}

/// The text form of a `path(..)` criterion: steps of (event names, object, face).
pub fn path_text(steps: &[(Vec<&str>, Option<&str>, Option<&str>)]) -> String {
    let steps: Vec<String> = steps
        .iter()
        .map(|(events, object, face)| {
            let e = events.join("+");
            match (object, face) {
                (Some(o), Some(f)) => format!("{e}({}.{})", quote_name(o), quote_name(f)),
                (Some(o), None) => format!("{e}({})", quote_name(o)),
                _ => e,
            }
        })
        .collect();
    format!("path({})", steps.join(", "))
}

/// Parse a text criterion. Names are checked later, by [`Criterion::bind`].
pub fn parse(input: &str) -> Result<Criterion> {
    let tokens = Lexer::lex(input)?;
    let mut p = Parser {
        input,
        tokens,
        pos: 0,
    };
    let c = p.or()?;
    match p.peek() {
        Tok::End => Ok(c),
        _ => Err(p.err_here("expected `and`, `or` or the end of the criterion")),
    }
}

struct Parser<'a> {
    input: &'a str,
    tokens: Vec<(Tok, usize)>,
    pos: usize,
}

const HEADS: &str = "source(..), crossed(..), detected(..), ended(..), path(..), an event name \
     (specular, diffuse, refraction, diffuse_transmission, tir, absorbed, bulk_absorbed, \
     detected, left, path_limit, roulette, dispersion, roulette_survived, passed, emitted), \
     `not` or `(`";

impl Parser<'_> {
    fn peek(&self) -> &Tok {
        &self.tokens[self.pos].0
    }

    fn at(&self) -> usize {
        self.tokens[self.pos].1
    }

    fn bump(&mut self) -> (Tok, usize) {
        let t = self.tokens[self.pos].clone();
        if self.pos + 1 < self.tokens.len() {
            self.pos += 1;
        }
        t
    }

    fn err_at(&self, at: usize, message: impl Into<String>) -> Error {
        Error::Criterion {
            input: self.input.to_string(),
            column: Some(self.input[..at].chars().count() + 1),
            message: message.into(),
        }
    }

    fn err_here(&self, message: &str) -> Error {
        let found = match self.peek() {
            Tok::End => "the end".to_string(),
            Tok::Ident(s) | Tok::Num(s) => format!("`{s}`"),
            Tok::Str(s) => format!("\"{s}\""),
            Tok::Punct(p) => format!("`{p}`"),
        };
        self.err_at(self.at(), format!("{message}, found {found}"))
    }

    fn keyword(&self, word: &str) -> bool {
        matches!(self.peek(), Tok::Ident(s) if s.eq_ignore_ascii_case(word))
    }

    fn punct(&mut self, p: &'static str) -> bool {
        if *self.peek() == Tok::Punct(p) {
            self.bump();
            true
        } else {
            false
        }
    }

    fn expect(&mut self, p: &'static str) -> Result<()> {
        if self.punct(p) {
            Ok(())
        } else {
            Err(self.err_here(&format!("expected `{p}`")))
        }
    }

    fn or(&mut self) -> Result<Criterion> {
        let mut args = vec![self.and()?];
        while self.keyword("or") {
            self.bump();
            args.push(self.and()?);
        }
        Ok(if args.len() == 1 {
            args.remove(0)
        } else {
            Criterion::Or(args)
        })
    }

    fn and(&mut self) -> Result<Criterion> {
        let mut args = vec![self.unary()?];
        while self.keyword("and") {
            self.bump();
            args.push(self.unary()?);
        }
        Ok(if args.len() == 1 {
            args.remove(0)
        } else {
            Criterion::And(args)
        })
    }

    fn unary(&mut self) -> Result<Criterion> {
        if self.keyword("not") {
            self.bump();
            return Ok(Criterion::Not(Box::new(self.unary()?)));
        }
        if self.punct("(") {
            let c = self.or()?;
            self.expect(")")?;
            return Ok(c);
        }
        self.predicate()
    }

    fn name(&mut self, what: &str) -> Result<Name> {
        match self.peek().clone() {
            Tok::Ident(s) | Tok::Str(s) => {
                let (_, at) = self.bump();
                Ok(Name {
                    text: s,
                    at: Some(at),
                })
            }
            _ => Err(self.err_here(&format!("expected {what}"))),
        }
    }

    fn predicate(&mut self) -> Result<Criterion> {
        let head = match self.peek() {
            Tok::Ident(s) => s.to_ascii_lowercase(),
            _ => return Err(self.err_here(&format!("expected {HEADS}"))),
        };
        let followed_by_paren =
            self.tokens.get(self.pos + 1).map(|t| &t.0) == Some(&Tok::Punct("("));
        match head.as_str() {
            "source" => {
                self.bump();
                self.expect("(")?;
                let name = self.name("a source name")?;
                self.expect(")")?;
                Ok(Criterion::Source(name))
            }
            "crossed" => {
                self.bump();
                self.expect("(")?;
                let at = self.place()?;
                self.expect(")")?;
                let count = self.count()?;
                Ok(wrap_count(count, |count| {
                    Criterion::Crossed(PlacePredicate {
                        at: at.clone(),
                        count,
                    })
                }))
            }
            // `detected` alone is the event (registered on any detector); with a parenthesis
            // it names the detector.
            "detected" if followed_by_paren => {
                self.bump();
                self.expect("(")?;
                let detector = self.name("a detector name")?;
                let region = if self.punct(",") {
                    Some(self.region()?)
                } else {
                    None
                };
                self.expect(")")?;
                let count = self.count()?;
                Ok(wrap_count(count, |count| {
                    Criterion::Detected(DetectedPredicate {
                        detector: detector.clone(),
                        region,
                        count,
                    })
                }))
            }
            "path" if followed_by_paren => {
                self.bump();
                self.expect("(")?;
                let pattern = self.alternation()?;
                self.expect(")")?;
                Ok(match exact_steps(&pattern) {
                    Some(steps) => Criterion::Path(steps),
                    None => Criterion::Pattern(pattern),
                })
            }
            "ended" => {
                self.bump();
                self.expect("(")?;
                let events = self.events()?;
                let at = if self.punct(",") {
                    self.place()?
                } else {
                    Place::default()
                };
                self.expect(")")?;
                Ok(Criterion::Ended(EndedPredicate { events, at }))
            }
            _ => {
                let events = self.events()?;
                let at = if self.punct("(") {
                    let at = self.place()?;
                    self.expect(")")?;
                    at
                } else {
                    Place::default()
                };
                let count = self.count()?;
                Ok(wrap_count(count, |count| {
                    Criterion::Event(EventPredicate {
                        events: events.clone(),
                        at: at.clone(),
                        count,
                    })
                }))
            }
        }
    }

    /// `alt := seq { "|" seq }` of a path expression.
    fn alternation(&mut self) -> Result<Pattern> {
        let mut items = vec![self.sequence()?];
        while self.punct("|") {
            items.push(self.sequence()?);
        }
        Ok(if items.len() == 1 {
            items.remove(0)
        } else {
            Pattern::Alt(items)
        })
    }

    /// `seq := item { "," item }`.
    fn sequence(&mut self) -> Result<Pattern> {
        let mut items = vec![self.pattern_item()?];
        while self.punct(",") {
            items.push(self.pattern_item()?);
        }
        Ok(if items.len() == 1 {
            items.remove(0)
        } else {
            Pattern::Seq(items)
        })
    }

    /// `item := ( "(" alt ")" | "any" | step ) [ "*" | "+" | "?" | "{" m [ "," [ n ] ] "}" ]`.
    fn pattern_item(&mut self) -> Result<Pattern> {
        let prim = if self.punct("(") {
            let inner = self.alternation()?;
            self.expect(")")?;
            Pattern::Seq(vec![inner])
        } else if self.keyword("any") {
            self.bump();
            if self.punct("(") {
                // `any(PLACE)`: one vertex of any events there.
                let at = self.place_with_globs()?;
                self.expect(")")?;
                Pattern::Step(PatternStep {
                    events: Vec::new(),
                    all: false,
                    at,
                })
            } else {
                Pattern::Any
            }
        } else {
            Pattern::Step(self.pattern_step()?)
        };
        let repeat = |of: Pattern, min: u32, max: Option<u32>| {
            Pattern::Repeat(Repeat {
                of: Box::new(of),
                min,
                max,
            })
        };
        Ok(if self.punct("*") {
            repeat(prim, 0, None)
        } else if self.punct("?") {
            repeat(prim, 0, Some(1))
        } else if matches!(self.peek(), Tok::Punct("+")) {
            self.bump();
            repeat(prim, 1, None)
        } else if self.punct("{") {
            let min = self.integer("a repetition count")?;
            let max = if self.punct(",") {
                match self.peek() {
                    Tok::Num(_) => Some(self.integer("a repetition count")?),
                    _ => None,
                }
            } else {
                Some(min)
            };
            self.expect("}")?;
            repeat(prim, min, max)
        } else {
            unwrap_group(prim)
        })
    }

    /// `step := event { "|" event } | event { "+" event }`, then `[ "(" place ")" ]`; object
    /// and face names may hold `*`. A `+` not followed by a name is the repetition.
    fn pattern_step(&mut self) -> Result<PatternStep> {
        let mut events = vec![self.name("an event name, `any` or `(`")?];
        let (mut any, mut all) = (false, false);
        loop {
            // `any` after a `|` starts the alternative `any`, not an event.
            let next_is_name = match self.tokens.get(self.pos + 1).map(|t| &t.0) {
                Some(Tok::Ident(w)) => !w.eq_ignore_ascii_case("any"),
                Some(Tok::Str(_)) => true,
                _ => false,
            };
            let at = self.at();
            match self.peek() {
                // After `a+b`, a `|` is the alternation of steps: `(a+b | c)`.
                Tok::Punct("|") if all => break,
                Tok::Punct(p @ ("|" | "+")) if next_is_name => {
                    let plus = *p == "+";
                    if plus && any {
                        return Err(self.err_at(
                            at,
                            "a step's events are joined by `|` (any of them) or `+` (all of them), not both (group the steps to alternate: `(a | b) | c+d`)",
                        ));
                    }
                    any |= !plus;
                    all |= plus;
                    self.bump();
                }
                _ => break,
            }
            events.push(self.name("an event name")?);
        }
        let mut at = Place::default();
        if self.punct("(") {
            at = self.place_with_globs()?;
            self.expect(")")?;
        }
        Ok(PatternStep { events, all, at })
    }

    /// A place of a path step: `surface NAME`, `medium NAME` and `OBJECT[.FACE]`, comma
    /// separated, where object and face names may hold `*` (no triangle).
    fn place_with_globs(&mut self) -> Result<Place> {
        let mut place = Place::default();
        loop {
            let at = self.at();
            let next_is_name = !matches!(
                self.tokens.get(self.pos + 1).map(|t| &t.0),
                None | Some(Tok::Punct(_) | Tok::End)
            );
            if self.keyword("surface") && next_is_name {
                self.bump();
                place.surface = Some(self.name("a surface name")?);
            } else if self.keyword("medium") && next_is_name {
                self.bump();
                place.medium = Some(self.name("a medium name")?);
            } else {
                if place.object.is_some() {
                    return Err(self.err_at(at, "object given twice"));
                }
                place.object =
                    Some(self.glob_name("an object name, `surface NAME` or `medium NAME`")?);
                if self.punct(".") {
                    place.face = Some(self.glob_name("a face name")?);
                }
            }
            if !self.punct(",") {
                return Ok(place);
            }
        }
    }

    /// A name that may hold `*`: `lens*`, `*`, `*.front`'s `*`, `l*s1`.
    fn glob_name(&mut self, what: &str) -> Result<Name> {
        let name = if matches!(self.peek(), Tok::Punct("*")) {
            let at = self.at();
            self.bump();
            Name {
                text: "*".into(),
                at: Some(at),
            }
        } else {
            self.name(what)?
        };
        Ok(self.glob_rest(name))
    }

    /// `name` continued by the `*` and name tokens that touch it (`lens*`, `l*s*1`).
    fn glob_rest(&mut self, mut name: Name) -> Name {
        let mut end = name.at.map_or(0, |a| a + name.text.len());
        loop {
            let (tok, at) = &self.tokens[self.pos];
            if *at != end {
                break;
            }
            let piece = match tok {
                Tok::Punct("*") => "*".to_string(),
                Tok::Ident(t) if name.text.ends_with('*') => t.clone(),
                Tok::Num(t) if name.text.ends_with('*') => t.clone(),
                _ => break,
            };
            end += piece.len();
            name.text.push_str(&piece);
            self.bump();
        }
        name
    }

    fn events(&mut self) -> Result<Vec<Name>> {
        let mut events = vec![self.name("an event name")?];
        while self.punct("|") {
            events.push(self.name("an event name")?);
        }
        Ok(events)
    }

    fn place(&mut self) -> Result<Place> {
        let mut place = Place::default();
        loop {
            let at = self.at();
            let dup = |p: &Self, what: &str| p.err_at(at, format!("{what} given twice"));
            if self.keyword("surface") && !matches!(self.tokens[self.pos + 1].0, Tok::Punct(_)) {
                self.bump();
                if place.surface.is_some() {
                    return Err(dup(self, "surface"));
                }
                place.surface = Some(self.name("a surface name")?);
            } else if self.keyword("medium")
                && !matches!(self.tokens[self.pos + 1].0, Tok::Punct(_))
            {
                self.bump();
                if place.medium.is_some() {
                    return Err(dup(self, "medium"));
                }
                place.medium = Some(self.name("a medium name")?);
            } else {
                if place.object.is_some() {
                    return Err(dup(self, "object"));
                }
                place.object = Some(self.name("an object name, `surface NAME` or `medium NAME`")?);
                if self.punct(".") {
                    place.face = Some(self.name("a face name")?);
                    if self.punct("#") {
                        place.triangle = Some(self.integer("a triangle index")?);
                    }
                }
            }
            if !self.punct(",") {
                return Ok(place);
            }
        }
    }

    fn integer(&mut self, what: &str) -> Result<u32> {
        match self.peek().clone() {
            Tok::Num(s) => {
                let at = self.at();
                self.bump();
                s.parse()
                    .map_err(|_| self.err_at(at, format!("`{s}` is not {what} (0 to 4294967295)")))
            }
            _ => Err(self.err_here(&format!("expected {what}"))),
        }
    }

    fn number(&mut self) -> Result<f64> {
        match self.peek().clone() {
            Tok::Num(s) => {
                let at = self.at();
                self.bump();
                s.parse()
                    .map_err(|_| self.err_at(at, format!("`{s}` is not a number")))
            }
            _ => Err(self.err_here("expected a number")),
        }
    }

    /// An optional count condition; `Ok(None)` when none follows.
    fn count(&mut self) -> Result<Option<(Count, bool)>> {
        let op_at = self.at();
        let op = match self.peek() {
            Tok::Punct(p @ ("=" | "==" | "!=" | ">=" | "<=" | ">" | "<")) => *p,
            Tok::Ident(s) if s.eq_ignore_ascii_case("in") => "in",
            _ => return Ok(None),
        };
        self.bump();
        let n = self.integer("a count")?;
        let count = match op {
            "=" | "==" | "!=" => Count {
                min: n,
                max: Some(n),
            },
            ">=" => Count { min: n, max: None },
            ">" => Count {
                min: n.saturating_add(1),
                max: None,
            },
            "<=" => Count {
                min: 0,
                max: Some(n),
            },
            "<" => {
                let max = n
                    .checked_sub(1)
                    .ok_or_else(|| self.err_at(op_at, "`< 0` is never true"))?;
                Count {
                    min: 0,
                    max: Some(max),
                }
            }
            _ => {
                self.expect("..")?;
                let m = self.integer("a count")?;
                if m < n {
                    return Err(self.err_at(op_at, format!("count range {n}..{m} is empty")));
                }
                Count {
                    min: n,
                    max: Some(m),
                }
            }
        };
        Ok(Some((count, op == "!=")))
    }

    fn region(&mut self) -> Result<Region> {
        let at = self.at();
        let kind = self.name("`rect(u0, v0, u1, v1)` or `ellipse(cu, cv, ru, rv)`")?;
        if !matches!(kind.text.to_ascii_lowercase().as_str(), "rect" | "ellipse") {
            return Err(self.err_at(
                at,
                format!(
                    "unknown region `{}`; expected `rect(u0, v0, u1, v1)` or `ellipse(cu, cv, ru, rv)`",
                    kind.text
                ),
            ));
        }
        self.expect("(")?;
        let mut nums = Vec::new();
        for i in 0..4 {
            if i > 0 {
                self.expect(",")?;
            }
            nums.push(self.number()?);
        }
        self.expect(")")?;
        // One syntax for regions everywhere: the detector command's parser decides.
        let text = format!(
            "{}({}, {}, {}, {})",
            kind.text, nums[0], nums[1], nums[2], nums[3]
        );
        Region::parse(&text).map_err(|e| {
            let msg = e.to_string();
            let msg = msg.rsplit(": ").next().unwrap_or(&msg).to_string();
            self.err_at(at, format!("region: {msg}"))
        })
    }
}

/// Turn a parsed count into the predicate; `!= n` becomes `not (= n)`.
fn wrap_count(count: Option<(Count, bool)>, make: impl Fn(Count) -> Criterion) -> Criterion {
    match count {
        None => make(Count::default()),
        Some((c, false)) => make(c),
        Some((c, true)) => Criterion::Not(Box::new(make(c))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn column(text: &str) -> Option<usize> {
        match parse(text) {
            Err(Error::Criterion { column, .. }) => column,
            other => panic!("{text}: expected an error, got {other:?}"),
        }
    }

    #[test]
    fn precedence_and_counts() {
        let c = parse("source(led) and not specular(barrel.inner) >= 2 or tir").expect("parse");
        let Criterion::Or(args) = &c else {
            panic!("{c:?}")
        };
        assert_eq!(args.len(), 2);
        let Criterion::And(and) = &args[0] else {
            panic!("{c:?}")
        };
        let Criterion::Not(inner) = &and[1] else {
            panic!("{c:?}")
        };
        let Criterion::Event(e) = inner.as_ref() else {
            panic!("{c:?}")
        };
        assert_eq!(e.count, Count { min: 2, max: None });
        assert_eq!(e.at.face.as_ref().map(|f| f.text.as_str()), Some("inner"));
        let r = parse("crossed(\"lens 1\".front#12) in 1..3").expect("parse");
        let Criterion::Crossed(p) = r else { panic!() };
        assert_eq!(p.at.triangle, Some(12));
        assert_eq!(
            p.count,
            Count {
                min: 1,
                max: Some(3)
            }
        );
        assert!(matches!(
            parse("specular != 1").expect("parse"),
            Criterion::Not(_)
        ));
        let d = parse("detected(sensor, ellipse(0.5, 0.5, 0.1, 0.2)) < 2").expect("parse");
        let Criterion::Detected(d) = d else { panic!() };
        assert_eq!(
            d.count,
            Count {
                min: 0,
                max: Some(1)
            }
        );
        assert!(d.region.is_some());
        assert!(matches!(
            parse("detected").expect("parse"),
            Criterion::Event(_)
        ));
        let m = parse("diffuse|specular(surface paint, medium N-BK7)").expect("parse");
        let Criterion::Event(m) = m else { panic!() };
        assert_eq!(m.events.len(), 2);
        assert_eq!(m.at.medium.as_ref().map(|n| n.text.as_str()), Some("N-BK7"));
    }

    #[test]
    fn json_is_the_same_tree() {
        for text in [
            "source(led) and not (specular(barrel) >= 2 or crossed(lens.front#3) = 1)",
            "detected(sensor, rect(0.1, 0.2, 0.3, 0.4)) in 2..5 and ended(absorbed, barrel)",
            "refraction|tir(medium glass) <= 4",
        ] {
            let c = parse(text).expect("parse");
            let back = Criterion::from_json(&c.to_json()).expect("json");
            assert_eq!(strip(back), strip(c), "{text}");
        }
    }

    /// Positions are not part of the JSON form.
    fn strip(c: Criterion) -> String {
        c.to_json()
    }

    #[test]
    fn errors_point_at_the_column() {
        assert_eq!(column("source(led) and"), Some(16));
        assert_eq!(column("specular >= x"), Some(13));
        assert_eq!(column("crossed(a) < 0"), Some(12));
        assert_eq!(column("(tir"), Some(5));
        assert_eq!(column("tir $"), Some(5));
        assert_eq!(column("detected(d, circle(1, 2, 3, 4))"), Some(13));
        assert_eq!(column("specular in 3..1"), Some(10));
        assert_eq!(column("source('led"), Some(8));
    }
}
