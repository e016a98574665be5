//! A rotation as code for the libraries students write it in: glm, Eigen,
//! three.js, gl-matrix, Unity, Blender's `mathutils`, GLSL, WGSL, numpy,
//! scipy, glam and nalgebra.
//!
//! A [`snippet`] builds the rotation from the representation the
//! student is looking at, in the library's own API where it has one, and
//! says in comments what trips people up there (storage order, quaternion
//! order, degrees or radians, the frame: [`conventions`]). A
//! [`program`] wraps it so that it prints what the library then
//! holds: its 3 × 3 matrix row by row, then its quaternion as `w x y z`,
//! 17 significant digits, read back from the library's own objects.
//!
//! Numbers carry every digit (the shortest text that reads back as the same
//! `f64`), so a double-precision library rebuilds the rotation shown to
//! the last bit of its arithmetic.

pub mod compare;
pub mod conventions;
mod eigen;
mod fact;
mod frame;
mod gl_matrix;
mod glam;
mod glm;
mod literal;
mod mathutils;
mod nalgebra;
mod numpy;
pub mod read;
mod scipy;
mod shader;
mod three;
mod tokens;
mod unity;

pub use fact::{Fact, Words, axes as fact_axes, english};
pub use frame::CodeFrame;

use crate::export::Representation;
use crate::rotation::Rotation;
use crate::spec::RotationSpec;

/// A library a snippet is written for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Library {
    /// glm (C++, OpenGL Mathematics).
    Glm,
    /// Eigen (C++), its Geometry module.
    Eigen,
    /// three.js (JavaScript).
    Three,
    /// gl-matrix (JavaScript).
    GlMatrix,
    /// Unity (C#): left-handed, y up.
    Unity,
    /// Blender's `mathutils` (Python).
    Blender,
    /// A GLSL `mat3` constant.
    Glsl,
    /// A WGSL `mat3x3<f32>` constant.
    Wgsl,
    /// numpy (Python): a matrix.
    Numpy,
    /// scipy's `Rotation` (Python).
    Scipy,
    /// glam (Rust), its `f64` types.
    Glam,
    /// nalgebra (Rust).
    Nalgebra,
}

impl Library {
    /// Every library, in the order the copy menu lists them.
    pub const ALL: [Self; 12] = [
        Self::Glm,
        Self::Eigen,
        Self::Three,
        Self::GlMatrix,
        Self::Unity,
        Self::Blender,
        Self::Glsl,
        Self::Wgsl,
        Self::Numpy,
        Self::Scipy,
        Self::Glam,
        Self::Nalgebra,
    ];

    /// The name the command line takes (`--for NAME`).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Glm => "glm",
            Self::Eigen => "eigen",
            Self::Three => "three",
            Self::GlMatrix => "gl-matrix",
            Self::Unity => "unity",
            Self::Blender => "blender",
            Self::Glsl => "glsl",
            Self::Wgsl => "wgsl",
            Self::Numpy => "numpy",
            Self::Scipy => "scipy",
            Self::Glam => "glam",
            Self::Nalgebra => "nalgebra",
        }
    }

    /// The name people write: "three.js", "Blender (mathutils)".
    #[must_use]
    pub fn title(self) -> &'static str {
        conventions::of(self).title
    }

    /// The library named `name` (as [`Library::name`] writes it; case and
    /// `threejs`, `three.js`, `mathutils`, `glmatrix` are accepted too).
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        let name = name.trim().to_ascii_lowercase();
        let alias = match name.as_str() {
            "three.js" | "threejs" => "three",
            "glmatrix" | "gl_matrix" => "gl-matrix",
            "mathutils" => "blender",
            other => other,
        };
        Self::ALL.into_iter().find(|lib| lib.name() == alias)
    }

    /// Whether the library's frame is its own, whatever the reader asks
    /// (Unity's left-handed y-up, Blender's z-up): `--frame` is for the others.
    #[must_use]
    pub fn frame_is_fixed(self) -> bool {
        matches!(self, Self::Unity | Self::Blender)
    }
}

/// Why no snippet was written.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CodeError {
    /// `--frame` for a library whose frame is its own.
    FixedFrame(Library),
}

impl std::fmt::Display for CodeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::FixedFrame(Library::Unity) => write!(
                f,
                "Unity's frame is its own (left-handed, y up): the snippet always converts to it, so --frame does not apply"
            ),
            Self::FixedFrame(library) => write!(
                f,
                "{} is z up like Gimbal: its snippet needs no conversion, so --frame does not apply",
                library.title()
            ),
        }
    }
}

impl std::error::Error for CodeError {}

/// What a snippet is written from: the rotation in the library's frame,
/// the representation to write, and the frame's note.
pub(crate) struct Source {
    /// The rotation, in the library's frame.
    pub rotation: Rotation,
    /// The representation the student is looking at.
    pub representation: Representation,
    /// The comment on the frame (none in Gimbal's own).
    pub frame_note: Option<Fact>,
    /// How the comments are said.
    pub words: Words,
    /// The spec as the student typed it, where no frame changed its
    /// numbers: its angles are written as typed (30, not 29.999999999999996).
    pub typed: Option<RotationSpec>,
}

impl Source {
    /// The angles in `sequence`, degrees: as typed, if they were.
    pub fn euler_degrees(&self, sequence: crate::euler::EulerSequence) -> [f64; 3] {
        match self.typed {
            Some(RotationSpec::Euler {
                sequence: typed,
                angles_deg,
            }) if typed == sequence => angles_deg,
            _ => self
                .rotation
                .euler(sequence)
                .angles_rad
                .map(f64::to_degrees),
        }
    }

    /// [`Self::axis_degrees`], for a snippet of the axis and angle or of
    /// the rotation vector; for the latter, the fact that it is written as
    /// its angle about its unit axis goes into `facts`.
    pub fn axis_angle_written(&self, facts: &mut Vec<Fact>) -> (::glam::DVec3, f64) {
        if self.representation == Representation::RotationVector {
            facts.push(Fact::RotationVector {
                vector: self.rotation.rotvec().to_array(),
                angle_rad: self.rotation.axis_angle().angle_rad,
            });
        }
        self.axis_degrees()
    }

    /// The unit axis and the angle in degrees: the angle as typed, if it was.
    pub fn axis_degrees(&self) -> (::glam::DVec3, f64) {
        if let Some(RotationSpec::AxisAngle { axis, angle_deg }) = self.typed
            && let Some(axis) = axis.try_normalize()
        {
            return (axis, angle_deg);
        }
        let aa = self.rotation.axis_angle();
        (aa.axis, aa.angle_rad.to_degrees())
    }
}

/// A snippet: its code, and the variable it leaves and what it holds.
pub(crate) struct Snippet {
    /// The lines, comments included.
    pub code: String,
    /// What the last variable holds.
    pub holds: Holds,
}

/// What a snippet's variable holds, for the program that prints it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Holds {
    /// A quaternion, `q`.
    Quat,
    /// A 3 × 3 matrix, `r`.
    Mat3,
    /// A 4 × 4 matrix, `m`.
    Mat4,
    /// The library's Euler object, `e` (three.js, mathutils).
    Euler,
}

fn source(
    library: Library,
    rotation: &Rotation,
    representation: Representation,
    frame: CodeFrame,
    typed: Option<&RotationSpec>,
    words: Words,
) -> Result<Source, CodeError> {
    if library.frame_is_fixed() && frame != CodeFrame::ZUp {
        return Err(CodeError::FixedFrame(library));
    }
    let target = if library == Library::Unity {
        frame::Target::Unity
    } else {
        frame::Target::Reader(frame)
    };
    Ok(Source {
        rotation: target.rotation(rotation),
        representation,
        // three.js scenes are y up, so its z-up snippet says what it holds.
        frame_note: target
            .note()
            .or((library == Library::Three).then_some(Fact::ZUpForYUp)),
        words,
        typed: typed.copied().filter(|_| target.note().is_none()),
    })
}

fn write(library: Library, source: &Source) -> Snippet {
    match library {
        Library::Glm => glm::snippet(source),
        Library::Eigen => eigen::snippet(source),
        Library::Three => three::snippet(source),
        Library::GlMatrix => gl_matrix::snippet(source),
        Library::Unity => unity::snippet(source),
        Library::Blender => mathutils::snippet(source),
        Library::Glsl => shader::glsl(source),
        Library::Wgsl => shader::wgsl(source),
        Library::Numpy => numpy::snippet(source),
        Library::Scipy => scipy::snippet(source),
        Library::Glam => glam::snippet(source),
        Library::Nalgebra => nalgebra::snippet(source),
    }
}

/// Code for `library` that builds `rotation` from `representation`, in
/// `frame` (Gimbal's z-up, or converted to y-up; Unity's and Blender's
/// frames are their own, and take only [`CodeFrame::ZUp`]).
///
/// ```
/// # use gimbal_math::code::{snippet, CodeFrame, Library};
/// # use gimbal_math::export::Representation;
/// # use gimbal_math::rotation::Rotation;
/// let code = snippet(Library::Eigen, &Rotation::IDENTITY, Representation::Quaternion, CodeFrame::ZUp).unwrap();
/// assert!(code.contains("Eigen::Quaterniond q(1.0, 0.0, 0.0, 0.0);"));
/// ```
///
/// # Errors
/// [`CodeError::FixedFrame`]: a y-up frame asked of Unity or Blender.
pub fn snippet(
    library: Library,
    rotation: &Rotation,
    representation: Representation,
    frame: CodeFrame,
) -> Result<String, CodeError> {
    snippet_in(library, rotation, representation, frame, english)
}

/// As [`snippet`], its comments said by `words` (the app's language).
///
/// # Errors
/// As [`snippet`].
pub fn snippet_in(
    library: Library,
    rotation: &Rotation,
    representation: Representation,
    frame: CodeFrame,
    words: Words,
) -> Result<String, CodeError> {
    let source = source(library, rotation, representation, frame, None, words)?;
    Ok(write(library, &source).code)
}

/// A whole program for `library`: the [`snippet`], then what the library
/// holds printed, its 3 × 3 matrix row by row (three lines of three
/// numbers) and its quaternion as `w x y z`; for GLSL and WGSL a shader
/// that uses the constant and compiles.
///
/// # Errors
/// As [`snippet`].
pub fn program(
    library: Library,
    rotation: &Rotation,
    representation: Representation,
    frame: CodeFrame,
) -> Result<String, CodeError> {
    let source = source(library, rotation, representation, frame, None, english)?;
    Ok(program_of(library, &source))
}

/// The rotation `spec` as code for `library`, in the representation it is
/// written in and with its angles as typed (where no frame changes them).
///
/// ```
/// # use gimbal_math::code::{typed_snippet, CodeFrame, Library};
/// let spec = "euler:ZYX:30,45,20".parse().unwrap();
/// let code = typed_snippet(Library::Scipy, &spec, CodeFrame::ZUp).unwrap();
/// assert!(code.contains("R.from_euler('ZYX', [30.0, 45.0, 20.0], degrees=True)"));
/// ```
///
/// # Errors
/// A spec that is no rotation (its message), or as [`snippet`].
pub fn typed_snippet(
    library: Library,
    spec: &RotationSpec,
    frame: CodeFrame,
) -> Result<String, String> {
    typed_snippet_in(library, spec, frame, english)
}

/// As [`typed_snippet`], its comments said by `words` (the app's language).
///
/// # Errors
/// As [`typed_snippet`].
pub fn typed_snippet_in(
    library: Library,
    spec: &RotationSpec,
    frame: CodeFrame,
    words: Words,
) -> Result<String, String> {
    let source = typed_source(library, spec, frame, words)?;
    Ok(write(library, &source).code)
}

/// As [`typed_snippet`], the whole [`program`].
///
/// # Errors
/// As [`typed_snippet`].
pub fn typed_program(
    library: Library,
    spec: &RotationSpec,
    frame: CodeFrame,
) -> Result<String, String> {
    let source = typed_source(library, spec, frame, english)?;
    Ok(program_of(library, &source))
}

fn typed_source(
    library: Library,
    spec: &RotationSpec,
    frame: CodeFrame,
    words: Words,
) -> Result<Source, String> {
    let (rotation, _) = spec.rotation().map_err(|e| e.to_string())?;
    source(
        library,
        &rotation,
        spec.representation(),
        frame,
        Some(spec),
        words,
    )
    .map_err(|e| e.to_string())
}

fn program_of(library: Library, source: &Source) -> String {
    let snippet = write(library, source);
    match library {
        Library::Glm => glm::program(&snippet),
        Library::Eigen => eigen::program(&snippet),
        Library::Three => three::program(&snippet),
        Library::GlMatrix => gl_matrix::program(&snippet),
        Library::Unity => unity::program(&snippet),
        Library::Blender => mathutils::program(&snippet),
        Library::Glsl => shader::glsl_program(&snippet),
        Library::Wgsl => shader::wgsl_program(&snippet),
        Library::Numpy => numpy::program(&snippet),
        Library::Scipy => scipy::program(&snippet),
        Library::Glam => glam::program(&snippet),
        Library::Nalgebra => nalgebra::program(&snippet),
    }
}

/// `lines` with `prefix` before each non-empty one.
pub(crate) fn indent(lines: &str, prefix: &str) -> String {
    lines
        .lines()
        .map(|line| {
            if line.is_empty() {
                String::new()
            } else {
                format!("{prefix}{line}")
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The comment lines of a snippet, each behind `marker` (`//` or `#`):
/// the library's [`conventions`], then `extra`, then the frame's note,
/// each said by the source's words.
pub(crate) fn comments(marker: &str, library: Library, extra: &[Fact], source: &Source) -> String {
    let mut facts = vec![
        Fact::Matrices(library),
        Fact::Quaternions(library),
        Fact::Angles(library),
    ];
    if conventions::of(library).frame != conventions::NONE {
        facts.push(Fact::Frame(library));
    }
    facts
        .iter()
        .chain(extra)
        .chain(&source.frame_note)
        .map(source.words)
        .flat_map(|text| {
            text.lines()
                .map(|line| format!("{marker} {line}\n"))
                .collect::<Vec<_>>()
        })
        .collect()
}

/// Euler angles as a product of turns about the body's axes, applied
/// left to right as written: `R = R_a(θ₁) R_b(θ₂) R_c(θ₃)`. An extrinsic
/// sequence is the intrinsic one with the axes and angles reversed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct IntrinsicTurns {
    /// The axes, left to right.
    pub axes: [crate::euler::Axis; 3],
    /// The angles in degrees, left to right.
    pub degrees: [f64; 3],
}

impl IntrinsicTurns {
    /// The source's angles in `sequence`, as intrinsic turns.
    pub fn of(source: &Source, sequence: crate::euler::EulerSequence) -> Self {
        let degrees = source.euler_degrees(sequence);
        let axes = sequence.axes();
        match sequence.frame() {
            crate::euler::Frame::Intrinsic => Self { axes, degrees },
            crate::euler::Frame::Extrinsic => Self {
                axes: [axes[2], axes[1], axes[0]],
                degrees: [degrees[2], degrees[1], degrees[0]],
            },
        }
    }

    /// The facts of a snippet that multiplies the turns out: the order, and
    /// how an extrinsic `sequence` became it.
    pub fn product_facts(&self, sequence: crate::euler::EulerSequence) -> Vec<Fact> {
        let mut facts = vec![Fact::Turns {
            order: self.order(),
        }];
        facts.extend(reversed_note(sequence));
        facts
    }

    /// The axes as uppercase letters, left to right: `"ZYX"`.
    pub fn order(&self) -> String {
        self.axes
            .iter()
            .map(|a| a.name())
            .collect::<String>()
            .to_ascii_uppercase()
    }

    /// For three different axes, the angle about x, about y and about z
    /// (three.js's and Blender's `Euler` take them so); none for a proper
    /// sequence such as ZXZ.
    pub fn by_axis(&self) -> Option<[f64; 3]> {
        let mut by_axis = [None; 3];
        for (axis, degrees) in self.axes.iter().zip(self.degrees) {
            by_axis[axis.index()] = Some(degrees);
        }
        Some([by_axis[0]?, by_axis[1]?, by_axis[2]?])
    }
}

/// The fact of a library without proper Euler orders (ZXZ…), whose
/// snippet is a quaternion instead.
pub(crate) fn no_proper_orders(library: Library, sequence: crate::euler::EulerSequence) -> Fact {
    Fact::NoProperOrders {
        library,
        sequence: sequence.name(),
    }
}

/// How an extrinsic sequence was written, if it was.
pub(crate) fn reversed_note(sequence: crate::euler::EulerSequence) -> Option<Fact> {
    (sequence.frame() == crate::euler::Frame::Extrinsic).then(|| Fact::Reversed {
        extrinsic: sequence.name(),
        intrinsic: sequence
            .axes()
            .iter()
            .rev()
            .map(|a| a.name())
            .collect::<String>()
            .to_ascii_uppercase(),
    })
}
