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

/// The app on the matrix lesson on a desktop's screen (a laptop folds the
/// representations under the lesson), in `lang`.
fn wide(lang: gimbal_app::words::Lang) -> egui_kittest::Harness<'static, gimbal_app::GimbalApp> {
    crate::common::app(egui::vec2(1920.0, 1080.0), lang, "lesson=matrix")
}

/// Types `text` into the paste box and applies it, in `lang`'s words.
fn paste(
    h: &mut egui_kittest::Harness<'_, gimbal_app::GimbalApp>,
    lang: gimbal_app::words::Lang,
    text: &str,
) {
    use egui::accesskit::Role;
    use egui_kittest::kittest::Queryable as _;
    let words = lang.catalog();
    h.get_by_role_and_label(Role::TextInput, words.paste_heading)
        .click();
    h.run();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.get_by_role_and_label(Role::TextInput, words.paste_heading)
        .type_text(text);
    h.run();
    h.get_by_label(words.paste_apply).click();
    h.run();
}

#[test]
fn the_paste_box_reads_a_librarys_printing_and_says_how() {
    use egui_kittest::kittest::Queryable as _;
    use gimbal_app::words::Lang;
    let mut h = wide(Lang::En);
    let half = std::f64::consts::FRAC_1_SQRT_2;
    paste(&mut h, Lang::En, "dquat(0.7071068, {0, 0, 0.7071068})");
    let q = h.state().state().rotation.rotation().quat();
    assert!((q.z - half).abs() < 1e-6, "{q}");
    assert!(
        h.query_by_label_contains("read as glm's to_string")
            .is_some()
    );
    // A bare list of four: w first (about z here) unless From says whose
    // it is: three.js's is x, y, z, w (about x).
    paste(&mut h, Lang::En, "0.7071068, 0, 0, 0.7071068");
    let q = h.state().state().rotation.rotation().quat();
    assert!((q.z - half).abs() < 1e-6, "scalar first: {q}");
    assert!(h.query_by_label_contains("choose From: scipy").is_some());
    h.get_by_role_and_label(egui::accesskit::Role::ComboBox, "From")
        .click();
    h.run();
    h.get_by_label("three.js").click();
    h.run();
    paste(&mut h, Lang::En, "0.7071068, 0, 0, 0.7071068");
    let q = h.state().state().rotation.rotation().quat();
    assert!((q.x - half).abs() < 1e-6, "scalar last: {q}");
    // What no library prints says so, and the rotation stays.
    paste(&mut h, Lang::En, "1 2 3 4 5");
    assert!(
        h.query_by_label_contains("5 numbers: three.js prints")
            .is_some()
    );
    let q = h.state().state().rotation.rotation().quat();
    assert!((q.x - half).abs() < 1e-6, "kept: {q}");
}

#[test]
fn the_paste_box_says_in_german_how_it_read() {
    use egui_kittest::kittest::Queryable as _;
    use gimbal_app::words::Lang;
    let mut h = wide(Lang::De);
    paste(
        &mut h,
        Lang::De,
        "Quaternion((0.7071068, 0.0, 0.0, 0.7071068))",
    );
    assert!(
        h.query_by_label_contains("gelesen als Quaternion von Blender (mathutils)")
            .is_some()
    );
    paste(&mut h, Lang::De, "array([1, 2])");
    assert!(h.query_by_label_contains("2 Zahlen").is_some());
}

#[test]
fn compare_names_the_mistake_draws_both_ghosts_and_goes_in_the_link() {
    use egui::accesskit::Role;
    use egui_kittest::kittest::Queryable as _;
    use gimbal_app::words::Lang;
    let mut h = crate::common::app(
        egui::vec2(1920.0, 1080.0),
        Lang::En,
        "lesson=euler&rotation=euler:ZYX:30,45,20",
    );
    let ghosts = |h: &egui_kittest::Harness<'_, gimbal_app::GimbalApp>| {
        h.state().views(false)[0].scene.moving_ghosts.len()
    };
    let before = ghosts(&h);
    h.get_by_label("Compare with what my code gives…").click();
    h.run();
    h.get_by_role_and_label(Role::TextInput, "What my code gives")
        .click();
    h.run();
    // three.js's Euler.toArray() of the same angles about the fixed axes.
    let (a, b, c) = (
        30_f64.to_radians(),
        45_f64.to_radians(),
        20_f64.to_radians(),
    );
    let printed = gimbal_math::rotation::Rotation::from_euler(
        gimbal_math::euler::EulerSequence::parse("zyx").expect("valid"),
        [a, b, c],
    )
    .expect("finite")
    .quat();
    let text = format!(
        "[{}, {}, {}, {}]",
        printed.x, printed.y, printed.z, printed.w
    );
    h.get_by_role_and_label(Role::TextInput, "What my code gives")
        .type_text(&text);
    h.run();
    h.get_by_role_and_label(Role::ComboBox, "From, for what my code gives")
        .click();
    h.run();
    let three: Vec<_> = h.get_all_by_label("three.js").collect();
    three.last().expect("in the list").click();
    h.run();
    h.get_by_label("Compare").click();
    h.run();
    assert!(
        h.query_by_label_contains("your code reads the angles as zyx (extrinsic)")
            .is_some(),
        "the verdict names the mistake"
    );
    assert_eq!(ghosts(&h), before + 2, "the wanted and the obtained ghosts");
    assert!(
        h.state().link().contains("obtained=quat:"),
        "{}",
        h.state().link()
    );
    h.snapshot_options("compare_extrinsic", &crate::common::snapshot_options());
    h.get_by_label("Clear the comparison").click();
    h.run();
    assert_eq!(ghosts(&h), before);
    assert!(!h.state().link().contains("obtained="));
}

#[test]
fn a_link_opens_the_comparison_in_german() {
    use egui_kittest::kittest::Queryable as _;
    let h = crate::common::app(
        egui::vec2(1920.0, 1080.0),
        gimbal_app::words::Lang::De,
        "lesson=matrix&rotation=axis:0,0,1,90&obtained=axis:0,0,1,-90",
    );
    assert!(
        h.query_by_label_contains("Ihr Code liefert die Inverse")
            .is_some()
    );
    let issues = h.state().link_issues();
    assert!(issues.is_empty(), "{issues:?}");
    let (_, issues) = gimbal_app::link::fragment::state_from_fragment(
        &gimbal_app::link::state::State::default(),
        "obtained=quat:0,0,0,0",
    );
    assert_eq!(issues.len(), 1, "a zero quaternion is refused: {issues:?}");
}
