//! One formulation's states within a model's union state vector: a model
//! whose FMU state holds the states of several formulations (USMStator's
//! and USMDrive's instantaneous and envelope states side by side) hands
//! its physics the chosen formulation's vector in the physics' own order.
//! The maps are declared in build.rs as ordered lists of state names
//! (`fmi2_codegen::Build::state_map`) and generated as `StateMap`
//! constants, with the selector's `state_map()` onto them.
#![forbid(unsafe_code)]

/// The index in the FMU's state vector of each entry of a physics state
/// vector of length `N`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StateMap<const N: usize>(pub [usize; N]);

impl<const N: usize> StateMap<N> {
    /// The FMU-state indices, in the physics' order.
    pub const fn indices(&self) -> &[usize; N] {
        &self.0
    }

    /// The physics' state vector read out of the FMU's `x`.
    #[inline]
    pub fn gather(&self, x: &[f64]) -> [f64; N] {
        self.0.map(|i| x[i])
    }

    /// The physics' state vector `y` written into the FMU's `x` (the other
    /// entries of `x` unchanged).
    #[inline]
    pub fn scatter(&self, x: &mut [f64], y: &[f64; N]) {
        for (&i, v) in self.0.iter().zip(y) {
            x[i] = *v;
        }
    }

    /// The FMU-order vector of length `M` holding `y` at the mapped entries
    /// and 0 elsewhere (a physics derivative as the FMU's: the other
    /// formulation's states do not move).
    #[inline]
    pub fn spread<const M: usize>(&self, y: &[f64; N]) -> [f64; M] {
        let mut x = [0.0; M];
        self.scatter(&mut x, y);
        x
    }
}

#[cfg(test)]
mod tests {
    use super::StateMap;

    #[test]
    fn gather_inverts_scatter_and_spread_zeroes_the_rest() {
        let map = StateMap([3, 0, 2]);
        let mut x = [10.0, 11.0, 12.0, 13.0, 14.0];
        assert_eq!(map.gather(&x), [13.0, 10.0, 12.0]);
        map.scatter(&mut x, &[1.0, 2.0, 3.0]);
        assert_eq!(x, [2.0, 11.0, 3.0, 1.0, 14.0]);
        assert_eq!(map.gather(&x), [1.0, 2.0, 3.0]);
        assert_eq!(map.spread::<5>(&[1.0, 2.0, 3.0]), [2.0, 0.0, 3.0, 1.0, 0.0]);
    }
}
