// Exercise 1 (slides 25-29): perspective-correct interpolation by hand,
// the vertex half. GLSL's `smooth` keeps v/w and 1/w at each vertex and
// interpolates them linearly in the window; here the two varyings are
// declared `noperspective`, so the rasterizer only blends them: make them
// the texture coordinates over w, and 1 over w (w is gl_Position.w).
// Then write 1-perspective.frag. Judged by
// `cargo run -p ch15 -- exercises opengl`: the picture must be smooth's.
#version 330 core
uniform mat4 uProjection;
uniform mat4 uModelView;
in vec3 aPosition;
in vec2 aTexCoord;
noperspective out vec2 vUvOverW; // (u/w, v/w)
noperspective out float vInvW;   // 1/w

void main() {
    gl_Position = uProjection * uModelView * vec4(aPosition, 1.0);
#error not written: exercise 1: perspective_by_hand: set vUvOverW and vInvW
}
