//! Names from the scene dictionary in messages: "unknown X `y`; did you mean `z`?".
//!
//! Shared by the scene parser (engine) and the criterion parser (sql), so that a misspelt
//! name gets the same suggestions wherever it is typed.

/// "unknown KIND `NAME`; did you mean `A` or `B`?" without the list of every candidate,
/// for long lists (a glass catalogue has hundreds of names).
pub fn unknown_among_many(kind: &str, name: &str, candidates: &[&str]) -> String {
    let full = unknown(kind, name, candidates);
    match full.find(" (known:") {
        Some(i) => full[..i].to_owned(),
        None => full,
    }
}

/// `name` is unknown among `candidates`: the message names the closest ones.
pub fn unknown(kind: &str, name: &str, candidates: &[&str]) -> String {
    let mut scored: Vec<(usize, &str)> = candidates
        .iter()
        .map(|c| (edit_distance(name, c), *c))
        .collect();
    scored.sort();
    let close: Vec<&str> = scored
        .iter()
        .filter(|(d, c)| *d <= 2.max(c.len() / 3))
        .map(|(_, c)| *c)
        .take(3)
        .collect();
    let mut msg = format!("unknown {kind} `{name}`");
    if !close.is_empty() {
        msg.push_str(&format!(
            "; did you mean {}?",
            close
                .iter()
                .map(|c| format!("`{c}`"))
                .collect::<Vec<_>>()
                .join(" or ")
        ));
    }
    if candidates.is_empty() {
        msg.push_str(&format!(" (the scene defines no {kind})"));
    } else {
        msg.push_str(&format!(" (known: {})", candidates.join(", ")));
    }
    msg
}

/// Levenshtein distance, for suggestions.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            cur[j + 1] = (prev[j] + usize::from(ca != *cb))
                .min(prev[j + 1] + 1)
                .min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggestions_are_the_close_names() {
        let m = unknown("object", "barel", &["barrel", "lens", "sensor"]);
        assert!(m.contains("did you mean `barrel`?"), "{m}");
        assert!(m.contains("(known: barrel, lens, sensor)"), "{m}");
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        let none = unknown("detector", "x", &[]);
        assert!(none.ends_with("(the scene defines no detector)"), "{none}");
    }
}

/// Whether `name` matches `pattern`, where `*` in the pattern stands for any run of
/// characters (none included) and every other character for itself.
pub fn glob_match(pattern: &str, name: &str) -> bool {
    let p: Vec<char> = pattern.chars().collect();
    let n: Vec<char> = name.chars().collect();
    // Greedy match with backtracking to the last `*` (linear in practice).
    let (mut i, mut j) = (0, 0);
    let mut star: Option<(usize, usize)> = None;
    while j < n.len() {
        if i < p.len() && p[i] == '*' {
            star = Some((i, j));
            i += 1;
        } else if i < p.len() && p[i] == n[j] {
            i += 1;
            j += 1;
        } else if let Some((si, sj)) = star {
            i = si + 1;
            j = sj + 1;
            star = Some((si, sj + 1));
        } else {
            return false;
        }
    }
    p[i..].iter().all(|c| *c == '*')
}

#[cfg(test)]
mod glob_tests {
    use super::glob_match;

    #[test]
    fn stars_match_any_run_and_nothing_else_is_special() {
        assert!(glob_match("lens*", "lens1"));
        assert!(glob_match("lens*", "lens"));
        assert!(glob_match("*", ""));
        assert!(glob_match("*2", "lens2"));
        assert!(glob_match("l*s*", "lens3"));
        assert!(glob_match("a*b*c", "aXbYbc"));
        assert!(!glob_match("lens*", "housing"));
        assert!(!glob_match("lens", "lens1"));
        assert!(!glob_match("*2", "lens3"));
        assert!(!glob_match("a*b", "acbc"));
    }
}
