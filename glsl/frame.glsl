// Per-frame uniforms, shared by every pass.
// GL equivalent: the program's uniforms (glUniformMatrix4fv, glUniform4f, ...), here one
// uniform buffer at set 0, binding 0 (src/frame.rs writes it in this order). What changes
// per draw is in push constants: material.glsl (model passes), line_draw.glsl (lines).

#define MAX_LIGHTS 4
#define MAX_PALETTE 16
#define MAX_RAMP 8
#define LINE_KINDS 10

struct LightData {
    vec4 vector; // view space: the direction the light travels, or (point lights) its position
    vec4 color;  // rgb: colour x intensity
};

layout(set = 0, binding = 0, std140) uniform Frame {
    mat4 view;          // world -> view
    mat4 proj;          // view -> clip (depth 0..1; +Y up, the viewport flips it)
    mat4 model;         // object -> world
    mat4 normal_matrix; // object -> view, for normals (inverse transpose of view * model)
    mat4 model_view;    // object -> view (view * model, multiplied once on the CPU)
    mat4 mvp;           // object -> clip (proj * view * model): every vertex stage's position
    vec4 viewport;      // x, y: size in pixels; z, w: 1 / size
    vec4 ambient;       // rgb: ambient light
    vec4 specular;      // rgb: specular light colour; w: shininess
    vec4 terminator;    // the report's rim: x, y: n.l range; z: grey added
    vec4 bands;         // x: band count; y, z: lighting clamp low, high
    vec4 outline_color; // rgba of the outline pass
    vec4 rim_color;     // rgb
    vec4 rim;           // x: power; y: lift; z: light mask; w: up bias
    vec4 up;            // xyz: world up in view space
    vec4 gooch;         // x: b; y: y; z: alpha; w: beta
    vec4 tf2;           // x: alpha; y: beta; z: gamma
    vec4 ramp[MAX_RAMP];// rgb: colour; w: position
    vec4 mtoon;         // x: shift; y: toony
    vec4 mtoon_shade;   // rgb: shade colour
    vec4 texture_levels;// x: per-channel cel levels of texels
    vec4 palette[MAX_PALETTE]; // rgb, sRGB-encoded
    LightData lights[MAX_LIGHTS];
    vec4 eye;           // xyz: the camera position in object space
    vec4 lines;         // x: line width px; y: 1 = segments as GL smooth lines (butt ends); z: SH ink strength
    vec4 line_tests;    // x: SC threshold / fs^2; y: fade / fs^2; z: report ratio; w: SH threshold / fs^2
    vec4 line_color;    // rgb
    vec4 hidden_color;  // rgb
    vec4 outline;       // x: hull offset px; y: hull offset in model units; z: edges outline width px; w: its depth offset
    vec4 feature_tests; // x: ridge threshold / fs; y: PH threshold / fs^2; z: AR threshold / fs^2; w: cos(crease angle)
    vec4 line_kinds[LINE_KINDS]; // per line type (line_kinds.glsl): rgb colour, w: width px
} frame;
