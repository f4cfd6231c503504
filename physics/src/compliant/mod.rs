//! The tangentially compliant contact layer (contact law 2;
//! docs/contact-model.md §11): beyond the paper, which neglects the layer's
//! tangential deformation and with it the stick zones.
//!
//! # The model
//!
//! The layer is a continuum of independent elements fixed on the rotor.
//! Each has the rigid law's normal spring, p = c_N max(0, w − w_R) with the
//! stator field at the element's root (6), so p, F_Rz (9) and the axial
//! equilibrium are exactly the rigid law's, and a tangential spring
//! c_T = (c_T/k)·k per unit length of arc (as c_N). Its tip deflection u
//! gives the stress on the rotor τ = c_T u. Out of contact u = 0; an
//! episode starts undeflected. In contact the tip sticks to the stator
//! surface, u̇ = v_h − v_R, while |c_T u| ≤ μ p, and slides at the Coulomb
//! limit c_T u = ±μ p otherwise (dragged down with p when p falls),
//! re-sticking when the sliding velocity would reverse. M_R, p_t, p_n, F_d1,
//! F_d2 follow from p and τ as in the rigid law (8), (11), (12), §5; the
//! rigid law is the limit c_T → ∞.
//!
//! In the length unit of the overlap the state is y = c_T u/(μ c_N), so
//! that τ = μ c_N y, |y| ≤ δ = max(0, w − w_R), and the stick rate is
//! ẏ = K (v_h − v_R) with K = c_T/(μ c_N) (s/m·m = s, per unit time).
//!
//! # What is computed
//!
//! - [`ideal_wave`]: the ideal wave's field is steady in the wave frame,
//!   so an element's deflection along its contact arc is a 1-D problem in
//!   the wave phase, solved in closed form (stick: a sine plus a linear
//!   term; slip: ±δ; the zone ends by closed forms, one atan2 and acos
//!   per passage, and one bracketed Halley iteration per stick zone).
//!   Exact instantaneous outputs and averages.
//! - [`periodic`]: every other sinusoidal excitation. With w_R, ω_R held
//!   the field is periodic; each element's passage between two troughs is
//!   integrated in its own time, and the passages are averaged.
//! - [`instant`]: the periodic field at one carrier phase (quasi-static
//!   for a non-ideal wave), behind [`evaluate`].
//! - [`jacobian`]: the averages' partials in w_R, ω_R, ŵ1, ŵ2, φm.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
use super::average::Averaged;
use super::excitation::Sinusoidal;
use super::params::ContactParams;
use super::PhysicsError;

pub mod ideal_wave;
pub mod instant;
pub mod jacobian;
pub mod periodic;

/// The compliant layer's own parameter.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Layer {
    /// c_T/k: tangential stiffness of the layer per unit length of arc over
    /// the wave number, N/m, defined exactly as `ContactParams::cn_k`
    /// (c_T = (c_T/k)·k, N/m²: force per metre of arc per metre of
    /// deflection).
    pub ct_k: f64,
}

impl Layer {
    /// c_T = (c_T/k)·k, N/m².
    #[inline]
    pub fn c_t(&self, p: &ContactParams) -> f64 {
        self.ct_k * p.k()
    }

    /// K = c_T/(μ c_N), s·(1/s): the rate of y = c_T u/(μ c_N) per unit of
    /// slip velocity in stick.
    #[inline]
    pub fn k_stick(&self, p: &ContactParams) -> f64 {
        self.ct_k / (p.mu * p.cn_k)
    }
}

/// Period averages of the compliant law: the rigid law's [`Averaged`]
/// (M_R, F_Rz, p_t, p_n and the modal-force fundamentals, with their
/// `envelope`) and two outputs of its own.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct CompliantAveraged {
    pub avg: Averaged,
    /// ⟨friction loss⟩ = ⟨n ∫ τ (v_h − v_tip) dx⟩ ≥ 0, W; for the periodic
    /// field ⟨p_t⟩ = ⟨M_R⟩ω_R + this.
    pub friction_loss: f64,
    /// Share of the contact length that sticks (time average of the stick
    /// length over the time average of the contact length), in [0, 1].
    pub stick_fraction: f64,
}

/// The instantaneous outputs of the compliant law at one carrier phase.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct CompliantContact {
    pub f_rz: f64,
    pub m_r: f64,
    pub p_t: f64,
    pub p_n: f64,
    pub f_d1: f64,
    pub f_d2: f64,
    pub friction_loss: f64,
    pub stick_fraction: f64,
    /// k·x0, rad.
    pub kx0: f64,
}

/// Carrier-period averages of the compliant law with w_R (m) and ω_R
/// (rad/s) held, for any sinusoidal excitation: closed form for the ideal
/// wave ([`ideal_wave`]), passages integrated otherwise ([`periodic`]).
///
/// Errors: non-finite or non-positive c_T/k or inputs; a wave that does
/// not outrun the rotor at every instant (near a standing wave, φm → 0);
/// an element that stays in contact through the trough (full contact) and
/// never slips, so that its deflection is not determined by the law.
pub fn period_average(
    p: &ContactParams,
    layer: &Layer,
    exc: &Sinusoidal,
    w_r: f64,
    omega_r: f64,
) -> Result<CompliantAveraged, PhysicsError> {
    period_average_counted(p, layer, exc, w_r, omega_r, &mut None)
}

/// [`period_average`], and in `field_evaluations` the field evaluations of
/// its passages (what it cost, for a solver's work budget): added to it
/// for a non-ideal period, left `None` for the ideal wave's closed form.
pub fn period_average_counted(
    p: &ContactParams,
    layer: &Layer,
    exc: &Sinusoidal,
    w_r: f64,
    omega_r: f64,
    field_evaluations: &mut Option<u64>,
) -> Result<CompliantAveraged, PhysicsError> {
    check(layer, exc, w_r, omega_r)?;
    // The ideal wave in full contact (w_R ≤ −ŵ): no element ever leaves the
    // stator; the passage map's fixed point of `periodic` treats it.
    if exc.is_ideal() && w_r > -exc.w1_hat {
        ideal_wave::period_average(p, layer, exc, w_r, omega_r)
    } else {
        let n = field_evaluations.get_or_insert(0);
        let passages = periodic::DEFAULT_PASSAGES;
        periodic::period_average_counted(p, layer, exc, w_r, omega_r, passages, n)
    }
}

/// The compliant law's instantaneous outputs at the carrier phase θ (rad)
/// of a sinusoidal excitation, with w_R (m) and ω_R (rad/s) held: the
/// periodic field of [`period_average`] at that instant (its period mean is
/// the average). Exact for the ideal wave in partial contact (steady in the
/// wave frame, [`ideal_wave`], ~2 µs); quasi-static otherwise (the field
/// the held state would have), by ~80–130 passages over the contact arc
/// ([`instant`]; 0.6–7 ms, 5–25 times the non-ideal average). Errors as
/// [`period_average`].
pub fn evaluate(
    p: &ContactParams,
    layer: &Layer,
    exc: &Sinusoidal,
    theta: f64,
    w_r: f64,
    omega_r: f64,
) -> Result<CompliantContact, PhysicsError> {
    check(layer, exc, w_r, omega_r)?;
    if !theta.is_finite() {
        return Err(PhysicsError::OutOfRange("theta", theta));
    }
    if exc.is_ideal() && w_r > -exc.w1_hat {
        ideal_wave::evaluate(p, layer, &exc.carrier().at_phase(theta), w_r, omega_r)
    } else {
        instant::evaluate(p, layer, exc, theta, w_r, omega_r, instant::PANELS)
    }
}

fn check(layer: &Layer, exc: &Sinusoidal, w_r: f64, omega_r: f64) -> Result<(), PhysicsError> {
    if !(layer.ct_k.is_finite() && layer.ct_k > 0.0) {
        return Err(PhysicsError::OutOfRange("cT_k", layer.ct_k));
    }
    for (name, v) in [
        ("w1_hat", exc.w1_hat),
        ("w2_hat", exc.w2_hat),
        ("phi_m", exc.phi_m),
        ("f_s", exc.f_s),
        ("w_R", w_r),
        ("omega_R", omega_r),
    ] {
        if !v.is_finite() {
            return Err(PhysicsError::OutOfRange(name, v));
        }
    }
    Ok(())
}

/// One zone of an episode, in the coordinate the episode is solved in.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Zone {
    pub from: f64,
    pub to: f64,
    /// +1 sliding at y = +δ, −1 at y = −δ, 0 sticking.
    pub slip: i8,
}

/// The zones of one contact episode (at most [`MAX_ZONES`]).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Zones {
    pub zone: [Zone; MAX_ZONES],
    pub len: usize,
}

/// Stick and slip alternate at most twice per wavelength each way; room
/// for several passages' worth.
pub const MAX_ZONES: usize = 16;

impl Zones {
    fn push(&mut self, z: Zone) -> Result<(), PhysicsError> {
        if self.len == MAX_ZONES {
            return Err(PhysicsError::NoConvergence(
                "compliant layer",
                format!("more than {MAX_ZONES} stick/slip zones in one episode"),
            ));
        }
        self.zone[self.len] = z;
        self.len += 1;
        Ok(())
    }

    /// The zones found.
    pub fn as_slice(&self) -> &[Zone] {
        &self.zone[..self.len]
    }
}

/// An angle with its sine and cosine.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Ang {
    pub x: f64,
    pub s: f64,
    pub c: f64,
}

impl Ang {
    pub fn new(x: f64) -> Self {
        let (s, c) = x.sin_cos();
        Ang { x, s, c }
    }
}

/// The roots of a cos x + b sin x = c in (lo, hi), hi − lo ≤ 2π, ascending,
/// with their sines and cosines (from those of χ = atan2(b, a) and
/// α = acos(c/r) by the addition theorems: one atan2 and one acos per call).
#[cfg(test)]
fn trig_roots(a: f64, b: f64, c: f64, lo: f64, hi: f64) -> ([Ang; 4], usize) {
    trig_roots_pair(a, b, c, lo, hi).0
}

/// The roots in (lo, hi), hi − lo ≤ 2π, ascending, with their sines and
/// cosines, of a cos x + b sin x = c and of a cos x − b sin x = c: both from
/// χ = atan2(b, a) (the second's phase is −χ) and α = acos(c/r), r = |(a, b)|,
/// by the addition theorems: one atan2 and one acos for the pair.
fn trig_roots_pair(a: f64, b: f64, c: f64, lo: f64, hi: f64) -> RootPair {
    let mut out = ([Ang::default(); 4], 0, [Ang::default(); 4], 0);
    let r = (a * a + b * b).sqrt();
    if !(r > 0.0) || c.abs() > r {
        return ((out.0, 0), (out.2, 0));
    }
    let chi = b.atan2(a);
    let (sc, cc) = (b / r, a / r);
    let ca = (c / r).clamp(-1.0, 1.0);
    let alpha = ca.acos();
    let sa = ((1.0 - ca) * (1.0 + ca)).sqrt();
    let roots = |chi: f64, sc: f64, out: &mut [Ang; 4]| {
        let tau = std::f64::consts::TAU;
        let mut n = 0;
        for (base, s, co) in [
            (chi - alpha, sc * ca - cc * sa, cc * ca + sc * sa),
            (chi + alpha, sc * ca + cc * sa, cc * ca - sc * sa),
        ] {
            let mut x = base + tau * ((lo - base) / tau).ceil();
            while x < hi && n < 4 {
                if x > lo {
                    out[n] = Ang { x, s, c: co };
                    n += 1;
                }
                x += tau;
            }
        }
        out[..n].sort_by(|x, y| x.x.total_cmp(&y.x));
        n
    };
    out.1 = roots(chi, sc, &mut out.0);
    out.3 = roots(-chi, -sc, &mut out.2);
    ((out.0, out.1), (out.2, out.3))
}

/// Two root sets of [`trig_roots_pair`], each (roots, count).
type RootPair = (([Ang; 4], usize), ([Ang; 4], usize));

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trig_roots_solve_and_stay_in_range() {
        let (a, b, c) = (0.7, -1.3, 0.4);
        let (r, n) = trig_roots(a, b, c, -3.0, 3.0);
        assert_eq!(n, 2);
        for z in &r[..n] {
            let x = z.x;
            assert!((a * x.cos() + b * x.sin() - c).abs() < 1e-14);
            assert!((z.s - x.sin()).abs() < 1e-15 && (z.c - x.cos()).abs() < 1e-15);
            assert!(x > -3.0 && x < 3.0);
        }
        assert_eq!(trig_roots(1.0, 0.0, 2.0, -3.0, 3.0).1, 0);
        // The pair's second set solves a cos x − b sin x = c.
        let ((_, n_plus), (m, n_minus)) = trig_roots_pair(a, b, c, -3.0, 3.0);
        assert_eq!((n_plus, n_minus), (2, 2));
        for z in &m[..n_minus] {
            let x = z.x;
            assert!((a * x.cos() - b * x.sin() - c).abs() < 1e-14);
            assert!((z.s - x.sin()).abs() < 1e-15 && (z.c - x.cos()).abs() < 1e-15);
            assert!(x > -3.0 && x < 3.0);
        }
        assert!(m[0].x < m[1].x);
    }
}
