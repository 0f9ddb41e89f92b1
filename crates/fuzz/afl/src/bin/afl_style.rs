//! AFL++ target: a style TOML (and, after a `#MTL` line, `--set` lines) through the parser.
fn main() {
    let work = toonvk_afl::work("style");
    afl::fuzz!(|data: &[u8]| {
        let (toml, sets) = toonvk_afl::split(data);
        let input = toonvk_fuzz::targets::Input {
            files: vec![("toml".into(), toml), ("sets".into(), sets)],
        };
        toonvk_fuzz::targets::style(&input, &work);
    });
}
