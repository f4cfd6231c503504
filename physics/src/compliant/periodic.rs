//! The compliant layer under a non-ideal sinusoidal excitation.
use super::{CompliantAveraged, Layer};
use crate::excitation::Sinusoidal;
use crate::params::ContactParams;
use crate::PhysicsError;

/// Passage starts per half period of the default average.
pub const DEFAULT_PASSAGES: usize = 24;

pub fn period_average(
    _p: &ContactParams,
    _layer: &Layer,
    _exc: &Sinusoidal,
    _w_r: f64,
    _omega_r: f64,
    _passages: usize,
) -> Result<CompliantAveraged, PhysicsError> {
    Err(PhysicsError::OutOfRange("non-ideal", 0.0))
}
