//! The interpolation lesson driven through its widgets: the 180° preset
//! with the matrix lerp flat half-way, scrubbing t, the plots' data against
//! gimbal_math, play and pause, and its snapshots. Regenerate with
//! `UPDATE_SNAPSHOTS=1`.

use crate::common;

use common::{harness, harness_sized, snapshot_options};
use egui_kittest::kittest::Queryable as _;
use gimbal_app::GimbalApp;
use gimbal_app::lessons::interp::paths::{endpoints, world_from_object};
use gimbal_app::lessons::interp::plots::Quantity;
use gimbal_math::interpolate::{Method, angular_speed, interpolate};

type H = egui_kittest::Harness<'static, GimbalApp>;

fn open(theme: egui::Theme) -> H {
    let mut h = harness(theme);
    h.state_mut().state_mut().lesson = "interp".into();
    h.run();
    h
}

fn set_t(h: &mut H, t: f64) {
    h.get_by_label("the parameter t").set_value_accesskit(t);
    h.run();
}

#[test]
fn the_half_turn_preset_flattens_the_matrix_lerp_half_way() {
    let mut h = open(egui::Theme::Light);
    h.get_by_label("180° apart").click();
    h.run();
    set_t(&mut h, 0.5);
    let state = h.state().state();
    assert_eq!(state.lessons.interp.t, 0.5);
    let keys = endpoints(&state.lessons.interp);
    let det = interpolate(Method::MatrixLerp, &keys.0, &keys.1, 0.5).det;
    assert!(det.abs() < 1e-15, "det {det}");
    // The plot's det line passes through 0 at t = 0.5, and the view shows the
    // flattened object.
    let series = &h.state().live().lessons.interp.plots;
    let det_line = series
        .iter()
        .find(|s| s.quantity == Quantity::Det && s.method == Method::MatrixLerp)
        .expect("mlerp's det is plotted");
    let middle = det_line.runs[0]
        .iter()
        .find(|p| p[0] == 0.5)
        .expect("t = 0.5 is sampled");
    assert!(middle[1].abs() < 1e-15);
    assert!(
        h.query_by_label_contains("The matrix lerp is singular here")
            .is_some()
    );
    let object = h.state().views(true)[0].scene.world_from_object;
    assert!(object.determinant().abs() < 1e-15);
    // Its speed has no value where it jumps: the line has two runs.
    let speed = series
        .iter()
        .find(|s| s.quantity == Quantity::Speed && s.method == Method::MatrixLerp)
        .expect("plotted");
    assert_eq!(speed.runs.len(), 2);
    // Slerp turns at 180° per unit of t, exactly.
    let slerp = series
        .iter()
        .find(|s| s.quantity == Quantity::Speed && s.method == Method::Slerp)
        .expect("plotted");
    assert!(slerp.runs[0].iter().all(|p| p[1] == 180.0));
}

#[test]
fn scrubbing_t_moves_the_objects_along_fixed_ghosts() {
    let mut h = open(egui::Theme::Dark);
    h.state_mut().state_mut().lessons.interp.overlay = true;
    set_t(&mut h, 0.2);
    let early = h.state().views(true).remove(0).scene;
    set_t(&mut h, 0.8);
    let late = h.state().views(true).remove(0).scene;
    let state = h.state().state();
    let keys = endpoints(&state.lessons.interp);
    let first = state.lessons.interp.methods[0];
    assert!(
        late.world_from_object
            .abs_diff_eq(world_from_object(first, &keys, 0.8), 1e-15)
    );
    assert!(
        !late
            .world_from_object
            .abs_diff_eq(early.world_from_object, 1e-3)
    );
    // The other methods' objects at t move too; the path's ghosts stay put.
    assert_eq!(
        late.moving_ghosts.len(),
        state.lessons.interp.methods.len() - 1
    );
    for (a, b) in early.moving_ghosts.iter().zip(&late.moving_ghosts) {
        assert!(!a.world_from_object.abs_diff_eq(b.world_from_object, 1e-3));
    }
    assert_eq!(early.ghosts, late.ghosts);
}

#[test]
fn the_plots_hold_what_gimbal_math_gives() {
    let mut h = open(egui::Theme::Light);
    {
        let state = h.state_mut().state_mut();
        state.lessons.interp.methods = ["mlerp-orth", "euler:ZYX", "qlerp", "nlerp", "slerp-long"]
            .map(|m| Method::parse(m).expect("a method"))
            .to_vec();
    }
    h.run();
    let state = h.state().state();
    let keys = endpoints(&state.lessons.interp);
    let series = &h.state().live().lessons.interp.plots;
    assert!(
        series.len() >= 5 * 3,
        "speed, orthogonality and det for each"
    );
    for s in series {
        for run in &s.runs {
            for &[t, y] in run {
                let sample = interpolate(s.method, &keys.0, &keys.1, t);
                let expected = match s.quantity {
                    Quantity::Speed => angular_speed(s.method, &keys.0, &keys.1, t)
                        .expect("smooth")
                        .to_degrees(),
                    Quantity::Orthogonality => sample.orthogonality_error,
                    Quantity::Det => sample.det,
                    Quantity::QuatNorm => sample.quat_norm.expect("a quaternion method"),
                };
                assert_eq!(y, expected, "{:?} {:?} at {t}", s.method, s.quantity);
            }
        }
    }
    let norm_of = |method| {
        series
            .iter()
            .find(|s| s.quantity == Quantity::QuatNorm && s.method == method)
    };
    assert!(norm_of(Method::QuatLerp).is_some() && norm_of(Method::Nlerp).is_some());
    assert!(
        norm_of(Method::MatrixLerpOrthonormalised).is_none(),
        "no quaternion"
    );
}

#[test]
fn play_runs_t_and_pause_keeps_it() {
    let mut h = open(egui::Theme::Light);
    h.get_by_label("Play").click();
    for _ in 0..6 {
        h.step();
    }
    assert!(h.state().live().lessons.interp.play.is_some());
    assert_eq!(
        h.state().state().lessons.interp.t,
        0.5,
        "the link keeps t while playing"
    );
    h.get_by_label("Pause").click();
    h.run();
    assert!(h.state().live().lessons.interp.play.is_none());
    assert_ne!(h.state().state().lessons.interp.t, 0.5, "t moved on");
}

#[test]
fn a_key_typed_in_any_representation_is_used() {
    let mut h = open(egui::Theme::Light);
    let field = h.get_by_label("the key at t = 1");
    field.focus();
    field.type_text("");
    h.run();
    h.get_by_label("the key at t = 1").click();
    h.run();
    let state = h.state_mut().state_mut();
    state.lessons.interp.to = "quat:0,0,0,1".parse().expect("spec");
    h.run();
    assert!(
        h.query_by_label_contains("Angle between the keys: 180.0000°")
            .is_some()
    );
}

fn snapshot(theme: egui::Theme, name: &str) {
    common::snapshot_lesson("interp", theme, name, |_| {});
}

#[test]
fn snapshot_interp_light() {
    snapshot(egui::Theme::Light, "interp_light");
}

#[test]
fn snapshot_interp_dark() {
    snapshot(egui::Theme::Dark, "interp_dark");
}

#[test]
fn snapshot_interp_presentation_overlay() {
    let mut h = harness_sized(egui::vec2(1920.0, 1080.0), egui::Theme::Dark);
    let state = h.state_mut().state_mut();
    state.lesson = "interp".into();
    state.present = true;
    state.theme = gimbal_app::link::state::ThemeChoice::Dark;
    state.lessons.interp = gimbal_app::lessons::interp::Settings::half_turn();
    state.lessons.interp.overlay = true;
    state.lessons.interp.t = 0.35;
    state.lessons.interp.methods = ["mlerp", "nlerp", "slerp"]
        .map(|m| Method::parse(m).expect("a method"))
        .to_vec();
    h.run();
    h.run();
    h.snapshot_options("interp_present_1920x1080", &snapshot_options());
}

/// A phone held upright: the views stacked above the controls, each method
/// still legible.
#[test]
fn snapshot_interp_phone() {
    let mut h = harness_sized(egui::vec2(390.0, 844.0), egui::Theme::Light);
    let state = h.state_mut().state_mut();
    state.lesson = "interp".into();
    state.theme = gimbal_app::link::state::ThemeChoice::Light;
    h.run();
    h.run();
    assert_eq!(h.state().viewport_rects().1, "stacked");
    assert_eq!(h.state().viewport_rects().0.len(), 3);
    h.snapshot_options("interp_phone_390x844", &snapshot_options());
}

#[test]
fn the_plots_follow_the_keys_and_not_t() {
    let mut h = open(egui::Theme::Light);
    let before = h.state().live().lessons.interp.plots.clone();
    set_t(&mut h, 0.8);
    assert_eq!(
        h.state().live().lessons.interp.plots,
        before,
        "t moves the marker only"
    );
    h.state_mut().state_mut().lessons.interp.to = "axis:0,0,1,90".parse().expect("spec");
    h.run();
    let after = &h.state().live().lessons.interp.plots;
    assert_ne!(*after, before, "new keys, new lines");
    let slerp_speed = after
        .iter()
        .find(|s| {
            s.method == gimbal_math::interpolate::Method::Slerp
                && s.quantity == gimbal_app::lessons::interp::plots::Quantity::Speed
        })
        .expect("slerp's speed");
    assert!(
        slerp_speed.runs[0]
            .iter()
            .all(|[_, w]| (w - 90.0).abs() < 1e-9),
        "slerp turns 90° per unit of t"
    );
}
