//! Gimbal in German: the link's `lang` key and the reader's languages, the
//! decimal comma in what is shown and typed, and snapshots of every lesson
//! in German (a laptop in light, a phone, a projector).
//! Regenerate with `UPDATE_SNAPSHOTS=1 cargo test -p gimbal_app`.

use crate::common;

use common::{snapshot_options, value_of};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use gimbal_app::GimbalApp;
use gimbal_app::link::state::ThemeChoice;
use gimbal_app::words::Lang;

use common::app;

fn laptop(lang: Lang, link: &str) -> Harness<'static, GimbalApp> {
    app(egui::vec2(1280.0, 800.0), lang, link)
}

#[test]
fn a_german_reader_gets_german_and_lang_en_wins_over_it() {
    let h = laptop(Lang::De, "");
    assert!(h.query_by_label("Drehmatrizen").is_some(), "German heading");
    assert!(h.query_by_label("Rotation matrices").is_none());
    // No `lang` key: the link does not force the reader's language on others.
    assert!(!h.state().link().contains("lang="), "{}", h.state().link());

    let h = laptop(Lang::De, "lesson=matrix&lang=en");
    assert!(h.query_by_label("Rotation matrices").is_some());
    assert!(h.state().link().contains("lang=en"));

    let h = laptop(Lang::En, "lesson=euler&lang=de");
    assert!(h.query_by_label("Euler-Winkel").is_some());
}

#[test]
fn a_bad_lang_is_reported_in_the_reader_language_and_the_rest_applies() {
    let h = laptop(Lang::De, "lesson=quat&lang=fr");
    assert_eq!(h.state().state().lesson, "quat");
    let issue = &h.state().link_issues()[0];
    assert_eq!(issue.key, "lang");
    assert_eq!(
        issue.message, "`fr` ist keine Sprache von Gimbal: en, de",
        "{issue}"
    );
    // A link in German is reported in German, whatever the reader's language.
    let h = laptop(Lang::En, "lang=de&decimals=12");
    assert!(
        h.state().link_issues()[0]
            .message
            .contains("keine ganze Zahl"),
        "{:?}",
        h.state().link_issues()
    );
}

#[test]
fn numbers_show_a_decimal_comma_and_fields_take_either_mark() {
    let mut h = laptop(
        Lang::De,
        "lesson=matrix&rotation=euler:ZYX:30,20,10&decimals=4",
    );
    // cos 30° in the elementary rotation Rz(30°), with a comma.
    assert!(h.query_all_by_label("0,8660").count() >= 1);
    assert!(h.query_by_label("0.8660").is_none());
    // The link keeps the dot: the text format separates numbers with commas.
    assert!(h.state().link().contains("rotation=euler:ZYX:30,20,10"));

    for typed in ["0,5", "0.25"] {
        h.get_by_label("Eintrag r11").click();
        h.run();
        h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
        h.get_by_label("Eintrag r11").type_text(typed);
        h.key_press(egui::Key::Enter);
        h.run();
        let expected = typed.replace(',', ".").parse::<f64>().expect("a number");
        assert_eq!(value_of(&h, "Eintrag r11"), expected, "typed {typed}");
    }
}

#[test]
fn the_settings_choice_is_kept_in_the_state_and_automatic_follows_the_reader() {
    let mut h = laptop(Lang::En, "");
    h.get_by_label("Settings").click();
    h.run();
    h.get_by_label("Deutsch").click();
    h.run();
    h.run();
    assert_eq!(h.state().state().lang, Some(Lang::De));
    assert!(h.query_by_label("Drehmatrizen").is_some());
    assert!(h.state().link().contains("lang=de"));
    // "Automatic (English)": the reader's own language again.
    h.get_by_label("Einstellungen").click();
    h.run();
    h.get_by_label("Automatisch (English)").click();
    h.run();
    h.run();
    assert_eq!(h.state().state().lang, None);
    assert!(h.query_by_label("Rotation matrices").is_some());
}

/// Snapshots `lesson` in German on `size`, presenting or not, as
/// `de_{name}`.
fn snapshot(lesson: &str, size: egui::Vec2, present: bool, name: &str) {
    let link = format!("lesson={lesson}&rotation=euler:ZYX:30,-20,60&theme=light&lang=de");
    let mut h = app(size, Lang::En, &link);
    assert_eq!(h.state().state().theme, ThemeChoice::Light);
    // Presentation mode as a teacher turns it on, after the page has opened.
    h.state_mut().state_mut().present = present;
    h.run();
    h.run();
    h.snapshot_options(format!("de_{name}"), &snapshot_options());
}

/// One test per snapshot: kittest keeps one snapshot record per test.
macro_rules! german_snapshots {
    ($($test:ident: $lesson:literal, $width:literal x $height:literal, $present:literal, $name:literal;)*) => {
        $(
            #[test]
            fn $test() {
                snapshot($lesson, egui::vec2($width, $height), $present, $name);
            }
        )*
    };
}

german_snapshots! {
    snapshot_affine_in_german: "affine", 1280.0 x 800.0, false, "affine_light";
    snapshot_matrix_in_german: "matrix", 1280.0 x 800.0, false, "matrix_light";
    snapshot_euler_in_german: "euler", 1280.0 x 800.0, false, "euler_light";
    snapshot_rodrigues_in_german: "rodrigues", 1280.0 x 800.0, false, "rodrigues_light";
    snapshot_quat_in_german: "quat", 1280.0 x 800.0, false, "quat_light";
    snapshot_interp_in_german: "interp", 1280.0 x 800.0, false, "interp_light";
    snapshot_view_in_german: "view", 1280.0 x 800.0, false, "view_light";
    snapshot_view_in_german_on_a_phone: "view", 390.0 x 844.0, false, "view_phone_390x844";
    snapshot_view_in_german_on_a_projector: "view", 1920.0 x 1080.0, true, "view_present_1920x1080";
    snapshot_german_on_a_phone: "euler", 390.0 x 844.0, false, "euler_phone_390x844";
    snapshot_german_on_a_projector: "euler", 1920.0 x 1080.0, true, "euler_present_1920x1080";
    snapshot_german_on_a_wide_desktop: "affine", 1920.0 x 1080.0, false, "affine_1920x1080";
}

#[test]
fn every_lesson_has_its_german_snapshot() {
    let folder = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/snapshots");
    for lesson in gimbal_app::lessons::LESSONS {
        let file = folder.join(format!("de_{}_light.png", lesson.id()));
        assert!(file.exists(), "{} has no German snapshot", lesson.id());
    }
}

#[test]
fn nothing_is_cut_off_or_overlaps_on_a_phone_a_laptop_a_desktop_or_a_projector_in_either_language()
{
    let mut failures = Vec::new();
    // An ordinary rotation, and one with every note shown: gimbal lock in
    // ZYX, and a quaternion given with w < 0.
    for rotation in ["euler:ZYX:30,-20,60", "quat:-0.5,0.5,0.5,0.5"] {
        for lang in [Lang::De, Lang::En] {
            for lesson in gimbal_app::lessons::LESSONS {
                for (size, present) in [
                    (egui::vec2(390.0, 844.0), false),
                    (egui::vec2(1280.0, 800.0), false),
                    (egui::vec2(1680.0, 1050.0), false),
                    (egui::vec2(1920.0, 1080.0), true),
                ] {
                    let link = format!(
                        "lesson={}&rotation={rotation}&lang={}",
                        lesson.id(),
                        lang.code()
                    );
                    let mut h = app(size, Lang::En, &link);
                    h.state_mut().state_mut().present = present;
                    h.run();
                    // The representations, folded under the lesson, too
                    // (beside it they are open already).
                    if h.state().viewport_rects().1 != "wide" {
                        h.get_by_label(lang.catalog().representations).click();
                        h.run();
                    }
                    h.run();
                    for problem in common::cut_off(&h)
                        .into_iter()
                        .chain(common::overlapping(&h))
                    {
                        failures.push(format!(
                            "{} {lang:?} {rotation} {}×{}: {problem}",
                            lesson.id(),
                            size.x,
                            size.y
                        ));
                    }
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
