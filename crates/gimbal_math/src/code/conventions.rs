//! What each library takes and stores, in one table: each snippet opens
//! with its library's row as comments ([`super::Fact`]), and the guide's
//! table ("Your code and Gimbal") is [`markdown_table`].

use super::Library;

/// One library's conventions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Conventions {
    /// The library, as people name it.
    pub title: &'static str,
    /// The language.
    pub language: &'static str,
    /// How its matrices are stored, and how its constructor reads numbers.
    pub matrices: &'static str,
    /// Its quaternions' component order, constructor and storage.
    pub quaternions: &'static str,
    /// Degrees or radians.
    pub angles: &'static str,
    /// Its frame (for an engine) or none (a library).
    pub frame: &'static str,
}

const GLM: Conventions = Conventions {
    title: "glm",
    language: "C++",
    matrices: "column-major: mat3(...) takes the columns, m[c][r] is row r of column c",
    quaternions: "glm::dquat(w, x, y, z) takes w first, but stores x, y, z, w (q[0] is x)",
    angles: "radians (glm::radians converts); dquat and dmat3 are double, quat and mat3 float",
    frame: NONE,
};

const EIGEN: Conventions = Conventions {
    title: "Eigen",
    language: "C++",
    matrices: "stored column-major, but m << ... fills them row by row",
    quaternions: "Quaterniond(w, x, y, z) takes w first; q.coeffs() is x, y, z, w",
    angles: "radians",
    frame: NONE,
};

const THREE: Conventions = Conventions {
    title: "three.js",
    language: "JavaScript",
    matrices: "m.elements is column-major, but set(...) takes the rows",
    quaternions: "Quaternion(x, y, z, w) and toArray() are scalar last",
    angles: "radians (THREE.MathUtils.degToRad converts); Euler order 'XYZ' is intrinsic: R = Rx Ry Rz",
    frame: "right-handed, y up (as glTF)",
};

const GL_MATRIX: Conventions = Conventions {
    title: "gl-matrix",
    language: "JavaScript",
    matrices: "column-major: mat3.fromValues(...) takes the columns; Float32Array (7 digits) unless setMatrixArrayType(Array)",
    quaternions: "[x, y, z, w]: scalar last",
    angles: "radians, but quat.fromEuler takes degrees",
    frame: NONE,
};

const UNITY: Conventions = Conventions {
    title: "Unity",
    language: "C#",
    matrices: "column-major: Matrix4x4(c0, c1, c2, c3) takes the columns; float (7 digits)",
    quaternions: "Quaternion(x, y, z, w): scalar last; float",
    angles: "degrees (Quaternion.Euler, Quaternion.AngleAxis)",
    frame: "left-handed, y up: a positive angle turns clockwise seen from the axis' tip",
};

const BLENDER: Conventions = Conventions {
    title: "Blender (mathutils)",
    language: "Python",
    matrices: "Matrix(...) takes the rows, and m[i] is row i; float (7 digits)",
    quaternions: "Quaternion((w, x, y, z)) takes w first",
    angles: "radians (math.radians converts); Euler orders are extrinsic: 'XYZ' turns about x first",
    frame: "right-handed, z up, as Gimbal",
};

const GLSL: Conventions = Conventions {
    title: "GLSL",
    language: "GLSL",
    matrices: "column-major: mat3(...) takes the columns, R[c] is column c; float (7 digits)",
    quaternions: "no quaternion type (a vec4, in an order of your own)",
    angles: "radians",
    frame: NONE,
};

const WGSL: Conventions = Conventions {
    title: "WGSL",
    language: "WGSL",
    matrices: "column-major: mat3x3<f32>(...) takes the columns, R[c] is column c; f32 (7 digits)",
    quaternions: "no quaternion type (a vec4<f32>, in an order of your own)",
    angles: "radians",
    frame: NONE,
};

const NUMPY: Conventions = Conventions {
    title: "numpy",
    language: "Python",
    matrices: "np.array([[...], ...]) is row by row (C order): r[i, j] is row i, column j",
    quaternions: "no rotation types: the rotation as its matrix",
    angles: "radians (np.deg2rad converts)",
    frame: NONE,
};

const SCIPY: Conventions = Conventions {
    title: "scipy",
    language: "Python",
    matrices: "from_matrix and as_matrix are row by row",
    quaternions: "from_quat and as_quat are x, y, z, w: scalar last",
    angles: "radians, or degrees=True; from_euler('XYZ') is intrinsic, 'xyz' extrinsic",
    frame: NONE,
};

const GLAM: Conventions = Conventions {
    title: "glam",
    language: "Rust",
    matrices: "column-major: from_cols_array takes the columns",
    quaternions: "DQuat::from_xyzw(x, y, z, w): scalar last",
    angles: "radians (f64::to_radians converts); EulerRot::XYZ is intrinsic, XYZEx extrinsic",
    frame: NONE,
};

const NALGEBRA: Conventions = Conventions {
    title: "nalgebra",
    language: "Rust",
    matrices: "stored column-major, but Matrix3::new(...) takes the rows",
    quaternions: "Quaternion::new(w, x, y, z) takes w first; q.coords is x, y, z, w",
    angles: "radians",
    frame: NONE,
};

/// A library's frame when it has none: it is the program's.
pub(crate) const NONE: &str = "none of its own";

/// `library`'s conventions.
#[must_use]
pub fn of(library: Library) -> &'static Conventions {
    match library {
        Library::Glm => &GLM,
        Library::Eigen => &EIGEN,
        Library::Three => &THREE,
        Library::GlMatrix => &GL_MATRIX,
        Library::Unity => &UNITY,
        Library::Blender => &BLENDER,
        Library::Glsl => &GLSL,
        Library::Wgsl => &WGSL,
        Library::Numpy => &NUMPY,
        Library::Scipy => &SCIPY,
        Library::Glam => &GLAM,
        Library::Nalgebra => &NALGEBRA,
    }
}

/// The table of every library's conventions, in Markdown, as the guide
/// shows it (`gimbal code --conventions` prints it).
#[must_use]
pub fn markdown_table() -> String {
    let mut table = String::from(
        "| library | `--for` | matrices | quaternions | angles | frame |\n|---|---|---|---|---|---|\n",
    );
    for library in Library::ALL {
        let c = of(library);
        table.push_str(&format!(
            "| {} ({}) | `{}` | {} | {} | {} | {} |\n",
            c.title,
            c.language,
            library.name(),
            c.matrices,
            c.quaternions,
            c.angles,
            c.frame
        ));
    }
    table
}
