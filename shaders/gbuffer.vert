#version 330
// G-buffer pass, vertex stage: world -> clip. u_proj already flips y so that row 0 of the read-back
// framebuffer is the top of the image.
uniform mat4 u_view;
uniform mat4 u_proj;
uniform vec3 u_eye;
// Back-facing vertices are pushed this far back in NDC z, so that where a face and its reversed twin
// coincide (double-sided meshes) the one facing the camera wins instead of z-fighting.
uniform float u_backface_bias;

in vec3 in_position;
in vec3 in_normal;
in vec2 in_uv;
in int in_instance;
in int in_face;  // the face id on that face's last vertex, -1 on the others

out vec3 v_position;
out vec3 v_normal;
out vec2 v_uv;
out float v_depth;
flat out int v_instance;
flat out int v_face;  // taken from the last (provoking) vertex

void main() {
    vec4 p_view = u_view * vec4(in_position, 1.0);
    v_position = in_position;
    v_normal = in_normal;
    v_uv = in_uv;
    v_depth = -p_view.z;  // linear depth in metres, positive in front of the camera
    v_instance = in_instance;
    v_face = in_face;
    gl_Position = u_proj * p_view;
    if (dot(in_normal, u_eye - in_position) < 0.0) {
        gl_Position.z += u_backface_bias * gl_Position.w;
    }
}
