//! Rasterises an SVG to PNG with resvg (to look at `toonvk render --svg` output, or compare
//! it with the PNG of the same frame): `cargo run --example svg_png -- in.svg out.png`.

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() != 3 {
        eprintln!("usage: svg_png IN.svg OUT.png");
        std::process::exit(2);
    }
    let data = std::fs::read(&args[1]).expect("read the SVG");
    let tree = resvg::usvg::Tree::from_data(&data, &resvg::usvg::Options::default())
        .expect("parse the SVG");
    let size = tree.size().to_int_size();
    let mut pixmap = resvg::tiny_skia::Pixmap::new(size.width(), size.height()).expect("size");
    resvg::render(
        &tree,
        resvg::tiny_skia::Transform::identity(),
        &mut pixmap.as_mut(),
    );
    pixmap.save_png(&args[2]).expect("write the PNG");
}
