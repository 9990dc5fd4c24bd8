// Mistake (exercise 2): the texel taken as the normal, n_t = c, without 2 c - 1
// (slide 33): every normal tipped towards +x +y +z.
#version 330 core
INTERPOLATION in vec2 vTexCoord;
uniform sampler2D uNormalMap;
uniform bool uDirectX;        // --convention dx
uniform vec3 uT, uB, uN;      // the tangent frame, in eye space
uniform bool uLit;            // --shade lit
uniform vec3 uLight;          // the direction to the light, unit length
uniform float uChecks;
out vec4 fragColor;

void main() {
    vec3 c = texture(uNormalMap, vTexCoord).rgb;
    vec3 n_t = c;
    if (uDirectX) n_t.y = -n_t.y;
    vec3 n = normalize(n_t.x * uT + n_t.y * uB + n_t.z * uN);
    if (!uLit) {
        fragColor = vec4(n / 2.0 + 0.5, 1.0);
        return;
    }
    float k = floor(vTexCoord.x * uChecks) + floor(vTexCoord.y * uChecks);
    vec3 albedo = mod(k, 2.0) == 0.0 ? vec3(235.0, 225.0, 200.0) : vec3(150.0, 70.0, 60.0);
    float diffuse = 0.25 + 0.75 * max(0.0, dot(n, uLight));
    fragColor = vec4(albedo * diffuse / 255.0, 1.0);
}
