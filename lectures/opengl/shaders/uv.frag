// The texture coordinates themselves, written into a 16-bit frame buffer:
// R = round(u 65535), G = round(v 65535), B = 0 (SCENES.md's uv shading).
// Rust twin: canvas::uv_rgb16.
#version 330 core
INTERPOLATION in vec2 vTexCoord;
out vec4 fragColor;

void main() {
    fragColor = vec4(vTexCoord, 0.0, 1.0);
}
