//! Every control the web page's mirror shows has a name, not only on first
//! load: after each button of each lesson (its presets, its try-this
//! actions, the menus they open) and in the states its try-this line leads
//! to, in both languages, on a phone, a laptop and a projector. A panel
//! that overflows gains a scroll bar, which egui leaves unnamed: the mirror
//! leaves it out (the browser's access suite runs axe-core on such states).
//!
//! No GPU is needed to lay a frame out, so this runs without one.

use crate::common::{TreeTap, unnamed_controls};

use egui::accesskit::{Action, Role};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use gimbal_app::words::Lang;
use gimbal_app::{AppOptions, GimbalApp};

/// The screens, as (name, size in points, presenting).
const SCREENS: [(&str, egui::Vec2, bool); 3] = [
    ("phone", egui::vec2(390.0, 844.0), false),
    ("laptop", egui::vec2(1280.0, 800.0), false),
    ("projector", egui::vec2(1920.0, 1080.0), true),
];

/// Where the lessons' try-this lines lead, beyond a button's click.
const TRIED: [&str; 6] = [
    "lesson=matrix&rotation=matrix:2,0,0,0,1,0,0,0,1",
    "lesson=euler&rotation=euler:ZYX:40,90,-25",
    "lesson=affine&stack=translate:1.5,0,0*rotz:90&reversed=1",
    "lesson=rodrigues&rotation=axis:2,-1,2,180",
    "lesson=quat&rotation=quat:-1,0,0,0",
    "lesson=interp&to=axis:0,0,1,180&t=0.5",
];

fn app(lang: Lang, size: egui::Vec2, link: String) -> (Harness<'static, GimbalApp>, TreeTap) {
    let options = AppOptions {
        lang,
        link: Some(link),
        ..AppOptions::default()
    };
    let mut h = Harness::builder()
        .with_size(size)
        .build_eframe(move |cc| GimbalApp::new(cc, options));
    let tap = TreeTap::add(&h);
    h.run_steps(3);
    (h, tap)
}

/// The names of the buttons of the frame shown, each once.
fn buttons(h: &Harness<'_, GimbalApp>) -> Vec<String> {
    let mut names: Vec<String> = h
        .query_all_by_role(Role::Button)
        .filter(|node| node.accesskit_node().data().supports_action(Action::Click))
        .filter_map(|node| node.accesskit_node().label())
        .collect();
    names.sort();
    names.dedup();
    names
}

/// Each screen's lessons, their buttons clicked one at a time from the
/// lesson's first frame, then the try-this states: where a control had no
/// name, as lines; and how many frames were checked.
fn unnamed_after_interaction(lang: Lang) -> (Vec<String>, usize) {
    let mut found = Vec::new();
    let mut checked = 0;
    let mut check = |tap: &TreeTap, what: &str| {
        checked += 1;
        for control in unnamed_controls(&tap.last()) {
            found.push(format!("{what} ({lang:?}): {control}"));
        }
    };
    for (screen, size, present) in SCREENS {
        let present = if present { "&present=1" } else { "" };
        for lesson in gimbal_app::lessons::LESSONS {
            let link = format!("lesson={}{present}", lesson.id());
            let (mut h, tap) = app(lang, size, link.clone());
            check(&tap, &format!("{screen}, {link}"));
            let first = h.state().state().clone();
            for name in buttons(&h) {
                *h.state_mut().state_mut() = first.clone();
                h.run_steps(2);
                let Some(button) = h.query_all_by_role_and_label(Role::Button, &name).next() else {
                    continue;
                };
                button.click_accesskit();
                h.run_steps(3);
                check(&tap, &format!("{screen}, {link}, after `{name}`"));
            }
        }
        for tried in TRIED {
            let link = format!("{tried}{present}");
            let (h, tap) = app(lang, size, link.clone());
            assert!(
                h.state().link_issues().is_empty(),
                "{link}: {:?}",
                h.state().link_issues()
            );
            check(&tap, &format!("{screen}, {link}"));
        }
    }
    (found, checked)
}

fn assert_every_control_is_named(lang: Lang) {
    let (found, checked) = unnamed_after_interaction(lang);
    // 3 screens × (6 first frames + 6 try-this states), and each button.
    assert!(checked > 200, "only {checked} frames checked");
    assert!(
        found.is_empty(),
        "controls without a name:\n{}",
        found.join("\n")
    );
}

#[test]
fn every_mirrored_control_is_named_after_each_button_in_english() {
    assert_every_control_is_named(Lang::En);
}

#[test]
fn every_mirrored_control_is_named_after_each_button_in_german() {
    assert_every_control_is_named(Lang::De);
}

/// The scroll bar is left out because a control reached with Tab asks to be
/// scrolled into view (`web/mirror.js` sends `scroll` on focus, which is
/// accesskit's `ScrollIntoView`): on a phone, the affine lesson's panel
/// overflows, and its last button, below the screen, comes into sight.
#[test]
fn a_control_below_its_panel_scrolls_into_view_when_asked() {
    let (screen, size, _) = SCREENS[0];
    let (mut h, _tap) = app(Lang::En, size, "lesson=affine".to_owned());
    let hidden = h
        .query_all_by_role(Role::Button)
        .filter(|node| node.rect().min.y > size.y)
        .filter_map(|node| node.accesskit_node().label())
        .next_back()
        .unwrap_or_else(|| panic!("on a {screen}, the affine panel overflows the screen"));
    h.get_by_role_and_label(Role::Button, &hidden)
        .scroll_to_me();
    h.run_steps(3);
    let rect = h.get_by_role_and_label(Role::Button, &hidden).rect();
    assert!(
        rect.min.y >= 0.0 && rect.max.y <= size.y,
        "`{hidden}` is at {rect:?}, not on the {}-point screen",
        size.y
    );
}
