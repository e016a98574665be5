//! glm (C++): double-precision types, so that every digit survives.

use super::Fact;
use super::literal::{columns, columns4, literal, literals};
use super::{Holds, IntrinsicTurns, Library, Snippet, Source, comments, indent, reversed_note};
use crate::export::Representation;

pub(super) fn snippet(source: &Source) -> Snippet {
    let rotation = &source.rotation;
    let mut facts: Vec<Fact> = Vec::new();
    let (body, holds) = match source.representation {
        Representation::Quaternion => {
            let q = rotation.quat();
            (
                format!("glm::dquat q({});", literals(&[q.w, q.x, q.y, q.z])),
                Holds::Quat,
            )
        }
        Representation::Matrix => (
            format!("glm::dmat3 r({});", literals(&columns(&rotation.matrix()))),
            Holds::Mat3,
        ),
        Representation::Matrix4 => (
            format!("glm::dmat4 m({});", literals(&columns4(&rotation.matrix()))),
            Holds::Mat4,
        ),
        Representation::AxisAngle | Representation::RotationVector => {
            let (axis, degrees) = source.axis_angle_written(&mut facts);
            (
                format!(
                    "glm::dquat q = glm::angleAxis(glm::radians({}), glm::dvec3({}));",
                    literal(degrees),
                    literals(&axis.to_array())
                ),
                Holds::Quat,
            )
        }
        Representation::Euler(sequence) => {
            let turns = IntrinsicTurns::of(source, sequence);
            facts.push(Fact::GlmEuler {
                order: turns.order(),
            });
            facts.extend(reversed_note(sequence));
            let [a, b, c] = turns.degrees.map(literal);
            (
                format!(
                    "glm::dmat4 m = glm::eulerAngle{}(glm::radians({a}), glm::radians({b}), glm::radians({c}));",
                    turns.order()
                ),
                Holds::Mat4,
            )
        }
    };
    Snippet {
        code: format!("{}{body}\n", comments("//", Library::Glm, &facts, source)),
        holds,
    }
}

pub(super) fn program(snippet: &Snippet) -> String {
    let read_back = match snippet.holds {
        Holds::Quat => "glm::dmat3 r = glm::mat3_cast(q);",
        Holds::Mat3 => "glm::dquat q = glm::quat_cast(r);",
        Holds::Mat4 | Holds::Euler => "glm::dmat3 r(m);\n    glm::dquat q = glm::quat_cast(r);",
    };
    format!(
        "// g++ -std=c++17 prog.cpp && ./a.out (Debian: libglm-dev)\n\
         #define GLM_ENABLE_EXPERIMENTAL\n\
         #include <cstdio>\n\
         #include <glm/glm.hpp>\n\
         #include <glm/gtc/quaternion.hpp>\n\
         #include <glm/gtx/euler_angles.hpp>\n\n\
         int main() {{\n{}\n    {read_back}\n\
         \x20   for (int row = 0; row < 3; ++row) {{\n\
         \x20       std::printf(\"%.17g %.17g %.17g\\n\", r[0][row], r[1][row], r[2][row]);\n\
         \x20   }}\n\
         \x20   std::printf(\"%.17g %.17g %.17g %.17g\\n\", q.w, q.x, q.y, q.z);\n\
         }}\n",
        indent(&snippet.code, "    ")
    )
}
