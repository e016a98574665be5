//! The given data in the lessons' notation: a matrix as a grid, an axis
//! and angle as `n` and `ω`, a quaternion as `(w, x, y, z)`, points as
//! tuples, in the state's decimals and the language's decimal mark.

use crate::link::state::State;
use crate::widgets::number_grid;
use crate::words::tr;
use gimbal_math::euler::Frame;
use gimbal_math::exercise::{Given, GivenValue};
use gimbal_math::spec::RotationSpec;
use glam::DMat3;

/// The symbol a given value goes by: `R`, `q₁`, `p`, …
fn symbol(name: &str, value: &GivenValue) -> String {
    let t = tr();
    match (name, value) {
        ("rotation", GivenValue::Rotation(RotationSpec::Quat(_))) => "q".into(),
        ("rotation", _) => "R".into(),
        ("matrix" | "stack", _) => "M".into(),
        ("q1", _) => "q₁".into(),
        ("q2", _) => "q₂".into(),
        ("from", _) => t.ex_given_from.into(),
        ("to", _) => t.ex_given_to.into(),
        ("convention", _) => t.ex_given_convention.into(),
        ("origin", _) => t.ex_given_origin.into(),
        ("eye", _) => t.viewing_eye_name.into(),
        ("target", _) => t.viewing_target_name.into(),
        ("up", _) => t.viewing_up_name.into(),
        ("fovy", _) => "θ".into(),
        ("aspect", _) => "a".into(),
        ("near", _) => "n".into(),
        ("far", _) => "f".into(),
        (other, _) => other.into(),
    }
}

/// `m`'s rows as a grid, read as the table `name`.
fn matrix(ui: &mut egui::Ui, id: &str, name: &str, m: &DMat3, state: &State) {
    let rows = gimbal_math::format::rows3(m);
    number_grid(ui, id, name, &rows, state);
}

/// One given value: its symbol, then the value in the lesson's notation.
fn given_row(ui: &mut egui::Ui, given: &Given, state: &State) {
    let name = symbol(given.name, &given.value);
    let id = format!("given-{}", given.name);
    match &given.value {
        GivenValue::Rotation(RotationSpec::Matrix(rows)) => {
            ui.horizontal(|ui| {
                ui.label(format!("{name} ="));
                let m = DMat3::from_cols_array(rows).transpose();
                matrix(ui, &id, &name, &m, state);
            });
        }
        GivenValue::Matrix(m) => {
            ui.horizontal(|ui| {
                ui.label(format!("{name} ="));
                matrix(ui, &id, &name, m, state);
            });
        }
        GivenValue::Rotation(RotationSpec::AxisAngle { axis, angle_deg }) => {
            let n = state.tuple(&axis.to_array());
            let prefix = if given.name == "rotation" {
                String::new()
            } else {
                format!("{name}: ")
            };
            ui.label(format!(
                "{prefix}n = {n},  ω = {}°",
                state.number(*angle_deg)
            ));
        }
        GivenValue::Rotation(RotationSpec::Quat(q)) => {
            ui.label(format!("{name} = (w, x, y, z) = {}", state.tuple(q)));
        }
        GivenValue::Rotation(spec) => {
            ui.label(format!("{name} = {spec}"));
        }
        GivenValue::Convention(sequence) => {
            let frame = match sequence.frame() {
                Frame::Intrinsic => tr().ex_intrinsic,
                Frame::Extrinsic => tr().ex_extrinsic,
            };
            ui.label(format!("{name}: {sequence} ({frame})"));
        }
        GivenValue::Stack(stack) => {
            let factors: Vec<String> = stack.0.iter().map(ToString::to_string).collect();
            ui.label(format!("{name} = {}", factors.join(" · ")));
        }
        GivenValue::Factor(factor) => {
            ui.label(format!("{name} = {factor}"));
        }
        GivenValue::Vector(v) => {
            let joiner = if given.name == "origin" { " " } else { " = " };
            ui.label(format!("{name}{joiner}{}", state.tuple(&v.to_array())));
        }
        GivenValue::Number(x) => {
            ui.label(number_text(given, *x, state));
        }
        GivenValue::Path(_) => {
            ui.label(tr().ex_given_path);
        }
        GivenValue::Depth(depth) => {
            let range = match depth {
                gimbal_math::view::DepthRange::NegativeOneToOne => tr().viewing_depth_gl,
                gimbal_math::view::DepthRange::ZeroToOne => tr().viewing_depth_zero,
            };
            ui.label(format!("{}: {range}", tr().viewing_depth_range));
        }
    }
}

/// `θ = 90°`, `n = 0.5`: a number and its unit, if it has one.
fn number_text(given: &Given, x: f64, state: &State) -> String {
    let unit = if given.name == "fovy" { "°" } else { "" };
    format!(
        "{} = {}{unit}",
        symbol(given.name, &given.value),
        state.number(x)
    )
}

/// Every given value, one row each, but numbers that follow one another
/// on one row (a projection's θ, a, n and f); a placed object's picture is
/// named too.
pub fn given_ui(ui: &mut egui::Ui, given: &[Given], state: &State, has_picture: bool) {
    let mut numbers: Vec<String> = Vec::new();
    let flush = |ui: &mut egui::Ui, numbers: &mut Vec<String>| {
        if !numbers.is_empty() {
            ui.label(numbers.join(",  "));
            numbers.clear();
        }
    };
    for g in given {
        if let GivenValue::Number(x) = g.value {
            numbers.push(number_text(g, x, state));
        } else {
            flush(ui, &mut numbers);
            given_row(ui, g, state);
        }
    }
    flush(ui, &mut numbers);
    if has_picture && !given.iter().any(|g| matches!(g.value, GivenValue::Path(_))) {
        ui.label(tr().ex_given_picture);
    }
}
