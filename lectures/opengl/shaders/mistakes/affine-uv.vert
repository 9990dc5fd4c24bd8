// Mistake (exercise 1): the texture coordinates passed as they are, and
// 1 for 1/w: interpolated linearly in the window, the divide changes
// nothing, and the picture is noperspective's (slides 7-9).
#version 330 core
uniform mat4 uProjection;
uniform mat4 uModelView;
in vec3 aPosition;
in vec2 aTexCoord;
noperspective out vec2 vUvOverW;
noperspective out float vInvW;

void main() {
    gl_Position = uProjection * uModelView * vec4(aPosition, 1.0);
    vUvOverW = aTexCoord;
    vInvW = 1.0;
}
