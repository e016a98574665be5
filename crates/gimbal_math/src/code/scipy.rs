//! scipy's `Rotation`: `from_euler` takes all 24 conventions by the names
//! Gimbal uses (uppercase intrinsic, lowercase extrinsic).

use super::Fact;
use super::literal::{grouped, literal, literals, rows};
use super::{Holds, Library, Snippet, Source, comments};
use crate::export::Representation;

pub(super) fn snippet(source: &Source) -> Snippet {
    let rotation = &source.rotation;
    let mut facts: Vec<Fact> = Vec::new();
    let body = match source.representation {
        Representation::Quaternion => {
            let q = rotation.quat();
            format!(
                "r = R.from_quat([{}])  # x, y, z, w",
                literals(&[q.x, q.y, q.z, q.w])
            )
        }
        Representation::Matrix | Representation::Matrix4 => {
            if source.representation == Representation::Matrix4 {
                facts.push(Fact::NoFourByFour);
            }
            format!(
                "r = R.from_matrix([\n    {},\n])",
                grouped(&rows(&rotation.matrix()), 3, "[", "]", ",\n    ")
            )
        }
        Representation::AxisAngle => {
            let (axis, degrees) = source.axis_degrees();
            format!(
                "r = R.from_rotvec({} * np.array([{}]), degrees=True)  # the angle times the unit axis",
                literal(degrees),
                literals(&axis.to_array())
            )
        }
        Representation::RotationVector => format!(
            "r = R.from_rotvec([{}])  # radians",
            literals(&rotation.rotvec().to_array())
        ),
        Representation::Euler(sequence) => {
            let angles = source.euler_degrees(sequence);
            format!(
                "r = R.from_euler('{sequence}', [{}], degrees=True)",
                literals(&angles)
            )
        }
    };
    Snippet {
        code: format!(
            "import numpy as np\nfrom scipy.spatial.transform import Rotation as R\n\n{}{body}\n",
            comments("#", Library::Scipy, &facts, source)
        ),
        holds: Holds::Quat,
    }
}

pub(super) fn program(snippet: &Snippet) -> String {
    format!(
        "# python3 prog.py (pip install scipy)\n{}\
         x, y, z, w = r.as_quat()\n\
         for row in r.as_matrix():\n    print(*(f\"{{v:.17g}}\" for v in row))\n\
         print(*(f\"{{v:.17g}}\" for v in (w, x, y, z)))\n",
        snippet.code
    )
}
