// Perspective-correct interpolation by hand (slides 25-29), the vertex
// half: OpenGL's `smooth` keeps v/w and 1/w at each vertex (slide 25) and
// interpolates them linearly in the window (slide 28); here they are
// `noperspective` varyings, made explicitly.
// Rust twin: rational::internal.
#version 330 core
uniform mat4 uProjection;
uniform mat4 uModelView;
in vec3 aPosition;
in vec2 aTexCoord;
noperspective out vec2 vUvOverW; // (u/w, v/w)
noperspective out float vInvW;   // 1/w

void main() {
    gl_Position = uProjection * uModelView * vec4(aPosition, 1.0);
    vUvOverW = aTexCoord / gl_Position.w;
    vInvW = 1.0 / gl_Position.w;
}
