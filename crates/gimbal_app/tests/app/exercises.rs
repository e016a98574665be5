//! Each lesson's Exercises part, driven as a student would: open an
//! exercise from a link, type a right answer and a wrong one, read the
//! diagnosis, take the hint, show the solution, draw a new variant; on a
//! laptop, a phone and a projector, in both languages.
//! Regenerate the snapshots with `UPDATE_SNAPSHOTS=1 cargo test -p gimbal_app`.

use crate::common;

use common::{app, cut_off, overlapping, snapshot_options};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use gimbal_app::GimbalApp;
use gimbal_app::exercises::{Feedback, Mark};
use gimbal_app::words::Lang;
use gimbal_math::exercise::{Exercise, ExerciseId, answer_text};

const LAPTOP: egui::Vec2 = egui::vec2(1280.0, 800.0);
const PHONE: egui::Vec2 = egui::vec2(390.0, 844.0);
const PROJECTOR: egui::Vec2 = egui::vec2(1920.0, 1080.0);

/// The answer field names of three Euler angles.
const THETAS: [&str; 3] = ["answer θ₁", "answer θ₂", "answer θ₃"];

/// Types `values` into the fields named `names`, in order.
fn type_answer(h: &mut Harness<'static, GimbalApp>, names: &[&str], values: &[String]) {
    for (name, value) in names.iter().zip(values) {
        click(h, name);
        h.get_by_label(name).type_text(value);
        h.run();
    }
}

/// Clicks the widget labelled `label`, scrolled into sight first (a phone's
/// sheet shows part of the panel).
fn click(h: &mut Harness<'static, GimbalApp>, label: &str) {
    h.get_by_label(label).scroll_to_me();
    h.run();
    h.get_by_label(label).click();
    h.run();
}

/// Euler-angles seed 3's right answer, and the same with θ₁ and θ₃ swapped.
fn euler_answers() -> (Vec<String>, Vec<String>) {
    let exercise = Exercise::new(ExerciseId::EulerAngles, 3);
    let right: Vec<String> = exercise
        .expected()
        .numbers()
        .iter()
        .map(|v| format!("{v}"))
        .collect();
    let swapped = vec![right[2].clone(), right[1].clone(), right[0].clone()];
    (right, swapped)
}

#[test]
fn a_wrong_answer_is_diagnosed_and_a_right_one_solves_the_exercise() {
    let mut h = app(LAPTOP, Lang::En, "exercise=euler-angles&seed=3");
    assert_eq!(
        h.state().state().lesson,
        "euler",
        "the exercise opens its lesson"
    );
    let (right, swapped) = euler_answers();
    type_answer(&mut h, &THETAS, &swapped);
    click(&mut h, "Check");
    let verdict = h.state().exercise().verdict().copied().expect("judged");
    assert!(!verdict.correct);
    assert_eq!(verdict.diagnosis.map(|d| d.code()), Some("angle_order"));
    h.get_by_label_contains("The first and third angles are swapped");
    h.get_by_label_contains("° off");
    h.get_by_label("Attempts: 1");
    // The answer's rotation beside the right one, as ghosts.
    let ghosts = h.state().views(true)[0].scene.moving_ghosts.len();
    assert_eq!(ghosts, 2, "the right answer and the student's");
    assert_eq!(
        h.state().progress().mark(ExerciseId::EulerAngles),
        Mark::Tried
    );
    h.snapshot_options("exercise_euler_wrong", &snapshot_options());

    for (name, value) in THETAS.iter().zip(&right) {
        h.get_by_label(name).click();
        h.run();
        h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
        h.run();
        h.get_by_label(name).type_text(value);
        h.run();
    }
    // Enter in a field checks too.
    h.get_by_label(THETAS[2]).click();
    h.run();
    h.key_press(egui::Key::Enter);
    h.run();
    let verdict = h.state().exercise().verdict().copied().expect("judged");
    assert!(verdict.correct, "{verdict:?}");
    h.get_by_label("Right.");
    h.get_by_label("Attempts: 2");
    assert_eq!(
        h.state().progress().mark(ExerciseId::EulerAngles),
        Mark::Solved
    );
}

#[test]
fn a_malformed_answer_names_the_field_and_counts_no_attempt() {
    let mut h = app(LAPTOP, Lang::En, "exercise=quat-of&seed=5");
    type_answer(
        &mut h,
        &["answer w", "answer x"],
        &["1".into(), "half".into()],
    );
    click(&mut h, "Check");
    assert_eq!(
        h.state().exercise().feedback,
        Some(Feedback::Malformed("x: `half` is not a number".into()))
    );
    assert_eq!(h.state().exercise().attempts, 0);
    assert_eq!(h.state().progress().mark(ExerciseId::QuatOf), Mark::New);
}

#[test]
fn a_pasted_answer_fills_the_fields() {
    let mut h = app(LAPTOP, Lang::En, "exercise=quat-of&seed=5");
    let exercise = Exercise::new(ExerciseId::QuatOf, 5);
    let text = format!(
        "[{}]",
        answer_text(&exercise.expected(), exercise.form()).replace(',', ", ")
    );
    type_answer(&mut h, &["answer w"], &[text]);
    assert_eq!(h.state().exercise().fields.len(), 4);
    click(&mut h, "Check");
    assert!(h.state().exercise().verdict().is_some_and(|v| v.correct));
}

#[test]
fn the_hint_the_solution_and_a_new_variant() {
    let mut h = app(LAPTOP, Lang::En, "exercise=euler-angles&seed=3");
    click(&mut h, "Hint");
    h.get_by_label_contains("Uppercase letters turn about the body's own");
    click(&mut h, "Show solution");
    h.get_by_label("Solution:");
    // The solution is worked through the lesson's own panel: its rotation
    // and convention are the exercise's.
    let exercise = Exercise::new(ExerciseId::EulerAngles, 3);
    let state = h.state().state();
    assert!(
        state
            .rotation
            .rotation()
            .angle_to(&exercise.target().expect("a target"))
            < 1e-9
    );
    assert_eq!(state.convention.name(), "zxy");
    click(&mut h, "New variant");
    let seed = h
        .state()
        .state()
        .exercise
        .and_then(|c| c.seed)
        .expect("a seed");
    assert_ne!(seed, 3);
    assert!(
        h.state()
            .link()
            .contains(&format!("exercise=euler-angles&seed={seed}"))
    );
    assert!(h.state().exercise().feedback.is_none() && !h.state().exercise().solution);
    click(&mut h, "Close");
    assert_eq!(h.state().state().exercise, None);
    assert!(!h.state().link().contains("exercise="));
    h.get_by_label("Exercises");
}

#[test]
fn a_link_without_a_seed_draws_one_and_writes_it() {
    let h = app(LAPTOP, Lang::En, "exercise=rodrigues-point");
    let link = h.state().link();
    let seed = h
        .state()
        .state()
        .exercise
        .and_then(|c| c.seed)
        .expect("drawn");
    assert!(
        link.contains(&format!("exercise=rodrigues-point&seed={seed}")),
        "{link}"
    );
    assert!(link.contains("lesson=rodrigues"));
}

#[test]
fn the_list_opens_an_exercise_and_leaving_the_lesson_closes_it() {
    let mut h = app(LAPTOP, Lang::En, "lesson=quat");
    click(&mut h, "Exercises");
    click(&mut h, "A quaternion product");
    assert_eq!(
        h.state().state().exercise.map(|c| c.id),
        Some(ExerciseId::QuatProduct)
    );
    h.get_by_label_contains("Multiply the two quaternions");
    h.state_mut().state_mut().lesson = "affine".into();
    h.run();
    assert_eq!(h.state().state().exercise, None);
}

#[test]
fn a_choice_is_picked_and_checked() {
    let mut h = app(LAPTOP, Lang::En, "exercise=affine-order&seed=2");
    let exercise = Exercise::new(ExerciseId::AffineOrder, 2);
    let right = answer_text(&exercise.expected(), exercise.form());
    let wrong = if right == "TR" { "R · T" } else { "T · R" };
    click(&mut h, "Check");
    assert_eq!(
        h.state().exercise().feedback,
        Some(Feedback::Malformed("Pick one of the answers".into()))
    );
    click(&mut h, wrong);
    click(&mut h, "Check");
    assert_eq!(
        h.state()
            .exercise()
            .verdict()
            .and_then(|v| v.diagnosis)
            .map(|d| d.code()),
        Some("order")
    );
    // The picture: the object as the drawn product places it.
    assert!(!h.state().views(true)[0].scene.ghosts.is_empty());
}

#[test]
fn matching_the_ghost_reports_the_angle_left_and_never_the_numbers() {
    let mut h = app(LAPTOP, Lang::En, "lesson=quat&exercise=match-ghost&seed=9");
    let exercise = Exercise::new(ExerciseId::MatchGhost, 9);
    let target = exercise.target().expect("a target");
    h.get_by_label_contains("Still ");
    let q = target.quat();
    assert!(
        h.query_by_label_contains(&format!("{:.3}", q.w)).is_none(),
        "the target's numbers show before the solution"
    );
    // Turn the object onto the ghost (within 2°), as the controls would.
    let near =
        gimbal_math::rotation::Rotation::from_axis_angle(glam::DVec3::Z, 1.5_f64.to_radians())
            .expect("valid")
            .after(&target);
    let spec = format!(
        "quat:{},{},{},{}",
        near.quat().w,
        near.quat().x,
        near.quat().y,
        near.quat().z
    );
    h.state_mut()
        .state_mut()
        .rotation
        .set(spec.parse().expect("a spec"))
        .expect("a rotation");
    h.run();
    h.get_by_label("Still 1.5° off");
    click(&mut h, "Check");
    assert!(h.state().exercise().verdict().is_some_and(|v| v.correct));
}

/// Opens `link`, answers `answer` if any (else leaves the fields), checks,
/// and shows the hint and the solution: every text the card can show.
fn everything_shown(
    size: egui::Vec2,
    lang: Lang,
    link: &str,
    present: bool,
) -> Harness<'static, GimbalApp> {
    let mut h = app(size, lang, link);
    h.state_mut().state_mut().present = present;
    h.run();
    let t = lang.catalog();
    click(&mut h, t.ex_check);
    click(&mut h, t.ex_hint);
    h.run();
    h
}

#[test]
fn no_exercise_is_cut_off_or_overlaps_on_a_phone_a_laptop_or_a_projector_in_either_language() {
    let mut failures = Vec::new();
    for lang in [Lang::En, Lang::De] {
        for id in ExerciseId::ALL {
            for (size, present) in [(PHONE, false), (LAPTOP, false), (PROJECTOR, true)] {
                let link = format!("lang={}&exercise={id}&seed=1", lang.code());
                let h = everything_shown(size, lang, &link, present);
                for problem in cut_off(&h).into_iter().chain(overlapping(&h)) {
                    failures.push(format!("{id} {lang:?} {}×{}: {problem}", size.x, size.y));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// An Euler answer on `size`, wrong then (if `right`) right, in `lang`.
fn answered(
    size: egui::Vec2,
    lang: Lang,
    present: bool,
    right: bool,
) -> Harness<'static, GimbalApp> {
    let link = format!("lang={}&exercise=euler-angles&seed=3", lang.code());
    let mut h = app(size, lang, &link);
    h.state_mut().state_mut().present = present;
    h.run();
    let (good, swapped) = euler_answers();
    let values = if right { good } else { swapped };
    let names: Vec<String> = ["θ₁", "θ₂", "θ₃"]
        .iter()
        .map(|n| gimbal_app::words::fill(lang.catalog().ex_field_name, &[n]))
        .collect();
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    type_answer(&mut h, &names, &values);
    click(&mut h, lang.catalog().ex_check);
    assert_eq!(
        h.state().exercise().verdict().map(|v| v.correct),
        Some(right)
    );
    h
}

/// A snapshot test per language, screen and verdict (one harness each).
macro_rules! snapshots {
    ($($name:ident: $lang:expr, $size:expr, $present:expr, $right:expr;)*) => {$(
        #[test]
        fn $name() {
            let mut h = answered($size, $lang, $present, $right);
            h.snapshot_options(stringify!($name), &snapshot_options());
        }
    )*};
}

snapshots! {
    exercise_phone_wrong: Lang::En, PHONE, false, false;
    exercise_phone_right: Lang::En, PHONE, false, true;
    exercise_projector_wrong: Lang::En, PROJECTOR, true, false;
    exercise_projector_right: Lang::En, PROJECTOR, true, true;
    de_exercise_phone_wrong: Lang::De, PHONE, false, false;
    de_exercise_phone_right: Lang::De, PHONE, false, true;
    de_exercise_projector_wrong: Lang::De, PROJECTOR, true, false;
    de_exercise_projector_right: Lang::De, PROJECTOR, true, true;
}
