// Mistake (exercise 1): v/w used as v, the divide by 1/w left out
// (slide 29).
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
    fragColor = vec4(checker(vUvOverW), 1.0);
}
