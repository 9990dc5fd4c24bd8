//! A canonical scene drawn by OpenGL: the view prepared on the caller's
//! thread (its files read, its matrices set), then drawn on the GL thread
//! into a framebuffer object of the panel's size and read back.

use crate::context::{Gl, Unavailable, error, with_gl};
use crate::shaders::{self, Shader, Source};
use canvas::{BACKGROUND, Picture, Raster};
use glam::{Mat4, Vec3};
use glow::HasContext;
use scenes::{DrawError, Filter, Interpolation, Material, SceneRequest, Shade, View};

/// A mesh and its two matrices: positions, texture coordinates (or none),
/// triangles, `P` and the model-view matrix.
#[derive(Clone)]
struct Mesh {
    positions: Vec<Vec3>,
    tex_coords: Vec<glam::Vec2>,
    triangles: Vec<[u32; 3]>,
    projection: Mat4,
    model_view: Mat4,
    size: (u32, u32),
}

/// What the fragment shader reads.
#[derive(Clone)]
enum Fragment {
    /// The checkerboard of `checks` squares a side.
    Checker(u32),
    /// A 2D texture, nearest.
    Texture(Raster<[u8; 3]>),
    /// A 2D texture with its mipmap levels (8-bit), read through a filter.
    Filtered(Vec<Raster<[u8; 3]>>, Filter),
    /// `(u, v)` into 16 bits.
    Uv,
    /// The normal map: its texels, DirectX green, lit, the frame, checks.
    NormalMap {
        map: Raster<[u8; 3]>,
        directx: bool,
        lit: bool,
        frame: [Vec3; 3],
        checks: u32,
    },
    /// A cube map (its six faces, `Face::ALL`'s order, rows from the top)
    /// looked up with the object-space position.
    Skybox(Vec<image::RgbImage>),
    /// The cube map looked up with the mirror's bounce, or glass's `eta`.
    Mirror {
        faces: Vec<image::RgbImage>,
        normal: Vec3,
        eta: Option<f32>,
    },
}

/// A view ready to draw: its mesh, what its fragment shader reads, and
/// the shaders, if not the crate's own for it.
#[derive(Clone)]
pub struct Prepared {
    mesh: Mesh,
    fragment: Fragment,
    shaders: Option<(Shader, Shader)>,
    cube_filter: Filter,
}

impl Prepared {
    /// The same view drawn by `vertex` and `fragment` (a student's), which
    /// read the uniforms and attributes the crate's own shaders for it read.
    pub fn with_shaders(self, vertex: Shader, fragment: Shader) -> Prepared {
        Prepared {
            shaders: Some((vertex, fragment)),
            ..self
        }
    }

    /// The same view with its cube map read through `filter` (nearest,
    /// or bilinear across the faces' seams); a 2D texture keeps its own.
    pub fn with_cube_filter(self, filter: Filter) -> Prepared {
        Prepared {
            cube_filter: filter,
            ..self
        }
    }
}

fn mesh_of(scene: &scenes::Scene) -> Mesh {
    Mesh {
        positions: scene.positions.clone(),
        tex_coords: scene.tex_coords.clone(),
        triangles: scene
            .triangles
            .iter()
            .map(|t| t.map(|k| k as u32))
            .collect(),
        projection: scene.projection,
        model_view: scene.model_view,
        size: (scene.viewport.width, scene.viewport.height),
    }
}

fn faces(map: &cubemap::CubeMap) -> Vec<image::RgbImage> {
    cubemap::Face::ALL
        .iter()
        .map(|&f| map.face_image(f).clone())
        .collect()
}

/// `view` prepared: its textures read, as the CPU comparison reads them.
pub fn prepare(view: &View) -> Result<Prepared, DrawError> {
    let refused = |e: &dyn std::fmt::Display| DrawError::Refused(e.to_string());
    Ok(match &view.scene {
        SceneRequest::Quad(_) | SceneRequest::Floor(_) => {
            let scene = scenes::comparison::uv_scene(view)?;
            let material = match (&view.shade, &view.texture) {
                (Shade::Uv, _) => Fragment::Uv,
                (_, Some(path)) => Fragment::Texture(
                    canvas::read_texture(path, "texture").map_err(DrawError::Refused)?,
                ),
                _ => Fragment::Checker(scene.checks),
            };
            Prepared {
                mesh: mesh_of(&scene),
                fragment: material,
                shaders: None,
                cube_filter: Filter::Nearest,
            }
        }
        SceneRequest::Bumps(quad, path, convention) => {
            let map = normals::demo::map_for(quad, path.as_deref()).map_err(|e| refused(&e))?;
            let frame = normals::demo::quad_frame(quad);
            let lit = match view.shade {
                Shade::Lit => true,
                Shade::Normal => false,
                other => {
                    return Err(DrawError::Refused(format!(
                        "--shade {}: the GL bumps draw normal and lit",
                        other.name()
                    )));
                }
            };
            Prepared {
                mesh: mesh_of(&quad.scene()),
                fragment: Fragment::NormalMap {
                    map,
                    directx: *convention == scenes::Convention::Dx,
                    lit,
                    frame: [frame.t, frame.b, frame.n].map(|v| v.as_vec3()),
                    checks: quad.checks,
                },
                shaders: None,
                cube_filter: Filter::Nearest,
            }
        }
        SceneRequest::Skybox(sky, path) => {
            let map = cubemap::demo::map_for_exposed(path.as_deref(), view.exposure)
                .map_err(|e| refused(&e))?;
            let (corners, triangles) = cubemap::demo::cube();
            let viewport = scenes::Viewport {
                width: sky.width,
                height: sky.height,
            };
            Prepared {
                mesh: Mesh {
                    positions: corners.iter().map(|c| c.as_vec3()).collect(),
                    tex_coords: Vec::new(),
                    triangles: triangles.iter().map(|t| t.map(|k| k as u32)).collect(),
                    projection: scenes::perspective(sky.fov_deg, viewport.aspect()),
                    model_view: sky.view(),
                    size: (sky.width, sky.height),
                },
                fragment: Fragment::Skybox(faces(&map)),
                shaders: None,
                cube_filter: Filter::Nearest,
            }
        }
        SceneRequest::Mirror(quad, material, eta, path) => {
            let map = cubemap::demo::map_for_exposed(path.as_deref(), view.exposure)
                .map_err(|e| refused(&e))?;
            Prepared {
                mesh: mesh_of(&quad.scene()),
                fragment: Fragment::Mirror {
                    faces: faces(&map),
                    normal: reflection::demo::quad_normal(quad).as_vec3(),
                    eta: (*material == Material::Glass).then_some(*eta),
                },
                shaders: None,
                cube_filter: Filter::Nearest,
            }
        }
    })
}

/// The raw panel of `prepared`, its varyings qualified by
/// `interpolation`, drawn by GL; `Err` where GL cannot be had (or refuses
/// a shader).
pub fn panel(prepared: Prepared, interpolation: Interpolation) -> Result<Picture, DrawError> {
    with_gl(move |gl| draw(gl, &prepared, interpolation))
        .map_err(|Unavailable(why)| DrawError::Refused(why))?
        .map_err(DrawError::Refused)
}

/// A `quad` or `floor` view prepared with the checker shading read from
/// `mipmap` through `filter` (nearest: `SCENES.md`'s checkerboard itself).
pub fn prepare_filtered(
    view: &View,
    mipmap: &canvas::Mipmap,
    filter: Filter,
) -> Result<Prepared, DrawError> {
    let scene = scenes::comparison::uv_scene(view)?;
    // Nearest is `SCENES.md`'s checkerboard, as in the viewer: computed
    // from (u, v), not read from the texture (whose texels do not line up
    // with the squares).
    let fragment = match filter {
        Filter::Nearest => Fragment::Checker(scene.checks),
        _ => Fragment::Filtered(
            (0..mipmap.levels())
                .filter_map(|k| mipmap.level_rgb8(k))
                .collect(),
            filter,
        ),
    };
    Ok(Prepared {
        mesh: mesh_of(&scene),
        fragment,
        shaders: None,
        cube_filter: Filter::Nearest,
    })
}

/// [`prepare_filtered`]'s panel, drawn by GL (the viewer's filters, `F`).
pub fn filtered_panel(
    view: &View,
    interpolation: Interpolation,
    mipmap: &canvas::Mipmap,
    filter: Filter,
) -> Result<Picture, DrawError> {
    panel(prepare_filtered(view, mipmap, filter)?, interpolation)
}

/// [`filtered_panel`] drawn by the CPU pipeline: its texture coordinates
/// with their steps across each pixel's quad, read as the viewer reads
/// them ([`pipeline::live::Texture::shade`]).
pub fn cpu_filtered_panel(
    view: &View,
    interpolation: Interpolation,
    mipmap: &canvas::Mipmap,
    filter: Filter,
) -> Result<Picture, DrawError> {
    let scene = scenes::comparison::uv_scene(view)?;
    let steps = pipeline::demo::render_steps(&scene, interpolation)?;
    let texture = pipeline::live::Texture {
        nearest: pipeline::live::Nearest::Checks(scene.checks),
        mipmap,
    };
    Ok(Picture::from(&texture.shade(
        &steps,
        Shade::Checker,
        filter,
    )))
}

/// The name of the renderer, or why there is none.
pub fn renderer() -> Result<String, Unavailable> {
    crate::context::available()
}

fn shaders_of(fragment: &Fragment) -> (Source, Source) {
    match fragment {
        Fragment::Checker(_) => (shaders::UV_VERT, shaders::CHECKER_FRAG),
        Fragment::Texture(_) | Fragment::Filtered(..) => (shaders::UV_VERT, shaders::TEXTURE_FRAG),
        Fragment::Uv => (shaders::UV_VERT, shaders::UV_FRAG),
        Fragment::NormalMap { .. } => (shaders::UV_VERT, shaders::NORMAL_MAP_FRAG),
        Fragment::Skybox(_) => (shaders::POSITION_VERT, shaders::SKYBOX_FRAG),
        Fragment::Mirror { eta: None, .. } => (shaders::POSITION_VERT, shaders::MIRROR_FRAG),
        Fragment::Mirror { eta: Some(_), .. } => (shaders::POSITION_VERT, shaders::GLASS_FRAG),
    }
}

/// Draws on the GL thread: program, buffers, textures, framebuffer,
/// `glDrawElements`, `glReadPixels`; everything made is deleted again.
fn draw(gl: &Gl, prepared: &Prepared, interpolation: Interpolation) -> Result<Picture, String> {
    let gl = &gl.gl;
    // SAFETY: the GL thread's current context; every object is made here.
    unsafe {
        let resident = Resident::upload(gl, prepared, &[(interpolation, None)])?;
        resident.frame(gl);
        let picture = resident.read_back(gl);
        let failed = error(gl);
        resident.delete(gl);
        match failed {
            Some(e) => Err(format!("drawing failed: {e}")),
            None => Ok(picture),
        }
    }
}

/// A view's GL objects, made once and drawn as often as asked: a program
/// for each pass (its interpolation, its scissor rectangle), the vertex
/// and index buffers, the textures, and the framebuffer it draws into.
struct Resident {
    passes: Vec<(glow::Program, Option<[i32; 4]>)>,
    vao: glow::VertexArray,
    buffers: Vec<glow::Buffer>,
    textures: Vec<glow::Texture>,
    fbo: glow::Framebuffer,
    renderbuffers: [glow::Renderbuffer; 2],
    indices: i32,
    size: (u32, u32),
    sixteen: bool,
}

impl Resident {
    /// Compiles, uploads and binds everything `prepared` needs, one
    /// program per pass of `passes`: an interpolation and the scissor
    /// rectangle `[x, y, width, height]` it draws in (`None`: the whole).
    ///
    /// # Safety
    /// GL must be current on this thread.
    unsafe fn upload(
        gl: &glow::Context,
        prepared: &Prepared,
        passes: &[(Interpolation, Option<[i32; 4]>)],
    ) -> Result<Resident, String> {
        let (vertex_shader, fragment_shader) = match &prepared.shaders {
            Some((v, f)) => (v.clone(), f.clone()),
            None => {
                let (v, f) = shaders_of(&prepared.fragment);
                (Shader::from(v), Shader::from(f))
            }
        };
        let mut programs = Vec::new();
        for (interpolation, scissor) in passes {
            match shaders::program(gl, &vertex_shader, &fragment_shader, *interpolation) {
                Ok(p) => programs.push((p, *scissor)),
                Err(e) => {
                    // SAFETY: programs made above on this context.
                    unsafe { programs.into_iter().for_each(|(p, _)| gl.delete_program(p)) };
                    return Err(e);
                }
            }
        }
        let mesh = &prepared.mesh;
        let (width, height) = mesh.size;
        let sixteen = matches!(prepared.fragment, Fragment::Uv);
        // SAFETY: the caller's context; slices outlive the calls.
        unsafe {
            let fbo = gl.create_framebuffer()?;
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(fbo));
            let colour = gl.create_renderbuffer()?;
            gl.bind_renderbuffer(glow::RENDERBUFFER, Some(colour));
            let format = if sixteen { glow::RGBA16 } else { glow::RGBA8 };
            gl.renderbuffer_storage(glow::RENDERBUFFER, format, width as i32, height as i32);
            gl.framebuffer_renderbuffer(
                glow::FRAMEBUFFER,
                glow::COLOR_ATTACHMENT0,
                glow::RENDERBUFFER,
                Some(colour),
            );
            let depth = gl.create_renderbuffer()?;
            gl.bind_renderbuffer(glow::RENDERBUFFER, Some(depth));
            gl.renderbuffer_storage(
                glow::RENDERBUFFER,
                glow::DEPTH_COMPONENT24,
                width as i32,
                height as i32,
            );
            gl.framebuffer_renderbuffer(
                glow::FRAMEBUFFER,
                glow::DEPTH_ATTACHMENT,
                glow::RENDERBUFFER,
                Some(depth),
            );
            let complete =
                gl.check_framebuffer_status(glow::FRAMEBUFFER) == glow::FRAMEBUFFER_COMPLETE;

            gl.viewport(0, 0, width as i32, height as i32);
            gl.enable(glow::DEPTH_TEST);
            gl.depth_func(glow::LESS);
            gl.disable(glow::CULL_FACE);
            gl.disable(glow::BLEND);
            gl.disable(glow::DITHER);
            if sixteen {
                gl.clear_color(0.0, 0.0, 1.0, 1.0);
            } else {
                let [r, g, b] = BACKGROUND.map(|c| c as f32 / 255.0);
                gl.clear_color(r, g, b, 1.0);
            }
            gl.clear_depth_f64(1.0);

            let vao = gl.create_vertex_array()?;
            gl.bind_vertex_array(Some(vao));
            let mut buffers = Vec::new();
            let program = programs[0].0;
            let mut attribute = |name: &str, data: &[f32], size: i32| -> Result<(), String> {
                let Some(at) = gl.get_attrib_location(program, name) else {
                    return Ok(()); // not used by this program
                };
                let buffer = gl.create_buffer()?;
                gl.bind_buffer(glow::ARRAY_BUFFER, Some(buffer));
                gl.buffer_data_u8_slice(glow::ARRAY_BUFFER, bytes(data), glow::STATIC_DRAW);
                gl.enable_vertex_attrib_array(at);
                gl.vertex_attrib_pointer_f32(at, size, glow::FLOAT, false, 0, 0);
                buffers.push(buffer);
                Ok(())
            };
            let positions: Vec<f32> = mesh.positions.iter().flat_map(|p| p.to_array()).collect();
            attribute("aPosition", &positions, 3)?;
            if !mesh.tex_coords.is_empty() {
                let uv: Vec<f32> = mesh.tex_coords.iter().flat_map(|t| t.to_array()).collect();
                attribute("aTexCoord", &uv, 2)?;
            }
            let indices: Vec<u32> = mesh.triangles.iter().flatten().copied().collect();
            let elements = gl.create_buffer()?;
            gl.bind_buffer(glow::ELEMENT_ARRAY_BUFFER, Some(elements));
            gl.buffer_data_u8_slice(
                glow::ELEMENT_ARRAY_BUFFER,
                bytes_u32(&indices),
                glow::STATIC_DRAW,
            );
            buffers.push(elements);

            let textures = match &prepared.fragment {
                Fragment::Texture(texture) => vec![texture_2d(gl, texture)?],
                Fragment::Filtered(levels, filter) => vec![mipmapped(gl, levels, *filter)?],
                Fragment::NormalMap { map, .. } => vec![texture_2d(gl, map)?],
                Fragment::Skybox(faces) | Fragment::Mirror { faces, .. } => {
                    vec![cube_map(gl, faces, prepared.cube_filter)?]
                }
                Fragment::Checker(_) | Fragment::Uv => Vec::new(),
            };
            for &(program, _) in &programs {
                gl.use_program(Some(program));
                set_uniforms(gl, program, prepared);
            }
            let resident = Resident {
                passes: programs,
                vao,
                buffers,
                textures,
                fbo,
                renderbuffers: [colour, depth],
                indices: indices.len() as i32,
                size: (width, height),
                sixteen,
            };
            if !complete {
                resident.delete(gl);
                return Err(format!(
                    "the driver cannot render a {width} x {height} framebuffer"
                ));
            }
            Ok(resident)
        }
    }

    /// One frame: the buffers cleared, each pass drawn in its rectangle.
    ///
    /// # Safety
    /// GL must be current on this thread, where `self` was made.
    unsafe fn frame(&self, gl: &glow::Context) {
        // SAFETY: the caller's context and objects.
        unsafe {
            gl.disable(glow::SCISSOR_TEST);
            gl.clear(glow::COLOR_BUFFER_BIT | glow::DEPTH_BUFFER_BIT);
            for &(program, scissor) in &self.passes {
                match scissor {
                    Some([x, y, w, h]) => {
                        gl.enable(glow::SCISSOR_TEST);
                        gl.scissor(x, y, w, h);
                    }
                    None => gl.disable(glow::SCISSOR_TEST),
                }
                gl.use_program(Some(program));
                gl.draw_elements(glow::TRIANGLES, self.indices, glow::UNSIGNED_INT, 0);
            }
        }
    }

    /// The frame buffer's colours, row 0 at the bottom (`glReadPixels`).
    ///
    /// # Safety
    /// GL must be current on this thread, where `self` was made.
    unsafe fn read_back(&self, gl: &glow::Context) -> Picture {
        let (width, height) = self.size;
        // SAFETY: the caller's context; the slices hold what is read.
        unsafe {
            gl.pixel_store_i32(glow::PACK_ALIGNMENT, 1);
            if self.sixteen {
                let mut data = vec![0u16; (width * height * 4) as usize];
                gl.read_pixels(
                    0,
                    0,
                    width as i32,
                    height as i32,
                    glow::RGBA,
                    glow::UNSIGNED_SHORT,
                    glow::PixelPackData::Slice(Some(bytes_mut_u16(&mut data))),
                );
                let mut raster = Raster::new(width, height, [0u16; 3]);
                for (p, q) in raster.pixels_mut().iter_mut().zip(data.chunks_exact(4)) {
                    *p = [q[0], q[1], q[2]];
                }
                Picture::from(&raster)
            } else {
                let mut data = vec![0u8; (width * height * 4) as usize];
                gl.read_pixels(
                    0,
                    0,
                    width as i32,
                    height as i32,
                    glow::RGBA,
                    glow::UNSIGNED_BYTE,
                    glow::PixelPackData::Slice(Some(&mut data)),
                );
                let mut raster = Raster::new(width, height, [0u8; 3]);
                for (p, q) in raster.pixels_mut().iter_mut().zip(data.chunks_exact(4)) {
                    *p = [q[0], q[1], q[2]];
                }
                Picture::from(&raster)
            }
        }
    }

    /// Deletes every object `upload` made.
    ///
    /// # Safety
    /// GL must be current on this thread, where `self` was made.
    unsafe fn delete(self, gl: &glow::Context) {
        // SAFETY: the caller's context and objects.
        unsafe {
            for t in self.textures {
                gl.delete_texture(t);
            }
            for b in self.buffers {
                gl.delete_buffer(b);
            }
            gl.delete_vertex_array(self.vao);
            for (p, _) in self.passes {
                gl.delete_program(p);
            }
            gl.bind_framebuffer(glow::FRAMEBUFFER, None);
            gl.delete_framebuffer(self.fbo);
            for r in self.renderbuffers {
                gl.delete_renderbuffer(r);
            }
        }
    }
}

/// The uniforms `prepared`'s shaders read, set on `program` (in use).
///
/// # Safety
/// GL must be current on this thread, `program` in use.
unsafe fn set_uniforms(gl: &glow::Context, program: glow::Program, prepared: &Prepared) {
    let mesh = &prepared.mesh;
    // SAFETY: the caller's context and program.
    unsafe {
        let uniform = |name: &str| gl.get_uniform_location(program, name);
        gl.uniform_matrix_4_f32_slice(
            uniform("uProjection").as_ref(),
            false,
            &mesh.projection.to_cols_array(),
        );
        gl.uniform_matrix_4_f32_slice(
            uniform("uModelView").as_ref(),
            false,
            &mesh.model_view.to_cols_array(),
        );
        let vec3 = |name: &str, v: Vec3| gl.uniform_3_f32(uniform(name).as_ref(), v.x, v.y, v.z);
        match &prepared.fragment {
            Fragment::Checker(checks) => {
                gl.uniform_1_f32(uniform("uChecks").as_ref(), *checks as f32)
            }
            Fragment::Texture(_) | Fragment::Filtered(..) => {
                gl.uniform_1_i32(uniform("uTexture").as_ref(), 0)
            }
            Fragment::Uv => {}
            Fragment::NormalMap {
                directx,
                lit,
                frame,
                checks,
                ..
            } => {
                gl.uniform_1_i32(uniform("uNormalMap").as_ref(), 0);
                gl.uniform_1_i32(uniform("uDirectX").as_ref(), *directx as i32);
                gl.uniform_1_i32(uniform("uLit").as_ref(), *lit as i32);
                vec3("uT", frame[0]);
                vec3("uB", frame[1]);
                vec3("uN", frame[2]);
                vec3("uLight", normals::demo::LIGHT.normalize().as_vec3());
                gl.uniform_1_f32(uniform("uChecks").as_ref(), *checks as f32);
            }
            Fragment::Skybox(_) => {
                gl.uniform_1_i32(uniform("uEnvironment").as_ref(), 0);
                gl.uniform_1_i32(uniform("uEyeSpace").as_ref(), 0);
            }
            Fragment::Mirror { normal, eta, .. } => {
                gl.uniform_1_i32(uniform("uEnvironment").as_ref(), 0);
                gl.uniform_1_i32(uniform("uEyeSpace").as_ref(), 1);
                vec3("uNormal", *normal);
                if let Some(eta) = eta {
                    gl.uniform_1_f32(uniform("uEta").as_ref(), *eta);
                }
            }
        }
    }
}

/// How long each of `frames` frames of `prepared` takes on the GL thread
/// (after three unmeasured ones), its scene resident: the passes drawn,
/// then `glFinish`, and `glReadPixels` too when `read_back` (the frame in
/// memory, as the viewer needs it). `split`: the affine pass on the left
/// half and the correct one on the right, as the viewer's `b` draws them.
pub fn time_frames(
    prepared: Prepared,
    passes: Passes,
    frames: usize,
    read_back: bool,
) -> Result<Vec<std::time::Duration>, DrawError> {
    let run = move |gl: &Gl| -> Result<Vec<std::time::Duration>, String> {
        let gl = &gl.gl;
        let (w, h) = prepared.mesh.size;
        let half = (w / 2) as i32;
        let passes: Vec<(Interpolation, Option<[i32; 4]>)> = match passes {
            Passes::Whole(mode) => vec![(mode, None)],
            Passes::Split => vec![
                (Interpolation::NoPerspective, Some([0, 0, half, h as i32])),
                (
                    Interpolation::Smooth,
                    Some([half, 0, w as i32 - half, h as i32]),
                ),
            ],
        };
        // SAFETY: the GL thread's current context; every object made here.
        unsafe {
            let resident = Resident::upload(gl, &prepared, &passes)?;
            let mut times = Vec::with_capacity(frames);
            for k in 0..frames + 3 {
                let start = std::time::Instant::now();
                resident.frame(gl);
                if read_back {
                    std::hint::black_box(resident.read_back(gl));
                } else {
                    gl.finish();
                }
                if k >= 3 {
                    times.push(start.elapsed());
                }
            }
            let failed = error(gl);
            resident.delete(gl);
            match failed {
                Some(e) => Err(format!("drawing failed: {e}")),
                None => Ok(times),
            }
        }
    };
    with_gl(run)
        .map_err(|Unavailable(why)| DrawError::Refused(why))?
        .map_err(DrawError::Refused)
}

/// The passes of a frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Passes {
    /// One pass over the whole window.
    Whole(Interpolation),
    /// The split view: noperspective on the left half, smooth on the right.
    Split,
}

/// `texture`, row 0 first (the bottom row, as `SCENES.md` uploads 2D
/// textures), nearest, clamped to the edge, on unit 0.
///
/// # Safety
/// GL must be current on this thread.
unsafe fn texture_2d(
    gl: &glow::Context,
    texture: &Raster<[u8; 3]>,
) -> Result<glow::Texture, String> {
    // SAFETY: the caller's context; the slice outlives the upload.
    unsafe {
        let t = gl.create_texture()?;
        gl.active_texture(glow::TEXTURE0);
        gl.bind_texture(glow::TEXTURE_2D, Some(t));
        gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, 1);
        let data: Vec<u8> = texture.pixels().iter().flatten().copied().collect();
        gl.tex_image_2d(
            glow::TEXTURE_2D,
            0,
            glow::RGB8 as i32,
            texture.width() as i32,
            texture.height() as i32,
            0,
            glow::RGB,
            glow::UNSIGNED_BYTE,
            glow::PixelUnpackData::Slice(Some(&data)),
        );
        nearest_clamped(gl, glow::TEXTURE_2D);
        Ok(t)
    }
}

/// `levels` as one texture's mipmap, read through `filter`: `GL_NEAREST`,
/// `GL_LINEAR`, or `GL_LINEAR_MIPMAP_LINEAR` (magnified: `GL_LINEAR`).
///
/// # Safety
/// GL must be current on this thread.
unsafe fn mipmapped(
    gl: &glow::Context,
    levels: &[Raster<[u8; 3]>],
    filter: Filter,
) -> Result<glow::Texture, String> {
    // SAFETY: the caller's context; each level outlives its upload.
    unsafe {
        let t = gl.create_texture()?;
        gl.active_texture(glow::TEXTURE0);
        gl.bind_texture(glow::TEXTURE_2D, Some(t));
        gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, 1);
        for (k, level) in levels.iter().enumerate() {
            let data: Vec<u8> = level.pixels().iter().flatten().copied().collect();
            gl.tex_image_2d(
                glow::TEXTURE_2D,
                k as i32,
                glow::RGB8 as i32,
                level.width() as i32,
                level.height() as i32,
                0,
                glow::RGB,
                glow::UNSIGNED_BYTE,
                glow::PixelUnpackData::Slice(Some(&data)),
            );
        }
        nearest_clamped(gl, glow::TEXTURE_2D);
        let (min, mag) = match filter {
            Filter::Nearest => (glow::NEAREST, glow::NEAREST),
            Filter::Bilinear => (glow::LINEAR, glow::LINEAR),
            Filter::Mipmapped => (glow::LINEAR_MIPMAP_LINEAR, glow::LINEAR),
        };
        gl.tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_MIN_FILTER, min as i32);
        gl.tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_MAG_FILTER, mag as i32);
        gl.tex_parameter_i32(
            glow::TEXTURE_2D,
            glow::TEXTURE_MAX_LEVEL,
            levels.len() as i32 - 1,
        );
        Ok(t)
    }
}

/// The six faces, each uploaded top row first (`SCENES.md`), nearest.
///
/// # Safety
/// GL must be current on this thread.
unsafe fn cube_map(
    gl: &glow::Context,
    faces: &[image::RgbImage],
    filter: Filter,
) -> Result<glow::Texture, String> {
    // SAFETY: the caller's context; each face outlives its upload.
    unsafe {
        let t = gl.create_texture()?;
        gl.active_texture(glow::TEXTURE0);
        gl.bind_texture(glow::TEXTURE_CUBE_MAP, Some(t));
        gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, 1);
        for (k, face) in faces.iter().enumerate() {
            gl.tex_image_2d(
                glow::TEXTURE_CUBE_MAP_POSITIVE_X + k as u32,
                0,
                glow::RGB8 as i32,
                face.width() as i32,
                face.height() as i32,
                0,
                glow::RGB,
                glow::UNSIGNED_BYTE,
                glow::PixelUnpackData::Slice(Some(face.as_raw())),
            );
        }
        nearest_clamped(gl, glow::TEXTURE_CUBE_MAP);
        if filter != Filter::Nearest {
            // Bilinear across the faces' edges too, as the CPU's is.
            gl.enable(glow::TEXTURE_CUBE_MAP_SEAMLESS);
            gl.tex_parameter_i32(
                glow::TEXTURE_CUBE_MAP,
                glow::TEXTURE_MIN_FILTER,
                glow::LINEAR as i32,
            );
            gl.tex_parameter_i32(
                glow::TEXTURE_CUBE_MAP,
                glow::TEXTURE_MAG_FILTER,
                glow::LINEAR as i32,
            );
        }
        Ok(t)
    }
}

/// # Safety
/// GL must be current on this thread, `target` bound.
unsafe fn nearest_clamped(gl: &glow::Context, target: u32) {
    // SAFETY: the caller's context and binding.
    unsafe {
        gl.tex_parameter_i32(target, glow::TEXTURE_MIN_FILTER, glow::NEAREST as i32);
        gl.tex_parameter_i32(target, glow::TEXTURE_MAG_FILTER, glow::NEAREST as i32);
        gl.tex_parameter_i32(target, glow::TEXTURE_WRAP_S, glow::CLAMP_TO_EDGE as i32);
        gl.tex_parameter_i32(target, glow::TEXTURE_WRAP_T, glow::CLAMP_TO_EDGE as i32);
        gl.tex_parameter_i32(target, glow::TEXTURE_WRAP_R, glow::CLAMP_TO_EDGE as i32);
        gl.tex_parameter_i32(target, glow::TEXTURE_MAX_LEVEL, 0);
    }
}

fn bytes(data: &[f32]) -> &[u8] {
    // SAFETY: f32 has no padding and any bytes are valid u8.
    unsafe { std::slice::from_raw_parts(data.as_ptr().cast(), std::mem::size_of_val(data)) }
}

fn bytes_u32(data: &[u32]) -> &[u8] {
    // SAFETY: as above.
    unsafe { std::slice::from_raw_parts(data.as_ptr().cast(), std::mem::size_of_val(data)) }
}

fn bytes_mut_u16(data: &mut [u16]) -> &mut [u8] {
    // SAFETY: u16 has no padding, and any bytes written are a valid u16.
    unsafe { std::slice::from_raw_parts_mut(data.as_mut_ptr().cast(), std::mem::size_of_val(data)) }
}
