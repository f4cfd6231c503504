//! One Co-Simulation step of the stator by exact propagation ([`exact`])
//! with the inputs held: the stator is linear and time-invariant between
//! switching instants, so a step is a product of matrix exponentials, and
//! the energy ledger over it is exact too ([`ledger`]). The transitions and
//! the ledger's forms are cached ([`Transitions`]) while ω, the interval,
//! the contact's gain (envelope) and the phase's parameters stay the same:
//! a run of equal steps computes each exponential once.
use usm_memo::{cached, cached_lru, cached_ref, Slot};

use crate::complex::C64;
use crate::exact::{self, Mat, NE, NI};
use crate::params::{PhaseParams, StatorParams, Waveform};
use crate::{envelope, instantaneous as inst, ledger, source};

/// What a cached transition matrix was computed for.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Key {
    omega: f64,
    tau: f64,
    /// Envelope: the contact's force gain g (0 for the instantaneous formulation).
    load: (f64, f64),
    phase: PhaseParams,
}

/// One cached transition matrix.
type MatSlot<const N: usize> = Slot<Key, Mat<N>>;
/// The energy ledger's form matrices cached beside it ([`ledger::inst_forms`]).
type Forms = Slot<Key, [Mat<NI>; 5]>;

/// Transitions cached per envelope phase ([`cached_lru`]): coupled under a
/// Jacobi schedule, the envelope's steady state settles into a short cycle
/// in the last bits of |W| (periods of 2 and 3 steps seen), so the contact's
/// gain g cycles through a few values; one slot would recompute the
/// exponential on every step.
pub const ENVELOPE_SLOTS: usize = 4;

/// The cached transitions: derived data, rebuilt bit for bit on a miss
/// (a model holds them where they never make two FMU states differ).
#[derive(Debug, Clone, Default)]
pub struct Transitions {
    /// Per phase (their parameters may differ): the fundamental source
    /// over the step.
    sine: [MatSlot<NI>; 2],
    sine_forms: [Forms; 2],
    /// Per phase, square wave: the whole step without a switching, and a
    /// whole half period.
    full: [MatSlot<NI>; 2],
    half: [MatSlot<NI>; 2],
    full_forms: [Forms; 2],
    half_forms: [Forms; 2],
    /// Envelope, per phase (the contact's gain differs between the modes),
    /// the latest [`ENVELOPE_SLOTS`] gains each ([`cached_lru`]).
    envelope: [[MatSlot<NE>; ENVELOPE_SLOTS]; 2],
}

/// Adds one interval's energies to the running integrals.
fn add(total: &mut ledger::Energies, step: ledger::Energies) {
    for (t, e) in total.iter_mut().zip(step) {
        *t += e;
    }
}

impl Transitions {
    /// The instantaneous formulation over h from state `x` ([`inst`]'s
    /// order), its energies added to `energy`: each phase on its own (the
    /// phases are independent blocks), split at the square wave's switching
    /// instants, θ advanced exactly.
    pub fn instantaneous(
        &mut self,
        p: &StatorParams,
        inputs: &inst::Inputs,
        x: &mut [f64; inst::N],
        energy: &mut ledger::Energies,
        h: f64,
    ) {
        let d = inputs.drive;
        let (omega, theta0) = (d.omega(), x[inst::THETA]);
        for q in 0..2 {
            let ph = p.phase[q];
            let mut s = [0, 1, 2, 3].map(|k| x[4 * q + k]);
            let (th, f_d) = (d.phase_of(theta0, q), inputs.f_d[q]);
            match p.waveform {
                Waveform::Square => {
                    let v_half = 0.5 * d.v_dc_of(q);
                    let mut prop = self.square_transition(q, &ph, h, omega, energy);
                    exact::square_phase_step(&mut s, f_d, (th, omega, h), v_half, &mut prop);
                }
                Waveform::Fundamental => {
                    let key = key(omega, h, (0.0, 0.0), ph);
                    let phi = cached(&mut self.sine[q], key, || {
                        exact::inst_transition(&ph, omega, h)
                    });
                    let v_hat = source::fundamental_amplitude(d.v_dc_of(q));
                    let z0 = exact::sine_state(&s, f_d, v_hat, th);
                    let w = cached_ref(&mut self.sine_forms[q], key, || {
                        ledger::inst_forms(&ph, omega, h)
                    });
                    add(energy, ledger::inst_energies_from_forms(w, &z0));
                    exact::sine_phase_step(&mut s, f_d, v_hat, th, &phi);
                }
            }
            x[4 * q..4 * q + 4].copy_from_slice(&s);
        }
        x[inst::THETA] = theta0 + omega * h;
    }

    /// Phase q's propagation over one piece of a square-wave step: the whole
    /// step h or a whole half period from the caches, any other piece (the
    /// first and last of a step) by the series, its energies added.
    fn square_transition<'a>(
        &'a mut self,
        q: usize,
        ph: &'a PhaseParams,
        h: f64,
        omega: f64,
        energy: &'a mut ledger::Energies,
    ) -> impl FnMut(f64, bool, &[f64; NI]) -> [f64; NI] + 'a {
        let half_period = std::f64::consts::PI / omega;
        move |tau: f64, reuse: bool, z: &[f64; NI]| {
            let (slot, forms) = match reuse {
                true if tau == h => (&mut self.full[q], &mut self.full_forms[q]),
                true if tau == half_period => (&mut self.half[q], &mut self.half_forms[q]),
                _ => {
                    let (e, z1) = ledger::inst_energies_series(ph, tau, z);
                    add(energy, e);
                    return z1;
                }
            };
            let key = key(0.0, tau, (0.0, 0.0), *ph);
            let w = cached_ref(forms, key, || ledger::inst_forms(ph, 0.0, tau));
            add(energy, ledger::inst_energies_from_forms(w, z));
            let make = || exact::inst_transition(ph, 0.0, tau);
            exact::apply(&cached(slot, key, make), z)
        }
    }

    /// The envelope formulation over h from state `x` ([`envelope`]'s
    /// order), its energies added to `energy`: the contact's coefficients
    /// held, their force turning with each mode ([`exact::envelope_force`]).
    pub fn envelope(
        &mut self,
        p: &StatorParams,
        inputs: &envelope::Inputs,
        x: &mut [f64; envelope::N],
        energy: &mut ledger::Energies,
        h: f64,
    ) {
        let omega = inputs.drive.omega();
        let w0 = envelope::w_phasors(x);
        for q in 0..2 {
            let ph = p.phase[q];
            let coeff = C64::new(inputs.coeffs.f_sin[q], inputs.coeffs.f_cos[q]);
            let (g, f_held) = exact::envelope_force(coeff, w0[q]);
            let phi = cached_lru(
                &mut self.envelope[q],
                key(omega, h, (g.re, g.im), ph),
                || exact::env_transition(&ph, omega, g, h),
            );
            let mut z = [0, 1, 2, 3].map(|k| x[4 * q + k]);
            let v_s = source::phasor(&inputs.drive, q);
            let e = ledger::env_energies_modal(&ph, omega, g, &z, (v_s, f_held), h).unwrap_or_else(
                || {
                    let z0 = [z[0], z[1], z[2], z[3], v_s.re, v_s.im, f_held.re, f_held.im];
                    let m = exact::env_matrix(&ph, omega, g);
                    ledger::env_energies(&ph, omega, g, &m, &ledger::env_gram(&m, h, &z0))
                },
            );
            add(energy, e);
            exact::envelope_phase_step(&mut z, v_s, f_held, &phi);
            x[4 * q..4 * q + 4].copy_from_slice(&z);
        }
        x[envelope::THETA] += omega * h;
    }
}

fn key(omega: f64, tau: f64, load: (f64, f64), phase: PhaseParams) -> Key {
    Key {
        omega,
        tau,
        load,
        phase,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::source::Drive;

    /// A cached transition gives the step a fresh one gives, bit for bit
    /// (the caches are derived data), for every waveform and formulation;
    /// and a step moves the state.
    #[test]
    fn a_cached_step_is_a_fresh_step() {
        let drive = Drive {
            f_s: 43e3,
            v_dc: 100.0,
            phase_shift: 1.4,
            v_ratio2: 1.0,
        };
        let x0 = [0.1, 20.0, 1e-7, 0.05, -0.1, 10.0, 2e-7, -0.02, 0.4];
        let h = 3.3e-5;
        for waveform in [Waveform::Square, Waveform::Fundamental] {
            let p = StatorParams::default().with_waveform(waveform);
            let inputs = inst::Inputs {
                drive,
                f_d: [-10.0, 5.0],
            };
            let step = |t: &mut Transitions, x: &mut [f64; 9], e: &mut ledger::Energies| {
                t.instantaneous(&p, &inputs, x, e, h)
            };
            let (mut warm, mut x, mut e) = (Transitions::default(), x0, [0.0; 7]);
            step(&mut warm, &mut x, &mut e);
            let (mut x_warm, mut e_warm) = (x, e);
            let (mut x_cold, mut e_cold) = (x, e);
            step(&mut warm, &mut x_warm, &mut e_warm);
            step(&mut Transitions::default(), &mut x_cold, &mut e_cold);
            assert_eq!((x_warm, e_warm), (x_cold, e_cold), "{waveform:?}");
            assert!(x != x0 && e[0] != 0.0);
        }
        let p = StatorParams::default();
        let inputs = envelope::Inputs {
            drive,
            coeffs: envelope::Coefficients {
                f_sin: [-30.0, -20.0],
                f_cos: [-5.0, -4.0],
            },
        };
        let (mut warm, mut x, mut e) = (Transitions::default(), x0, [0.0; 7]);
        warm.envelope(&p, &inputs, &mut x, &mut e, h);
        let (mut x_cold, mut e_cold) = (x, e);
        warm.envelope(&p, &inputs, &mut x, &mut e, h);
        Transitions::default().envelope(&p, &inputs, &mut x_cold, &mut e_cold, h);
        assert_eq!((x, e), (x_cold, e_cold));
    }
}
