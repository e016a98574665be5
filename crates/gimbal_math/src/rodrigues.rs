//! The Rodrigues formula step by step, as the lecture builds it, and the
//! inverse problem (axis and angle of a rotation matrix) solved robustly.
//!
//! For a unit axis `n` and angle `ω`:
//! `P = n nᵀ` projects onto the axis, `Q = skew(n)` takes `p` to `n × p`, and
//! `R = P + cos ω (I − P) + sin ω Q`. A point splits as `p = p∥ + p⊥` with
//! `p∥ = P p`; the rotation keeps `p∥` and turns `p⊥` in the plane
//! perpendicular to `n`: `R p = p∥ + cos ω p⊥ + sin ω (n × p)`.

use crate::rotation::QuatError;
use glam::{DMat3, DVec3};

/// Every intermediate value of the formula, for the UI to show and draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rodrigues {
    /// The unit axis `n`.
    pub axis: DVec3,
    /// `ω`.
    pub angle_rad: f64,
    /// `P = n nᵀ`.
    pub projection: DMat3,
    /// `Q = skew(n)`: `Q p = n × p`.
    pub skew: DMat3,
    /// `I − P`: projects onto the plane perpendicular to `n`.
    pub perpendicular_projection: DMat3,
    /// `R = P + cos ω (I − P) + sin ω Q`.
    pub rotation: DMat3,
}

/// A point's decomposition under a [`Rodrigues`] rotation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointSplit {
    /// `p∥ = P p`, along the axis: kept.
    pub parallel: DVec3,
    /// `p⊥ = p − p∥`, in the plane perpendicular to the axis: turned.
    pub perpendicular: DVec3,
    /// `n × p`: `p⊥` turned by 90°.
    pub cross: DVec3,
    /// `p∥ + cos ω p⊥ + sin ω (n × p)`, which is `R p`.
    pub rotated: DVec3,
}

/// `skew(n)`, the matrix of `p ↦ n × p`.
#[must_use]
pub fn skew(n: DVec3) -> DMat3 {
    DMat3::from_cols(
        DVec3::new(0.0, n.z, -n.y),
        DVec3::new(-n.z, 0.0, n.x),
        DVec3::new(n.y, -n.x, 0.0),
    )
}

impl Rodrigues {
    /// The formula's steps for `axis` (normalised here) and `angle_rad`.
    ///
    /// ```
    /// # use gimbal_math::rodrigues::Rodrigues;
    /// # use glam::{DMat3, DVec3};
    /// let r = Rodrigues::new(DVec3::Z, 0.3).unwrap();
    /// assert!(r.rotation.abs_diff_eq(DMat3::from_rotation_z(0.3), 1e-15));
    /// ```
    ///
    /// # Errors
    /// A zero or non-finite axis, or a non-finite angle.
    pub fn new(axis: DVec3, angle_rad: f64) -> Result<Self, QuatError> {
        if !axis.is_finite() || !angle_rad.is_finite() {
            return Err(QuatError::NotFinite);
        }
        let n = axis.try_normalize().ok_or(QuatError::Zero)?;
        let projection = DMat3::from_cols(n * n.x, n * n.y, n * n.z);
        let skew = skew(n);
        let perpendicular_projection = DMat3::IDENTITY - projection;
        let (s, c) = angle_rad.sin_cos();
        Ok(Self {
            axis: n,
            angle_rad,
            projection,
            skew,
            perpendicular_projection,
            rotation: projection + perpendicular_projection * c + skew * s,
        })
    }

    /// How `p` is taken apart and put back together.
    #[must_use]
    pub fn split(&self, p: DVec3) -> PointSplit {
        let parallel = self.projection * p;
        let perpendicular = p - parallel;
        let cross = self.axis.cross(p);
        let (s, c) = self.angle_rad.sin_cos();
        PointSplit {
            parallel,
            perpendicular,
            cross,
            rotated: parallel + perpendicular * c + cross * s,
        }
    }
}

/// How [`axis_angle_of_matrix`] found the axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AxisMethod {
    /// The angle is 0: every axis is fixed, and +x is reported.
    Identity,
    /// From the skew part `(R − Rᵀ)/2 = sin ω · skew(n)`: accurate up to 90°.
    SkewPart,
    /// From the symmetric part `(R + Rᵀ)/2 − cos ω I = (1 − cos ω) n nᵀ`,
    /// the eigenvector for eigenvalue 1, with its sign from the skew part:
    /// accurate from 90° to 180°, where the trace and skew part lose it.
    SymmetricPart,
}

/// The answer to the lecture's inverse problem.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisFromMatrix {
    /// Unit axis: the eigenvector of `R` for eigenvalue 1.
    pub axis: DVec3,
    /// In `[0, π]`.
    pub angle_rad: f64,
    /// `tr R`, whose `(tr − 1)/2` is `cos ω`.
    pub trace: f64,
    /// Which formula gave the axis.
    pub method: AxisMethod,
}

/// Axis and angle of a rotation matrix `r`, as the lecture poses it (axis:
/// the eigenvector for eigenvalue 1; angle: from the trace), done so that no
/// digit is lost near 0° or 180°: `ω = atan2(|vee(R − Rᵀ)|/2, (tr R − 1)/2)`
/// instead of `acos`, and the axis from whichever part of `R` carries it best.
///
/// ```
/// # use gimbal_math::rodrigues::{axis_angle_of_matrix, AxisMethod};
/// # use glam::{DMat3, DVec3};
/// let near_half_turn = DMat3::from_axis_angle(DVec3::new(0.0, 0.6, 0.8), std::f64::consts::PI - 1e-9);
/// let found = axis_angle_of_matrix(&near_half_turn);
/// assert_eq!(found.method, AxisMethod::SymmetricPart);
/// assert!((found.axis - DVec3::new(0.0, 0.6, 0.8)).length() < 1e-12);
/// ```
#[must_use]
pub fn axis_angle_of_matrix(r: &DMat3) -> AxisFromMatrix {
    let at = |row: usize, col: usize| r.col(col)[row];
    let trace = at(0, 0) + at(1, 1) + at(2, 2);
    // vee(R − Rᵀ) = 2 sin ω · n.
    let vee = DVec3::new(
        at(2, 1) - at(1, 2),
        at(0, 2) - at(2, 0),
        at(1, 0) - at(0, 1),
    );
    let (sin, cos) = (vee.length() / 2.0, (trace - 1.0) / 2.0);
    let angle_rad = sin.atan2(cos);
    if angle_rad < 1e-15 {
        return AxisFromMatrix {
            axis: DVec3::X,
            angle_rad: 0.0,
            trace,
            method: AxisMethod::Identity,
        };
    }
    if cos >= 0.0 {
        let axis = vee.try_normalize().unwrap_or(DVec3::X);
        return AxisFromMatrix {
            axis,
            angle_rad,
            trace,
            method: AxisMethod::SkewPart,
        };
    }
    // B = (R + Rᵀ)/2 − cos ω I = (1 − cos ω) n nᵀ: its largest diagonal
    // entry's column is n times a known positive factor.
    let b = |row: usize, col: usize| {
        (at(row, col) + at(col, row)) / 2.0 - if row == col { cos } else { 0.0 }
    };
    let j = (0..3)
        .max_by(|&p, &q| b(p, p).total_cmp(&b(q, q)))
        .unwrap_or(0);
    let column = DVec3::new(b(0, j), b(1, j), b(2, j));
    let mut axis = column.try_normalize().unwrap_or(DVec3::X);
    if axis.dot(vee) < 0.0 {
        axis = -axis;
    }
    AxisFromMatrix {
        axis,
        angle_rad,
        trace,
        method: AxisMethod::SymmetricPart,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn formula_equals_the_rotation_and_the_split_adds_up() {
        let n = DVec3::new(1.0, -2.0, 2.0);
        let r = Rodrigues::new(n, 1.1).expect("valid");
        let expected = DMat3::from_axis_angle(n / 3.0, 1.1);
        assert!(r.rotation.abs_diff_eq(expected, 1e-15));
        let p = DVec3::new(0.3, 0.7, -1.5);
        let split = r.split(p);
        assert!((split.parallel + split.perpendicular - p).length() < 1e-15);
        assert!(split.perpendicular.dot(r.axis).abs() < 1e-15);
        assert!((split.rotated - expected * p).length() < 1e-15);
    }

    #[test]
    fn inverse_problem_is_accurate_at_every_angle() {
        let n = DVec3::new(2.0, -1.0, 0.5).normalize_or_zero();
        for angle in [1e-12, 1e-7, 0.5, PI / 2.0, 2.5, PI - 1e-7, PI - 1e-12, PI] {
            let found = axis_angle_of_matrix(&DMat3::from_axis_angle(n, angle));
            assert!(
                (found.angle_rad - angle).abs() < 1e-14,
                "angle {angle}: {}",
                found.angle_rad
            );
            // At exactly 180° the axis's sign is arbitrary.
            let axis_error = (found.axis - n).length().min(if angle == PI {
                (found.axis + n).length()
            } else {
                f64::MAX
            });
            assert!(
                axis_error < 1e-9,
                "angle {angle}: axis {} ({:?})",
                found.axis,
                found.method
            );
        }
        let identity = axis_angle_of_matrix(&DMat3::IDENTITY);
        assert_eq!(identity.method, AxisMethod::Identity);
    }

    #[test]
    fn zero_axis_is_refused() {
        assert_eq!(Rodrigues::new(DVec3::ZERO, 1.0), Err(QuatError::Zero));
    }
}
