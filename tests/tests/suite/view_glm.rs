//! `gimbal_math::view` against glm, Debian's `libglm-dev` built with g++
//! here: `lookAtRH`, `perspectiveRH_NO`/`_ZO`, `orthoRH_NO`/`_ZO` and
//! `projectNO`/`_ZO`, for cameras off the axes and an up that is not
//! orthogonal, narrow and wide fields of view, a far plane at 10⁶, both
//! projections and both depth ranges, and points inside, outside and
//! behind the eye. Every number agrees to 10⁻¹² relative.
//!
//! The view lesson's exercises too: for their first seeds, glm works the
//! right answer out from the given data, and the mistakes that are other
//! libraries' conventions (`lookAtLH`, `perspectiveLH_…`, the other depth
//! range, the camera's own matrix as `inverse(lookAtRH)`).

use gimbal_math::exercise::{Exercise, ExerciseId, GivenValue};
use gimbal_math::view::{Camera, DepthRange, Projection, trace};
use glam::DVec3;
use std::process::Command;

const CAMERAS: [([f64; 3], [f64; 3], [f64; 3]); 3] = [
    ([3.0, -4.0, 2.0], [0.5, 0.2, 0.4], [0.1, 0.3, 1.0]),
    ([-2.0, 1.0, 5.0], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
    ([0.0, -10.0, 0.0], [0.0, 0.0, 0.0], [1.0, 0.0, 1.0]),
];

/// (perspective?, fovy degrees or half-height, aspect, near, far).
const PROJECTIONS: [(bool, f64, f64, f64, f64); 5] = [
    (true, 60.0, 1.6, 0.1, 100.0),
    (true, 10.0, 0.5, 1.0, 1e6),
    (true, 150.0, 1.0, 0.5, 20.0),
    (false, 2.0, 1.3, 0.5, 20.0),
    (false, 0.25, 2.0, 0.1, 1e6),
];

const POINTS: [[f64; 3]; 5] = [
    [0.0, 0.0, 0.0],
    [1.0, 2.0, 3.0],
    [6.0, -8.0, 4.0],
    [50.0, 0.0, 0.0],
    [0.2, 0.1, 0.3],
];

const VIEWPORT: [f64; 2] = [1280.0, 720.0];

fn projection(p: (bool, f64, f64, f64, f64)) -> Projection {
    let (perspective, size, aspect, near, far) = p;
    if perspective {
        Projection::Perspective {
            fovy_rad: size.to_radians(),
            aspect,
            near,
            far,
        }
    } else {
        Projection::Orthographic {
            half_height: size,
            aspect,
            near,
            far,
        }
    }
}

/// The C++ that prints, for each camera, projection, range and point, glm's
/// view (16, by columns), projection (16) and then each point's clip (4)
/// and window (3) coordinates.
fn program() -> String {
    let v = |a: [f64; 3]| format!("glm::dvec3({:?}, {:?}, {:?})", a[0], a[1], a[2]);
    let mut body = String::new();
    for (eye, target, up) in CAMERAS {
        for p in PROJECTIONS {
            for zo in [false, true] {
                let (perspective, size, aspect, near, far) = p;
                let suffix = if zo { "ZO" } else { "NO" };
                let projection = if perspective {
                    format!(
                        "glm::perspectiveRH_{suffix}(glm::radians({size:?}), {aspect:?}, {near:?}, {far:?})"
                    )
                } else {
                    let right = size * aspect;
                    format!(
                        "glm::orthoRH_{suffix}({:?}, {right:?}, {:?}, {size:?}, {near:?}, {far:?})",
                        -right, -size
                    )
                };
                body.push_str(&format!(
                    "  {{\n    glm::dmat4 view = glm::lookAtRH({}, {}, {});\n    glm::dmat4 proj = {projection};\n    put(view); put(proj);\n",
                    v(eye),
                    v(target),
                    v(up)
                ));
                for point in POINTS {
                    body.push_str(&format!(
                        "    {{ glm::dvec3 p = {}; glm::dvec4 clip = proj * view * glm::dvec4(p, 1.0); put4(clip);\n      glm::dvec3 w = glm::project{suffix}(p, view, proj, glm::dvec4(0, 0, {:?}, {:?})); put3(w); }}\n",
                        v(point),
                        VIEWPORT[0],
                        VIEWPORT[1]
                    ));
                }
                body.push_str("  }\n");
            }
        }
    }
    format!(
        "#include <cstdio>\n#include <glm/glm.hpp>\n#include <glm/gtc/matrix_transform.hpp>\n\
         static void put(const glm::dmat4& m) {{ for (int c = 0; c < 4; ++c) for (int r = 0; r < 4; ++r) std::printf(\"%.17g\\n\", m[c][r]); }}\n\
         static void put4(const glm::dvec4& v) {{ for (int i = 0; i < 4; ++i) std::printf(\"%.17g\\n\", v[i]); }}\n\
         static void put3(const glm::dvec3& v) {{ for (int i = 0; i < 3; ++i) std::printf(\"%.17g\\n\", v[i]); }}\n\
         int main() {{\n{body}}}\n"
    )
}

/// The numbers `program` prints, built with g++ in a scratch folder of
/// its own (`name`).
fn glm_numbers(name: &str, program: &str) -> Vec<f64> {
    let dir = std::env::temp_dir().join(format!("gimbal-{name}-glm-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    std::fs::write(dir.join("view.cpp"), program).expect("written");
    let built = Command::new("g++")
        .current_dir(&dir)
        .args(["-std=c++17", "view.cpp", "-o", "view"])
        .output()
        .expect("g++ runs");
    assert!(
        built.status.success(),
        "g++: {}",
        String::from_utf8_lossy(&built.stderr)
    );
    let run = Command::new(dir.join("view")).output().expect("runs");
    String::from_utf8(run.stdout)
        .expect("UTF-8")
        .lines()
        .map(|l| l.parse().expect("a number"))
        .collect()
}

fn assert_close(ours: f64, glm: f64, what: &str) {
    let scale = glm.abs().max(1.0);
    assert!(
        (ours - glm).abs() <= 1e-12 * scale,
        "{what}: gimbal {ours}, glm {glm}"
    );
}

#[test]
fn view_and_projection_agree_with_glm() {
    let glm = glm_numbers("view", &program());
    let mut at = 0;
    let mut next = |n: usize| {
        let taken = glm[at..at + n].to_vec();
        at += n;
        taken
    };
    for (eye, target, up) in CAMERAS {
        let camera =
            Camera::new(DVec3::from(eye), DVec3::from(target), DVec3::from(up)).expect("a camera");
        for p in PROJECTIONS {
            for depth in [DepthRange::NegativeOneToOne, DepthRange::ZeroToOne] {
                let what = format!("camera {eye:?} → {target:?}, {p:?}, {depth:?}");
                let view = camera.view_from_world();
                let proj = projection(p).clip_from_view(depth).expect("a projection");
                for (m, name) in [(view, "view"), (proj, "projection")] {
                    let theirs = next(16);
                    for (i, (ours, glm)) in m.to_cols_array().iter().zip(&theirs).enumerate() {
                        assert_close(*ours, *glm, &format!("{what}: {name}[{i}]"));
                    }
                }
                for point in POINTS {
                    let traced = trace(&view, &proj, depth, VIEWPORT, DVec3::from(point));
                    let clip = next(4);
                    let window = next(3);
                    for (ours, glm) in traced.clip.to_array().iter().zip(&clip) {
                        assert_close(*ours, *glm, &format!("{what}: clip of {point:?}"));
                    }
                    // glm divides by any w; Gimbal only in front of the eye.
                    if let Some(w) = traced.window {
                        for (ours, glm) in w.to_array().iter().zip(&window) {
                            assert_close(*ours, *glm, &format!("{what}: window of {point:?}"));
                        }
                    }
                }
            }
        }
    }
    assert_eq!(at, glm.len(), "every number glm printed was compared");
}

/// The C++ header every program here starts with: glm, and printers of a
/// matrix row by row (as the exercises write it) and of vectors.
const PRELUDE: &str = "#include <cstdio>\n#include <glm/glm.hpp>\n#include <glm/gtc/matrix_transform.hpp>\n\
    static void rows(const glm::dmat4& m) { for (int r = 0; r < 4; ++r) for (int c = 0; c < 4; ++c) std::printf(\"%.17g\\n\", m[c][r]); }\n\
    static void put(double x) { std::printf(\"%.17g\\n\", x); }\n";

fn given_vector(e: &Exercise, name: &str) -> String {
    match given(e, name) {
        GivenValue::Vector(v) => format!("glm::dvec3({:?}, {:?}, {:?})", v.x, v.y, v.z),
        other => panic!("{name} is {other:?}"),
    }
}

fn given_number(e: &Exercise, name: &str) -> f64 {
    match given(e, name) {
        GivenValue::Number(x) => x,
        other => panic!("{name} is {other:?}"),
    }
}

fn given(e: &Exercise, name: &str) -> GivenValue {
    e.given()
        .into_iter()
        .find(|g| g.name == name)
        .unwrap_or_else(|| panic!("{} gives no {name}", e.id()))
        .value
}

/// glm's `perspective{RH,LH}_{NO,ZO}` of the exercise's given data.
fn perspective(e: &Exercise, handed: &str, zero: bool) -> String {
    let suffix = if zero { "ZO" } else { "NO" };
    let (fovy, aspect) = if e.id() == ExerciseId::ProjectPoint {
        (given_number(e, "fovy"), given_number(e, "aspect"))
    } else {
        (90.0, 1.0)
    };
    format!(
        "glm::perspective{handed}_{suffix}(glm::radians({fovy:?}), {aspect:?}, {:?}, {:?})",
        given_number(e, "near"),
        given_number(e, "far")
    )
}

/// What glm prints for one exercise: the right answer, then each mistake
/// that is another convention, in the order of [`Exercise::mistakes`]
/// (`no_divide` is worked by hand: it is no library's).
fn exercise_program(e: &Exercise) -> String {
    match e.id() {
        ExerciseId::ViewMatrixOf => {
            let look = format!(
                "({}, {}, {})",
                given_vector(e, "eye"),
                given_vector(e, "target"),
                given_vector(e, "up")
            );
            format!(
                "  rows(glm::lookAtRH{look}); rows(glm::inverse(glm::lookAtRH{look})); rows(glm::lookAtLH{look});\n"
            )
        }
        ExerciseId::ProjectPoint | ExerciseId::NdcDepth => {
            let p = if e.id() == ExerciseId::ProjectPoint {
                given_vector(e, "p")
            } else {
                format!("glm::dvec3(0, 0, {:?})", given_number(e, "z"))
            };
            let zero = matches!(given(e, "depth"), GivenValue::Depth(DepthRange::ZeroToOne));
            let mut body = String::new();
            for (handed, zero) in [("RH", zero), ("RH", !zero), ("LH", zero)] {
                let projection = perspective(e, handed, zero);
                let put = if e.id() == ExerciseId::ProjectPoint {
                    "for (int i = 0; i < 4; ++i) put(c[i]); for (int i = 0; i < 3; ++i) put(c[i] / c.w);"
                } else {
                    "put(c.z / c.w);"
                };
                body.push_str(&format!(
                    "  {{ glm::dvec4 c = {projection} * glm::dvec4({p}, 1.0); {put} }}\n"
                ));
            }
            body
        }
        other => panic!("{other} is no view exercise"),
    }
}

#[test]
fn the_view_exercises_agree_with_glm() {
    let ids = [
        ExerciseId::ViewMatrixOf,
        ExerciseId::ProjectPoint,
        ExerciseId::NdcDepth,
    ];
    let exercises: Vec<Exercise> = ids
        .iter()
        .flat_map(|&id| (0..40).map(move |seed| Exercise::new(id, seed)))
        .collect();
    let body: String = exercises.iter().map(exercise_program).collect();
    let glm = glm_numbers("exercises", &format!("{PRELUDE}int main() {{\n{body}}}\n"));
    let mut at = 0;
    for e in &exercises {
        let mistakes = e.mistakes();
        let by_code = |code: &str| {
            mistakes
                .iter()
                .find(|(d, _)| d.code() == code)
                .map(|(_, a)| a.numbers().to_vec())
                .unwrap_or_else(|| panic!("{} has no {code}", e.id()))
        };
        let compared: Vec<(&str, Vec<f64>)> = match e.id() {
            ExerciseId::ViewMatrixOf => vec![
                ("answer", e.expected().numbers().to_vec()),
                ("camera_matrix", by_code("camera_matrix")),
                ("forward", by_code("forward")),
            ],
            _ => vec![
                ("answer", e.expected().numbers().to_vec()),
                ("depth_range", by_code("depth_range")),
                ("forward", by_code("forward")),
            ],
        };
        for (what, ours) in compared {
            let theirs = &glm[at..at + ours.len()];
            at += ours.len();
            for (o, g) in ours.iter().zip(theirs) {
                assert_close(*o, *g, &format!("{} {} {what}", e.id(), e.seed()));
            }
        }
    }
    assert_eq!(at, glm.len(), "every number glm printed was compared");
}
