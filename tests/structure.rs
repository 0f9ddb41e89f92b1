//! The shape of the code: no import cycles between files, none between a crate's top-level
//! modules (two folders that use each other), and no source file over 430 lines unless its
//! first lines say why (`//! Length: …`).
//!
//! A file depends on another when it names that file's module through `crate::` or
//! `super::` (a parent naming its own children by relative path, `pub use child::Item`, is
//! the module tree, not a dependency; unit tests at the end of a file are not counted).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The most lines a source file has without a reason at its top.
const MAX_LINES: usize = 430;

fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        let p = e.path();
        if p.is_dir() {
            sources(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// `src/a/b.rs` → `["a", "b"]`; `src/a/mod.rs` → `["a"]`; `src/lib.rs` → `[]`.
fn module_of(src: &Path, file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(src).unwrap().with_extension("");
    let mut parts: Vec<String> = rel
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    if matches!(
        parts.last().map(String::as_str),
        Some("mod" | "lib" | "main")
    ) {
        parts.pop();
    }
    parts
}

/// The paths a file names after `crate::` and `super::`, as module paths from the root.
fn references(text: &str, module: &[String]) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    // Unit tests (at the end of a file) may use what they like.
    let text = text.split("#[cfg(test)]").next().unwrap_or(text);
    let code: String = text
        .lines()
        .filter(|l| {
            let t = l.trim_start();
            !t.starts_with("//")
        })
        .collect::<Vec<_>>()
        .join("\n");
    let words = |s: &str| -> Vec<String> {
        s.split("::")
            .map(|w| {
                w.chars()
                    .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                    .collect::<String>()
            })
            .take_while(|w| !w.is_empty())
            .collect()
    };
    for (i, _) in code.match_indices("crate::") {
        let before = code[..i].chars().last().unwrap_or(' ');
        if before.is_ascii_alphanumeric() || before == '_' {
            continue; // `toonvk_crate::`, not ours
        }
        out.push(words(&code[i + 7..]));
    }
    // `super::` names the module's parent (`a::b` → `a`; a/mod.rs is `a`, its parent the root).
    let parent: Vec<String> = module[..module.len().saturating_sub(1)].to_vec();
    for (i, _) in code.match_indices("super::") {
        let before = code[..i].chars().last().unwrap_or(' ');
        if before == ':' || before.is_ascii_alphanumeric() {
            continue;
        }
        let mut p = parent.clone();
        p.extend(words(&code[i + 7..]));
        out.push(p);
    }
    out
}

#[test]
fn no_import_cycles_and_no_overlong_files() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let crates = [
        root.join("src"),
        root.join("crates/app/src"),
        root.join("crates/mesh/src"),
        root.join("crates/vk-core/src"),
        root.join("crates/fuzz/src"),
        root.join("crates/gl-twin/src"),
    ];
    let mut problems = Vec::new();
    for src in &crates {
        let mut files = Vec::new();
        sources(src, &mut files);
        files.sort();
        let modules: BTreeMap<Vec<String>, PathBuf> = files
            .iter()
            .map(|f| (module_of(src, f), f.clone()))
            .collect();
        // The file a module path lives in: its longest prefix that is a file's module.
        let file_of = |path: &[String]| -> Option<&PathBuf> {
            (0..=path.len()).rev().find_map(|n| modules.get(&path[..n]))
        };
        let mut edges: BTreeMap<PathBuf, BTreeSet<PathBuf>> = BTreeMap::new();
        for f in &files {
            let text = std::fs::read_to_string(f).unwrap();
            let lines = text.lines().count();
            let reason = text.lines().take(12).any(|l| l.starts_with("//! Length:"));
            if lines > MAX_LINES && !reason {
                problems.push(format!(
                    "{}: {lines} lines and no `//! Length:` reason at its top",
                    f.strip_prefix(root).unwrap().display()
                ));
            }
            let module = module_of(src, f);
            for r in references(&text, &module) {
                if let Some(target) = file_of(&r) {
                    if target != f {
                        edges.entry(f.clone()).or_default().insert(target.clone());
                    }
                }
            }
        }
        // Depth-first search for a cycle.
        fn visit(
            n: &PathBuf,
            edges: &BTreeMap<PathBuf, BTreeSet<PathBuf>>,
            state: &mut BTreeMap<PathBuf, u8>,
            stack: &mut Vec<PathBuf>,
            cycles: &mut Vec<Vec<PathBuf>>,
        ) {
            state.insert(n.clone(), 1);
            stack.push(n.clone());
            for m in edges.get(n).into_iter().flatten() {
                match state.get(m).copied().unwrap_or(0) {
                    0 => visit(m, edges, state, stack, cycles),
                    1 => {
                        let i = stack.iter().position(|s| s == m).unwrap();
                        cycles.push(stack[i..].to_vec());
                    }
                    _ => {}
                }
            }
            stack.pop();
            state.insert(n.clone(), 2);
        }
        let mut state = BTreeMap::new();
        let mut cycles = Vec::new();
        for f in &files {
            if state.get(f).copied().unwrap_or(0) == 0 {
                visit(f, &edges, &mut state, &mut Vec::new(), &mut cycles);
            }
        }
        for c in cycles {
            let names: Vec<String> = c
                .iter()
                .map(|p| p.strip_prefix(root).unwrap().display().to_string())
                .collect();
            problems.push(format!("import cycle: {} -> back", names.join(" -> ")));
        }
        // The same between folders (the crate's top-level modules): `explain/` may use
        // `passes/`, not both ways. The crate root (lib.rs, main.rs) re-exports and is left out.
        // Folders only: a top-level module with files of its own under it.
        let top = |f: &PathBuf| {
            module_of(src, f)
                .first()
                .filter(|m| src.join(m.as_str()).is_dir())
                .cloned()
        };
        let mut folders: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
        for (f, targets) in &edges {
            for t in targets {
                if let (Some(a), Some(b)) = (top(f), top(t)) {
                    if a != b {
                        folders.entry(a).or_default().insert(b);
                    }
                }
            }
        }
        for (a, bs) in &folders {
            for b in bs {
                if a < b && folders.get(b).is_some_and(|back| back.contains(a)) {
                    problems.push(format!(
                        "folder cycle in {}: {a} and {b} use each other",
                        src.strip_prefix(root).unwrap().display()
                    ));
                }
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// Where `unsafe` may be written: `[workspace.lints]` denies `unsafe_code`, and these are
/// the only files that allow it back. A new `allow(unsafe_code)` fails here until it is
/// added to this list (and to the boundary's description in docs/architecture.md).
const UNSAFE_ALLOWED: [&str; 6] = [
    "crates/vk-core/src/lib.rs",
    "crates/gl-twin/src/lib.rs",
    "crates/app/src/main.rs",
    "src/probes/srgb_store.rs",
    "crates/vk-core/tests/validation_sink.rs",
    // This file, for the string above.
    "tests/structure.rs",
];

#[test]
fn unsafe_code_is_allowed_only_where_the_boundary_says() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    for dir in ["src", "tests", "benches", "crates"] {
        if root.join(dir).is_dir() {
            sources(&root.join(dir), &mut files);
        }
    }
    let allow = concat!("allow(", "unsafe_code)");
    let mut found: Vec<String> = files
        .iter()
        .filter(|f| !f.components().any(|c| c.as_os_str() == "target"))
        .filter(|f| std::fs::read_to_string(f).unwrap().contains(allow))
        .map(|f| f.strip_prefix(root).unwrap().to_string_lossy().into_owned())
        .collect();
    found.sort();
    let mut expected: Vec<String> = UNSAFE_ALLOWED.iter().map(|s| s.to_string()).collect();
    expected.sort();
    assert!(
        files.len() > 100,
        "the walk found the sources: {}",
        files.len()
    );
    assert_eq!(found, expected, "files that allow unsafe code");
    let lints = std::fs::read_to_string(root.join("Cargo.toml")).unwrap();
    assert!(
        lints.contains("unsafe_code = \"deny\""),
        "the workspace denies unsafe_code"
    );
}
