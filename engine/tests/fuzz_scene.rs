//! Mutated scene files and meshes never panic the loader: each either loads or returns an
//! error. A bounded proptest run over the shipped examples (CI-sized).

use std::path::Path;

use proptest::prelude::*;
use raymap_engine::Scene;

fn examples() -> Vec<(String, String)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples");
    ["prism.toml", "lens.toml", "keypad/keypad.toml"]
        .iter()
        .map(|p| {
            (
                p.to_string(),
                std::fs::read_to_string(root.join(p)).expect("example"),
            )
        })
        .collect()
}

/// Edits that keep the text valid UTF-8: delete, duplicate or replace a char range.
fn mutate(text: &str, edits: &[(usize, usize, u8)]) -> String {
    let mut chars: Vec<char> = text.chars().collect();
    for &(at, len, kind) in edits {
        if chars.is_empty() {
            break;
        }
        let at = at % chars.len();
        let end = (at + len % 12).min(chars.len());
        match kind % 4 {
            0 => {
                chars.drain(at..end);
            }
            1 => {
                let dup: Vec<char> = chars[at..end].to_vec();
                chars.splice(at..at, dup);
            }
            2 => {
                for c in &mut chars[at..end] {
                    *c = ['"', '[', ']', '=', '0', '-', 'e', '\n', ',', '.'][(len + at) % 10];
                }
            }
            _ => chars.insert(at, ['{', '}', '9', 'x', '"', '#'][len % 6]),
        }
    }
    chars.into_iter().collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn mutated_scenes_never_panic(which in 0usize..3, edits in prop::collection::vec((any::<usize>(), any::<usize>(), any::<u8>()), 1..5)) {
        let (name, text) = &examples()[which];
        let mutated = mutate(text, &edits);
        // Parsed as if it sat beside the examples, so a kept mesh reference still loads.
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples").join(name);
        if let Err(e) = Scene::parse(&path, &mutated) {
            prop_assert!(!e.to_string().is_empty());
        }
    }

    #[test]
    fn mutated_meshes_never_panic(edits in prop::collection::vec((any::<usize>(), any::<usize>(), any::<u8>()), 1..6)) {
        let dir = tempfile::tempdir().map_err(|e| TestCaseError::fail(e.to_string()))?;
        let obj = "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\ng bottom\nf 1 4 3 2\ng top\nf 5 6 7 8\ng sides\nf 1 2 6 5\nf 3 4 8 7\nf 2 3 7 6\nf 1 5 8 4\n";
        std::fs::write(dir.path().join("m.obj"), mutate(obj, &edits)).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let scene = "[[objects]]\nname = \"m\"\nshape = \"mesh\"\nfile = \"m.obj\"\n";
        let _ = Scene::parse(&dir.path().join("s.toml"), scene);
        let open = "[[objects]]\nname = \"m\"\nshape = \"mesh\"\nfile = \"m.obj\"\nsolid = false\nsurface = \"absorber\"\n[[surfaces]]\nname = \"absorber\"\nkind = \"absorber\"\n";
        let _ = Scene::parse(&dir.path().join("s.toml"), open);
    }
}
