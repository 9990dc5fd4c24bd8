// The vertex shader of the quad, the floor and the bumps (slides 24-25):
// gl_Position = P M p (P V p for the floor, whose M is V), and the texture
// coordinates passed on as a varying. INTERPOLATION is `smooth` (the
// default, slides 25-29) or `noperspective` (slides 7-9), set by the
// program in a line after #version.
// Rust twin: pipeline::demo's vertex shader (`uv_vertices`).
#version 330 core
uniform mat4 uProjection; // P
uniform mat4 uModelView;  // M (or V)
in vec3 aPosition;        // (x_o, y_o, z_o)
in vec2 aTexCoord;        // (u, v) glued to the vertex
INTERPOLATION out vec2 vTexCoord;

void main() {
    gl_Position = uProjection * uModelView * vec4(aPosition, 1.0);
    vTexCoord = aTexCoord;
}
