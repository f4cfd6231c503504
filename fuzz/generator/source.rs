//! Where the random choices come from: libFuzzer's bytes or a seeded PRNG.

/// Where the random choices come from.
pub trait Source {
    /// The next byte; 0 once exhausted.
    fn byte(&mut self) -> u8;
    /// Whether the source is exhausted (a fuzz input has a length).
    fn done(&self) -> bool;

    fn below(&mut self, n: usize) -> usize {
        let x = u32::from_le_bytes([self.byte(), self.byte(), self.byte(), self.byte()]);
        x as usize % n.max(1)
    }
    fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[self.below(xs.len())]
    }
    fn chance(&mut self, percent: u8) -> bool {
        self.byte() % 100 < percent
    }
}

/// A fuzz input.
pub struct Bytes<'a> {
    data: &'a [u8],
    at: usize,
}

impl<'a> Bytes<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        Bytes { data, at: 0 }
    }
}

impl Source for Bytes<'_> {
    fn byte(&mut self) -> u8 {
        let b = self.data.get(self.at).copied().unwrap_or(0);
        self.at += 1;
        b
    }
    fn done(&self) -> bool {
        self.at >= self.data.len()
    }
}

/// SplitMix64: a seeded, endless source for the deterministic test.
pub struct Prng {
    state: u64,
    left: usize,
}

impl Prng {
    /// `len` bytes from `seed`.
    pub fn new(seed: u64, len: usize) -> Self {
        Prng {
            state: seed,
            left: len,
        }
    }
}

impl Source for Prng {
    fn byte(&mut self) -> u8 {
        self.left = self.left.saturating_sub(1);
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        (z ^ (z >> 31)) as u8
    }
    fn done(&self) -> bool {
        self.left == 0
    }
}
