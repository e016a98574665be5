//! Fuzz targets: one function per door through which Gimbal takes input
//! from outside (a student's typing, a shared link, a file, a page's
//! message, a broker's payload), each taking arbitrary bytes.
//!
//! A target passes when it returns: it panics on what Gimbal must never do
//! with any input (panic, loop without end, or give a silently wrong result:
//! a number that is not finite, a link Gimbal wrote that it cannot reopen as
//! written). Two drivers run them:
//! - `cargo xtask fuzz`: libFuzzer, coverage-guided, on the instrumented
//!   `fuzz` binary (feature `libfuzzer`);
//! - `tests/short_pass.rs`, in `cargo xtask test`: every seed and every past
//!   finding (`seeds/`, `regressions/`), then mutations of them.

pub mod mutate;
mod targets;

/// One fuzz target.
#[derive(Clone, Copy, Debug)]
pub struct Target {
    /// Its name, as `cargo xtask fuzz TARGET` and the folders write it.
    pub name: &'static str,
    /// What door it tries, for the report.
    pub door: &'static str,
    /// Runs one input; panics on a broken promise.
    pub run: fn(&[u8]),
}

/// Every target, in the order of the report.
pub const TARGETS: [Target; 14] = [
    Target {
        name: "rotation_spec",
        door: "the text format's rotations (`euler:ZYX:30,20,10`, …)",
        run: targets::specs::rotation,
    },
    Target {
        name: "transform_spec",
        door: "the text format's transforms (`translate:1,0,0 * rotz:90`)",
        run: targets::specs::transform,
    },
    Target {
        name: "affine_stack",
        door: "the affine lesson's stack, as typed or linked",
        run: targets::specs::stack,
    },
    Target {
        name: "number",
        door: "a number typed into a field, in either language",
        run: targets::specs::number,
    },
    Target {
        name: "library_printing",
        door: "a library's printing pasted (glm's `mat3x3(…)`, numpy's `array(…)`, …), from any library",
        run: targets::specs::printing,
    },
    Target {
        name: "link",
        door: "a link's fragment, applied whole (`#lesson=euler&…`)",
        run: targets::link::fragment,
    },
    Target {
        name: "view_lesson",
        door: "the view lesson's keys in a link (`eye=…&fovy=…&near=…`)",
        run: targets::link::view_lesson,
    },
    Target {
        name: "embed_set",
        door: "a state from `set()` or a page's message, all or nothing",
        run: targets::link::embed_set,
    },
    Target {
        name: "scene_file",
        door: "a scene file opened by the desktop app",
        run: targets::link::scene_file,
    },
    Target {
        name: "answer",
        door: "an answer typed to any exercise, judged",
        run: targets::answers::answer,
    },
    Target {
        name: "grading_csv",
        door: "`gimbal grade`'s CSV of a class's answers",
        run: targets::answers::grading_csv,
    },
    Target {
        name: "class_payload",
        door: "a broker's payload: a question, an answer, a presence",
        run: targets::class::payload,
    },
    Target {
        name: "class_state",
        door: "a teacher's view, as a broker delivers it to a student",
        run: targets::class::state,
    },
    Target {
        name: "class_topic",
        door: "a broker's topic and a room code as typed",
        run: targets::class::topic,
    },
];

/// The target called `name`.
#[must_use]
pub fn target(name: &str) -> Option<Target> {
    TARGETS.into_iter().find(|t| t.name == name)
}

/// The input as text: fuzzers write bytes, every door reads text (a
/// browser's or a file's bytes that are not UTF-8 arrive replaced).
#[must_use]
pub fn text(data: &[u8]) -> std::borrow::Cow<'_, str> {
    String::from_utf8_lossy(data)
}

/// The inputs kept for `target`: its seeds (cases from the tests) and its
/// regressions (inputs that once broke it, found by the fuzzer), each a file
/// of `seeds/TARGET/` or `regressions/TARGET/`, in name order.
#[must_use]
pub fn kept_inputs(target: &str) -> Vec<(String, Vec<u8>)> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut inputs = Vec::new();
    for folder in ["seeds", "regressions"] {
        let Ok(entries) = std::fs::read_dir(root.join(folder).join(target)) else {
            continue;
        };
        let mut files: Vec<_> = entries.flatten().map(|e| e.path()).collect();
        files.sort();
        for file in files {
            if let Ok(bytes) = std::fs::read(&file) {
                inputs.push((format!("{folder}/{target}/{}", file_name(&file)), bytes));
            }
        }
    }
    inputs
}

fn file_name(path: &std::path::Path) -> String {
    path.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default()
}
