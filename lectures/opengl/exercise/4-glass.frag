// Exercise 4 (slide 43): glass. Bend the ray from the eye into the quad
// with GLSL's refract (uEta is the ratio of the refractive indices, air
// over glass), fall back to the bounce where refract gives the zero vector
// (total internal reflection), and look the cube map up there.
#version 330 core
INTERPOLATION in vec3 vPosition;
uniform samplerCube uEnvironment;
uniform vec3 uNormal;
uniform float uEta;
out vec4 fragColor;

void main() {
#error not written: exercise 4: glass: the refracted direction and the lookup
}
