//! The frame a snippet is written in. Gimbal's is right-handed with z up
//! (as Blender's); three.js scenes and glTF are right-handed with y up;
//! Unity is left-handed with y up. Seen from the front, all three have x
//! to the right and "up" up; Gimbal's y points into the screen, y-up's z
//! out of it, Unity's z into it.

use crate::rotation::Rotation;
use glam::DQuat;

/// The frame a reader asks for (`--frame`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum CodeFrame {
    /// Gimbal's own: right-handed, z up. Nothing is converted.
    #[default]
    ZUp,
    /// Right-handed, y up (three.js, glTF): a point's `(x, y, z)` in Gimbal
    /// is `(x, z, −y)` there.
    YUp,
}

impl CodeFrame {
    /// The name the command line takes: `z-up` or `y-up`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::ZUp => "z-up",
            Self::YUp => "y-up",
        }
    }

    /// The frame named `name` (`z-up`, `y-up`; `zup`, `yup` too).
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        match name.trim().to_ascii_lowercase().as_str() {
            "z-up" | "zup" => Some(Self::ZUp),
            "y-up" | "yup" => Some(Self::YUp),
            _ => None,
        }
    }
}

/// The frame a snippet is written in: the reader's, or Unity's own.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Target {
    /// As [`CodeFrame`] asks.
    Reader(CodeFrame),
    /// Unity's: left-handed, y up; `(x, y, z)` in Gimbal is `(x, z, y)` there.
    Unity,
}

impl Target {
    /// `rotation`, written in this frame: `C R Cᵀ` for the change of
    /// coordinates `C`. Its quaternion's parts are Gimbal's, moved and
    /// negated, so no digit changes.
    pub fn rotation(self, rotation: &Rotation) -> Rotation {
        let q = rotation.quat();
        let moved = match self {
            Self::Reader(CodeFrame::ZUp) => return *rotation,
            // C is a proper rotation (−90° about x): q' = (w, C v).
            Self::Reader(CodeFrame::YUp) => DQuat::from_xyzw(q.x, q.z, -q.y, q.w),
            // C mirrors (det −1): q' = (w, −C v).
            Self::Unity => DQuat::from_xyzw(-q.x, -q.z, -q.y, q.w),
        };
        Rotation::from_quat(moved).unwrap_or(*rotation)
    }

    /// The comment that says what was converted, if anything was.
    pub fn note(self) -> Option<super::Fact> {
        match self {
            Self::Reader(CodeFrame::ZUp) => None,
            Self::Reader(CodeFrame::YUp) => Some(super::Fact::ConvertedToYUp),
            Self::Unity => Some(super::Fact::ConvertedToUnity),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{DMat3, DVec3};

    /// The change of coordinates, Gimbal's to the target's, as a matrix.
    fn change(target: Target) -> DMat3 {
        match target {
            Target::Reader(CodeFrame::ZUp) => DMat3::IDENTITY,
            Target::Reader(CodeFrame::YUp) => DMat3::from_cols(DVec3::X, -DVec3::Z, DVec3::Y),
            Target::Unity => DMat3::from_cols(DVec3::X, DVec3::Z, DVec3::Y),
        }
    }

    #[test]
    fn a_converted_rotation_moves_converted_points_as_the_original_moves_points() {
        let rotation = Rotation::from_axis_angle(DVec3::new(0.3, -1.0, 2.0), 2.1).expect("valid");
        let p = DVec3::new(0.7, -0.2, 1.3);
        for target in [
            Target::Reader(CodeFrame::ZUp),
            Target::Reader(CodeFrame::YUp),
            Target::Unity,
        ] {
            let c = change(target);
            let there = target.rotation(&rotation).matrix() * (c * p);
            let here = c * (rotation.matrix() * p);
            assert!(
                (there - here).length() < 1e-15,
                "{target:?}: {there} vs {here}"
            );
        }
    }

    #[test]
    fn up_is_up_in_every_frame() {
        // A quarter turn about Gimbal's up (z) is one about y up; in
        // left-handed Unity, where positive angles turn clockwise seen
        // from above, it is −90° about y.
        let about_up = Rotation::from_axis_angle(DVec3::Z, 90_f64.to_radians()).expect("valid");
        let y_up = Target::Reader(CodeFrame::YUp)
            .rotation(&about_up)
            .axis_angle();
        assert!(
            (y_up.axis - DVec3::Y).length() < 1e-15
                && (y_up.angle_rad.to_degrees() - 90.0).abs() < 1e-12
        );
        let unity = Target::Unity.rotation(&about_up).axis_angle();
        assert!(
            (unity.axis + DVec3::Y).length() < 1e-15
                && (unity.angle_rad.to_degrees() - 90.0).abs() < 1e-12
        );
    }

    #[test]
    fn names_read_back() {
        for frame in [CodeFrame::ZUp, CodeFrame::YUp] {
            assert_eq!(CodeFrame::from_name(frame.name()), Some(frame));
        }
        assert_eq!(CodeFrame::from_name("x-up"), None);
    }
}
