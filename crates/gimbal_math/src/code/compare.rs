//! What I wanted, what my code gives: two rotations, and the likely
//! mistake that maps the one to the other. The mistakes are the lecture's
//! distinctions as they go wrong in code: the inverse (a row-major matrix
//! read as column-major, a conjugated quaternion), the other frame or
//! another Euler convention, degrees for radians, the quaternion's scalar
//! at the other end, the half angle, a y-up frame read as z-up, a
//! mirrored axis. Each is tried in that order, as the exercises try theirs.

use crate::euler::{Axis, EulerSequence};
use crate::exercise::Diagnosis;
use crate::gimbal::other_frame;
use crate::rotation::Rotation;
use crate::spec::RotationSpec;
use glam::{DMat3, DQuat, DVec3};

/// Within this angle (radians) two rotations are the same: a library's
/// printing has six digits (glm, Eigen), so 10⁻⁵ rad, 0.0006°.
pub const SAME_WITHIN: f64 = 1e-5;

/// The likely mistake between the wanted rotation and the obtained one:
/// one of the exercises' diagnoses (the inverse, the other frame, the
/// swapped angles, another convention, radians, degrees, the scalar last,
/// the half angle), or one that only code makes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mistake {
    /// An exercises' diagnosis, read for code.
    Diagnosis(Diagnosis),
    /// Written in a frame with y and z exchanged: a y-up engine's numbers
    /// read in a z-up frame, or the reverse.
    Axes,
    /// One axis mirrored: a left-handed frame's rotation read in a
    /// right-handed one.
    Handedness {
        /// The axis mirrored.
        axis: Axis,
    },
}

/// The verdict on two rotations.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Verdict {
    /// The same rotation (q and −q are).
    Same,
    /// Not the same: the likely mistake.
    Mistake(Mistake),
    /// Not the same, for no known mistake.
    None,
}

/// Two rotations compared.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Comparison {
    /// The verdict.
    pub verdict: Verdict,
    /// The angle of the rotation between them, degrees.
    pub angle_deg: f64,
}

impl Mistake {
    /// The stable code: the exercises' (`inverse`, `extrinsic`,
    /// `angle_order`, `convention`, `radians`, `degrees`, `scalar_last`,
    /// `half_angle`) and `axes`, `handedness`.
    #[must_use]
    pub fn code(&self) -> &'static str {
        match self {
            Self::Diagnosis(diagnosis) => diagnosis.code(),
            Self::Axes => "axes",
            Self::Handedness { .. } => "handedness",
        }
    }
}

impl Verdict {
    /// `same`, a [`Mistake`]'s code, or `none`.
    #[must_use]
    pub fn code(&self) -> &'static str {
        match self {
            Self::Same => "same",
            Self::Mistake(mistake) => mistake.code(),
            Self::None => "none",
        }
    }
}

impl std::fmt::Display for Mistake {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Diagnosis(Diagnosis::Inverse) => f.write_str("your code gives the inverse (Rᵀ, q*): a row-major matrix read as column-major, a conjugated quaternion, or R⁻¹ where R was meant"),
            Self::Diagnosis(Diagnosis::Extrinsic { asked }) => write!(f, "your code reads the angles as {} ({}): the same letters in the other frame", other_frame(*asked), frame_word(other_frame(*asked))),
            Self::Diagnosis(Diagnosis::AngleOrder { asked }) => write!(f, "your code takes the angles of {asked} in the reverse order: the first and the third swapped"),
            Self::Diagnosis(Diagnosis::Convention { used, asked }) => write!(f, "your code reads the angles as {used} ({}), not {asked}", frame_word(*used)),
            Self::Diagnosis(Diagnosis::Radians) => f.write_str("your code takes the degrees as radians: convert them (glm::radians, THREE.MathUtils.degToRad, np.deg2rad)"),
            Self::Diagnosis(Diagnosis::Degrees) => f.write_str("your code converts to radians twice, or gives radians where the library takes degrees (Unity, gl-matrix's fromEuler, scipy's degrees=True)"),
            Self::Diagnosis(Diagnosis::ScalarLast) => f.write_str("your code reads the quaternion's parts shifted: x, y, z, w where w, x, y, z was meant, or the reverse (glm's constructor is w first, its storage and three.js's x, y, z, w)"),
            Self::Diagnosis(Diagnosis::HalfAngle) => f.write_str("your code turns by twice or half the angle: a quaternion holds cos(θ/2) and sin(θ/2)"),
            Self::Diagnosis(other) => write!(f, "{other}"),
            Self::Axes => f.write_str("your code's rotation is written in a frame with y and z exchanged: a y-up engine's numbers (three.js, glTF, Unity) read in a z-up frame, or the reverse"),
            Self::Handedness { axis } => write!(f, "your code's rotation has the {} axis mirrored: a left-handed frame's rotation (Unity's) read in a right-handed one, which turns it the other way", axis.name()),
        }
    }
}

fn frame_word(sequence: EulerSequence) -> &'static str {
    match sequence.frame() {
        crate::euler::Frame::Intrinsic => "intrinsic",
        crate::euler::Frame::Extrinsic => "extrinsic",
    }
}

/// `m` conjugated by the change of coordinates `c`: `c m cᵀ`.
fn conjugated(rotation: &Rotation, c: DMat3) -> Option<Rotation> {
    let m = c * rotation.matrix() * c.transpose();
    Rotation::from_matrix(m).ok().map(|(r, _)| r)
}

/// The Euler angles (degrees) and convention the wanted rotation was
/// written in, if it was.
fn euler_of(spec: &RotationSpec) -> Option<(EulerSequence, [f64; 3])> {
    match spec {
        RotationSpec::Euler {
            sequence,
            angles_deg,
        } => Some((*sequence, *angles_deg)),
        _ => None,
    }
}

fn from_euler(sequence: EulerSequence, angles_rad: [f64; 3]) -> Option<Rotation> {
    Rotation::from_euler(sequence, angles_rad).ok()
}

/// The rotation `wanted` (as written) becomes with each mistake, in the
/// order they are tried.
#[must_use]
pub fn mistakes(wanted: &RotationSpec) -> Vec<(Mistake, Rotation)> {
    let Ok((right, _)) = wanted.rotation() else {
        return Vec::new();
    };
    let mut out: Vec<(Mistake, Option<Rotation>)> = vec![(
        Mistake::Diagnosis(Diagnosis::Inverse),
        Some(right.inverse()),
    )];
    let euler = euler_of(wanted);
    if let Some((asked, degrees)) = euler {
        let radians = degrees.map(f64::to_radians);
        out.push((
            Mistake::Diagnosis(Diagnosis::Extrinsic { asked }),
            from_euler(other_frame(asked), radians),
        ));
        out.push((
            Mistake::Diagnosis(Diagnosis::AngleOrder { asked }),
            from_euler(asked, [radians[2], radians[1], radians[0]]),
        ));
        for used in EulerSequence::ALL
            .into_iter()
            .filter(|s| *s != asked && *s != other_frame(asked))
        {
            out.push((
                Mistake::Diagnosis(Diagnosis::Convention { used, asked }),
                from_euler(used, radians),
            ));
        }
    }
    // Degrees where radians belong, and radians where degrees: the angles
    // as written, or the axis–angle's angle.
    let axis_angle = right.axis_angle();
    match (wanted, euler) {
        (_, Some((sequence, degrees))) => {
            out.push((
                Mistake::Diagnosis(Diagnosis::Radians),
                from_euler(sequence, degrees),
            ));
            out.push((
                Mistake::Diagnosis(Diagnosis::Degrees),
                from_euler(sequence, degrees.map(|d| d.to_radians().to_radians())),
            ));
        }
        (RotationSpec::AxisAngle { axis, angle_deg }, None) => {
            out.push((
                Mistake::Diagnosis(Diagnosis::Radians),
                Rotation::from_axis_angle(*axis, *angle_deg).ok(),
            ));
            out.push((
                Mistake::Diagnosis(Diagnosis::Degrees),
                Rotation::from_axis_angle(*axis, angle_deg.to_radians().to_radians()).ok(),
            ));
        }
        (RotationSpec::RotVec(v), None) => {
            out.push((
                Mistake::Diagnosis(Diagnosis::Degrees),
                Rotation::from_rotvec(*v * (1.0_f64).to_radians()).ok(),
            ));
        }
        _ => {}
    }
    let q = right.quat();
    // x, y, z, w where w, x, y, z was read (w' = x, x' = y, …), and the reverse.
    let shifted = [
        DQuat::from_xyzw(q.y, q.z, q.w, q.x),
        DQuat::from_xyzw(q.w, q.x, q.y, q.z),
    ];
    for q in shifted {
        out.push((
            Mistake::Diagnosis(Diagnosis::ScalarLast),
            Rotation::from_quat(q).ok(),
        ));
    }
    for factor in [2.0, 0.5] {
        out.push((
            Mistake::Diagnosis(Diagnosis::HalfAngle),
            Rotation::from_axis_angle(axis_angle.axis, axis_angle.angle_rad * factor).ok(),
        ));
    }
    let swap = DMat3::from_cols(DVec3::X, DVec3::Z, DVec3::Y);
    let y_up = DMat3::from_cols(DVec3::X, -DVec3::Z, DVec3::Y);
    for c in [swap, y_up, y_up.transpose()] {
        out.push((Mistake::Axes, conjugated(&right, c)));
    }
    for axis in Axis::ALL {
        let mut mirror = DMat3::IDENTITY;
        mirror.col_mut(axis.index())[axis.index()] = -1.0;
        out.push((Mistake::Handedness { axis }, conjugated(&right, mirror)));
    }
    out.into_iter().filter_map(|(m, r)| Some((m, r?))).collect()
}

/// Whether `obtained` is what `wanted` (as written) gives, and if not,
/// the likely mistake between them: the first of [`mistakes`] within
/// [`SAME_WITHIN`] of `obtained`.
///
/// ```
/// # use gimbal_math::code::compare::compare;
/// let wanted = "euler:ZYX:30,45,20".parse().unwrap();
/// let obtained = "euler:zyx:30,45,20".parse().unwrap();
/// let c = compare(&wanted, &obtained).unwrap();
/// assert_eq!(c.verdict.code(), "extrinsic");
/// ```
///
/// # Errors
/// Either spec's error: it names no rotation.
pub fn compare(
    wanted: &RotationSpec,
    obtained: &RotationSpec,
) -> Result<Comparison, crate::spec::SpecError> {
    let (right, _) = wanted.rotation()?;
    let (got, _) = obtained.rotation()?;
    let angle = right.angle_to(&got);
    let verdict = if angle <= SAME_WITHIN {
        Verdict::Same
    } else {
        mistakes(wanted)
            .into_iter()
            .find(|(_, r)| r.angle_to(&got) <= SAME_WITHIN)
            .map_or(Verdict::None, |(mistake, _)| Verdict::Mistake(mistake))
    };
    Ok(Comparison {
        verdict,
        angle_deg: angle.to_degrees(),
    })
}
