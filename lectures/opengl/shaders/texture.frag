// A texture glued to the triangles (slides 4-6): the texel at (u, v),
// straight to the frame buffer (nearest, clamped to the edge).
// Rust twin: canvas::sample_nearest.
#version 330 core
INTERPOLATION in vec2 vTexCoord;
uniform sampler2D uTexture;
out vec4 fragColor;

void main() {
    fragColor = vec4(texture(uTexture, vTexCoord).rgb, 1.0);
}
