//! glam (Rust), its `f64` types: `from_euler` takes all 24 conventions.

use super::literal::{columns, columns4, literal, literals};
use super::{Holds, Library, Snippet, Source, comments, indent};
use crate::euler::Frame;
use crate::export::Representation;

/// glam's `EulerRot` variant of `sequence`: `XYZ` intrinsic, `XYZEx` extrinsic.
#[must_use]
pub fn euler_rot(sequence: crate::euler::EulerSequence) -> String {
    let upper = sequence.name().to_uppercase();
    match sequence.frame() {
        Frame::Intrinsic => upper,
        Frame::Extrinsic => format!("{upper}Ex"),
    }
}

pub(super) fn snippet(source: &Source) -> Snippet {
    let rotation = &source.rotation;
    let (body, holds) = match source.representation {
        Representation::Quaternion => {
            let q = rotation.quat();
            (
                format!(
                    "let q = glam::DQuat::from_xyzw({});",
                    literals(&[q.x, q.y, q.z, q.w])
                ),
                Holds::Quat,
            )
        }
        Representation::Matrix => (
            format!(
                "let r = glam::DMat3::from_cols_array(&[{}]);",
                literals(&columns(&rotation.matrix()))
            ),
            Holds::Mat3,
        ),
        Representation::Matrix4 => (
            format!(
                "let m = glam::DMat4::from_cols_array(&[{}]);",
                literals(&columns4(&rotation.matrix()))
            ),
            Holds::Mat4,
        ),
        Representation::AxisAngle => {
            let (axis, degrees) = source.axis_degrees();
            (
                format!(
                    "let q = glam::DQuat::from_axis_angle(glam::DVec3::new({}), {}_f64.to_radians());",
                    literals(&axis.to_array()),
                    literal(degrees)
                ),
                Holds::Quat,
            )
        }
        Representation::RotationVector => (
            format!(
                "let q = glam::DQuat::from_scaled_axis(glam::DVec3::new({}));",
                literals(&rotation.rotvec().to_array())
            ),
            Holds::Quat,
        ),
        Representation::Euler(sequence) => {
            let [a, b, c] = source.euler_degrees(sequence).map(literal);
            (
                format!(
                    "let q = glam::DQuat::from_euler(\n    glam::EulerRot::{},\n    {a}_f64.to_radians(),\n    {b}_f64.to_radians(),\n    {c}_f64.to_radians(),\n);",
                    euler_rot(sequence)
                ),
                Holds::Quat,
            )
        }
    };
    Snippet {
        code: format!("{}{body}\n", comments("//", Library::Glam, &[], source)),
        holds,
    }
}

pub(super) fn program(snippet: &Snippet) -> String {
    let read_back = match snippet.holds {
        Holds::Quat => "let r = glam::DMat3::from_quat(q);",
        Holds::Mat3 => "let q = glam::DQuat::from_mat3(&r);",
        Holds::Mat4 | Holds::Euler => {
            "let r = glam::DMat3::from_mat4(m);\n    let q = glam::DQuat::from_mat3(&r);"
        }
    };
    format!(
        "// cargo run, with glam = \"0.30\" in Cargo.toml's [dependencies]\n\
         fn main() {{\n{}\n    {read_back}\n\
         \x20   for row in 0..3 {{\n\
         \x20       let row = r.row(row);\n\
         \x20       println!(\"{{:?}} {{:?}} {{:?}}\", row.x, row.y, row.z);\n\
         \x20   }}\n\
         \x20   println!(\"{{:?}} {{:?}} {{:?}} {{:?}}\", q.w, q.x, q.y, q.z);\n\
         }}\n",
        indent(&snippet.code, "    ")
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::euler::EulerSequence;
    use crate::rotation::Rotation;
    use glam::{DQuat, EulerRot};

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
                .find(|s| euler_rot(*s) == name)
                .expect("a sequence for each variant");
            let ours = Rotation::from_euler(sequence, angles).expect("finite");
            let glams = DQuat::from_euler(variant, angles[0], angles[1], angles[2]);
            assert!(
                ours.quat().dot(glams).abs() > 1.0 - 1e-14,
                "{sequence} vs glam {name}"
            );
        }
    }
}
