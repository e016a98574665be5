//! `gimbal posters`: a page's boxes get their posters and nothing else of
//! the page changes; a second run changes nothing; a bad box is reported
//! by its line and left alone; and the notes example's posters are those
//! the command makes today (so they are not stale).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A scratch folder of this test's own, emptied first.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("gimbal-posters-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    dir
}

fn posters(page: &Path, scale: &str) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .args([
            "posters",
            page.to_str().expect("a UTF-8 path"),
            "--scale",
            scale,
        ])
        .output()
        .expect("gimbal runs")
}

fn summary(output: &Output) -> serde_json::Value {
    serde_json::from_slice(&output.stdout).unwrap_or_else(|err| {
        panic!(
            "not JSON ({err}): {}\n{}",
            String::from_utf8_lossy(&output.stdout),
            String::from_utf8_lossy(&output.stderr)
        )
    })
}

/// The names of the files in `dir`, sorted.
fn files_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .map(|entries| {
            entries
                .flatten()
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    names.sort();
    names
}

const PAGE: &str = "<!doctype html>\n<html><body>\n<!-- figures -->\n\
<div class=\"figure\" data-gimbal=\"lesson=quat&amp;rotation=axis:0,0,1,90\"\n     style=\"width: 320px; height: 200px\"></div>\n\
<p>Between the figures, text &amp; more, kept as it is.</p>\n\
<div data-gimbal=\"lesson=euler&amp;decimals=99\" style=\"width: 320px; height: 200px\"></div>\n\
<div data-gimbal='lesson=matrix&amp;theme=dark' data-controls=none width=\"240\" height=\"160\"></div>\n\
</body></html>\n";

#[test]
fn a_page_gets_its_posters_once_and_keeps_everything_else() {
    let dir = scratch("page");
    let page = dir.join("notes.html");
    std::fs::write(&page, PAGE).expect("the page is written");

    let first = posters(&page, "2");
    assert_eq!(first.status.code(), Some(1), "a bad box fails the run");
    let stderr = String::from_utf8_lossy(&first.stderr);
    assert!(
        stderr.contains("notes.html:7:") && stderr.contains("decimals"),
        "the bad box is named by its line: {stderr}"
    );
    let report = summary(&first);
    assert_eq!(report["changed"], true);
    assert_eq!(report["skipped"], 1);
    // The quaternion figure follows the reader's theme: a light and a dark
    // poster; the matrix figure's link sets its theme: one.
    let made = report["posters"].as_array().expect("a list");
    assert_eq!(made.len(), 3);
    assert!(made.iter().all(|p| p["made"] == true));

    let html = std::fs::read_to_string(&page).expect("the page");
    let names = files_in(&dir.join("notes.posters"));
    assert_eq!(names.len(), 3, "{names:?}");
    let quat = names
        .iter()
        .find(|n| n.starts_with("quat-") && !n.starts_with("quat-dark-"))
        .expect("quat");
    let quat_dark = names
        .iter()
        .find(|n| n.starts_with("quat-dark-"))
        .expect("dark");
    let matrix = names
        .iter()
        .find(|n| n.starts_with("matrix-"))
        .expect("matrix");
    // Each box got its poster as an image first inside it (with the dark
    // one in a picture where the figure follows the reader's theme); every
    // other byte is as it was.
    let expected = PAGE
        .replace(
            "height: 200px\"></div>\n<p>",
            &format!(
                "height: 200px\"><picture class=\"gimbal-poster\">\
                 <source media=\"(prefers-color-scheme: dark)\" srcset=\"notes.posters/{quat_dark}\">\
                 <img src=\"notes.posters/{quat}\" width=\"320\" height=\"200\" \
                 alt=\"A Gimbal figure: Quaternions\" decoding=\"async\" fetchpriority=\"high\">\
                 </picture></div>\n<p>"
            ),
        )
        .replace(
            "height=\"160\"></div>",
            &format!(
                "height=\"160\"><img class=\"gimbal-poster\" src=\"notes.posters/{matrix}\" \
                 width=\"240\" height=\"160\" alt=\"A Gimbal figure: Rotation matrices\" \
                 decoding=\"async\" fetchpriority=\"high\"></div>"
            ),
        );
    assert_eq!(html, expected);
    // At the box's size, twice as many pixels each way.
    let image = image::open(dir.join("notes.posters").join(quat)).expect("a PNG");
    assert_eq!((image.width(), image.height()), (640, 400));
    let image = image::open(dir.join("notes.posters").join(matrix)).expect("a PNG");
    assert_eq!((image.width(), image.height()), (480, 320));
    // The dark poster is the figure as a reader who prefers dark sees it.
    let brightness = |name: &str| {
        let image = image::open(dir.join("notes.posters").join(name))
            .expect("a PNG")
            .into_luma8();
        image.pixels().map(|p| f64::from(p[0])).sum::<f64>()
            / f64::from(image.width() * image.height())
    };
    assert!(
        brightness(quat_dark) < 0.5 * brightness(quat),
        "{} vs {}",
        brightness(quat_dark),
        brightness(quat)
    );

    // Again: nothing made, nothing changed.
    let again = summary(&posters(&page, "2"));
    assert_eq!(again["changed"], false);
    assert!(
        again["posters"]
            .as_array()
            .expect("a list")
            .iter()
            .all(|p| p["made"] == false)
    );
    assert_eq!(std::fs::read_to_string(&page).expect("the page"), html);

    // A figure that changes gets new posters, and the old ones go.
    std::fs::write(&page, html.replace("axis:0,0,1,90", "axis:0,0,1,45")).expect("edited");
    let changed = summary(&posters(&page, "2"));
    assert_eq!(changed["removed"].as_array().expect("a list").len(), 2);
    let now = files_in(&dir.join("notes.posters"));
    assert_eq!(now.len(), 3);
    assert!(
        !now.contains(quat) && !now.contains(quat_dark),
        "the old quat poster is removed: {now:?}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_notes_example_has_todays_posters() {
    let examples = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../web/examples");
    let dir = scratch("notes");
    let page = dir.join("notes.html");
    std::fs::copy(examples.join("notes.html"), &page).expect("notes.html");
    std::fs::create_dir_all(dir.join("notes.posters")).expect("a folder");
    for name in files_in(&examples.join("notes.posters")) {
        std::fs::copy(
            examples.join("notes.posters").join(&name),
            dir.join("notes.posters").join(&name),
        )
        .expect("a poster");
    }
    let output = posters(&page, "2");
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let report = summary(&output);
    assert_eq!(
        report["changed"], false,
        "web/examples/notes.html lacks posters: run `gimbal posters web/examples/notes.html --scale 2`"
    );
    assert_eq!(
        report["removed"],
        serde_json::json!([]),
        "stale posters in web/examples/notes.posters"
    );
    assert!(
        report["posters"]
            .as_array()
            .expect("a list")
            .iter()
            .all(|p| p["made"] == false)
    );
    let _ = std::fs::remove_dir_all(&dir);
}
