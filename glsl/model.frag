#version 450
// Model pass, fragment stage: the report's figure 3 (ambient + diffuse + Blinn-Phong
// specular + the terminator rim), then the clamp and the cel bands.
#include "frame.glsl"
#include "cel.glsl"

layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;

layout(location = 0) out vec4 out_color;

void main() {
    vec3 n = normalize(v_normal);
    if (!gl_FrontFacing) {
        n = -n; // open meshes: light the inside as a surface of its own
    }
    vec3 l = frame.light.w == 0.0 ? normalize(-frame.light.xyz)
                                  : normalize(frame.light.xyz - v_position);
    vec3 v = normalize(-v_position);
    float d = dot(n, l);

    vec3 lighting = frame.ambient.rgb + frame.light_color.rgb * max(d, 0.0);
    if (d > 0.0) {
        float shininess = material.specular.w >= 0.0 ? material.specular.w : frame.specular.w;
        vec3 h = normalize(l + v);
        lighting += frame.specular.rgb * material.specular.rgb * pow(max(dot(n, h), 0.0), shininess);
    }
    // The report's rim: a grey added where the light grazes the surface (0 < n.l < 0.16).
    if (frame.terminator.w > 0.5 && d > frame.terminator.x && d < frame.terminator.y) {
        lighting += vec3(frame.terminator.z);
    }
    lighting = clamp(lighting, vec3(frame.bands.y), vec3(frame.bands.z));
    if (frame.bands.x >= 1.0) {
        lighting = cel_band(lighting, frame.bands.x, frame.bands.y, frame.bands.z);
    }
    out_color = vec4(material.diffuse.rgb * lighting, 1.0);
}
