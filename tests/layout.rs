//! The shape of the source tree, so that it stays as docs/method.md and the
//! README draw it: the modules of src/ import each other one way (no
//! cycle), no file outside its tests is over 700 lines and no function over
//! 80, and only src/ffi/ holds `unsafe`, `#[no_mangle]` and `catch_unwind`.
//! Read from the files themselves; tests (`#[cfg(test)] mod`) are cut.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Every .rs file under src/ but the tool (src/bin), as (path relative to
/// src, text without its test module).
fn sources() -> Vec<(String, String)> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut out = Vec::new();
    let mut stack = vec![src.clone()];
    while let Some(dir) = stack.pop() {
        for e in std::fs::read_dir(&dir).unwrap().map(Result::unwrap) {
            let p = e.path();
            let rel = p.strip_prefix(&src).unwrap().to_string_lossy().replace('\\', "/");
            if p.is_dir() {
                if rel != "bin" {
                    stack.push(p);
                }
            } else if rel.ends_with(".rs") {
                out.push((rel, without_tests(&std::fs::read_to_string(&p).unwrap())));
            }
        }
    }
    out.sort();
    out
}

/// The text before its `#[cfg(test)] mod ...` (the tests of a file come last).
fn without_tests(text: &str) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let end = (0..lines.len())
        .find(|&k| lines[k].trim() == "#[cfg(test)]" && lines.get(k + 1).is_some_and(|l| l.trim_start().trim_start_matches("pub(crate) ").starts_with("mod ")))
        .unwrap_or(lines.len());
    lines[..end].join("\n")
}

/// The top-level module a file belongs to: `ffi` for src/ffi/*.
fn module(rel: &str) -> String {
    rel.split('/').next().unwrap().trim_end_matches(".rs").to_string()
}

/// The modules each module names (`crate::NAME`, or `NAME` inside
/// `use crate::{...}`), comments cut.
fn imports() -> BTreeMap<String, BTreeSet<String>> {
    let files = sources();
    let modules: BTreeSet<String> = files.iter().map(|(r, _)| module(r)).filter(|m| m != "lib").collect();
    let mut edges: BTreeMap<String, BTreeSet<String>> = modules.iter().map(|m| (m.clone(), BTreeSet::new())).collect();
    for (rel, text) in &files {
        let from = module(rel);
        if from == "lib" {
            continue;
        }
        let code: String = text.lines().map(|l| l.split("//").next().unwrap_or("")).collect::<Vec<_>>().join("\n");
        for n in names_after(&code, "crate::") {
            if modules.contains(&n) && n != from {
                edges.get_mut(&from).unwrap().insert(n);
            }
        }
    }
    edges
}

/// The names right after each `prefix` in `code` (`prefix::NAME`, or each
/// NAME of `prefix::{NAME, ...}`).
fn names_after(code: &str, prefix: &str) -> Vec<String> {
    let mut names = Vec::new();
    for (k, _) in code.match_indices(prefix) {
        let rest = &code[k + prefix.len()..];
        if let Some(group) = rest.strip_prefix('{') {
            let group = &group[..group.find('}').unwrap_or(group.len())];
            names.extend(group.split(',').map(|n| n.trim().split("::").next().unwrap().trim().to_string()));
        } else {
            names.push(rest.chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '_').collect());
        }
    }
    names
}

/// A cycle of the graph, if it has one (depth-first search).
fn cycle(edges: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(m: &str, edges: &BTreeMap<String, BTreeSet<String>>, state: &mut BTreeMap<String, u8>, path: &mut Vec<String>) -> Option<Vec<String>> {
        state.insert(m.to_string(), 1);
        path.push(m.to_string());
        for n in &edges[m] {
            match state.get(n).copied().unwrap_or(0) {
                1 => {
                    let start = path.iter().position(|p| p == n).unwrap();
                    let mut c = path[start..].to_vec();
                    c.push(n.clone());
                    return Some(c);
                }
                0 => {
                    if let Some(c) = visit(n, edges, state, path) {
                        return Some(c);
                    }
                }
                _ => {}
            }
        }
        path.pop();
        state.insert(m.to_string(), 2);
        None
    }
    let mut state = BTreeMap::new();
    for m in edges.keys() {
        if state.get(m).copied().unwrap_or(0) == 0 {
            if let Some(c) = visit(m, edges, &mut state, &mut Vec::new()) {
                return Some(c);
            }
        }
    }
    None
}

#[test]
fn the_modules_import_each_other_one_way() {
    let edges = imports();
    // The check can fail: a graph with a loop has one.
    let mut looped = edges.clone();
    looped.get_mut("error").unwrap().insert("grid".into());
    assert!(cycle(&looped).is_some(), "the cycle test finds a cycle that is there");
    if let Some(c) = cycle(&edges) {
        panic!("the modules of src/ import each other in a loop: {}", c.join(" -> "));
    }
    // Floors: a module above only the ones it names, drawn for the README.
    let mut floor: BTreeMap<String, usize> = BTreeMap::new();
    while floor.len() < edges.len() {
        for (m, to) in &edges {
            if !floor.contains_key(m) && to.iter().all(|n| floor.contains_key(n)) {
                let f = to.iter().map(|n| floor[n] + 1).max().unwrap_or(0);
                floor.insert(m.clone(), f);
            }
        }
    }
    let top = floor.values().max().copied().unwrap_or(0);
    for f in 0..=top {
        let here: Vec<&str> = floor.iter().filter(|&(_, &v)| v == f).map(|(m, _)| m.as_str()).collect();
        eprintln!("floor {f}: {}", here.join(", "));
    }
    assert_eq!(floor["error"], 0, "error.rs is a leaf");
    assert_eq!(floor["ffi"], top, "ffi is the top floor");
}

#[test]
fn no_file_over_700_lines_nor_function_over_80() {
    for (rel, text) in sources() {
        let n = text.lines().count();
        assert!(n <= 700, "src/{rel}: {n} lines outside its tests");
        let lines: Vec<&str> = text.lines().collect();
        for (k, l) in lines.iter().enumerate() {
            let t = l.trim_start();
            let is_fn = ["fn ", "pub fn ", "pub(crate) fn ", "pub(super) fn ", "unsafe fn ", "pub(crate) unsafe fn ", "pub(super) unsafe fn ", "const fn ", "pub unsafe extern \"C\" fn "]
                .iter()
                .any(|p| t.starts_with(p));
            if !is_fn || t.ends_with(';') {
                continue;
            }
            // The body: from the first '{' to its match.
            let (mut depth, mut opened, mut end) = (0i32, false, k);
            'scan: for (j, line) in lines.iter().enumerate().skip(k) {
                for c in line.chars() {
                    match c {
                        '{' => {
                            depth += 1;
                            opened = true;
                        }
                        '}' => depth -= 1,
                        _ => {}
                    }
                    if opened && depth == 0 {
                        end = j;
                        break 'scan;
                    }
                }
            }
            let len = end - k + 1;
            assert!(len <= 80, "src/{rel}:{}: a function of {len} lines: {}", k + 1, t);
        }
    }
}

#[test]
fn only_ffi_holds_unsafe_code() {
    for (rel, text) in sources() {
        if rel.starts_with("ffi/") {
            continue;
        }
        let code: String = text.lines().map(|l| l.split("//").next().unwrap_or("")).collect::<Vec<_>>().join("\n");
        for word in ["unsafe ", "no_mangle", "catch_unwind", "extern \"C\""] {
            // lib.rs names the rule itself: `#![deny(unsafe_code)]`, `#[allow(unsafe_code)] pub mod ffi`.
            assert!(!code.contains(word), "src/{rel} holds `{word}`: only src/ffi/ may");
        }
    }
}

/// The rooms of src/ffi/ (and of the tool, src/bin/ttau/) import each other
/// one way too: no two files of a folder name each other, directly or round
/// a loop (`super::NAME`, `crate::ffi::NAME`, `use NAME::` from main.rs).
#[test]
fn the_files_of_a_folder_import_each_other_one_way() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    for (dir, prefixes) in [("ffi", vec!["super::"]), ("bin/ttau", vec!["super::", "crate::"])] {
        let folder = root.join(dir);
        let mut files: BTreeMap<String, String> = BTreeMap::new();
        for e in std::fs::read_dir(&folder).unwrap().map(Result::unwrap) {
            let p = e.path();
            if p.extension().is_some_and(|x| x == "rs") {
                let name = p.file_stem().unwrap().to_string_lossy().to_string();
                files.insert(name, without_tests(&std::fs::read_to_string(&p).unwrap()));
            } else if p.is_dir() {
                files.insert(p.file_name().unwrap().to_string_lossy().to_string(), String::new());
            }
        }
        let names: BTreeSet<String> = files.keys().filter(|n| *n != "mod" && *n != "main").cloned().collect();
        let mut edges: BTreeMap<String, BTreeSet<String>> = files.keys().map(|n| (n.clone(), BTreeSet::new())).collect();
        for (from, text) in &files {
            let code: String = text.lines().map(|l| l.split("//").next().unwrap_or("")).collect::<Vec<_>>().join("\n");
            for prefix in &prefixes {
                for t in names_after(&code, prefix) {
                    if names.contains(&t) && &t != from {
                        edges.get_mut(from).unwrap().insert(t);
                    }
                }
            }
        }
        // mod.rs / main.rs own the folder: they may name every room, and no room is counted as naming them.
        for top in ["mod", "main"] {
            edges.remove(top);
        }
        if let Some(c) = cycle(&edges) {
            panic!("the files of src/{dir}/ import each other in a loop: {}", c.join(" -> "));
        }
    }
}
