//! USMContact's answers to `cosim::do_step` ([`cosim::SolverStep`]): the
//! rotor's states (9), (10) to the solver, the energies its quadratures,
//! θ on its closed form (`PhaseLaw`) beside them (docs/architecture.md).
#![forbid(unsafe_code)]
use fmi2_shell::cosim::{self, HoldStep, StepParts, StepPlan};
use fmi2_shell::{CallResult, Failure, Model as _};

use super::rhs::StepCourse;
use super::variables::{Energy, N_ENERGY};
use super::vars::{input, state};
use super::{at_held_inputs, ContactLaw, Inputs, Rotor, UsmContact, N_ROTOR, PHASE_SPAN};
use crate::physics::excitation::PhaseLaw;
use crate::solver::SolverError;

/// One doStep's budget in solver step attempts (about 800 carrier periods
/// resolved), then fmi2Discard (docs/reliability.md, "Bounded doStep").
pub const STEP_BUDGET: u64 = 20_000;
/// The same in work units (`solver::Rhs::work`): about 0.5 s in release.
pub const WORK_BUDGET: u64 = 2_500_000;

impl UsmContact {
    /// Re-anchors θ at `t0` where [`PhaseLaw::reanchored`] says (f_s
    /// changed or follows its derivatives, θ − θ_a past [`PHASE_SPAN`]).
    fn anchor_phase(&mut self, t0: f64) {
        let v = &mut self.vars;
        let due = v.anchor_stale || v.rates.d[input::f_s] != [0.0; 2];
        if let Some(theta) = PhaseLaw::reanchored(v.x[state::theta], v.anchor.0, due, PHASE_SPAN) {
            v.x[state::theta] = theta;
            (v.anchor, v.anchor_stale) = ((theta, t0), false);
            self.invalidate();
        }
    }
}

impl cosim::SolverStep<N_ROTOR, N_ENERGY> for UsmContact {
    type Inputs = Inputs;
    type Source<'a> = StepCourse<'a>;

    /// The law's refusals, θ anchored, the plan (over a ripple no step
    /// longer than `PhaseLaw::ripple_step`) and the hold's conditions.
    #[inline]
    fn begin_step(&mut self, t0: f64, h: f64) -> CallResult<HoldStep<Inputs>> {
        self.vars.check_law_now().map_err(Failure::Error)?;
        self.anchor_phase(t0);
        let ripples = self.vars.ripples();
        let t1 = t0 + h;
        let max_step = match ripples {
            true => self.vars.phase_law().ripple_step(t0, t1),
            false => f64::INFINITY,
        };
        Ok(HoldStep {
            plan: StepPlan {
                t0,
                t1,
                max_step,
                budget: STEP_BUDGET,
                work: WORK_BUDGET,
            },
            h,
            inputs: self.vars.inputs,
            time_invariant: !self.vars.rates.active,
            constant_rhs: !ripples,
        })
    }

    #[inline]
    fn parts(&mut self) -> StepParts<'_, N_ROTOR, N_ENERGY, Inputs, StepCourse<'_>> {
        let v = &self.vars;
        StepParts {
            source: StepCourse {
                vars: v,
                law: v.phase_law(),
            },
            x: v.rotor_states(),
            q: v.params.integrate_energies.then_some(v.energy),
            solver: &mut self.solver,
            hold: &mut self.steady_under,
        }
    }

    /// The rotor's states and energies, θ on the step's phase law.
    #[inline]
    fn reach(&mut self, t: f64, x: &Rotor, q: Option<&Energy>) {
        let law = self.vars.phase_law();
        self.vars.x[..N_ROTOR].copy_from_slice(x);
        if let Some(q) = q {
            self.vars.energy = *q;
        }
        self.vars.x[state::theta] = law.theta(t);
        self.vars.time = t;
        self.invalidate();
    }

    /// The energies grow by the held powers × h, at θ = 0 under the held
    /// inputs (docs/coupling.md, "The steady-state hold").
    fn grow_held(&mut self, q: &mut Energy, h: f64) -> CallResult {
        let x = self.vars.rotor_states();
        let held = self.steady_under.unwrap_or(self.vars.inputs);
        let (vars, memo) = (&self.vars, &mut self.average.0);
        self.held_powers.0.grow((held, x), q, h, || {
            let mut at_zero = vars.clone();
            at_zero.x[state::theta] = 0.0;
            let e = at_held_inputs(&mut at_zero, Some(held), |v| v.evaluate_memo(memo))
                .map_err(Failure::Error)?;
            Ok(e.powers(x[state::omega_R], held.m_l))
        })
    }

    fn settled_words(&self, x: &Rotor) -> String {
        format!("omega_R = {} rad/s", x[state::omega_R])
    }

    fn stop_words(&self, e: &SolverError) -> Option<String> {
        (self.vars.params.contact_law == ContactLaw::Compliant).then(|| format!(
            "{e} (the compliant layer, contact_law = 2, has no answer at a trial state of the step: docs/contact-model.md section 11.8)"
        ))
    }
}
