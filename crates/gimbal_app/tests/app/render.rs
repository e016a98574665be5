//! `gimbal render`: a link's views drawn with no window, against a golden
//! image, and its bad input (exit code 2, a message, no file). Regenerate
//! the golden with `UPDATE_SNAPSHOTS=1`.

use crate::common;

use std::process::{Command, Output};

fn gimbal(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("gimbal-render-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    dir.join(name)
}

/// `gimbal render ARGS… -o NAME` in a scratch folder, which must succeed:
/// its JSON report and the picture.
fn render(args: &[&str], name: &str) -> (serde_json::Value, image::RgbaImage) {
    let file = scratch(name);
    let mut all = vec!["render"];
    all.extend_from_slice(args);
    all.extend(["-o", file.to_str().expect("a UTF-8 path")]);
    let out = gimbal(&all);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let report = serde_json::from_slice(&out.stdout).expect("JSON");
    (report, image::open(&file).expect("a PNG").to_rgba8())
}

#[test]
fn a_link_renders_the_views_the_app_shows() {
    let (report, image) = render(
        &[
            "--state",
            "lesson=interp&from=axis:0,0,1,0&to=axis:1,1,0,150&method=mlerp,slerp&t=0.4&theme=light",
            "--size",
            "800x500",
        ],
        "slerp.png",
    );
    assert_eq!(report["lesson"], "interp");
    assert_eq!(report["size"], serde_json::json!([800, 500]));
    assert_eq!(image.dimensions(), (800, 500));
    egui_kittest::image_snapshot_options(
        &image,
        "render_interp_800x500",
        &common::snapshot_options(),
    );
}

/// The view lesson's two views: the world with the camera's view volume,
/// and NDC, where the object is drawn through the projective matrix (the
/// vertex shader's divide by w) inside the box of the [0, 1] range.
#[test]
fn the_view_lesson_renders_the_world_and_ndc() {
    let (report, image) = render(
        &[
            "--state",
            "lesson=view&depth=zero&theme=light&rotation=axis:0,0,1,20",
            "--size",
            "800x400",
        ],
        "view.png",
    );
    assert_eq!(report["lesson"], "view");
    assert_eq!(image.dimensions(), (800, 400));
    egui_kittest::image_snapshot_options(
        &image,
        "render_view_800x400",
        &common::snapshot_options(),
    );
}

#[test]
fn a_transparent_figure_has_no_background_but_keeps_the_object() {
    let (report, image) = render(
        &[
            "--state",
            "lesson=euler&rotation=euler:ZYX:30,20,10",
            "--size",
            "400x300",
            "--transparent",
        ],
        "transparent.png",
    );
    assert_eq!(report["transparent"], true);
    let alpha = |x, y| image.get_pixel(x, y).0[3];
    assert_eq!(alpha(0, 0), 0, "the corner is clear");
    let opaque = image.pixels().filter(|p| p.0[3] == 255).count();
    let clear = image.pixels().filter(|p| p.0[3] == 0).count();
    let total = (400 * 300) as usize;
    assert!(
        opaque > total / 100,
        "the object and axes: {opaque} opaque pixels"
    );
    assert!(clear > total / 2, "the background: {clear} clear pixels");
}

#[test]
fn bad_input_exits_2_with_a_message_and_writes_nothing() {
    let file = scratch("never.png");
    let path = file.to_str().expect("a UTF-8 path");
    for (args, words) in [
        (
            vec!["render", "--state", "lesson=nope", "-o", path],
            "lesson",
        ),
        (
            vec!["render", "--state", "lesson=interp&t=2", "-o", path],
            "from 0 to 1",
        ),
        (
            vec![
                "render",
                "--state",
                "lesson=euler",
                "--size",
                "9000x10",
                "-o",
                path,
            ],
            "WIDTHxHEIGHT",
        ),
        (
            vec![
                "render",
                "--state",
                "lesson=euler",
                "--size",
                "big",
                "-o",
                path,
            ],
            "WIDTHxHEIGHT",
        ),
        (
            vec!["render", "--state", "lesson=euler", "-o", "figure.jpg"],
            ".png",
        ),
    ] {
        let out = gimbal(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.contains(words), "{args:?}: {stderr}");
        assert!(out.stdout.is_empty(), "{args:?}");
        assert!(!file.exists(), "{args:?} wrote a file");
    }
}

#[test]
fn lang_de_draws_german_labels_and_the_command_still_speaks_english() {
    let state = |lang: &str| {
        format!(
            "lesson=interp&from=axis:0,0,1,0&to=axis:1,1,0,150&method=slerp&t=0.4&theme=light&lang={lang}"
        )
    };
    let (_, english) = render(&["--state", &state("en"), "--size", "400x300"], "en.png");
    let (report, german) = render(&["--state", &state("de"), "--size", "400x300"], "de.png");
    assert_eq!(report["lesson"], "interp");
    // The keys' labels read "from" and "to" in English, "von" and "nach" in
    // German: the pictures differ there, and only a little.
    let differing = english
        .pixels()
        .zip(german.pixels())
        .filter(|(a, b)| a != b)
        .count();
    let all = 400 * 300;
    assert!(
        differing > 20 && differing < all / 20,
        "{differing} of {all} pixels differ"
    );
    // A bad key in a German link: the command's own message stays English.
    let out = gimbal(&[
        "render",
        "--state",
        "lang=de&decimals=99",
        "-o",
        scratch("never.png").to_str().expect("a UTF-8 path"),
    ]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("is no whole number"), "{stderr}");
}
