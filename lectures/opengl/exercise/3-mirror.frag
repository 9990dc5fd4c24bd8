// Exercise 3 (slides 40-42): the mirror, slide 41's shader done right.
// vPosition is the fragment's eye-space position q, uNormal the mirror's
// unit normal n. Find w (towards the eye), the bounce B(w), and look the
// cube map up in that direction (eye space is world space here).
#version 330 core
INTERPOLATION in vec3 vPosition;
uniform samplerCube uEnvironment;
uniform vec3 uNormal;
out vec4 fragColor;

void main() {
#error not written: exercise 3: mirror: the direction B(w) and the lookup
}
