//! Gizmos made of instanced primitives: arrows for axes and basis vectors.

use crate::vertex::MeshInstance;
use glam::{DMat4, DQuat, DVec3};

/// Red, green, blue: the colours of x, y and z everywhere in Gimbal.
pub const AXIS_COLORS: [[f32; 4]; 3] = [
    [0.90, 0.22, 0.20, 1.0],
    [0.30, 0.72, 0.26, 1.0],
    [0.22, 0.42, 0.95, 1.0],
];

/// An arrow's shape, in world units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArrowStyle {
    /// Radius of the shaft.
    pub shaft_radius: f64,
    /// Radius of the head's base.
    pub head_radius: f64,
    /// Length of the head; a shorter arrow is all head.
    pub head_length: f64,
}

impl ArrowStyle {
    /// The same arrow with shaft and head `factor` times as wide.
    #[must_use]
    pub fn thicker(self, factor: f64) -> Self {
        Self {
            shaft_radius: self.shaft_radius * factor,
            head_radius: self.head_radius * factor,
            head_length: self.head_length * factor.sqrt(),
        }
    }
}

/// The instances of one arrow: a cylinder for the shaft and a cone for the
/// head, which the renderer draws with its unit cylinder and unit cone.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArrowInstances {
    /// Places the unit cylinder.
    pub shaft: MeshInstance,
    /// Places the unit cone.
    pub head: MeshInstance,
}

/// The arrow from `tail_world` to `tail_world + vector_world`, or `None` when
/// the vector is too short to have a direction.
#[must_use]
pub fn arrow(
    tail_world: DVec3,
    vector_world: DVec3,
    style: ArrowStyle,
    color: [f32; 4],
) -> Option<ArrowInstances> {
    let length = vector_world.length();
    let direction = vector_world.try_normalize()?;
    // from_rotation_arc handles the antiparallel case (−z) without NaN.
    let world_from_arrow =
        DMat4::from_rotation_translation(DQuat::from_rotation_arc(DVec3::Z, direction), tail_world);
    let head_length = style.head_length.min(length);
    let shaft_length = length - head_length;
    let shaft = world_from_arrow
        * DMat4::from_scale(DVec3::new(
            style.shaft_radius,
            style.shaft_radius,
            shaft_length.max(f64::EPSILON),
        ));
    let head = world_from_arrow
        * DMat4::from_translation(DVec3::new(0.0, 0.0, shaft_length))
        * DMat4::from_scale(DVec3::new(
            style.head_radius,
            style.head_radius,
            head_length,
        ));
    Some(ArrowInstances {
        shaft: MeshInstance::new(shaft, color),
        head: MeshInstance::new(head, color),
    })
}

/// The three arrows of a frame's basis: the columns of `world_from_frame`'s
/// linear part, each scaled by `length`, from the frame's origin.
#[must_use]
pub fn basis_arrows(
    world_from_frame: DMat4,
    length: f64,
    style: ArrowStyle,
    colors: [[f32; 4]; 3],
) -> Vec<ArrowInstances> {
    let origin = world_from_frame.w_axis.truncate();
    (0..3)
        .filter_map(|i| {
            let column = world_from_frame.col(i).truncate();
            arrow(origin, column * length, style, colors[i])
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    const STYLE: ArrowStyle = ArrowStyle {
        shaft_radius: 0.02,
        head_radius: 0.05,
        head_length: 0.2,
    };

    #[test]
    fn arrow_tip_lands_at_the_vector_end() {
        for v in [DVec3::X, -DVec3::Z, DVec3::Z, DVec3::new(1.0, -2.0, 0.5)] {
            let a = arrow(DVec3::ONE, v, STYLE, [1.0; 4]).expect("non-zero vector");
            let head = glam::Mat4::from_cols_array_2d(&a.head.world_from_local).as_dmat4();
            let tip = head.transform_point3(DVec3::Z);
            assert!(
                (tip - (DVec3::ONE + v)).length() < 1e-6,
                "{v}: tip at {tip}"
            );
        }
    }

    #[test]
    fn zero_vector_has_no_arrow() {
        assert!(arrow(DVec3::ZERO, DVec3::ZERO, STYLE, [1.0; 4]).is_none());
        assert!(arrow(DVec3::ZERO, DVec3::splat(f64::NAN), STYLE, [1.0; 4]).is_none());
    }

    #[test]
    fn flattened_frame_draws_the_arrows_that_remain() {
        let flat = DMat4::from_scale(DVec3::new(1.0, 1.0, 0.0));
        assert_eq!(basis_arrows(flat, 1.0, STYLE, AXIS_COLORS).len(), 2);
    }
}
