//! Lesson `euler`: Euler angles in all 24 conventions, the gimbal they
//! describe, its lock, the symbolic matrix and the recovery formulas.

mod scene;

use super::{Lesson, Live, View, Words};
use crate::link::state::State;
use crate::widgets::{angle_slider, secondary, warning};
use crate::words::{fill, tr};
use gimbal_math::euler::{EulerSequence, Frame};
use gimbal_math::euler_formulas::RecoveryFormulas;
use gimbal_math::gimbal::{equivalent, lock_angles_rad, other_frame, rings};
use gimbal_math::spec::RotationSpec;
use gimbal_math::symbolic::SymbolicMatrix;
pub use scene::rings_coplanar;
use scene::{gimbal_view, locked};
use serde::{Deserialize, Serialize};

/// What the lesson keeps between frames beside its settings.
#[derive(Clone, Debug, Default)]
pub struct Transient {
    /// When "play the sequence" started (egui's clock), while it plays.
    pub playing_since: Option<f64>,
}

/// The lesson's own settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// Draw the gimbal rings.
    pub show_rings: bool,
    /// Intrinsic and extrinsic side by side, the same numbers in both.
    pub compare_frames: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            show_rings: true,
            compare_frames: false,
        }
    }
}

/// The lesson.
pub struct EulerLesson;

/// Seconds per elementary turn when the sequence plays.
pub const SECONDS_PER_TURN: f64 = 1.2;

/// The three angles the sliders show, in degrees, in the state's convention:
/// the spec's own numbers when it is written in that convention (so they are
/// exactly what was set), else the recovered ones.
#[must_use]
pub fn slider_angles_deg(state: &State) -> [f64; 3] {
    match *state.rotation.spec() {
        RotationSpec::Euler {
            sequence,
            angles_deg,
        } if sequence == state.convention => angles_deg,
        _ => state
            .rotation
            .rotation()
            .euler(state.convention)
            .angles_rad
            .map(f64::to_degrees),
    }
}

fn set_angles(state: &mut State, angles_deg: [f64; 3]) {
    let spec = RotationSpec::Euler {
        sequence: state.convention,
        angles_deg,
    };
    // Finite angles always make a rotation; a failure leaves the state as it was.
    let _ = state.rotation.set(spec);
}

/// "θ₁ about Z", "θ₂ about Y′", … (intrinsic axes primed as they turn) or
/// "θ₁ about fixed x" (extrinsic).
fn slider_labels(sequence: EulerSequence) -> [String; 3] {
    let t = tr();
    let axes = sequence.axes();
    std::array::from_fn(|i| {
        let sub = ['₁', '₂', '₃'][i];
        match sequence.frame() {
            Frame::Intrinsic => {
                let primes = ["", "′", "″"][i];
                fill(
                    t.euler_slider_intrinsic,
                    &[
                        &sub.to_string(),
                        &format!("{}{primes}", axes[i].name().to_uppercase()),
                    ],
                )
            }
            Frame::Extrinsic => fill(
                t.euler_slider_extrinsic,
                &[&sub.to_string(), axes[i].name()],
            ),
        }
    })
}

/// `R = Rz(θ₁) · Ry(θ₂) · Rx(θ₃)`, in the order the matrices multiply.
#[must_use]
pub fn product_text(sequence: EulerSequence) -> String {
    let axes = sequence.axes();
    let factor = |i: usize| format!("R{}(θ{})", axes[i].name(), ['₁', '₂', '₃'][i]);
    match sequence.frame() {
        Frame::Intrinsic => format!("R = {} · {} · {}", factor(0), factor(1), factor(2)),
        Frame::Extrinsic => format!("R = {} · {} · {}", factor(2), factor(1), factor(0)),
    }
}

fn convention_picker(ui: &mut egui::Ui, state: &mut State) {
    let t = tr();
    let describe = |s: EulerSequence| {
        let frame = match s.frame() {
            Frame::Intrinsic => t.intrinsic,
            Frame::Extrinsic => t.extrinsic,
        };
        let family = if s.is_proper() {
            t.proper_euler
        } else {
            t.tait_bryan
        };
        format!("{s}  ({frame}, {family})")
    };
    let picker = egui::ComboBox::from_label(t.euler_convention)
        .selected_text(describe(state.convention))
        .height(600.0)
        .show_ui(ui, |ui| {
            for sequence in EulerSequence::ALL {
                ui.selectable_value(&mut state.convention, sequence, describe(sequence));
            }
        });
    // egui draws the label beside the box but does not name the box by it.
    crate::widgets::named(picker.response, t.euler_convention);
}

impl Lesson for EulerLesson {
    fn view_notes(&self, state: &State, _view_id: &str) -> Vec<String> {
        use crate::access::describe::spoken_angle;
        let t = tr();
        let set = slider_angles_deg(state).map(f64::to_radians);
        let angles: Vec<String> = set
            .iter()
            .zip(["θ₁", "θ₂", "θ₃"])
            .map(|(&a, name)| format!("{name} = {}", spoken_angle(state, a)))
            .collect();
        let sequence = state.convention;
        let mut notes = vec![fill(
            t.view_euler,
            &[&sequence.to_string(), &angles.join(", ")],
        )];
        if locked(sequence, set[1]) {
            notes.push(fill(t.view_locked, &[&spoken_angle(state, set[1])]));
        }
        notes
    }

    fn words(&self) -> Words {
        let t = tr();
        Words {
            id: "euler",
            title: t.euler_title,
            short_title: t.euler_short_title,
            intro: t.euler_intro,
            try_this: t.euler_try,
        }
    }

    fn is_animating(&self, _state: &State, live: &Live) -> bool {
        live.lessons.euler.playing_since.is_some()
    }

    fn link_keys(&self, state: &State) -> Vec<(&'static str, String)> {
        let defaults = Settings::default();
        let mut keys = Vec::new();
        if state.lessons.euler.show_rings != defaults.show_rings {
            keys.push((
                "rings",
                u8::from(state.lessons.euler.show_rings).to_string(),
            ));
        }
        if state.lessons.euler.compare_frames != defaults.compare_frames {
            keys.push((
                "compare",
                u8::from(state.lessons.euler.compare_frames).to_string(),
            ));
        }
        keys
    }

    fn link_key_names(&self) -> &'static [&'static str] {
        &["rings", "compare"]
    }

    fn apply_link_key(
        &self,
        state: &mut State,
        key: &str,
        value: &str,
    ) -> Option<Result<(), String>> {
        let target = match key {
            "rings" => &mut state.lessons.euler.show_rings,
            "compare" => &mut state.lessons.euler.compare_frames,
            _ => return None,
        };
        Some(crate::link::values::flag(value).map(|on| *target = on))
    }

    fn stop(&self, live: &mut Live) {
        live.lessons.euler.playing_since = None;
    }

    fn advance(&self, live: &mut Live) {
        // Hold the last frame a moment, then stop drawing.
        if live
            .lessons
            .euler
            .playing_since
            .is_some_and(|start| live.now - start > 3.0 * SECONDS_PER_TURN + 0.6)
        {
            live.lessons.euler.playing_since = None;
        }
    }

    fn panel(&self, ui: &mut egui::Ui, state: &mut State, live: &mut Live) {
        let t = tr();
        convention_picker(ui, state);
        let sequence = state.convention;
        let twin = equivalent(sequence);
        ui.label(egui::RichText::new(product_text(sequence)).monospace());
        secondary(
            ui,
            state,
            &fill(t.euler_equivalence, &[&sequence.name(), &twin.name()]),
        );

        ui.add_space(4.0);
        let mut angles = slider_angles_deg(state);
        let before = angles;
        let (unit, decimals) = (state.unit, state.decimals());
        for (angle, label) in angles.iter_mut().zip(slider_labels(sequence)) {
            let response = angle_slider(ui, angle, &label, unit, decimals);
            // The rail is the widget's first `slider_width` points.
            let rail = egui::vec2(ui.spacing().slider_width, response.rect.height());
            live.slider_rails
                .push(egui::Rect::from_min_size(response.rect.min, rail));
        }
        if angles != before {
            live.lessons.euler.playing_since = None;
            set_angles(state, angles);
        }

        ui.horizontal_wrapped(|ui| {
            if ui
                .button(t.euler_play)
                .on_hover_text(t.euler_play_hint)
                .clicked()
            {
                live.lessons.euler.playing_since = Some(live.now);
            }
            for lock in lock_angles_rad(sequence) {
                let label = fill(t.euler_lock_button, &[&state.angle(lock)]);
                if ui.button(label).on_hover_text(t.euler_lock_hint).clicked() {
                    let mut locked_angles = slider_angles_deg(state);
                    locked_angles[1] = lock.to_degrees();
                    set_angles(state, locked_angles);
                }
            }
            if ui.button(t.euler_zero).clicked() {
                set_angles(state, [0.0; 3]);
            }
        });
        if let Some(start) = live.lessons.euler.playing_since {
            let turn = (((live.now - start) / SECONDS_PER_TURN).floor() as usize + 1).min(3);
            ui.label(fill(t.euler_playing, &[&turn.to_string()]));
        }

        lock_explanation(ui, state);

        ui.add_space(4.0);
        ui.checkbox(&mut state.lessons.euler.show_rings, t.euler_show_rings);
        secondary(
            ui,
            state,
            match sequence.frame() {
                Frame::Intrinsic => t.euler_rings_intrinsic,
                Frame::Extrinsic => t.euler_rings_extrinsic,
            },
        );
        ui.checkbox(&mut state.lessons.euler.compare_frames, t.euler_compare);

        ui.add_space(6.0);
        ui.separator();
        matrix_and_formulas(ui, state);
    }

    fn views(&self, state: &State, live: &Live, dark_mode: bool) -> Vec<View> {
        let angles = slider_angles_deg(state);
        let sequence = state.convention;
        if state.lessons.euler.compare_frames {
            let caption = |s: EulerSequence| {
                let frame = match s.frame() {
                    Frame::Intrinsic => tr().intrinsic,
                    Frame::Extrinsic => tr().extrinsic,
                };
                Some(format!("{s} ({frame})"))
            };
            let (intrinsic, extrinsic) = match sequence.frame() {
                Frame::Intrinsic => (sequence, other_frame(sequence)),
                Frame::Extrinsic => (other_frame(sequence), sequence),
            };
            vec![
                gimbal_view(
                    state,
                    live,
                    dark_mode,
                    intrinsic,
                    angles,
                    "euler-intrinsic",
                    caption(intrinsic),
                ),
                gimbal_view(
                    state,
                    live,
                    dark_mode,
                    extrinsic,
                    angles,
                    "euler-extrinsic",
                    caption(extrinsic),
                ),
            ]
        } else {
            vec![gimbal_view(
                state, live, dark_mode, sequence, angles, "euler", None,
            )]
        }
    }
}

/// At gimbal lock: which rings line up, the axis they share, and why the
/// recovered angles are not the ones set.
fn lock_explanation(ui: &mut egui::Ui, state: &State) {
    let t = tr();
    let sequence = state.convention;
    let set = slider_angles_deg(state);
    if !locked(sequence, set[1].to_radians()) {
        return;
    }
    let [outer, _, _] = rings(sequence, set.map(f64::to_radians));
    let axis = outer.axis_world();
    let axis_text = state.tuple(&axis.to_array());
    warning(ui, &fill(t.euler_locked, &[&axis_text]));
    let recovered = state.rotation.rotation().euler(sequence);
    let shown = recovered.angles_rad.map(|a| state.angle(a));
    ui.label(fill(t.euler_recovered, &[&shown[0], &shown[1], &shown[2]]));
    secondary(ui, state, t.euler_not_unique);
}

/// The convention's symbolic matrix beside its numbers, and the recovery
/// formulas evaluated on the current matrix.
fn matrix_and_formulas(ui: &mut egui::Ui, state: &State) {
    let t = tr();
    let sequence = state.convention;
    let symbolic = SymbolicMatrix::of(sequence);
    let m = state.rotation.rotation().matrix();
    ui.label(egui::RichText::new(fill(t.euler_symbolic_heading, &[&sequence.name()])).strong());
    // The formulas keep their lines (they scroll instead); only inside this
    // scope, or the note below and the panels after the lesson would not
    // wrap either.
    ui.scope(|ui| formula_rows(ui, state, &symbolic, &m));
    if state.rotation.rotation().euler(sequence).gimbal_lock {
        secondary(ui, state, t.euler_formulas_at_lock);
    }
}

/// The symbolic matrix beside its numbers, and the formulas evaluated, on
/// lines of their own.
fn formula_rows(ui: &mut egui::Ui, state: &State, symbolic: &SymbolicMatrix, m: &glam::DMat3) {
    let t = tr();
    let sequence = state.convention;
    ui.style_mut().wrap_mode = Some(egui::TextWrapMode::Extend);
    egui::ScrollArea::horizontal()
        .id_salt("symbolic-scroll")
        .show(ui, |ui| {
            egui::Grid::new("symbolic")
                .spacing([12.0, 2.0])
                .striped(true)
                .show(ui, |ui| {
                    for r in 0..3 {
                        for c in 0..3 {
                            ui.vertical(|ui| {
                                ui.label(
                                    egui::RichText::new(symbolic.rows[r][c].to_string())
                                        .monospace(),
                                );
                                ui.label(
                                    egui::RichText::new(format!("= {}", state.number(m.row(r)[c])))
                                        .monospace()
                                        .weak(),
                                );
                            });
                        }
                        ui.end_row();
                    }
                });
        });
    ui.add_space(4.0);
    ui.label(egui::RichText::new(t.euler_formulas_heading).strong());
    let formulas = RecoveryFormulas::of(sequence);
    let values = formulas.evaluate(m);
    for (text, value) in formulas.texts().iter().zip(values) {
        ui.label(egui::RichText::new(format!("{text} = {}", state.angle(value))).monospace());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn product_text_follows_the_frame() {
        let zyx = EulerSequence::parse("ZYX").expect("valid");
        assert_eq!(product_text(zyx), "R = Rz(θ₁) · Ry(θ₂) · Rx(θ₃)");
        assert_eq!(
            product_text(other_frame(zyx)),
            "R = Rx(θ₃) · Ry(θ₂) · Rz(θ₁)"
        );
    }
}
