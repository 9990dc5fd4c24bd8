//! The shader exercises: one registry, read by `tests/exercises.rs`,
//! `cargo run -p ch15 -- exercises opengl` and `ch15 hint opengl N`.

use judge::Exercise;

/// The student's GLSL files, under the crate's folder: exercise 1 writes
/// both stages, exercises 2 to 4 a fragment shader each.
pub const STUDENT_FILES: &[&str] = &[
    "exercise/1-perspective.vert",
    "exercise/1-perspective.frag",
    "exercise/2-normal-map.frag",
    "exercise/3-mirror.frag",
    "exercise/4-glass.frag",
];

/// The shader exercises, in the order of the slides.
pub const EXERCISES: &[Exercise] = &[
    Exercise {
        krate: "opengl",
        number: 1,
        function: "perspective_by_hand",
        slides: "25-29",
        hints: &[
            "What OpenGL keeps at a vertex for a smooth varying v is v/w and 1/w (slide 25); both are affine in the window, so noperspective varyings carry them exactly.",
            "In the vertex shader w is gl_Position.w, once gl_Position is set: vUvOverW = aTexCoord / w, vInvW = 1 / w.",
            "In the fragment shader the divide of slide 29 gives uv back: vec2 uv = vUvOverW / vInvW;",
        ],
    },
    Exercise {
        krate: "opengl",
        number: 2,
        function: "normal_map",
        slides: "32-33",
        hints: &[
            "A channel c in [0, 1] stores n / 2 + 0.5, so n = 2 c - 1 (slide 33), in tangent space: x along u, y along v, z out of the surface.",
            "A DirectX map stores -y in green: negate n_t.y when uDirectX is set, and only then.",
            "vec3 n_t = 2.0 * c - 1.0; if (uDirectX) n_t.y = -n_t.y; vec3 n = normalize(n_t.x * uT + n_t.y * uB + n_t.z * uN);",
        ],
    },
    Exercise {
        krate: "opengl",
        number: 3,
        function: "mirror",
        slides: "40-42",
        hints: &[
            "w points from the surface to the eye, which sits at the origin of eye space: w = normalize(-q) (slide 42: -vPosition is the view vector).",
            "The bounce is B(w) = 2 (w . n) n - w (slide 34). GLSL's reflect(I, N) = I - 2 (N . I) N wants the incident direction, I = -w.",
            "fragColor = vec4(texture(uEnvironment, 2.0 * dot(w, uNormal) * uNormal - w).rgb, 1.0);",
        ],
    },
    Exercise {
        krate: "opengl",
        number: 4,
        function: "glass",
        slides: "43",
        hints: &[
            "GLSL's refract(I, N, eta) bends the incident direction I (towards the surface: -w) by Snell's law, eta = n1 / n2 (air over glass, uEta).",
            "refract returns the zero vector where there is no refracted ray (total internal reflection): use the bounce there.",
            "vec3 d = refract(-w, uNormal, uEta); if (d == vec3(0.0)) d = 2.0 * dot(w, uNormal) * uNormal - w;",
        ],
    },
];
