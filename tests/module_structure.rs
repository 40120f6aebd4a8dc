//! The crate's module structure: no two modules of `src/` import each other.
//!
//! Every `.rs` file under `src/` is a module (`a/b.rs` and `a/b/mod.rs` are `a::b`). A module
//! uses another when its production code (above its `#[cfg(test)]`, comment lines left out)
//! names it by a `crate::…` or `super::…` path. A module and the modules inside it are one
//! unit (a parent and its children use each other by design); any other pair that uses each
//! other both ways is a circle, and fails this test.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Module path (`api::ik::both`) of a file relative to `src/`, and whether it is a `mod.rs`.
fn module_of(rel: &Path) -> (String, bool) {
    let parts: Vec<String> = rel.iter().map(|p| p.to_string_lossy().into_owned()).collect();
    let file = parts.last().cloned().unwrap_or_default();
    let mut segs: Vec<String> = parts[..parts.len() - 1].to_vec();
    let is_mod = file == "mod.rs";
    if !is_mod && file != "lib.rs" && file != "main.rs" {
        segs.push(file.trim_end_matches(".rs").to_string());
    }
    (segs.join("::"), is_mod)
}

fn files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("src/ is readable") {
        let path = entry.expect("a directory entry").path();
        if path.is_dir() {
            files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The `a::b::c` paths after each occurrence of `prefix` (`crate::` or `super::`) in `code`.
fn paths_after<'a>(code: &'a str, prefix: &'a str) -> impl Iterator<Item = Vec<&'a str>> + 'a {
    code.match_indices(prefix).filter_map(move |(i, _)| {
        // A whole-word prefix only (not `foo_crate::`).
        if i > 0 && code[..i].chars().last().is_some_and(|c| c.is_alphanumeric() || c == '_') {
            return None;
        }
        let rest = &code[i + prefix.len()..];
        let end = rest.find(|c: char| !(c.is_alphanumeric() || c == '_' || c == ':')).unwrap_or(rest.len());
        let segs: Vec<&str> = rest[..end].split("::").filter(|s| !s.is_empty()).collect();
        (!segs.is_empty()).then_some(segs)
    })
}

#[test]
fn no_two_modules_import_each_other() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut paths = Vec::new();
    files(&src, &mut paths);
    let mut code: BTreeMap<String, (String, bool)> = BTreeMap::new();
    for p in &paths {
        let rel = p.strip_prefix(&src).expect("under src/");
        let text = std::fs::read_to_string(p).expect("a readable source file");
        let production = text.split("#[cfg(test)]").next().unwrap_or("");
        let lines: Vec<&str> = production.lines().filter(|l| !l.trim_start().starts_with("//")).collect();
        let (name, is_mod) = module_of(rel);
        code.insert(name, (lines.join("\n"), is_mod));
    }
    let names: BTreeSet<String> = code.keys().cloned().collect();
    // The longest known module a path names, from `base`.
    let resolve = |base: &str, segs: &[&str]| -> Option<String> {
        (1..=segs.len()).rev().find_map(|k| {
            let tail = segs[..k].join("::");
            let m = if base.is_empty() { tail } else { format!("{base}::{tail}") };
            names.contains(&m).then_some(m)
        })
    };
    let mut uses: BTreeMap<&str, BTreeSet<String>> = BTreeMap::new();
    for (m, (text, _)) in &code {
        let parent = m.rsplit_once("::").map_or("", |(p, _)| p);
        let mut refs: BTreeSet<String> = BTreeSet::new();
        refs.extend(paths_after(text, "crate::").filter_map(|s| resolve("", &s)));
        refs.extend(paths_after(text, "super::").filter_map(|s| resolve(parent, &s)));
        let inside = |a: &str, b: &str| a == b || a.starts_with(&format!("{b}::"));
        refs.retain(|r| !inside(m, r) && !inside(r, m));
        uses.insert(m, refs);
    }
    assert!(uses.len() > 50, "{} modules read: the walk of src/ found too few", uses.len());
    assert!(
        uses.get("api::fk").is_some_and(|r| r.contains("kinematics::fk")),
        "the reader misses a known import (api::fk uses kinematics::fk): {:?}",
        uses.get("api::fk")
    );
    let mut circles = Vec::new();
    for (a, refs) in &uses {
        for b in refs {
            if *a < b.as_str() && uses.get(b.as_str()).is_some_and(|r| r.contains(*a)) {
                circles.push(format!("{a} <-> {b}"));
            }
        }
    }
    assert!(circles.is_empty(), "modules that import each other: {circles:#?}");
}
