//! three.js: `Euler` for the twelve Tait–Bryan conventions, a quaternion
//! for the proper ones (three.js has none of those).

use super::Fact;
use super::literal::{grouped, literal, literals, rows, rows4};
use super::no_proper_orders;
use super::{Holds, IntrinsicTurns, Library, Snippet, Source, comments, reversed_note};
use crate::export::Representation;

/// `degrees` as three.js converts it.
pub(super) fn radians(degrees: f64) -> String {
    format!("THREE.MathUtils.degToRad({})", literal(degrees))
}

pub(super) fn snippet(source: &Source) -> Snippet {
    let rotation = &source.rotation;
    let mut facts: Vec<Fact> = Vec::new();
    let quaternion = || {
        let q = rotation.quat();
        format!(
            "const q = new THREE.Quaternion({});",
            literals(&[q.x, q.y, q.z, q.w])
        )
    };
    let (body, holds) = match source.representation {
        Representation::Quaternion => (quaternion(), Holds::Quat),
        Representation::Matrix => (
            format!(
                "const r = new THREE.Matrix3().set(\n  {},\n);",
                grouped(&rows(&rotation.matrix()), 3, "", "", ",\n  ")
            ),
            Holds::Mat3,
        ),
        Representation::Matrix4 => (
            format!(
                "const m = new THREE.Matrix4().set(\n  {},\n);",
                grouped(&rows4(&rotation.matrix()), 4, "", "", ",\n  ")
            ),
            Holds::Mat4,
        ),
        Representation::AxisAngle | Representation::RotationVector => {
            let (axis, degrees) = source.axis_angle_written(&mut facts);
            (
                format!(
                    "const q = new THREE.Quaternion().setFromAxisAngle(\n  new THREE.Vector3({}),\n  {},\n);",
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
                    facts.extend(reversed_note(sequence));
                    facts.push(Fact::ThreeByAxis);
                    (
                        format!(
                            "const e = new THREE.Euler(\n  {},\n  '{}',\n);",
                            by_axis.map(radians).join(",\n  "),
                            turns.order()
                        ),
                        Holds::Euler,
                    )
                }
                None => {
                    facts.push(no_proper_orders(Library::Three, sequence));
                    (quaternion(), Holds::Quat)
                }
            }
        }
    };
    Snippet {
        code: format!(
            "import * as THREE from 'three';\n\n{}{body}\n",
            comments("//", Library::Three, &facts, source)
        ),
        holds,
    }
}

pub(super) fn program(snippet: &Snippet) -> String {
    let read_back = match snippet.holds {
        Holds::Quat => {
            "const r = new THREE.Matrix3().setFromMatrix4(new THREE.Matrix4().makeRotationFromQuaternion(q));"
        }
        Holds::Mat3 => {
            "const q = new THREE.Quaternion().setFromRotationMatrix(new THREE.Matrix4().setFromMatrix3(r));"
        }
        Holds::Mat4 => {
            "const q = new THREE.Quaternion().setFromRotationMatrix(m);\nconst r = new THREE.Matrix3().setFromMatrix4(m);"
        }
        Holds::Euler => {
            "const q = new THREE.Quaternion().setFromEuler(e);\nconst r = new THREE.Matrix3().setFromMatrix4(new THREE.Matrix4().makeRotationFromEuler(e));"
        }
    };
    format!(
        "// node prog.mjs, in a folder with: npm install three\n{}\n{read_back}\n\
         const f = (v) => v.toPrecision(17);\n\
         const [e0, e1, e2, e3, e4, e5, e6, e7, e8] = r.elements; // column by column\n\
         console.log(f(e0), f(e3), f(e6));\n\
         console.log(f(e1), f(e4), f(e7));\n\
         console.log(f(e2), f(e5), f(e8));\n\
         console.log(f(q.w), f(q.x), f(q.y), f(q.z));\n",
        snippet.code
    )
}
