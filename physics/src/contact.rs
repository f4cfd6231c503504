//! Instantaneous contact for the general non-ideal wave (docs/contact-model.md
//! §2–§5; eq. 3–8, 12), in closed form: no loop over x, no allocation.
//!
//! # Frame and integrals
//!
//! Everything is integrated in the wave phase θ = k·x, so `c_N dx = (c_N/k) dθ`.
//! The atan2 frame of §2 (φ = atan2(w1, w2), β = atan2(ẇ2, ẇ1), ψ = φ + β) is
//! used through its sines and cosines only (sin φ = w1/ŵ, …), which is the same
//! frame without its singular cases: ŵ = 0 gives φ = 0, R = 0 gives β = 0.
//! The contact zone is Z = [−q, q], q = k·x0; the slip s = v_h − v_R with
//! v_h = −v̂_h cos(θ + ψ) changes sign only at the stick points, which split Z
//! into at most three intervals; each is integrated with the antiderivatives
//! of §4. The modal forces (§5) use cos(θ+φ) = cos(θ+ψ)cos β + sin(θ+ψ)sin β,
//! so only ∫δ, ∫δ cos(θ+ψ), ∫δ sin(θ+ψ) are needed per interval.
//!
//! # Case mapping (paper's cases 1–5b)
//!
//! In the paper's frame (4), (5), `v_h = d_sp v̂_h cos(θ + kx_c)` with
//! kx_c ∈ (−π/2, π/2]; the paper's "driving" zone (τ has the sign d_sp) is the
//! arc D = [θ_l, θ_r] = [−kx_c − α, −kx_c + α], α = acos(d_sp v_R / v̂_h)
//! ∈ (0, π). θ_l is the left stick point (the paper's −x_sl·k), θ_r the right
//! one (x_sr·k). Because |kx_c| ≤ π/2, θ_l ∈ [−3π/2, π/2), θ_r ∈ [−π/2, 3π/2),
//! and the paper's inequalities become, tested in this order:
//!
//! | case | condition | pattern along Z (D drive, B brake) |
//! |---|---|---|
//! | 5a | \|v_R\| ≥ v̂_h (incl. tangency, a double root, no split) | B |
//! | 1  | θ_l ≥ −q and θ_r ≤ q | B D B |
//! | 2b | θ_l < −(2π − q): θ_l's image θ_l + 2π lies in Z | D B D |
//! | 3b | θ_r > 2π − q: θ_r's image θ_r − 2π lies in Z | D B D |
//! | 5b | θ_r < −q or θ_l > q | B |
//! | 2a | θ_l < −q and θ_r < q | D B |
//! | 4  | θ_l < −q and θ_r ≥ q | D |
//! | 3a | −q ≤ θ_l < q (so θ_r > q) | B D |
//! | 5b | θ_l = q (the tie the paper leaves open) | B |
//!
//! That is: the case is the drive/brake pattern of Z, and D B D is 2b when
//! the left stick point is the one that wrapped into Z from the adjoining
//! contact (the drive arc leans left, kx_c > 0), 3b when the right one did.
//! A direct stick point counts as inside on the closed Z, an image only on
//! the open Z, exactly as the paper's ≤ / < say. With full contact
//! (q = π, w_R ≤ −ŵ) the same tests give 1, 2b or 3b only. R = 0 is
//! `NoVibration`; w_R ≥ ŵ is `LiftOff`. `stick_points` lists the sign changes
//! of s in Z (a tangency is none), ascending, in (−π, π].
//!
//! # Self-locking (§4, degenerate case R → 0)
//!
//! With λ = clamp(v̂_h / v_lock, 0, 1), the tangential stress is
//! τ = λ·μ p sgn(s) + (1 − λ)·μ p sat(−v_R / v_lock). For v̂_h ≥ v_lock the
//! result is pure Coulomb, bit for bit; at R = 0 it is a slip band of width
//! v_lock: M_R = μ F_Rz R_w sat(−v_R / v_lock), so a still stator holds up to
//! μ F_N R_w with a creep ≤ v_lock / R_w and M_R is continuous in ω_R and in R.
//! M_R, p_t, F_d1, F_d2 are linear in τ, so the power identity of §5 holds for
//! the blend. Friction still only dissipates, though the regularised part
//! alone need not (its τ ignores v_h): with X = ∫ p s, the Coulomb part gives
//! ∫ p|s| ≥ |X|, the regularised part σ X with σ = sat(−v_R/v_lock); where
//! σ X < 0 one has |v_R| < v̂_h < v_lock, so |σ| < λ and
//! λ|X| + (1 − λ)σX ≥ |X|(λ − (1 − λ)λ) ≥ 0.
//!
//! # Conditioning
//!
//! Near lift-off (q → 0) the integrals are differences of O(ŵ q) terms and
//! lose relative precision like eps/q²; their absolute error stays at
//! eps·n(c_N/k)ŵ.
//!
//! # Files
//!
//! - this one: the outputs of one instant ([`Contact`], [`evaluate`],
//!   [`forces`]), the stick points, the cases and the signed sums of §4,
//!   the self-locking blend, the outputs of §3 and §5;
//! - `frame.rs`: the §2 wave frame and the directions of the modal motion
//!   ([`Directions`]);
//! - `integrand.rs`: what the period average integrates ([`Loads`], [`loads`]
//!   with its case-1 path, [`wave_parts`]).

mod frame;
mod integrand;

pub use frame::{directions, directions_with, Directions};
pub use integrand::{loads, wave_parts, Loads};

use super::params::ContactParams;
use frame::{frame, Frame};
use std::f64::consts::{PI, TAU};

/// The stator's modal motion at one instant (eq. 1, 2): modal amplitudes
/// w1 (sine mode), w2 (cosine mode), m, and their velocities, m/s.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ModalMotion {
    pub w1: f64,
    pub w2: f64,
    pub w1_dot: f64,
    pub w2_dot: f64,
}

/// The paper's contact cases (by where the stick points fall), plus the
/// two cases the paper does not number. The exact mapping is in the module
/// docs.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash)]
pub enum ContactCase {
    /// No contact: w_R ≥ ŵ (rotor lifted off).
    #[default]
    LiftOff,
    /// Case 1: both stick points inside the contact: brake–drive–brake.
    Case1,
    /// Case 2a: left stick point outside, one driving and one braking zone.
    Case2a,
    /// Case 2b: left stick point shifted into the adjoining contact region.
    Case2b,
    /// Case 3a: counterpart of 2a, right stick point outside.
    Case3a,
    /// Case 3b: counterpart of 2b.
    Case3b,
    /// Case 4: no stick point inside, the whole contact drives.
    Case4,
    /// Case 5a: |v_R| > v̂_h, no stick points at all: the whole contact brakes.
    Case5a,
    /// Case 5b: both stick points on one side outside the contact: brakes only.
    Case5b,
    /// No horizontal surface motion (R = 0): the self-locking treatment applies.
    NoVibration,
}

/// Everything one instantaneous evaluation gives (SI units).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Contact {
    /// F_Rz, axial contact force (9), N.
    pub f_rz: f64,
    /// M_R, driving torque on the rotor (8), N·m.
    pub m_r: f64,
    /// p_t, tangential input power (12), W.
    pub p_t: f64,
    /// p_n, normal input power (11), W.
    pub p_n: f64,
    /// F_d1, modal reaction force on the sine mode (§5), N.
    pub f_d1: f64,
    /// F_d2, modal reaction force on the cosine mode (§5), N.
    pub f_d2: f64,
    /// ŵ = √(w1² + w2²), m.
    pub w_hat: f64,
    /// v̂_h = a k √(ẇ1² + ẇ2²), m/s.
    pub v_h_hat: f64,
    /// k·x0, half contact length in wave phase, rad (0 lifted off, π full contact).
    pub kx0: f64,
    /// k·x_c (5), folded into (−π/2, π/2], rad.
    pub kx_c: f64,
    /// d_sp, direction of the surface points (−1, 0, +1), §2.
    pub d_sp: f64,
    /// Stick points inside the contact zone, as wave phase k·x in (−π, π];
    /// only the first `n_stick` entries are meaningful.
    pub stick_points: [f64; 2],
    pub n_stick: u8,
    /// Which of the paper's cases this instant is.
    pub case: ContactCase,
}

/// sgn with sgn(0) = 0 (`f64::signum` gives ±1 at ±0).
#[inline]
fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// One point θ of Z with sin θ, cos θ and u = θ + ψ.
#[derive(Clone, Copy, Default)]
pub(crate) struct Pt {
    pub(crate) th: f64,
    pub(crate) s: f64,
    pub(crate) c: f64,
    su: f64,
    cu: f64,
}

/// The split of Z by the slip's sign at one instant, kept for the exact
/// partial derivatives (`physics::jacobian`): the signed integral of any
/// antiderivative F over Z is `scale·(last·F(q) − first·F(−q) + Σ_j 2·before_j·F(θ_j))`
/// with θ_j = `pts[j].th` (the stick points, j < `n`), the same regrouping
/// `contact` uses. A uniform sign (cases 5a, R = 0) is n = 0,
/// first = last = 1, scale = sgn(−v_R).
#[derive(Clone, Copy, Default)]
pub(crate) struct Split {
    /// q = k·x0 with sin q, cos q (§3).
    pub(crate) q: f64,
    pub(crate) sq: f64,
    pub(crate) cq: f64,
    /// sin φ, cos φ, sin β, cos β of the §2 frame.
    pub(crate) s_phi: f64,
    pub(crate) c_phi: f64,
    pub(crate) s_beta: f64,
    pub(crate) c_beta: f64,
    /// sin α = √(1 − (v_R/v̂_h)²): |∂s/∂θ| = v̂_h sin α at every stick point.
    pub(crate) sa: f64,
    pub(crate) n: usize,
    pub(crate) pts: [Pt; 2],
    pub(crate) before: [f64; 2],
    pub(crate) first: f64,
    pub(crate) last: f64,
    pub(crate) scale: f64,
    /// Coulomb sums Σ sgn(s) ∫ [δ, δ cos(θ+ψ), δ sin(θ+ψ)] dθ before the blend.
    pub(crate) t_coulomb: [f64; 3],
    /// Blend weight λ and slip band sat(−v_R / v_lock) (module docs).
    pub(crate) lam: f64,
    pub(crate) sr: f64,
}

/// The wave's fixed data the antiderivatives need.
#[derive(Clone, Copy)]
struct Wave {
    w_hat: f64,
    w_r: f64,
    s_psi: f64,
    c_psi: f64,
}

impl Wave {
    /// Antiderivatives of §4 in θ (θ0 = ψ): [∫δ, ∫δ cos(θ+ψ), ∫δ sin(θ+ψ)] dθ.
    #[inline]
    fn anti(&self, p: &Pt) -> [f64; 3] {
        let s2 = p.s * p.cu + p.c * p.su; // sin(2θ + ψ)
        let c2 = p.c * p.cu - p.s * p.su; // cos(2θ + ψ)
        [
            self.w_hat * p.s - self.w_r * p.th,
            self.w_hat * (0.5 * p.th * self.c_psi + 0.25 * s2) - self.w_r * p.su,
            self.w_hat * (0.5 * p.th * self.s_psi - 0.25 * c2) + self.w_r * p.cu,
        ]
    }

    /// The point θ of Z given sin θ, cos θ.
    #[inline]
    fn at(&self, th: f64, s: f64, c: f64) -> Pt {
        Pt {
            th,
            s,
            c,
            su: s * self.c_psi + c * self.s_psi,
            cu: c * self.c_psi - s * self.s_psi,
        }
    }
}

/// The paper's case from the stick points θ_l, θ_r and q (module docs).
#[inline]
fn classify(l: f64, r: f64, q: f64) -> ContactCase {
    if l >= -q && r <= q {
        ContactCase::Case1
    } else if l < -(TAU - q) {
        ContactCase::Case2b
    } else if r > TAU - q {
        ContactCase::Case3b
    } else if r < -q || l > q {
        ContactCase::Case5b
    } else if l < -q {
        if r < q {
            ContactCase::Case2a
        } else {
            ContactCase::Case4
        }
    } else if l < q {
        ContactCase::Case3a
    } else {
        ContactCase::Case5b
    }
}

/// Instantaneous contact outputs for modal motion `m`, axial rotor position
/// `w_r` (m) and rotor angular velocity `omega_r` (rad/s).
pub fn evaluate(p: &ContactParams, m: &ModalMotion, w_r: f64, omega_r: f64) -> Contact {
    contact(p, m, w_r, omega_r)
}

/// (F_Rz, M_R) alone, for the rotor dynamics (9), (10) in a solver's
/// right-hand side: the computation of [`evaluate`], inlined here so that the
/// compiler drops every output the rotor does not use (the powers, the modal
/// forces, the diagnostics). Measured: non-ideal Co-Simulation 1.84× → 2.14×
/// real time.
#[inline]
pub fn forces(p: &ContactParams, m: &ModalMotion, w_r: f64, omega_r: f64) -> (f64, f64) {
    let c = contact(p, m, w_r, omega_r);
    (c.f_rz, c.m_r)
}

/// (F_Rz, M_R, p_t, p_n): [`forces`] with the contact's input powers, for
/// the energies a solver integrates along the rotor's motion. The same
/// closed form, so F_Rz and M_R are [`forces`]' to the bit.
#[inline]
pub fn forces_and_powers(
    p: &ContactParams,
    m: &ModalMotion,
    w_r: f64,
    omega_r: f64,
) -> (f64, f64, f64, f64) {
    let c = contact(p, m, w_r, omega_r);
    (c.f_rz, c.m_r, c.p_t, c.p_n)
}

#[inline(always)]
fn contact(p: &ContactParams, m: &ModalMotion, w_r: f64, omega_r: f64) -> Contact {
    contact_split(p, m, w_r, omega_r).0
}

/// [`evaluate`] together with the split of Z it integrated over; the split
/// is only stored, so `evaluate` and `forces` compute exactly as before.
#[inline(always)]
pub(crate) fn contact_split(
    p: &ContactParams,
    m: &ModalMotion,
    w_r: f64,
    omega_r: f64,
) -> (Contact, Split) {
    let f = frame(p, m, omega_r);
    let (w_hat, s_psi, c_psi) = (f.w_hat, f.s_psi, f.c_psi);
    let mut out = Contact {
        w_hat,
        v_h_hat: f.v_hat,
        kx_c: f.kx_c,
        d_sp: f.d_sp,
        ..Contact::default()
    };
    if w_r >= w_hat {
        return (out, Split::default()); // LiftOff: no contact.
    }
    // Half contact length (§3); full contact includes ŵ = 0 with w_R < 0.
    let (q, sq, cq) = if w_r <= -w_hat {
        (PI, 0.0, -1.0)
    } else {
        let c = (w_r / w_hat).clamp(-1.0, 1.0);
        (c.acos(), ((1.0 - c) * (1.0 + c)).sqrt(), c)
    };
    out.kx0 = q;
    let mut sp = Split {
        q,
        sq,
        cq,
        s_phi: f.s_phi,
        c_phi: f.c_phi,
        s_beta: f.s_beta,
        c_beta: f.c_beta,
        first: 1.0,
        last: 1.0,
        ..Split::default()
    };
    // Whole-zone integrals: ∫_Z δ dθ and ∫_Z δ cos θ dθ (δ is even in θ).
    let z0 = 2.0 * (w_hat * sq - w_r * q);
    let n1 = w_hat * (q + sq * cq) - 2.0 * w_r * sq;
    let wave = Wave {
        w_hat,
        w_r,
        s_psi,
        c_psi,
    };
    let mut t = signed_sums(&f, &wave, z0, n1, &mut out, &mut sp);
    // Self-locking blend (module docs): λ = 1 leaves pure Coulomb untouched.
    sp.t_coulomb = t;
    (sp.lam, sp.sr) = self_locking_blend(p, &f, z0, n1, &mut t);
    integrals_to_outputs(p, &f, z0, n1, &t, &mut out);
    (out, sp)
}

/// The self-locking blend (module docs) of the Coulomb sums `t`:
/// τ = λ·Coulomb + (1 − λ)·μp·sat(−v_R/v_lock) with λ = min(v̂_h/v_lock, 1);
/// λ = 1 leaves pure Coulomb untouched. Returns (λ, sat(−v_R/v_lock)), the
/// latter 0 when λ = 1.
#[inline(always)]
fn self_locking_blend(
    p: &ContactParams,
    f: &Frame,
    z0: f64,
    n1: f64,
    t: &mut [f64; 3],
) -> (f64, f64) {
    let lam = if p.v_lock > 0.0 {
        (f.v_hat / p.v_lock).min(1.0)
    } else {
        1.0
    };
    if lam < 1.0 {
        // Here v_lock > 0: the slip band sat(−v_R / v_lock).
        let sr = (-f.v_r / p.v_lock).clamp(-1.0, 1.0);
        let reg = [sr * z0, sr * f.c_psi * n1, sr * f.s_psi * n1];
        for i in 0..3 {
            t[i] = lam * t[i] + (1.0 - lam) * reg[i];
        }
        return (lam, sr);
    }
    (lam, 0.0)
}

/// The stick point θ whose sin, cos of θ + kx_c are (`sv`, `cp`), from sin,
/// cos of kx_c (`s_k`, `c_k`) and d_sp (ψ − kx_c ≡ 0 or π).
#[inline(always)]
fn stick_point(th: f64, sv: f64, cp: f64, s_k: f64, c_k: f64, d_sp: f64) -> Pt {
    Pt {
        th,
        s: sv * c_k - cp * s_k,
        c: cp * c_k + sv * s_k,
        su: -d_sp * sv,
        cu: -d_sp * cp,
    }
}

/// §3 table and §5, times n: the outputs from the zone integrals z0, n1 and
/// the signed tangential sums t.
#[inline(always)]
fn integrals_to_outputs(
    p: &ContactParams,
    f: &Frame,
    z0: f64,
    n1: f64,
    t: &[f64; 3],
    out: &mut Contact,
) {
    let kk = p.n * p.cn_k;
    let mu = p.mu;
    let akmu = p.a * p.k() * mu;
    out.f_rz = kk * z0;
    out.m_r = mu * p.r_w * kk * t[0];
    out.p_t = -mu * f.v_hat * kk * t[1];
    out.p_n = kk * f.r * f.s_psi * n1;
    out.f_d1 = kk * (-f.s_phi * n1 + akmu * (t[1] * f.c_beta + t[2] * f.s_beta));
    out.f_d2 = kk * (-f.c_phi * n1 - akmu * (t[2] * f.c_beta - t[1] * f.s_beta));
}

/// Signed tangential sums Σ sgn(s) ∫ [δ, δ cos(θ+ψ), δ sin(θ+ψ)] dθ over Z,
/// with the case, the stick points and the split recorded.
#[inline(always)]
fn signed_sums(
    f: &Frame,
    wave: &Wave,
    z0: f64,
    n1: f64,
    out: &mut Contact,
    sp: &mut Split,
) -> [f64; 3] {
    let (s_psi, c_psi) = (f.s_psi, f.c_psi);
    if f.v_hat > 0.0 {
        let cp = f.d_sp * f.v_r / f.v_hat;
        if cp.abs() >= 1.0 {
            // |v_R| ≥ v̂_h: s has the sign of −v_R all over Z (tangency: no split).
            out.case = ContactCase::Case5a;
            let sg = sgn(-f.v_r);
            sp.scale = sg;
            [sg * z0, sg * c_psi * n1, sg * s_psi * n1]
        } else {
            split_at_stick_points(f, wave, cp, out, sp)
        }
    } else {
        // R = 0: s = −v_R all over Z (Coulomb; the blend replaces it).
        out.case = ContactCase::NoVibration;
        let sg = sgn(-f.v_r);
        sp.scale = sg;
        [sg * z0, sg * c_psi * n1, sg * s_psi * n1]
    }
}

/// The signed sums when the slip changes sign at stick points (|v_R| < v̂_h).
#[inline(always)]
fn split_at_stick_points(
    f: &Frame,
    wave: &Wave,
    cp: f64,
    out: &mut Contact,
    sp: &mut Split,
) -> [f64; 3] {
    let (q, sq, cq, d_sp) = (sp.q, sp.sq, sp.cq, f.d_sp);
    let alpha = cp.acos();
    let sa = ((1.0 - cp) * (1.0 + cp)).sqrt();
    let (l, rr) = (-f.kx_c - alpha, -f.kx_c + alpha);
    out.case = classify(l, rr, q);
    // sin, cos of kx_c; ψ − kx_c ≡ 0 (d_sp = −1) or π (d_sp = +1).
    let (s_k, c_k) = (-d_sp * f.s_psi, -d_sp * f.c_psi);
    // Stick point with sin, cos of θ + kx_c = (sv, cp).
    let stick = |th: f64, sv: f64| stick_point(th, sv, cp, s_k, c_k, d_sp);
    // Splits of Z with the paper-sign σ' (+1 drive) just before them:
    // θ_l enters D, θ_r leaves it. Direct roots on closed Z, images on open Z.
    let mut pts = [(stick(0.0, 0.0), 0.0); 2];
    let mut n = 0usize;
    if l >= -q && l <= q {
        pts[n] = (stick(l, -sa), -1.0);
        n += 1;
    } else if l + TAU < q {
        pts[n] = (stick(l + TAU, -sa), -1.0);
        n += 1;
    }
    if rr >= -q && rr <= q {
        pts[n] = (stick(rr, sa), 1.0);
        n += 1;
    } else if rr - TAU > -q {
        pts[n] = (stick(rr - TAU, sa), 1.0);
        n += 1;
    }
    if n == 2 && pts[0].0.th > pts[1].0.th {
        pts.swap(0, 1);
    }
    let first = if n > 0 {
        pts[0].1
    } else if l < -q && rr > q {
        1.0
    } else {
        -1.0
    };
    let last = if n == 1 { -first } else { first };
    // Σ σ_i [G(t_i) − G(t_{i−1})] with alternating σ, regrouped per point.
    let g_hi = wave.anti(&wave.at(q, sq, cq));
    let g_lo = wave.anti(&wave.at(-q, -sq, cq));
    let mut t = [0.0; 3];
    for i in 0..3 {
        t[i] = last * g_hi[i] - first * g_lo[i];
    }
    for (j, (pt, before)) in pts.iter().take(n).enumerate() {
        let g = wave.anti(pt);
        for i in 0..3 {
            t[i] += 2.0 * before * g[i];
        }
        // Reported in (−π, π]; only θ = −π at full contact needs folding.
        out.stick_points[j] = if pt.th <= -PI { pt.th + TAU } else { pt.th };
    }
    if n == 2 && out.stick_points[0] > out.stick_points[1] {
        out.stick_points.swap(0, 1);
    }
    out.n_stick = n as u8;
    *sp = Split {
        sa,
        n,
        pts: [pts[0].0, pts[1].0],
        before: [pts[0].1, pts[1].1],
        first,
        last,
        scale: d_sp,
        ..*sp
    };
    // σ' → sgn(s) = d_sp σ'.
    for ti in t.iter_mut() {
        *ti *= d_sp;
    }
    t
}
