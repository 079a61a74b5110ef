//! The import graph of the crate's top-level modules (`src/X.rs`, `src/X/`),
//! from every `crate::X` path in the code (comments left out): no two
//! top-level modules import each other, directly or around a circle.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// The service side, which must exist as named (a renamed module would
/// make the HTTP-layer check below vacuous).
const SERVICE: [&str; 8] = [
    "api",
    "dashboard",
    "jobs",
    "service",
    "status",
    "store",
    "team",
    "web",
];

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// Top-level module -> the top-level modules its code names.
fn graph() -> BTreeMap<String, BTreeSet<String>> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in files {
        let rel = f.strip_prefix(&src).unwrap();
        let first = rel
            .components()
            .next()
            .unwrap()
            .as_os_str()
            .to_string_lossy();
        let module = first.trim_end_matches(".rs").to_string();
        if module == "lib" || module == "main" || module == "cli" {
            continue; // the crate root and the binary sit above every module
        }
        let deps = g.entry(module.clone()).or_default();
        let text = std::fs::read_to_string(&f).unwrap();
        for line in text.lines() {
            let code = line.split("//").next().unwrap_or("");
            let mut rest = code;
            while let Some(i) = rest.find("crate::") {
                rest = &rest[i + "crate::".len()..];
                let name: String = rest
                    .chars()
                    .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                    .collect();
                if !name.is_empty() && name != module {
                    deps.insert(name);
                }
                // `use crate::{a, b::c}`: each name in the braces.
                if let Some(inner) = rest.strip_prefix('{') {
                    for part in inner.split([',', '}']) {
                        let n: String = part
                            .trim()
                            .chars()
                            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                            .collect();
                        if !n.is_empty() && n != module && n != "self" {
                            deps.insert(n);
                        }
                    }
                }
            }
        }
    }
    g
}

/// The strongly connected components with more than one module (Tarjan).
fn circles(g: &BTreeMap<String, BTreeSet<String>>) -> Vec<BTreeSet<String>> {
    struct T<'a> {
        g: &'a BTreeMap<String, BTreeSet<String>>,
        index: BTreeMap<&'a str, usize>,
        low: BTreeMap<&'a str, usize>,
        stack: Vec<&'a str>,
        on: BTreeSet<&'a str>,
        out: Vec<BTreeSet<String>>,
    }
    fn visit<'a>(t: &mut T<'a>, v: &'a str) {
        let n = t.index.len();
        t.index.insert(v, n);
        t.low.insert(v, n);
        t.stack.push(v);
        t.on.insert(v);
        let g = t.g;
        for w in g.get(v).into_iter().flatten() {
            let w = w.as_str();
            if !g.contains_key(w) {
                continue;
            }
            if !t.index.contains_key(w) {
                visit(t, w);
                let lw = t.low[w];
                let lv = t.low.get_mut(v).unwrap();
                *lv = (*lv).min(lw);
            } else if t.on.contains(w) {
                let iw = t.index[w];
                let lv = t.low.get_mut(v).unwrap();
                *lv = (*lv).min(iw);
            }
        }
        if t.low[v] == t.index[v] {
            let mut scc = BTreeSet::new();
            while let Some(w) = t.stack.pop() {
                t.on.remove(w);
                scc.insert(w.to_string());
                if w == v {
                    break;
                }
            }
            if scc.len() > 1 {
                t.out.push(scc);
            }
        }
    }
    let mut t = T {
        g,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on: BTreeSet::new(),
        out: Vec::new(),
    };
    for v in g.keys() {
        if !t.index.contains_key(v.as_str()) {
            visit(&mut t, v);
        }
    }
    t.out
}

#[test]
fn the_top_level_modules_form_no_import_circle() {
    let g = graph();
    for m in SERVICE {
        assert!(g.contains_key(m), "no module {m}: update SERVICE");
    }
    let found = circles(&g);
    for c in &found {
        let edges: Vec<String> = c
            .iter()
            .flat_map(|a| {
                g[a].iter()
                    .filter(|b| c.contains(*b))
                    .map(move |b| format!("{a} -> {b}"))
            })
            .collect();
        println!("import circle: {c:?}: {}", edges.join(", "));
    }
    assert!(
        found.is_empty(),
        "import circles: {found:?} (edges above, --nocapture)"
    );
}

#[test]
fn the_http_layer_is_imported_by_no_lower_module() {
    let g = graph();
    for (m, deps) in &g {
        if m == "service" {
            continue;
        }
        for upper in ["api", "service"] {
            assert!(
                m == upper || !deps.contains(upper),
                "{m} imports {upper}: only `service` assembles the HTTP side"
            );
        }
    }
}

#[test]
fn the_physics_does_not_import_the_input_format() {
    let g = graph();
    let model = g.get("model").expect("no module model");
    assert!(
        !model.contains("case"),
        "model imports case: the physics owns its parameter types, the case converts into them ({model:?})"
    );
}
