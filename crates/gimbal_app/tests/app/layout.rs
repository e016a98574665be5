//! The 3D view keeps at least half the screen: every lesson, at widths from
//! 320 to 2560 points in both orientations, with a mouse and touched, in
//! both languages, presenting or not, with every panel open. The views'
//! share is measured along the way the layout splits the screen: their
//! height when the controls sit below them, their width beside panels.
//!
//! No GPU is needed to lay the frame out, so this runs without one (the
//! views are placeholders) and sweeps hundreds of screens in seconds.

use crate::common;

use egui_kittest::Harness;
use gimbal_app::words::Lang;
use gimbal_app::{AppOptions, GimbalApp};

const WIDTHS: [f32; 14] = [
    320.0, 390.0, 480.0, 600.0, 768.0, 820.0, 1024.0, 1180.0, 1280.0, 1440.0, 1680.0, 1920.0,
    2200.0, 2560.0,
];

/// A screen `width` points wide, in landscape or in portrait: a phone's
/// 19.5:9 where narrow, else 16:10; never under 240 points tall.
fn screen(width: f32, portrait: bool) -> egui::Vec2 {
    let ratio: f32 = if width < 500.0 { 19.5 / 9.0 } else { 1.6 };
    let height = if portrait {
        width * ratio
    } else {
        width / ratio
    };
    egui::vec2(width, height.round().max(240.0))
}

/// A finger on the screen, away from every control (egui then knows it
/// has a touch screen).
fn touch(h: &mut Harness<'_, GimbalApp>) {
    for phase in [egui::TouchPhase::Start, egui::TouchPhase::End] {
        h.event(egui::Event::Touch {
            device_id: egui::TouchDeviceId(1),
            id: egui::TouchId(1),
            phase,
            pos: egui::pos2(1.0, 1.0),
            force: None,
        });
    }
}

/// The views' share of a `size` screen and the layout's name, after the
/// frame settles.
fn views_share(h: &mut Harness<'_, GimbalApp>, size: egui::Vec2) -> (f32, &'static str) {
    h.set_size(size);
    h.run();
    h.run();
    let (union, layout) = common::views_union(h);
    // Presentation mode draws at zoom 2: the screen is half as many points.
    let points = size / h.ctx.zoom_factor();
    let share = if layout == "stacked" {
        union.height() / points.y
    } else {
        union.width() / points.x
    };
    (share, layout)
}

/// Every lesson at every width in both orientations, with a mouse and
/// touched, in `lang`, presenting or not: the screens where the views have
/// less than half, as lines; and how many screens were checked.
fn screens_where_the_view_has_less_than_half(lang: Lang, present: bool) -> (Vec<String>, usize) {
    let mut failures = Vec::new();
    let mut checked = 0;
    for touched in [false, true] {
        for lesson in gimbal_app::lessons::LESSONS {
            let mut h = Harness::builder()
                .with_size(screen(1280.0, false))
                .build_eframe(move |cc| {
                    GimbalApp::new(
                        cc,
                        AppOptions {
                            lang,
                            ..AppOptions::default()
                        },
                    )
                });
            let state = h.state_mut().state_mut();
            state.lesson = lesson.id().to_owned();
            state.present = present;
            if touched {
                touch(&mut h);
            }
            for width in WIDTHS {
                for size in [screen(width, false), screen(width, true)] {
                    let (share, layout) = views_share(&mut h, size);
                    checked += 1;
                    if share < 0.5 - 1e-3 {
                        failures.push(format!(
                            "{} {lang:?} touched={touched} present={present} {}×{}: \
                             {layout}, the views have {:.0} %",
                            lesson.id(),
                            size.x,
                            size.y,
                            share * 100.0
                        ));
                    }
                }
            }
        }
    }
    (failures, checked)
}

/// The sweep in four tests (a language, presenting or not), which run
/// side by side.
fn assert_the_view_keeps_half_the_screen(lang: Lang, present: bool) {
    let (failures, checked) = screens_where_the_view_has_less_than_half(lang, present);
    let screens = 2 * gimbal_app::lessons::LESSONS.len() * WIDTHS.len() * 2;
    assert_eq!(
        checked, screens,
        "every lesson, width, orientation and input"
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_view_keeps_half_the_screen_in_english() {
    assert_the_view_keeps_half_the_screen(Lang::En, false);
}

#[test]
fn the_view_keeps_half_the_screen_in_german() {
    assert_the_view_keeps_half_the_screen(Lang::De, false);
}

#[test]
fn the_view_keeps_half_the_screen_presenting_in_english() {
    assert_the_view_keeps_half_the_screen(Lang::En, true);
}

#[test]
fn the_view_keeps_half_the_screen_presenting_in_german() {
    assert_the_view_keeps_half_the_screen(Lang::De, true);
}

/// Each language has its sweeps above.
#[test]
fn the_sweeps_cover_every_language() {
    assert_eq!(Lang::ALL, [Lang::En, Lang::De]);
}

#[test]
fn a_landscape_tablet_folds_the_representations_into_one_panel() {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1180.0, 820.0))
        .build_eframe(|cc| GimbalApp::new(cc, AppOptions::default()));
    h.state_mut().state_mut().lesson = "euler".into();
    touch(&mut h);
    let (share, layout) = views_share(&mut h, egui::vec2(1180.0, 820.0));
    assert_eq!(layout, "narrow");
    assert!(share >= 0.5, "the views have {share}");
}
