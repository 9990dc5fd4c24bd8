//! An OpenGL 3.3 core context with no window and no GPU needed: EGL on
//! Mesa's surfaceless platform, made current without a surface; every
//! picture is drawn into a framebuffer object and read back.
//!
//! A GL context belongs to one thread at a time, so the context lives on
//! a thread of its own and [`with_gl`] hands it work.

use glow::HasContext;
use khronos_egl as egl;
use std::sync::mpsc::{Sender, channel};
use std::sync::{Mutex, OnceLock};

/// `EGL_PLATFORM_SURFACELESS_MESA`, from `EGL_MESA_platform_surfaceless`.
const PLATFORM_SURFACELESS_MESA: egl::Enum = 0x31DD;

/// Why no OpenGL can be had here: one line, with what to install.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Unavailable(pub String);

impl std::fmt::Display for Unavailable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Unavailable {}

/// What to install, said once for every way the context can fail.
pub const INSTALL: &str = "on Debian or Ubuntu: apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri (Mesa's EGL and llvmpipe); macOS and Windows have no surfaceless EGL, and this crate does not run there";

/// A current GL 3.3 core context, and the name of who renders.
pub struct Gl {
    /// The GL functions, loaded through `eglGetProcAddress`.
    pub gl: glow::Context,
    /// `GL_RENDERER`, e.g. `llvmpipe (LLVM 15.0.6, 256 bits)`.
    pub renderer: String,
    /// `GL_VERSION`.
    pub version: String,
    // Kept alive with the context.
    _egl: egl::DynamicInstance<egl::EGL1_5>,
    _context: egl::Context,
}

/// Opens libEGL, the surfaceless display, and a 3.3 core context, and
/// makes it current on this thread.
fn open() -> Result<Gl, Unavailable> {
    let missing = |what: String| Unavailable(format!("no OpenGL here: {what}; {INSTALL}"));
    // `OPENGL_LIBEGL`: another libEGL than the system's (or, in the tests,
    // one that is not there, to see the refusal).
    let library = std::env::var_os("OPENGL_LIBEGL").unwrap_or_else(|| "libEGL.so.1".into());
    // SAFETY: loading libEGL runs its initialisers, which is what every
    // EGL program does; the instance keeps the library loaded.
    let egl = unsafe { egl::DynamicInstance::<egl::EGL1_5>::load_required_from_filename(&library) }
        .map_err(|e| {
            missing(format!(
                "{} with EGL 1.5 cannot be loaded ({e})",
                library.to_string_lossy()
            ))
        })?;
    let extensions = egl
        .query_string(None, egl::EXTENSIONS)
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    if !extensions.contains("EGL_MESA_platform_surfaceless") {
        return Err(missing(
            "EGL offers no surfaceless platform (EGL_MESA_platform_surfaceless)".to_string(),
        ));
    }
    // SAFETY: the surfaceless platform takes no native display.
    let display = unsafe {
        egl.get_platform_display(
            PLATFORM_SURFACELESS_MESA,
            egl::DEFAULT_DISPLAY,
            &[egl::ATTRIB_NONE],
        )
    }
    .map_err(|e| missing(format!("no surfaceless display ({e})")))?;
    egl.initialize(display)
        .map_err(|e| missing(format!("EGL cannot be initialised ({e})")))?;
    egl.bind_api(egl::OPENGL_API)
        .map_err(|e| missing(format!("EGL has no desktop OpenGL ({e})")))?;
    let config = egl
        .choose_first_config(
            display,
            &[
                egl::SURFACE_TYPE,
                egl::PBUFFER_BIT,
                egl::RENDERABLE_TYPE,
                egl::OPENGL_BIT,
                egl::NONE,
            ],
        )
        .ok()
        .flatten()
        .ok_or_else(|| missing("no EGL configuration renders OpenGL".to_string()))?;
    let attributes = [
        egl::CONTEXT_MAJOR_VERSION,
        3,
        egl::CONTEXT_MINOR_VERSION,
        3,
        egl::CONTEXT_OPENGL_PROFILE_MASK,
        egl::CONTEXT_OPENGL_CORE_PROFILE_BIT,
        egl::NONE,
    ];
    let context = egl
        .create_context(display, config, None, &attributes)
        .map_err(|e| missing(format!("no OpenGL 3.3 core context ({e})")))?;
    egl.make_current(display, None, None, Some(context))
        .map_err(|e| {
            missing(format!(
                "the context cannot be made current without a surface ({e})"
            ))
        })?;
    // SAFETY: the context is current on this thread, and the loader
    // returns its functions.
    let gl = unsafe {
        glow::Context::from_loader_function(|name| {
            egl.get_proc_address(name)
                .map_or(std::ptr::null(), |f| f as *const _)
        })
    };
    // SAFETY: plain queries on the current context.
    let (renderer, version) = unsafe {
        (
            gl.get_parameter_string(glow::RENDERER),
            gl.get_parameter_string(glow::VERSION),
        )
    };
    Ok(Gl {
        gl,
        renderer,
        version,
        _egl: egl,
        _context: context,
    })
}

type Job = Box<dyn FnOnce(&Result<Gl, Unavailable>) + Send>;

/// The GL thread's mailbox: started on first use, alive for the process.
fn mailbox() -> &'static Mutex<Sender<Job>> {
    static MAILBOX: OnceLock<Mutex<Sender<Job>>> = OnceLock::new();
    MAILBOX.get_or_init(|| {
        let (send, receive) = channel::<Job>();
        std::thread::Builder::new()
            .name("opengl".to_string())
            .spawn(move || {
                let gl = open();
                for job in receive {
                    job(&gl);
                }
            })
            .expect("a thread for the GL context");
        Mutex::new(send)
    })
}

/// Runs `f` with the process's GL context, on the thread where it is
/// current; the context is made on first use. `Err` where no OpenGL can
/// be had, saying what is missing and what to install.
pub fn with_gl<R: Send + 'static>(
    f: impl FnOnce(&Gl) -> R + Send + 'static,
) -> Result<R, Unavailable> {
    let (send, receive) = channel();
    let job: Job = Box::new(move |gl: &Result<Gl, Unavailable>| {
        let _ = send.send(gl.as_ref().map(f).map_err(Clone::clone));
    });
    mailbox()
        .lock()
        .map_err(|_| Unavailable("the GL thread stopped".to_string()))?
        .send(job)
        .map_err(|_| Unavailable("the GL thread stopped".to_string()))?;
    receive
        .recv()
        .map_err(|_| Unavailable("the GL thread stopped while drawing".to_string()))?
}

/// Whether this process can have OpenGL, and if not why.
pub fn available() -> Result<String, Unavailable> {
    with_gl(|gl| gl.renderer.clone())
}

/// `glGetError` until it is clean: the first error's name, if any.
pub fn error(gl: &glow::Context) -> Option<String> {
    // SAFETY: a query on the current context.
    let first = unsafe { gl.get_error() };
    // SAFETY: as above; errors queue up, drained here.
    while unsafe { gl.get_error() } != glow::NO_ERROR {}
    (first != glow::NO_ERROR).then(|| format!("GL error 0x{first:04X}"))
}
