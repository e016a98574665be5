//! The 3D view's text alternative: what a reader who cannot see the view
//! is told it shows, from the same data that is drawn (the object's
//! transform, the rings, ghosts and labels), then what the lesson adds
//! ([`crate::lessons::Lesson::view_notes`]: the Euler angles and their
//! lock, the interpolation's t).

use crate::lessons::View;
use crate::link::state::State;
use crate::words::{fill, tr};
use gimbal_math::rotation::Rotation;
use glam::{DMat3, DVec3};

/// Below this a translation or an angle reads as none (the numbers shown
/// would all be 0).
const NEGLIGIBLE: f64 = 1e-9;

/// `value` as the panel shows it, without the trailing zeros a listener
/// need not hear: `30.0000` is read "30", `0.7071` stays.
#[must_use]
pub fn spoken(state: &State, value: f64) -> String {
    let shown = state.number(value);
    if shown.contains(['.', ',']) {
        let trimmed = shown.trim_end_matches('0');
        trimmed.trim_end_matches(['.', ',']).to_owned()
    } else {
        shown
    }
}

/// `values` as `(a, b, c)`, each [`spoken`], with the language's separator.
#[must_use]
pub fn spoken_tuple(state: &State, values: &[f64]) -> String {
    let numbers: Vec<String> = values.iter().map(|&v| spoken(state, v)).collect();
    format!("({})", numbers.join(crate::words::numbers::separator()))
}

/// An angle (radians) in the unit shown, [`spoken`].
#[must_use]
pub fn spoken_angle(state: &State, rad: f64) -> String {
    format!(
        "{}{}",
        spoken(state, state.unit.from_rad(rad)),
        state.unit.suffix()
    )
}

/// What `view` shows, in the thread's language: its caption, the object's
/// turn (or its matrix, when the view's transform is no rotation) and
/// shift, the rings, ghosts and labels drawn, then `notes`.
#[must_use]
pub fn describe(view: &View, state: &State, notes: &[String]) -> String {
    let t = tr();
    let mut parts: Vec<String> = Vec::new();
    let world_from_object = view.scene.world_from_object;
    let linear = DMat3::from_mat4(world_from_object);
    parts.push(match Rotation::from_matrix(linear) {
        Ok((rotation, _)) => {
            let turn = rotation.axis_angle();
            if turn.angle_rad.abs() < NEGLIGIBLE {
                t.view_not_turned.to_owned()
            } else {
                fill(
                    t.view_turned,
                    &[
                        &spoken_angle(state, turn.angle_rad),
                        &spoken_tuple(state, &turn.axis.to_array()),
                    ],
                )
            }
        }
        Err(_) => {
            let rows: Vec<String> = (0..3)
                .map(|r| spoken_tuple(state, &linear.row(r).to_array()))
                .collect();
            fill(t.view_mapped, &[&rows.join(", ")])
        }
    });
    let shift: DVec3 = world_from_object.w_axis.truncate();
    if shift.length() > NEGLIGIBLE {
        parts.push(fill(
            t.view_moved,
            &[&spoken_tuple(state, &shift.to_array())],
        ));
    }
    let ghosts = view.scene.ghosts.len() + view.scene.moving_ghosts.len();
    for (count, one, many) in [
        (view.scene.rings.len(), t.view_ring, t.view_rings),
        (ghosts, t.view_ghost, t.view_ghosts),
    ] {
        match count {
            0 => {}
            1 => parts.push(one.to_owned()),
            n => parts.push(fill(many, &[&n.to_string()])),
        }
    }
    if !view.labels.is_empty() {
        let names: Vec<&str> = view.labels.iter().map(|l| l.text.as_str()).collect();
        parts.push(fill(t.view_labels, &[&names.join(", ")]));
    }
    parts.extend(notes.iter().cloned());
    let what = parts.join("; ");
    match &view.caption {
        Some(caption) => format!("{}, {caption}: {what}", t.view_name),
        None => format!("{}: {what}", t.view_name),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use gimbal_render::Scene;
    use glam::DMat4;

    fn view(world_from_object: DMat4) -> View {
        View {
            id: "test",
            caption: None,
            scene: Scene {
                world_from_object,
                ..Scene::default()
            },
            labels: Vec::new(),
            handle: None,
        }
    }

    #[test]
    fn a_turn_is_told_as_axis_and_angle_without_trailing_zeros() {
        let state = State::default();
        let turned = DMat4::from_rotation_z(30f64.to_radians());
        assert_eq!(
            describe(&view(turned), &state, &["θ₂ = 90°: gimbal lock".into()]),
            "3D view: the object turned 30° about (0, 0, 1); θ₂ = 90°: gimbal lock"
        );
        assert_eq!(
            describe(&view(DMat4::IDENTITY), &state, &[]),
            "3D view: the object is not turned"
        );
    }

    #[test]
    fn a_transform_that_is_no_rotation_is_told_by_its_rows_and_shift() {
        let state = State::default();
        let scaled = DMat4::from_translation(DVec3::new(1.0, 0.0, -0.5))
            * DMat4::from_scale(DVec3::new(2.0, 1.0, 1.0));
        assert_eq!(
            describe(&view(scaled), &state, &[]),
            "3D view: the object mapped by the matrix with rows (2, 0, 0), (0, 1, 0), (0, 0, 1); moved by (1, 0, -0.5)"
        );
    }

    #[test]
    fn german_uses_the_decimal_comma_and_its_separator() {
        let state = State::default();
        let text = crate::words::speaking(crate::words::Lang::De, || {
            describe(&view(DMat4::from_rotation_x(0.5)), &state, &[])
        });
        assert_eq!(
            text,
            "3D-Ansicht: das Objekt um 28,6479° gedreht, um die Achse (1; 0; 0)"
        );
    }
}
