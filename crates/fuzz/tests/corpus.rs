//! Replays every corpus file through its target (the inputs the fuzzer starts from and
//! the regressions it found): none may panic.

use std::path::Path;

use toonvk_fuzz::targets::{self, Input};

fn replay(target: &str, run: fn(&Input, &Path)) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let corpus = targets::corpus(&root.join("corpus").join(target));
    assert!(!corpus.is_empty(), "no corpus for {target}");
    let work = std::env::temp_dir().join(format!(
        "toonvk-fuzz-replay-{target}-{}",
        std::process::id()
    ));
    std::fs::create_dir_all(&work).unwrap();
    targets::prepare(&work);
    for (name, bytes) in &corpus {
        let ext = name.rsplit('.').next().unwrap_or("");
        let mut files = vec![(ext.to_owned(), bytes.clone())];
        if ext == "obj" {
            // Its material library: the file of the same stem, else none.
            let stem = name.trim_end_matches(".obj");
            let mtl = corpus.iter().find(|(n, _)| n == &format!("{stem}.mtl"));
            files.push(("mtl".into(), mtl.map(|m| m.1.clone()).unwrap_or_default()));
        }
        run(&Input { files }, &work);
    }
    let _ = std::fs::remove_dir_all(&work);
}

#[test]
fn obj_corpus() {
    replay("obj", targets::obj);
}

#[test]
fn model_corpus() {
    replay("model", targets::model);
}

#[test]
fn style_corpus() {
    replay("style", targets::style);
}

#[test]
fn image_corpus() {
    replay("image", targets::image);
}

#[test]
fn gltf_graph_corpus() {
    replay("gltf-graph", toonvk_fuzz::graphs::gltf_graph);
}

#[test]
fn png_header_corpus() {
    replay("png-header", toonvk_fuzz::graphs::png_header);
}

#[test]
fn suite_corpus() {
    replay("suite", toonvk_fuzz::graphs::suite);
}
