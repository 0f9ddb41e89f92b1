//! The grammars: OBJ, MTL and style statements as `arbitrary` types, each written out as
//! text. Values lean on what breaks parsers: NaN, infinities, 1e39, indices 0 and past
//! the end, devices and FIFOs as file names, Latin-1 bytes, binary junk.

use arbitrary::Arbitrary;

/// A number as written in a file.
#[derive(Arbitrary, Debug)]
pub enum Num {
    Small(i8),
    Float(f32),
    Nan,
    Inf,
    NegInf,
    Huge,
    Tiny,
    NegZero,
    Big,
    Junk(Junk),
}

/// Short non-numeric text.
#[derive(Arbitrary, Debug)]
pub enum Junk {
    Abc,
    Suffix,
    Empty,
    Comma,
    Latin1,
}

impl Num {
    fn text(&self) -> String {
        match self {
            Num::Small(i) => format!("{}", *i as f32 / 8.0),
            Num::Float(f) => format!("{f}"),
            Num::Nan => "nan".into(),
            Num::Inf => "inf".into(),
            Num::NegInf => "-inf".into(),
            Num::Huge => "1e39".into(),
            Num::Tiny => "1e-45".into(),
            Num::NegZero => "-0".into(),
            Num::Big => "1e19".into(),
            Num::Junk(j) => match j {
                Junk::Abc => "abc".into(),
                Junk::Suffix => "0.0000c".into(),
                Junk::Empty => "".into(),
                Junk::Comma => "1,5".into(),
                Junk::Latin1 => "\u{e9}".into(),
            },
        }
    }
}

/// A face index.
#[derive(Arbitrary, Debug)]
pub enum Index {
    Pos(u8),
    Neg(u8),
    Zero,
    Big(u32),
    Junk,
}

impl Index {
    fn text(&self) -> String {
        match self {
            Index::Pos(i) => format!("{}", (*i % 16) + 1),
            Index::Neg(i) => format!("-{}", (*i % 16) + 1),
            Index::Zero => "0".into(),
            Index::Big(i) => format!("{i}"),
            Index::Junk => "x".into(),
        }
    }
}

/// A face corner.
#[derive(Arbitrary, Debug)]
pub enum Corner {
    V(Index),
    Vt(Index, Index),
    Vn(Index, Index),
    Vtn(Index, Index, Index),
    Slashes,
}

impl Corner {
    fn text(&self) -> String {
        match self {
            Corner::V(a) => a.text(),
            Corner::Vt(a, b) => format!("{}/{}", a.text(), b.text()),
            Corner::Vn(a, b) => format!("{}//{}", a.text(), b.text()),
            Corner::Vtn(a, b, c) => format!("{}/{}/{}", a.text(), b.text(), c.text()),
            Corner::Slashes => "1///2".into(),
        }
    }
}

/// A material or object name.
#[derive(Arbitrary, Debug)]
pub enum Name {
    A,
    B,
    C,
    Latin1,
    Spaces,
    Empty,
}

impl Name {
    fn bytes(&self) -> Vec<u8> {
        match self {
            Name::A => b"a".to_vec(),
            Name::B => b"b".to_vec(),
            Name::C => b"undefined".to_vec(),
            Name::Latin1 => b"caf\xe9".to_vec(),
            Name::Spaces => b"two words".to_vec(),
            Name::Empty => Vec::new(),
        }
    }
}

/// A file a model or style names: real ones and hostile ones (see `targets::prepare`).
#[derive(Arbitrary, Debug)]
pub enum FileName {
    Mtl,
    Png,
    Missing,
    DevZero,
    Fifo,
    Dir,
    Outside,
    Itself,
    Garbage,
}

impl FileName {
    /// The name as written in a file (relative to the work folder).
    pub fn text(&self) -> &'static str {
        match self {
            FileName::Mtl => "m.mtl",
            FileName::Png => "t.png",
            FileName::Missing => "absent.file",
            FileName::DevZero => "/dev/zero",
            FileName::Fifo => "fifo",
            FileName::Dir => "dir",
            FileName::Outside => "../../../../etc/hostname",
            FileName::Itself => "model.obj",
            FileName::Garbage => "garbage.bin",
        }
    }
}

/// One OBJ statement.
#[derive(Arbitrary, Debug)]
pub enum ObjStmt {
    V(Num, Num, Num, Option<Num>),
    Vt(Num, Option<Num>),
    Vn(Num, Num, Num),
    F(Vec<Corner>),
    Tri(u8, u8, u8),
    S(Option<u8>),
    SJunk,
    Usemtl(Name),
    Mtllib(FileName),
    O(Name),
    L(Vec<Index>),
    Curv,
    Comment(Vec<u8>),
    Raw(Vec<u8>),
    Continued,
    Unknown,
    Repeat(u8, Box<ObjStmt>),
}

impl ObjStmt {
    /// Appends the statement's line(s).
    pub fn write(&self, out: &mut Vec<u8>) {
        let line = |out: &mut Vec<u8>, s: String| {
            out.extend_from_slice(s.as_bytes());
            out.push(b'\n');
        };
        match self {
            ObjStmt::V(a, b, c, w) => line(
                out,
                format!(
                    "v {} {} {}{}",
                    a.text(),
                    b.text(),
                    c.text(),
                    w.as_ref()
                        .map(|w| format!(" {}", w.text()))
                        .unwrap_or_default()
                ),
            ),
            ObjStmt::Vt(a, b) => line(
                out,
                format!(
                    "vt {}{}",
                    a.text(),
                    b.as_ref()
                        .map(|b| format!(" {}", b.text()))
                        .unwrap_or_default()
                ),
            ),
            ObjStmt::Vn(a, b, c) => line(out, format!("vn {} {} {}", a.text(), b.text(), c.text())),
            ObjStmt::F(corners) => line(
                out,
                format!(
                    "f {}",
                    corners
                        .iter()
                        .map(Corner::text)
                        .collect::<Vec<_>>()
                        .join(" ")
                ),
            ),
            ObjStmt::Tri(a, b, c) => {
                line(out, format!("f {} {} {}", a % 8 + 1, b % 8 + 1, c % 8 + 1))
            }
            ObjStmt::S(Some(g)) => line(out, format!("s {g}")),
            ObjStmt::S(None) => line(out, "s off".into()),
            ObjStmt::SJunk => line(out, "s on".into()),
            ObjStmt::Usemtl(n) => {
                out.extend_from_slice(b"usemtl ");
                out.extend(n.bytes());
                out.push(b'\n');
            }
            ObjStmt::Mtllib(f) => line(out, format!("mtllib {}", f.text())),
            ObjStmt::O(n) => {
                out.extend_from_slice(b"o ");
                out.extend(n.bytes());
                out.push(b'\n');
            }
            ObjStmt::L(i) => line(
                out,
                format!(
                    "l {}",
                    i.iter().map(Index::text).collect::<Vec<_>>().join(" ")
                ),
            ),
            ObjStmt::Curv => line(out, "curv 0 1 1 2".into()),
            ObjStmt::Comment(b) => {
                out.push(b'#');
                out.extend(b.iter().filter(|&&c| c != b'\n'));
                out.push(b'\n');
            }
            ObjStmt::Raw(b) => {
                out.extend(b);
                out.push(b'\n');
            }
            ObjStmt::Continued => out.extend_from_slice(b"f 1 2 \\\n 3\n"),
            ObjStmt::Unknown => line(out, "vx 1 2 3".into()),
            ObjStmt::Repeat(n, s) => {
                // Nested repeats would grow without bound: stop at 2 MB.
                for _ in 0..(*n as usize * 8) {
                    if out.len() > 2 << 20 {
                        break;
                    }
                    s.write(out);
                }
            }
        }
    }
}

/// One MTL statement.
#[derive(Arbitrary, Debug)]
pub enum MtlStmt {
    Newmtl(Name),
    Kd(Num, Option<(Num, Num)>),
    Ks(Num, Num, Num),
    Ka(Num, Num, Num),
    Ns(Num),
    D(Num),
    MapKd(Vec<MapOption>, FileName),
    Spectral,
    Comment(Vec<u8>),
    Raw(Vec<u8>),
    Unknown,
}

/// A `map_*` option.
#[derive(Arbitrary, Debug)]
pub enum MapOption {
    Bm(Num),
    O(Vec<Num>),
    Clamp,
    Dangling,
}

impl MtlStmt {
    /// Appends the statement's line.
    pub fn write(&self, out: &mut Vec<u8>) {
        let s = match self {
            MtlStmt::Newmtl(n) => {
                out.extend_from_slice(b"newmtl ");
                out.extend(n.bytes());
                out.push(b'\n');
                return;
            }
            MtlStmt::Kd(a, rest) => match rest {
                Some((b, c)) => format!("\tKd {} {} {}", a.text(), b.text(), c.text()),
                None => format!("Kd {}", a.text()),
            },
            MtlStmt::Ks(a, b, c) => format!("Ks {} {} {}", a.text(), b.text(), c.text()),
            MtlStmt::Ka(a, b, c) => format!("Ka {} {} {}", a.text(), b.text(), c.text()),
            MtlStmt::Ns(a) => format!("Ns {}", a.text()),
            MtlStmt::D(a) => format!("d {}", a.text()),
            MtlStmt::MapKd(opts, f) => {
                let o: Vec<String> = opts
                    .iter()
                    .map(|o| match o {
                        MapOption::Bm(n) => format!("-bm {}", n.text()),
                        MapOption::O(v) => format!(
                            "-o {}",
                            v.iter().map(Num::text).collect::<Vec<_>>().join(" ")
                        ),
                        MapOption::Clamp => "-clamp on".into(),
                        MapOption::Dangling => "-s".into(),
                    })
                    .collect();
                format!("map_Kd {} {}", o.join(" "), f.text())
            }
            MtlStmt::Spectral => "Kd spectral x.rfl".into(),
            MtlStmt::Comment(b) => {
                out.push(b'#');
                out.extend(b.iter().filter(|&&c| c != b'\n'));
                out.push(b'\n');
                return;
            }
            MtlStmt::Raw(b) => {
                out.extend(b);
                out.push(b'\n');
                return;
            }
            MtlStmt::Unknown => "Pr 0.5 0.5".into(),
        };
        out.extend_from_slice(s.as_bytes());
        out.push(b'\n');
    }
}

/// A TOML value for a style key.
#[derive(Arbitrary, Debug)]
pub enum Value {
    Int(i32),
    Num(Num),
    Bool(bool),
    Word(u8),
    File(FileName),
    Array(Vec<Value>),
    Light(Vec<Num>, u8),
}

impl Value {
    /// The value as TOML text; `words` are the enum variants and names the styles use.
    pub fn text(&self, words: &[&str], depth: usize) -> String {
        let num = |n: &Num| {
            let t = n.text();
            // TOML spells these differently; keep both forms in play.
            match t.as_str() {
                "" | "abc" | "0.0000c" | "1,5" | "\u{e9}" => format!("\"{t}\""),
                _ => t,
            }
        };
        match self {
            Value::Int(i) => i.to_string(),
            Value::Num(n) => num(n),
            Value::Bool(b) => b.to_string(),
            Value::Word(k) => format!("\"{}\"", words[*k as usize % words.len()]),
            Value::File(f) => format!("\"{}\"", f.text()),
            Value::Array(v) if depth < 2 => format!(
                "[{}]",
                v.iter()
                    .take(6)
                    .map(|x| x.text(words, depth + 1))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            Value::Array(_) => "[]".into(),
            Value::Light(v, k) => format!(
                "[{{ kind = \"{}\", vector = [{}] }}]",
                ["directional", "point", "spot"][*k as usize % 3],
                v.iter().take(4).map(num).collect::<Vec<_>>().join(", ")
            ),
        }
    }
}

/// One line of a style file or a `--set`.
#[derive(Arbitrary, Debug)]
pub struct Setting {
    /// Index into the known keys (or past them: an unknown key).
    pub key: u16,
    /// The value.
    pub value: Value,
    /// As `--set key=value` instead of a file line.
    pub as_set: bool,
}
