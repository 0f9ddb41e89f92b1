// Per-draw material constants of the model and outline passes (GL: glUniform4f per draw),
// as push constants; the material's texture is at set 1, binding 0.
layout(push_constant, std430) uniform Material {
    vec4 diffuse;  // rgb: Kd; w: 1 = the material has a texture
    vec4 specular; // rgb: Ks; w: Ns, or < 0 to use the style's shininess
} material;
