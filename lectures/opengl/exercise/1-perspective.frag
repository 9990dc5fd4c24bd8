// Exercise 1, the fragment half: the divide of slide 29 gives the texture
// coordinates back from the two interpolated varyings.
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
#error not written: exercise 1: perspective_by_hand: uv from vUvOverW and vInvW
    fragColor = vec4(checker(uv), 1.0);
}
