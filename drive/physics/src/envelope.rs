//! Formulation 2: the stator's phasors (`usm_stator_physics::envelope`)
//! with the contact period-averaged at the stator's modal amplitudes
//! (`usm_contact_physics::period_average`), coupled back through the
//! fundamental modal-force coefficients: USMStator formulation 2 and
//! USMContact contact_mode 2 as pack/drivesim links them (stator →
//! contact: ŵ1, ŵ2, φm; contact → stator: F_d1_sin, F_d1_cos, F_d2_sin,
//! F_d2_cos; f_s to both), here inside one right-hand side.
use crate::ledger::{self, Powers};
use crate::{rotor_x, state, stator_x, DriveParams, Inputs, N};
use usm_contact_physics::average::AveragedJacobian;
use usm_contact_physics::compliant::CompliantAveraged;
use usm_contact_physics::law::{period_average_counted, period_average_jacobian_counted};
use usm_contact_physics::{rotor_rhs, Averaged, Sinusoidal};
use usm_stator_physics::complex::C64;
use usm_stator_physics::envelope::{self as env, Coefficients, ModalAmplitudes};

/// What the contact is given: w1 = ŵ1 sin θ1, w2 = ŵ2 sin(θ1 + φm) at
/// the stator's f_s (USMContact's excitation = 1 inputs).
pub fn excitation(u: &Inputs, a: &ModalAmplitudes) -> Sinusoidal {
    Sinusoidal {
        w1_hat: a.w_hat[0],
        w2_hat: a.w_hat[1],
        phi_m: a.phi_m,
        f_s: u.f_s,
    }
}

/// The stator's modal amplitudes ŵ1, ŵ2, φm (its outputs w1_hat, w2_hat, phi_m).
pub fn amplitudes(x: &[f64; N]) -> ModalAmplitudes {
    env::modal_amplitudes(&stator_x(x))
}

/// The period-averaged contact at the stator's amplitudes and the rotor's
/// w_R, ω_R (what USMContact contact_mode 2 computes), under the law.
pub fn contact(p: &DriveParams, u: &Inputs, x: &[f64; N]) -> Averaged {
    contact_with_loss(p, u, x).avg
}

/// [`contact`] with its friction loss and stick fraction.
pub fn contact_with_loss(p: &DriveParams, u: &Inputs, x: &[f64; N]) -> CompliantAveraged {
    let exc = excitation(u, &amplitudes(x));
    averages(p, &exc, x[state::W_R], x[state::OMEGA_R])
}

/// The contact's averages under the law (`usm_contact_physics::law`, the
/// dispatch USMContact's model uses: the rigid law bit for bit its
/// `period_average`). Where the compliant law has no answer (non-finite
/// arguments, or its zones not found) every value is NaN: a right-hand
/// side that is not finite, which the solver rejects and the FMU refuses
/// with an error, as it does a rigid average of non-finite arguments.
pub fn averages(p: &DriveParams, exc: &Sinusoidal, w_r: f64, omega_r: f64) -> CompliantAveraged {
    averages_counted(p, exc, w_r, omega_r).0
}

/// [`averages`] and their work units (`law::period_average_counted`: the
/// rigid quadrature's contact evaluations, the compliant law's charge),
/// for the stepper's budget.
pub fn averages_counted(
    p: &DriveParams,
    exc: &Sinusoidal,
    w_r: f64,
    omega_r: f64,
) -> (CompliantAveraged, u64) {
    let (a, units) = period_average_counted(&p.law, &p.contact, exc, w_r, omega_r);
    let a = a.unwrap_or(CompliantAveraged {
        avg: NO_AVERAGES,
        friction_loss: f64::NAN,
        stick_fraction: f64::NAN,
    });
    (a, units)
}

/// Whether the law has an answer at state `x`: the compliant law's error
/// (with ŵ1, ŵ2, φm), else nothing. It refuses an absent or standing
/// wave, so it cannot start from rest (ŵ = 0): the FMU says so at
/// initialisation rather than a bare NaN derivative.
pub fn law_answers(p: &DriveParams, u: &Inputs, x: &[f64; N]) -> Result<(), String> {
    let exc = excitation(u, &amplitudes(x));
    period_average_counted(&p.law, &p.contact, &exc, x[state::W_R], x[state::OMEGA_R])
        .0
        .map(|_| ())
        .map_err(|e| {
            format!(
                "contact_law = 2 (compliant) has no answer at w1_hat = {:e} m, w2_hat = {:e} m, phi_m = {} rad, w_R = {:e} m, omega_R = {} rad/s: {e}; the compliant layer needs a running travelling wave (not the stator at rest): start from a running stator's env_* states, or use contact_law = 1",
                exc.w1_hat, exc.w2_hat, exc.phi_m, x[state::W_R], x[state::OMEGA_R]
            )
        })
}

/// The averages where the law has none.
const NO_AVERAGES: Averaged = Averaged {
    f_rz: f64::NAN,
    m_r: f64::NAN,
    p_t: f64::NAN,
    p_n: f64::NAN,
    f_d1_cos: f64::NAN,
    f_d1_sin: f64::NAN,
    f_d2_cos: f64::NAN,
    f_d2_sin: f64::NAN,
};

/// The averages' partial derivatives under the law
/// (`law::period_average_jacobian_with`; the rigid law's exact ones bit
/// for bit), NaN where the law has no answer (as [`averages`]).
pub fn average_jacobian(
    p: &DriveParams,
    exc: &Sinusoidal,
    w_r: f64,
    omega_r: f64,
) -> AveragedJacobian {
    average_jacobian_counted(p, exc, w_r, omega_r).0
}

/// [`average_jacobian`] and its work units
/// (`law::period_average_jacobian_counted`).
pub fn average_jacobian_counted(
    p: &DriveParams,
    exc: &Sinusoidal,
    w_r: f64,
    omega_r: f64,
) -> (AveragedJacobian, u64) {
    let (j, units) = period_average_jacobian_counted(&p.law, &p.contact, exc, w_r, omega_r);
    let j = j.unwrap_or(AveragedJacobian {
        avg: NO_AVERAGES,
        d: [[f64::NAN; 6]; 8],
        evaluations: 0,
    });
    (j, units)
}

/// The coefficients on each mode's own phase, as USMContact outputs them
/// (F_d1_sin, F_d1_cos, F_d2_sin, F_d2_cos) and USMStator takes them.
pub fn coefficients(avg: &Averaged, phi_m: f64) -> Coefficients {
    let e = avg.envelope(phi_m);
    Coefficients {
        f_sin: [e.f_d1_sin, e.f_d2_sin],
        f_cos: [e.f_d1_cos, e.f_d2_cos],
    }
}

/// The stator's inputs: the drive's commands and the contact's coefficients.
pub fn stator_inputs(u: &Inputs, coeffs: Coefficients) -> env::Inputs {
    env::Inputs {
        drive: u.drive(),
        coeffs,
    }
}

/// Everything one evaluation of the coupled system computes.
struct Evaluation {
    dx: [f64; N],
    avg: Averaged,
    inp: env::Inputs,
    /// The average's work units ([`averages_counted`]).
    work: u64,
    /// The stator's own derivative (its 9 entries, θ̇ included).
    ds: [f64; env::N],
}

fn evaluate(p: &DriveParams, u: &Inputs, x: &[f64; N]) -> Evaluation {
    let xs = stator_x(x);
    let a = env::modal_amplitudes(&xs);
    let (avg, work) = averages_counted(p, &excitation(u, &a), x[state::W_R], x[state::OMEGA_R]);
    let avg = avg.avg;
    let inp = stator_inputs(u, coefficients(&avg, a.phi_m));
    let ds = env::rhs(&p.stator, &xs, &inp);
    let dr = rotor_rhs(&p.rotor, &rotor_x(x), avg.f_rz, avg.m_r, u.f_n, u.m_l);
    let mut dx = [0.0; N];
    dx[..9].copy_from_slice(&ds);
    dx[state::W_R..state::W_R + 3].copy_from_slice(&dr);
    dx[state::PHI_R] = x[state::OMEGA_R];
    Evaluation {
        dx,
        avg,
        inp,
        work,
        ds,
    }
}

/// dx/dt of the coupled envelope system (θ̇ = 2π f_s, φ̇_R = ω_R).
pub fn rhs(p: &DriveParams, u: &Inputs, x: &[f64; N]) -> [f64; N] {
    evaluate(p, u, x).dx
}

/// [`rhs`] and the powers of the ledger: the stator's carrier-period means
/// (`envelope::powers`, velocity V̂ = jωW + Ẇ), the part of its contact
/// power along Ẇ, −½Re{F̂ Ẇ*} (USMStator's P_contact_envelope), the
/// contact's ⟨p_t⟩, ⟨p_n⟩ and the rotor's.
pub fn rhs_and_powers(p: &DriveParams, u: &Inputs, x: &[f64; N]) -> ([f64; N], Powers) {
    let (dx, pw, _) = rhs_powers_work(p, u, x);
    (dx, pw)
}

/// [`rhs_and_powers`] and the average's work units ([`averages_counted`]).
pub fn rhs_powers_work(p: &DriveParams, u: &Inputs, x: &[f64; N]) -> ([f64; N], Powers, u64) {
    let e = evaluate(p, u, x);
    let xs = stator_x(x);
    let mut pw = [0.0; ledger::NQ];
    // the stator's derivative and phasors once (each was evaluated three
    // and two times per call before: 5 % of the envelope run's
    // instructions, callgrind on `--example cost_profile`); the same
    // operations, so bit for bit the same powers
    let ph = env::phasors_with_rhs(&p.stator, &xs, &e.inp, &e.ds);
    for s in env::powers_of(&p.stator, &ph) {
        ledger::add_stator(&mut pw, &s);
    }
    let jw = C64::new(0.0, u.drive().omega());
    for z in ph {
        let w_rate = z.w_dot - jw * z.w;
        pw[ledger::E_CONTACT_ENVELOPE] -= 0.5 * (z.f_d * w_rate.conj()).re;
    }
    ledger::add_contact(
        &mut pw,
        &p.rotor,
        u,
        x,
        (e.avg.f_rz, e.avg.m_r, e.avg.p_t, e.avg.p_n),
    );
    (e.dx, pw, e.work)
}
