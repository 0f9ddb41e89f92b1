//! AFL++ target: an OBJ (and, after a `#MTL` line, its m.mtl) through the loader.
fn main() {
    let work = toonvk_afl::work("obj");
    afl::fuzz!(|data: &[u8]| {
        let (obj, mtl) = toonvk_afl::split(data);
        let input = toonvk_fuzz::targets::Input {
            files: vec![("obj".into(), obj), ("mtl".into(), mtl)],
        };
        toonvk_fuzz::targets::obj(&input, &work);
    });
}
