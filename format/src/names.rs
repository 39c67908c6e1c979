//! Names from the scene dictionary in messages: "unknown X `y`; did you mean `z`?".
//!
//! Shared by the scene parser (engine) and the criterion parser (sql), so that a misspelt
//! name gets the same suggestions wherever it is typed.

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
