//! The rotation every lesson shares, kept as the user last wrote it.
//!
//! The spec (`euler:ZYX:30,20,10`, `quat:…`) is the source of truth: a slider
//! edits its numbers, never a value converted back and forth, so repeated
//! edits do not drift and a link carries exactly what was set. The rotation
//! is derived from it once per change.

use gimbal_math::rotation::Rotation;
use gimbal_math::spec::{RotationSpec, SpecError, SpecWarning};
use gimbal_math::{DMat3, DQuat};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// What the user is told about a rotation that was adjusted.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Note {
    /// The text format adjusted it (a quaternion normalised, a matrix
    /// projected).
    Spec(SpecWarning),
    /// A quaternion with w < 0 is shown as its negative.
    Antipodal,
}

/// The current rotation: its spec, the rotation it names, and what to tell
/// the user about it.
#[derive(Clone, Debug, PartialEq)]
pub struct CurrentRotation {
    spec: RotationSpec,
    rotation: Rotation,
    /// Warnings: a quaternion normalised, a matrix projected, q and −q;
    /// typed, and worded in the language in use when shown.
    warnings: Vec<Note>,
    /// Why a written matrix is no rotation (it is still drawn as it is).
    problem: Option<SpecError>,
}

impl Default for CurrentRotation {
    fn default() -> Self {
        Self {
            spec: RotationSpec::Quat([1.0, 0.0, 0.0, 0.0]),
            rotation: Rotation::IDENTITY,
            warnings: Vec::new(),
            problem: None,
        }
    }
}

impl CurrentRotation {
    /// The rotation `spec` names.
    ///
    /// # Errors
    /// A spec that names no rotation (a zero quaternion, a zero axis), except
    /// a matrix: that one is kept and drawn as it is, with its problem.
    pub fn from_spec(spec: RotationSpec) -> Result<Self, SpecError> {
        let mut current = Self::default();
        current.set(spec)?;
        Ok(current)
    }

    /// Makes `spec` the current rotation, as [`Self::from_spec`]; on an error
    /// nothing changes.
    ///
    /// # Errors
    /// As [`Self::from_spec`].
    pub fn set(&mut self, spec: RotationSpec) -> Result<(), SpecError> {
        match spec.rotation() {
            Ok((rotation, spec_warnings)) => {
                let mut warnings: Vec<Note> = spec_warnings.into_iter().map(Note::Spec).collect();
                if let RotationSpec::Quat([w, x, y, z]) = spec
                    && rotation.quat().dot(DQuat::from_xyzw(x, y, z, w)) < 0.0
                {
                    warnings.push(Note::Antipodal);
                }
                *self = Self {
                    spec,
                    rotation,
                    warnings,
                    problem: None,
                };
                Ok(())
            }
            Err(problem) if matches!(spec, RotationSpec::Matrix(_)) => {
                // Keep the last rotation for the other lessons; the matrix
                // lesson draws the matrix itself.
                self.spec = spec;
                self.warnings.clear();
                self.problem = Some(problem);
                Ok(())
            }
            Err(problem) => Err(problem),
        }
    }

    /// The spec as written.
    #[must_use]
    pub fn spec(&self) -> &RotationSpec {
        &self.spec
    }

    /// The rotation (for a matrix that is no rotation: the last one that was).
    #[must_use]
    pub fn rotation(&self) -> &Rotation {
        &self.rotation
    }

    /// What was adjusted to make the spec a rotation, in the language in use.
    #[must_use]
    pub fn warnings(&self) -> Vec<String> {
        self.warnings
            .iter()
            .map(|note| match note {
                Note::Spec(warning) => crate::words::math::spec_warning(warning),
                Note::Antipodal => crate::words::tr().warn_antipodal.to_owned(),
            })
            .collect()
    }

    /// Why the written matrix is no rotation.
    #[must_use]
    pub fn problem(&self) -> Option<&SpecError> {
        self.problem.as_ref()
    }

    /// The matrix as written when the spec is a matrix (rotation or not),
    /// else the rotation's matrix: what the matrix lesson draws.
    #[must_use]
    pub fn written_matrix(&self) -> DMat3 {
        match self.spec {
            RotationSpec::Matrix(m) => DMat3::from_cols_array(&m).transpose(),
            _ => self.rotation.matrix(),
        }
    }
}

impl Serialize for CurrentRotation {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.spec.to_string())
    }
}

impl<'de> Deserialize<'de> for CurrentRotation {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let text = String::deserialize(d)?;
        let spec: RotationSpec = text.parse().map_err(serde::de::Error::custom)?;
        Self::from_spec(spec).map_err(serde::de::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(text: &str) -> RotationSpec {
        text.parse().expect(text)
    }

    #[test]
    fn a_bad_spec_changes_nothing() {
        let mut current = CurrentRotation::from_spec(spec("axis:0,0,1,90")).expect("valid");
        let before = current.clone();
        assert!(current.set(spec("quat:0,0,0,0")).is_err());
        assert_eq!(current, before);
    }

    #[test]
    fn a_matrix_that_is_no_rotation_is_kept_and_explained() {
        let mut current = CurrentRotation::from_spec(spec("axis:0,0,1,90")).expect("valid");
        current.set(spec("matrix:2,0,0,0,1,0,0,0,1")).expect("kept");
        assert!(current.problem().is_some());
        assert_eq!(current.written_matrix().x_axis.x, 2.0);
        assert!((current.rotation().axis_angle().angle_rad.to_degrees() - 90.0).abs() < 1e-12);
    }

    #[test]
    fn negative_quaternion_is_the_same_rotation_with_a_note() {
        let current = CurrentRotation::from_spec(spec("quat:-1,0,0,0")).expect("valid");
        assert_eq!(current.rotation(), &Rotation::IDENTITY);
        assert_eq!(current.warnings().len(), 1);
    }

    #[test]
    fn serde_writes_the_spec_text() {
        let current = CurrentRotation::from_spec(spec("euler:ZYX:30,20,10")).expect("valid");
        let json = serde_json::to_string(&current).expect("serialises");
        assert_eq!(json, "\"euler:ZYX:30,20,10\"");
        let back: CurrentRotation = serde_json::from_str(&json).expect("parses");
        assert_eq!(back, current);
    }
}
