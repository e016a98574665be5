//! gl-matrix (JavaScript): `quat.fromEuler` for the twelve Tait–Bryan
//! conventions, a quaternion for the proper ones.

use super::Fact;
use super::literal::{columns, columns4, literal, literals};
use super::no_proper_orders;
use super::{Holds, IntrinsicTurns, Library, Snippet, Source, comments, reversed_note};
use crate::export::Representation;

pub(super) fn snippet(source: &Source) -> Snippet {
    let rotation = &source.rotation;
    let mut facts: Vec<Fact> = Vec::new();
    let quaternion = || {
        let q = rotation.quat();
        format!(
            "const q = quat.fromValues({});",
            literals(&[q.x, q.y, q.z, q.w])
        )
    };
    let (body, holds) = match source.representation {
        Representation::Quaternion => (quaternion(), Holds::Quat),
        Representation::Matrix => (
            format!(
                "const r = mat3.fromValues({});",
                literals(&columns(&rotation.matrix()))
            ),
            Holds::Mat3,
        ),
        Representation::Matrix4 => (
            format!(
                "const m = mat4.fromValues({});",
                literals(&columns4(&rotation.matrix()))
            ),
            Holds::Mat4,
        ),
        Representation::AxisAngle | Representation::RotationVector => {
            let (axis, degrees) = source.axis_angle_written(&mut facts);
            (
                format!(
                    "const q = quat.setAxisAngle(quat.create(), [{}], glMatrix.toRadian({}));",
                    literals(&axis.to_array()),
                    literal(degrees)
                ),
                Holds::Quat,
            )
        }
        Representation::Euler(sequence) => {
            let turns = IntrinsicTurns::of(source, sequence);
            match turns.by_axis() {
                Some(by_axis) => {
                    facts.push(Fact::GlMatrixEuler {
                        order: turns.order(),
                    });
                    facts.extend(reversed_note(sequence));
                    (
                        format!(
                            "const q = quat.fromEuler(quat.create(), {}, '{}');",
                            literals(&by_axis),
                            turns.order().to_ascii_lowercase()
                        ),
                        Holds::Quat,
                    )
                }
                None => {
                    facts.push(no_proper_orders(Library::GlMatrix, sequence));
                    (quaternion(), Holds::Quat)
                }
            }
        }
    };
    Snippet {
        code: format!(
            "import {{ glMatrix, mat3, mat4, quat }} from 'gl-matrix';\n\n{}glMatrix.setMatrixArrayType(Array);\n{body}\n",
            comments("//", Library::GlMatrix, &facts, source)
        ),
        holds,
    }
}

pub(super) fn program(snippet: &Snippet) -> String {
    let read_back = match snippet.holds {
        Holds::Quat => "const r = mat3.fromQuat(mat3.create(), q);",
        Holds::Mat3 => "const q = quat.fromMat3(quat.create(), r);",
        Holds::Mat4 | Holds::Euler => {
            "const r = mat3.fromMat4(mat3.create(), m);\nconst q = quat.fromMat3(quat.create(), r);"
        }
    };
    format!(
        "// node prog.mjs, in a folder with: npm install gl-matrix\n{}\n{read_back}\n\
         const f = (v) => v.toPrecision(17);\n\
         for (let row = 0; row < 3; row++) console.log(f(r[row]), f(r[row + 3]), f(r[row + 6])); // column by column\n\
         console.log(f(q[3]), f(q[0]), f(q[1]), f(q[2]));\n",
        snippet.code
    )
}
