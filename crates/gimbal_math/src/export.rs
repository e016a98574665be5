//! A rotation written for somewhere else: Gimbal's text format, and LaTeX
//! for slides and notes ([`crate::code`] writes it for libraries).
//!
//! LaTeX carries the decimals the UI shows, since it is read by people; the
//! text format carries every digit, so that it parses back to the rotation.

use crate::euler::{EulerSequence, Frame};
use crate::format::{fixed, rows3};
use crate::rotation::Rotation;
use crate::spec::RotationSpec;

/// Which representation to write.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Representation {
    /// The unit quaternion `w + xi + yj + zk`.
    Quaternion,
    /// The 3×3 matrix.
    Matrix,
    /// The homogeneous 4×4 matrix (no translation).
    Matrix4,
    /// Axis and angle.
    AxisAngle,
    /// The rotation vector, radians.
    RotationVector,
    /// Euler angles in a convention.
    Euler(EulerSequence),
}

/// `rotation` in Gimbal's text format, written as `representation`
/// (`quat:…`, `matrix:…`, `axis:…`, `rotvec:…`, `euler:SEQ:…`; the 4×4 form
/// is written as its 3×3 rotation). Every digit is kept, so it parses back
/// to the same rotation.
///
/// ```
/// # use gimbal_math::export::{spec, Representation};
/// # use gimbal_math::rotation::Rotation;
/// assert_eq!(spec(&Rotation::IDENTITY, Representation::Quaternion).to_string(), "quat:1,0,0,0");
/// ```
#[must_use]
pub fn spec(rotation: &Rotation, representation: Representation) -> RotationSpec {
    match representation {
        Representation::Quaternion => {
            let q = rotation.quat();
            RotationSpec::Quat([q.w, q.x, q.y, q.z])
        }
        Representation::Matrix | Representation::Matrix4 => {
            RotationSpec::Matrix(rotation.matrix().transpose().to_cols_array())
        }
        Representation::AxisAngle => {
            let aa = rotation.axis_angle();
            RotationSpec::AxisAngle {
                axis: aa.axis,
                angle_deg: aa.angle_rad.to_degrees(),
            }
        }
        Representation::RotationVector => RotationSpec::RotVec(rotation.rotvec()),
        Representation::Euler(sequence) => RotationSpec::Euler {
            sequence,
            angles_deg: rotation.euler(sequence).angles_rad.map(f64::to_degrees),
        },
    }
}

impl RotationSpec {
    /// The representation this spec is written in.
    #[must_use]
    pub fn representation(&self) -> Representation {
        match self {
            Self::Quat(_) => Representation::Quaternion,
            Self::Matrix(_) => Representation::Matrix,
            Self::AxisAngle { .. } => Representation::AxisAngle,
            Self::RotVec(_) => Representation::RotationVector,
            Self::Euler { sequence, .. } => Representation::Euler(*sequence),
        }
    }
}

impl Representation {
    /// Every representation, the Euler angles in all 24 conventions.
    #[must_use]
    pub fn all() -> Vec<Self> {
        let mut all = vec![
            Self::Quaternion,
            Self::Matrix,
            Self::Matrix4,
            Self::AxisAngle,
            Self::RotationVector,
        ];
        all.extend(EulerSequence::ALL.map(Self::Euler));
        all
    }
}

/// `\begin{pmatrix} … \end{pmatrix}` of `rows`, entries with `decimals` digits.
#[must_use]
pub fn latex_matrix<const C: usize>(rows: &[[f64; C]], decimals: usize) -> String {
    let body = rows
        .iter()
        .map(|row| {
            row.iter()
                .map(|v| fixed(*v, decimals))
                .collect::<Vec<_>>()
                .join(" & ")
        })
        .collect::<Vec<_>>()
        .join(" \\\\\n  ");
    format!("\\begin{{pmatrix}}\n  {body}\n\\end{{pmatrix}}")
}

/// The LaTeX of `rotation` in `representation`; angles in degrees.
///
/// ```
/// # use gimbal_math::export::{latex, Representation};
/// # use gimbal_math::rotation::Rotation;
/// let r = Rotation::from_axis_angle(glam::DVec3::Z, 90_f64.to_radians()).unwrap();
/// assert!(latex(&r, Representation::Matrix, 3).contains("0.000 & -1.000 & 0.000"));
/// ```
#[must_use]
pub fn latex(rotation: &Rotation, representation: Representation, decimals: usize) -> String {
    let f = |v: f64| fixed(v, decimals);
    match representation {
        Representation::Quaternion => {
            let q = rotation.quat();
            let sign = |v: f64| {
                let text = f(v);
                match text.strip_prefix('-') {
                    Some(rest) => format!("- {rest}"),
                    None => format!("+ {text}"),
                }
            };
            format!(
                "q = {} {}\\,\\mathbf{{i}} {}\\,\\mathbf{{j}} {}\\,\\mathbf{{k}}",
                f(q.w),
                sign(q.x),
                sign(q.y),
                sign(q.z)
            )
        }
        Representation::Matrix => {
            format!("R = {}", latex_matrix(&rows3(&rotation.matrix()), decimals))
        }
        Representation::Matrix4 => {
            let m = rotation.matrix();
            let rows: Vec<[f64; 4]> = (0..4)
                .map(|r| {
                    if r < 3 {
                        let row = m.row(r);
                        [row.x, row.y, row.z, 0.0]
                    } else {
                        [0.0, 0.0, 0.0, 1.0]
                    }
                })
                .collect();
            format!("M = {}", latex_matrix(&rows, decimals))
        }
        Representation::AxisAngle => {
            let aa = rotation.axis_angle();
            format!(
                "\\hat{{n}} = {},\\quad \\theta = {}^\\circ",
                latex_matrix(&[[aa.axis.x], [aa.axis.y], [aa.axis.z]], decimals),
                f(aa.angle_rad.to_degrees())
            )
        }
        Representation::RotationVector => {
            let v = rotation.rotvec();
            format!(
                "\\theta\\hat{{n}} = {}\\ \\text{{rad}}",
                latex_matrix(&[[v.x], [v.y], [v.z]], decimals)
            )
        }
        Representation::Euler(sequence) => {
            let angles = rotation.euler(sequence).angles_rad.map(f64::to_degrees);
            let frame = match sequence.frame() {
                Frame::Intrinsic => "intrinsic",
                Frame::Extrinsic => "extrinsic",
            };
            format!(
                "(\\theta_1, \\theta_2, \\theta_3) = ({}^\\circ, {}^\\circ, {}^\\circ)\\quad \\text{{({frame} {sequence})}}",
                f(angles[0]),
                f(angles[1]),
                f(angles[2])
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DQuat;

    #[test]
    fn specs_parse_back_to_the_same_rotation() {
        let rotation =
            Rotation::from_axis_angle(glam::DVec3::new(1.0, -2.0, 0.5), 2.0).expect("valid");
        for kind in Representation::all() {
            let text = spec(&rotation, kind).to_string();
            let (back, _) = text
                .parse::<RotationSpec>()
                .expect("parses")
                .rotation()
                .expect("a rotation");
            assert!(back.angle_to(&rotation) < 1e-12, "{text}");
        }
    }

    #[test]
    fn latex_quaternion_signs_read_as_written() {
        let q = Rotation::from_quat(DQuat::from_xyzw(-0.5, 0.5, -0.5, 0.5)).expect("unit");
        assert_eq!(
            latex(&q, Representation::Quaternion, 2),
            "q = 0.50 - 0.50\\,\\mathbf{i} + 0.50\\,\\mathbf{j} - 0.50\\,\\mathbf{k}"
        );
    }
}
