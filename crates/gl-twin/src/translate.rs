//! The Vulkan GLSL of `glsl/` as GLSL 330 core: the GL twin compiles the very files the
//! Vulkan renderer compiles, so the two cannot drift apart.
//!
//! What differs between the dialects is only qualifiers and the preprocessor, so the
//! rewrite is line by line:
//!
//! | Vulkan GLSL 450 (`glsl/`)                          | GLSL 330 core (the twin)                       |
//! |----------------------------------------------------|------------------------------------------------|
//! | `#version 450`                                     | `#version 330 core` and the interface `#define`s |
//! | `#include "x.glsl"` (shaderc's include)            | the file's text (GL has no include)            |
//! | `layout(set = S, binding = B, std140) uniform Frame` | `layout(std140) uniform Frame` (`glUniformBlockBinding`) |
//! | `layout(push_constant, std430) uniform Material`   | `layout(std140) uniform Material`: a second uniform buffer (every member is a vec4: std140 and std430 agree) |
//! | `layout(set = S, binding = B) uniform sampler2D t` | `uniform sampler2D t` (`glUniform1i` picks the unit) |
//! | `layout(constant_id = N) const T X = D;`           | `const T X = V;` with the pipeline's value V   |
//! | `layout(location = N) out` between stages          | `out`: GLSL 330 matches varyings by name       |
//! | `gl_VertexIndex`                                   | `gl_VertexID`                                  |

use std::fmt::Write;

/// The shader stage a source is for (varyings lose their locations on one side each).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// Vertex: `in` keeps its location (attributes), `out` loses it.
    Vertex,
    /// Fragment: `in` loses its location, `out` keeps it (the colour output).
    Fragment,
}

/// What the rewrite needs besides the source.
pub struct Translation<'a> {
    /// The text of an included file by name (`None`: not found, an error).
    pub include: fn(&str) -> Option<&'static str>,
    /// Macros defined after `#version` (the interface switches, `HAS_*`).
    pub defines: &'a [(&'a str, bool)],
    /// Specialization constants by `constant_id`: (id, value as 32 bits).
    pub constants: &'a [(u32, u32)],
}

/// A source that could not be rewritten.
#[derive(Debug, thiserror::Error)]
#[error("{file}:{line}: {problem}")]
pub struct TranslateError {
    /// The file.
    pub file: String,
    /// 1-based line.
    pub line: usize,
    /// What is wrong.
    pub problem: String,
}

/// Rewrites `source` (the file `name`) for `stage`.
pub fn glsl330(
    name: &str,
    source: &str,
    stage: Stage,
    t: &Translation<'_>,
) -> Result<String, TranslateError> {
    let mut out = String::new();
    body(name, source, stage, t, &mut out, 0)?;
    Ok(out)
}

fn body(
    name: &str,
    source: &str,
    stage: Stage,
    t: &Translation<'_>,
    out: &mut String,
    depth: usize,
) -> Result<(), TranslateError> {
    let err = |line: usize, problem: String| TranslateError {
        file: name.to_owned(),
        line: line + 1,
        problem,
    };
    for (i, line) in source.lines().enumerate() {
        let trimmed = line.trim_start();
        if trimmed.starts_with("#version") {
            out.push_str("#version 330 core\n");
            for (d, on) in t.defines {
                let _ = writeln!(out, "#define {d} {}", *on as u32);
            }
            continue;
        }
        if let Some(rest) = trimmed.strip_prefix("#include") {
            let file = rest.trim().trim_matches('"');
            if depth > 8 {
                return Err(err(i, format!("#include \"{file}\" nested too deep")));
            }
            let text = (t.include)(file)
                .ok_or_else(|| err(i, format!("#include \"{file}\": no such file in glsl/")))?;
            body(file, text, stage, t, out, depth + 1)?;
            continue;
        }
        out.push_str(&rewrite_line(line, stage, t).map_err(|p| err(i, p))?);
        out.push('\n');
    }
    Ok(())
}

/// The text inside `layout( … )` at the start of `line`, and what follows it.
fn layout(line: &str) -> Option<(&str, &str)> {
    let rest = line.trim_start().strip_prefix("layout(")?;
    let close = rest.find(')')?;
    Some((&rest[..close], rest[close + 1..].trim_start()))
}

fn rewrite_line(line: &str, stage: Stage, t: &Translation<'_>) -> Result<String, String> {
    let line = line.replace("gl_VertexIndex", "gl_VertexID");
    let Some((qualifiers, rest)) = layout(&line) else {
        return Ok(line);
    };
    let items: Vec<&str> = qualifiers.split(',').map(str::trim).collect();
    let has = |key: &str| {
        items
            .iter()
            .any(|q| q.split('=').next().unwrap().trim() == key)
    };
    if has("constant_id") {
        let id: u32 = items
            .iter()
            .find_map(|q| q.strip_prefix("constant_id"))
            .and_then(|v| v.trim().trim_start_matches('=').trim().parse().ok())
            .ok_or("a constant_id that is not a number")?;
        // "const TYPE NAME = DEFAULT;  // comment"
        let (decl, comment) = match rest.find("//") {
            Some(k) => (&rest[..k], &rest[k..]),
            None => (rest, ""),
        };
        let (lhs, _) = decl
            .split_once('=')
            .ok_or("a specialization constant without a default")?;
        let ty = lhs.split_whitespace().nth(1).ok_or("no type")?;
        let Some(&(_, value)) = t.constants.iter().find(|(k, _)| *k == id) else {
            // Not given: the default, as a pipeline without that entry gets it.
            return Ok(format!("{} {comment}", decl.trim_end()));
        };
        let value = match ty {
            "bool" => (value != 0).to_string(),
            "int" => (value as i32).to_string(),
            "uint" => format!("{value}u"),
            other => return Err(format!("specialization constant of type {other}")),
        };
        return Ok(format!("{} = {value}; {comment}", lhs.trim_end()));
    }
    if has("push_constant") || has("set") || has("binding") {
        if rest.starts_with("uniform sampler") || rest.starts_with("uniform texture") {
            return Ok(rest.to_owned());
        }
        if rest.starts_with("uniform") {
            return Ok(format!("layout(std140) {rest}"));
        }
        return Err(format!(
            "'{}' has no GLSL 330 form (storage buffers and images need GL 4.3)",
            line.trim()
        ));
    }
    if has("location") && items.len() == 1 {
        let input = rest.starts_with("in ") || rest.starts_with("flat in ");
        let output = rest.starts_with("out ") || rest.starts_with("flat out ");
        let keep = match stage {
            Stage::Vertex => input,
            Stage::Fragment => output,
        };
        if input || output {
            return Ok(if keep { line.clone() } else { rest.to_owned() });
        }
    }
    Ok(line)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn t(constants: &[(u32, u32)], include: fn(&str) -> Option<&'static str>) -> Translation<'_> {
        Translation {
            include,
            defines: &[("HAS_UV", true)],
            constants,
        }
    }

    #[test]
    fn qualifiers_become_glsl_330() {
        let src = "#version 450\n#include \"a.glsl\"\nlayout(constant_id = 3) const int N = 1; // n\nlayout(constant_id = 4) const bool B = false;\nlayout(location = 2) flat out vec3 v;\nlayout(location = 0) in vec3 p;\nlayout(set = 1, binding = 0) uniform sampler2D tex;\nlayout(push_constant, std430) uniform M { vec4 a; } m;\n";
        let inc = |n: &str| {
            (n == "a.glsl")
                .then_some("layout(set = 0, binding = 0, std140) uniform F { vec4 x; } f;")
        };
        let out = glsl330("x.vert", src, Stage::Vertex, &t(&[(3, 7), (4, 1)], inc)).unwrap();
        assert_eq!(
            out,
            "#version 330 core\n#define HAS_UV 1\nlayout(std140) uniform F { vec4 x; } f;\nconst int N = 7; // n\nconst bool B = true; \nflat out vec3 v;\nlayout(location = 0) in vec3 p;\nuniform sampler2D tex;\nlayout(std140) uniform M { vec4 a; } m;\n"
        );
        let frag = glsl330(
            "x.frag",
            "layout(location = 2) flat in vec3 v;\nlayout(location = 0) out vec4 c;",
            Stage::Fragment,
            &t(&[], inc),
        )
        .unwrap();
        assert_eq!(frag, "flat in vec3 v;\nlayout(location = 0) out vec4 c;\n");
    }

    #[test]
    fn what_gl_330_lacks_is_an_error_naming_the_line() {
        let none = |_: &str| -> Option<&'static str> { None };
        let e = glsl330(
            "s.comp",
            "\nlayout(set = 0, binding = 1, std430) buffer B { uint x[]; };",
            Stage::Vertex,
            &t(&[], none),
        )
        .unwrap_err();
        assert_eq!((e.file.as_str(), e.line), ("s.comp", 2));
        let e = glsl330(
            "m.frag",
            "#include \"gone.glsl\"",
            Stage::Fragment,
            &t(&[], none),
        )
        .unwrap_err();
        assert!(e.to_string().contains("gone.glsl"), "{e}");
    }
}
