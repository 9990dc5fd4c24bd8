// Slide 41's shader as the slide prints it, kept to be read beside
// mirror.frag: three bugs stop it compiling, each marked.
// (1) `sampler2D`: a cube map is a `samplerCube`;
// (2) `in vec3 nNormal` is declared, `vNormal` is used;
// (3) `reflect` is one of GLSL's own functions: redefining it is an error
//     (and GLSL's reflect(I, N) = I - 2 (N . I) N is B(w) only for I = -w).
// `textureCube` is GLSL 1.30's; 3.30 core calls it `texture`.
#version 130
uniform sampler2D uTexUnit0;
in vec3 nNormal;
in vec4 vPosition;
out vec4 fragColor;

vec3 reflect(vec3 w, vec3 n){
    return n*(dot(w,n)*2.0) - w; // bounce vector
}

void main() {
    vec3 normal = normalize(vNormal);
    vec3 reflected = reflect(normalize(vec3(-vPosition)), normal);
    vec4 texColor0 = textureCube(uTexUnit0, reflected);
    fragColor = vec4(texColor0.r, texColor0.g, texColor0.b, 1.0);
}
