#version 330
// G-buffer pass, fragment stage. Three targets:
//   0 RGBA32F: linear depth (m), similarity, u, v
//   1 RG32I:   global face id (a flat attribute of the face's last vertex), instance id
//   2 RGBA32F: world normal xyz
uniform vec3 u_eye;

in vec3 v_position;
in vec3 v_normal;
in vec2 v_uv;
in float v_depth;
flat in int v_instance;
flat in int v_face;

layout(location = 0) out vec4 o_geometry;
layout(location = 1) out ivec2 o_ids;
layout(location = 2) out vec4 o_normal;

void main() {
    vec3 n = normalize(v_normal);
    vec3 to_eye = normalize(u_eye - v_position);
    float similarity = clamp(dot(n, to_eye), 0.0, 1.0);
    o_geometry = vec4(v_depth, similarity, v_uv);
    o_ids = ivec2(v_face, v_instance);
    o_normal = vec4(n, 0.0);
}
