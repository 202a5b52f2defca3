#version 330
// Targets: 0 RGBA32F world position xyz; 1 RGBA32F world normal xyz; 2 R32I global face id.
in vec3 v_position;
in vec3 v_normal;
flat in int v_face;

layout(location = 0) out vec4 o_position;
layout(location = 1) out vec4 o_normal;
layout(location = 2) out int o_face;

void main() {
    o_position = vec4(v_position, 1.0);
    o_normal = vec4(normalize(v_normal), 0.0);
    o_face = v_face;
}
