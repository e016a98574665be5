//! The values link keys take that more than one key shares: a flag, a
//! vector, a rotation spec kept as its text. The frame's keys and the
//! lessons' own use them alike, so a lesson needs nothing of the grammar.

use crate::words::{fill, tr};

/// `0` or `1`.
///
/// # Errors
/// Anything else, named in the message.
pub fn flag(value: &str) -> Result<bool, String> {
    match value {
        "0" => Ok(false),
        "1" => Ok(true),
        _ => Err(fill(tr().link_one_of, &[value, "0, 1"])),
    }
}

/// Three finite numbers `x,y,z`, for the link keys of points and directions.
///
/// # Errors
/// Anything else, named in the message.
pub fn vector_key(value: &str) -> Result<[f64; 3], String> {
    let numbers: Option<Vec<f64>> = value
        .split(',')
        .map(|p| p.trim().parse::<f64>().ok().filter(|x| x.is_finite()))
        .collect();
    match numbers.as_deref() {
        Some(&[x, y, z]) => Ok([x, y, z]),
        _ => Err(fill(tr().link_vector, &[value])),
    }
}

/// A rotation spec is stored as its text (`axis:1,0,0,90`).
pub mod spec_text {
    use gimbal_math::spec::RotationSpec;
    use serde::{Deserialize, Deserializer, Serializer};

    /// The spec's text.
    pub fn serialize<S: Serializer>(spec: &RotationSpec, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&spec.to_string())
    }

    /// A spec from its text.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<RotationSpec, D::Error> {
        let text = String::deserialize(d)?;
        text.parse().map_err(serde::de::Error::custom)
    }
}
