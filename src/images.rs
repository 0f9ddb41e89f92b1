//! Pictures in memory: the one RGBA8 image type (rendered pictures, textures, ramps, sheet
//! tiles) and the one place images are decoded: every image file goes through
//! [`load_image`] (a regular file under the size cap, dimensions capped, decoder panics
//! caught) and every embedded one (a texture inside a GLB) through [`decode_image`].

use std::path::Path;

use crate::{Error, Result};

/// An 8-bit RGBA image, rows top to bottom, sRGB-encoded.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RgbaImage {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width * height * 4` bytes.
    pub pixels: Vec<u8>,
}

impl RgbaImage {
    /// The pixel at (x, y).
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let i = ((y * self.width + x) * 4) as usize;
        [
            self.pixels[i],
            self.pixels[i + 1],
            self.pixels[i + 2],
            self.pixels[i + 3],
        ]
    }

    /// Divides colour by alpha where 0 < alpha < 255 (in linear light: the bytes are sRGB),
    /// turning a picture drawn over a zero background (premultiplied by coverage) into the
    /// straight alpha PNG and compositors expect.
    pub fn unpremultiply(&mut self) {
        for p in self.pixels.chunks_exact_mut(4) {
            let a = p[3];
            if a == 0 || a == 255 {
                continue;
            }
            let a = a as f32 / 255.0;
            for c in &mut p[..3] {
                let linear = crate::style::color::srgb_to_linear(*c as f32 / 255.0) / a;
                *c = (crate::style::color::linear_to_srgb(linear.min(1.0)) * 255.0).round() as u8;
            }
        }
    }

    /// The image encoded as PNG.
    pub fn png_bytes(&self) -> Result<Vec<u8>> {
        use image::ImageEncoder;
        let mut out = Vec::new();
        image::codecs::png::PngEncoder::new(&mut out)
            .write_image(
                &self.pixels,
                self.width,
                self.height,
                image::ExtendedColorType::Rgba8,
            )
            .map_err(|e| Error::Invalid(format!("cannot encode PNG: {e}")))?;
        Ok(out)
    }

    /// Writes a PNG atomically ([`crate::safe_write::write_atomic`]): an existing file is
    /// replaced only by a complete one.
    pub fn save_png(&self, path: &Path) -> Result<()> {
        crate::safe_write::write_atomic(path, &self.png_bytes()?)
    }

    /// Reads a PNG (any colour type; converted to RGBA8), through the one image loader
    /// ([`load_image`]: regular file, size cap, decoder panics caught).
    pub fn load_png(path: &Path) -> Result<Self> {
        load_image(path)
    }
}

/// Largest width or height of an image toonvk decodes (the decoder refuses larger ones
/// before allocating); textures larger than the device allows are scaled down at upload.
pub const MAX_IMAGE_SIDE: u32 = 65_536;

/// Loads an image file as RGBA8: a regular file under the file-size cap
/// ([`mesh::files::read_file`]), decoded with the dimensions capped.
pub fn load_image(path: &Path) -> Result<RgbaImage> {
    let bytes =
        mesh::files::read_file(path, "image", mesh::files::file_limit()).map_err(Error::Mesh)?;
    decode_image(path, bytes)
}

/// Decodes an encoded image (PNG, JPEG, GIF) as RGBA8 with the dimensions capped; `path`
/// names it in errors (for an image inside a GLB, `model.glb#image0`).
pub fn decode_image(path: &Path, bytes: Vec<u8>) -> Result<RgbaImage> {
    let err = |message: String| Error::Image {
        path: path.display().to_string(),
        message,
    };
    // The size the header declares, checked before the decoder allocates for it.
    let (w, h) = mesh::files::quietly(|| {
        image::ImageReader::new(std::io::Cursor::new(&bytes))
            .with_guessed_format()
            .map_err(|e| e.to_string())?
            .into_dimensions()
            .map_err(|e| e.to_string())
    })
    .map_err(|why| {
        err(format!(
            "cannot read image: the decoder failed on this file ({why})"
        ))
    })?
    .map_err(|e| err(format!("cannot read image: {e}")))?;
    let limit = mesh::files::image_pixel_limit();
    if u64::from(w) * u64::from(h) > limit {
        return Err(err(format!(
            "{w}x{h} pixels ({} million): more than toonvk's limit of {} million (raise it with --max-image-pixels)",
            u64::from(w) * u64::from(h) / 1_000_000,
            limit / 1_000_000
        )));
    }
    let mut reader = image::ImageReader::new(std::io::Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|e| err(format!("cannot read image: {e}")))?;
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(MAX_IMAGE_SIDE);
    limits.max_image_height = Some(MAX_IMAGE_SIDE);
    reader.limits(limits);
    let img = mesh::files::quietly(|| reader.decode())
        .map_err(|why| {
            err(format!(
                "cannot read image: the decoder failed on this file ({why})"
            ))
        })?
        .map_err(|e| err(format!("cannot read image: {e}")))?;
    let rgba = img.to_rgba8();
    Ok(RgbaImage {
        width: rgba.width(),
        height: rgba.height(),
        pixels: rgba.into_raw(),
    })
}

impl RgbaImage {
    /// The image scaled down (aspect kept) so that neither side exceeds `max`.
    pub fn fit(&self, max: u32) -> RgbaImage {
        let scale = max as f64 / self.width.max(self.height) as f64;
        let w = ((self.width as f64 * scale).floor() as u32).clamp(1, max);
        let h = ((self.height as f64 * scale).floor() as u32).clamp(1, max);
        let src = image::RgbaImage::from_raw(self.width, self.height, self.pixels.clone())
            .expect("width * height * 4 bytes");
        let out = image::imageops::resize(&src, w, h, image::imageops::FilterType::Triangle);
        RgbaImage {
            width: w,
            height: h,
            pixels: out.into_raw(),
        }
    }
}
