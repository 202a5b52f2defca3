#version 330
layout(location = 0) out vec4 o_geometry;
layout(location = 1) out ivec2 o_ids;
layout(location = 2) out vec4 o_normal;

void main() {
    o_geometry = vec4(0.0);
    o_ids = ivec2(-1, -1);
    o_normal = vec4(0.0);
}
