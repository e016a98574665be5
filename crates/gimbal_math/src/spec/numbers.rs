//! The pieces every spec is made of: `kind:` and comma-separated numbers,
//! read with exact error positions and written back so that they read the same.

use super::SpecError;

/// The rotation kinds, for messages.
pub(super) const ROTATION_KINDS: &str = "quat, matrix, axis, rotvec or euler";

/// Numbers that parsed, but make no rotation of `kind`, because of `problem`.
pub(super) fn no_rotation(kind: &'static str, problem: super::RotationProblem) -> SpecError {
    SpecError::NoRotation { kind, problem }
}

/// Splits `kind:body`, naming the problem when there is no colon.
pub(super) fn split_kind(text: &str) -> Result<(String, &str), SpecError> {
    let text = text.trim();
    if text.is_empty() {
        return Err(SpecError::Empty);
    }
    let (kind, body) = text
        .split_once(':')
        .ok_or_else(|| SpecError::MissingColon {
            text: text.to_owned(),
        })?;
    Ok((kind.trim().to_ascii_lowercase(), body))
}

/// Exactly `N` comma-separated finite numbers, named in errors by `what`.
pub(super) fn numbers<const N: usize>(
    kind: &str,
    body: &str,
    what: &'static str,
) -> Result<[f64; N], SpecError> {
    let parts: Vec<&str> = body.split(',').map(str::trim).collect();
    let got = if parts == [""] { 0 } else { parts.len() };
    if got != N {
        return Err(SpecError::Count {
            kind: kind.to_owned(),
            expected: N,
            got,
            what,
        });
    }
    let mut values = [0.0; N];
    for (i, (value, part)) in values.iter_mut().zip(&parts).enumerate() {
        let (kind, position, of) = (kind.to_owned(), i + 1, N);
        if part.is_empty() {
            return Err(SpecError::MissingNumber { kind, position, of });
        }
        let text = (*part).to_owned();
        let parsed: f64 = part.parse().map_err(|_| SpecError::NotANumber {
            kind: kind.clone(),
            position,
            of,
            text: text.clone(),
        })?;
        if !parsed.is_finite() {
            return Err(SpecError::NotFinite {
                kind,
                position,
                of,
                text,
            });
        }
        *value = parsed;
    }
    Ok(values)
}

/// Shortest text that reads back as the same `f64`.
pub(crate) fn number(value: f64) -> String {
    let plain = value.to_string();
    if plain.len() > 18 {
        format!("{value:e}")
    } else {
        plain
    }
}

pub(crate) fn list(values: &[f64]) -> String {
    values
        .iter()
        .map(|&v| number(v))
        .collect::<Vec<_>>()
        .join(",")
}
