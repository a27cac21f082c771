//! Embeds the bundled scenarios (python/apfplan/scenarios/*.yaml, and the scenes on a map,
//! scenarios/maps/*-map.yaml) with `include_str!`, so the page gets them with the module and
//! nothing is duplicated in git. A scene on a map names its folder (`maps/`): the page fetches
//! the map files from there (`make wasm` copies them to web/maps/).

use std::path::{Path, PathBuf};

fn yaml_files(dir: &Path, keep: impl Fn(&str) -> bool) -> Vec<(String, PathBuf)> {
    println!("cargo:rerun-if-changed={}", dir.display());
    std::fs::read_dir(dir)
        .expect("read scenarios")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "yaml"))
        .map(|p| (p.file_stem().unwrap().to_string_lossy().into_owned(), p))
        .filter(|(n, _)| keep(n))
        .collect()
}

fn main() {
    let manifest = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").unwrap());
    let dir = manifest.join("../../python/apfplan/scenarios").canonicalize().expect("python/apfplan/scenarios");
    let mut names: Vec<(String, &str, PathBuf)> = yaml_files(&dir, |_| true).into_iter().map(|(n, p)| (n, "", p)).collect();
    names.extend(yaml_files(&dir.join("maps"), |n| n.ends_with("-map")).into_iter().map(|(n, p)| (n, "maps/", p)));
    names.sort();
    let mut out = String::from(
        "/// Bundled scenarios: (name, folder of its map files or \"\", YAML text), sorted by name.\npub const SCENES: &[(&str, &str, &str)] = &[\n",
    );
    for (name, folder, path) in &names {
        println!("cargo:rerun-if-changed={}", path.display());
        out += &format!("    ({name:?}, {folder:?}, include_str!({:?})),\n", path.display().to_string());
    }
    out += "];\n";
    std::fs::write(PathBuf::from(std::env::var("OUT_DIR").unwrap()).join("scenes.rs"), out).unwrap();
}
