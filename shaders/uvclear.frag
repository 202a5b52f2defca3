#version 330
// Resets the UV-space targets (integer ones included) before the UV pass.
layout(location = 0) out vec4 o_position;
layout(location = 1) out vec4 o_normal;
layout(location = 2) out int o_face;

void main() {
    o_position = vec4(0.0);
    o_normal = vec4(0.0);
    o_face = -1;
}
