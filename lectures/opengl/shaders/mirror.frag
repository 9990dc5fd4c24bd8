// Slide 41's environment-map shader, corrected: the eye-space position q
// gives w = normalize(-q), the bounce B(w) = 2 (w . n) n - w gives the
// direction, and the cube map is looked up there (eye space is world space
// in the mirror scene, so no V^-1 is needed).
// Rust twin: reflection::bounce.
#version 330 core
INTERPOLATION in vec3 vPosition;
uniform samplerCube uEnvironment;
uniform vec3 uNormal;      // n, eye space, unit length
out vec4 fragColor;

vec3 bounce(vec3 w, vec3 n) {
    return 2.0 * dot(w, n) * n - w; // B(w)
}

void main() {
    vec3 w = normalize(-vPosition);
    fragColor = vec4(texture(uEnvironment, bounce(w, uNormal)).rgb, 1.0);
}
