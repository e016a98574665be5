//! The gimbal of an Euler convention: three nested rings, each turning about
//! its own axis by one angle, the object inside the innermost.
//!
//! Read intrinsically, `R = R₁(θ₁) R₂(θ₂) R₃(θ₃)`: the outer ring turns by θ₁
//! about its fixed axis, the middle ring rides on it and turns by θ₂ about
//! its (already turned) axis, the inner ring rides on both. An extrinsic
//! sequence is the intrinsic one read backwards (`xyz` with `(a, b, c)` is
//! `ZYX` with `(c, b, a)`), so its outer ring carries the *last* angle. When
//! the middle angle makes the inner ring's axis line up with the outer's
//! (±90° Tait–Bryan, 0° or 180° proper), the two rings lie in one plane:
//! gimbal lock.

use crate::euler::{Axis, EulerSequence, Frame};
use glam::{DMat3, DVec3};
use std::f64::consts::{FRAC_PI_2, PI};

/// One ring of a gimbal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GimbalRing {
    /// The axis it turns about, in its own frame (and its parent's).
    pub axis: Axis,
    /// Which angle turns it: 0, 1, 2 for θ₁, θ₂, θ₃.
    pub angle_index: usize,
    /// Its orientation: the product of its own turn and every outer ring's.
    pub world_from_ring: DMat3,
}

impl GimbalRing {
    /// The axis it turns about, in world space.
    #[must_use]
    pub fn axis_world(&self) -> DVec3 {
        self.world_from_ring * self.axis.unit()
    }
}

/// The rings of `sequence` at `angles_rad`, outer to inner; the inner ring's
/// orientation is [`EulerSequence::matrix`].
///
/// ```
/// # use gimbal_math::euler::EulerSequence;
/// # use gimbal_math::gimbal::rings;
/// let seq = EulerSequence::parse("xyz").unwrap();
/// let angles = [0.1, 0.2, 0.3];
/// let [outer, _, inner] = rings(seq, angles);
/// assert_eq!(outer.angle_index, 2, "extrinsic: the outer ring carries the last angle");
/// assert!(inner.world_from_ring.abs_diff_eq(seq.matrix(angles), 1e-15));
/// ```
#[must_use]
pub fn rings(sequence: EulerSequence, angles_rad: [f64; 3]) -> [GimbalRing; 3] {
    let order = match sequence.frame() {
        Frame::Intrinsic => [0, 1, 2],
        Frame::Extrinsic => [2, 1, 0],
    };
    let axes = sequence.axes();
    let mut frame = DMat3::IDENTITY;
    order.map(|i| {
        frame *= axes[i].rotation(angles_rad[i]);
        GimbalRing {
            axis: axes[i],
            angle_index: i,
            world_from_ring: frame,
        }
    })
}

/// The middle angles at which `sequence` locks: ±90° for Tait–Bryan, 0° and
/// 180° for proper Euler sequences.
#[must_use]
pub fn lock_angles_rad(sequence: EulerSequence) -> [f64; 2] {
    if sequence.is_proper() {
        [0.0, PI]
    } else {
        [FRAC_PI_2, -FRAC_PI_2]
    }
}

/// The same rotations with the other frame: intrinsic `XYZ` ↔ extrinsic
/// `zyx`, the angles taken in reverse order.
///
/// ```
/// # use gimbal_math::euler::EulerSequence;
/// # use gimbal_math::gimbal::equivalent;
/// let xyz = EulerSequence::parse("XYZ").unwrap();
/// assert_eq!(equivalent(xyz).name(), "zyx");
/// assert!(xyz.matrix([0.1, 0.2, 0.3]).abs_diff_eq(equivalent(xyz).matrix([0.3, 0.2, 0.1]), 1e-15));
/// ```
#[must_use]
pub fn equivalent(sequence: EulerSequence) -> EulerSequence {
    let [a, b, c] = sequence.axes();
    let frame = match sequence.frame() {
        Frame::Intrinsic => Frame::Extrinsic,
        Frame::Extrinsic => Frame::Intrinsic,
    };
    EulerSequence::new([c, b, a], frame).expect("reversing keeps consecutive axes distinct")
}

/// The same axis letters in the other frame (`XYZ` ↔ `xyz`): with the same
/// three numbers, a different rotation unless the angles are special.
#[must_use]
pub fn other_frame(sequence: EulerSequence) -> EulerSequence {
    let frame = match sequence.frame() {
        Frame::Intrinsic => Frame::Extrinsic,
        Frame::Extrinsic => Frame::Intrinsic,
    };
    EulerSequence::new(sequence.axes(), frame).expect("same axes, still valid")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn at_lock_the_outer_and_inner_rings_share_their_axis() {
        for sequence in EulerSequence::ALL {
            for lock in lock_angles_rad(sequence) {
                let [outer, middle, inner] = rings(sequence, [0.4, lock, -0.9]);
                let shared = outer.axis_world().cross(inner.axis_world()).length();
                assert!(shared < 1e-15, "{sequence} at {lock}: not coplanar");
                assert!(outer.axis_world().cross(middle.axis_world()).length() > 0.99);
            }
            let [outer, _, inner] = rings(sequence, [0.4, 0.7, -0.9]);
            assert!(outer.axis_world().cross(inner.axis_world()).length() > 0.1);
        }
    }

    #[test]
    fn the_inner_ring_is_the_rotation_and_equivalents_agree() {
        let angles = [0.3, -1.1, 2.0];
        for sequence in EulerSequence::ALL {
            let inner = rings(sequence, angles)[2].world_from_ring;
            assert!(
                inner.abs_diff_eq(sequence.matrix(angles), 1e-14),
                "{sequence}"
            );
            let reversed = [angles[2], angles[1], angles[0]];
            assert!(
                equivalent(sequence)
                    .matrix(reversed)
                    .abs_diff_eq(inner, 1e-14)
            );
            assert_eq!(equivalent(equivalent(sequence)), sequence);
        }
    }
}
