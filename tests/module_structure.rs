//! The crate's module structure: no circle of imports between the modules of `src/`, of any
//! length (`a → b → a`, `a → b → c → a`, ...).
//!
//! Every `.rs` file under `src/` is a module (`a/b.rs` and `a/b/mod.rs` are `a::b`). A module
//! uses another when its production code (above its `#[cfg(test)]`, comment lines left out)
//! names it by a `crate::…` or `super::…` path. A module and the modules inside it are one
//! unit (a parent and its children use each other by design); any other way of imports from a
//! module back to itself is a circle, and fails this test.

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
fn no_circle_of_imports() {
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
    let circles = circles(&uses);
    assert!(circles.is_empty(), "modules that import each other, around a circle: {circles:#?}");
}

/// Every circle of imports (`a → b → … → a`, of any length), one per strongly connected group
/// of modules, written as one path around it.
fn circles(uses: &BTreeMap<&str, BTreeSet<String>>) -> Vec<String> {
    // Tarjan's strongly connected components, iteration order fixed by the BTreeMaps.
    struct Walk<'a> {
        uses: &'a BTreeMap<&'a str, BTreeSet<String>>,
        index: BTreeMap<&'a str, usize>,
        low: BTreeMap<&'a str, usize>,
        stack: Vec<&'a str>,
        on_stack: BTreeSet<&'a str>,
        groups: Vec<Vec<&'a str>>,
    }
    impl<'a> Walk<'a> {
        fn visit(&mut self, v: &'a str) {
            let n = self.index.len();
            self.index.insert(v, n);
            self.low.insert(v, n);
            self.stack.push(v);
            self.on_stack.insert(v);
            let uses = self.uses;
            for w in uses.get(v).into_iter().flatten() {
                let Some((w, _)) = uses.get_key_value(w.as_str()) else { continue };
                if !self.index.contains_key(w) {
                    self.visit(w);
                    let lw = self.low[w];
                    let lv = self.low.get_mut(v).unwrap();
                    *lv = (*lv).min(lw);
                } else if self.on_stack.contains(w) {
                    let iw = self.index[w];
                    let lv = self.low.get_mut(v).unwrap();
                    *lv = (*lv).min(iw);
                }
            }
            if self.low[v] == self.index[v] {
                let mut group = Vec::new();
                while let Some(w) = self.stack.pop() {
                    self.on_stack.remove(w);
                    group.push(w);
                    if w == v {
                        break;
                    }
                }
                if group.len() > 1 {
                    self.groups.push(group);
                }
            }
        }
    }
    let mut walk = Walk {
        uses,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on_stack: BTreeSet::new(),
        groups: Vec::new(),
    };
    for v in uses.keys() {
        if !walk.index.contains_key(v) {
            walk.visit(v);
        }
    }
    // One circle through each group: a shortest way back to its first module (breadth first).
    walk.groups
        .iter()
        .map(|group| {
            let inside: BTreeSet<&str> = group.iter().copied().collect();
            let start = *inside.iter().next().unwrap();
            let mut came_from: BTreeMap<&str, &str> = BTreeMap::new();
            let mut queue = std::collections::VecDeque::from([start]);
            let mut back = None;
            while let Some(v) = queue.pop_front() {
                for w in uses[v].iter().map(String::as_str).filter(|w| inside.contains(w)) {
                    if w == start {
                        back = Some(v);
                        break;
                    }
                    if !came_from.contains_key(w) {
                        came_from.insert(w, v);
                        queue.push_back(w);
                    }
                }
                if back.is_some() {
                    break;
                }
            }
            let mut path = vec![start];
            let mut v = back.unwrap_or(start);
            let mut tail = Vec::new();
            while v != start {
                tail.push(v);
                v = came_from[v];
            }
            path.extend(tail.into_iter().rev());
            path.push(start);
            format!("{} (a group of {})", path.join(" → "), group.len())
        })
        .collect()
}

#[test]
fn the_circle_finder_finds_circles_of_any_length_and_nothing_else() {
    let graph = |edges: &[(&'static str, &'static str)]| {
        let mut uses: BTreeMap<&str, BTreeSet<String>> = BTreeMap::new();
        for (a, b) in edges {
            uses.entry(a).or_default().insert(b.to_string());
            uses.entry(b).or_default();
        }
        uses
    };
    assert!(circles(&graph(&[("a", "b"), ("b", "c"), ("a", "c")])).is_empty());
    assert_eq!(circles(&graph(&[("a", "b"), ("b", "a")])), vec!["a → b → a (a group of 2)"]);
    assert_eq!(
        circles(&graph(&[("a", "b"), ("b", "c"), ("c", "a"), ("c", "d")])),
        vec!["a → b → c → a (a group of 3)"]
    );
}
