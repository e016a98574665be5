//! Eigen (C++), its Geometry module: `AngleAxisd` products for Euler
//! angles in any of the 24 conventions.

use super::Fact;
use super::literal::{grouped, literal, literals, rows, rows4};
use super::{Holds, IntrinsicTurns, Library, Snippet, Source, comments, indent};
use crate::export::Representation;

fn unit(axis: crate::euler::Axis) -> &'static str {
    [
        "Eigen::Vector3d::UnitX()",
        "Eigen::Vector3d::UnitY()",
        "Eigen::Vector3d::UnitZ()",
    ][axis.index()]
}

pub(super) fn snippet(source: &Source) -> Snippet {
    let rotation = &source.rotation;
    let mut facts: Vec<Fact> = Vec::new();
    let deg = "const double deg = EIGEN_PI / 180.0;\n";
    let (body, holds) = match source.representation {
        Representation::Quaternion => {
            let q = rotation.quat();
            (
                format!("Eigen::Quaterniond q({});", literals(&[q.w, q.x, q.y, q.z])),
                Holds::Quat,
            )
        }
        Representation::Matrix => (
            format!(
                "Eigen::Matrix3d r;\nr << {};",
                grouped(&rows(&rotation.matrix()), 3, "", "", ",\n     ")
            ),
            Holds::Mat3,
        ),
        Representation::Matrix4 => (
            format!(
                "Eigen::Matrix4d m;\nm << {};",
                grouped(&rows4(&rotation.matrix()), 4, "", "", ",\n     ")
            ),
            Holds::Mat4,
        ),
        Representation::AxisAngle | Representation::RotationVector => {
            let (axis, degrees) = source.axis_angle_written(&mut facts);
            (
                format!(
                    "{deg}Eigen::Quaterniond q(Eigen::AngleAxisd({} * deg, Eigen::Vector3d({})));",
                    literal(degrees),
                    literals(&axis.to_array())
                ),
                Holds::Quat,
            )
        }
        Representation::Euler(sequence) => {
            let turns = IntrinsicTurns::of(source, sequence);
            facts.extend(turns.product_facts(sequence));
            let product = turns
                .axes
                .iter()
                .zip(turns.degrees)
                .map(|(axis, degrees)| {
                    format!(
                        "Eigen::AngleAxisd({} * deg, {})",
                        literal(degrees),
                        unit(*axis)
                    )
                })
                .collect::<Vec<_>>()
                .join("\n    * ");
            (
                format!("{deg}Eigen::Quaterniond q = {product};"),
                Holds::Quat,
            )
        }
    };
    Snippet {
        code: format!("{}{body}\n", comments("//", Library::Eigen, &facts, source)),
        holds,
    }
}

pub(super) fn program(snippet: &Snippet) -> String {
    let read_back = match snippet.holds {
        Holds::Quat => "Eigen::Matrix3d r = q.toRotationMatrix();",
        Holds::Mat3 => "Eigen::Quaterniond q(r);",
        Holds::Mat4 | Holds::Euler => {
            "Eigen::Matrix3d r = m.topLeftCorner<3, 3>();\n    Eigen::Quaterniond q(r);"
        }
    };
    format!(
        "// g++ -std=c++17 prog.cpp $(pkg-config --cflags eigen3) && ./a.out (Debian: libeigen3-dev)\n\
         #include <cstdio>\n\
         #include <Eigen/Geometry>\n\n\
         int main() {{\n{}\n    {read_back}\n\
         \x20   for (int row = 0; row < 3; ++row) {{\n\
         \x20       std::printf(\"%.17g %.17g %.17g\\n\", r(row, 0), r(row, 1), r(row, 2));\n\
         \x20   }}\n\
         \x20   std::printf(\"%.17g %.17g %.17g %.17g\\n\", q.w(), q.x(), q.y(), q.z());\n\
         }}\n",
        indent(&snippet.code, "    ")
    )
}
