//! What a wrong answer was probably: each known mistake with its stable
//! code (the command line, the JSON and the embeds' events use the codes)
//! and an English message that says what was done and where a lesson shows
//! it. A UI words them in its own language from the typed value.

use crate::euler::EulerSequence;
use crate::interpolate::Method;
use std::fmt;

/// A known mistake, found by applying it to the expected answer; the
/// variants are in the order in which they are tried.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Diagnosis {
    /// The inverse rotation: Rᵀ, q*, the angle or the axis negated.
    Inverse,
    /// The same letters read in the other frame (intrinsic ↔ extrinsic).
    Extrinsic {
        /// The convention asked for.
        asked: EulerSequence,
    },
    /// The right convention with θ₁ and θ₃ swapped.
    AngleOrder {
        /// The convention asked for.
        asked: EulerSequence,
    },
    /// Another of the 24 conventions.
    Convention {
        /// The one the numbers fit.
        used: EulerSequence,
        /// The one asked for.
        asked: EulerSequence,
    },
    /// Radians where degrees were asked.
    Radians,
    /// Degrees where radians were asked.
    Degrees,
    /// A quaternion written x, y, z, w.
    ScalarLast,
    /// ω where ω/2 belongs, or the reverse.
    HalfAngle,
    /// The right direction, not unit length (or an axis not normalised).
    NotUnit,
    /// A product in the reverse order.
    Order,
    /// A point carried as a direction (`as_direction`), or the reverse.
    W {
        /// A point was carried with w = 0.
        as_direction: bool,
    },
    /// Slerp along the long arc.
    LongWay,
    /// Another interpolation method's result.
    Method {
        /// The method the answer fits.
        answered: Method,
        /// The method the exercise is about.
        right: Method,
    },
    /// The camera's world matrix where its inverse, the view matrix, was asked.
    CameraMatrix,
    /// Clip coordinates where NDC were asked: no divide by w.
    NoDivide,
    /// The other depth range's numbers.
    DepthRange {
        /// The range asked for.
        asked: crate::view::DepthRange,
    },
    /// A camera looking down +z (a left-handed view or projection, as
    /// glm's `…LH`), where Gimbal's and OpenGL's look down −z.
    Forward,
    /// Wrong, for no known reason.
    None,
}

impl Diagnosis {
    /// The stable code: `inverse`, `extrinsic`, `angle_order`, `convention`,
    /// `radians`, `degrees`, `scalar_last`, `half_angle`, `not_unit`,
    /// `order`, `w`, `long_way`, `method`, `camera_matrix`, `no_divide`,
    /// `depth_range`, `forward` or `none`.
    #[must_use]
    pub fn code(&self) -> &'static str {
        match self {
            Self::Inverse => "inverse",
            Self::Extrinsic { .. } => "extrinsic",
            Self::AngleOrder { .. } => "angle_order",
            Self::Convention { .. } => "convention",
            Self::Radians => "radians",
            Self::Degrees => "degrees",
            Self::ScalarLast => "scalar_last",
            Self::HalfAngle => "half_angle",
            Self::NotUnit => "not_unit",
            Self::Order => "order",
            Self::W { .. } => "w",
            Self::LongWay => "long_way",
            Self::Method { .. } => "method",
            Self::CameraMatrix => "camera_matrix",
            Self::NoDivide => "no_divide",
            Self::DepthRange { .. } => "depth_range",
            Self::Forward => "forward",
            Self::None => "none",
        }
    }

    /// Every code, in the order the mistakes are tried.
    pub const CODES: [&'static str; 18] = [
        "inverse",
        "extrinsic",
        "angle_order",
        "convention",
        "radians",
        "degrees",
        "scalar_last",
        "half_angle",
        "not_unit",
        "order",
        "w",
        "long_way",
        "method",
        "camera_matrix",
        "no_divide",
        "depth_range",
        "forward",
        "none",
    ];
}

/// What makes each method's path recognisable, for [`Diagnosis::Method`].
#[must_use]
pub fn method_trait(method: Method) -> &'static str {
    match method {
        Method::MatrixLerp => {
            "matrix lerp mixes the entries, so the object shrinks and skews between the ends"
        }
        Method::MatrixLerpOrthonormalised => {
            "orthonormalised matrix lerp stays a rotation but turns unevenly"
        }
        Method::EulerLerp(_) => {
            "Euler lerp mixes the three angles, so it leaves the shortest arc and takes a detour"
        }
        Method::QuatLerp => {
            "quaternion lerp is not normalised: its quaternion is shorter than 1 between the ends"
        }
        Method::Nlerp => {
            "nlerp follows the shortest arc, but faster in the middle than at the ends"
        }
        Method::Slerp => "slerp turns along the shortest arc at an even speed",
        Method::SlerpLong => "slerp the long way turns along the longer arc at an even speed",
    }
}

impl fmt::Display for Diagnosis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Inverse => f.write_str(
                "This is the inverse rotation (Rᵀ, q*, or the angle negated): it turns the other way. The matrix lesson's columns show where each axis goes.",
            ),
            Self::Extrinsic { asked } => write!(
                f,
                "These angles fit {} ({}), not {asked}: the same letters about fixed axes instead of turning ones, or the reverse. See the Euler lesson's intrinsic-and-extrinsic view.",
                crate::gimbal::other_frame(*asked),
                frame_word(crate::gimbal::other_frame(*asked)),
            ),
            Self::AngleOrder { asked } => {
                let [first, _, third] = asked.axes();
                write!(
                    f,
                    "The first and third angles are swapped: in {asked}, θ₁ turns about {} and θ₃ about {}. The Euler lesson plays the three turns in order.",
                    first.name(),
                    third.name()
                )
            }
            Self::Convention { used, asked } => write!(
                f,
                "These are the angles in {used} ({}), not in {asked} ({}). The Euler lesson shows the formulas of each convention.",
                frame_word(*used),
                frame_word(*asked)
            ),
            Self::Radians => f.write_str(
                "These numbers are radians, and the answer is asked in degrees: multiply by 180/π.",
            ),
            Self::Degrees => f.write_str(
                "These numbers are degrees, and a rotation vector is in radians: multiply by π/180.",
            ),
            Self::ScalarLast => f.write_str(
                "The scalar part is last (x, y, z, w, as scipy writes it); here w comes first: w, x, y, z. The quaternion lesson shows its parts.",
            ),
            Self::HalfAngle => f.write_str(
                "The angle is off by a factor of two: a quaternion holds half the angle (w = cos(ω/2), the vector part sin(ω/2)·n), the rotation turns by ω. See the quaternion lesson's double cover.",
            ),
            Self::NotUnit => f.write_str(
                "The direction is right, but the length is not 1: normalise (the quaternion, or the axis before the Rodrigues formula). See the Rodrigues lesson.",
            ),
            Self::Order => f.write_str(
                "The factors are in the reverse order: with column vectors, in A · B it is B that acts first. The affine lesson's stack shows each step.",
            ),
            Self::W { as_direction: true } => f.write_str(
                "The point was carried as a direction (w = 0), so the translation was left out. The affine lesson shows points (w = 1) and directions (w = 0).",
            ),
            Self::W {
                as_direction: false,
            } => f.write_str(
                "The direction was carried as a point (w = 1), so it was translated; a direction (w = 0) only turns and stretches. The affine lesson shows both.",
            ),
            Self::LongWay => f.write_str(
                "This is slerp along the long arc: when q₀ · q₁ < 0, negate one end first so that the path takes the short way. See the interpolation lesson's arcs.",
            ),
            Self::Method { answered, right } => write!(
                f,
                "This is {answered}'s result, not {right}'s: {}; {}. The interpolation lesson draws both.",
                method_trait(*right),
                method_trait(*answered)
            ),
            Self::CameraMatrix => f.write_str(
                "This is the camera's world matrix (columns s, u, −f and the eye); the view matrix is its inverse: rows sᵀ, uᵀ, −fᵀ and −Rᵀ · eye as the translation. The view lesson shows both.",
            ),
            Self::NoDivide => f.write_str(
                "These are clip coordinates: NDC are clip x, y and z divided by clip w. The view lesson traces a point through both.",
            ),
            Self::DepthRange { asked } => write!(
                f,
                "This depth is in the range {}, and {} was asked: OpenGL maps near and far to −1 and 1, WebGPU, Vulkan, Direct3D and Metal to 0 and 1. The view lesson switches between them.",
                asked.other().interval(),
                asked.interval()
            ),
            Self::Forward => f.write_str(
                "This camera looks down +z (a left-handed view, as glm's lookAtLH and perspectiveLH); Gimbal's and OpenGL's look down −z, so the third row is −f and points in front have z < 0. See the view lesson's camera axes.",
            ),
            Self::None => f.write_str("This is not the answer, and not one of the mistakes Gimbal knows."),
        }
    }
}

/// `intrinsic` or `extrinsic`.
fn frame_word(sequence: EulerSequence) -> &'static str {
    match sequence.frame() {
        crate::euler::Frame::Intrinsic => "intrinsic",
        crate::euler::Frame::Extrinsic => "extrinsic",
    }
}
