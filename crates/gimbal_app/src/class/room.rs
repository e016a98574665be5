//! A class's room: six characters a teacher reads out and a student types
//! or scans, from an alphabet without the look-alikes `0 O 1 I`.

/// The characters of a room code: no `0`/`O`, no `1`/`I`.
pub const ROOM_ALPHABET: &str = "ABCDEFGHJKLMNPQRSTUVWXYZ23456789";
/// How long a room code is.
pub const ROOM_LEN: usize = 6;

/// A room code, such as `K7Q2XZ`: always [`ROOM_LEN`] characters of
/// [`ROOM_ALPHABET`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct RoomCode([u8; ROOM_LEN]);

/// Why a text is not a room code.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RoomError {
    /// Not six characters long (how many it has).
    Length(usize),
    /// A character that is not in [`ROOM_ALPHABET`].
    Character(char),
}

impl std::fmt::Display for RoomError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Length(n) => write!(f, "a room code has {ROOM_LEN} characters, not {n}"),
            Self::Character(c) => write!(
                f,
                "`{c}` is not in a room code: it takes the letters and digits {ROOM_ALPHABET}"
            ),
        }
    }
}

impl RoomCode {
    /// The room `text` names; lower case is read as upper case, since a
    /// student types what the projector shows.
    ///
    /// # Errors
    /// A text of another length, or with a character not in the alphabet.
    pub fn parse(text: &str) -> Result<Self, RoomError> {
        let count = text.chars().count();
        if count != ROOM_LEN {
            return Err(RoomError::Length(count));
        }
        let mut code = [0; ROOM_LEN];
        for (slot, c) in code.iter_mut().zip(text.chars()) {
            let upper = c.to_ascii_uppercase();
            if !upper.is_ascii() || !ROOM_ALPHABET.contains(upper) {
                return Err(RoomError::Character(c));
            }
            *slot = upper as u8;
        }
        Ok(Self(code))
    }

    /// The room drawn from `random`: each character from 5 of its bits
    /// (the alphabet has 32), so that every code is equally likely.
    #[must_use]
    pub fn from_bits(random: u64) -> Self {
        let alphabet = ROOM_ALPHABET.as_bytes();
        let mut code = [0; ROOM_LEN];
        for (i, slot) in code.iter_mut().enumerate() {
            *slot = alphabet[((random >> (5 * i)) & 31) as usize];
        }
        Self(code)
    }

    /// The code as text.
    #[must_use]
    pub fn as_str(&self) -> &str {
        // Only ASCII letters and digits are ever stored.
        std::str::from_utf8(&self.0).unwrap_or_default()
    }
}

impl std::fmt::Display for RoomCode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// 64 bits of the page's or the system's randomness, for room codes and
/// client ids (nothing cryptographic rests on them: the broker's ACL and
/// the teacher's password guard the room).
#[must_use]
pub fn random_bits() -> u64 {
    #[cfg(target_arch = "wasm32")]
    {
        let half = || (js_sys::Math::random() * 4_294_967_296.0) as u64;
        (half() << 32) | half()
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        use std::hash::{BuildHasher as _, Hasher as _};
        // A fresh RandomState is seeded from the system's randomness.
        let mut hasher = std::collections::hash_map::RandomState::new().build_hasher();
        hasher.write_u128(
            std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map_or(0, |d| d.as_nanos()),
        );
        hasher.finish()
    }
}

/// A client id for the broker: `prefix` and 12 characters of the room
/// alphabet (MQTT 3.1.1 promises 23 characters to every client id).
#[must_use]
pub fn client_id(prefix: char, random: u64) -> String {
    let alphabet = ROOM_ALPHABET.as_bytes();
    std::iter::once(prefix)
        .chain((0..12).map(|i| char::from(alphabet[((random >> (5 * i)) & 31) as usize])))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_read_back_and_take_lower_case() {
        let code = RoomCode::parse("k7q2xz").expect("a code");
        assert_eq!(code.as_str(), "K7Q2XZ");
        assert_eq!(RoomCode::parse(code.as_str()), Ok(code));
    }

    #[test]
    fn look_alikes_and_wrong_lengths_are_refused() {
        assert_eq!(RoomCode::parse("K7Q2X0"), Err(RoomError::Character('0')));
        assert_eq!(RoomCode::parse("K7Q2XI"), Err(RoomError::Character('I')));
        assert_eq!(RoomCode::parse("K7Q2XÄ"), Err(RoomError::Character('Ä')));
        assert_eq!(RoomCode::parse("K7Q2X"), Err(RoomError::Length(5)));
        assert_eq!(RoomCode::parse(""), Err(RoomError::Length(0)));
    }

    #[test]
    fn drawn_codes_are_codes() {
        for bits in [0, u64::MAX, 0x1234_5678_9abc_def0, random_bits()] {
            let code = RoomCode::from_bits(bits);
            assert_eq!(RoomCode::parse(code.as_str()), Ok(code));
        }
        assert_eq!(RoomCode::from_bits(0).as_str(), "AAAAAA");
    }

    #[test]
    fn client_ids_fit_mqtt_3_1_1() {
        let id = client_id('s', random_bits());
        assert_eq!(id.len(), 13);
        assert!(id.starts_with('s'));
        assert!(id.chars().all(|c| c.is_ascii_alphanumeric()));
    }
}
