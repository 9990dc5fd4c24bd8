// Glass (slide 43): the direction is refract(-w, n, eta), bent by Snell's
// law, or B(w) where refraction is impossible (refract returns zero:
// total internal reflection).
// Rust twin: reflection::refract.
#version 330 core
INTERPOLATION in vec3 vPosition;
uniform samplerCube uEnvironment;
uniform vec3 uNormal;
uniform float uEta;
out vec4 fragColor;

void main() {
    vec3 w = normalize(-vPosition);
    vec3 d = refract(-w, uNormal, uEta);
    if (d == vec3(0.0)) d = 2.0 * dot(w, uNormal) * uNormal - w;
    fragColor = vec4(texture(uEnvironment, d).rgb, 1.0);
}
