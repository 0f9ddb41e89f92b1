// Per-frame uniforms and per-draw material constants, shared by every pass.
// GL equivalent: the program's uniforms (glUniformMatrix4fv, glUniform4f, ...), here one
// uniform buffer at set 0, binding 0, plus push constants for what changes per draw.

layout(set = 0, binding = 0, std140) uniform Frame {
    mat4 view;          // world -> view
    mat4 proj;          // view -> clip (depth 0..1; +Y up, the viewport flips it)
    mat4 model;         // object -> world
    mat4 normal_matrix; // object -> view, for normals (inverse transpose of view * model)
    vec4 light;         // view space; w = 0: xyz is the direction the light travels; w = 1: position
    vec4 light_color;   // rgb: colour x intensity
    vec4 ambient;       // rgb: ambient light
    vec4 specular;      // rgb: specular light colour; w: shininess
    vec4 terminator;    // the report's rim: x, y: n.l range; z: grey added; w: 1 = on
    vec4 bands;         // x: band count (0 = off); y, z: lighting clamp low, high
    vec4 outline_color; // rgba of the outline pass
    vec4 viewport;      // x, y: size in pixels; z, w: 1 / size
} frame;

layout(push_constant, std430) uniform Material {
    vec4 diffuse;  // rgb: Kd
    vec4 specular; // rgb: Ks; w: Ns, or < 0 to use the style's shininess
} material;
