//! The compliant layer's instantaneous outputs at a carrier phase for any
//! sinusoidal excitation (docs/contact-model.md §11.7): the periodic field
//! of `periodic` at one instant.
//!
//! With w_R and ω_R held, the field at the instant t (carrier phase
//! θ = ω_s t) is that of the elements then on the contact arc, each in the
//! state its passage since it left the trough has brought it to. The
//! element at the wave-frame angle π + Θ past the trough left it at the t_c
//! with Θ(t_c) = |θ_e(t) − θ_e(t_c)|, θ_e = k v_R t − φ(t) (φ the crest's
//! phase, unwrapped): Θ grows monotonically as t_c goes back, so each
//! contact edge (Θ = π ∓ q, q = k·x0 at t) has one t_c, found by Newton in a
//! bracket. The elements between are uniform in x̂ at t, and
//! dx̂ = ρ(t_c) dt_c with ρ = |θ̇_e(t_c)|/k (as in the average), so
//!
//!   X(t) = n ∫_{t_c(π+q)}^{t_c(π−q)} ρ(t_c) X_element(t_c, t) dt_c,
//!
//! Each element's passage is run from its trough to the next, with its
//! mode changes recorded; the t_c at which an element's mode changes
//! exactly at t (a kink of the integrand, or a jump for the loss and the
//! stick length) are located between [`SCAN`] scan nodes by regula falsi
//! on that change's instant, and the smooth pieces between them are
//! integrated by 6-point Gauss–Legendre ([`PANELS`] panels over the arc).
//! This is quasi-static for a non-ideal wave: it is the field the held
//! state would have, not a history of a varying one. Cost: ~80–130
//! passages, 0.6–7 ms per instant (benches/compliant.rs).
use super::periodic::{carried_passage, recorded_passage, Mode, Setup, Track};
use super::{CompliantContact, Layer};
use crate::contact::evaluate as rigid_evaluate;
use crate::excitation::Sinusoidal;
use crate::params::ContactParams;
use crate::PhysicsError;
use std::f64::consts::{PI, TAU};

/// Gauss panels over the contact arc.
pub const PANELS: usize = 4;

const GL_X: [f64; 3] = [
    0.238_619_186_083_196_9,
    0.661_209_386_466_264_5,
    0.932_469_514_203_152,
];
const GL_W: [f64; 3] = [
    0.467_913_934_572_691,
    0.360_761_573_048_138_6,
    0.171_324_492_379_170_4,
];

/// The crest's phase φ(t) = atan2(w1, w2), unwrapped: φ − s·ω_s t
/// (s = sgn sin φm) vanishes at every multiple of π of the carrier phase and
/// stays within (−π, π) between, so it is the wrapped difference.
fn crest_phase(exc: &Sinusoidal, t: f64) -> f64 {
    let s = exc.phi_m.sin().signum();
    let theta = exc.omega_s() * t;
    let m = exc.carrier().at_phase(theta);
    let phi0 = if s > 0.0 { 0.0 } else { PI };
    let base = phi0 + s * theta;
    let d = (m.w1.atan2(m.w2) - base).rem_euclid(TAU);
    base + if d > PI { d - TAU } else { d }
}

/// Θ(t_c) for the instant t: the wave-frame angle the element leaving the
/// trough at t_c has travelled by t.
fn travelled(su: &Setup, exc: &Sinusoidal, t: f64, t_c: f64) -> f64 {
    (su.kappa * (t - t_c) - (crest_phase(exc, t) - crest_phase(exc, t_c))).abs()
}

/// The t_c < t with Θ(t_c) = target (0 < target < 2π): Newton with
/// dΘ/dt_c = −|θ̇_e(t_c)| inside the bracket [t − 2π/min|θ̇_e|, t].
fn start_of(su: &Setup, exc: &Sinusoidal, t: f64, target: f64) -> f64 {
    let slowest = su.cross.abs() / (su.w_max * su.w_max) - su.kappa.abs();
    let (mut lo, mut hi) = (t - TAU / slowest, t);
    let mut x = t - target / su.rate(t).abs();
    for _ in 0..60 {
        if !(x > lo && x < hi) {
            x = 0.5 * (lo + hi);
        }
        let f = travelled(su, exc, t, x) - target;
        if f > 0.0 {
            lo = x;
        } else {
            hi = x;
        }
        let step = f / su.rate(x).abs();
        x += step;
        if step.abs() <= 1e-13 * su.cx.period || hi - lo <= 1e-13 * su.cx.period {
            break;
        }
    }
    x
}

/// Sums over the arc's elements: ∫τ, ∫v_h τ, ∫F_d1, ∫F_d2, loss, stick
/// length, contact length (per unit n, densities ρ included).
type Arc = [f64; 7];

/// One element's passage, run from the trough at t_c to the next trough,
/// with its modes and their changes.
struct Run {
    tr: Track,
    rate: f64,
    rec: Vec<(f64, Mode)>,
}

impl Run {
    fn new(su: &Setup, t_c: f64) -> Result<Self, PhysicsError> {
        let (tr, full_at_trough) = su.track(t_c);
        let rate = su.rate(t_c);
        let period = su.cx.period;
        let end = t_c + period - su.kappa * period / rate;
        let y_c = if full_at_trough {
            carried_passage(&su.cx, &tr, end, su.w_max)?.1
        } else {
            0.0
        };
        let mut rec = Vec::with_capacity(12);
        recorded_passage(&su.cx, &tr, y_c, end, Some(&mut rec))?;
        Ok(Run { tr, rate, rec })
    }

    /// How many mode changes the element has been through by t.
    fn changes_by(&self, t: f64) -> usize {
        self.rec[1..].iter().take_while(|r| r.0 <= t).count()
    }

    /// The instant of its change j (0-based), if it has one.
    fn change(&self, j: usize) -> Option<f64> {
        self.rec.get(j + 1).map(|r| r.0)
    }

    fn mode_at(&self, t: f64) -> Mode {
        if t < self.rec[0].0 {
            return Mode::Out;
        }
        self.rec[self.changes_by(t)].1
    }

    /// The element's contribution at t, times `weight` (dt_c).
    fn add(&self, su: &Setup, t: f64, out: &mut Arc, weight: f64) {
        let mode = self.mode_at(t);
        let pt = self.tr.at(t);
        let y = mode.y(&self.tr, &pt);
        let w = weight * self.rate.abs() / su.k;
        let tau = su.cx.mu_cn * y;
        let pr = su.cx.c_n * pt.delta.max(0.0);
        let ak = su.cx.p.a * su.k;
        out[0] += w * tau;
        out[1] += w * pt.v_h * tau;
        out[2] += w * (-pr * pt.skx + ak * tau * pt.ckx);
        out[3] += w * (-pr * pt.ckx - ak * tau * pt.skx);
        match mode {
            // τ (v_h − v_tip), v_tip = v_R + u̇ and u̇ = σ δ̇/K on the limit.
            Mode::Slip(sg) => {
                let slip = sg * (pt.v_h - self.tr.v_r) - pt.delta_dot / self.tr.k_stick;
                out[4] += w * su.cx.mu_cn * pt.delta * slip;
            }
            Mode::Stick { .. } => out[5] += w,
            Mode::Out => {}
        }
        if pr > 0.0 {
            out[6] += w;
        }
    }
}

/// The t_c in (a, b) at which the element's change j falls at t (the
/// elements leaving before it have been through it by t, those after have
/// not): regula falsi on e_j(t_c) − t (smooth in t_c), bisection where a
/// passage lacks that change, in the bracket.
fn boundary(su: &Setup, t: f64, j: usize, a: &Run, b: &Run) -> Result<f64, PhysicsError> {
    let (mut lo, mut hi) = (a.tr.t_c, b.tr.t_c);
    let mut g_lo = a.change(j).map(|e| e - t);
    let mut g_hi = b.change(j).map(|e| e - t);
    let tol = 1e-10 * su.cx.period;
    for _ in 0..60 {
        let x = match (g_lo, g_hi) {
            (Some(l), Some(h)) if h > l => lo + (hi - lo) * (-l) / (h - l),
            _ => 0.5 * (lo + hi),
        };
        let x = if x > lo && x < hi { x } else { 0.5 * (lo + hi) };
        let r = Run::new(su, x)?;
        let g = r.change(j).map(|e| e - t);
        if r.changes_by(t) > j {
            lo = x;
            g_lo = g;
        } else {
            hi = x;
            g_hi = g;
        }
        if hi - lo <= tol || g.is_some_and(|g| g.abs() <= 1e-3 * tol) {
            return Ok(x);
        }
    }
    Ok(0.5 * (lo + hi))
}

/// Scan nodes over the arc on which the mode changes are detected: a zone
/// that covers t for a narrower range of t_c than their spacing is missed
/// (measured: 9 and 17 nodes left up to 2.4 of the tolerance in M_R, 33
/// up to 1.3, 65 up to 0.9, tests/compliant_instant.rs).
pub const SCAN: usize = 65;

/// ∫ over t_c in (far, near) of the elements' contributions at t: the
/// instants where an element's mode changes at t located between scan
/// nodes, Gauss on the smooth pieces between them.
fn integrate_arc(
    su: &Setup,
    t: f64,
    far: f64,
    near: f64,
    panels: usize,
) -> Result<Arc, PhysicsError> {
    let width = near - far;
    let inset = 1e-9 * width;
    let mut runs = Vec::with_capacity(SCAN);
    for i in 0..SCAN {
        let x = far + inset + (width - 2.0 * inset) * i as f64 / (SCAN - 1) as f64;
        runs.push(Run::new(su, x)?);
    }
    let mut cuts = vec![far];
    for pair in runs.windows(2) {
        let (na, nb) = (pair[0].changes_by(t), pair[1].changes_by(t));
        let mut found = Vec::new();
        for j in nb..na {
            found.push(boundary(su, t, j, &pair[0], &pair[1])?);
        }
        found.sort_by(f64::total_cmp);
        cuts.extend(found);
    }
    cuts.push(near);
    let mut arc: Arc = [0.0; 7];
    for piece in cuts.windows(2) {
        let (a, b) = (piece[0], piece[1]);
        let n = ((panels as f64 * (b - a) / width).ceil() as usize).max(1);
        let h = (b - a) / n as f64;
        for k in 0..n {
            let mid = a + (k as f64 + 0.5) * h;
            for (x, w) in GL_X.iter().zip(GL_W) {
                for t_c in [mid - 0.5 * h * x, mid + 0.5 * h * x] {
                    Run::new(su, t_c)?.add(su, t, &mut arc, 0.5 * h * w);
                }
            }
        }
    }
    Ok(arc)
}

/// The compliant law's outputs at the carrier phase θ (rad) with w_R (m)
/// and ω_R (rad/s) held, by the passages (any sinusoidal excitation, full
/// contact included); `panels` Gauss panels over the contact arc.
pub fn evaluate(
    p: &ContactParams,
    layer: &Layer,
    exc: &Sinusoidal,
    theta: f64,
    w_r: f64,
    omega_r: f64,
    panels: usize,
) -> Result<CompliantContact, PhysicsError> {
    let Some(mut su) = Setup::new(p, layer, exc, w_r, omega_r)? else {
        return Ok(CompliantContact::default());
    };
    // The search for the passage starts whose mode changes fall at t
    // compares change instants of neighbouring passages: they need the
    // zone ends to rounding (with the average's stop, 1e-6 of the bracket,
    // the stick fraction was off by 0.037 at one state of the tests).
    su.cx.zone_tol = 1e-9;
    let theta = theta.rem_euclid(TAU);
    let t = theta / su.omega_s;
    let m = exc.carrier().at_phase(theta);
    let rigid = rigid_evaluate(p, &m, w_r, omega_r);
    let w_hat = m.w1.hypot(m.w2);
    if w_r >= w_hat {
        return Ok(CompliantContact::default());
    }
    // The arc: Θ ∈ (π − q, π + q), or the whole passage in full contact.
    let (near, far) = if w_r > -w_hat {
        let q = (w_r / w_hat).acos();
        (start_of(&su, exc, t, PI - q), start_of(&su, exc, t, PI + q))
    } else {
        (t, start_of(&su, exc, t, TAU))
    };
    let arc = integrate_arc(&su, t, far, near, panels)?;
    let n = p.n;
    Ok(CompliantContact {
        f_rz: rigid.f_rz,
        m_r: n * p.r_w * arc[0],
        p_t: n * arc[1],
        p_n: rigid.p_n,
        f_d1: n * arc[2],
        f_d2: n * arc[3],
        friction_loss: n * arc[4],
        stick_fraction: if arc[6] > 0.0 { arc[5] / arc[6] } else { 0.0 },
        kx0: rigid.kx0,
    })
}
