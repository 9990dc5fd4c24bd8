// The vertex shader of the skybox and the mirror (slides 37-43): the
// position as the varying, in object coordinates for the skybox (the
// direction to look the cube map up in) and in eye coordinates for the
// mirror (q, from which w = normalize(-q)).
// Rust twins: cubemap::demo's and reflection::demo's vertex shaders.
#version 330 core
uniform mat4 uProjection; // P
uniform mat4 uModelView;  // V for the skybox, M for the mirror
uniform bool uEyeSpace;   // the varying in eye coordinates (the mirror)
in vec3 aPosition;
INTERPOLATION out vec3 vPosition;

void main() {
    vec4 eye = uModelView * vec4(aPosition, 1.0);
    gl_Position = uProjection * eye;
    vPosition = uEyeSpace ? eye.xyz : aPosition;
}
