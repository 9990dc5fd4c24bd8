// Mistake (exercise 3): the bounce pointing the wrong way, -B(w): GLSL's
// reflect(w, n) = w - 2 (n . w) n is B(w) only for the incident -w (or w
// taken as normalize(q), from the eye instead of towards it).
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
    fragColor = vec4(texture(uEnvironment, reflect(w, uNormal)).rgb, 1.0);
}
