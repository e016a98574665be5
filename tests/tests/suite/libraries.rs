//! `gimbal code --program` run by the real libraries: glm and Eigen built
//! with g++ (Debian's libglm-dev, libeigen3-dev), three.js and gl-matrix in
//! node (the browser tests' lockfile), scipy, numpy and Blender's mathutils
//! in Python (the venv `cargo xtask test` makes, `GIMBAL_PYTHON`). Each
//! prints what the library holds (its matrix row by row, its quaternion
//! w x y z), which must be the rotation Gimbal holds: for general
//! rotations, gimbal lock, 180°, a tiny angle, proper and extrinsic Euler
//! conventions, in Gimbal's frame and converted to y-up. GLSL constants go
//! through glslangValidator, WGSL ones through naga.
//!
//! Unity and the Rust libraries are not run here (no Unity on Debian;
//! glam's snippets are checked in gimbal_math), nalgebra is not a
//! dependency of the workspace.

use gimbal_math::code::{CodeFrame, Library, program, typed_program};
use gimbal_math::export::Representation;
use gimbal_math::rotation::Rotation;
use gimbal_math::spec::RotationSpec;
use glam::{DMat3, DQuat, DVec3};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The rotations, as a student types them: every representation, the
/// corners where libraries differ.
const SPECS: [&str; 12] = [
    "euler:ZYX:30,45,20",
    "euler:xyz:10,-20,30",
    "euler:YXZ:-150,30,75",
    "euler:ZXZ:30,45,60",
    "euler:zyz:-40,120,10",
    "euler:ZYX:10,90,20",
    "euler:XYX:15,0,25",
    "axis:1,1,0,180",
    "axis:0.3,-0.5,0.8,0.0000001",
    "quat:0.2,-0.4,0.6,0.3",
    "matrix:0,-1,0,1,0,0,0,0,1",
    "rotvec:0.1,-2,0.5",
];

/// One program and the rotation it must print.
struct Case {
    what: String,
    program: String,
    expected: DMat3,
}

fn rotation(spec: &str) -> (RotationSpec, Rotation) {
    let parsed: RotationSpec = spec.parse().expect("a valid spec");
    let (rotation, _) = parsed.rotation().expect("a rotation");
    (parsed, rotation)
}

/// Gimbal's `(x, y, z)` is `(x, z, −y)` in a y-up frame: `C R Cᵀ`.
fn in_y_up(m: DMat3) -> DMat3 {
    let c = DMat3::from_cols(DVec3::X, -DVec3::Z, DVec3::Y);
    c * m * c.transpose()
}

/// Every spec in its own representation, a 4 × 4 matrix, and (for the
/// libraries with a free frame) some converted to y-up.
fn cases(library: Library) -> Vec<Case> {
    let mut cases = Vec::new();
    for spec in SPECS {
        let (parsed, r) = rotation(spec);
        cases.push(Case {
            what: spec.to_owned(),
            program: typed_program(library, &parsed, CodeFrame::ZUp).expect("a program"),
            expected: r.matrix(),
        });
    }
    let (_, general) = rotation("euler:ZYX:30,45,20");
    cases.push(Case {
        what: "a 4 × 4 matrix".into(),
        program: program(library, &general, Representation::Matrix4, CodeFrame::ZUp)
            .expect("a program"),
        expected: general.matrix(),
    });
    if !library.frame_is_fixed() {
        for spec in [
            "euler:ZYX:30,45,20",
            "euler:ZXZ:30,45,60",
            "axis:1,2,3,100",
            "matrix:0,-1,0,1,0,0,0,0,1",
        ] {
            let (parsed, r) = rotation(spec);
            cases.push(Case {
                what: format!("{spec}, y-up"),
                program: typed_program(library, &parsed, CodeFrame::YUp).expect("a program"),
                expected: in_y_up(r.matrix()),
            });
        }
    }
    cases
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("gimbal-libraries-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    dir
}

fn run(command: &mut Command, what: &str) -> String {
    let output = command
        .output()
        .unwrap_or_else(|e| panic!("{what} did not start: {e}"));
    assert!(
        output.status.success(),
        "{what} failed:\n{}\n{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8(output.stdout).expect("UTF-8")
}

/// Checks each case's printing (the blocks of `output`, split at `---`)
/// against its rotation, to `tolerance`.
fn check(library: Library, cases: &[Case], output: &str, tolerance: f64) {
    let blocks: Vec<&str> = output.split("---\n").collect();
    assert_eq!(
        blocks.len(),
        cases.len() + 1,
        "{library:?}: one block a case:\n{output}"
    );
    for (case, block) in cases.iter().zip(&blocks) {
        let numbers: Vec<f64> = block
            .split_whitespace()
            .map(|word| {
                word.parse()
                    .unwrap_or_else(|_| panic!("{library:?} {}: '{word}' is no number", case.what))
            })
            .collect();
        assert_eq!(
            numbers.len(),
            13,
            "{library:?} {}: 9 + 4 numbers:\n{block}",
            case.what
        );
        let printed = DMat3::from_cols_array(&numbers[..9].try_into().expect("nine")).transpose();
        let difference = (printed - case.expected)
            .to_cols_array()
            .iter()
            .map(|d| d.abs())
            .fold(0.0, f64::max);
        assert!(
            difference <= tolerance,
            "{library:?} {}: the matrix is off by {difference:e}\nprinted {printed}\nexpected {}\n{}",
            case.what,
            case.expected,
            case.program
        );
        let q = DQuat::from_xyzw(numbers[10], numbers[11], numbers[12], numbers[9]);
        let expected = DQuat::from_mat3(&case.expected);
        let distance = (q - expected).length().min((q + expected).length());
        assert!(
            distance <= tolerance,
            "{library:?} {}: the quaternion {q} is off by {distance:e} from {expected}",
            case.what
        );
    }
}

/// The C++ programs as one: each `main` renamed, a driver calling them.
fn one_cpp(cases: &[Case]) -> String {
    let mut text = String::new();
    for (i, case) in cases.iter().enumerate() {
        text.push_str(
            &case
                .program
                .replace("int main() {", &format!("void case_{i}() {{")),
        );
        text.push('\n');
    }
    text.push_str("int main() {\n");
    for i in 0..cases.len() {
        text.push_str(&format!("    case_{i}();\n    std::printf(\"---\\n\");\n"));
    }
    text.push_str("}\n");
    text
}

fn cpp(library: Library, flags: &[&str]) {
    let cases = cases(library);
    let dir = scratch(library.name());
    std::fs::write(dir.join("prog.cpp"), one_cpp(&cases)).expect("written");
    run(
        Command::new("g++")
            .current_dir(&dir)
            .args(["-std=c++17", "-O1", "prog.cpp", "-o", "prog"])
            .args(flags),
        &format!("g++ for {library:?}"),
    );
    let output = run(
        &mut Command::new(dir.join("prog")),
        &format!("the {library:?} program"),
    );
    check(library, &cases, &output, 1e-14);
}

#[test]
fn glm_holds_the_rotation_gimbal_holds() {
    cpp(Library::Glm, &[]);
}

#[test]
fn eigen_holds_the_rotation_gimbal_holds() {
    cpp(Library::Eigen, &["-I/usr/include/eigen3"]);
}

/// The browser tests' node_modules, where `npm ci` put three and gl-matrix.
fn node_modules() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("browser/node_modules")
}

fn javascript(library: Library) {
    let cases = cases(library);
    let dir = scratch(library.name());
    std::os::unix::fs::symlink(node_modules(), dir.join("node_modules")).expect("linked");
    let mut driver = String::new();
    for (i, case) in cases.iter().enumerate() {
        std::fs::write(dir.join(format!("case_{i}.mjs")), &case.program).expect("written");
        driver.push_str(&format!(
            "await import('./case_{i}.mjs');\nconsole.log('---');\n"
        ));
    }
    std::fs::write(dir.join("driver.mjs"), driver).expect("written");
    let output = run(
        Command::new("node").current_dir(&dir).arg("driver.mjs"),
        &format!("node for {library:?}"),
    );
    check(library, &cases, &output, 1e-14);
}

#[test]
fn three_js_holds_the_rotation_gimbal_holds() {
    javascript(Library::Three);
}

#[test]
fn gl_matrix_holds_the_rotation_gimbal_holds() {
    javascript(Library::GlMatrix);
}

/// The Python with scipy and mathutils that `cargo xtask test` set up.
fn python() -> String {
    std::env::var("GIMBAL_PYTHON").unwrap_or_else(|_| "python3".into())
}

fn python_library(library: Library, tolerance: f64) {
    let cases = cases(library);
    let dir = scratch(library.name());
    let mut driver = String::from("import runpy\n");
    for (i, case) in cases.iter().enumerate() {
        std::fs::write(dir.join(format!("case_{i}.py")), &case.program).expect("written");
        driver.push_str(&format!("runpy.run_path('case_{i}.py')\nprint('---')\n"));
    }
    std::fs::write(dir.join("driver.py"), driver).expect("written");
    let output = run(
        Command::new(python()).current_dir(&dir).arg("driver.py"),
        &format!(
            "python for {library:?} (cargo xtask test sets up GIMBAL_PYTHON with scipy and mathutils)"
        ),
    );
    check(library, &cases, &output, tolerance);
}

#[test]
fn scipy_holds_the_rotation_gimbal_holds() {
    python_library(Library::Scipy, 1e-14);
}

#[test]
fn numpy_holds_the_rotation_gimbal_holds() {
    python_library(Library::Numpy, 1e-14);
}

#[test]
fn mathutils_holds_the_rotation_gimbal_holds_in_single_precision() {
    // mathutils keeps float: 24 bits, so a few of its ulps (1.2e-7 each).
    python_library(Library::Blender, 1e-6);
}

#[test]
fn glsl_constants_compile() {
    let dir = scratch("glsl");
    for (i, case) in cases(Library::Glsl).iter().enumerate() {
        let file = dir.join(format!("case_{i}.vert"));
        std::fs::write(&file, &case.program).expect("written");
        run(
            Command::new("glslangValidator").arg(&file),
            &format!("glslangValidator on {}", case.what),
        );
    }
}

#[test]
fn wgsl_constants_validate_and_hold_the_matrix() {
    for case in cases(Library::Wgsl) {
        let module = naga::front::wgsl::parse_str(&case.program).unwrap_or_else(|e| {
            panic!(
                "{}: {}\n{}",
                case.what,
                e.emit_to_string(&case.program),
                case.program
            )
        });
        naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::default(),
        )
        .validate(&module)
        .unwrap_or_else(|e| panic!("{}: {e:?}", case.what));
    }
}

/// A library's own printing of a rotation: the snippet that builds it in
/// `representation`, then `print` (a statement that prints the variable
/// the snippet leaves, as the library prints it).
struct Printing {
    library: Library,
    representation: Representation,
    print: &'static str,
    /// How far the printing's digits may leave the rotation (radians).
    tolerance: f64,
}

const PRINTINGS: &[Printing] = &[
    Printing {
        library: Library::Glm,
        representation: Representation::Matrix,
        print: "std::cout << glm::to_string(r) << '\\n';",
        tolerance: 5e-6,
    },
    Printing {
        library: Library::Glm,
        representation: Representation::Matrix4,
        print: "std::cout << glm::to_string(m) << '\\n';",
        tolerance: 5e-6,
    },
    Printing {
        library: Library::Glm,
        representation: Representation::Quaternion,
        print: "std::cout << glm::to_string(q) << '\\n';",
        tolerance: 5e-6,
    },
    Printing {
        library: Library::Eigen,
        representation: Representation::Matrix,
        print: "std::cout << r << '\\n';",
        tolerance: 5e-6,
    },
    Printing {
        library: Library::Eigen,
        representation: Representation::Matrix4,
        print: "std::cout << m << '\\n';",
        tolerance: 5e-6,
    },
    Printing {
        library: Library::Eigen,
        representation: Representation::Quaternion,
        print: "std::cout << q << '\\n';",
        tolerance: 5e-6,
    },
    Printing {
        library: Library::Three,
        representation: Representation::Quaternion,
        print: "console.log(JSON.stringify(q.toArray()));",
        tolerance: 1e-12,
    },
    Printing {
        library: Library::Three,
        representation: Representation::Matrix,
        print: "console.log(r.elements);",
        tolerance: 1e-12,
    },
    Printing {
        library: Library::Three,
        representation: Representation::Matrix4,
        print: "console.log(JSON.stringify(m.elements));",
        tolerance: 1e-12,
    },
    Printing {
        library: Library::GlMatrix,
        representation: Representation::Quaternion,
        print: "console.log(quat.str(q));",
        tolerance: 1e-12,
    },
    Printing {
        library: Library::GlMatrix,
        representation: Representation::Matrix,
        print: "console.log(r);",
        tolerance: 1e-12,
    },
    Printing {
        library: Library::GlMatrix,
        representation: Representation::Matrix4,
        print: "console.log(mat4.str(m));",
        tolerance: 1e-12,
    },
    Printing {
        library: Library::Numpy,
        representation: Representation::Matrix,
        print: "print(repr(r))",
        tolerance: 1e-6,
    },
    Printing {
        library: Library::Scipy,
        representation: Representation::Quaternion,
        print: "print(repr(r.as_quat()))",
        tolerance: 1e-6,
    },
    Printing {
        library: Library::Blender,
        representation: Representation::Quaternion,
        print: "print(repr(q))",
        tolerance: 1e-6,
    },
    Printing {
        library: Library::Blender,
        representation: Representation::Matrix,
        print: "print(repr(r))",
        tolerance: 1e-6,
    },
    Printing {
        library: Library::Blender,
        representation: Representation::Matrix4,
        print: "print(repr(m))",
        tolerance: 1e-6,
    },
];

/// The rotations printed: a general one, gimbal lock, 180°.
const PRINTED: [&str; 3] = ["euler:ZYX:30,45,20", "euler:ZYX:10,90,20", "axis:1,1,0,180"];

/// The Euler printings, whose snippets leave an `Euler` object: three.js's
/// `toArray()` (intrinsic) and mathutils' `repr` (extrinsic), in
/// conventions each has.
const EULER_PRINTINGS: [(Library, &str, &str); 4] = [
    (
        Library::Three,
        "euler:ZYX:30,45,20",
        "console.log(e.toArray());",
    ),
    (
        Library::Three,
        "euler:yxz:-20,70,15",
        "console.log(e.toArray());",
    ),
    (Library::Blender, "euler:ZYX:30,45,20", "print(repr(e))"),
    (Library::Blender, "euler:xzy:-20,70,15", "print(repr(e))"),
];

/// Runs each printing's program with its library; what it prints, one block each.
fn printed(library: Library, programs: &[String]) -> Vec<String> {
    let dir = scratch(&format!("printed-{}", library.name()));
    let output = match library {
        Library::Glm | Library::Eigen => {
            let mut text = String::from(
                "#define GLM_ENABLE_EXPERIMENTAL\n#include <iostream>\n#include <glm/glm.hpp>\n#include <glm/gtc/quaternion.hpp>\n#include <glm/gtx/euler_angles.hpp>\n#include <glm/gtx/string_cast.hpp>\n#include <Eigen/Geometry>\n",
            );
            for (i, program) in programs.iter().enumerate() {
                text.push_str(&format!("void case_{i}() {{\n{program}\n}}\n"));
            }
            text.push_str("int main() {\n");
            for i in 0..programs.len() {
                text.push_str(&format!("    case_{i}();\n    std::cout << \"---\\n\";\n"));
            }
            text.push_str("}\n");
            std::fs::write(dir.join("print.cpp"), text).expect("written");
            run(
                Command::new("g++").current_dir(&dir).args([
                    "-std=c++17",
                    "print.cpp",
                    "-o",
                    "print",
                    "-I/usr/include/eigen3",
                ]),
                "g++",
            );
            run(&mut Command::new(dir.join("print")), "the printing program")
        }
        Library::Three | Library::GlMatrix => {
            std::os::unix::fs::symlink(node_modules(), dir.join("node_modules")).expect("linked");
            let mut driver = String::new();
            for (i, program) in programs.iter().enumerate() {
                std::fs::write(dir.join(format!("case_{i}.mjs")), program).expect("written");
                driver.push_str(&format!(
                    "await import('./case_{i}.mjs');\nconsole.log('---');\n"
                ));
            }
            std::fs::write(dir.join("driver.mjs"), driver).expect("written");
            run(
                Command::new("node").current_dir(&dir).arg("driver.mjs"),
                "node",
            )
        }
        _ => {
            let mut driver = String::from("import runpy\n");
            for (i, program) in programs.iter().enumerate() {
                std::fs::write(dir.join(format!("case_{i}.py")), program).expect("written");
                driver.push_str(&format!("runpy.run_path('case_{i}.py')\nprint('---')\n"));
            }
            std::fs::write(dir.join("driver.py"), driver).expect("written");
            run(
                Command::new(python()).current_dir(&dir).arg("driver.py"),
                "python",
            )
        }
    };
    output.split("---\n").map(str::to_owned).collect()
}

/// Reads `text` from `library`, which must give `expected`, and
/// automatically, which must give it too or, where the text cannot tell
/// (a bare list of numbers), name the From choice that does.
fn assert_reads_back(library: Library, text: &str, expected: &Rotation, tolerance: f64) {
    use gimbal_math::code::read::{From, read};
    let angle_of = |from: From| {
        let (spec, note) = read(text, from, CodeFrame::ZUp)
            .unwrap_or_else(|e| panic!("{library:?} {from:?}: {e}\n{text}"));
        let (rotation, _) = spec
            .rotation()
            .unwrap_or_else(|e| panic!("{library:?} {from:?}: {e}\n{text}"));
        (rotation.angle_to(expected), spec, note)
    };
    let (angle, spec, note) = angle_of(From::Library(library));
    assert!(
        angle <= tolerance,
        "{library:?}: read as {spec} ({note}), off by {angle:e}\n{text}"
    );
    let (angle, spec, note) = angle_of(From::Automatic);
    if angle > tolerance {
        let (other, _) = note.other.unwrap_or_else(|| panic!("{library:?} Automatic: read as {spec} ({note}), off by {angle:e}, and no other choice named\n{text}"));
        let (angle, spec, note) = angle_of(From::Library(other));
        assert!(
            angle <= tolerance,
            "{library:?} Automatic's other choice {other:?}: read as {spec} ({note}), off by {angle:e}\n{text}"
        );
    }
}

#[test]
fn what_each_library_prints_reads_back_as_the_rotation() {
    for library in [
        Library::Glm,
        Library::Eigen,
        Library::Three,
        Library::GlMatrix,
        Library::Numpy,
        Library::Scipy,
        Library::Blender,
    ] {
        let mut programs = Vec::new();
        let mut expected = Vec::new();
        for printing in PRINTINGS.iter().filter(|p| p.library == library) {
            for spec in PRINTED {
                let (_, r) = rotation(spec);
                let code = gimbal_math::code::snippet(
                    library,
                    &r,
                    printing.representation,
                    CodeFrame::ZUp,
                )
                .expect("code");
                programs.push(format!("{code}{}\n", printing.print));
                expected.push((r, printing.tolerance));
            }
        }
        for (euler_library, spec, print) in EULER_PRINTINGS.iter().filter(|(l, _, _)| *l == library)
        {
            let (parsed, r) = rotation(spec);
            let code = gimbal_math::code::typed_snippet(*euler_library, &parsed, CodeFrame::ZUp)
                .expect("code");
            programs.push(format!("{code}{print}\n"));
            expected.push((
                r,
                if library == Library::Blender {
                    1e-6
                } else {
                    1e-12
                },
            ));
        }
        let blocks = printed(library, &programs);
        assert_eq!(
            blocks.len(),
            programs.len() + 1,
            "{library:?}: a block a printing"
        );
        for ((block, (r, tolerance)), program) in blocks.iter().zip(&expected).zip(&programs) {
            assert!(
                !block.trim().is_empty(),
                "{library:?} printed nothing for\n{program}"
            );
            assert_reads_back(library, block.trim(), r, *tolerance);
        }
    }
}
