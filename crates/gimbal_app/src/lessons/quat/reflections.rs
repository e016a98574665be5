//! A rotation as two reflections: two mirror planes through the axis, ω/2
//! apart. The object mirrored in the first is a ghost (left and right
//! swapped, det −1); mirrored again in the second it is turned by ω.

use super::written_axis_angle;
use crate::lessons::{Label, color32};
use crate::link::state::State;
use crate::widgets::secondary;
use crate::words::tr;
use gimbal_math::quaternion::{TwoReflections, reflection_matrix};
use gimbal_render::{Arc, Ghost, Scene, ScenePlane};
use glam::{DMat3, DMat4, DVec3, DVec4};

const FIRST_COLOR: [f32; 4] = [0.95, 0.55, 0.15, 0.26];
const SECOND_COLOR: [f32; 4] = [0.25, 0.55, 0.95, 0.26];
/// Half the side of a mirror square.
const MIRROR_SIZE: f64 = 1.7;

/// The mirrors of q₁ as written (any ω, past 360° too).
#[must_use]
pub fn mirrors(state: &State) -> TwoReflections {
    let (axis, deg) = written_axis_angle(state);
    TwoReflections::about(axis, deg.to_radians())
}

/// The square of the mirror with unit `normal`, one edge along `axis`.
fn mirror_plane(axis: DVec3, normal: DVec3, color: [f32; 4]) -> ScenePlane {
    let across = normal.cross(axis);
    ScenePlane {
        world_from_plane: DMat4::from_cols(
            (axis * MIRROR_SIZE).extend(0.0),
            (across * MIRROR_SIZE).extend(0.0),
            normal.extend(0.0),
            DVec4::W,
        ),
        color,
    }
}

/// Adds both mirrors, the arc of ω/2 between them and the first image.
pub fn add_to_scene(scene: &mut Scene, labels: &mut Vec<Label>, state: &State) {
    let (axis, deg) = written_axis_angle(state);
    let m = mirrors(state);
    scene
        .planes
        .push(mirror_plane(axis, m.first_normal, FIRST_COLOR));
    scene
        .planes
        .push(mirror_plane(axis, m.second_normal, SECOND_COLOR));
    let first_image = reflection_matrix(m.first_normal);
    scene.ghosts.push(Ghost {
        world_from_object: DMat4::from_mat3(first_image),
        tint: [1.0, 0.75, 0.5, 0.4],
    });
    // In the first mirror, the direction away from the axis; the arc turns it
    // about the axis by ω/2 onto the second mirror.
    let start = m.first_normal.cross(axis);
    scene.arcs.push(Arc {
        world_from_arc: DMat4::from_mat3(DMat3::from_cols(start, axis.cross(start), axis)),
        radius: 1.45,
        angle_rad: (deg / 2.0).to_radians(),
        tube_radius: 0.016,
        color: [0.9, 0.9, 0.9, 1.0],
    });
    let t = tr();
    for (normal, name, [r, g, b, _]) in [
        (m.first_normal, t.quat_mirror_first, FIRST_COLOR),
        (m.second_normal, t.quat_mirror_second, SECOND_COLOR),
    ] {
        labels.push(Label {
            position_world: normal.cross(axis) * (MIRROR_SIZE + 0.1),
            text: name.to_owned(),
            color: color32([r, g, b, 1.0]),
            topmost_of: Vec::new(),
        });
    }
}

/// The switch and the numbers: both normals, the angle between the mirrors,
/// and that S₂ S₁ is the rotation.
pub fn panel(ui: &mut egui::Ui, state: &mut State) {
    let t = tr();
    ui.label(egui::RichText::new(t.quat_mirrors_heading).strong());
    ui.checkbox(&mut state.lessons.quat.mirrors, t.quat_mirrors_show);
    if !state.lessons.quat.mirrors {
        secondary(ui, state, t.quat_mirrors_note);
        return;
    }
    let (_, deg) = written_axis_angle(state);
    let m = mirrors(state);
    let product = m.matrix();
    let rotation = state.rotation.rotation().matrix();
    egui::Grid::new("quat-mirrors")
        .spacing([12.0, 2.0])
        .show(ui, |ui| {
            let mono = |text: String| egui::RichText::new(text).monospace();
            ui.label("n₁");
            ui.label(mono(state.tuple(&m.first_normal.to_array())));
            ui.end_row();
            ui.label("n₂");
            ui.label(mono(state.tuple(&m.second_normal.to_array())));
            ui.end_row();
            ui.label(t.quat_mirrors_angle);
            ui.label(mono(state.angle((deg / 2.0).to_radians())));
            ui.end_row();
            ui.label("det S₁");
            ui.label(mono(
                state.number(reflection_matrix(m.first_normal).determinant()),
            ));
            ui.end_row();
            ui.label("‖S₂ S₁ − R‖");
            ui.label(mono(state.number(frobenius(product - rotation))));
            ui.end_row();
        });
    secondary(ui, state, t.quat_mirrors_note);
}

fn frobenius(m: DMat3) -> f64 {
    m.to_cols_array().iter().map(|x| x * x).sum::<f64>().sqrt()
}
