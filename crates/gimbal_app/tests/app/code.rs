//! `gimbal code`: the guide's page shows what the binary prints (its table
//! of conventions and its example), and bad input exits 2 with its reason.

use std::process::{Command, Output};

fn gimbal(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn stdout(args: &[&str]) -> String {
    let output = gimbal(args);
    assert!(
        output.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8(output.stdout).expect("UTF-8")
}

fn guide() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/code.md"))
        .expect("docs/code.md")
}

#[test]
fn the_guide_shows_the_table_and_the_example_the_binary_prints() {
    let guide = guide();
    let table = stdout(&["code", "--conventions"]);
    assert!(
        guide.contains(&table),
        "docs/code.md's table is not `gimbal code --conventions`:\n{table}"
    );
    let example = stdout(&["code", "euler:ZYX:30,45,20", "--for", "eigen"]);
    assert!(
        guide.contains(&format!(
            "$ gimbal code euler:ZYX:30,45,20 --for eigen\n{example}```"
        )),
        "docs/code.md's example is not what the binary prints:\n{example}"
    );
}

#[test]
fn every_library_and_frame_gives_code_and_bad_input_its_reason() {
    for library in gimbal_math::code::Library::ALL {
        for extra in [&[][..], &["--program"][..]] {
            let mut args = vec!["code", "axis:1,2,3,100", "--for", library.name()];
            args.extend(extra);
            assert!(!stdout(&args).is_empty(), "{args:?}");
        }
    }
    for (args, reason) in [
        (
            &["code", "quat:1,0,0,0", "--for", "unity", "--frame", "y-up"][..],
            "Unity's frame is its own",
        ),
        (
            &[
                "code",
                "quat:1,0,0,0",
                "--for",
                "blender",
                "--frame",
                "y-up",
            ][..],
            "z up like Gimbal",
        ),
        (&["code", "quat:1,0,0", "--for", "glm"][..], "quat"),
        (
            &["code", "quat:1,0,0,0", "--for", "fortran"][..],
            "'fortran' is not a library",
        ),
    ] {
        let output = gimbal(args);
        assert_eq!(output.status.code(), Some(2), "{args:?}");
        assert!(output.stdout.is_empty(), "{args:?}: nothing on stdout");
        let message = String::from_utf8_lossy(&output.stderr);
        assert!(message.contains(reason), "{args:?}: {message}");
    }
}

#[test]
fn the_code_menu_lists_the_libraries_and_shows_each_ones_code_in_german() {
    use egui_kittest::kittest::Queryable as _;
    // A desktop's width: a laptop folds the representations under the lesson.
    let mut h = crate::common::app(
        egui::vec2(1920.0, 1080.0),
        gimbal_app::words::Lang::De,
        "lesson=matrix&rotation=axis:0,0,1,90",
    );
    // The quaternion's menu: the second "Kopieren" (after the matrix's).
    let buttons: Vec<_> = h.get_all_by_label("Kopieren").collect();
    buttons[1].click();
    h.run();
    h.get_by_label("als Code für").click();
    h.run();
    for library in gimbal_math::code::Library::ALL {
        assert!(
            h.query_by_label(library.title()).is_some(),
            "{library:?} is in the menu"
        );
    }
    h.get_by_label("three.js").hover();
    h.run();
    h.snapshot_options("copy_code_menu_de", &crate::common::snapshot_options());
}
