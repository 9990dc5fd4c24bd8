// Mistake (exercise 4): eta inverted, glass over air instead of air over
// glass: the ray bent the wrong way, and totally reflected where
// (1/eta)^2 (1 - (n . w)^2) > 1.
#version 330 core
INTERPOLATION in vec3 vPosition;
uniform samplerCube uEnvironment;
uniform vec3 uNormal;
uniform float uEta;
out vec4 fragColor;

void main() {
    vec3 w = normalize(-vPosition);
    vec3 d = refract(-w, uNormal, 1.0 / uEta);
    if (d == vec3(0.0)) d = 2.0 * dot(w, uNormal) * uNormal - w;
    fragColor = vec4(texture(uEnvironment, d).rgb, 1.0);
}
