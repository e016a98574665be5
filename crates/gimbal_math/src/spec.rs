//! Gimbal's text format for rotations and transforms: one grammar for the
//! command line, the UI's paste box and shared URLs.
//!
//! Rotations (angles in degrees, except `rotvec`'s radians):
//! - `quat:w,x,y,z` scalar first, normalised if not unit;
//! - `matrix:r11,r12,r13,r21,r22,r23,r31,r32,r33` row by row;
//! - `axis:nx,ny,nz,deg`;
//! - `rotvec:x,y,z` (radians: the axis scaled by the angle);
//! - `euler:SEQ:a,b,c`, angles in the order of SEQ's letters, SEQ as scipy
//!   writes it (`ZXZ` intrinsic, `zxz` extrinsic).
//!
//! Transforms: factors joined by `*`, in written order (`A * B` applies B
//! first): `translate:x,y,z`, `scale:x,y,z`, `shearx:dy,dz`, `sheary:dx,dz`,
//! `shearz:dx,dy`, `rotx:deg`, `roty:deg`, `rotz:deg`, or any rotation.
//!
//! ```
//! use gimbal_math::spec::{RotationSpec, TransformSpec};
//! let spec: RotationSpec = "euler:ZXZ:10,20,30".parse().unwrap();
//! assert_eq!(spec.to_string(), "euler:ZXZ:10,20,30");
//! let m = "translate:1,0,0 * rotz:90".parse::<TransformSpec>().unwrap().matrix().unwrap();
//! assert!((m.transform_point3(glam::DVec3::X) - glam::DVec3::new(1.0, 1.0, 0.0)).length() < 1e-15);
//! ```

use crate::affine;
use crate::euler::{EulerSequence, EulerSequenceError};
use crate::matrix_check::OrthonormalityReport;
use crate::rotation::Rotation;
use glam::{DMat3, DMat4, DVec3};
use std::fmt;
use std::str::FromStr;

/// A rotation as written.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RotationSpec {
    /// `quat:w,x,y,z`.
    Quat([f64; 4]),
    /// `matrix:…`, row-major.
    Matrix([f64; 9]),
    /// `axis:nx,ny,nz,deg`.
    AxisAngle {
        /// The axis as written (normalised on use).
        axis: DVec3,
        /// Degrees.
        angle_deg: f64,
    },
    /// `rotvec:x,y,z`, radians.
    RotVec(DVec3),
    /// `euler:SEQ:a,b,c`.
    Euler {
        /// The convention.
        sequence: EulerSequence,
        /// Degrees, in the order of the sequence's letters.
        angles_deg: [f64; 3],
    },
}

/// What is wrong with a specification; its `Display` says it in words a
/// student can act on.
#[derive(Clone, Debug, PartialEq, Eq)]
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
        reason: String,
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
            Self::NoRotation { kind, reason } => write!(f, "{kind}: {reason}"),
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

const ROTATION_KINDS: &str = "quat, matrix, axis, rotvec or euler";

fn no_rotation(kind: &'static str, reason: impl fmt::Display) -> SpecError {
    SpecError::NoRotation {
        kind,
        reason: reason.to_string(),
    }
}

/// Splits `kind:body`, naming the problem when there is no colon.
fn split_kind(text: &str) -> Result<(String, &str), SpecError> {
    let text = text.trim();
    if text.is_empty() {
        return Err(SpecError::Empty);
    }
    let (kind, body) = text
        .split_once(':')
        .ok_or_else(|| SpecError::MissingColon {
            text: text.to_owned(),
        })?;
    Ok((kind.trim().to_ascii_lowercase(), body))
}

/// Exactly `N` comma-separated finite numbers, named in errors by `what`.
fn numbers<const N: usize>(
    kind: &str,
    body: &str,
    what: &'static str,
) -> Result<[f64; N], SpecError> {
    let parts: Vec<&str> = body.split(',').map(str::trim).collect();
    let got = if parts == [""] { 0 } else { parts.len() };
    if got != N {
        return Err(SpecError::Count {
            kind: kind.to_owned(),
            expected: N,
            got,
            what,
        });
    }
    let mut values = [0.0; N];
    for (i, (value, part)) in values.iter_mut().zip(&parts).enumerate() {
        let (kind, position, of) = (kind.to_owned(), i + 1, N);
        if part.is_empty() {
            return Err(SpecError::MissingNumber { kind, position, of });
        }
        let text = (*part).to_owned();
        let parsed: f64 = part.parse().map_err(|_| SpecError::NotANumber {
            kind: kind.clone(),
            position,
            of,
            text: text.clone(),
        })?;
        if !parsed.is_finite() {
            return Err(SpecError::NotFinite {
                kind,
                position,
                of,
                text,
            });
        }
        *value = parsed;
    }
    Ok(values)
}

impl FromStr for RotationSpec {
    type Err = SpecError;

    fn from_str(text: &str) -> Result<Self, SpecError> {
        let (kind, body) = split_kind(text)?;
        Ok(match kind.as_str() {
            "quat" => Self::Quat(numbers(&kind, body, "w,x,y,z, scalar first")?),
            "matrix" => Self::Matrix(numbers(&kind, body, "r11,r12,r13,r21,…,r33, row by row")?),
            "axis" => {
                let [x, y, z, angle_deg] = numbers(&kind, body, "nx,ny,nz,degrees")?;
                Self::AxisAngle {
                    axis: DVec3::new(x, y, z),
                    angle_deg,
                }
            }
            "rotvec" => Self::RotVec(DVec3::from_array(numbers(&kind, body, "x,y,z in radians")?)),
            "euler" => {
                let (sequence, angles) =
                    body.split_once(':').ok_or_else(|| SpecError::EulerForm {
                        body: body.to_owned(),
                    })?;
                let sequence =
                    EulerSequence::parse(sequence.trim()).map_err(SpecError::Sequence)?;
                let angles_deg = numbers(
                    &format!("euler:{sequence}"),
                    angles,
                    "three angles in degrees",
                )?;
                Self::Euler {
                    sequence,
                    angles_deg,
                }
            }
            other => {
                return Err(SpecError::UnknownKind {
                    kind: other.to_owned(),
                    transform: false,
                });
            }
        })
    }
}

/// Shortest text that reads back as the same `f64`.
fn number(value: f64) -> String {
    let plain = value.to_string();
    if plain.len() > 18 {
        format!("{value:e}")
    } else {
        plain
    }
}

fn list(values: &[f64]) -> String {
    values
        .iter()
        .map(|&v| number(v))
        .collect::<Vec<_>>()
        .join(",")
}

impl fmt::Display for RotationSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Quat(q) => write!(f, "quat:{}", list(q)),
            Self::Matrix(m) => write!(f, "matrix:{}", list(m)),
            Self::AxisAngle { axis, angle_deg } => {
                write!(f, "axis:{}", list(&[axis.x, axis.y, axis.z, *angle_deg]))
            }
            Self::RotVec(v) => write!(f, "rotvec:{}", list(&v.to_array())),
            Self::Euler {
                sequence,
                angles_deg,
            } => write!(f, "euler:{sequence}:{}", list(angles_deg)),
        }
    }
}

impl RotationSpec {
    /// The rotation, and warnings about what was adjusted (a quaternion
    /// normalised, a matrix projected).
    ///
    /// # Errors
    /// A zero quaternion or axis, or a matrix that is no rotation.
    pub fn rotation(&self) -> Result<(Rotation, Vec<String>), SpecError> {
        let mut warnings = Vec::new();
        let rotation = match *self {
            Self::Quat([w, x, y, z]) => {
                let q = glam::DQuat::from_xyzw(x, y, z, w);
                let length = q.length();
                if (length - 1.0).abs() > 1e-12 && length > 0.0 {
                    warnings.push(format!(
                        "the quaternion's length is {}, not 1; it was normalised",
                        number(length)
                    ));
                }
                Rotation::from_quat(q).map_err(|e| no_rotation("quat", e))?
            }
            Self::Matrix(m) => {
                let matrix = DMat3::from_cols_array(&m).transpose();
                let (rotation, report) =
                    Rotation::from_matrix(matrix).map_err(|e| no_rotation("matrix", e))?;
                warnings.extend(report.warning());
                rotation
            }
            Self::AxisAngle { axis, angle_deg } => {
                Rotation::from_axis_angle(axis, angle_deg.to_radians()).map_err(|_| {
                    no_rotation("axis", "the axis (nx,ny,nz) must not be the zero vector")
                })?
            }
            Self::RotVec(v) => Rotation::from_rotvec(v).map_err(|e| no_rotation("rotvec", e))?,
            Self::Euler {
                sequence,
                angles_deg,
            } => Rotation::from_euler(sequence, angles_deg.map(f64::to_radians))
                .map_err(|e| no_rotation("euler", e))?,
        };
        Ok((rotation, warnings))
    }

    /// The Euler angles as written, in radians, when this is an `euler:` spec.
    #[must_use]
    pub fn euler_radians(&self) -> Option<(EulerSequence, [f64; 3])> {
        match *self {
            Self::Euler {
                sequence,
                angles_deg,
            } => Some((sequence, angles_deg.map(f64::to_radians))),
            _ => None,
        }
    }

    /// The diagnostics of a `matrix:` spec, for the UI.
    #[must_use]
    pub fn orthonormality(&self) -> Option<OrthonormalityReport> {
        match self {
            Self::Matrix(m) => Some(OrthonormalityReport::of(
                &DMat3::from_cols_array(m).transpose(),
            )),
            _ => None,
        }
    }
}

/// One factor of a transform.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TransformFactor {
    /// `translate:x,y,z`.
    Translate(DVec3),
    /// `scale:x,y,z`.
    Scale(DVec3),
    /// `shearx:dy,dz`.
    ShearX(f64, f64),
    /// `sheary:dx,dz`.
    ShearY(f64, f64),
    /// `shearz:dx,dy`, the lecture's.
    ShearZ(f64, f64),
    /// `rotx:deg`.
    RotX(f64),
    /// `roty:deg`.
    RotY(f64),
    /// `rotz:deg`.
    RotZ(f64),
    /// Any rotation spec.
    Rotation(RotationSpec),
}

impl FromStr for TransformFactor {
    type Err = SpecError;

    fn from_str(text: &str) -> Result<Self, SpecError> {
        let (kind, body) = split_kind(text)?;
        let k = kind.as_str();
        Ok(match k {
            "translate" => Self::Translate(DVec3::from_array(numbers(k, body, "x,y,z")?)),
            "scale" => Self::Scale(DVec3::from_array(numbers(k, body, "x,y,z")?)),
            "shearx" => {
                let [a, b] = numbers(k, body, "dy,dz")?;
                Self::ShearX(a, b)
            }
            "sheary" => {
                let [a, b] = numbers(k, body, "dx,dz")?;
                Self::ShearY(a, b)
            }
            "shearz" => {
                let [a, b] = numbers(k, body, "dx,dy")?;
                Self::ShearZ(a, b)
            }
            "rotx" | "roty" | "rotz" => {
                let [deg] = numbers(k, body, "degrees")?;
                match k {
                    "rotx" => Self::RotX(deg),
                    "roty" => Self::RotY(deg),
                    _ => Self::RotZ(deg),
                }
            }
            "quat" | "matrix" | "axis" | "rotvec" | "euler" => Self::Rotation(text.parse()?),
            other => {
                return Err(SpecError::UnknownKind {
                    kind: other.to_owned(),
                    transform: true,
                });
            }
        })
    }
}

impl fmt::Display for TransformFactor {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Translate(v) => write!(f, "translate:{}", list(&v.to_array())),
            Self::Scale(v) => write!(f, "scale:{}", list(&v.to_array())),
            Self::ShearX(a, b) => write!(f, "shearx:{}", list(&[*a, *b])),
            Self::ShearY(a, b) => write!(f, "sheary:{}", list(&[*a, *b])),
            Self::ShearZ(a, b) => write!(f, "shearz:{}", list(&[*a, *b])),
            Self::RotX(d) => write!(f, "rotx:{}", number(*d)),
            Self::RotY(d) => write!(f, "roty:{}", number(*d)),
            Self::RotZ(d) => write!(f, "rotz:{}", number(*d)),
            Self::Rotation(r) => r.fmt(f),
        }
    }
}

impl TransformFactor {
    /// The factor's 4×4 matrix.
    ///
    /// # Errors
    /// A rotation spec that is no rotation.
    pub fn matrix(&self) -> Result<DMat4, SpecError> {
        Ok(match *self {
            Self::Translate(v) => affine::translation(v),
            Self::Scale(v) => affine::scale(v),
            Self::ShearX(a, b) => affine::shear_x(a, b),
            Self::ShearY(a, b) => affine::shear_y(a, b),
            Self::ShearZ(a, b) => affine::shear_z(a, b),
            Self::RotX(d) => affine::rotation_x(d.to_radians()),
            Self::RotY(d) => affine::rotation_y(d.to_radians()),
            Self::RotZ(d) => affine::rotation_z(d.to_radians()),
            Self::Rotation(r) => DMat4::from_mat3(r.rotation()?.0.matrix()),
        })
    }
}

/// A product of factors, in written order.
#[derive(Clone, Debug, PartialEq)]
pub struct TransformSpec(pub Vec<TransformFactor>);

impl FromStr for TransformSpec {
    type Err = SpecError;

    fn from_str(text: &str) -> Result<Self, SpecError> {
        if text.trim().is_empty() {
            return Err(SpecError::Empty);
        }
        let parts: Vec<&str> = text.split('*').collect();
        let count = parts.len();
        parts
            .iter()
            .enumerate()
            .map(|(i, part)| {
                let (position, of) = (i + 1, count);
                if part.trim().is_empty() {
                    return Err(SpecError::EmptyFactor { position, of });
                }
                part.parse().map_err(|error: SpecError| {
                    if count == 1 {
                        error
                    } else {
                        SpecError::InFactor {
                            position,
                            of,
                            text: part.trim().to_owned(),
                            error: Box::new(error),
                        }
                    }
                })
            })
            .collect::<Result<_, _>>()
            .map(Self)
    }
}

impl fmt::Display for TransformSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let texts: Vec<String> = self.0.iter().map(ToString::to_string).collect();
        f.write_str(&texts.join(" * "))
    }
}

impl TransformSpec {
    /// The product of the factors' matrices, in written order.
    ///
    /// # Errors
    /// A rotation factor that is no rotation (named with its position).
    pub fn matrix(&self) -> Result<DMat4, SpecError> {
        self.0
            .iter()
            .enumerate()
            .try_fold(DMat4::IDENTITY, |product, (i, factor)| {
                let m = factor.matrix().map_err(|error| SpecError::InFactor {
                    position: i + 1,
                    of: self.0.len(),
                    text: factor.to_string(),
                    error: Box::new(error),
                })?;
                Ok(product * m)
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> String {
        text.parse::<RotationSpec>().expect_err(text).to_string()
    }

    #[test]
    fn every_kind_round_trips_through_text() {
        for text in [
            "quat:1,0,0,0",
            "quat:0.5,-0.5,0.5,-0.5",
            "matrix:0,-1,0,1,0,0,0,0,1",
            "axis:0,0,1,90",
            "rotvec:0.1,-0.2,3",
            "euler:zxz:10,20.5,-30",
            "euler:XYZ:1e-7,179.9999,0",
        ] {
            let spec: RotationSpec = text.parse().expect(text);
            let again: RotationSpec = spec.to_string().parse().expect("its own output");
            assert_eq!(again, spec, "{text} → {spec}");
        }
        let awkward = RotationSpec::Quat([0.1 + 0.2, 1e-300, -0.0, 12345.678901234567]);
        assert_eq!(awkward.to_string().parse::<RotationSpec>(), Ok(awkward));
    }

    #[test]
    fn errors_name_what_is_wrong() {
        assert!(err("").contains("empty"));
        assert!(err("quat 1,0,0,0").contains("no `:`"));
        assert!(err("quaternion:1,0,0,0").contains("unknown rotation kind `quaternion`"));
        assert!(err("quat:1,0,0").contains("needs 4 numbers"));
        assert!(err("quat:1,0,x,0").contains("number 3 of 4, `x`"));
        assert!(err("quat:1,,0,0").contains("number 2 of 4 is missing"));
        assert!(err("quat:1,NaN,0,0").contains("only finite numbers"));
        assert!(err("quat:1,0,inf,0").contains("only finite numbers"));
        assert!(err("euler:ZXZ").contains("euler:SEQ:a,b,c"));
        assert!(err("euler:ZQZ:1,2,3").contains("`Q` is not an axis"));
        assert!(err("euler:ZxZ:1,2,3").contains("mixes upper and lower case"));
        assert!(err("matrix:1,2,3").contains("needs 9 numbers"));
    }

    #[test]
    fn errors_are_typed() {
        assert_eq!(
            "quat:1,0,x,0".parse::<RotationSpec>(),
            Err(SpecError::NotANumber {
                kind: "quat".into(),
                position: 3,
                of: 4,
                text: "x".into()
            })
        );
        assert_eq!(
            "euler:ZQZ:1,2,3".parse::<RotationSpec>(),
            Err(SpecError::Sequence(EulerSequenceError::Letter('Q')))
        );
        assert!(matches!(
            "rotx:1 * scale:1".parse::<TransformSpec>(),
            Err(SpecError::InFactor {
                position: 2,
                of: 2,
                ..
            })
        ));
    }

    #[test]
    fn domain_errors_come_from_the_conversion() {
        let zero: RotationSpec = "quat:0,0,0,0".parse().expect("parses");
        assert!(
            zero.rotation()
                .expect_err("zero")
                .to_string()
                .contains("zero quaternion")
        );
        let mirror: RotationSpec = "matrix:1,0,0,0,1,0,0,0,-1".parse().expect("parses");
        assert!(
            mirror
                .rotation()
                .expect_err("mirror")
                .to_string()
                .contains("reflection")
        );
        let axis: RotationSpec = "axis:0,0,0,30".parse().expect("parses");
        assert!(
            axis.rotation()
                .expect_err("zero axis")
                .to_string()
                .contains("zero vector")
        );
        let (_, warnings) = "quat:2,0,0,0"
            .parse::<RotationSpec>()
            .expect("parses")
            .rotation()
            .expect("normalises");
        assert!(warnings[0].contains("normalised"));
    }

    #[test]
    fn transforms_compose_in_written_order_and_name_the_bad_factor() {
        let spec: TransformSpec = "rotz:90 * translate:1,0,0".parse().expect("parses");
        let p = spec.matrix().expect("valid").transform_point3(DVec3::ZERO);
        assert!(
            (p - DVec3::Y).length() < 1e-15,
            "translate first, then rotate: {p}"
        );
        assert_eq!(spec.to_string().parse::<TransformSpec>(), Ok(spec));
        let e = "scale:1,2,3 * shearz:1"
            .parse::<TransformSpec>()
            .expect_err("bad");
        assert!(
            e.to_string().contains("factor 2 of 2") && e.to_string().contains("needs 2 numbers"),
            "{e}"
        );
        assert!(
            "rotx:10 * "
                .parse::<TransformSpec>()
                .expect_err("bad")
                .to_string()
                .contains("empty")
        );
        assert!(
            "spin:10"
                .parse::<TransformSpec>()
                .expect_err("bad")
                .to_string()
                .contains("unknown transform")
        );
    }
}
