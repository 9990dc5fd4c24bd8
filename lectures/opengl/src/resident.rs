//! A prepared view's GL objects on the GL thread: made once (programs,
//! buffers, textures, framebuffer), drawn as often as asked, read back,
//! deleted.

use crate::prepare::{Fragment, Prepared, shaders_of};
use crate::shaders::{self, Shader};
use crate::textures::{cube_map, mipmapped, texture_2d};
use canvas::{BACKGROUND, Picture, Raster};
use glam::Vec3;
use glow::HasContext;
use scenes::Interpolation;

/// A view's GL objects, made once and drawn as often as asked: a program
/// for each pass (its interpolation, its scissor rectangle), the vertex
/// and index buffers, the textures, and the framebuffer it draws into.
pub(crate) struct Resident {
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
    pub(crate) unsafe fn upload(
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
    pub(crate) unsafe fn frame(&self, gl: &glow::Context) {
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
    pub(crate) unsafe fn read_back(&self, gl: &glow::Context) -> Picture {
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
    pub(crate) unsafe fn delete(self, gl: &glow::Context) {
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
