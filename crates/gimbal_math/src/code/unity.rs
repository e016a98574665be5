//! Unity (C#): always in Unity's own frame, left-handed with y up, and in
//! `float`. Its Euler order is fixed (z, then x, then y, about the world's
//! axes), so Euler angles are that order's angles of the same rotation.

use super::Fact;
use super::literal::float_literals;
use super::{Holds, Library, Snippet, Source, comments, indent};
use crate::euler::EulerSequence;
use crate::export::Representation;
use glam::DMat3;

/// Unity's `Quaternion.Euler(x, y, z)`: z first, then x, then y, about the
/// world's axes: extrinsic z-x-y.
fn unity_euler() -> EulerSequence {
    EulerSequence::parse("zxy").unwrap_or(EulerSequence::ALL[0])
}

fn vector4(values: &[f64]) -> String {
    format!("new Vector4({})", float_literals(values))
}

pub(super) fn snippet(source: &Source) -> Snippet {
    let rotation = &source.rotation;
    let mut facts: Vec<Fact> = Vec::new();
    let (body, holds) = match source.representation {
        Representation::Quaternion => {
            let q = rotation.quat();
            (
                format!(
                    "Quaternion q = new Quaternion({});",
                    float_literals(&[q.x, q.y, q.z, q.w])
                ),
                Holds::Quat,
            )
        }
        Representation::Matrix | Representation::Matrix4 => {
            let m: DMat3 = rotation.matrix();
            let columns = [m.x_axis, m.y_axis, m.z_axis]
                .map(|c| vector4(&[c.x, c.y, c.z, 0.0]))
                .join(",\n    ");
            (
                format!(
                    "Matrix4x4 m = new Matrix4x4(\n    {columns},\n    {});",
                    vector4(&[0.0, 0.0, 0.0, 1.0])
                ),
                Holds::Mat4,
            )
        }
        Representation::AxisAngle | Representation::RotationVector => {
            let (axis, degrees) = source.axis_degrees();
            (
                format!(
                    "Quaternion q = Quaternion.AngleAxis({}, new Vector3({}));",
                    float_literals(&[degrees]),
                    float_literals(&axis.to_array())
                ),
                Holds::Quat,
            )
        }
        Representation::Euler(sequence) => {
            let [z, x, y] = rotation
                .euler(unity_euler())
                .angles_rad
                .map(f64::to_degrees);
            facts.push(Fact::UnityEuler {
                sequence: sequence.name(),
            });
            (
                format!(
                    "Quaternion q = Quaternion.Euler({});",
                    float_literals(&[x, y, z])
                ),
                Holds::Quat,
            )
        }
    };
    Snippet {
        code: format!("{}{body}\n", comments("//", Library::Unity, &facts, source)),
        holds,
    }
}

pub(super) fn program(snippet: &Snippet) -> String {
    let read_back = match snippet.holds {
        Holds::Quat => "Matrix4x4 r = Matrix4x4.Rotate(q);",
        _ => "Matrix4x4 r = m;\n        Quaternion q = m.rotation;",
    };
    format!(
        "// A script for a GameObject: Unity logs the matrix and the quaternion on Start.\n\
         using UnityEngine;\n\n\
         public class GimbalRotation : MonoBehaviour\n{{\n\
         \x20   static string F(float v) => ((double)v).ToString(\"G17\");\n\n\
         \x20   void Start()\n    {{\n{}\n        {read_back}\n\
         \x20       for (int row = 0; row < 3; row++)\n\
         \x20           Debug.Log($\"{{F(r[row, 0])}} {{F(r[row, 1])}} {{F(r[row, 2])}}\");\n\
         \x20       Debug.Log($\"{{F(q.w)}} {{F(q.x)}} {{F(q.y)}} {{F(q.z)}}\");\n\
         \x20   }}\n}}\n",
        indent(&snippet.code, "        ")
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::code::{CodeFrame, Library, snippet};
    use crate::rotation::Rotation;
    use glam::{DQuat, DVec3};

    /// The `…f` literals of `code`, in order.
    fn floats(code: &str) -> Vec<f64> {
        code.lines()
            .filter(|line| !line.starts_with("//"))
            .flat_map(|line| line.split(|c: char| !(c.is_ascii_digit() || "-.ef".contains(c))))
            .filter_map(|word| word.strip_suffix('f')?.parse().ok())
            .collect()
    }

    /// What Unity builds from the snippet, by its documented API: the
    /// quaternion's fields, `AngleAxis`'s angle about an axis, `Euler`'s
    /// turns about z, then x, then y, the matrix's columns.
    fn unity_builds(snippet: &str) -> DMat3 {
        let code: String = snippet
            .lines()
            .filter(|line| !line.starts_with("//"))
            .collect();
        let n = floats(&code);
        let deg = f64::to_radians;
        if code.contains("new Quaternion(") {
            DMat3::from_quat(DQuat::from_xyzw(n[0], n[1], n[2], n[3]))
        } else if code.contains("AngleAxis") {
            DMat3::from_axis_angle(
                DVec3::new(n[1], n[2], n[3])
                    .try_normalize()
                    .expect("an axis"),
                deg(n[0]),
            )
        } else if code.contains("Quaternion.Euler") {
            DMat3::from_rotation_y(deg(n[1]))
                * DMat3::from_rotation_x(deg(n[0]))
                * DMat3::from_rotation_z(deg(n[2]))
        } else {
            DMat3::from_cols(
                DVec3::new(n[0], n[1], n[2]),
                DVec3::new(n[4], n[5], n[6]),
                DVec3::new(n[8], n[9], n[10]),
            )
        }
    }

    #[test]
    fn unity_builds_gimbals_rotation_in_its_own_frame() {
        // Unity's (x, y, z) is Gimbal's (x, z, y): the mirror M.
        let mirror = DMat3::from_cols(DVec3::X, DVec3::Z, DVec3::Y);
        for rotation in [
            Rotation::from_axis_angle(DVec3::new(0.3, -1.0, 2.0), 2.1),
            Rotation::from_axis_angle(DVec3::new(1.0, 1.0, 0.0), std::f64::consts::PI),
            Rotation::from_euler(
                EulerSequence::parse("ZYX").expect("valid"),
                [0.2, std::f64::consts::FRAC_PI_2, -0.4],
            ),
        ] {
            let rotation = rotation.expect("valid");
            for representation in Representation::all() {
                let code = snippet(Library::Unity, &rotation, representation, CodeFrame::ZUp)
                    .expect("code");
                let in_gimbal = mirror * unity_builds(&code) * mirror;
                let off = (in_gimbal - rotation.matrix())
                    .to_cols_array()
                    .iter()
                    .map(|d| d.abs())
                    .fold(0.0, f64::max);
                assert!(off < 1e-6, "{representation:?}: off by {off:e}\n{code}");
            }
        }
    }
}
