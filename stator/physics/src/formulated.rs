//! The stator in either formulation at one point: its state vector (in
//! [`instantaneous`](crate::instantaneous)'s or [`envelope`]'s order) with that formulation's
//! inputs, so that an FMU which lets its user choose the formulation
//! (USMStator's `formulation` parameter) asks each physics question once
//! instead of matching over the formulation for every one: the outputs
//! ([`outputs`]), the stored energy E, the longest step of the exact
//! propagation ([`exact`]), the Jacobian and the exact input rates, its
//! eigenvalues ([`stability`]) and one Co-Simulation step ([`Transitions`]).
use crate::ledger::{self, Energies};
use crate::outputs::{self, Outputs};
use crate::params::{StatorParams, Waveform};
use crate::propagate::Transitions;
use crate::{envelope, exact, instantaneous as inst, stability, switching};

/// One formulation's state vector and inputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Formulated {
    /// Formulation 1, every carrier period resolved: per phase i, u_C, w,
    /// ẇ, then θ; the square wave's levels (±1 per phase, discrete states).
    Instantaneous {
        x: [f64; inst::N],
        inputs: inst::Inputs,
        level: [f64; 2],
    },
    /// Formulation 2, the phasors relative to the carrier: per phase Q_s,
    /// Q_c, W_s, W_c, then θ.
    Envelope {
        x: [f64; envelope::N],
        inputs: envelope::Inputs,
    },
}

impl Formulated {
    /// The state vector, in the formulation's order.
    pub fn x(&self) -> &[f64; 9] {
        match self {
            Formulated::Instantaneous { x, .. } | Formulated::Envelope { x, .. } => x,
        }
    }

    /// Whether the square wave switches: the instantaneous formulation of
    /// the square waveform (the fundamental and the envelope have no
    /// discrete levels).
    pub fn switches(&self, p: &StatorParams) -> bool {
        matches!(self, Formulated::Instantaneous { .. }) && p.waveform == Waveform::Square
    }

    /// The switching instants of either phase after time `t` (θ = the last
    /// state) and before `t_end`, in increasing order
    /// ([`switching::instants`]); none where it does not switch.
    pub fn switching_instants(&self, p: &StatorParams, t: f64, t_end: f64) -> Vec<f64> {
        match self {
            Formulated::Instantaneous { x, inputs, .. } if self.switches(p) => {
                switching::instants(&inputs.drive, x[8], t, t_end)
            }
            _ => Vec::new(),
        }
    }

    /// The next switching instant of either phase after time `t`
    /// ([`switching::next_instant`]); None where it does not switch.
    pub fn next_switching(&self, p: &StatorParams, t: f64) -> Option<f64> {
        match self {
            Formulated::Instantaneous { x, inputs, .. } if self.switches(p) => {
                Some(switching::next_instant(&inputs.drive, x[8], t))
            }
            _ => None,
        }
    }

    /// Every output ([`outputs::instantaneous`], [`outputs::envelope`]).
    pub fn outputs(&self, p: &StatorParams) -> Outputs {
        match self {
            Formulated::Instantaneous { x, inputs, level } => {
                outputs::instantaneous(p, x, inputs, *level)
            }
            Formulated::Envelope { x, inputs } => outputs::envelope(p, x, inputs),
        }
    }

    /// The stored energy E of both phases (the E output without the rest
    /// of [`Self::outputs`]).
    pub fn stored_energy(&self, p: &StatorParams) -> f64 {
        match self {
            Formulated::Instantaneous { x, .. } => inst::stored_energy(p, x).iter().sum(),
            Formulated::Envelope { x, inputs } => {
                envelope::stored_energy(p, x, inputs).iter().sum()
            }
        }
    }

    /// The longest step whose exponentials stay within
    /// [`exact::MAX_EXPONENT_NORM`] ([`exact::inst_max_step_of`];
    /// [`exact::env_max_step`], where the contact's gain counts).
    pub fn max_exponent_step(&self, p: &StatorParams) -> f64 {
        match self {
            Formulated::Instantaneous { inputs, .. } => {
                exact::inst_max_step_of(p, inputs.drive.omega())
            }
            Formulated::Envelope { x, inputs } => {
                exact::env_max_step(&p.phase, inputs.drive.omega(), &inputs.coeffs, x)
            }
        }
    }

    /// The eigenvalues (re, im) of the exact Jacobian ∂f/∂x ([`stability`]).
    pub fn eigenvalues(&self, p: &StatorParams) -> Vec<(f64, f64)> {
        match self {
            Formulated::Instantaneous { .. } => stability::instantaneous(p),
            Formulated::Envelope { x, inputs } => stability::envelope(p, x, inputs),
        }
    }

    /// The exact Jacobian ∂f/∂x ([`inst::jacobian`], [`envelope::jacobian`],
    /// the contact's coefficients held).
    pub fn jacobian(&self, p: &StatorParams) -> [[f64; 9]; 9] {
        match self {
            Formulated::Instantaneous { x, inputs, .. } => inst::jacobian(p, x, inputs),
            Formulated::Envelope { x, inputs } => envelope::jacobian(p, x, inputs),
        }
    }

    /// The exact ∂f/∂f_s and ∂f/∂Δ ([`envelope::frequency_and_shift_rates`],
    /// [`inst::shift_rate`]); None for the instantaneous f_s, which enters
    /// θ̇ = 2π f_s only (affinely: one difference is its column).
    pub fn frequency_and_shift_rates(&self, p: &StatorParams) -> (Option<[f64; 9]>, [f64; 9]) {
        match self {
            Formulated::Instantaneous { x, inputs, .. } => (None, inst::shift_rate(p, x, inputs)),
            Formulated::Envelope { x, inputs } => {
                let (per_f_s, per_shift) = envelope::frequency_and_shift_rates(p, x, inputs);
                (Some(per_f_s), per_shift)
            }
        }
    }

    /// One Co-Simulation step of `h` in the ledger: E at its start minus
    /// `e_end`, E at the last step's end (None before any), into
    /// E_retune ([`ledger::RETUNE`]), then [`Self::propagate`], and E at
    /// its end into `e_end`. The envelope's E = ¼(…+ ω²(L|Q|² + m|W|²))
    /// follows a new f_s at the same phasors, either formulation's E a new
    /// k_drift at the same states (the potential ½ k w²): jumps the
    /// equations over a step do not see.
    pub fn step(
        &mut self,
        t: &mut Transitions,
        p: &StatorParams,
        (energy, e_end): (&mut Energies, &mut Option<f64>),
        h: f64,
    ) {
        if let Some(end) = *e_end {
            energy[ledger::RETUNE] += self.stored_energy(p) - end;
        }
        self.propagate(t, p, energy, h);
        *e_end = Some(self.stored_energy(p));
    }

    /// The state after `h` with the inputs held, by exact propagation
    /// ([`Transitions`]), its energies added to `energy`.
    pub fn propagate(
        &mut self,
        t: &mut Transitions,
        p: &StatorParams,
        energy: &mut Energies,
        h: f64,
    ) {
        match self {
            Formulated::Instantaneous { x, inputs, .. } => t.instantaneous(p, inputs, x, energy, h),
            Formulated::Envelope { x, inputs } => t.envelope(p, inputs, x, energy, h),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::envelope::Coefficients;
    use crate::source::Drive;

    /// The stored energy alone is the E of the full outputs, in either
    /// formulation (each reads its own states and inputs).
    #[test]
    fn the_stored_energy_alone_is_the_outputs_e() {
        let drive = Drive {
            f_s: 42e3,
            v_dc: 120.0,
            phase_shift: 1.3,
            v_ratio2: 0.9,
        };
        let p = StatorParams::default().with_waveform(Waveform::Fundamental);
        let x = [0.3, -40.0, 1.1e-6, 0.2, -0.1, 25.0, -0.7e-6, 0.35, 0.9];
        let inst = Formulated::Instantaneous {
            x,
            inputs: inst::Inputs {
                drive,
                f_d: [-300.0, 150.0],
            },
            level: [1.0, -1.0],
        };
        let coeffs = Coefficients {
            f_sin: [-200.0, 100.0],
            f_cos: [-50.0, -20.0],
        };
        let env = Formulated::Envelope {
            x,
            inputs: envelope::Inputs { drive, coeffs },
        };
        for f in [inst, env] {
            let (e, out) = (f.stored_energy(&p), f.outputs(&p).e);
            assert!(e > 0.0 && (e - out).abs() <= 1e-15 * e, "{e} {out}");
            assert_eq!(f.x(), &x);
        }
        // the envelope's E holds ω² (L|Q|² + m|W|²): not the instantaneous one
        assert_ne!(inst.stored_energy(&p), env.stored_energy(&p));
    }

    /// The square wave switches in the instantaneous formulation only, at
    /// the instants of [`switching`]; the fundamental and the envelope never.
    #[test]
    fn only_the_instantaneous_square_wave_switches() {
        let drive = Drive {
            f_s: 40e3,
            v_dc: 100.0,
            phase_shift: 1.3,
            v_ratio2: 1.0,
        };
        let x = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.3];
        let inputs = inst::Inputs {
            drive,
            f_d: [0.0; 2],
        };
        let inst = Formulated::Instantaneous {
            x,
            inputs,
            level: [1.0; 2],
        };
        let coeffs = Coefficients {
            f_sin: [0.0; 2],
            f_cos: [0.0; 2],
        };
        let env = Formulated::Envelope {
            x,
            inputs: envelope::Inputs { drive, coeffs },
        };
        let (t, t_end) = (1e-3, 1e-3 + 1e-4);
        let square = StatorParams::default();
        let want = switching::instants(&drive, 0.3, t, t_end);
        assert_eq!(want.len(), 16);
        assert_eq!(inst.switching_instants(&square, t, t_end), want);
        assert_eq!(inst.next_switching(&square, t), Some(want[0]));
        let fundamental = square.with_waveform(Waveform::Fundamental);
        for (f, p) in [(inst, fundamental), (env, square), (env, fundamental)] {
            assert!(!f.switches(&p));
            assert!(f.switching_instants(&p, t, t_end).is_empty());
            assert_eq!(f.next_switching(&p, t), None);
        }
    }

    /// A step books E's jump since the last step's end as E_retune: the
    /// envelope's E at a new f_s (the same phasors), none in the
    /// instantaneous formulation (whose E does not hold ω); and E at its
    /// end for the next step.
    #[test]
    fn a_step_books_the_stored_energys_jump_as_e_retune() {
        let drive = |f_s| Drive {
            f_s,
            v_dc: 120.0,
            phase_shift: 1.3,
            v_ratio2: 0.9,
        };
        let p = StatorParams::default().with_waveform(Waveform::Fundamental);
        let x = [0.3, -40.0, 1.1e-6, 0.2, -0.1, 25.0, -0.7e-6, 0.35, 0.9];
        let coeffs = Coefficients {
            f_sin: [-200.0, 100.0],
            f_cos: [-50.0, -20.0],
        };
        let env = |f_s| Formulated::Envelope {
            x,
            inputs: envelope::Inputs {
                drive: drive(f_s),
                coeffs,
            },
        };
        let inst = |f_s| Formulated::Instantaneous {
            x,
            inputs: inst::Inputs {
                drive: drive(f_s),
                f_d: [-300.0, 150.0],
            },
            level: [1.0, -1.0],
        };
        let h = 1e-5;
        for (before, mut after, jumps) in [
            (env(42e3), env(44e3), true),
            (inst(42e3), inst(44e3), false),
        ] {
            let e_before = before.stored_energy(&p);
            let e_after = after.stored_energy(&p);
            let (mut energy, mut e_end) = ([0.0; 7], Some(e_before));
            let mut moved = after;
            moved.propagate(&mut Transitions::default(), &p, &mut [0.0; 7], h);
            after.step(
                &mut Transitions::default(),
                &p,
                (&mut energy, &mut e_end),
                h,
            );
            assert_eq!(energy[ledger::RETUNE], e_after - e_before);
            assert_eq!(jumps, energy[ledger::RETUNE] != 0.0, "{energy:?}");
            assert_eq!(after, moved);
            assert_eq!(e_end, Some(moved.stored_energy(&p)));
            // before any step (None) nothing is booked
            let (mut energy, mut e_end) = ([0.0; 7], None);
            env(44e3).step(
                &mut Transitions::default(),
                &p,
                (&mut energy, &mut e_end),
                h,
            );
            assert_eq!(energy[ledger::RETUNE], 0.0);
        }
    }
}
