// Exercise 2 (slides 32-33): the normal map. The texel's colour c, each
// channel in [0, 1], stores rgb = n / 2 + 0.5: decode the tangent-space
// normal, negate its y for a DirectX map (uDirectX), turn it into eye
// space with the frame uT, uB, uN, normalize it, and light it.
#version 330 core
INTERPOLATION in vec2 vTexCoord;
uniform sampler2D uNormalMap;
uniform bool uDirectX;        // --convention dx: the map stores -y in green
uniform vec3 uT, uB, uN;      // the tangent frame, in eye space
uniform bool uLit;            // --shade lit (else --shade normal)
uniform vec3 uLight;          // the direction to the light, unit length
uniform float uChecks;
out vec4 fragColor;

void main() {
    vec3 c = texture(uNormalMap, vTexCoord).rgb;
#error not written: exercise 2: normal_map: the eye-space normal n from c
    if (!uLit) {
        fragColor = vec4(n / 2.0 + 0.5, 1.0);
        return;
    }
    float k = floor(vTexCoord.x * uChecks) + floor(vTexCoord.y * uChecks);
    vec3 albedo = mod(k, 2.0) == 0.0 ? vec3(235.0, 225.0, 200.0) : vec3(150.0, 70.0, 60.0);
    float diffuse = 0.25 + 0.75 * max(0.0, dot(n, uLight));
    fragColor = vec4(albedo * diffuse / 255.0, 1.0);
}
