//! The lecture's GLSL, one file a shader under `shaders/`, compiled and
//! linked by the driver; a compile error is cut to the file, the line and
//! the driver's first message.

use glow::HasContext;
use scenes::Interpolation;

/// A shader's file name and its source.
#[derive(Clone, Copy, Debug)]
pub struct Source {
    /// The file under `lectures/opengl/shaders/`.
    pub file: &'static str,
    /// Its text.
    pub text: &'static str,
}

macro_rules! shader {
    ($name:literal) => {
        Source {
            file: $name,
            text: include_str!(concat!("../shaders/", $name)),
        }
    };
}

/// `gl_Position = P M p`, the texture coordinates as the varying.
pub const UV_VERT: Source = shader!("uv.vert");
/// The position as the varying (skybox: object space; mirror: eye space).
pub const POSITION_VERT: Source = shader!("position.vert");
/// `SCENES.md`'s checkerboard.
pub const CHECKER_FRAG: Source = shader!("checker.frag");
/// A 2D texture, nearest.
pub const TEXTURE_FRAG: Source = shader!("texture.frag");
/// `(u, v)` into a 16-bit frame buffer.
pub const UV_FRAG: Source = shader!("uv.frag");
/// `n = 2 c - 1`, the tangent frame, normal colour or lit.
pub const NORMAL_MAP_FRAG: Source = shader!("normal_map.frag");
/// `texture(samplerCube, p)`.
pub const SKYBOX_FRAG: Source = shader!("skybox.frag");
/// Slide 41's shader, corrected.
pub const MIRROR_FRAG: Source = shader!("mirror.frag");
/// `refract(-w, n, eta)`.
pub const GLASS_FRAG: Source = shader!("glass.frag");
/// Exercise 1's reference, the vertex half: `v/w` and `1/w` by hand.
pub const PERSPECTIVE_VERT: Source = shader!("perspective.vert");
/// Exercise 1's reference, the fragment half: the divide.
pub const PERSPECTIVE_FRAG: Source = shader!("perspective.frag");
/// Slide 41's shader as printed, with its three bugs.
pub const SLIDE_41_FRAG: Source = shader!("slide41.frag");

/// GLSL's name of an interpolation qualifier.
pub fn qualifier(interpolation: Interpolation) -> &'static str {
    match interpolation {
        Interpolation::Smooth => "smooth",
        Interpolation::NoPerspective => "noperspective",
    }
}

/// `source` with `#define INTERPOLATION smooth` (or `noperspective`)
/// after its `#version` line, where a define may stand.
pub fn with_interpolation(source: &str, interpolation: Interpolation) -> String {
    let define = format!("#define INTERPOLATION {}\n", qualifier(interpolation));
    let mut at = 0;
    for line in source.split_inclusive('\n') {
        at += line.len();
        if line.trim_start().starts_with("#version") {
            return format!("{}{define}{}", &source[..at], &source[at..]);
        }
    }
    define + source
}

/// The driver's log cut to one line: `file:line: first message`. Mesa
/// writes `0:12(3): error: ...`; the line number counts the define this
/// program adds, so it is taken back.
pub fn first_message(file: &str, log: &str, added_lines: u32) -> String {
    let first = log
        .lines()
        .find(|l| l.contains("error"))
        .or_else(|| log.lines().find(|l| !l.trim().is_empty()))
        .unwrap_or("no message")
        .trim();
    // `0:12(3): error: ...` -> line 12.
    let line = first
        .split_once(':')
        .and_then(|(_, rest)| rest.split(['(', ':']).next())
        .and_then(|n| n.parse::<u32>().ok());
    let message = first.split_once(": ").map_or(first, |(_, m)| m);
    match line {
        Some(n) => format!("{file}:{}: {message}", n.saturating_sub(added_lines)),
        None => format!("{file}: {message}"),
    }
}

/// A shader's file name and text, owned: a student's file, read when it
/// is judged.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Shader {
    /// Its file name, as the messages give it.
    pub file: String,
    /// Its text.
    pub text: String,
}

impl From<Source> for Shader {
    fn from(s: Source) -> Self {
        Shader {
            file: s.file.to_string(),
            text: s.text.to_string(),
        }
    }
}

/// What a failed compile or link says first: `does not compile: ` and
/// the driver's first message ([`first_message`]).
pub const DOES_NOT_COMPILE: &str = "does not compile: ";

/// A linked program of `vertex` and `fragment`, their varyings qualified
/// by `interpolation`; `Err` is [`DOES_NOT_COMPILE`] and the first
/// compile or link message.
pub fn program(
    gl: &glow::Context,
    vertex: &Shader,
    fragment: &Shader,
    interpolation: Interpolation,
) -> Result<glow::Program, String> {
    // SAFETY: GL calls on the current context with objects it made.
    unsafe {
        let program = gl.create_program()?;
        let mut made = Vec::new();
        for (kind, source) in [
            (glow::VERTEX_SHADER, vertex),
            (glow::FRAGMENT_SHADER, fragment),
        ] {
            let shader = gl.create_shader(kind)?;
            gl.shader_source(shader, &with_interpolation(&source.text, interpolation));
            gl.compile_shader(shader);
            if !gl.get_shader_compile_status(shader) {
                let log = gl.get_shader_info_log(shader);
                gl.delete_shader(shader);
                gl.delete_program(program);
                return Err(DOES_NOT_COMPILE.to_string() + &first_message(&source.file, &log, 1));
            }
            gl.attach_shader(program, shader);
            made.push(shader);
        }
        gl.link_program(program);
        for shader in made {
            gl.detach_shader(program, shader);
            gl.delete_shader(shader);
        }
        if !gl.get_program_link_status(program) {
            let log = gl.get_program_info_log(program);
            gl.delete_program(program);
            return Err(DOES_NOT_COMPILE.to_string()
                + &first_message(&format!("{} + {}", vertex.file, fragment.file), &log, 1));
        }
        Ok(program)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_define_goes_after_the_version_line() {
        let s = with_interpolation(
            "// after #version, a define\n#version 330 core\nvoid main() {}\n",
            Interpolation::NoPerspective,
        );
        assert_eq!(
            s,
            "// after #version, a define\n#version 330 core\n#define INTERPOLATION noperspective\nvoid main() {}\n"
        );
    }

    #[test]
    fn mesa_s_log_is_cut_to_the_file_line_and_first_message() {
        let log = "0:19(12): error: `vNormal' undeclared\n0:19(12): error: type mismatch\n";
        assert_eq!(
            first_message("slide41.frag", log, 1),
            "slide41.frag:18: error: `vNormal' undeclared"
        );
    }
}
