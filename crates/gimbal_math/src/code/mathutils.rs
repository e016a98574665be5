//! Blender's `mathutils` (Python): z up like Gimbal. Its `Euler` orders
//! are extrinsic (`'XYZ'` turns about x first), so an intrinsic Tait–Bryan
//! sequence is written with its order reversed; proper ones (ZXZ…) as a
//! quaternion.

use super::Fact;
use super::literal::{grouped, literal, literals, rows, rows4};
use super::no_proper_orders;
use super::{Holds, IntrinsicTurns, Library, Snippet, Source, comments, indent};
use crate::export::Representation;

fn radians(degrees: f64) -> String {
    format!("math.radians({})", literal(degrees))
}

pub(super) fn snippet(source: &Source) -> Snippet {
    let rotation = &source.rotation;
    let mut facts: Vec<Fact> = Vec::new();
    let quaternion = || {
        let q = rotation.quat();
        format!("q = Quaternion(({}))", literals(&[q.w, q.x, q.y, q.z]))
    };
    let (body, holds) = match source.representation {
        Representation::Quaternion => (quaternion(), Holds::Quat),
        Representation::Matrix => (
            format!(
                "r = Matrix((\n    {},\n))",
                grouped(&rows(&rotation.matrix()), 3, "(", ")", ",\n    ")
            ),
            Holds::Mat3,
        ),
        Representation::Matrix4 => (
            format!(
                "m = Matrix((\n    {},\n))",
                grouped(&rows4(&rotation.matrix()), 4, "(", ")", ",\n    ")
            ),
            Holds::Mat4,
        ),
        Representation::AxisAngle | Representation::RotationVector => {
            let (axis, degrees) = source.axis_degrees();
            (
                format!(
                    "q = Quaternion(Vector(({})), {})",
                    literals(&axis.to_array()),
                    radians(degrees)
                ),
                Holds::Quat,
            )
        }
        Representation::Euler(sequence) => {
            let turns = IntrinsicTurns::of(source, sequence);
            match turns.by_axis() {
                Some(by_axis) => {
                    let order: String = turns.order().chars().rev().collect();
                    facts.push(Fact::BlenderEuler {
                        order: order.clone(),
                        intrinsic: turns.order(),
                    });
                    (
                        format!(
                            "e = Euler(({}), '{order}')",
                            by_axis.map(radians).join(", ")
                        ),
                        Holds::Euler,
                    )
                }
                None => {
                    facts.push(no_proper_orders(Library::Blender, sequence));
                    (quaternion(), Holds::Quat)
                }
            }
        }
    };
    Snippet {
        code: format!(
            "import math\nfrom mathutils import Euler, Matrix, Quaternion, Vector\n\n{}{body}\n",
            comments("#", Library::Blender, &facts, source)
        ),
        holds,
    }
}

pub(super) fn program(snippet: &Snippet) -> String {
    let read_back = match snippet.holds {
        Holds::Quat => "r = q.to_matrix()",
        Holds::Mat3 => "q = r.to_quaternion()",
        Holds::Mat4 => "r = m.to_3x3()\nq = r.to_quaternion()",
        Holds::Euler => "r = e.to_matrix()\nq = e.to_quaternion()",
    };
    format!(
        "# python3 prog.py, or in Blender's Python console. mathutils for Python 3.11:\n\
         # CFLAGS=-D__LITTLE_ENDIAN__ pip install mathutils==3.3.0 (without the flag GCC's\n\
         # build refuses every Euler order); for Python 3.13: pip install mathutils\n{}\n{read_back}\n\
         for row in r:\n    print(*(f\"{{v:.17g}}\" for v in row))\n\
         print(*(f\"{{v:.17g}}\" for v in (q.w, q.x, q.y, q.z)))\n",
        indent(&snippet.code, "")
    )
}
