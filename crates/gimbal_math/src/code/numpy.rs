//! numpy: no rotation types, so the rotation as its matrix, row by row.

use super::literal::{grouped, rows, rows4};
use super::{Holds, Library, Snippet, Source, comments};
use crate::export::Representation;

pub(super) fn snippet(source: &Source) -> Snippet {
    let m = source.rotation.matrix();
    let (body, holds) = match source.representation {
        Representation::Matrix4 => (
            format!(
                "m = np.array([\n    {},\n])",
                grouped(&rows4(&m), 4, "[", "]", ",\n    ")
            ),
            Holds::Mat4,
        ),
        _ => (
            format!(
                "r = np.array([\n    {},\n])",
                grouped(&rows(&m), 3, "[", "]", ",\n    ")
            ),
            Holds::Mat3,
        ),
    };
    Snippet {
        code: format!(
            "import numpy as np\n\n{}{body}\n",
            comments("#", Library::Numpy, &[], source)
        ),
        holds,
    }
}

/// The quaternion of a rotation matrix in numpy (Shepperd's method: the
/// largest of four candidates first, so that no digit is lost near 180°).
const QUATERNION: &str =
    "# numpy has no quaternion: this one from the matrix, by Shepperd's method.
t = np.trace(r)
k = int(np.argmax([1 + t, 1 + 2 * r[0, 0] - t, 1 + 2 * r[1, 1] - t, 1 + 2 * r[2, 2] - t]))
if k == 0:
    s = 2 * np.sqrt(1 + t)
    w, x, y, z = s / 4, (r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s
elif k == 1:
    s = 2 * np.sqrt(1 + 2 * r[0, 0] - t)
    w, x, y, z = (r[2, 1] - r[1, 2]) / s, s / 4, (r[0, 1] + r[1, 0]) / s, (r[0, 2] + r[2, 0]) / s
elif k == 2:
    s = 2 * np.sqrt(1 + 2 * r[1, 1] - t)
    w, x, y, z = (r[0, 2] - r[2, 0]) / s, (r[0, 1] + r[1, 0]) / s, s / 4, (r[1, 2] + r[2, 1]) / s
else:
    s = 2 * np.sqrt(1 + 2 * r[2, 2] - t)
    w, x, y, z = (r[1, 0] - r[0, 1]) / s, (r[0, 2] + r[2, 0]) / s, (r[1, 2] + r[2, 1]) / s, s / 4
";

pub(super) fn program(snippet: &Snippet) -> String {
    let take = if snippet.holds == Holds::Mat4 {
        "r = m[:3, :3]\n"
    } else {
        ""
    };
    format!(
        "# python3 prog.py (pip install numpy)\n{}{take}{QUATERNION}\
         for row in r:\n    print(*(f\"{{v:.17g}}\" for v in row))\n\
         print(*(f\"{{v:.17g}}\" for v in (w, x, y, z)))\n",
        snippet.code
    )
}
