//! A view prepared on the caller's thread: its mesh and matrices, its
//! textures read (as the CPU comparison reads them), and which of the
//! lecture's shaders draw it.

use crate::shaders::{self, Shader, Source};
use canvas::Raster;
use glam::{Mat4, Vec3};
use scenes::{DrawError, Filter, Material, SceneRequest, Shade, View};

/// A mesh and its two matrices: positions, texture coordinates (or none),
/// triangles, `P` and the model-view matrix.
#[derive(Clone)]
pub(crate) struct Mesh {
    pub(crate) positions: Vec<Vec3>,
    pub(crate) tex_coords: Vec<glam::Vec2>,
    pub(crate) triangles: Vec<[u32; 3]>,
    pub(crate) projection: Mat4,
    pub(crate) model_view: Mat4,
    pub(crate) size: (u32, u32),
}

/// What the fragment shader reads.
#[derive(Clone)]
pub(crate) enum Fragment {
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
    pub(crate) mesh: Mesh,
    pub(crate) fragment: Fragment,
    pub(crate) shaders: Option<(Shader, Shader)>,
    pub(crate) cube_filter: Filter,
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

pub(crate) fn mesh_of(scene: &scenes::Scene) -> Mesh {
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

pub(crate) fn shaders_of(fragment: &Fragment) -> (Source, Source) {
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
