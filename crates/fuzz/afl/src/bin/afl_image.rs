//! AFL++ target: a texture file through the image loader.
fn main() {
    let work = toonvk_afl::work("image");
    afl::fuzz!(|data: &[u8]| {
        let input = toonvk_fuzz::targets::Input {
            files: vec![("png".into(), data.to_vec())],
        };
        toonvk_fuzz::targets::image(&input, &work);
    });
}
