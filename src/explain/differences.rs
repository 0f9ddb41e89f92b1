//! The differences between GL's defaults and Vulkan's that change this frame's pixels,
//! each demonstrated by `toonvk twin --differences` (the GL twin, `crates/gl-twin`): a
//! paragraph per difference, at the end of `docs/gl-to-vulkan.md`.

/// The section's heading.
pub const HEADING: &str = "Where GL and Vulkan draw different pixels, and what removes it";

/// The section, as Markdown (its heading is [`HEADING`]).
pub const MARKDOWN: &str = "
## Where GL and Vulkan draw different pixels, and what removes it

`toonvk twin MODEL --out DIR` draws the frame through both APIs (the GL twin makes the report's own GL 3.3 calls from the same shaders, uniform bytes and geometry) and prints the FLIP mean, p99 and share of differing pixels of the model pass, the outline and the whole frame; `--native LIST` leaves differences at GL's default, and `--differences` draws each one both ways into `DIR/<difference>/`. Measured figures: [gl-twin.md](gl-twin.md).

- **provoking-vertex.** A `flat` varying (the flat normal of `shading.interpolation = \"flat\"`) takes one vertex's value for the whole triangle: the *last* in GL (`GL_LAST_VERTEX_CONVENTION`, the default), the *first* in Vulkan. With the same vertices every flat face of a sphere takes another corner's normal. GL 3.2's `glProvokingVertex(GL_FIRST_VERTEX_CONVENTION)` removes it on the GL side; on the Vulkan side VK_EXT_provoking_vertex's `provokingVertexMode = LAST_VERTEX` (feature `provokingVertexLast`; lavapipe has it; style key `shading.provoking_vertex = \"last\"`) does.
- **wide-lines.** GL rasterizes a non-antialiased wide line as runs of round(width) pixels along the minor axis (an x-major line is `width` pixels tall in every column), and an antialiased one as a rectangle. Vulkan draws a wide line as a rectangle where `strictLines` (lavapipe: true), else as a parallelogram whose ends are aligned with the minor axis: a diagonal outline is up to sqrt 2 thicker than GL's. VK_EXT_line_rasterization's `BRESENHAM` mode draws GL's runs (style key `outline.line_rasterization = \"bresenham\"`), and the outline becomes pixel-identical.
- **depth-format.** GL's `glPolygonOffset(factor, units)` and Vulkan's `depthBiasSlopeFactor` / `depthBiasConstantFactor` are the same formula, `m * factor + r * units`, but `r` depends on the depth format: for fixed-point depth (a GL window's usual 24 bits) it is an implementation-dependent value of at most 2 x 2^-24, the same everywhere; for D32_SFLOAT it is 2^(e - 23) with e the exponent of the primitive's largest depth, so a constant offset moves lines less the nearer they are. GL with `GL_DEPTH_COMPONENT32F` (an FBO) matches Vulkan; the demonstration pulls the cube's lines forward by a constant alone, where the unit shows.
- **clip-depth.** GL's clip space runs from -w to w in z and maps it to window depth (z/w + 1)/2; Vulkan's runs from 0 to w and maps it to z/w. A GL projection (glm/JOML `perspective`) and a Vulkan one (`perspective_rh`) give the same window depth, so this frame's pixels agree either way; what differs is precision near the near plane and where a Vulkan matrix used in GL (or a GL matrix in Vulkan) clips. `glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE)` (GL 4.5) makes GL's clip space Vulkan's, so the same matrix serves both.
- **srgb.** The report wrote linear shading values into an 8-bit colour buffer: the picture is darker than the light it computed. toonvk renders into an `_SRGB` attachment, whose writes are encoded (blending and resolves should happen in linear light; the spec says should, not must); GL's equivalent is an `GL_SRGB8_ALPHA8` buffer with `glEnable(GL_FRAMEBUFFER_SRGB)`, toonvk's addition, not the report's.
";
