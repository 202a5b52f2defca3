#version 330
// One triangle over the whole framebuffer: resets every target, integer ones included (glClear does not
// clear integer attachments).
void main() {
    vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
    gl_Position = vec4(p, 1.0, 1.0);
}
