//! The layer table of ARCHITECTURE.md is the law: every module of the core, the renderer and the page appears in
//! it, every `crate::` or `salto_layout::` path (Rust) or relative import (the page's JS) stays within what its row
//! allows, every allowance is used, and each row uses only rows above it (the table runs from the bottom up).

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// The rows of the table between the `<!-- layers -->` markers, in order: module -> modules it may use.
fn table() -> BTreeMap<String, BTreeSet<String>> {
    rows().into_iter().collect()
}

fn rows() -> Vec<(String, BTreeSet<String>)> {
    let text = fs::read_to_string(Path::new(ROOT).join("ARCHITECTURE.md")).expect("ARCHITECTURE.md");
    let start = text.find("<!-- layers -->").expect("a <!-- layers --> marker");
    let end = text.find("<!-- /layers -->").expect("a <!-- /layers --> marker");
    let mut rows: Vec<(String, BTreeSet<String>)> = Vec::new();
    for line in text[start..end].lines().filter(|l| l.starts_with('|')) {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        let names = |cell: &str| -> Vec<String> {
            cell.split(',')
                .map(|c| c.trim().trim_matches('`').to_owned())
                .filter(|c| !c.is_empty() && c != "-")
                .collect()
        };
        // | module | holds | may use |
        let (Some(module), Some(uses)) = (cells.get(1), cells.get(3)) else { continue };
        if module.starts_with("---") || *module == "module" {
            continue;
        }
        let module = module.trim_matches('`').to_owned();
        assert!(rows.iter().all(|(m, _)| *m != module), "{module} listed twice");
        rows.push((module, names(uses).into_iter().collect()));
    }
    rows
}

fn files(dir: &Path, ext: &str, out: &mut Vec<PathBuf>) {
    for e in fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let p = e.unwrap().path();
        if p.is_dir() {
            files(&p, ext, out);
        } else if p.extension().is_some_and(|x| x == ext) {
            out.push(p);
        }
    }
}

/// The module a core source file belongs to: the first name under src/ (`src/dynamics/rnea.rs` -> `dynamics`).
fn core_module(file: &Path) -> Option<String> {
    let rel = file.strip_prefix(Path::new(ROOT).join("src")).ok()?;
    let first = rel.components().next()?.as_os_str().to_str()?;
    match first {
        "lib.rs" | "bin" => None,
        f => Some(f.trim_end_matches(".rs").to_owned()),
    }
}

/// Every `crate::name` in the text (comments and doc links too: a doc link across layers is a dependency), and
/// `layout` for every `salto_layout::` path.
fn crate_paths(text: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    if text.contains("salto_layout::") {
        out.insert("layout".to_owned());
    }
    for (i, _) in text.match_indices("crate::") {
        let before = text[..i].chars().next_back();
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
            continue; // salto_crate:: or similar
        }
        let name: String = text[i + 7..].chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
        if !name.is_empty() {
            out.insert(name);
        }
    }
    out
}

#[test]
fn every_core_module_imports_only_what_its_row_allows() {
    let rows = table();
    let mut sources = vec![];
    files(&Path::new(ROOT).join("src"), "rs", &mut sources);
    let mut broken = vec![];
    let mut used_by: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in &sources {
        let Some(module) = core_module(f) else { continue };
        let allowed = rows.get(&module).unwrap_or_else(|| panic!("module `{module}` is missing from the layer table"));
        let used = used_by.entry(module.clone()).or_default();
        for path in crate_paths(&fs::read_to_string(f).unwrap()).into_iter().filter(|p| *p != module) {
            if !allowed.contains(&path) {
                broken.push(format!(
                    "{} uses crate::{path}, which `{module}` may not (ARCHITECTURE.md, Layers)",
                    f.display()
                ));
            }
            used.insert(path);
        }
    }
    broken.extend(unused(&rows, &used_by));
    assert!(broken.is_empty(), "layer table broken:\n{}", broken.join("\n"));
    for m in ["math", "model", "dynamics", "optimize", "api"] {
        assert!(used_by.contains_key(m), "found no source of `{m}`: is the walk wrong?");
    }
}

#[test]
fn the_renderer_uses_the_layout_crate_and_never_the_core() {
    let rows = table();
    assert_eq!(rows.get("render").map(|r| r.iter().cloned().collect::<Vec<_>>()), Some(vec!["layout".to_owned()]));
    let mut sources = vec![];
    files(&Path::new(ROOT).join("render/src"), "rs", &mut sources);
    for f in sources {
        let text = fs::read_to_string(&f).unwrap();
        assert!(!text.contains("salto::"), "{} reaches into the core", f.display());
    }
    let manifest = fs::read_to_string(Path::new(ROOT).join("render/Cargo.toml")).unwrap();
    let deps = manifest.split("[target.'cfg(not(target_arch = \"wasm32\"))'.dev-dependencies]").next().unwrap();
    assert!(!deps.contains("\nsalto ="), "the renderer's build depends on the core");
}

/// `import ... from "./x.js"` targets of a page module, and the paths named in a dynamic `import(...)` (in double
/// quotes or a template literal), as table names (`www/x.js`, `pkg/...`, `vendor/...`).
fn js_imports(text: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for (i, _) in text.match_indices("import(") {
        let call = &text[i..text[i..].find(')').map_or(text.len(), |k| i + k)];
        for quoted in call.split(['"', '`']).skip(1).step_by(2) {
            if let Some(up) = quoted.strip_prefix("../") {
                out.insert(up.split('/').next().unwrap().to_owned());
            } else if let Some(local) = quoted.strip_prefix("./") {
                out.insert(format!("www/{local}"));
            }
        }
    }
    for line in text.lines().map(str::trim).filter(|l| l.starts_with("import ") || l.starts_with("} from ")) {
        let Some(from) = line.rsplit_once(" from ").map(|(_, f)| f).or_else(|| line.strip_prefix("import ")) else {
            continue;
        };
        let target = from.trim_matches(|c| c == '"' || c == '\'' || c == ';' || c == ' ');
        if let Some(local) = target.strip_prefix("./") {
            out.insert(format!("www/{local}"));
        } else if let Some(up) = target.strip_prefix("../") {
            out.insert(up.split('/').next().unwrap().to_owned());
        }
    }
    out
}

#[test]
fn every_page_module_imports_only_what_its_row_allows() {
    let rows = table();
    let mut sources = vec![];
    files(&Path::new(ROOT).join("www"), "js", &mut sources);
    assert!(sources.len() > 3, "found the page's modules");
    let mut broken = vec![];
    let mut used_by: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in &sources {
        let name = format!("www/{}", f.file_name().unwrap().to_str().unwrap());
        let allowed = rows.get(&name).unwrap_or_else(|| panic!("`{name}` is missing from the layer table"));
        let imports = js_imports(&fs::read_to_string(f).unwrap());
        broken.extend(imports.iter().filter(|u| !allowed.contains(*u)).map(|u| format!("{name} imports {u}")));
        used_by.insert(name, imports);
    }
    broken.extend(unused(&rows, &used_by));
    assert!(broken.is_empty(), "layer table broken:\n{}", broken.join("\n"));
}

/// Allowances of the rows in `used_by` that none of the row's sources uses.
fn unused(rows: &BTreeMap<String, BTreeSet<String>>, used_by: &BTreeMap<String, BTreeSet<String>>) -> Vec<String> {
    let mut out = vec![];
    for (module, used) in used_by {
        for allowed in rows[module].difference(used) {
            out.push(format!("`{module}` may use `{allowed}` but does not: drop it from its row"));
        }
    }
    out
}

#[test]
fn each_row_uses_only_rows_above_it() {
    // The table runs from the bottom of the stack up; outside it are the wasm-bindgen output and the vendor code.
    let rows = rows();
    let mut above = BTreeSet::from(["pkg".to_owned(), "vendor".to_owned()]);
    let mut broken = vec![];
    for (module, uses) in &rows {
        broken.extend(
            uses.iter().filter(|u| !above.contains(*u)).map(|u| format!("`{module}` uses `{u}`, listed below it")),
        );
        above.insert(module.clone());
    }
    assert!(broken.is_empty(), "rows out of order:\n{}", broken.join("\n"));
}

#[test]
fn the_scanners_see_what_they_must() {
    // The checks above are only as good as these readers: a path in a use list, a doc link, a JS import.
    let paths = crate_paths("use crate::model::Body;\n/// See [`crate::optimize::sqp`].\nlet x = salto_crate::y;");
    assert_eq!(paths.into_iter().collect::<Vec<_>>(), ["model", "optimize"]);
    let imports = js_imports(
        "import { a } from \"./state.js\";\nimport init from \"../pkg/salto.js\";\nimport \"./x.js\";\n\
         const m = await import(\n  mp4 ? \"../vendor/a.mjs\" : \"../vendor/b.mjs\"\n);",
    );
    assert_eq!(imports.into_iter().collect::<Vec<_>>(), ["pkg", "vendor", "www/state.js", "www/x.js"]);
    let templated = js_imports("const glue = await import(`../pkg/${name}.js`);");
    assert_eq!(templated.into_iter().collect::<Vec<_>>(), ["pkg"]);
    assert!(crate_paths("use salto_layout::seg;").contains("layout"));
}
