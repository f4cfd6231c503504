//! The drive's change along a direction of its states and inputs, for the
//! FMU's directional derivatives: the right-hand side's from the exact
//! Jacobians ([`crate::jacobian`], [`crate::input_jacobian`]); the outputs'
//! by central differences of [`crate::outputs()`] (no exact Jacobian of them
//! is composed), the direction's largest component [`RELATIVE_STEP`] of
//! its variable's scale (the state's nominal, the input's magnitude, at
//! least 1).
use crate::input_jacobian::{input, input_jacobian, NU};
use crate::jacobian::jacobian;
use crate::{nominals, outputs, rhs, DriveParams, Inputs, Outputs, N};

/// A direction: `dx` in [`crate::state`] order, `du` in
/// [`crate::input_jacobian::input`] order.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Direction {
    pub dx: [f64; N],
    pub du: [f64; NU],
}

/// The central differences' step, in units of the scale of the
/// direction's largest component.
pub const RELATIVE_STEP: f64 = 1e-6;

/// The inputs in [`crate::input_jacobian::input`] order.
pub fn input_array(u: &Inputs) -> [f64; NU] {
    [u.v_dc, u.f_s, u.phase_shift, u.f_n, u.m_l, u.v_ratio2]
}

/// The inputs from [`input_array`]'s order.
pub fn inputs_from(a: [f64; NU]) -> Inputs {
    let [v_dc, f_s, phase_shift, f_n, m_l, v_ratio2] = a;
    Inputs {
        v_dc,
        f_s,
        phase_shift,
        f_n,
        m_l,
        v_ratio2,
    }
}

/// (∂f/∂x) dx + (∂f/∂u) du at (x, u).
pub fn rhs_along(
    p: &DriveParams,
    u: &Inputs,
    level: &[f64; 2],
    x: &[f64; N],
    d: &Direction,
) -> [f64; N] {
    let (j, ju) = (jacobian(p, u, x), input_jacobian(p, u, level, x));
    std::array::from_fn(|r| {
        let states: f64 = (0..N).map(|c| j[r][c] * d.dx[c]).sum();
        states + (0..NU).map(|c| ju[r][c] * d.du[c]).sum::<f64>()
    })
}

/// The outputs and the stored energy on both sides of (x, u) along `d`.
#[derive(Debug, Clone, Copy)]
pub struct Differences {
    /// At (x, u) + ε d and − ε d: the outputs and the stored energy, J.
    pub ahead: (Outputs, f64),
    pub behind: (Outputs, f64),
    pub eps: f64,
}

impl Differences {
    /// The central difference of `f` of the outputs and the stored energy.
    pub fn of(&self, f: impl Fn(&Outputs, f64) -> f64) -> f64 {
        let ((a, ea), (b, eb)) = (&self.ahead, &self.behind);
        (f(a, *ea) - f(b, *eb)) / (2.0 * self.eps)
    }

    /// `by` times [`Differences::of`] (`by` times the difference, then
    /// divided: the change along a direction of size `by`).
    pub fn along(&self, by: f64, f: impl Fn(&Outputs, f64) -> f64) -> f64 {
        let ((a, ea), (b, eb)) = (&self.ahead, &self.behind);
        by * (f(a, *ea) - f(b, *eb)) / (2.0 * self.eps)
    }
}

/// The outputs at the parameters `ahead` and `behind`, a parameter moved
/// by ± `eps` (the same x and u): its central differences.
pub fn parameter_differences(
    [ahead, behind]: &[DriveParams; 2],
    eps: f64,
    u: &Inputs,
    level: &[f64; 2],
    x: &[f64; N],
) -> Differences {
    Differences {
        ahead: outputs::with_stored(ahead, u, level, x),
        behind: outputs::with_stored(behind, u, level, x),
        eps,
    }
}

/// f(p1) − f(p) at (x, u): the column of a parameter the right-hand side
/// is affine in, for a unit step from `p` to `p1`.
pub fn rhs_difference(
    p: &DriveParams,
    p1: &DriveParams,
    u: &Inputs,
    level: &[f64; 2],
    x: &[f64; N],
) -> [f64; N] {
    let (f0, f1) = (rhs(p, u, level, x), rhs(p1, u, level, x));
    std::array::from_fn(|r| f1[r] - f0[r])
}

/// The outputs at (x, u) ± ε d (module docs).
pub fn output_differences(
    p: &DriveParams,
    u: &Inputs,
    level: &[f64; 2],
    x: &[f64; N],
    d: &Direction,
) -> Differences {
    let (nom, u0) = (nominals(p.formulation), input_array(u));
    let ratio_x = (0..N).map(|k| d.dx[k].abs() / nom[k]);
    let ratio_u = (0..NU).map(|k| d.du[k].abs() / u0[k].abs().max(1.0));
    let largest = ratio_x.chain(ratio_u).fold(0.0, f64::max);
    let eps = if largest > 0.0 {
        RELATIVE_STEP / largest
    } else {
        1.0
    };
    let at = |s: f64| {
        let x: [f64; N] = std::array::from_fn(|k| x[k] + s * eps * d.dx[k]);
        let u = inputs_from(std::array::from_fn(|k| u0[k] + s * eps * d.du[k]));
        outputs::with_stored(p, &u, level, &x)
    };
    Differences {
        ahead: at(1.0),
        behind: at(-1.0),
        eps,
    }
}

/// The drive's change along a direction `d` of its states and inputs and
/// a drift `dk` of its modal stiffness k_i (1 + k_drift) (the FMU's input
/// k_drift, no input of the physics: `drifted(by)` gives the parameters at
/// k_drift moved by `by`). The right-hand side is affine in k_drift
/// (stator rows k_i w_i, envelope H = K − ω²M + jωD; the contact sees the
/// states only), so one difference of unit step is its column to
/// rounding; the outputs' drift is a central difference as the rest.
pub struct Along<'a> {
    p: &'a DriveParams,
    u: &'a Inputs,
    level: &'a [f64; 2],
    x: &'a [f64; N],
    d: Direction,
    dk: f64,
    drifted: &'a dyn Fn(f64) -> DriveParams,
    /// The right-hand side's change, (∂f/∂x) dx + (∂f/∂u) du + (∂f/∂k) dk.
    pub rate: [f64; N],
    differences: Option<Differences>,
    drift: Option<Differences>,
}

impl<'a> Along<'a> {
    /// The change along `d` and `dk` at (x, u) of parameters `p`.
    pub fn new(
        (p, u, level, x): (&'a DriveParams, &'a Inputs, &'a [f64; 2], &'a [f64; N]),
        d: Direction,
        dk: f64,
        drifted: &'a dyn Fn(f64) -> DriveParams,
    ) -> Self {
        let mut rate = rhs_along(p, u, level, x, &d);
        if dk != 0.0 {
            let column = rhs_difference(p, &drifted(1.0), u, level, x);
            for r in 0..N {
                rate[r] += dk * column[r];
            }
        }
        Along {
            p,
            u,
            level,
            x,
            d,
            dk,
            drifted,
            rate,
            differences: None,
            drift: None,
        }
    }

    /// M_R's change, exact from the rotor's row: M_R = J ω̇_R + M_L (10).
    pub fn m_r(&self) -> f64 {
        self.p.rotor.j * self.rate[crate::state::OMEGA_R] + self.d.du[input::M_L]
    }

    /// F_Rz's change, exact from the axial row: F_Rz = m_R ẅ_R + d_Z ẇ_R + F_N (9).
    pub fn f_rz(&self) -> f64 {
        let (r, w_r_dot) = (&self.p.rotor, crate::state::W_R_DOT);
        r.m_r * self.rate[w_r_dot] + r.d_z * self.d.dx[w_r_dot] + self.d.du[input::F_N]
    }

    /// The change of `f` of the outputs and the stored energy by central
    /// differences ([`output_differences`]), the drift's added only when
    /// k_drift moves (a −0.0 stays what it was); the differences are
    /// evaluated once, at the first output asked.
    pub fn output(&mut self, f: impl Fn(&Outputs, f64) -> f64) -> f64 {
        let (p, u, level, x, d) = (self.p, self.u, self.level, self.x, &self.d);
        let differences = self
            .differences
            .get_or_insert_with(|| output_differences(p, u, level, x, d));
        let of_state_and_inputs = differences.of(&f);
        if self.dk == 0.0 {
            return of_state_and_inputs;
        }
        let drifted = self.drifted;
        let drift = self.drift.get_or_insert_with(|| {
            let at = [RELATIVE_STEP, -RELATIVE_STEP].map(drifted);
            parameter_differences(&at, RELATIVE_STEP, u, level, x)
        });
        of_state_and_inputs + drift.along(self.dk, f)
    }
}
