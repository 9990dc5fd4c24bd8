// Looking around inside a cube map (slides 37-39): the colour stored in
// the direction of the interpolated position (GLSL 1.30's textureCube is
// `texture` on a samplerCube in 3.30 core).
// Rust twin: cubemap::CubeMap::sample_nearest.
#version 330 core
INTERPOLATION in vec3 vPosition;
uniform samplerCube uEnvironment;
out vec4 fragColor;

void main() {
    fragColor = vec4(texture(uEnvironment, vPosition).rgb, 1.0);
}
