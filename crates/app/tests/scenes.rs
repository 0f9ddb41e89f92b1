//! `render --scene`: several model files drawn as one model.

mod common;

use common::{box_obj, ok, rgba, temp_dir};

/// A model in five files (a body and four wheels, each with its own material library)
/// renders with `--scene` as one picture: the same picture as the five put in one file,
/// and not the body alone.
#[test]
fn five_files_render_as_one_scene() {
    let dir = temp_dir("scene");
    let parts = [
        ("body", [0.0, 0.6, 0.0], [2.0, 0.5, 1.0], [0.8, 0.1, 0.1]),
        (
            "wheel0",
            [-1.3, 0.2, 1.05],
            [0.35, 0.35, 0.1],
            [0.1, 0.1, 0.1],
        ),
        (
            "wheel1",
            [1.3, 0.2, 1.05],
            [0.35, 0.35, 0.1],
            [0.1, 0.1, 0.2],
        ),
        (
            "wheel2",
            [-1.3, 0.2, -1.05],
            [0.35, 0.35, 0.1],
            [0.1, 0.2, 0.1],
        ),
        (
            "wheel3",
            [1.3, 0.2, -1.05],
            [0.35, 0.35, 0.1],
            [0.2, 0.1, 0.1],
        ),
    ];
    let (mut all_obj, mut all_mtl) = ("mtllib all.mtl\n".to_owned(), String::new());
    let mut args = vec!["render".to_owned()];
    for (k, (n, c, h, kd)) in parts.iter().enumerate() {
        let mtl = format!("newmtl {n}\nKd {} {} {}\n", kd[0], kd[1], kd[2]);
        std::fs::write(dir.join(format!("{n}.mtl")), &mtl).unwrap();
        std::fs::write(
            dir.join(format!("{n}.obj")),
            format!("mtllib {n}.mtl\n{}", box_obj(n, *c, *h, 0)),
        )
        .unwrap();
        all_obj += &box_obj(n, *c, *h, 8 * k);
        all_mtl += &mtl;
        args.push(format!("{n}.obj"));
    }
    std::fs::write(dir.join("all.obj"), all_obj).unwrap();
    std::fs::write(dir.join("all.mtl"), all_mtl).unwrap();
    let size = ["--size", "160x120", "--camera", "30,20"];
    let mut scene: Vec<&str> = args.iter().map(String::as_str).collect();
    scene.extend(["--scene", "-o", "scene.png"]);
    scene.extend(size);
    let o = ok(&dir, &scene);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        text.contains("body.obj + wheel0.obj + wheel1.obj + wheel2.obj + wheel3.obj"),
        "{text}"
    );
    let mut one = vec!["render", "all.obj", "-o", "one.png"];
    one.extend(size);
    ok(&dir, &one);
    let mut body = vec!["render", "body.obj", "-o", "body.png"];
    body.extend(size);
    ok(&dir, &body);
    let (s, o, b) = (
        rgba(&dir.join("scene.png")),
        rgba(&dir.join("one.png")),
        rgba(&dir.join("body.png")),
    );
    let differ = |a: &image::RgbaImage, b: &image::RgbaImage| {
        a.pixels().zip(b.pixels()).filter(|(x, y)| x != y).count()
    };
    assert_eq!(differ(&s, &o), 0, "the scene is the five parts in one file");
    assert!(differ(&s, &b) > 1000, "the wheels are in the picture");
    // One picture only: no file per part.
    assert!(!dir.join("body.png").with_file_name("wheel0.png").exists());
}
