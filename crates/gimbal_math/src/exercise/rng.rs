//! The exercises' random numbers: SplitMix64 (Steele, Lea & Flood, "Fast
//! splittable pseudorandom number generators", OOPSLA 2014), named and
//! fixed so that a seed draws the same exercise on every platform. It uses
//! integer arithmetic only, so the wasm build and a native one agree bit
//! for bit; the OS's randomness is never asked.

/// SplitMix64: a 64-bit state advanced by the golden-ratio constant and
/// mixed by two multiply–xorshift rounds.
///
/// ```
/// # use gimbal_math::exercise::SplitMix64;
/// // The reference implementation's first output for seed 0.
/// assert_eq!(SplitMix64::new(0).next_u64(), 0xE220_A839_7B1D_CDAF);
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// The generator started at `seed`.
    #[inline]
    #[must_use]
    pub const fn new(seed: u64) -> Self {
        Self { state: seed }
    }

    /// The next 64 random bits.
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A number in `0..n` (`n > 0`), by Lemire's multiply-and-shift: the
    /// high 64 bits of `next · n`, without a division.
    #[inline]
    pub fn below(&mut self, n: usize) -> usize {
        debug_assert!(n > 0, "below(0) has no value to draw");
        let wide = u128::from(self.next_u64()) * n as u128;
        // The high half is below `n`, so it fits a usize.
        usize::try_from(wide >> 64).unwrap_or(0)
    }

    /// One of `items` (not empty), each as likely.
    #[inline]
    pub fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }

    /// A whole number in `low..=high`.
    #[inline]
    pub fn int(&mut self, low: i32, high: i32) -> i32 {
        let span = usize::try_from(high - low).unwrap_or(0) + 1;
        low + i32::try_from(self.below(span)).unwrap_or(0)
    }

    /// `true` or `false`, each as likely.
    #[inline]
    pub fn coin(&mut self) -> bool {
        self.next_u64() >> 63 == 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_the_reference_sequence() {
        let mut rng = SplitMix64::new(0);
        let first: Vec<u64> = (0..3).map(|_| rng.next_u64()).collect();
        assert_eq!(
            first,
            [
                0xE220_A839_7B1D_CDAF,
                0x6E78_9E6A_A1B9_65F4,
                0x06C4_5D18_8009_454F
            ]
        );
    }

    #[test]
    fn draws_stay_in_range_and_reach_every_value() {
        let mut rng = SplitMix64::new(7);
        let mut seen = [false; 5];
        for _ in 0..500 {
            let v = rng.int(-2, 2);
            assert!((-2..=2).contains(&v));
            seen[usize::try_from(v + 2).unwrap_or(0)] = true;
        }
        assert!(seen.iter().all(|s| *s), "{seen:?}");
    }
}
