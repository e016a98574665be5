//! What the Euler lesson draws: the object, the gimbal rings, and while
//! the sequence plays, the turn's arc and the frames already reached.

use super::{SECONDS_PER_TURN, State};
use crate::lessons::{Label, Live, View, axis_color, base_scene};
use gimbal_math::euler::{EulerSequence, Frame};
use gimbal_math::gimbal::{lock_angles_rad, rings};
use gimbal_render::{Arc, Ghost, Ring};
use glam::{DMat4, DQuat, DVec3};

/// Ring radii, outer to inner.
const RING_RADII: [f64; 3] = [2.05, 1.8, 1.55];
const RING_TUBE: f64 = 0.028;
/// The rings that lock are drawn in this colour.
const LOCKED_COLOR: [f32; 4] = [1.0, 0.78, 0.15, 1.0];

/// How far the sequence has played: each angle's share, 0..1, or all 1 when
/// it does not play.
pub(super) fn play_shares(live: &Live) -> [f64; 3] {
    match live.lessons.euler.playing_since {
        Some(start) => {
            let turns = ((live.now - start) / SECONDS_PER_TURN).max(0.0);
            [0.0, 1.0, 2.0].map(|k| (turns - k).clamp(0.0, 1.0))
        }
        None => [1.0; 3],
    }
}

/// The ring frame: z along `axis`, then `world_from_ring`'s orientation.
fn ring_frame(world_from_ring: DMat4, axis: DVec3) -> DMat4 {
    world_from_ring * DMat4::from_quat(DQuat::from_rotation_arc(DVec3::Z, axis))
}

/// One view of `sequence` at `angles_deg`: the object, the gimbal, and
/// during play the frames already reached as ghosts.
pub(super) fn gimbal_view(
    state: &State,
    live: &Live,
    dark_mode: bool,
    sequence: EulerSequence,
    angles_deg: [f64; 3],
    id: &'static str,
    caption: Option<String>,
) -> View {
    let shares = play_shares(live);
    let angles = [0, 1, 2].map(|i| angles_deg[i].to_radians() * shares[i]);
    let object = DMat4::from_mat3(sequence.matrix(angles));
    let mut scene = base_scene(state, object, dark_mode);
    let mut labels = Vec::new();
    if live.lessons.euler.playing_since.is_some() {
        // The turn in progress sweeps an arc about its axis.
        if let Some(k) = (0..3).find(|&k| shares[k] > 0.0 && shares[k] < 1.0) {
            scene.arcs.push(turn_arc(sequence, angles, k));
        }
        // The frames after each finished turn stay behind as ghosts.
        for k in 0..3 {
            if shares[k] >= 1.0 && shares.get(k + 1).is_some_and(|s| *s > 0.0) {
                let mut reached = [0.0; 3];
                reached[..=k].copy_from_slice(&angles[..=k]);
                scene.ghosts.push(Ghost {
                    world_from_object: DMat4::from_mat3(sequence.matrix(reached)),
                    tint: [1.0, 1.0, 1.0, 0.28],
                });
            }
        }
    }
    if state.lessons.euler.show_rings {
        let gimbal = rings(sequence, angles);
        let locked = locked(sequence, angles_deg[1].to_radians());
        for (ring, radius) in gimbal.iter().zip(RING_RADII) {
            let axis = ring.axis.unit();
            let lock_ring = locked && ring.angle_index != 1;
            let [r, g, b, a] = gimbal_render::gizmo::AXIS_COLORS[ring.axis.index()];
            let color = if lock_ring {
                LOCKED_COLOR
            } else {
                [r, g, b, a]
            };
            let world_from_ring = ring_frame(DMat4::from_mat3(ring.world_from_ring), axis);
            scene.rings.push(Ring {
                world_from_ring,
                radius,
                tube_radius: if lock_ring {
                    RING_TUBE * 1.8
                } else {
                    RING_TUBE
                },
                color,
            });
            // The label goes wherever the ring is highest on screen.
            let around: Vec<DVec3> = (0..16)
                .map(|k| {
                    let t = f64::from(k) * std::f64::consts::TAU / 16.0;
                    world_from_ring
                        .transform_point3(DVec3::new(t.cos(), t.sin(), 0.0) * radius * 1.07)
                })
                .collect();
            labels.push(Label {
                position_world: around[0],
                text: format!("θ{}", ['₁', '₂', '₃'][ring.angle_index]),
                color: axis_color(ring.axis.index()),
                topmost_of: around,
            });
        }
    }
    View {
        id,
        caption,
        scene,
        labels,
        handle: None,
    }
}

/// The arc of turn `k` (in the order the turns are made) so far: about the
/// turned body's axis for an intrinsic sequence, the fixed axis for an
/// extrinsic one.
fn turn_arc(sequence: EulerSequence, angles: [f64; 3], k: usize) -> Arc {
    let axis = sequence.axes()[k];
    let world_from_turn = match sequence.frame() {
        Frame::Intrinsic => {
            let mut before = [0.0; 3];
            before[..k].copy_from_slice(&angles[..k]);
            DMat4::from_mat3(sequence.matrix(before))
        }
        Frame::Extrinsic => DMat4::IDENTITY,
    };
    let [r, g, b, _] = gimbal_render::gizmo::AXIS_COLORS[axis.index()];
    Arc {
        world_from_arc: ring_frame(world_from_turn, axis.unit()),
        radius: 1.0,
        angle_rad: angles[k],
        tube_radius: 0.022,
        color: [r * 0.7 + 0.3, g * 0.7 + 0.3, b * 0.7 + 0.3, 1.0],
    }
}

/// Whether the middle angle `middle_rad` locks `sequence`.
pub(super) fn locked(sequence: EulerSequence, middle_rad: f64) -> bool {
    let limit = gimbal_math::GIMBAL_LOCK_THRESHOLD_RAD;
    lock_angles_rad(sequence).iter().any(|lock| {
        let off = (middle_rad - lock).rem_euclid(std::f64::consts::TAU);
        off.min(std::f64::consts::TAU - off) <= limit
    })
}

/// Scene data the tests read: are the outer and inner rings coplanar?
#[must_use]
pub fn rings_coplanar(view: &View) -> bool {
    let [outer, _, inner] = match view.scene.rings.as_slice() {
        [a, b, c] => [a, b, c],
        _ => return false,
    };
    match (outer.axis_world(), inner.axis_world()) {
        (Some(a), Some(b)) => a.cross(b).length() < 1e-9,
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::super::{EulerLesson, set_angles};
    use super::*;
    use crate::lessons::Lesson as _;

    #[test]
    fn the_lock_button_value_makes_two_rings_coplanar() {
        for sequence in EulerSequence::ALL {
            let mut state = State {
                convention: sequence,
                ..State::default()
            };
            set_angles(
                &mut state,
                [20.0, lock_angles_rad(sequence)[0].to_degrees(), 35.0],
            );
            let views = EulerLesson.views(&state, &Live::default(), false);
            assert!(rings_coplanar(&views[0]), "{sequence}");
            set_angles(&mut state, [20.0, 50.0, 35.0]);
            let views = EulerLesson.views(&state, &Live::default(), false);
            assert!(!rings_coplanar(&views[0]), "{sequence}");
        }
    }

    #[test]
    fn playing_reaches_the_rotation_and_starts_at_home() {
        let mut state = State::default();
        set_angles(&mut state, [30.0, 20.0, 10.0]);
        let start = Live {
            now: 5.0,
            lessons: crate::lessons::Transients {
                euler: super::super::Transient {
                    playing_since: Some(5.0),
                },
                ..Default::default()
            },
            ..Live::default()
        };
        let at_start = &EulerLesson.views(&state, &start, false)[0].scene;
        assert!(
            at_start
                .world_from_object
                .abs_diff_eq(DMat4::IDENTITY, 1e-15)
        );
        let done = Live {
            now: 5.0 + 3.0 * SECONDS_PER_TURN,
            ..start.clone()
        };
        let halfway = Live {
            now: 5.0 + 1.5 * SECONDS_PER_TURN,
            ..start.clone()
        };
        let mid = &EulerLesson.views(&state, &halfway, false)[0].scene;
        assert_eq!(mid.arcs.len(), 1, "the second turn sweeps its arc");
        assert!(
            (mid.arcs[0].angle_rad - 10_f64.to_radians()).abs() < 1e-12,
            "half of θ₂ = 20°"
        );
        assert_eq!(
            mid.ghosts.len(),
            1,
            "the frame after the first turn stays as a ghost"
        );
        let at_end = &EulerLesson.views(&state, &done, false)[0].scene;
        let expected = DMat4::from_mat3(state.rotation.rotation().matrix());
        assert!(at_end.world_from_object.abs_diff_eq(expected, 1e-12));
    }
}
