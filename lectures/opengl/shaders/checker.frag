// The checkerboard of SCENES.md, computed where it is fetched (slides 4-9):
// k = floor(u checks) + floor(v checks), light where k is even.
// Rust twin: canvas::checker.
#version 330 core
INTERPOLATION in vec2 vTexCoord;
uniform float uChecks;
out vec4 fragColor;

void main() {
    float k = floor(vTexCoord.x * uChecks) + floor(vTexCoord.y * uChecks);
    float c = mod(k, 2.0) == 0.0 ? 240.0 : 40.0;
    fragColor = vec4(vec3(c / 255.0), 1.0);
}
