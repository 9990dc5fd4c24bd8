//! The six faces of a cube map.

/// A face of the cube, named by the axis it is perpendicular to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Face {
    /// `+x`, file `px.png`.
    PosX,
    /// `-x`, file `nx.png`.
    NegX,
    /// `+y`, file `py.png`.
    PosY,
    /// `-y`, file `ny.png`.
    NegY,
    /// `+z`, file `pz.png`.
    PosZ,
    /// `-z`, file `nz.png`.
    NegZ,
}

impl Face {
    /// All six, in OpenGL's order (`GL_TEXTURE_CUBE_MAP_POSITIVE_X` + k).
    pub const ALL: [Face; 6] = [
        Face::PosX,
        Face::NegX,
        Face::PosY,
        Face::NegY,
        Face::PosZ,
        Face::NegZ,
    ];

    /// Its place in [`Face::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }

    /// The file name of `SCENES.md`: `px.png`, `nx.png`, ...
    pub fn file_name(self) -> &'static str {
        ["px.png", "nx.png", "py.png", "ny.png", "pz.png", "nz.png"][self.index()]
    }

    /// The label drawn on the procedural cube map: `+X`, `-X`, ...
    pub fn label(self) -> &'static str {
        ["+X", "-X", "+Y", "-Y", "+Z", "-Z"][self.index()]
    }
}
