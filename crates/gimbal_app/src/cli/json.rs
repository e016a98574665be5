//! JSON building blocks shared by the subcommands.

use glam::{DMat3, DMat4, DQuat, DVec3};
use serde_json::{Value, json};

/// `[w, x, y, z]`: scalar first, as the text format writes quaternions.
pub fn quat(q: DQuat) -> Value {
    json!([q.w, q.x, q.y, q.z])
}

/// `[x, y, z]`.
pub fn vec3(v: DVec3) -> Value {
    json!([v.x, v.y, v.z])
}

/// Rows, as on a slide.
pub fn mat3(m: &DMat3) -> Value {
    json!([0, 1, 2].map(|r| m.row(r).to_array()))
}

/// Rows, as on a slide.
pub fn mat4(m: &DMat4) -> Value {
    json!([0, 1, 2, 3].map(|r| m.row(r).to_array()))
}

/// `value` with every `-0.0` written as `0.0`: the sign of a zero means
/// nothing here and only puzzles a reader.
pub fn without_negative_zeros(value: Value) -> Value {
    match value {
        Value::Number(n)
            if n.as_f64() == Some(0.0) && n.as_f64().is_some_and(f64::is_sign_negative) =>
        {
            json!(0.0)
        }
        Value::Array(items) => {
            Value::Array(items.into_iter().map(without_negative_zeros).collect())
        }
        Value::Object(map) => Value::Object(
            map.into_iter()
                .map(|(k, v)| (k, without_negative_zeros(v)))
                .collect(),
        ),
        other => other,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn negative_zeros_lose_their_sign_everywhere() {
        let v = without_negative_zeros(json!({"a": [-0.0, 1.0], "b": {"c": -0.0}, "d": -2.0}));
        assert_eq!(v.to_string(), r#"{"a":[0.0,1.0],"b":{"c":0.0},"d":-2.0}"#);
    }
}
