//! The answer fields of each form, in the shape of the answer (a grid for
//! a matrix, `θ₁ θ₂ θ₃` for Euler angles, `w x y z` for a quaternion), and
//! their text read as an answer: numbers in either decimal mark, each
//! empty or unreadable field named, then gimbal_math's own reading.

use crate::link::state::State;
use crate::words::{fill, numbers, tr};
use gimbal_math::exercise::{AnswerForm, Choice, NumbersForm};

/// The fields' names, row by row, and how many columns they take.
#[must_use]
pub fn layout(form: NumbersForm) -> (Vec<String>, usize) {
    let names = |list: &[&str]| list.iter().map(|s| (*s).to_owned()).collect::<Vec<_>>();
    let grid = |size: usize, letter: &str| {
        (1..=size)
            .flat_map(|r| (1..=size).map(move |c| (r, c)))
            .map(|(r, c)| format!("{letter}{r}{c}"))
            .collect::<Vec<_>>()
    };
    match form {
        NumbersForm::Matrix4 => (grid(4, "m"), 4),
        NumbersForm::Matrix3 => (grid(3, "r"), 3),
        NumbersForm::Vector => (names(&["x", "y", "z"]), 3),
        NumbersForm::RotVec => (names(&["x", "y", "z"]), 3),
        NumbersForm::Euler(_) => (names(&["θ₁", "θ₂", "θ₃"]), 3),
        NumbersForm::EulerPair(_) => {
            let (first, second) = (tr().ex_first_triple, tr().ex_second_triple);
            let names = ["θ₁", "θ₂", "θ₃"];
            let all = names
                .iter()
                .map(|n| format!("{first} {n}"))
                .chain(names.iter().map(|n| format!("{second} {n}")))
                .collect();
            (all, 3)
        }
        NumbersForm::AxisAngle => (names(&["nx", "ny", "nz", "ω"]), 4),
        NumbersForm::Quat => (names(&["w", "x", "y", "z"]), 4),
        // Clip's four on the first row, NDC's three under them.
        NumbersForm::ClipNdc => (
            names(&[
                "clip x", "clip y", "clip z", "clip w", "NDC x", "NDC y", "NDC z",
            ]),
            4,
        ),
        NumbersForm::Scalar => (names(&["NDC z"]), 1),
    }
}

/// Splits a pasted answer (`30, 45, -60`, `[0.5 0.5 0.5 0.5]`) into its
/// numbers when it holds exactly `count` of them.
fn pasted(text: &str, count: usize) -> Option<Vec<String>> {
    let comma_is_decimal = crate::words::lang().decimal_comma();
    let parts: Vec<&str> = text
        .split(|c: char| {
            c.is_whitespace() || c == ';' || "[](){}".contains(c) || (c == ',' && !comma_is_decimal)
        })
        .filter(|p| !p.is_empty())
        .collect();
    (parts.len() == count && parts.iter().all(|p| numbers::parse(p).is_some()))
        .then(|| parts.iter().map(|p| (*p).to_owned()).collect())
}

/// What the fields hold as an answer text (the text format's, with
/// points), or why not: a field empty or no number, named.
///
/// # Errors
/// The message naming the first empty or unreadable field.
pub fn answer_text(fields: &[String], form: NumbersForm) -> Result<String, String> {
    let (names, _) = layout(form);
    let mut values = Vec::with_capacity(fields.len());
    for (text, name) in fields.iter().zip(&names) {
        let text = text.trim();
        if text.is_empty() {
            return Err(fill(tr().ex_field_empty, &[name]));
        }
        let value =
            numbers::parse(text).ok_or_else(|| fill(tr().ex_field_not_number, &[name, text]))?;
        values.push(value.to_string());
    }
    Ok(values.join(","))
}

/// The answer fields of `form`, a row of the answer's shape at a time;
/// true when Enter was pressed in one. `first` is where the first field
/// was drawn (the browser tests type there).
pub fn numbers_ui(
    ui: &mut egui::Ui,
    fields: &mut Vec<String>,
    form: NumbersForm,
    first: &mut Option<egui::Rect>,
) -> bool {
    let (names, columns) = layout(form);
    fields.resize(names.len(), String::new());
    let spacing = ui.spacing().item_spacing.x;
    // The names sit in front of the fields, except in a matrix's grid.
    let labelled = !matches!(form, NumbersForm::Matrix3 | NumbersForm::Matrix4);
    let label_width = if labelled {
        names
            .iter()
            .map(|n| crate::widgets::button_width(ui, n) - 2.0 * ui.spacing().button_padding.x)
            .fold(0.0, f32::max)
    } else {
        0.0
    };
    let per_field = (ui.available_width() - spacing * (columns as f32 - 1.0)) / columns as f32;
    let width = (per_field - label_width).max(40.0);
    let height = ui.spacing().interact_size.y;
    let mut entered = false;
    let mut paste = None;
    for (row_fields, row_names) in fields.chunks_mut(columns).zip(names.chunks(columns)) {
        ui.horizontal(|ui| {
            for (text, name) in row_fields.iter_mut().zip(row_names) {
                if labelled {
                    ui.label(name.as_str());
                }
                let response = ui.add_sized([width, height], egui::TextEdit::singleline(text));
                let response = crate::widgets::named(response, &fill(tr().ex_field_name, &[name]));
                first.get_or_insert(response.rect);
                if response.changed()
                    && let Some(parts) = pasted(text, names.len())
                {
                    paste = Some(parts);
                }
                if response.lost_focus() && ui.input(|input| input.key_pressed(egui::Key::Enter)) {
                    entered = true;
                }
            }
        });
    }
    if let Some(parts) = paste {
        *fields = parts;
    }
    entered
}

/// What the UI calls a choice.
#[must_use]
pub fn choice_label(choice: &Choice) -> &'static str {
    let t = tr();
    match choice.id {
        "TR" => "T · R",
        "RT" => "R · T",
        "rotation" => t.ex_choice_rotation,
        "lengths" => t.ex_choice_lengths,
        "perpendicular" => t.ex_choice_perpendicular,
        "determinant" => t.ex_choice_determinant,
        other => other,
    }
}

/// The choices as buttons, one picked.
pub fn choice_ui(ui: &mut egui::Ui, picked: &mut Option<usize>, choices: &[Choice]) {
    ui.horizontal_wrapped(|ui| {
        for (i, choice) in choices.iter().enumerate() {
            let response = ui.selectable_label(*picked == Some(i), choice_label(choice));
            if response.clicked() {
                *picked = Some(i);
            }
        }
    });
}

/// The expected answer as the fields would hold it, name by name.
#[must_use]
pub fn solution_text(values: &[f64], form: AnswerForm, state: &State) -> Vec<String> {
    match form {
        AnswerForm::Numbers(numbers_form) => {
            let (names, _) = layout(numbers_form);
            let unit = match numbers_form {
                NumbersForm::Euler(_) | NumbersForm::EulerPair(_) => "°",
                NumbersForm::RotVec => " rad",
                _ => "",
            };
            names
                .iter()
                .zip(values)
                .map(|(name, v)| {
                    let unit = if name == "ω" { "°" } else { unit };
                    format!("{name} = {}{unit}", state.number(*v))
                })
                .collect()
        }
        _ => Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::words::{Lang, speaking};

    #[test]
    fn fields_read_in_either_decimal_mark_and_name_what_is_missing() {
        let form = NumbersForm::Quat;
        let fields = |v: &[&str]| v.iter().map(|s| (*s).to_owned()).collect::<Vec<_>>();
        assert_eq!(
            answer_text(&fields(&["0,5", "0.5", " −0,5 ", "0.5"]), form),
            Ok("0.5,0.5,-0.5,0.5".into())
        );
        assert_eq!(
            answer_text(&fields(&["1", "", "0", "0"]), form),
            Err("x is empty".into())
        );
        let german = speaking(Lang::De, || {
            answer_text(&fields(&["1", "a", "0", "0"]), form)
        });
        assert_eq!(german, Err("x: `a` ist keine Zahl".into()));
    }

    #[test]
    fn a_pasted_answer_fills_every_field() {
        assert_eq!(
            pasted("[30, 45, -60]", 3),
            Some(vec!["30".into(), "45".into(), "-60".into()])
        );
        assert_eq!(pasted("30", 3), None);
        let german = speaking(Lang::De, || pasted("0,5; 0,5; 0,5; 0,5", 4));
        assert_eq!(german.map(|p| p.len()), Some(4));
    }
}
