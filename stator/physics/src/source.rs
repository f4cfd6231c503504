//! The two-phase inverter: phase 1 switches on the carrier phase θ, phase 2
//! on θ + Δ (Δ the commanded phase shift, which sets the modes' phase φm near
//! resonance).
use crate::complex::C64;
use crate::params::Waveform;
use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};

/// Inverter commands, common to both formulations.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Drive {
    /// Switching frequency f_s, Hz (θ̇ = 2π f_s).
    pub f_s: f64,
    /// DC-link voltage V_dc, V: the square wave is ±V_dc/2.
    pub v_dc: f64,
    /// Phase shift Δ of phase 2's carrier ahead of phase 1's (phase 2 switches at θ + Δ), rad.
    pub phase_shift: f64,
    /// Phase 2's amplitude relative to phase 1's: its half bridge on a DC
    /// link of its own, V_ratio2 · V_dc (1: both alike).
    pub v_ratio2: f64,
}

impl Drive {
    pub fn omega(&self) -> f64 {
        TAU * self.f_s
    }
    /// The DC-link voltage of phase p's half bridge (0 or 1), V.
    pub fn v_dc_of(&self, p: usize) -> f64 {
        if p == 0 {
            self.v_dc
        } else {
            self.v_dc * self.v_ratio2
        }
    }
    /// Carrier phase of phase p (0 or 1).
    pub fn phase_of(&self, theta: f64, p: usize) -> f64 {
        if p == 0 {
            theta
        } else {
            theta + self.phase_shift
        }
    }
}

/// Amplitude of the square wave's fundamental, (4/π)(V_dc/2).
pub fn fundamental_amplitude(v_dc: f64) -> f64 {
    2.0 * v_dc / PI
}

/// Instantaneous source voltage of phase p at carrier phase θ, V.
/// The square wave is +V_dc/2 for θ_p mod 2π in [0, π), −V_dc/2 otherwise
/// (phase 2: V_ratio2 · V_dc, [`Drive::v_dc_of`]).
pub fn voltage(w: Waveform, drive: &Drive, theta: f64, p: usize) -> f64 {
    let th = drive.phase_of(theta, p);
    match w {
        Waveform::Square => {
            if th.rem_euclid(TAU) < PI {
                0.5 * drive.v_dc_of(p)
            } else {
                -0.5 * drive.v_dc_of(p)
            }
        }
        Waveform::Fundamental => fundamental_amplitude(drive.v_dc_of(p)) * th.sin(),
    }
}

/// ∂v_s/∂θ: exact for the fundamental; 0 for the square wave (its derivative
/// is zero between switching instants, a Dirac impulse at them, which a
/// solver must treat as an event, not through the Jacobian).
pub fn dvoltage_dtheta(w: Waveform, drive: &Drive, theta: f64, p: usize) -> f64 {
    match w {
        Waveform::Square => 0.0,
        Waveform::Fundamental => {
            fundamental_amplitude(drive.v_dc_of(p)) * drive.phase_of(theta, p).cos()
        }
    }
}

/// Phasor of phase p's source relative to the carrier (v = Im{V e^{jθ}}):
/// the fundamental, for either waveform.
pub fn phasor(drive: &Drive, p: usize) -> C64 {
    let delta = if p == 0 { 0.0 } else { drive.phase_shift };
    C64::polar(fundamental_amplitude(drive.v_dc_of(p)), delta)
}

/// Carrier phase of the next switching instant after θ (a multiple of π
/// for phase p's own carrier), for event location with the square wave.
pub fn next_switch(drive: &Drive, theta: f64, p: usize) -> f64 {
    let offset = drive.phase_of(theta, p) - theta;
    let th = theta + offset;
    ((th / PI).floor() + 1.0) * PI - offset
}
