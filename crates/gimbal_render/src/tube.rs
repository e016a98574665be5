//! Gizmos drawn as chains of thin cylinders: rings (full circles, as the
//! gimbals of Euler angles) and arcs (a turn's sweep, ending in an arrow
//! head). Built from the renderer's unit cylinder and cone, so they need no
//! mesh of their own and any radius or thickness costs nothing extra.

use crate::vertex::MeshInstance;
use glam::{DMat4, DQuat, DVec3};

/// Straight pieces per full turn: fine enough that the joints do not show.
pub const SEGMENTS_PER_TURN: usize = 96;

/// The unit cylinder placed from `a` to `b` with `radius`, or `None` when the
/// two points (nearly) coincide.
#[must_use]
pub fn segment(a: DVec3, b: DVec3, radius: f64, color: [f32; 4]) -> Option<MeshInstance> {
    let d = b - a;
    let direction = d.try_normalize()?;
    let world_from_segment =
        DMat4::from_rotation_translation(DQuat::from_rotation_arc(DVec3::Z, direction), a)
            * DMat4::from_scale(DVec3::new(radius, radius, d.length()));
    Some(MeshInstance::new(world_from_segment, color))
}

/// A ring: a circle of `radius` about the local z axis of `world_from_ring`,
/// in its local `z = 0` plane, drawn with a tube of `tube_radius`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ring {
    /// Places the ring: its centre is the frame's origin, its axis the frame's z.
    pub world_from_ring: DMat4,
    /// The circle's radius, world units.
    pub radius: f64,
    /// The tube's radius, world units.
    pub tube_radius: f64,
    /// RGBA 0..1.
    pub color: [f32; 4],
}

/// An arc about the local z axis of `world_from_arc`, from its local +x
/// through `angle_rad` (counter-clockwise for a positive angle), ending in an
/// arrow head that shows the sense of the turn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arc {
    /// Places the arc: centre at the origin, turning about local z from local x.
    pub world_from_arc: DMat4,
    /// The circle's radius.
    pub radius: f64,
    /// The swept angle; its sign is the sense of the turn.
    pub angle_rad: f64,
    /// The tube's radius.
    pub tube_radius: f64,
    /// RGBA 0..1.
    pub color: [f32; 4],
}

/// The points `world_from_local · (r cos t, r sin t, 0)` for `n + 1` values
/// of `t` from 0 to `angle_rad`.
fn circle_points(world_from_local: &DMat4, radius: f64, angle_rad: f64, n: usize) -> Vec<DVec3> {
    (0..=n)
        .map(|i| {
            let t = angle_rad * i as f64 / n as f64;
            world_from_local.transform_point3(DVec3::new(radius * t.cos(), radius * t.sin(), 0.0))
        })
        .collect()
}

/// The unit cylinders joining `points` in order (coincident ones skipped).
pub(crate) fn chain(points: &[DVec3], radius: f64, color: [f32; 4]) -> Vec<MeshInstance> {
    points
        .windows(2)
        .filter_map(|pair| segment(pair[0], pair[1], radius, color))
        .collect()
}

impl Ring {
    /// The ring's cylinders.
    #[must_use]
    pub fn instances(&self) -> Vec<MeshInstance> {
        let points = circle_points(
            &self.world_from_ring,
            self.radius,
            std::f64::consts::TAU,
            SEGMENTS_PER_TURN,
        );
        chain(&points, self.tube_radius, self.color)
    }

    /// The ring's axis in world space (unit), or `None` for a degenerate frame.
    #[must_use]
    pub fn axis_world(&self) -> Option<DVec3> {
        self.world_from_ring
            .transform_vector3(DVec3::Z)
            .try_normalize()
    }
}

impl Arc {
    /// The arc's cylinders, and the cone of its head (none for a zero angle).
    #[must_use]
    pub fn instances(&self) -> (Vec<MeshInstance>, Option<MeshInstance>) {
        let turns = self.angle_rad.abs() / std::f64::consts::TAU;
        if !(turns > 1e-6 && turns.is_finite()) {
            return (Vec::new(), None);
        }
        let head_length = (self.tube_radius * 5.0).min(self.radius * self.angle_rad.abs() * 0.5);
        // The head's own sweep, so that the tube stops where the head starts.
        let head_angle = (head_length / self.radius).copysign(self.angle_rad);
        let n =
            ((turns * SEGMENTS_PER_TURN as f64).ceil() as usize).clamp(2, 4 * SEGMENTS_PER_TURN);
        let points = circle_points(
            &self.world_from_arc,
            self.radius,
            self.angle_rad - head_angle,
            n,
        );
        let tube = chain(&points, self.tube_radius, self.color);
        let end = self.angle_rad;
        let tip = self.world_from_arc.transform_point3(DVec3::new(
            self.radius * end.cos(),
            self.radius * end.sin(),
            0.0,
        ));
        let base = *points.last().unwrap_or(&tip);
        let head = (tip - base).try_normalize().map(|direction| {
            let world_from_head = DMat4::from_rotation_translation(
                DQuat::from_rotation_arc(DVec3::Z, direction),
                base,
            ) * DMat4::from_scale(DVec3::new(
                self.tube_radius * 2.6,
                self.tube_radius * 2.6,
                (tip - base).length(),
            ));
            MeshInstance::new(world_from_head, self.color)
        });
        (tube, head)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(instance: &MeshInstance, local: DVec3) -> DVec3 {
        glam::Mat4::from_cols_array_2d(&instance.world_from_local)
            .as_dmat4()
            .transform_point3(local)
    }

    #[test]
    fn segment_runs_from_a_to_b() {
        let (a, b) = (DVec3::new(1.0, 2.0, 3.0), DVec3::new(-1.0, 0.5, 3.0));
        let s = segment(a, b, 0.1, [1.0; 4]).expect("distinct points");
        assert!((point(&s, DVec3::ZERO) - a).length() < 1e-6);
        assert!((point(&s, DVec3::Z) - b).length() < 1e-6);
        assert!(segment(a, a, 0.1, [1.0; 4]).is_none());
    }

    #[test]
    fn ring_lies_on_its_circle_about_its_axis() {
        let ring = Ring {
            world_from_ring: DMat4::from_rotation_x(std::f64::consts::FRAC_PI_2),
            radius: 2.0,
            tube_radius: 0.05,
            color: [1.0; 4],
        };
        let instances = ring.instances();
        assert_eq!(instances.len(), SEGMENTS_PER_TURN);
        let axis = ring.axis_world().expect("a frame");
        assert!((axis - -DVec3::Y).length() < 1e-12, "Rx(90°) takes z to −y");
        for s in &instances {
            let p = point(s, DVec3::ZERO);
            assert!((p.length() - 2.0).abs() < 1e-5 && p.dot(axis).abs() < 1e-5);
        }
    }

    #[test]
    fn arc_ends_at_its_angle_and_zero_draws_nothing() {
        let arc = Arc {
            world_from_arc: DMat4::IDENTITY,
            radius: 1.0,
            angle_rad: -std::f64::consts::FRAC_PI_2,
            tube_radius: 0.02,
            color: [1.0; 4],
        };
        let (tube, head) = arc.instances();
        assert!(!tube.is_empty());
        let tip = point(&head.expect("a head"), DVec3::Z);
        assert!(
            (tip - -DVec3::Y).length() < 1e-5,
            "a −90° turn about z ends at −y: {tip}"
        );
        let none = Arc {
            angle_rad: 0.0,
            ..arc
        };
        assert!(none.instances().0.is_empty() && none.instances().1.is_none());
    }
}
