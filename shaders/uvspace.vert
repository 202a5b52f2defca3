#version 330
// UV-space pass: each triangle (and, for conservative coverage, each edge as a line) is drawn at its atlas
// coordinates, carrying its world position, normal and global face id. v = 0 is the bottom of the texture
// (OpenGL); the host flips rows so that row 0 is the top.
in vec3 in_position;
in vec3 in_normal;
in vec2 in_uv;
in int in_face;

out vec3 v_position;
out vec3 v_normal;
flat out int v_face;

void main() {
    v_position = in_position;
    v_normal = in_normal;
    v_face = in_face;
    gl_Position = vec4(in_uv * 2.0 - 1.0, 0.0, 1.0);
}
