//! The `gimbal` binary's subcommands end to end: real processes, their
//! stdout, stderr and exit codes.

use std::io::Write as _;
use std::process::{Command, Output, Stdio};

fn gimbal(args: &[&str], stdin: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary starts");
    child
        .stdin
        .take()
        .expect("piped")
        .write_all(stdin.as_bytes())
        .expect("writes stdin");
    child.wait_with_output().expect("the binary ends")
}

fn json(output: &Output) -> serde_json::Value {
    assert!(
        output.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).expect("stdout is JSON")
}

#[test]
fn convert_prints_every_representation() {
    let v = json(&gimbal(&["convert", "euler:ZXZ:10,20,30"], ""));
    let angles = v["euler"]["ZXZ"]["angles_deg"].as_array().expect("angles");
    for (got, want) in angles.iter().zip([10.0, 20.0, 30.0]) {
        assert!((got.as_f64().expect("number") - want).abs() < 1e-12);
    }
    assert_eq!(v["matrix"].as_array().expect("rows").len(), 3);
}

#[test]
fn bad_spec_exits_2_with_a_message_and_no_stdout() {
    let out = gimbal(&["convert", "quat:1,0,0"], "");
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    assert!(String::from_utf8_lossy(&out.stderr).contains("quat needs 4 numbers"));
}

#[test]
fn batch_keeps_order_and_reports_bad_lines() {
    let out = gimbal(
        &["convert", "--batch"],
        "axis:1,0,0,90\n\nquat:0,0,0,0\nrotvec:0,0,3.14159\n",
    );
    assert!(out.status.success());
    let lines: Vec<serde_json::Value> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).expect("json line"))
        .collect();
    assert_eq!(lines.len(), 4);
    assert!(lines[0]["quat"].is_array());
    assert!(lines[1]["error"].is_string());
    assert!(
        lines[2]["error"]
            .as_str()
            .expect("message")
            .contains("zero quaternion")
    );
    assert!(lines[3]["rotvec"].is_array());
}

#[test]
fn interpolate_and_affine_answer_in_json() {
    let v = json(&gimbal(
        &[
            "interpolate",
            "--from",
            "quat:1,0,0,0",
            "--to",
            "axis:0,1,0,90",
            "--method",
            "nlerp",
            "--t",
            "0.5",
        ],
        "",
    ));
    assert!((v["angle_deg_from_start"].as_f64().expect("angle") - 45.0).abs() < 1e-12);
    let v = json(&gimbal(
        &[
            "affine",
            "scale:2,2,2 * translate:1,0,0",
            "--apply",
            "0,0,0,1",
        ],
        "",
    ));
    assert_eq!(v["applied"][0], serde_json::json!([2.0, 0.0, 0.0, 1.0]));
    assert!(v["inverse"].is_array());
}

#[test]
fn unknown_subcommand_exits_2() {
    let out = gimbal(&["rotate"], "");
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    assert!(String::from_utf8_lossy(&out.stderr).contains("unrecognized subcommand 'rotate'"));
}

#[test]
fn help_lists_open_and_the_formats_and_exits_0() {
    let out = gimbal(&["--help"], "");
    assert_eq!(out.status.code(), Some(0));
    let help = String::from_utf8_lossy(&out.stdout);
    for word in [
        "open",
        "screenshot",
        "convert",
        "interpolate",
        "affine",
        "render",
        "euler:SEQ:a,b,c",
        "lesson=affine|matrix|euler|rodrigues|quat|interp",
    ] {
        assert!(help.contains(word), "help lacks {word}");
    }
}

#[test]
fn a_bad_value_names_the_option_and_exits_2() {
    let out = gimbal(
        &[
            "interpolate",
            "--from",
            "quat:1,0",
            "--to",
            "quat:1,0,0,0",
            "--method",
            "slerp",
            "--t",
            "0",
        ],
        "",
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--from <SPEC>") && err.contains("quat needs 4 numbers"),
        "{err}"
    );
}

#[test]
fn exercise_show_and_check_agree_and_every_exit_path_is_taken() {
    let list = json(&gimbal(&["exercise", "list", "--json"], ""));
    assert_eq!(list.as_array().map(Vec::len), Some(20));
    let shown = json(&gimbal(
        &["exercise", "show", "quat-of", "--seed", "12", "--json"],
        "",
    ));
    let answer = shown["answer"].as_str().expect("the answer");
    // Right, and wrong with a diagnosis: both judged, exit 0.
    let right = json(&gimbal(
        &[
            "exercise", "check", "quat-of", "--seed", "12", "--answer", answer, "--json",
        ],
        "",
    ));
    assert_eq!(
        (right["correct"].as_bool(), right["diagnosis"].is_null()),
        (Some(true), true)
    );
    let q: Vec<&str> = answer.split(',').collect();
    let conjugate = format!("{},-{},-{},-{}", q[0], q[1], q[2], q[3]).replace("--", "");
    let wrong = json(&gimbal(
        &[
            "exercise", "check", "quat-of", "--seed", "12", "--answer", &conjugate, "--json",
        ],
        "",
    ));
    assert_eq!(wrong["diagnosis"], "inverse");
    assert!(wrong["off"].as_f64().expect("degrees") > 1.0);
    // Malformed, another kind, a bad id, a bad seed: exit 2, the reason on stderr.
    for (args, reason) in [
        (
            vec![
                "exercise", "check", "quat-of", "--seed", "12", "--answer", "1,2,x,4",
            ],
            "`x`, is not a number",
        ),
        (
            vec![
                "exercise",
                "check",
                "quat-of",
                "--seed",
                "12",
                "--answer",
                "euler:ZYX:1,2,3",
            ],
            "converting is the exercise",
        ),
        (
            vec!["exercise", "show", "quat-off", "--seed", "1"],
            "no exercise `quat-off`",
        ),
        (
            vec!["exercise", "show", "quat-of", "--seed", "-1"],
            "not a whole number",
        ),
        (vec!["exercise", "show", "quat-of"], "--seed"),
    ] {
        let out = gimbal(&args, "");
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(out.stdout.is_empty(), "{args:?}");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.contains(reason), "{args:?}: {stderr}");
    }
    let text = gimbal(&["exercise", "show", "euler-angles", "--seed", "1"], "");
    let text = String::from_utf8_lossy(&text.stdout);
    assert!(
        text.contains("convention = ") && text.contains("Answer: "),
        "{text}"
    );
}

#[test]
fn grade_reports_bad_rows_on_stderr_and_grades_the_rest() {
    let dir = std::env::temp_dir().join(format!("gimbal-grade-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    let file = dir.join("class.csv");
    std::fs::write(
        &file,
        "student,link,answer\nada,exercise=affine-order&seed=2,TR\nbob,exercise=affine-order&seed=2,RT\nbob,nonsense,TR\n",
    )
    .expect("written");
    let out = gimbal(&["grade", file.to_str().expect("UTF-8"), "--json"], "");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let lines: Vec<serde_json::Value> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).expect("JSON lines"))
        .collect();
    assert_eq!(lines.len(), 3, "two verdicts and a summary");
    assert_ne!(
        lines[0]["correct"], lines[1]["correct"],
        "TR and RT cannot both be right"
    );
    assert_eq!(lines[2]["summary"]["attempts"], 2);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("skipped line 4"), "{stderr}");
    let missing = gimbal(&["grade", "/no/such/class.csv"], "");
    assert_eq!(missing.status.code(), Some(2));
}
