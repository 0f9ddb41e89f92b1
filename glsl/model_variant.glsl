// The model pass's specialization constants: what a style turns on or off is fixed when
// its pipeline is built (src/passes/model/variant.rs sets them), so the driver compiles only
// the code the style uses. GL 3 had one program with uniform-driven branches for all of it
// (glUniform1i per switch); on a CPU rasterizer every such branch costs every fragment.

#define MODEL_PHONG 0
#define MODEL_GOOCH 1
#define MODEL_TF2 2
#define MODEL_MTOON 3
#define MODEL_UNLIT 4
#define MODEL_NORMALS 5

#define BANDS_OFF 0
#define BANDS_EVEN 1
#define BANDS_REPORT 2

layout(constant_id = 0) const int SHADING_MODEL = MODEL_PHONG;
layout(constant_id = 1) const bool FLAT = false;          // the report's per-face look
layout(constant_id = 2) const int LIGHT_COUNT = 1;        // 0..MAX_LIGHTS
layout(constant_id = 3) const int POINT_LIGHTS = 0;       // bit i: light i is a point light
layout(constant_id = 4) const int BAND_MODE = BANDS_EVEN;
layout(constant_id = 5) const bool BAND_AA = true;        // band edges smoothed with fwidth
layout(constant_id = 6) const bool TERMINATOR = true;     // the report's rim (Phong)
layout(constant_id = 7) const bool SPECULAR = true;
layout(constant_id = 8) const bool TEXTURE = false;       // material textures sampled
layout(constant_id = 9) const bool TEXTURE_LEVELS = false;// per-channel cel levels of texels
layout(constant_id = 10) const int PALETTE_SIZE = 0;      // texels mapped to a palette (0: off)
layout(constant_id = 11) const bool RIM = false;          // Fresnel view rim
layout(constant_id = 12) const bool RIM_LIGHT_MASK = false;
layout(constant_id = 13) const bool RIM_UP_BIAS = false;
layout(constant_id = 14) const bool BAND_CONTOURS = false;   // contours as a fwidth band
layout(constant_id = 15) const bool BAND_SUGGESTIVE = false; // suggestive contours likewise
layout(constant_id = 16) const int RAMP_STOPS = 0;        // TF2 warp ramp stops
layout(constant_id = 17) const bool GREY_LIGHT = false;   // ambient, lights and clamp grey:
                                                          // bands computed once, not per channel
