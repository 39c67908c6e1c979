//! Path expressions as automata: a regular expression over a ray's vertices, each vertex
//! tested against the expression's atoms (its steps), run as a Glushkov automaton.
//!
//! The automaton has one state per atom occurrence ("position") and no epsilon moves, so a
//! set of states fits a `u64` and one step is a few bit operations: the states reachable
//! from the current set (or the first positions at the start) whose atom the vertex
//! matches. Counts `{m,n}` are expanded into copies, so an expression has at most
//! [`MAX_POSITIONS`] positions after expansion. This module knows nothing of what an atom
//! tests: the caller says, per vertex, which atoms it matches.

/// A regular expression over atoms (indices into the caller's list of step tests).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Regex {
    Atom(usize),
    Seq(Vec<Regex>),
    Alt(Vec<Regex>),
    /// `min..=max` repetitions (`max` open when `None`).
    Repeat(Box<Regex>, u32, Option<u32>),
}

/// Positions an automaton may have: one bit of the state is the start marker.
pub const MAX_POSITIONS: usize = 63;

const START: u64 = 1 << 63;

/// A Glushkov automaton of a [`Regex`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Automaton {
    /// The atom of each position.
    atoms: Vec<usize>,
    first: u64,
    last: u64,
    /// `follow[p]`: the positions that may come right after position `p`.
    follow: Vec<u64>,
    nullable: bool,
}

/// `(nullable, first, last)` of a sub-expression, its follow sets added to the automaton.
struct Parts {
    nullable: bool,
    first: u64,
    last: u64,
}

impl Automaton {
    pub fn new(regex: &Regex) -> Result<Automaton, String> {
        let mut a = Automaton {
            atoms: Vec::new(),
            first: 0,
            last: 0,
            follow: Vec::new(),
            nullable: false,
        };
        let parts = a.build(regex)?;
        a.first = parts.first;
        a.last = parts.last;
        a.nullable = parts.nullable;
        Ok(a)
    }

    fn build(&mut self, regex: &Regex) -> Result<Parts, String> {
        Ok(match regex {
            Regex::Atom(atom) => {
                let p = self.atoms.len();
                if p >= MAX_POSITIONS {
                    return Err(format!(
                        "a path expression has at most {MAX_POSITIONS} steps once counts {{m,n}} are written out"
                    ));
                }
                self.atoms.push(*atom);
                self.follow.push(0);
                Parts {
                    nullable: false,
                    first: 1 << p,
                    last: 1 << p,
                }
            }
            Regex::Seq(items) => {
                let mut acc = Parts {
                    nullable: true,
                    first: 0,
                    last: 0,
                };
                for item in items {
                    let next = self.build(item)?;
                    self.link(acc.last, next.first);
                    acc = Parts {
                        first: if acc.nullable {
                            acc.first | next.first
                        } else {
                            acc.first
                        },
                        last: if next.nullable {
                            acc.last | next.last
                        } else {
                            next.last
                        },
                        nullable: acc.nullable && next.nullable,
                    };
                }
                acc
            }
            Regex::Alt(items) => {
                let mut acc = Parts {
                    nullable: false,
                    first: 0,
                    last: 0,
                };
                for item in items {
                    let next = self.build(item)?;
                    acc.nullable |= next.nullable;
                    acc.first |= next.first;
                    acc.last |= next.last;
                }
                acc
            }
            Regex::Repeat(inner, min, max) => {
                if let Some(m) = max
                    && m < min
                {
                    return Err(format!("count {{{min},{m}}} is empty"));
                }
                match (*min, *max) {
                    (0, None) => {
                        // inner*: a loop from its last positions to its first.
                        let p = self.build(inner)?;
                        self.link(p.last, p.first);
                        Parts {
                            nullable: true,
                            ..p
                        }
                    }
                    (0, Some(1)) => Parts {
                        nullable: true,
                        ..self.build(inner)?
                    },
                    (min, max) => {
                        // `min` required copies, then `max - min` optional ones or a star.
                        let mut items: Vec<Regex> = (0..min).map(|_| (**inner).clone()).collect();
                        match max {
                            Some(m) => items
                                .extend((min..m).map(|_| Regex::Repeat(inner.clone(), 0, Some(1)))),
                            None => items.push(Regex::Repeat(inner.clone(), 0, None)),
                        }
                        self.build(&Regex::Seq(items))?
                    }
                }
            }
        })
    }

    fn link(&mut self, from: u64, to: u64) {
        let mut f = from;
        while f != 0 {
            let p = f.trailing_zeros() as usize;
            self.follow[p] |= to;
            f &= f - 1;
        }
    }

    /// The state before the first vertex.
    pub fn start(&self) -> u64 {
        START
    }

    /// Per atom (of `atoms` atoms), the positions that test it.
    pub fn positions_by_atom(&self, atoms: usize) -> Vec<u64> {
        let mut out = vec![0u64; atoms];
        for (p, &a) in self.atoms.iter().enumerate() {
            if let Some(m) = out.get_mut(a) {
                *m |= 1 << p;
            }
        }
        out
    }

    /// The state after a vertex that matches the positions `matched` (the union of
    /// [`Automaton::positions_by_atom`] of the atoms it matches). 0 is the dead state.
    pub fn step(&self, state: u64, matched: u64) -> u64 {
        let mut next = if state & START != 0 { self.first } else { 0 };
        let mut s = state & !START;
        while s != 0 {
            let p = s.trailing_zeros() as usize;
            next |= self.follow[p];
            s &= s - 1;
        }
        next & matched
    }

    /// Whether the vertices so far form a whole match.
    pub fn accepts(&self, state: u64) -> bool {
        (state & START != 0 && self.nullable) || state & self.last != 0
    }

    /// Whether the expression matches the sequence; `matches(v, atom)` tests vertex `v`.
    pub fn run(
        &self,
        vertices: usize,
        atoms: usize,
        matches: impl Fn(usize, usize) -> bool,
    ) -> bool {
        let by_atom = self.positions_by_atom(atoms);
        let mut state = self.start();
        for v in 0..vertices {
            let matched = by_atom
                .iter()
                .enumerate()
                .filter(|(a, _)| matches(v, *a))
                .fold(0, |m, (_, p)| m | p);
            state = self.step(state, matched);
            if state == 0 {
                return false;
            }
        }
        self.accepts(state)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Words over atoms 0 (a), 1 (b), 2 (c): a vertex matches exactly its letter.
    fn accepts(r: &Regex, word: &str) -> bool {
        let a = Automaton::new(r).expect("automaton");
        let letters: Vec<usize> = word.bytes().map(|b| usize::from(b - b'a')).collect();
        a.run(letters.len(), 3, |v, atom| letters[v] == atom)
    }

    fn atom(c: char) -> Regex {
        Regex::Atom(c as usize - 'a' as usize)
    }

    fn star(r: Regex) -> Regex {
        Regex::Repeat(Box::new(r), 0, None)
    }

    #[test]
    fn known_words_of_known_expressions() {
        // a (b|c)* c
        let r = Regex::Seq(vec![
            atom('a'),
            star(Regex::Alt(vec![atom('b'), atom('c')])),
            atom('c'),
        ]);
        for (w, ok) in [
            ("ac", true),
            ("abc", true),
            ("abbcbc", true),
            ("a", false),
            ("ab", false),
            ("ca", false),
            ("", false),
        ] {
            assert_eq!(accepts(&r, w), ok, "{w}");
        }
        // (ab){2,3}
        let r = Regex::Repeat(Box::new(Regex::Seq(vec![atom('a'), atom('b')])), 2, Some(3));
        for (w, ok) in [
            ("ab", false),
            ("abab", true),
            ("ababab", true),
            ("abababab", false),
            ("aba", false),
        ] {
            assert_eq!(accepts(&r, w), ok, "{w}");
        }
        // a? b+
        let r = Regex::Seq(vec![
            Regex::Repeat(Box::new(atom('a')), 0, Some(1)),
            Regex::Repeat(Box::new(atom('b')), 1, None),
        ]);
        for (w, ok) in [
            ("b", true),
            ("abbb", true),
            ("a", false),
            ("aab", false),
            ("", false),
        ] {
            assert_eq!(accepts(&r, w), ok, "{w}");
        }
        // (a*)* accepts the empty word.
        assert!(accepts(&star(star(atom('a'))), ""));
        assert!(accepts(&star(star(atom('a'))), "aaa"));
        assert!(!accepts(&star(star(atom('a'))), "ab"));
    }

    #[test]
    fn too_many_positions_and_empty_counts_are_errors() {
        let r = Regex::Repeat(Box::new(atom('a')), 64, Some(64));
        assert!(
            Automaton::new(&r)
                .expect_err("64 positions")
                .contains("at most 63")
        );
        let r = Regex::Repeat(Box::new(atom('a')), 3, Some(2));
        assert!(Automaton::new(&r).is_err());
    }
}
