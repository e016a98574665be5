//! "Compare with what my code gives…": under the Representations, a
//! second paste box for the rotation the student's code gives (a spec or
//! a library's printing), the verdict against the rotation shown (the
//! same, or the likely mistake between them), and in the view the wanted
//! rotation as a green ghost beside the obtained one in orange, as the
//! exercises draw an answer beside the right one.

use crate::lessons::View;
use crate::link::current_rotation::CurrentRotation;
use crate::link::state::State;
use crate::widgets::{error, secondary};
use crate::words::{fill, tr};
use gimbal_math::code::CodeFrame;
use gimbal_math::code::compare::{Verdict, compare};
use gimbal_math::code::read::{From, ReadError, ReadNote, read};
use gimbal_math::spec::{RotationSpec, SpecError};
use gimbal_render::Ghost;
use glam::DMat4;

/// The wanted rotation's tint: the exercises' right answer.
const WANTED: [f32; 4] = [0.20, 0.80, 0.35, 0.40];
/// The obtained rotation's tint: the exercises' given answer.
const OBTAINED: [f32; 4] = [1.00, 0.55, 0.10, 0.50];

/// What the compare box keeps between frames.
#[derive(Clone, Debug)]
pub struct CompareBox {
    /// The text typed or pasted: what the code gives.
    pub text: String,
    /// Whose printing it is.
    pub from: From,
    /// How the printing was read.
    pub read: Option<ReadNote>,
    /// Why it was not taken.
    pub problem: Option<Problem>,
}

impl Default for CompareBox {
    fn default() -> Self {
        Self {
            text: String::new(),
            from: From::Automatic,
            read: None,
            problem: None,
        }
    }
}

/// Why the obtained rotation was not taken.
#[derive(Clone, Debug, PartialEq)]
pub enum Problem {
    /// Gimbal's text format refused it, or it names no rotation.
    Spec(SpecError),
    /// The printing could not be read.
    Read(ReadError),
}

/// The box, folded until opened: the field, its From choice, Compare and
/// Clear, the verdict and how the printing was read.
pub fn compare_box(ui: &mut egui::Ui, state: &mut State, compare_box: &mut CompareBox) {
    let t = tr();
    egui::CollapsingHeader::new(t.compare_heading)
        .default_open(state.obtained.is_some())
        .show(ui, |ui| {
            let apply = super::representations::field_and_button(
                ui,
                &mut compare_box.text,
                t.compare_hint,
                t.compare_field,
                t.compare_apply,
            );
            super::representations::from_choice(
                ui,
                &mut compare_box.from,
                "compare-from",
                t.compare_from,
            );
            if apply {
                take(state, compare_box);
            }
            match &compare_box.problem {
                Some(Problem::Spec(problem)) => error(ui, &crate::words::math::spec_error(problem)),
                Some(Problem::Read(problem)) => {
                    error(ui, &crate::words::printing::read_error(problem))
                }
                None => {}
            }
            if let Some(note) = &compare_box.read {
                secondary(ui, state, &crate::words::printing::read_note(note));
            }
            verdict(ui, state);
            if state.obtained.is_some() && ui.button(t.compare_clear).clicked() {
                state.obtained = None;
                compare_box.read = None;
                compare_box.problem = None;
            }
        });
}

/// Reads the box: Gimbal's text format first where From is Automatic (its
/// reader stays strict), then a library's printing.
fn take(state: &mut State, compare_box: &mut CompareBox) {
    let text = compare_box.text.trim().to_owned();
    let text = text.as_str();
    compare_box.read = None;
    compare_box.problem = None;
    let spec = match compare_box.from {
        From::Automatic => match text.parse::<RotationSpec>() {
            Ok(spec) => Ok(spec),
            Err(problem) if text.contains(':') || text.is_empty() => Err(Problem::Spec(problem)),
            Err(_) => read_printing(text, From::Automatic, compare_box),
        },
        from => read_printing(text, from, compare_box),
    };
    match spec.and_then(|spec| CurrentRotation::from_spec(spec).map_err(Problem::Spec)) {
        Ok(obtained) => state.obtained = Some(obtained),
        Err(problem) => compare_box.problem = Some(problem),
    }
}

fn read_printing(
    text: &str,
    from: From,
    compare_box: &mut CompareBox,
) -> Result<RotationSpec, Problem> {
    let (spec, note) = read(text, from, CodeFrame::ZUp).map_err(Problem::Read)?;
    compare_box.read = Some(note);
    Ok(spec)
}

/// The verdict on the rotation shown (wanted) and the one obtained.
fn verdict(ui: &mut egui::Ui, state: &State) {
    let t = tr();
    let Some(obtained) = &state.obtained else {
        return;
    };
    let Ok(comparison) = compare(state.rotation.spec(), obtained.spec()) else {
        return;
    };
    let text = match comparison.verdict {
        Verdict::Same => t.compare_same.to_owned(),
        Verdict::Mistake(mistake) => crate::words::printing::mistake(&mistake),
        Verdict::None => fill(
            t.compare_none,
            &[&crate::words::numbers::localized(format!(
                "{:.4}",
                comparison.angle_deg
            ))],
        ),
    };
    let color = match comparison.verdict {
        Verdict::Same => ui.visuals().widgets.active.fg_stroke.color,
        _ => ui.visuals().warn_fg_color,
    };
    ui.colored_label(color, text);
    secondary(ui, state, t.compare_legend);
}

/// The wanted rotation as a green ghost and the obtained one in orange, in
/// the first view, while a comparison is open.
pub fn decorate(views: &mut [View], state: &State) {
    let (Some(obtained), Some(view)) = (&state.obtained, views.first_mut()) else {
        return;
    };
    let ghost = |matrix: glam::DMat3, tint| Ghost {
        world_from_object: DMat4::from_mat3(matrix),
        tint,
    };
    view.scene
        .moving_ghosts
        .push(ghost(state.rotation.rotation().matrix(), WANTED));
    view.scene
        .moving_ghosts
        .push(ghost(obtained.rotation().matrix(), OBTAINED));
}
