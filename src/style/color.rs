//! Colours in style files and `--set`: an array is linear RGB (what the shaders compute
//! in, and what `toonvk style` prints), a string `"#rrggbb"` is sRGB as colour pickers give
//! it (`background = "#e6e6ff"`, `--set outline.color=#202020`), converted to linear here.
//! Alpha, where a colour has one, is never encoded: `#rrggbbaa` gives it as a byte.

use serde::de::{Deserializer, Error, SeqAccess, Visitor};

/// An sRGB-encoded component (0 to 1) as linear light: what colour pickers, images and
/// `--background` give, in the space the shaders compute in.
pub fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// Linear light (0 to 1) as an sRGB-encoded component: the inverse of [`srgb_to_linear`].
pub fn linear_to_srgb(c: f32) -> f32 {
    if c <= 0.0031308 {
        c * 12.92
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// `#rrggbb` or `#rrggbbaa` as linear RGB and alpha.
pub fn parse_hex(s: &str) -> Result<[f32; 4], String> {
    let hex = s
        .trim()
        .strip_prefix('#')
        .ok_or_else(|| format!("'{s}': a colour string is #rrggbb (sRGB)"))?;
    let byte = |i: usize| {
        hex.get(i..i + 2)
            .and_then(|h| u8::from_str_radix(h, 16).ok())
            .map(|b| b as f32 / 255.0)
    };
    let bad = || format!("'{s}': expected #rrggbb or #rrggbbaa, e.g. #ff8800");
    let (r, g, b) = match (byte(0), byte(2), byte(4)) {
        (Some(r), Some(g), Some(b)) => (r, g, b),
        _ => return Err(bad()),
    };
    let a = match hex.len() {
        6 => 1.0,
        8 => byte(6).ok_or_else(bad)?,
        _ => return Err(bad()),
    };
    Ok([srgb_to_linear(r), srgb_to_linear(g), srgb_to_linear(b), a])
}

/// A colour of `N` components (3: RGB, 4: RGBA) from an array or a `#` string.
struct ColorVisitor<const N: usize>;

impl<'de, const N: usize> Visitor<'de> for ColorVisitor<N> {
    type Value = [f32; N];

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(
            f,
            "an array of {N} numbers (linear) or a string \"#rrggbb\" (sRGB)"
        )
    }

    fn visit_str<E: Error>(self, s: &str) -> Result<[f32; N], E> {
        let c = parse_hex(s).map_err(E::custom)?;
        let mut out = [1.0; N];
        out.copy_from_slice(&c[..N]);
        Ok(out)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<[f32; N], A::Error> {
        let mut out = [0.0; N];
        for (i, slot) in out.iter_mut().enumerate() {
            *slot = seq
                .next_element::<f32>()?
                .ok_or_else(|| A::Error::invalid_length(i, &self))?;
        }
        if seq.next_element::<f32>()?.is_some() {
            return Err(A::Error::invalid_length(N + 1, &self));
        }
        Ok(out)
    }
}

/// `deserialize_with` for an RGB colour.
pub fn rgb<'de, D: Deserializer<'de>>(d: D) -> Result<[f32; 3], D::Error> {
    d.deserialize_any(ColorVisitor::<3>)
}

/// `deserialize_with` for an RGBA colour.
pub fn rgba<'de, D: Deserializer<'de>>(d: D) -> Result<[f32; 4], D::Error> {
    d.deserialize_any(ColorVisitor::<4>)
}

/// `deserialize_with` for an optional RGB colour.
pub fn opt_rgb<'de, D: Deserializer<'de>>(d: D) -> Result<Option<[f32; 3]>, D::Error> {
    rgb(d).map(Some)
}

/// `deserialize_with` for a list of RGB colours.
pub fn rgb_list<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<[f32; 3]>, D::Error> {
    struct ListVisitor;
    impl<'de> Visitor<'de> for ListVisitor {
        type Value = Vec<[f32; 3]>;
        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            f.write_str("a list of colours ([r, g, b] linear or \"#rrggbb\" sRGB)")
        }
        fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
            let mut out = Vec::new();
            while let Some(c) = seq.next_element::<Color3>()? {
                out.push(c.0);
            }
            Ok(out)
        }
    }
    d.deserialize_seq(ListVisitor)
}

/// One list element.
struct Color3([f32; 3]);

impl<'de> serde::Deserialize<'de> for Color3 {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        rgb(d).map(Color3)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(serde::Deserialize)]
    struct T {
        #[serde(deserialize_with = "rgb")]
        c: [f32; 3],
        #[serde(deserialize_with = "rgba")]
        a: [f32; 4],
        #[serde(deserialize_with = "rgb_list")]
        l: Vec<[f32; 3]>,
    }

    #[test]
    fn arrays_are_linear_and_strings_srgb() {
        let t: T =
            toml::from_str("c = [0.5, 0.25, 1]\na = \"#ff000080\"\nl = [\"#808080\", [0, 0, 1]]")
                .unwrap();
        assert_eq!(t.c, [0.5, 0.25, 1.0]);
        assert_eq!(&t.a[..3], &[1.0, 0.0, 0.0]);
        assert!((t.a[3] - 128.0 / 255.0).abs() < 1e-6);
        assert!((t.l[0][0] - 0.2158605).abs() < 1e-5, "#80 is 0.216 linear");
        assert_eq!(t.l[1], [0.0, 0.0, 1.0]);
        let e = toml::from_str::<T>("c = \"#12\"\na = [0,0,0,1]\nl = []")
            .err()
            .unwrap();
        assert!(e.message().contains("#rrggbb"), "{e}");
        let e = toml::from_str::<T>("c = [1, 2]\na = [0,0,0,1]\nl = []")
            .err()
            .unwrap();
        assert!(e.message().contains("3 numbers"), "{e}");
    }
}
