//! `quat:`, `matrix:`, `axis:`, `rotvec:` and `euler:` specs.

use super::numbers::{list, no_rotation, numbers, split_kind};
use super::{RotationProblem, SpecError, SpecWarning};
use crate::euler::EulerSequence;
use crate::matrix_check::OrthonormalityReport;
use crate::rotation::Rotation;
use glam::{DMat3, DVec3};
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
    /// Reads `text` as a spec and keeps it only if it names a rotation:
    /// what a typed or linked key needs (a zero quaternion parses, but is
    /// no rotation).
    ///
    /// ```
    /// # use gimbal_math::spec::RotationSpec;
    /// assert!(RotationSpec::parse_rotation("axis:0,0,1,90").is_ok());
    /// assert!(RotationSpec::parse_rotation("quat:0,0,0,0").is_err());
    /// ```
    ///
    /// # Errors
    /// Text that is no spec, or a spec that names no rotation.
    pub fn parse_rotation(text: &str) -> Result<Self, SpecError> {
        let spec: Self = text.parse()?;
        spec.rotation()?;
        Ok(spec)
    }

    /// The rotation, and warnings about what was adjusted (a quaternion
    /// normalised, a matrix projected).
    ///
    /// # Errors
    /// A zero quaternion or axis, or a matrix that is no rotation.
    pub fn rotation(&self) -> Result<(Rotation, Vec<SpecWarning>), SpecError> {
        let mut warnings = Vec::new();
        let quat_problem = |kind| move |e| no_rotation(kind, RotationProblem::Quat(e));
        let rotation = match *self {
            Self::Quat([w, x, y, z]) => {
                let q = glam::DQuat::from_xyzw(x, y, z, w);
                let length = q.length();
                if (length - 1.0).abs() > 1e-12 && length > 0.0 {
                    warnings.push(SpecWarning::Normalised { length });
                }
                Rotation::from_quat(q).map_err(quat_problem("quat"))?
            }
            Self::Matrix(m) => {
                let matrix = DMat3::from_cols_array(&m).transpose();
                let (rotation, report) = Rotation::from_matrix(matrix)
                    .map_err(|e| no_rotation("matrix", RotationProblem::Matrix(e)))?;
                if !report.is_orthonormal() {
                    warnings.push(SpecWarning::Projected {
                        orthogonality_error: report.orthogonality_error,
                    });
                }
                rotation
            }
            Self::AxisAngle { axis, angle_deg } => {
                Rotation::from_axis_angle(axis, angle_deg.to_radians())
                    .map_err(|_| no_rotation("axis", RotationProblem::ZeroAxis))?
            }
            Self::RotVec(v) => Rotation::from_rotvec(v).map_err(quat_problem("rotvec"))?,
            Self::Euler {
                sequence,
                angles_deg,
            } => Rotation::from_euler(sequence, angles_deg.map(f64::to_radians))
                .map_err(quat_problem("euler"))?,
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
