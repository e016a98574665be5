//! nalgebra (Rust): `from_euler_angles` is extrinsic x-y-z only, so other
//! conventions are products of turns.

use super::Fact;
use super::literal::{grouped, literal, literals, rows};
use super::{Holds, IntrinsicTurns, Library, Snippet, Source, comments, indent};
use crate::export::Representation;

fn axis(axis: crate::euler::Axis) -> &'static str {
    [
        "Vector3::x_axis()",
        "Vector3::y_axis()",
        "Vector3::z_axis()",
    ][axis.index()]
}

pub(super) fn snippet(source: &Source) -> Snippet {
    let rotation = &source.rotation;
    let mut facts: Vec<Fact> = Vec::new();
    let (body, holds) = match source.representation {
        Representation::Quaternion => {
            let q = rotation.quat();
            (
                format!(
                    "let q = UnitQuaternion::new_unchecked(Quaternion::new({}));",
                    literals(&[q.w, q.x, q.y, q.z])
                ),
                Holds::Quat,
            )
        }
        Representation::Matrix | Representation::Matrix4 => (
            format!(
                "let r = Rotation3::from_matrix_unchecked(Matrix3::new(\n    {},\n));",
                grouped(&rows(&rotation.matrix()), 3, "", "", ",\n    ")
            ),
            Holds::Mat3,
        ),
        Representation::AxisAngle => {
            let (axis, degrees) = source.axis_degrees();
            (
                format!(
                    "let q = UnitQuaternion::from_axis_angle(\n    &Unit::new_normalize(Vector3::new({})),\n    {}_f64.to_radians(),\n);",
                    literals(&axis.to_array()),
                    literal(degrees)
                ),
                Holds::Quat,
            )
        }
        Representation::RotationVector => (
            format!(
                "let q = UnitQuaternion::from_scaled_axis(Vector3::new({}));",
                literals(&rotation.rotvec().to_array())
            ),
            Holds::Quat,
        ),
        Representation::Euler(sequence) => {
            let turns = IntrinsicTurns::of(source, sequence);
            facts.extend(turns.product_facts(sequence));
            let product = turns
                .axes
                .iter()
                .zip(turns.degrees)
                .map(|(a, degrees)| {
                    format!(
                        "UnitQuaternion::from_axis_angle(&{}, {}_f64.to_radians())",
                        axis(*a),
                        literal(degrees)
                    )
                })
                .collect::<Vec<_>>()
                .join("\n    * ");
            (format!("let q = {product};"), Holds::Quat)
        }
    };
    Snippet {
        code: format!(
            "use nalgebra::{{Matrix3, Quaternion, Rotation3, Unit, UnitQuaternion, Vector3}};\n\n{}{body}\n",
            comments("//", Library::Nalgebra, &facts, source)
        ),
        holds,
    }
}

pub(super) fn program(snippet: &Snippet) -> String {
    let read_back = match snippet.holds {
        Holds::Mat3 | Holds::Mat4 => "let q = UnitQuaternion::from_rotation_matrix(&r);",
        _ => "let r = q.to_rotation_matrix();",
    };
    let (uses, body) = snippet
        .code
        .split_once("\n\n")
        .unwrap_or(("", snippet.code.as_str()));
    format!(
        "// cargo run, with nalgebra = \"0.33\" in Cargo.toml's [dependencies]\n\
         #![allow(unused_imports)]\n{uses}\n\n\
         fn main() {{\n{}\n    {read_back}\n\
         \x20   for row in 0..3 {{\n\
         \x20       println!(\"{{:?}} {{:?}} {{:?}}\", r[(row, 0)], r[(row, 1)], r[(row, 2)]);\n\
         \x20   }}\n\
         \x20   println!(\"{{:?}} {{:?}} {{:?}} {{:?}}\", q.w, q.i, q.j, q.k);\n\
         }}\n",
        indent(body, "    ")
    )
}
