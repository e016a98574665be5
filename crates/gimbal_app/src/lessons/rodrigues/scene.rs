//! What the Rodrigues lesson draws: the axis with its handle and the angle's
//! arc, and p taken apart: p∥ along the axis, p⊥ and n × p across it, the
//! circle p travels and the arc to the rotated point p′.

use super::formula;
use crate::lessons::{View, base_scene, label};
use crate::link::state::State;
use gimbal_render::{Arc, Ghost, Ring, SceneArrow, ScenePoint};
use glam::{DMat4, DVec3};

/// How far out along the axis the handle sits: on this sphere it is dragged.
pub const HANDLE_RADIUS: f64 = 1.9;

const AXIS_COLOR: [f32; 4] = [0.10, 0.68, 0.70, 1.0];
const HANDLE_COLOR: [f32; 4] = [0.35, 0.88, 0.90, 1.0];
const PERPENDICULAR_COLOR: [f32; 4] = [0.95, 0.55, 0.10, 1.0];
const CROSS_COLOR: [f32; 4] = [0.70, 0.35, 0.90, 1.0];
const POINT_COLOR: [f32; 4] = [0.85, 0.85, 0.85, 1.0];
const ROTATED_COLOR: [f32; 4] = [0.95, 0.80, 0.10, 1.0];

/// A frame at `origin` whose z is `n` and whose x is `e1` (unit, ⊥ n).
fn frame(origin: DVec3, e1: DVec3, n: DVec3) -> DMat4 {
    DMat4::from_cols(
        e1.extend(0.0),
        n.cross(e1).extend(0.0),
        n.extend(0.0),
        origin.extend(1.0),
    )
}

/// The lesson's one view.
#[must_use]
pub fn view(state: &State, dark_mode: bool) -> View {
    let r = formula(state);
    let (n, angle) = (r.axis, r.angle_rad);
    let mut scene = base_scene(state, DMat4::from_mat3(r.rotation), dark_mode);
    scene.ghosts.push(Ghost {
        world_from_object: DMat4::IDENTITY,
        tint: [1.0, 1.0, 1.0, 0.18],
    });
    let mut labels = Vec::new();
    // The axis through the origin, its handle, and ω turning about it.
    scene.arrows.push(SceneArrow {
        tail_world: -n * HANDLE_RADIUS,
        vector_world: n * 2.0 * HANDLE_RADIUS,
        color: AXIS_COLOR,
        thin: true,
    });
    let handle = n * HANDLE_RADIUS;
    scene.points.push(ScenePoint {
        position_world: handle,
        color: HANDLE_COLOR,
        radius: 0.11,
    });
    labels.push(label(handle + DVec3::new(0.0, 0.0, 0.25), "n", AXIS_COLOR));
    let e1 = n.any_orthonormal_vector();
    scene.arcs.push(Arc {
        world_from_arc: frame(n * 1.45, e1, n),
        radius: 0.32,
        angle_rad: angle,
        tube_radius: 0.018,
        color: AXIS_COLOR,
    });
    labels.push(label(n * 1.45 + e1 * 0.5, "ω", AXIS_COLOR));

    // p = p∥ + p⊥, n × p, and where p goes.
    let p = DVec3::from_array(state.lessons.rodrigues.point);
    let split = r.split(p);
    let arrows = [
        (DVec3::ZERO, split.parallel, AXIS_COLOR, "p∥"),
        (
            split.parallel,
            split.perpendicular,
            PERPENDICULAR_COLOR,
            "p⊥",
        ),
        (split.parallel, split.cross, CROSS_COLOR, "n × p"),
    ];
    for (tail, vector, color, name) in arrows {
        scene.arrows.push(SceneArrow {
            tail_world: tail,
            vector_world: vector,
            color,
            thin: true,
        });
        if vector.length() > 1e-9 {
            labels.push(label(tail + vector * 0.6, name, color));
        }
    }
    let radius = split.perpendicular.length();
    if let Some(e1) = split.perpendicular.try_normalize() {
        // The circle p travels, and the arc of this turn from p to p′.
        scene.rings.push(Ring {
            world_from_ring: frame(split.parallel, e1, n),
            radius,
            tube_radius: 0.008,
            color: [0.6, 0.6, 0.6, 1.0],
        });
        scene.arcs.push(Arc {
            world_from_arc: frame(split.parallel, e1, n),
            radius,
            angle_rad: angle,
            tube_radius: 0.016,
            color: ROTATED_COLOR,
        });
    }
    for (position, color, name) in [(p, POINT_COLOR, "p"), (split.rotated, ROTATED_COLOR, "p′")] {
        scene.points.push(ScenePoint {
            position_world: position,
            color,
            radius: 0.06,
        });
        labels.push(label(position + DVec3::new(0.0, 0.0, 0.2), name, color));
    }
    View {
        id: "rodrigues",
        caption: None,
        scene,
        labels,
        handle: Some(handle),
    }
}
