// Perspective-correct interpolation by hand, the fragment half: the
// divide of slide 29, v = (v/w) / (1/w), then the checkerboard.
// Rust twin: rational::smooth.
#version 330 core
noperspective in vec2 vUvOverW;
noperspective in float vInvW;
uniform float uChecks;
out vec4 fragColor;

vec3 checker(vec2 uv) {
    float k = floor(uv.x * uChecks) + floor(uv.y * uChecks);
    return vec3(mod(k, 2.0) == 0.0 ? 240.0 / 255.0 : 40.0 / 255.0);
}

void main() {
    vec2 uv = vUvOverW / vInvW;
    fragColor = vec4(checker(uv), 1.0);
}
