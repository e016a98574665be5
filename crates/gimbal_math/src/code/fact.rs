//! A snippet's comments as facts, so that the app can say them in its
//! reader's language: [`Fact`]'s `Display` is English, and the snippet
//! functions that take [`Words`] write each fact as those words say it.

use super::Library;
use super::conventions;
use super::literal::{literal, literals};

/// One comment of a snippet.
#[derive(Clone, Debug, PartialEq)]
pub enum Fact {
    /// How the library stores and takes matrices.
    Matrices(Library),
    /// Its quaternions' order.
    Quaternions(Library),
    /// Degrees or radians.
    Angles(Library),
    /// Its frame (written only for a library that has one).
    Frame(Library),
    /// A rotation vector written as its angle about its unit axis.
    RotationVector {
        /// The vector, radians.
        vector: [f64; 3],
        /// Its length, the angle in radians.
        angle_rad: f64,
    },
    /// A product of turns about the body's axes, left to right.
    Turns {
        /// The intrinsic order: `ZYX`.
        order: String,
    },
    /// An extrinsic sequence written as the intrinsic one reversed.
    Reversed {
        /// The extrinsic name: `xyz`.
        extrinsic: String,
        /// The intrinsic one: `ZYX`.
        intrinsic: String,
    },
    /// A library without proper Euler orders: the same rotation as a quaternion.
    NoProperOrders {
        /// The library.
        library: Library,
        /// The convention asked: `ZXZ`.
        sequence: String,
    },
    /// glm's `eulerAngleXYZ` and its siblings.
    GlmEuler {
        /// The intrinsic order: `ZYX`.
        order: String,
    },
    /// three.js's `Euler` takes the angles about x, y and z.
    ThreeByAxis,
    /// gl-matrix's `quat.fromEuler` takes degrees about x, y and z.
    GlMatrixEuler {
        /// The intrinsic order: `ZYX`.
        order: String,
    },
    /// Blender's `Euler` orders are extrinsic.
    BlenderEuler {
        /// Blender's order string: `XYZ`.
        order: String,
        /// The same rotation's intrinsic order: `ZYX`.
        intrinsic: String,
    },
    /// Unity's one Euler order.
    UnityEuler {
        /// The convention Gimbal shows: `ZYX`.
        sequence: String,
    },
    /// scipy has no 4 × 4 matrices.
    NoFourByFour,
    /// Converted from Gimbal's frame to a y-up one.
    ConvertedToYUp,
    /// Converted from Gimbal's frame to Unity's.
    ConvertedToUnity,
    /// Numbers in Gimbal's z-up frame, for a library whose scenes are y up.
    ZUpForYUp,
}

/// How a snippet's facts are said: English by default ([`english`]).
pub type Words = fn(&Fact) -> String;

/// A fact in English: its `Display`.
#[must_use]
pub fn english(fact: &Fact) -> String {
    fact.to_string()
}

impl std::fmt::Display for Fact {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Matrices(l) => write!(f, "Matrices: {}.", conventions::of(*l).matrices),
            Self::Quaternions(l) => write!(f, "Quaternions: {}.", conventions::of(*l).quaternions),
            Self::Angles(l) => write!(f, "Angles: {}.", conventions::of(*l).angles),
            Self::Frame(l) => write!(f, "Frame: {}.", conventions::of(*l).frame),
            Self::RotationVector { vector, angle_rad } => write!(
                f,
                "The rotation vector {} rad is the angle {} rad about its unit axis.",
                literals(vector),
                literal(*angle_rad)
            ),
            Self::Turns { order } => write!(
                f,
                "A product of turns about the body's axes, left to right: intrinsic {order}."
            ),
            Self::Reversed {
                extrinsic,
                intrinsic,
            } => write!(
                f,
                "Extrinsic {extrinsic} (about the fixed axes) is intrinsic {intrinsic} with the angles reversed."
            ),
            Self::NoProperOrders { library, sequence } => write!(
                f,
                "{} has no proper Euler orders such as {sequence}: the same rotation as a quaternion.",
                library.title()
            ),
            Self::GlmEuler { order } => {
                let [a, b, c] = axes(order);
                write!(
                    f,
                    "glm::eulerAngle{order}(a, b, c) is the product R{a}(a) R{b}(b) R{c}(c): intrinsic {order}."
                )
            }
            Self::ThreeByAxis => {
                f.write_str("THREE.Euler takes the angles about x, y and z, whatever the order.")
            }
            Self::GlMatrixEuler { order } => write!(
                f,
                "quat.fromEuler takes the degrees about x, y and z; its order '{}' is intrinsic {order}.",
                order.to_ascii_lowercase()
            ),
            Self::BlenderEuler { order, intrinsic } => write!(
                f,
                "Euler(angles about x, y, z, '{order}') turns about the fixed axes in the order {order}:\n\
                 Gimbal's extrinsic {}, which is intrinsic {intrinsic}.",
                order.to_ascii_lowercase()
            ),
            Self::UnityEuler { sequence } => write!(
                f,
                "Quaternion.Euler(x, y, z) turns z, then x, then y degrees about the world's axes;\n\
                 these are that order's angles of the rotation Gimbal shows in {sequence}."
            ),
            Self::NoFourByFour => f.write_str("scipy has no 4 x 4 matrices: its rotation part."),
            Self::ConvertedToYUp => f.write_str(
                "Converted from Gimbal's z-up frame to y-up (as three.js and glTF):\n\
                 a point (x, y, z) in Gimbal is (x, z, -y) here, and the numbers below\n\
                 are this rotation's in the y-up frame.",
            ),
            Self::ConvertedToUnity => f.write_str(
                "Converted from Gimbal (right-handed, z up) to Unity (left-handed, y up):\n\
                 a point (x, y, z) in Gimbal is (x, z, y) in Unity. The mirror turns each\n\
                 angle the other way, so the quaternion (w, x, y, z) is (w, -x, -z, -y) here.",
            ),
            Self::ZUpForYUp => f.write_str(
                "These numbers are in Gimbal's z-up frame: choose y-up (--frame y-up) to convert.",
            ),
        }
    }
}

/// The lowercase axes of an order: `"ZYX"` → `["z", "y", "x"]`.
#[must_use]
pub fn axes(order: &str) -> [String; 3] {
    let mut letters = order.chars().map(|c| c.to_ascii_lowercase().to_string());
    [0, 1, 2].map(|_| letters.next().unwrap_or_default())
}
