//! The errors of the text format: typed, and worded for a student.

use super::numbers::ROTATION_KINDS;
use crate::euler::EulerSequenceError;
use crate::matrix_check::MatrixError;
use crate::rotation::QuatError;
use std::fmt;

/// Why numbers that parsed make no rotation: typed, so that a UI can word
/// it in its own language.
#[derive(Clone, Debug, PartialEq)]
pub enum RotationProblem {
    /// A zero or non-finite quaternion (or rotation vector, Euler angles).
    Quat(QuatError),
    /// A matrix that is no rotation.
    Matrix(MatrixError),
    /// An axis of length zero.
    ZeroAxis,
}

impl fmt::Display for RotationProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Quat(error) => error.fmt(f),
            Self::Matrix(error) => error.fmt(f),
            Self::ZeroAxis => f.write_str("the axis (nx,ny,nz) must not be the zero vector"),
        }
    }
}

/// What was adjusted in a spec that still names a rotation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SpecWarning {
    /// A quaternion of this length, not 1, was normalised.
    Normalised {
        /// Its length.
        length: f64,
    },
    /// A matrix this far from orthonormal (`‖MᵀM − I‖_F`) was replaced by
    /// the nearest rotation.
    Projected {
        /// `‖MᵀM − I‖_F`.
        orthogonality_error: f64,
    },
}

impl fmt::Display for SpecWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Normalised { length } => write!(
                f,
                "the quaternion's length is {}, not 1; it was normalised",
                super::numbers::number(*length)
            ),
            Self::Projected {
                orthogonality_error,
            } => write!(
                f,
                "the matrix is not exactly orthonormal (‖MᵀM − I‖ = {orthogonality_error:.3e}); the nearest rotation was used"
            ),
        }
    }
}

/// What is wrong with a specification; its `Display` says it in words a
/// student can act on.
#[derive(Clone, Debug, PartialEq)]
pub enum SpecError {
    /// Nothing but white space.
    Empty,
    /// No `:` between the kind and its numbers.
    MissingColon {
        /// The text as given.
        text: String,
    },
    /// A kind (`quat`, `translate`, …) that does not exist.
    UnknownKind {
        /// The kind as given, lowercased.
        kind: String,
        /// Whether a transform factor was expected (or only a rotation).
        transform: bool,
    },
    /// The wrong count of numbers.
    Count {
        /// The kind, e.g. `quat` or `euler:ZXZ`.
        kind: String,
        /// How many it needs.
        expected: usize,
        /// How many were given.
        got: usize,
        /// What they are, e.g. `w,x,y,z, scalar first`.
        what: &'static str,
    },
    /// An empty place between commas.
    MissingNumber {
        /// The kind.
        kind: String,
        /// 1-based position.
        position: usize,
        /// Of how many.
        of: usize,
    },
    /// Text that is no number.
    NotANumber {
        /// The kind.
        kind: String,
        /// 1-based position.
        position: usize,
        /// Of how many.
        of: usize,
        /// The text.
        text: String,
    },
    /// NaN or an infinity.
    NotFinite {
        /// The kind.
        kind: String,
        /// 1-based position.
        position: usize,
        /// Of how many.
        of: usize,
        /// The text.
        text: String,
    },
    /// `euler:` without `SEQ:` and angles.
    EulerForm {
        /// What followed `euler:`.
        body: String,
    },
    /// A bad Euler sequence name (which letter, which case…).
    Sequence(EulerSequenceError),
    /// Numbers that parse but make no rotation (zero quaternion or axis, a
    /// reflection matrix…): the kind and the reason.
    NoRotation {
        /// The kind.
        kind: &'static str,
        /// Why.
        problem: RotationProblem,
    },
    /// Nothing between two `*`, or at an end.
    EmptyFactor {
        /// 1-based position.
        position: usize,
        /// Of how many.
        of: usize,
    },
    /// One factor of a product is wrong.
    InFactor {
        /// 1-based position.
        position: usize,
        /// Of how many.
        of: usize,
        /// The factor's text.
        text: String,
        /// What is wrong with it.
        error: Box<SpecError>,
    },
}

impl fmt::Display for SpecError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Empty => f.write_str(
                "the specification is empty: write e.g. quat:1,0,0,0 or euler:ZXZ:10,20,30",
            ),
            Self::MissingColon { text } => write!(
                f,
                "`{text}` has no `:`: write KIND:NUMBERS, e.g. axis:0,0,1,90"
            ),
            Self::UnknownKind {
                kind,
                transform: false,
            } => {
                write!(f, "unknown rotation kind `{kind}`: use {ROTATION_KINDS}")
            }
            Self::UnknownKind {
                kind,
                transform: true,
            } => write!(
                f,
                "unknown transform `{kind}`: use translate, scale, shearx, sheary, shearz, rotx, roty, rotz, or a rotation ({ROTATION_KINDS})"
            ),
            Self::Count {
                kind,
                expected,
                got,
                what,
            } => {
                let plural = if *expected == 1 { "" } else { "s" };
                write!(
                    f,
                    "{kind} needs {expected} number{plural} ({what}), got {got}"
                )
            }
            Self::MissingNumber { kind, position, of } => {
                write!(f, "{kind}: number {position} of {of} is missing")
            }
            Self::NotANumber {
                kind,
                position,
                of,
                text,
            } => {
                write!(
                    f,
                    "{kind}: number {position} of {of}, `{text}`, is not a number"
                )
            }
            Self::NotFinite {
                kind,
                position,
                of,
                text,
            } => {
                write!(
                    f,
                    "{kind}: number {position} of {of} is `{text}`; only finite numbers are allowed"
                )
            }
            Self::EulerForm { body } => write!(
                f,
                "euler needs a sequence and angles: euler:SEQ:a,b,c (e.g. euler:ZXZ:10,20,30), not `euler:{body}`"
            ),
            Self::Sequence(error) => write!(f, "euler: {error}"),
            Self::NoRotation { kind, problem } => write!(f, "{kind}: {problem}"),
            Self::EmptyFactor { position, of } => {
                write!(
                    f,
                    "factor {position} of {of} is empty: is there a `*` too many?"
                )
            }
            Self::InFactor {
                position,
                of,
                text,
                error,
            } => write!(f, "factor {position} of {of} (`{text}`): {error}"),
        }
    }
}

impl std::error::Error for SpecError {}
