//! Steady-state characteristics on the averaged model: speed, torque,
//! output power P_m and efficiency η_S/R (11).
//!
//! At steady state the rotor's axial motion is at rest on average,
//! ⟨F_Rz⟩(w_R) = F_N (9), and J ω̇_R = 0 = ⟨M_R⟩(ω_R) − M_L (10). With w_R and
//! ω_R constant over a carrier period, (11) is η_S/R = ⟨M_R⟩ ω_R / ⟨p_t⟩
//! (⟨p_n⟩ = 0 at constant w_R, docs/contact-model.md §3).
//!
//! ⟨M_R⟩ is non-increasing in ω_R (τ = μ p sgn(v_h − v_R)) and runs from
//! +μ F_N R_w (rotor faster than every surface point in the negative
//! direction: all braking, case 5a) to −μ F_N R_w, so every load with
//! |M_L| < μ F_N R_w has exactly one steady speed: in the motoring quadrant,
//! or beyond the standstill torque in the braking quadrant (the load drives
//! the rotor backwards), or with the load pushing it faster than the wave.
//! |M_L| > μ F_N R_w has no steady state. At exactly ±μ F_N R_w the speed is
//! not unique (a flat all-braking or all-driving range); the edge of that
//! range nearest the motoring characteristic is returned (for an ideal wave
//! with q < π/2 and M_L = ∓μ F_N R_w in the driving direction: v = cos q).
//!
//! Sign convention (§2, §9): with φm = +90° the surface points at the crest
//! move in −x̂, so the rotor turns negative (ω_R < 0, M_R < 0, and a load
//! that it drives is M_L < 0).
// `!(x > y)` is deliberate: it is true for NaN, which must take the safe branch.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
use super::average::{amplitude_range, period_average_report};
use super::equilibrium::{axial_equilibrium, Excitation};
use super::{excitation::Sinusoidal, params::ContactParams, roots, PhysicsError};

/// The operating point is fixed by either the load torque or the speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Operating {
    /// Load torque M_L, N·m (same sign convention as M_R).
    Torque(f64),
    /// Rotor speed ω_R, rad/s.
    Speed(f64),
}

/// One steady operating point (SI units).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SteadyState {
    /// ω_R, rad/s.
    pub omega_r: f64,
    /// v_R = ω_R R_w, m/s.
    pub v_r: f64,
    /// ⟨M_R⟩ (= M_L in torque mode), N·m.
    pub torque: f64,
    /// P_m = ⟨M_R⟩ ω_R, W (> 0 motoring).
    pub p_m: f64,
    /// ⟨p_t⟩ (12), W.
    pub p_t: f64,
    /// ⟨p_n⟩ (11), W: zero up to quadrature error.
    pub p_n: f64,
    /// η_S/R = P_m/⟨p_t⟩ (11); the bare ratio outside motoring, 0 if ⟨p_t⟩ = 0.
    pub eta: f64,
    /// w_R at axial equilibrium, m.
    pub w_r: f64,
    /// ⟨k x0⟩ over the period, rad (k x0 itself for an ideal wave).
    pub kx0: f64,
    /// ⟨F_Rz⟩, N (= F_N up to the equilibrium tolerance).
    pub f_rz: f64,
    /// P_m > 0 and ⟨p_t⟩ > 0: the contact converts input power into output.
    pub motoring: bool,
    /// Calls of `period_average` used (excluding the equilibrium).
    pub averages: usize,
}

/// Direction in which the wave drives the rotor: −sgn(ŵ1 ŵ2 sin φm)
/// (−1 for φm = +90°), 0 for a standing wave.
pub fn driving_direction(exc: &Sinusoidal) -> f64 {
    let s = exc.w1_hat * exc.w2_hat * exc.phi_m.sin();
    if s > 0.0 {
        -1.0
    } else if s < 0.0 {
        1.0
    } else {
        0.0
    }
}

fn check(p: &ContactParams, exc: &Sinusoidal, f_n: f64) -> Result<(), PhysicsError> {
    for (name, v) in [
        ("n", p.n),
        ("a", p.a),
        ("c_N/k", p.cn_k),
        ("R_w", p.r_w),
        ("f_s", exc.f_s),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(PhysicsError::OutOfRange(name, v));
        }
    }
    for (name, v) in [
        ("mu", p.mu),
        ("v_lock", p.v_lock),
        ("w1_hat", exc.w1_hat),
        ("w2_hat", exc.w2_hat),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(PhysicsError::OutOfRange(name, v));
        }
    }
    if !exc.phi_m.is_finite() {
        return Err(PhysicsError::OutOfRange("phi_m", exc.phi_m));
    }
    if !(f_n.is_finite() && f_n >= 0.0) {
        return Err(PhysicsError::OutOfRange("F_N", f_n));
    }
    Ok(())
}

/// The steady operating point of the averaged model for excitation `exc`,
/// axial force `f_n` (N) and either a load torque or a speed.
pub fn steady_state(
    p: &ContactParams,
    exc: &Sinusoidal,
    f_n: f64,
    op: Operating,
) -> Result<SteadyState, PhysicsError> {
    check(p, exc, f_n)?;
    let w_r = axial_equilibrium(p, &Excitation::Sinusoidal(*exc), f_n)?;
    let mut calls = 0usize;
    let omega_r = match op {
        Operating::Speed(w) => {
            if !w.is_finite() {
                return Err(PhysicsError::OutOfRange("omega_R", w));
            }
            w
        }
        Operating::Torque(m_l) => speed_for_torque(p, exc, f_n, w_r, m_l, &mut calls)?,
    };
    let r = period_average_report(p, exc, w_r, omega_r);
    calls += 1;
    let a = r.avg;
    let p_m = a.m_r * omega_r;
    let eta = if a.p_t != 0.0 { p_m / a.p_t } else { 0.0 };
    Ok(SteadyState {
        omega_r,
        v_r: omega_r * p.r_w,
        torque: a.m_r,
        p_m,
        p_t: a.p_t,
        p_n: a.p_n,
        eta,
        w_r,
        kx0: r.kx0_mean,
        f_rz: a.f_rz,
        motoring: p_m > 0.0 && a.p_t > 0.0,
        averages: calls,
    })
}

/// ω_R with ⟨M_R⟩(ω_R) = M_L: Illinois false position on the monotone
/// characteristic, inside a bracket of all-braking speeds.
fn speed_for_torque(
    p: &ContactParams,
    exc: &Sinusoidal,
    f_n: f64,
    w_r: f64,
    m_l: f64,
    calls: &mut usize,
) -> Result<f64, PhysicsError> {
    if !m_l.is_finite() {
        return Err(PhysicsError::OutOfRange("M_L", m_l));
    }
    let m_lim = p.mu * f_n * p.r_w;
    if m_l.abs() > m_lim * (1.0 + 1e-9) {
        // Beyond the Coulomb limit of the whole contact: the rotor accelerates
        // for ever, there is no steady state.
        return Err(PhysicsError::OutOfRange("M_L", m_l));
    }
    let mut g = |w: f64| {
        *calls += 1;
        period_average_report(p, exc, w_r, w).avg.m_r - m_l
    };
    // Beyond the fastest surface point every contact point brakes (case 5a).
    let (w_min, _) = amplitude_range(exc);
    let sq = exc.w1_hat * exc.w1_hat + exc.w2_hat * exc.w2_hat - w_min * w_min;
    let v_max = p.a * p.k() * exc.omega_s() * sq.max(0.0).sqrt();
    let mut om = 1.01 * v_max.max(p.v_lock) / p.r_w + 1e-12;
    let tol_m = 1e-10 * m_lim.max(f64::MIN_POSITIVE);
    let (mut a, mut b) = (-om, om);
    let (mut ga, mut gb) = (g(a), g(b));
    let mut grow = 0;
    while !(ga >= -tol_m && gb <= tol_m) {
        grow += 1;
        if grow > 30 {
            return Err(PhysicsError::NoConvergence(
                "steady speed",
                format!("no bracket for M_L = {m_l}"),
            ));
        }
        om *= 4.0;
        a = -om;
        b = om;
        ga = g(a);
        gb = g(b);
    }
    if ga.abs() <= tol_m && gb.abs() <= tol_m {
        // Zero load on a contact that transmits no torque (lifted off).
        return Ok(0.0);
    }
    if gb.abs() <= tol_m {
        // M_L = −μ F_N R_w: flat up to +∞ (all braking, or all driving for
        // q < π/2); return where the flat range begins.
        return Ok(flat_edge(&mut g, a, b, tol_m, true));
    }
    if ga.abs() <= tol_m {
        return Ok(flat_edge(&mut g, a, b, tol_m, false));
    }
    // Invariant: a < b, ga > 0 > gb.
    roots::illinois(&mut g, a, ga, b, gb, 200, |_, gx, a, b| {
        gx.abs() <= tol_m || (b - a) <= 1e-12 * om
    })
    .map_err(|x| {
        PhysicsError::NoConvergence(
            "steady speed",
            format!("M_L = {m_l}, bracket [{a}, {b}], last {x}"),
        )
    })
}

/// Edge of the flat range of a non-increasing g at its level 0: bisection
/// for inf{ω : g(ω) ≤ tol} (`upper`: flat towards b) or sup{ω : g(ω) ≥ −tol}.
fn flat_edge<G: FnMut(f64) -> f64>(
    g: &mut G,
    mut a: f64,
    mut b: f64,
    tol: f64,
    upper: bool,
) -> f64 {
    for _ in 0..60 {
        let x = 0.5 * (a + b);
        let gx = g(x);
        let in_flat = if upper { gx <= tol } else { gx >= -tol };
        if in_flat == upper {
            b = x;
        } else {
            a = x;
        }
        if b - a <= 1e-12 * (a.abs() + b.abs()) {
            break;
        }
    }
    if upper {
        b
    } else {
        a
    }
}
