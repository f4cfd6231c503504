//! Brute-force reference for the tangentially compliant contact layer
//! (docs/contact-model.md §11), written independently of
//! `usm_contact_physics::compliant`: it uses nothing of the crate but
//! `ContactParams`' fields.
//!
//! Many discrete layer elements are fixed on the rotor, equally spaced over
//! one wavelength of the rotor's arc (the field is λ-periodic in x̂, so one
//! wavelength with its neighbours' copies is the whole layer). They are
//! stepped in the STATOR frame over carrier periods: element j sits at
//! x̂_j(t) = ξ_j + v_R t. The stator field at its root comes straight from
//! the paper's modes (1), (2) with sinusoidal amplitudes:
//!
//!   w1 = ŵ1 sin ω_s t,  w2 = ŵ2 sin(ω_s t + φm)
//!   w(x̂, t) = w1 sin kx̂ + w2 cos kx̂,  v_h = −a k (ẇ1 cos kx̂ − ẇ2 sin kx̂)
//!
//! Normal spring: p = c_N max(0, w − w_R). Tangential spring c_T with tip
//! deflection u, τ = c_T u on the rotor. One step of length Δt (return
//! mapping, the closest-point projection of 1-D rate-independent friction):
//!
//!   u_trial = u + ½(s_old + s_new) Δt,       s = v_h − v_R   (stick predictor)
//!   u_new   = clamp(u_trial, −μ p_new / c_T, μ p_new / c_T)   (slip corrector)
//!
//! An element out of contact (p_new = 0) is reset to u = 0 by the same
//! clamp. The dissipated energy of a step is the Coulomb force times the
//! slip, μ ½(p_old + p_new) |u_trial − u_new|: booked independently of the power
//! outputs, so that the energy balance p_t = M_R ω_R + loss + dE/dt is a
//! check of the scheme, not an identity of it.
//!
//! Outputs are sampled at the step ends and averaged over the last period
//! (rectangle rule = trapezoid rule for a periodic integrand).
#![allow(dead_code)]
use std::f64::consts::PI;
use usm_contact_physics::ContactParams;

/// Resolution of a reference run.
#[derive(Debug, Clone, Copy)]
pub struct Resolution {
    /// Layer elements per wavelength.
    pub elements: usize,
    /// Time steps per carrier period.
    pub steps: usize,
    /// Periods run before the averaged one (the layer starts undeflected).
    pub warmup: usize,
}

/// Period averages of a reference run, SI units.
#[derive(Debug, Clone, Copy, Default)]
pub struct RefAverages {
    pub f_rz: f64,
    pub m_r: f64,
    pub p_t: f64,
    pub p_n: f64,
    /// Fundamentals of the modal forces on the phase ω_s t (both modes),
    /// F_di ≈ f_di_cos cos ω_s t + f_di_sin sin ω_s t.
    pub f_d1_cos: f64,
    pub f_d1_sin: f64,
    pub f_d2_cos: f64,
    pub f_d2_sin: f64,
    /// Mean friction loss (Coulomb force × slip per step), W.
    pub loss: f64,
    /// Change of the stored elastic energy over the averaged period, J.
    pub stored_change: f64,
    /// Mean stick length over mean contact length.
    pub stick_fraction: f64,
    /// ⟨M_R⟩ of the last warm-up period minus that of the averaged one.
    pub m_r_period_change: f64,
}

/// The operating state the reference is run at (all held).
#[derive(Debug, Clone, Copy)]
pub struct RefState {
    pub w1_hat: f64,
    pub w2_hat: f64,
    pub phi_m: f64,
    pub f_s: f64,
    pub w_r: f64,
    pub omega_r: f64,
    /// c_T/k, N/m, so that c_T = c_T/k · k (as c_N).
    pub ct_k: f64,
}

struct Element {
    /// sin kξ, cos kξ of the element's label.
    s0: f64,
    c0: f64,
    u: f64,
    s_old: f64,
    p_old: f64,
}

/// The stator field at one root at time t.
struct Field {
    delta: f64,
    v_h: f64,
    w_dot: f64,
    /// sin kx̂, cos kx̂.
    skx: f64,
    ckx: f64,
}

struct Modes {
    w1: f64,
    w2: f64,
    w1d: f64,
    w2d: f64,
}

fn modes(st: &RefState, t: f64) -> Modes {
    let ws = 2.0 * PI * st.f_s;
    let (s1, c1) = (ws * t).sin_cos();
    let (s2, c2) = (ws * t + st.phi_m).sin_cos();
    Modes {
        w1: st.w1_hat * s1,
        w2: st.w2_hat * s2,
        w1d: st.w1_hat * ws * c1,
        w2d: st.w2_hat * ws * c2,
    }
}

fn field(p: &ContactParams, st: &RefState, m: &Modes, skx: f64, ckx: f64) -> Field {
    let ak = p.a * p.n / p.r_w;
    Field {
        delta: m.w1 * skx + m.w2 * ckx - st.w_r,
        v_h: -ak * (m.w1d * ckx - m.w2d * skx),
        w_dot: m.w1d * skx + m.w2d * ckx,
        skx,
        ckx,
    }
}

/// Sums over the elements at one sample time (per wavelength, times n):
/// the instantaneous outputs, SI units (loss: the last step's mean rate).
#[derive(Default, Clone, Copy, Debug)]
pub struct Sample {
    pub f_rz: f64,
    pub m_r: f64,
    pub p_t: f64,
    pub p_n: f64,
    pub f_d1: f64,
    pub f_d2: f64,
    pub loss: f64,
    pub stored: f64,
    /// Elements in contact and elements sticking (counts).
    pub contact: f64,
    pub stick: f64,
}

/// One return-mapping step of every element to time t; the sums at t.
fn step(
    p: &ContactParams,
    st: &RefState,
    els: &mut [Element],
    t: f64,
    dt: f64,
    first: bool,
) -> Sample {
    let k = p.n / p.r_w;
    let (c_n, c_t) = (p.cn_k * k, st.ct_k * k);
    let v_r = st.omega_r * p.r_w;
    let m = modes(st, t);
    let (sk, ck) = (k * v_r * t).sin_cos();
    let dxi = 2.0 * PI / k / els.len() as f64;
    let mut out = Sample::default();
    for e in els.iter_mut() {
        let (skx, ckx) = (e.s0 * ck + e.c0 * sk, e.c0 * ck - e.s0 * sk);
        let f = field(p, st, &m, skx, ckx);
        let s_new = f.v_h - v_r;
        let pr = c_n * f.delta.max(0.0);
        let lim = p.mu * pr / c_t;
        let trial = if first {
            0.0
        } else {
            e.u + 0.5 * (e.s_old + s_new) * dt
        };
        e.u = trial.clamp(-lim, lim);
        e.s_old = s_new;
        let tau = c_t * e.u;
        // The Coulomb force at the step's middle times the slip.
        out.loss += p.mu * 0.5 * (pr + e.p_old) * (trial - e.u).abs();
        e.p_old = pr;
        out.stored += 0.5 * c_t * e.u * e.u;
        if pr > 0.0 {
            out.contact += 1.0;
            if trial.abs() <= lim {
                out.stick += 1.0;
            }
        }
        out.f_rz += pr;
        out.m_r += tau;
        out.p_t += f.v_h * tau;
        out.p_n += pr * f.w_dot;
        let ak = p.a * k;
        out.f_d1 += -pr * f.skx + ak * tau * f.ckx;
        out.f_d2 += -pr * f.ckx - ak * tau * f.skx;
    }
    let w = p.n * dxi;
    for v in [
        &mut out.f_rz,
        &mut out.m_r,
        &mut out.p_t,
        &mut out.p_n,
        &mut out.f_d1,
        &mut out.f_d2,
        &mut out.stored,
    ] {
        *v *= w;
    }
    out.m_r *= p.r_w;
    out.loss *= w / dt;
    out
}

/// Period averages of the compliant layer at a held state.
pub fn simulate(p: &ContactParams, st: &RefState, res: Resolution) -> RefAverages {
    simulate_with_series(p, st, res, None)
}

/// [`simulate`], also pushing (t, outputs at t) at every step of the
/// averaged period into `series`.
pub fn simulate_with_series(
    p: &ContactParams,
    st: &RefState,
    res: Resolution,
    mut series: Option<&mut Vec<(f64, Sample)>>,
) -> RefAverages {
    let k = p.n / p.r_w;
    let mut els: Vec<Element> = (0..res.elements)
        .map(|j| {
            let (s0, c0) = (k * (j as f64 + 0.5) * 2.0 * PI / k / res.elements as f64).sin_cos();
            Element {
                s0,
                c0,
                u: 0.0,
                s_old: 0.0,
                p_old: 0.0,
            }
        })
        .collect();
    let period = 1.0 / st.f_s;
    let dt = period / res.steps as f64;
    step(p, st, &mut els, 0.0, dt, true);
    let mut m_r_prev = 0.0;
    let mut stored_start = 0.0;
    let mut acc = RefAverages::default();
    let (mut contact, mut stick) = (0.0, 0.0);
    let ws = 2.0 * PI * st.f_s;
    for per in 0..=res.warmup {
        let mut m_r_sum = 0.0;
        for i in 1..=res.steps {
            let t = (per * res.steps + i) as f64 * dt;
            let s = step(p, st, &mut els, t, dt, false);
            m_r_sum += s.m_r;
            if per == res.warmup {
                if let Some(v) = series.as_deref_mut() {
                    v.push((t, s));
                }
                let (sn, cs) = (ws * t).sin_cos();
                acc.f_rz += s.f_rz;
                acc.m_r += s.m_r;
                acc.p_t += s.p_t;
                acc.p_n += s.p_n;
                acc.loss += s.loss;
                acc.f_d1_cos += 2.0 * s.f_d1 * cs;
                acc.f_d1_sin += 2.0 * s.f_d1 * sn;
                acc.f_d2_cos += 2.0 * s.f_d2 * cs;
                acc.f_d2_sin += 2.0 * s.f_d2 * sn;
                contact += s.contact;
                stick += s.stick;
                if i == res.steps {
                    acc.stored_change = s.stored - stored_start;
                }
            } else if per + 1 == res.warmup && i == res.steps {
                stored_start = s.stored;
            }
        }
        if per + 1 == res.warmup {
            m_r_prev = m_r_sum / res.steps as f64;
        }
    }
    let inv = 1.0 / res.steps as f64;
    for v in [
        &mut acc.f_rz,
        &mut acc.m_r,
        &mut acc.p_t,
        &mut acc.p_n,
        &mut acc.loss,
        &mut acc.f_d1_cos,
        &mut acc.f_d1_sin,
        &mut acc.f_d2_cos,
        &mut acc.f_d2_sin,
    ] {
        *v *= inv;
    }
    acc.stick_fraction = if contact > 0.0 { stick / contact } else { 0.0 };
    acc.m_r_period_change = m_r_prev - acc.m_r;
    acc
}
