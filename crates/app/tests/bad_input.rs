//! The bad-input matrix: hostile and broken files (generated here), each run through the
//! `toonvk` binary with a deadline, asserting the exit code, one clear message naming the
//! file, line or key, no panic, and that an existing output file is untouched when the
//! run fails (and replaced by a whole PNG when it succeeds). Validation is on
//! (`TOONVK_VALIDATE=1`), so a validation message would fail a case (exit 3).

mod common;

use std::path::Path;
use std::process::Command;
use std::time::Duration;

use common::run_case;

/// What a case's folder holds besides the model.
enum Content {
    Text(&'static str),
    Bytes(Vec<u8>),
    Fifo,
    Dir,
}

/// One case.
struct Case {
    name: &'static str,
    /// Files in the case's folder (`model.obj` is the usual model).
    files: Vec<(&'static str, Content)>,
    /// Arguments after `toonvk`; `render` cases get `-o out.png --size 48x48` unless they
    /// name `-o` themselves.
    args: Vec<String>,
    /// Expected exit code.
    code: i32,
    /// Text the (single) error line, or the warnings, must contain.
    says: Vec<&'static str>,
}

/// A text the output file holds before each run: kept on failure.
const PRECIOUS: &[u8] = b"an earlier picture";
/// The longest a case may take (debug build, lavapipe, validation on).
const DEADLINE: Duration = Duration::from_secs(120);

fn obj(text: &'static str) -> Vec<(&'static str, Content)> {
    vec![("model.obj", Content::Text(text))]
}

fn render(extra: &[&str]) -> Vec<String> {
    let mut a = vec!["render".to_owned(), "model.obj".to_owned()];
    a.extend(extra.iter().map(|s| s.to_string()));
    a
}

fn case(
    name: &'static str,
    files: Vec<(&'static str, Content)>,
    args: Vec<String>,
    code: i32,
    says: &[&'static str],
) -> Case {
    Case {
        name,
        files,
        args,
        code,
        says: says.to_vec(),
    }
}

fn cases() -> Vec<Case> {
    let ok_obj = || obj("mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n");
    let with_mtl = |mtl: Content| {
        let mut f = ok_obj();
        f.push(("m.mtl", mtl));
        f
    };
    let big_polygon: String = {
        let mut s = String::new();
        for i in 0..70_000 {
            s.push_str(&format!("v {} {} 0\n", (i as f32).cos(), (i as f32).sin()));
        }
        s.push('f');
        for i in 1..=70_000 {
            s.push_str(&format!(" {i}"));
        }
        s.push('\n');
        s
    };
    let wide_png = {
        let img = image::RgbaImage::from_pixel(20_000, 2, image::Rgba([200, 40, 40, 255]));
        let mut bytes = Vec::new();
        img.write_to(
            &mut std::io::Cursor::new(&mut bytes),
            image::ImageFormat::Png,
        )
        .unwrap();
        bytes
    };
    vec![
        // --- OBJ errors: exit 1, the file and line named, output kept.
        case(
            "nan vertex",
            obj("v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
            render(&[]),
            1,
            &["model.obj:1:", "not finite"],
        ),
        case(
            "1e39 vertex",
            obj("v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n"),
            render(&[]),
            1,
            &["model.obj:2:", "beyond"],
        ),
        case(
            "1e19 scale",
            obj("v 0 0 0\nv 1e19 0 0\nv 0 1e19 0\nf 1 2 3\n"),
            render(&[]),
            1,
            &["model.obj:2:", "beyond"],
        ),
        case(
            "all vertices identical",
            obj("v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\nf 3 2 1\n"),
            render(&[]),
            1,
            &["model.obj", "degenerate", "2 triangles"],
        ),
        case(
            "index past the end",
            obj("v 0 0 0\nv 1 0 0\nf 1 2 3\n"),
            render(&[]),
            1,
            &["model.obj:3:", "vertex 3, but the file has 2 vertices"],
        ),
        case(
            "index zero",
            obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"),
            render(&[]),
            1,
            &["model.obj:4:", "start at 1"],
        ),
        case(
            "negative index too far",
            obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n"),
            render(&[]),
            1,
            &["model.obj:4:", "vertex -4"],
        ),
        case(
            "bad number",
            obj("# test\nv 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n"),
            render(&[]),
            1,
            &["model.obj:3:", "'zero' is not a number"],
        ),
        case(
            "bad texture coordinate",
            obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt inf 0\nf 1/1 2/1 3/1\n"),
            render(&[]),
            1,
            &["model.obj:4:", "texture coordinate"],
        ),
        case(
            "bad normal",
            obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 1\nf 1 2 3\n"),
            render(&[]),
            1,
            &["model.obj:4:", "bad normal", "expected 3 numbers"],
        ),
        case(
            "bad face token",
            obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/x 2 3\n"),
            render(&[]),
            1,
            &["model.obj:4:", "'x' is not an integer index"],
        ),
        case(
            "face with four slashes",
            obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n"),
            render(&[]),
            1,
            &["model.obj:4:", "is not v, v/vt"],
        ),
        case(
            "only short faces",
            obj("v 0 0 0\nv 1 0 0\nf 1 2\nf 1\n"),
            render(&[]),
            1,
            &[
                "model.obj",
                "every face has fewer than 3 vertices",
                "line 3",
            ],
        ),
        case(
            "binary garbage",
            vec![(
                "model.obj",
                Content::Bytes(vec![0x7f, b'E', b'L', b'F', 2, 1, 1, 0, 0, 0]),
            )],
            render(&[]),
            1,
            &["model.obj:1:", "binary data"],
        ),
        case(
            "empty file",
            obj(""),
            render(&[]),
            1,
            &["model.obj", "contains no faces"],
        ),
        case(
            "only comments",
            obj("# nothing\n# here\n"),
            render(&[]),
            1,
            &["model.obj", "contains no faces"],
        ),
        case(
            "polygon of 70000 vertices",
            vec![("model.obj", Content::Bytes(big_polygon.into_bytes()))],
            render(&[]),
            1,
            &["model.obj:70001:", "70000 vertices", "the limit is 65536"],
        ),
        case(
            "too many triangles",
            obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 3 2 1\n"),
            render(&["--max-triangles", "1"]),
            1,
            &["model.obj:5:", "more than 1 triangle"],
        ),
        case(
            "file over the size cap",
            obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n# padding padding padding padding\n"),
            render(&["--max-file-size", "64"]),
            1,
            &["model.obj", "larger than 64 bytes", "--max-file-size"],
        ),
        case(
            "model is a directory",
            vec![("model.obj", Content::Dir)],
            render(&[]),
            1,
            &["model.obj", "is a directory"],
        ),
        case(
            "model is a FIFO",
            vec![("model.obj", Content::Fifo)],
            render(&[]),
            1,
            &["model.obj", "is a FIFO"],
        ),
        case(
            "model is /dev/zero",
            vec![],
            vec!["render".into(), "/dev/zero".into()],
            1,
            &["/dev/zero", "character device"],
        ),
        case(
            "missing model",
            vec![],
            render(&[]),
            1,
            &["model.obj: cannot read: No such file or directory (os error 2)"],
        ),
        // --- Loaded with warnings: exit 0, a warning naming file, line and key.
        case(
            "mtllib /dev/zero",
            obj("mtllib /dev/zero\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
            render(&[]),
            0,
            &["model.obj:1:", "character device"],
        ),
        case(
            "mtllib FIFO",
            {
                let mut f = obj("mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
                f.push(("m.mtl", Content::Fifo));
                f
            },
            render(&[]),
            0,
            &["model.obj:1:", "FIFO"],
        ),
        case(
            "mtllib directory",
            with_mtl(Content::Dir),
            render(&[]),
            0,
            &["model.obj:1:", "a directory"],
        ),
        case(
            "mtllib outside the folder",
            obj("mtllib ../outside.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
            render(&[]),
            0,
            &["model.obj:1:", "outside the model's folder"],
        ),
        case(
            "3ds Max Ka typo",
            with_mtl(Content::Text(
                "newmtl a\n\tKa 0.0000 0.0000 0.0000c\n\tKd 0.9 0.1 0.1\n",
            )),
            render(&[]),
            0,
            &["m.mtl:2: Ka: '0.0000c' is not a number"],
        ),
        case(
            "Kd abc",
            with_mtl(Content::Text("newmtl a\nKd abc\n")),
            render(&[]),
            0,
            &["m.mtl:2: Kd: 'abc' is not a number"],
        ),
        case(
            "Latin-1 MTL comment",
            with_mtl(Content::Bytes(
                b"# caf\xe9\nnewmtl a\nKd 0.9 0.1 0.1\n".to_vec(),
            )),
            render(&[]),
            0,
            &[],
        ),
        case(
            "MTL binary line",
            with_mtl(Content::Bytes(
                b"newmtl a\nKd 0.9 0.1 0.1\n\x00\x01\x02\n".to_vec(),
            )),
            render(&[]),
            0,
            &["m.mtl:3:", "binary data"],
        ),
        case(
            "short face after a good one",
            obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2\n"),
            render(&[]),
            0,
            &["model.obj:5: face 'f 1 2' has 2 vertices"],
        ),
        case(
            "usemtl undefined",
            obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl nope\nf 1 2 3\n"),
            render(&[]),
            0,
            &["model.obj:4: usemtl 'nope'"],
        ),
        case(
            "missing texture",
            with_mtl(Content::Text("newmtl a\nKd 1 0 0\nmap_Kd absent.png\n")),
            render(&[]),
            0,
            &["m.mtl:3: material 'a'", "not found"],
        ),
        case(
            "texture /dev/zero",
            with_mtl(Content::Text("newmtl a\nmap_Kd /dev/zero\n")),
            render(&[]),
            0,
            &["m.mtl:2: material 'a'", "not a regular file"],
        ),
        case(
            "BOM and Latin-1 comment",
            vec![(
                "model.obj",
                Content::Bytes(
                    b"\xef\xbb\xbfv 0 0 0\n# caf\xe9\nv 1 0 0\nv 0 1 0\nf 1 2 3\n".to_vec(),
                ),
            )],
            render(&[]),
            0,
            &[],
        ),
        case(
            "CRLF and continuation",
            obj("v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 \\\r\n 2 3\r\n"),
            render(&[]),
            0,
            &[],
        ),
        case(
            "unknown statement",
            obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvx 1\nf 1 2 3\n"),
            render(&[]),
            0,
            &["model.obj:4: unknown statement 'vx'"],
        ),
        case(
            "free-form curve",
            obj("v 0 0 0\nv 1 0 0\nv 0 1 0\ncurv 0 1 1 2\nf 1 2 3\n"),
            render(&[]),
            0,
            &["model.obj:4: free-form"],
        ),
        // --- Styles and options.
        case(
            "light vector zero",
            vec![
                ("model.obj", Content::Text(TRIANGLE_FACE)),
                (
                    "s.toml",
                    Content::Text(
                        "[[lighting.lights]]\nkind = \"dir\"\nvector = [0.0, 0.0, 0.0]\n",
                    ),
                ),
            ],
            render(&["--style", "s.toml"]),
            1,
            &["lighting.lights[0].vector", "cannot be zero"],
        ),
        case(
            "light vector NaN",
            vec![
                ("model.obj", Content::Text(TRIANGLE_FACE)),
                (
                    "s.toml",
                    Content::Text(
                        "[[lighting.lights]]\nkind = \"point\"\nvector = [nan, 0.0, 1.0]\n",
                    ),
                ),
            ],
            render(&["--style", "s.toml"]),
            1,
            &["lighting.lights[0].vector", "finite"],
        ),
        case(
            "tiny light direction",
            obj(TRIANGLE_FACE),
            render(&["--light", "dir:1e-7,0,0"]),
            0,
            &[],
        ),
        case(
            "zero light direction",
            obj(TRIANGLE_FACE),
            render(&["--light", "dir:0,0,0"]),
            2,
            &["--light", "cannot be zero"],
        ),
        case(
            "style is a FIFO",
            vec![
                ("model.obj", Content::Text(TRIANGLE_FACE)),
                ("s.toml", Content::Fifo),
            ],
            render(&["--style", "s.toml"]),
            1,
            &["s.toml", "FIFO"],
        ),
        case(
            "style is binary",
            vec![
                ("model.obj", Content::Text(TRIANGLE_FACE)),
                ("s.toml", Content::Bytes(vec![0xff, 0xfe, 0, 1])),
            ],
            render(&["--style", "s.toml"]),
            1,
            &["s.toml", "not UTF-8"],
        ),
        case(
            "crease angle out of range",
            obj(TRIANGLE_FACE),
            render(&["--crease", "200"]),
            2,
            &["--crease", "0 to 180"],
        ),
        case(
            "texture wider than the device allows",
            vec![
                ("model.obj", Content::Text(TRIANGLE_FACE)),
                ("wide.png", Content::Bytes(wide_png)),
            ],
            render(&["--texture", "wide.png"]),
            0,
            &["wide.png", "20000x2", "maxImageDimension2D", "scaled down"],
        ),
        case(
            "texture /dev/zero",
            obj(TRIANGLE_FACE),
            render(&["--texture", "/dev/zero"]),
            1,
            &["/dev/zero", "character device"],
        ),
        case(
            "texture missing",
            obj(TRIANGLE_FACE),
            render(&["--texture", "absent.png"]),
            1,
            &["absent.png"],
        ),
        // --- Outputs: checked before rendering, never truncated.
        case(
            "output .bmp",
            obj(TRIANGLE_FACE),
            render(&["-o", "out.bmp"]),
            // An option's value is wrong: a usage error (2), as the parser's own are.
            2,
            &["out.bmp", "'.bmp' is not a supported output format", ".png, .jpg"],
        ),
        // Every format's malformed files: one line naming the file and the problem.
        case(
            "ply binary truncated",
            vec![(
                "model.ply",
                Content::Text("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n\x01\x02"),
            )],
            vec!["render".into(), "model.ply".into()],
            1,
            &["model.ply", "bad PLY"],
        ),
        case(
            "ply face index out of range",
            vec![(
                "model.ply",
                Content::Text("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
            )],
            vec!["render".into(), "model.ply".into()],
            1,
            &["model.ply", "face 0: vertex index 7 is out of range (the file has 3 vertices)"],
        ),
        case(
            "ply point cloud",
            vec![(
                "model.ply",
                Content::Text("ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n"),
            )],
            vec!["render".into(), "model.ply".into()],
            1,
            &["model.ply", "contains no faces"],
        ),
        case(
            "ply bad header",
            vec![("model.ply", Content::Text("ply\nformat ascii 1.0\nelement vertex two\nend_header\n"))],
            vec!["render".into(), "model.ply".into()],
            1,
            &["model.ply:3", "bad PLY"],
        ),
        case(
            "stl wrong size",
            vec![("model.stl", Content::Bytes(vec![0; 100]))],
            vec!["render".into(), "model.stl".into()],
            1,
            &["model.stl", "not an STL file", "100 bytes"],
        ),
        case(
            "stl ascii bad number",
            vec![(
                "model.stl",
                Content::Text("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 zero\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid x\n"),
            )],
            vec!["render".into(), "model.stl".into()],
            1,
            &["model.stl", "bad STL"],
        ),
        case(
            "gltf not json",
            vec![("model.gltf", Content::Text("{ \"asset\": nope"))],
            vec!["render".into(), "model.gltf".into()],
            1,
            &["model.gltf", "bad glTF"],
        ),
        case(
            "gltf buffer file missing",
            vec![(
                "model.gltf",
                Content::Text(r#"{"asset":{"version":"2.0"},"buffers":[{"uri":"gone.bin","byteLength":36}],"bufferViews":[{"buffer":0,"byteLength":36}],"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]}"#),
            )],
            vec!["render".into(), "model.gltf".into()],
            1,
            &["gone.bin", "cannot read"],
        ),
        case(
            "glb truncated",
            vec![("model.glb", Content::Bytes(b"glTF\x02\0\0\0\xe8\x03\0\0".to_vec()))],
            vec!["render".into(), "model.glb".into()],
            1,
            &["model.glb", "bad glTF"],
        ),
        case(
            "unknown model format",
            vec![("model.xyz", Content::Bytes(vec![0x89, 0x01, 0x02, 0x03]))],
            vec!["render".into(), "model.xyz".into()],
            1,
            &["model.xyz", "unknown model format (extension .xyz)", "PLY (.ply)"],
        ),
        case(
            "set wrong type",
            obj(TRIANGLE_FACE),
            render(&["--set", "bands.count=lots"]),
            2,
            &["--set bands.count=lots"],
        ),
        case(
            "set bad colour string",
            obj(TRIANGLE_FACE),
            render(&["--set", "outline.color=#12345"]),
            2,
            &["--set outline.color=#12345", "#rrggbb"],
        ),
        case(
            "style file bad colour string",
            {
                let mut f = obj(TRIANGLE_FACE);
                f.push(("s.toml", Content::Text("background = \"#e6e6fg\"\n")));
                f
            },
            render(&["--style", "s.toml"]),
            1,
            &["s.toml", "#rrggbb"],
        ),
        // Output and camera combinations the parser cannot see: usage errors, exit 2.
        case(
            "two models, one output",
            obj(TRIANGLE_FACE),
            vec!["render".into(), "model.obj".into(), "builtin:cube".into()],
            2,
            &["{name}"],
        ),
        case(
            "turntable without {frame}",
            obj(TRIANGLE_FACE),
            render(&["--turntable", "4"]),
            2,
            &["--turntable", "{frame}"],
        ),
        case(
            "transparent jpeg",
            obj(TRIANGLE_FACE),
            render(&["--transparent", "-o", "out.jpg"]),
            2,
            &["--transparent", "JPEG has no alpha"],
        ),
        case(
            "stdout turntable",
            obj(TRIANGLE_FACE),
            render(&["--turntable", "3", "-o", "-"]),
            2,
            &["--output -"],
        ),
        case(
            "camera and view",
            obj(TRIANGLE_FACE),
            render(&["--camera", "10,10", "--view", "top"]),
            2,
            &["--camera", "--view"],
        ),
        case(
            "camera target alone",
            obj(TRIANGLE_FACE),
            render(&["--camera-target", "0,0,0"]),
            2,
            &["--camera-position"],
        ),
        case(
            "bad up axis",
            obj(TRIANGLE_FACE),
            render(&["--up", "w"]),
            2,
            &["--up", "+X, -X, +Y, -Y, +Z or -Z"],
        ),
        case(
            "bad view",
            obj(TRIANGLE_FACE),
            render(&["--view", "diagonal"]),
            2,
            &["--view", "front, back"],
        ),
        case(
            "camera position two numbers",
            obj(TRIANGLE_FACE),
            render(&["--camera-position", "0,0"]),
            2,
            &["--camera-position", "X,Y,Z"],
        ),
        case(
            "camera on its target",
            obj(TRIANGLE_FACE),
            render(&["--camera-position", "0.25,0.25,0", "--camera-target", "0.25,0.25,0"]),
            1,
            &["--camera-position", "is on the camera target"],
        ),
        case(
            "camera file broken",
            {
                let mut f = obj(TRIANGLE_FACE);
                f.push(("cam.toml", Content::Text("position = [1, 2]\n")));
                f
            },
            render(&["--camera-file", "cam.toml"]),
            1,
            &["cam.toml"],
        ),
        case(
            "output folder missing",
            obj(TRIANGLE_FACE),
            render(&["-o", "nowhere/out.png"]),
            // An option's value is wrong: a usage error (2), as the parser's own are.
            2,
            &["nowhere/out.png", "does not exist"],
        ),
        case(
            "output is a directory",
            vec![
                ("model.obj", Content::Text(TRIANGLE_FACE)),
                ("d.png", Content::Dir),
            ],
            render(&["-o", "d.png"]),
            // An option's value is wrong: a usage error (2), as the parser's own are.
            2,
            &["d.png", "is a directory"],
        ),
        case(
            "bench json folder missing",
            vec![],
            vec![
                "bench".into(),
                "builtin:blob:100".into(),
                "--json".into(),
                "/nonexistent/x.json".into(),
            ],
            // An option's value is wrong: a usage error (2), as the parser's own are.
            2,
            &["--json", "/nonexistent", "does not exist"],
        ),
        case(
            "bench zero frames",
            vec![],
            vec!["bench".into(), "--frames".into(), "0".into()],
            2,
            &["--frames"],
        ),
    ]
}

const TRIANGLE_FACE: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

fn make(dir: &Path, name: &str, content: &Content) {
    let p = dir.join(name);
    match content {
        Content::Text(t) => std::fs::write(&p, t).unwrap(),
        Content::Bytes(b) => std::fs::write(&p, b).unwrap(),
        Content::Dir => std::fs::create_dir_all(&p).unwrap(),
        Content::Fifo => {
            let ok = Command::new("mkfifo").arg(&p).status().unwrap().success();
            assert!(ok, "mkfifo {}", p.display());
        }
    }
}

/// Runs one case; returns a description of what went wrong, if anything.
fn run(root: &Path, k: usize, c: &Case) -> Result<(), String> {
    let dir = root.join(format!("{k:02}"));
    std::fs::create_dir_all(&dir).unwrap();
    for (name, content) in &c.files {
        make(&dir, name, content);
    }
    let mut args = c.args.clone();
    let output_name = match args.iter().position(|a| a == "-o") {
        Some(i) => args[i + 1].clone(),
        None if args[0] == "render" => {
            args.extend(["-o".into(), "out.png".into()]);
            "out.png".into()
        }
        None => String::new(),
    };
    if args[0] == "render" {
        args.extend(["--size".into(), "48x48".into()]);
    }
    let out_path = dir.join(&output_name);
    let guard = !output_name.is_empty()
        && !out_path.exists()
        && out_path.parent().is_some_and(Path::is_dir);
    if guard {
        std::fs::write(&out_path, PRECIOUS).unwrap();
    }
    let log = dir.join("stderr.txt");
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_toonvk"));
    cmd.args(&args).current_dir(&dir);
    let status = run_case(cmd, &log, DEADLINE)?;
    let err = std::fs::read_to_string(&log).unwrap_or_default();
    let fail = |why: String| Err(format!("{why}\n  args: {args:?}\n  stderr: {err}"));
    if err.contains("panicked") || status.code() == Some(101) {
        return fail("panicked".into());
    }
    if status.code() != Some(c.code) {
        return fail(format!(
            "exit code {:?}, expected {}",
            status.code(),
            c.code
        ));
    }
    let errors: Vec<&str> = err.lines().filter(|l| l.starts_with("error:")).collect();
    if c.code == 1 && errors.len() != 1 {
        return fail(format!("{} error lines, expected one", errors.len()));
    }
    let text = if c.code == 1 {
        errors[0].to_owned()
    } else {
        err.clone()
    };
    for needle in &c.says {
        if !text.contains(needle) {
            return fail(format!("the message does not say '{needle}'"));
        }
    }
    if c.code == 0 && c.says.is_empty() && !err.trim().is_empty() {
        return fail("expected no message at all".into());
    }
    if let Some(i) = err.find("(os error") {
        if err[i + 1..].contains("(os error") {
            return fail("the OS error is printed twice".into());
        }
    }
    if guard {
        let now = std::fs::read(&out_path).unwrap_or_default();
        if c.code == 0 {
            if image::load_from_memory(&now).is_err() {
                return fail("a successful run did not leave a whole PNG".into());
            }
        } else if now != PRECIOUS {
            return fail(format!(
                "the existing {output_name} was changed ({} bytes now)",
                now.len()
            ));
        }
    }
    // No temporary files left behind.
    let leftovers: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".tmp"))
        .collect();
    if !leftovers.is_empty() {
        return fail(format!("left {leftovers:?}"));
    }
    Ok(())
}

#[test]
fn every_bad_input_gives_a_clear_message_and_destroys_nothing() {
    let root = std::env::temp_dir().join(format!("toonvk-bad-input-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    std::fs::create_dir_all(&root).unwrap();
    // The file that "mtllib ../outside.mtl" reads, outside every case's folder.
    std::fs::write(root.join("outside.mtl"), "newmtl a\nKd 1 0 0\n").unwrap();
    let cases = cases();
    assert!(cases.len() >= 40, "{} cases", cases.len());
    let failures: Vec<String> = cases
        .iter()
        .enumerate()
        .filter_map(|(k, c)| {
            run(&root, k, c)
                .err()
                .map(|e| format!("case {k:02} '{}': {e}", c.name))
        })
        .collect();
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
    let _ = std::fs::remove_dir_all(&root);
}
