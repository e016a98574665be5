//! A rotation written for somewhere else: LaTeX for slides and notes, and
//! code for glam (Rust) and scipy (Python).
//!
//! Code carries every digit (Rust's shortest round-trip form of each `f64`),
//! so that it rebuilds exactly the rotation shown; LaTeX carries the decimals
//! the UI shows, since it is read by people. Mind scipy's quaternion order:
//! `Rotation.from_quat` takes `[x, y, z, w]`, scalar last.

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

/// Every digit of `v`, with `-0` written as `0`, and a `.0` on whole numbers
/// so the text is a float literal in Rust and Python.
fn literal(v: f64) -> String {
    let v = if v == 0.0 { 0.0 } else { v };
    format!("{v:?}")
}

fn literals(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| literal(*v))
        .collect::<Vec<_>>()
        .join(", ")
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

/// glam's `EulerRot` variant of `sequence`: `XYZ` intrinsic, `XYZEx` extrinsic.
#[must_use]
pub fn glam_euler_rot(sequence: EulerSequence) -> String {
    let upper = sequence.name().to_uppercase();
    match sequence.frame() {
        Frame::Intrinsic => upper,
        Frame::Extrinsic => format!("{upper}Ex"),
    }
}

/// Rust code that builds `rotation` with glam's `f64` types.
///
/// ```
/// # use gimbal_math::export::{glam_code, Representation};
/// # use gimbal_math::rotation::Rotation;
/// let code = glam_code(&Rotation::IDENTITY, Representation::Quaternion);
/// assert_eq!(code, "let q = glam::DQuat::from_xyzw(0.0, 0.0, 0.0, 1.0);");
/// ```
#[must_use]
pub fn glam_code(rotation: &Rotation, representation: Representation) -> String {
    match representation {
        Representation::Quaternion => {
            let q = rotation.quat();
            format!(
                "let q = glam::DQuat::from_xyzw({});",
                literals(&[q.x, q.y, q.z, q.w])
            )
        }
        Representation::Matrix => format!(
            "// Column-major: the columns are the images of x, y and z.\nlet r = glam::DMat3::from_cols_array(&[{}]);",
            literals(&rotation.matrix().to_cols_array())
        ),
        Representation::Matrix4 => format!(
            "// Column-major.\nlet m = glam::DMat4::from_cols_array(&[{}]);",
            literals(&glam::DMat4::from_mat3(rotation.matrix()).to_cols_array())
        ),
        Representation::AxisAngle => {
            let aa = rotation.axis_angle();
            format!(
                "let q = glam::DQuat::from_axis_angle(glam::DVec3::new({}), {}_f64.to_radians());",
                literals(&aa.axis.to_array()),
                literal(aa.angle_rad.to_degrees())
            )
        }
        Representation::RotationVector => format!(
            "let q = glam::DQuat::from_scaled_axis(glam::DVec3::new({}));",
            literals(&rotation.rotvec().to_array())
        ),
        Representation::Euler(sequence) => {
            let [a, b, c] = rotation.euler(sequence).angles_rad.map(f64::to_degrees);
            format!(
                "let q = glam::DQuat::from_euler(glam::EulerRot::{}, {}_f64.to_radians(), {}_f64.to_radians(), {}_f64.to_radians());",
                glam_euler_rot(sequence),
                literal(a),
                literal(b),
                literal(c)
            )
        }
    }
}

/// Python code that builds `rotation` with `scipy.spatial.transform.Rotation`.
///
/// ```
/// # use gimbal_math::export::{scipy_code, Representation};
/// # use gimbal_math::rotation::Rotation;
/// let code = scipy_code(&Rotation::IDENTITY, Representation::Quaternion);
/// assert!(code.ends_with("R.from_quat([0.0, 0.0, 0.0, 1.0])  # x, y, z, w: scalar last"));
/// ```
#[must_use]
pub fn scipy_code(rotation: &Rotation, representation: Representation) -> String {
    let import = "from scipy.spatial.transform import Rotation as R\n";
    let body = match representation {
        Representation::Quaternion => {
            let q = rotation.quat();
            format!(
                "r = R.from_quat([{}])  # x, y, z, w: scalar last",
                literals(&[q.x, q.y, q.z, q.w])
            )
        }
        Representation::Matrix | Representation::Matrix4 => {
            let rows = rows3(&rotation.matrix());
            let rows = rows
                .iter()
                .map(|row| format!("[{}]", literals(row)))
                .collect::<Vec<_>>()
                .join(", ");
            format!("r = R.from_matrix([{rows}])")
        }
        Representation::AxisAngle => {
            let aa = rotation.axis_angle();
            format!(
                "import numpy as np\nr = R.from_rotvec(np.deg2rad({}) * np.array([{}]))",
                literal(aa.angle_rad.to_degrees()),
                literals(&aa.axis.to_array())
            )
        }
        Representation::RotationVector => format!(
            "r = R.from_rotvec([{}])  # radians",
            literals(&rotation.rotvec().to_array())
        ),
        Representation::Euler(sequence) => {
            let angles = rotation.euler(sequence).angles_rad.map(f64::to_degrees);
            format!(
                "r = R.from_euler('{sequence}', [{}], degrees=True)",
                literals(&angles)
            )
        }
    };
    format!("{import}{body}")
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{DQuat, EulerRot};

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
    fn literals_are_floats_with_every_digit() {
        assert_eq!(literal(1.0), "1.0");
        assert_eq!(literal(-0.0), "0.0");
        assert_eq!(literal(0.1 + 0.2), "0.30000000000000004");
        assert_eq!(literal(1e-20), "1e-20");
    }

    #[test]
    fn glam_euler_variants_mean_the_same_rotation() {
        let angles = [0.3, -0.7, 1.1];
        let variants = [
            ("XYZ", EulerRot::XYZ),
            ("ZYX", EulerRot::ZYX),
            ("ZXZ", EulerRot::ZXZ),
            ("XYZEx", EulerRot::XYZEx),
            ("ZYXEx", EulerRot::ZYXEx),
            ("YXYEx", EulerRot::YXYEx),
        ];
        for (name, variant) in variants {
            let sequence = EulerSequence::ALL
                .into_iter()
                .find(|s| glam_euler_rot(*s) == name)
                .expect("a sequence for each variant");
            let ours = Rotation::from_euler(sequence, angles).expect("finite");
            let glams = DQuat::from_euler(variant, angles[0], angles[1], angles[2]);
            assert!(
                ours.quat().dot(glams).abs() > 1.0 - 1e-14,
                "{sequence} vs glam {name}"
            );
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
