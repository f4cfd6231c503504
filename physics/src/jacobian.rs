//! Exact partial derivatives of the instantaneous contact (§2–§5) and of the
//! rotor's right-hand side (9), (10): for the Co-Simulation solver's
//! Jacobian, for `fmi2GetDirectionalDerivative` and for
//! `fmi2GetRealOutputDerivatives` (the outputs' own time derivatives).
//!
//! # Stator-fixed frame
//!
//! The derivatives are taken in the stator's own phase χ = k·x̂ = θ + φ
//! (θ = k·x the wave phase of [`super::contact`]), where every integrand is
//! linear in the variables:
//!
//! - overlap δ = w1 sin χ + w2 cos χ − w_R (= ŵ cos θ − w_R, §3);
//! - slip s = −a k (ẇ1 cos χ − ẇ2 sin χ) − v_R, v_R = ω_R R_w (§2, §3);
//! - the modal forces of §5 need T = Σ sgn(s) ∫ δ·[1, cos χ, sin χ] and the
//!   whole-zone W = ∫_Z δ·[1, cos χ, sin χ]; then F_Rz = n(c_N/k) W₀ (9),
//!   M_R = μ R_w n(c_N/k) T₀ (8), F_d1 = n(c_N/k)(−W_s + akμ T_c),
//!   F_d2 = n(c_N/k)(−W_c − akμ T_s), p_n = n(c_N/k)(ẇ1 W_s + ẇ2 W_c) (11),
//!   p_t = −μ a k n(c_N/k)(ẇ1 T_c − ẇ2 T_s) (12).
//!
//! Leibniz's rule then has three parts. (i) The integrands' own derivatives:
//! ∂δ/∂w1 = sin χ, ∂δ/∂w2 = cos χ, ∂δ/∂w_R = −1, integrated over the same
//! signed intervals in closed form. (ii) The ends ±q of Z move with w1, w2,
//! w_R, but δ = 0 there (at full contact the integrand is 2π-periodic), so
//! they add nothing. (iii) A stick point θ_j moves with ẇ1, ẇ2, ω_R (and,
//! in this frame, not with w1, w2); sgn(s) jumps by 2 there, which adds
//! 2 g(θ_j) (∂s/∂p)/|∂s/∂θ| with |∂s/∂θ| = v̂_h sin α, g = δ·[1, cos χ, sin χ].
//! No division by ŵ or R is needed: the derivatives are finite at ŵ = 0
//! (full contact of a still stator) and at R = 0.
//!
//! # Where the Jacobian is discontinuous or unbounded
//!
//! - **Tangency** (|v_R| → v̂_h with the tangency point inside Z, the edge of
//!   case 5a): the drive arc has width 2α ∝ √(1 − |v_R|/v̂_h), so ∂/∂(ω_R,
//!   ẇ1, ẇ2) grows like 1/sin α on the side with stick points and is finite
//!   (no stick points) on the 5a side: a square-root kink.
//! - **Lift-off** (w_R → ŵ): F_Rz ∝ (ŵ − w_R)^{3/2}, so the first derivatives
//!   tend to 0 continuously, the second ones are unbounded.
//! - **A stick point crossing ±q** (case changes 1 ↔ 2a/3a, 2a ↔ 4, …):
//!   continuous, because δ(±q) = 0; the second derivatives jump.
//! - **Onset of full contact** (w_R → −ŵ): continuous (∂F_Rz/∂w_R =
//!   −2n(c_N/k)q → −2πn(c_N/k)), but q = acos(w_R/ŵ) has an infinite slope,
//!   so from the partial-contact side the Jacobian changes like √(w_R + ŵ).
//! - **Self-locking blend**: λ = min(v̂_h / v_lock, 1) kinks at v̂_h = v_lock,
//!   sat(−v_R / v_lock) at |v_R| = v_lock; inside the band ∂M_R/∂ω_R is
//!   about −(1 − λ) μ F_Rz R_w² / v_lock, the stiffest entry of the system
//!   (∂ω̇_R/∂ω_R ≈ −1e7 1/s with Table I, F_Rz = 400 N, J = 1e-4 kg·m²),
//!   and it drops to the Coulomb value just outside the band.
//! - **R = 0** (still stator): λ ∝ |ẇ|, so for v_R ≠ 0 the contact is a cone
//!   in (ẇ1, ẇ2) with no gradient; returned are the one-sided derivatives
//!   along +ẇ1 and +ẇ2. For v_R = 0 it is odd in ẇ and these are the true
//!   partials. With v_lock = 0, sgn(−v_R) jumps at v_R = 0 (a step;
//!   derivative 0 off it).
//!
//! At a kink the value returned is the derivative of the branch that
//! [`super::contact::evaluate`] takes at that point.
use super::contact::{contact_split, Contact, ContactCase, ModalMotion, Pt, Split};
use super::excitation::Sinusoidal;
use super::params::{ContactParams, RotorParams};

/// Index of each differentiation variable in a row of [`ContactJacobian::d`].
pub struct Var;
impl Var {
    pub const W_R: usize = 0;
    pub const OMEGA_R: usize = 1;
    pub const W1: usize = 2;
    pub const W2: usize = 3;
    pub const W1_DOT: usize = 4;
    pub const W2_DOT: usize = 5;
}

/// Index of each output in [`ContactJacobian::d`].
pub struct Out;
impl Out {
    pub const F_RZ: usize = 0;
    pub const M_R: usize = 1;
    pub const P_T: usize = 2;
    pub const P_N: usize = 3;
    pub const F_D1: usize = 4;
    pub const F_D2: usize = 5;
}

/// Number of variables and of outputs.
pub const NV: usize = 6;
pub const NO: usize = 6;

/// One evaluation of the contact with its partial derivatives.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ContactJacobian {
    /// Exactly what [`super::contact::evaluate`] gives.
    pub value: Contact,
    /// `d[o][v]` = ∂(output o)/∂(variable v), SI units ([`Out`], [`Var`]).
    pub d: [[f64; NV]; NO],
}

impl ContactJacobian {
    /// The outputs' derivative along a direction of the variables:
    /// `Σ_v d[o][v]·dv[v]`.
    pub fn along(&self, dv: &[f64; NV]) -> [f64; NO] {
        self.d
            .map(|row| row.iter().zip(dv).map(|(a, b)| a * b).sum())
    }

    /// The outputs' derivative along a change `dw_r` of w_R, `domega_r` of
    /// ω_R and `dm` of the modal motion.
    pub fn along_states_and_motion(&self, dw_r: f64, domega_r: f64, dm: &ModalMotion) -> [f64; NO] {
        self.along(&[dw_r, domega_r, dm.w1, dm.w2, dm.w1_dot, dm.w2_dot])
    }

    /// The outputs' derivative along a direction of the modal motion alone.
    pub fn along_motion(&self, dm: &ModalMotion) -> [f64; NO] {
        self.along_states_and_motion(0.0, 0.0, dm)
    }
}

/// A 3-vector (over [δ, δ cos χ, δ sin χ]) of rows over the variables.
type Rows = [[f64; NV]; 3];

/// sin χ, cos χ at the wave phase θ given by sin θ, cos θ (χ = θ + φ).
#[inline]
fn chi(sp: &Split, s: f64, c: f64) -> (f64, f64) {
    (s * sp.c_phi + c * sp.s_phi, c * sp.c_phi - s * sp.s_phi)
}

/// The antiderivatives in χ needed for the variables that enter δ, at one
/// θ (the linear term in θ stands for χ: only differences over Z count):
/// columns w_R, w1, w2 of ∫ ∂δ/∂v · [1, cos χ, sin χ] dχ.
#[inline]
fn anti_dv(th: f64, s_chi: f64, c_chi: f64) -> [[f64; 3]; 3] {
    let (ss, sc) = (0.5 * s_chi * s_chi, 0.5 * s_chi * c_chi);
    [
        // ∂δ/∂w_R = −1.
        [-th, -s_chi, c_chi],
        // ∂δ/∂w1 = sin χ.
        [-c_chi, ss, 0.5 * th - sc],
        // ∂δ/∂w2 = cos χ.
        [s_chi, 0.5 * th + sc, ss],
    ]
}

/// Adds `w`·F(θ) of [`anti_dv`] into the columns w_R, w1, w2 of `rows`.
#[inline]
fn add_anti(rows: &mut Rows, w: f64, sp: &Split, th: f64, s: f64, c: f64) {
    let (s_chi, c_chi) = chi(sp, s, c);
    let f = anti_dv(th, s_chi, c_chi);
    for (col, fv) in [Var::W_R, Var::W1, Var::W2].into_iter().zip(f) {
        for i in 0..3 {
            rows[i][col] += w * fv[i];
        }
    }
}

/// ∂W/∂(w_R, w1, w2): the whole zone, F(q) − F(−q).
fn whole_zone(sp: &Split) -> Rows {
    let mut rows = [[0.0; NV]; 3];
    add_anti(&mut rows, 1.0, sp, sp.q, sp.sq, sp.cq);
    add_anti(&mut rows, -1.0, sp, -sp.q, -sp.sq, sp.cq);
    rows
}

/// ∂T/∂v of the Coulomb sums: interior terms for w_R, w1, w2 over the
/// signed intervals, stick-point terms for ω_R, ẇ1, ẇ2.
fn coulomb(p: &ContactParams, c: &Contact, sp: &Split, w_r: f64) -> Rows {
    let mut rows = [[0.0; NV]; 3];
    add_anti(&mut rows, sp.last, sp, sp.q, sp.sq, sp.cq);
    add_anti(&mut rows, -sp.first, sp, -sp.q, -sp.sq, sp.cq);
    for j in 0..sp.n {
        let Pt { th, s, c: co, .. } = sp.pts[j];
        add_anti(&mut rows, 2.0 * sp.before[j], sp, th, s, co);
    }
    for row in rows.iter_mut() {
        for v in row.iter_mut() {
            *v *= sp.scale;
        }
    }
    let ak = p.a * p.k();
    for j in 0..sp.n {
        let Pt { s, c: co, .. } = sp.pts[j];
        let (s_chi, c_chi) = chi(sp, s, co);
        // 2 δ(θ_j) / |∂s/∂θ| times ∂s/∂v at θ_j.
        let w = 2.0 * (c.w_hat * co - w_r) / (c.v_h_hat * sp.sa);
        let ds = [
            (Var::OMEGA_R, -p.r_w),
            (Var::W1_DOT, -ak * c_chi),
            (Var::W2_DOT, ak * s_chi),
        ];
        for (col, dsv) in ds {
            for (i, g) in [1.0, c_chi, s_chi].into_iter().enumerate() {
                rows[i][col] += w * g * dsv;
            }
        }
    }
    rows
}

/// The signed and whole-zone sums in the stator frame with their rows.
struct Sums {
    /// W = ∫_Z δ·[1, cos χ, sin χ] and ∂W/∂v.
    w: [f64; 3],
    dw: Rows,
    /// T = Σ sgn(s) ∫ δ·[1, cos χ, sin χ] (blended) and ∂T/∂v.
    t: [f64; 3],
    dt: Rows,
}

/// W from q (§3, δ even in θ: ∫_Z δ cos χ = cos φ ∫_Z δ cos θ).
fn whole_values(sp: &Split, w_hat: f64, w_r: f64) -> [f64; 3] {
    let z0 = 2.0 * (w_hat * sp.sq - w_r * sp.q);
    let n1 = w_hat * (sp.q + sp.sq * sp.cq) - 2.0 * w_r * sp.sq;
    [z0, sp.c_phi * n1, sp.s_phi * n1]
}

/// The wave-frame sums [t₀, t₁, t₂] (weights cos, sin of θ+ψ) turned by β
/// into the stator frame (weights cos, sin of χ = θ+ψ−β).
fn to_stator(sp: &Split, t: [f64; 3]) -> [f64; 3] {
    [
        t[0],
        t[1] * sp.c_beta + t[2] * sp.s_beta,
        t[2] * sp.c_beta - t[1] * sp.s_beta,
    ]
}

/// A velocity column of the blend: ∂λ/∂ẇ_i and the Coulomb sums T_coul that
/// multiply it.
type Ray = (usize, f64, [f64; 3]);

/// The blend's velocity columns. For R > 0, λ = a k R / v_lock with
/// ∂R/∂ẇ = (cos β, sin β). At R = 0, R = |ẇ| has no gradient: the columns
/// are then the one-sided derivatives along +ẇ1 and +ẇ2, with ∂λ = a k / v_lock
/// and T_coul its limit along that ray: sgn(−v_R)·W (case 5a) for v_R ≠ 0,
/// and for v_R = 0 the split of Z at β = 0 or π/2 (any R > 0 gives it). At
/// v_R = 0 the contact is odd in ẇ, so these are true partial derivatives.
fn rays(
    p: &ContactParams,
    c: &Contact,
    sp: &Split,
    m: &ModalMotion,
    w_r: f64,
    v_r: f64,
) -> [Ray; 2] {
    let akl = p.a * p.k() / p.v_lock;
    let tc = to_stator(sp, sp.t_coulomb);
    if c.v_h_hat > 0.0 {
        return [
            (Var::W1_DOT, akl * sp.c_beta, tc),
            (Var::W2_DOT, akl * sp.s_beta, tc),
        ];
    }
    let ray = |w1_dot, w2_dot| {
        if v_r != 0.0 {
            tc
        } else {
            ray_sums(
                p,
                &ModalMotion {
                    w1_dot,
                    w2_dot,
                    ..*m
                },
                w_r,
            )
        }
    };
    [
        (Var::W1_DOT, akl, ray(1.0, 0.0)),
        (Var::W2_DOT, akl, ray(0.0, 1.0)),
    ]
}

/// T_coul in the stator frame for the motion `m` and v_R = 0 (one more
/// evaluation, only for a still stator under a rotor at rest).
#[inline(never)]
fn ray_sums(p: &ContactParams, m: &ModalMotion, w_r: f64) -> [f64; 3] {
    let (_, sp) = contact_split(p, m, w_r, 0.0);
    to_stator(&sp, sp.t_coulomb)
}

/// The self-locking blend T = λ T_coul + (1 − λ) σ W, σ = sat(−v_R/v_lock)
/// (module docs of [`super::contact`]), applied to the sums and their rows.
fn blend(p: &ContactParams, sp: &Split, v_r: f64, rays: &[Ray; 2], z: &mut Sums) {
    let (lam, sr) = (sp.lam, sp.sr);
    // ∂σ/∂ω_R = −R_w / v_lock inside the band, 0 outside.
    let dsr = if (v_r / p.v_lock).abs() < 1.0 {
        -p.r_w / p.v_lock
    } else {
        0.0
    };
    for i in 0..3 {
        for v in 0..NV {
            z.dt[i][v] = lam * z.dt[i][v] + (1.0 - lam) * sr * z.dw[i][v];
        }
        z.dt[i][Var::OMEGA_R] += (1.0 - lam) * z.w[i] * dsr;
        for (col, dl, tc) in rays {
            z.dt[i][*col] += (tc[i] - sr * z.w[i]) * dl;
        }
        z.t[i] = lam * z.t[i] + (1.0 - lam) * sr * z.w[i];
    }
}

/// The six outputs' rows from the sums (module docs: (8), (9), (11), (12), §5).
fn outputs(p: &ContactParams, m: &ModalMotion, z: &Sums) -> [[f64; NV]; NO] {
    let kk = p.n * p.cn_k;
    let (mu, akmu) = (p.mu, p.a * p.k() * p.mu);
    let (dw, dt) = (&z.dw, &z.dt);
    let mut d = [[0.0; NV]; NO];
    d[Out::F_RZ] = std::array::from_fn(|v| kk * dw[0][v]);
    d[Out::M_R] = std::array::from_fn(|v| mu * p.r_w * kk * dt[0][v]);
    d[Out::F_D1] = std::array::from_fn(|v| kk * (-dw[2][v] + akmu * dt[1][v]));
    d[Out::F_D2] = std::array::from_fn(|v| kk * (-dw[1][v] - akmu * dt[2][v]));
    d[Out::P_N] = std::array::from_fn(|v| kk * (m.w1_dot * dw[2][v] + m.w2_dot * dw[1][v]));
    d[Out::P_T] = std::array::from_fn(|v| -akmu * kk * (m.w1_dot * dt[1][v] - m.w2_dot * dt[2][v]));
    // The velocities' own factors in p_n and p_t.
    d[Out::P_N][Var::W1_DOT] += kk * z.w[2];
    d[Out::P_N][Var::W2_DOT] += kk * z.w[1];
    d[Out::P_T][Var::W1_DOT] -= akmu * kk * z.t[1];
    d[Out::P_T][Var::W2_DOT] += akmu * kk * z.t[2];
    d
}

/// The contact outputs of [`super::contact::evaluate`] (bit for bit) and
/// their partial derivatives with respect to w_R, ω_R, w1, w2, ẇ1, ẇ2,
/// from one evaluation.
pub fn contact_jacobian(
    p: &ContactParams,
    m: &ModalMotion,
    w_r: f64,
    omega_r: f64,
) -> ContactJacobian {
    let (c, sp) = contact_split(p, m, w_r, omega_r);
    let mut out = ContactJacobian {
        value: c,
        d: [[0.0; NV]; NO],
    };
    if c.case == ContactCase::LiftOff {
        return out;
    }
    let mut z = Sums {
        w: whole_values(&sp, c.w_hat, w_r),
        dw: whole_zone(&sp),
        t: to_stator(&sp, sp.t_coulomb),
        dt: coulomb(p, &c, &sp, w_r),
    };
    if sp.lam < 1.0 {
        // Only here is v_lock > 0 (pure Coulomb otherwise).
        let v_r = omega_r * p.r_w;
        let r = rays(p, &c, &sp, m, w_r, v_r);
        blend(p, &sp, v_r, &r, &mut z);
    }
    out.d = outputs(p, m, &z);
    out
}

/// The modal motion's derivatives under the sinusoidal excitation (§7)
/// w1 = ŵ1 sin ω_s t, w2 = ŵ2 sin(ω_s t + φm) and their velocities:
/// ∂(w1, w2, ẇ1, ẇ2)/∂ŵ1, ∂ŵ2, ∂φm and ∂t, in that order.
pub fn sinusoidal_sensitivity(e: &Sinusoidal, t: f64) -> [ModalMotion; 4] {
    let ws = e.omega_s();
    let (s1, c1) = (ws * t).sin_cos();
    let (s2, c2) = (ws * t + e.phi_m).sin_cos();
    let m = |w1, w2, w1_dot, w2_dot| ModalMotion {
        w1,
        w2,
        w1_dot,
        w2_dot,
    };
    let (a1, a2) = (e.w1_hat, e.w2_hat);
    [
        m(s1, 0.0, ws * c1, 0.0),
        m(0.0, s2, 0.0, ws * c2),
        m(0.0, a2 * c2, 0.0, -a2 * ws * s2),
        m(
            a1 * ws * c1,
            a2 * ws * c2,
            -a1 * ws * ws * s1,
            -a2 * ws * ws * s2,
        ),
    ]
}

/// ∂m/∂t of the sinusoidal excitation at fixed (ŵ1, ŵ2, φm), from the motion
/// m itself (§7: ∂w/∂t = ẇ, ∂ẇ/∂t = −ω_s² w), without trigonometry.
#[inline]
pub fn carrier_rate(m: &ModalMotion, omega_s: f64) -> ModalMotion {
    let ws2 = omega_s * omega_s;
    ModalMotion {
        w1: m.w1_dot,
        w2: m.w2_dot,
        w1_dot: -ws2 * m.w1,
        w2_dot: -ws2 * m.w2,
    }
}

/// The rate of the sinusoidal modal motion when the excitation's inputs
/// (ŵ1, ŵ2, φm) change at `exc_dot` per second: ∂m/∂t + Σ ∂m/∂u · u̇.
pub fn sinusoidal_motion_rate(e: &Sinusoidal, t: f64, exc_dot: &[f64; 3]) -> ModalMotion {
    let sens = sinusoidal_sensitivity(e, t);
    let mut r = sens[3];
    for (s, u) in sens[..3].iter().zip(exc_dot) {
        r.w1 += s.w1 * u;
        r.w2 += s.w2 * u;
        r.w1_dot += s.w1_dot * u;
        r.w2_dot += s.w2_dot * u;
    }
    r
}

/// Jacobian of the rotor's right-hand side f = d/dt (w_R, ẇ_R, ω_R) of
/// [`super::rotor_rhs`]: m_R ẅ_R + d_Z ẇ_R = F_Rz − F_N (9), J ω̇_R = M_R − M_L (10).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RotorJacobian {
    /// ∂f_i/∂x_j, x = (w_R, ẇ_R, ω_R) (the layout of the solver's `dfdx`).
    pub dfdx: [[f64; 3]; 3],
    /// ∂f/∂F_N and ∂f/∂M_L.
    pub df_dfn: [f64; 3],
    pub df_dml: [f64; 3],
    /// ∂f_i/∂(w1, w2, ẇ1, ẇ2).
    pub df_dmotion: [[f64; 4]; 3],
}

impl RotorJacobian {
    /// ∂f along a direction of the modal motion.
    pub fn along_motion(&self, dm: &ModalMotion) -> [f64; 3] {
        let u = [dm.w1, dm.w2, dm.w1_dot, dm.w2_dot];
        self.df_dmotion
            .map(|row| row.iter().zip(&u).map(|(a, b)| a * b).sum())
    }
}

/// The rotor Jacobian from the contact's: only F_Rz and M_R enter (9), (10).
pub fn rotor_jacobian(r: &RotorParams, cj: &ContactJacobian) -> RotorJacobian {
    let (f, mr) = (&cj.d[Out::F_RZ], &cj.d[Out::M_R]);
    let mut df_dmotion = [[0.0; 4]; 3];
    for (k, v) in [Var::W1, Var::W2, Var::W1_DOT, Var::W2_DOT]
        .into_iter()
        .enumerate()
    {
        df_dmotion[1][k] = f[v] / r.m_r;
        df_dmotion[2][k] = mr[v] / r.j;
    }
    RotorJacobian {
        dfdx: [
            [0.0, 1.0, 0.0],
            [f[Var::W_R] / r.m_r, -r.d_z / r.m_r, f[Var::OMEGA_R] / r.m_r],
            [mr[Var::W_R] / r.j, 0.0, mr[Var::OMEGA_R] / r.j],
        ],
        df_dfn: [0.0, -1.0 / r.m_r, 0.0],
        df_dml: [0.0, 0.0, -1.0 / r.j],
        df_dmotion,
    }
}

/// What a W-method needs at (t, x) (ROS34PW2, (7.4'')): the contact's
/// partials, ∂f/∂x and ∂f/∂t = ∂f/∂m · ṁ, for the modal motion m at t and
/// its rate `m_rate` ([`carrier_rate`] for the sinusoidal excitation; zero
/// for modal inputs held over the step). One contact evaluation.
pub fn rhs_jacobian(
    p: &ContactParams,
    r: &RotorParams,
    m: &ModalMotion,
    m_rate: &ModalMotion,
    x: &[f64; 3],
) -> (ContactJacobian, RotorJacobian, [f64; 3]) {
    let cj = contact_jacobian(p, m, x[0], x[2]);
    let rj = rotor_jacobian(r, &cj);
    let dfdt = rj.along_motion(m_rate);
    (cj, rj, dfdt)
}

/// The rotor Jacobian under the sinusoidal excitation at time t: ∂f/∂x,
/// ∂f/∂(ŵ1, ŵ2, φm) (columns) and ∂f/∂t, the W-method's f_t (7.4'').
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SinusoidalJacobian {
    pub rotor: RotorJacobian,
    /// `df_dexc[i][k]` = ∂f_i/∂(ŵ1, ŵ2, φm)_k.
    pub df_dexc: [[f64; 3]; 3],
    pub dfdt: [f64; 3],
}

/// [`contact_jacobian`] and [`rotor_jacobian`] at (t, x) under `e`, with the
/// chain rule through the excitation of §7.
pub fn sinusoidal_jacobian(
    p: &ContactParams,
    r: &RotorParams,
    e: &Sinusoidal,
    t: f64,
    x: &[f64; 3],
) -> (ContactJacobian, SinusoidalJacobian) {
    let cj = contact_jacobian(p, &e.carrier().at(t), x[0], x[2]);
    let rotor = rotor_jacobian(r, &cj);
    let sens = sinusoidal_sensitivity(e, t);
    let mut df_dexc = [[0.0; 3]; 3];
    for (k, s) in sens[..3].iter().enumerate() {
        let col = rotor.along_motion(s);
        for i in 0..3 {
            df_dexc[i][k] = col[i];
        }
    }
    let dfdt = rotor.along_motion(&sens[3]);
    (
        cj,
        SinusoidalJacobian {
            rotor,
            df_dexc,
            dfdt,
        },
    )
}

/// Time derivatives of the FMU's outputs along the motion (order 1 of
/// `fmi2GetRealOutputDerivatives`).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct OutputRates {
    /// d/dt ω_R = (M_R − M_L)/J (10).
    pub omega_r: f64,
    /// d/dt der(ω_R) = (Ṁ_R − Ṁ_L)/J.
    pub der_omega_r: f64,
    /// d/dt of the contact outputs, in the order of [`Out`].
    pub contact: [f64; NO],
}

/// dy/dt = ∂y/∂x·ẋ + ∂y/∂u·u̇ with ẋ from (9), (10) at state x: ẇ_R is the
/// state `x[1]`, ω̇_R = (M_R − M_L)/J; `m_dot` is the rate of the modal
/// motion and `m_l_dot` that of M_L. For the sinusoidal excitation
/// `m_dot` is [`sinusoidal_motion_rate`] (it carries ∂y/∂t); with
/// excitation = 2 it is the importer's input derivatives (for w1, w2 the
/// inputs w1_dot, w2_dot are their kinematic rates, should none be set).
pub fn output_rates(
    cj: &ContactJacobian,
    r: &RotorParams,
    x: &[f64; 3],
    m_l: f64,
    m_l_dot: f64,
    m_dot: &ModalMotion,
) -> OutputRates {
    let omega_dot = (cj.value.m_r - m_l) / r.j;
    let contact = cj.along_states_and_motion(x[1], omega_dot, m_dot);
    OutputRates {
        omega_r: omega_dot,
        der_omega_r: (contact[Out::M_R] - m_l_dot) / r.j,
        contact,
    }
}

/// ∂(F_Rz, M_R)/∂(w_R, ω_R) of one evaluation, and the evaluation (bit for
/// bit [`super::contact::evaluate`]'s): the rows F_Rz, M_R and the columns
/// w_R, ω_R of [`contact_jacobian`], from the zeroth sums alone (δ·1, no
/// modal columns), for the period-averaged solver Jacobian
/// ([`super::average::averaged_force_partials`]), which integrates them
/// over the carrier period.
///
/// - F_Rz = n(c_N/k) W₀: ∂W₀/∂w_R = −2q (δ = 0 at ±q), ∂W₀/∂ω_R = 0.
/// - M_R = μ R_w n(c_N/k) T₀: ∂T₀/∂w_R = −(signed length of Z), the Coulomb
///   regrouping of `Split`; ∂T₀/∂ω_R = Σ_j 2 δ(θ_j)(−R_w)/(v̂_h sin α), the
///   stick points' terms; then the self-locking blend (as in `blend`).
pub fn force_partials(
    p: &ContactParams,
    m: &ModalMotion,
    w_r: f64,
    omega_r: f64,
) -> (Contact, [[f64; 2]; 2]) {
    let (c, sp) = contact_split(p, m, w_r, omega_r);
    if c.case == ContactCase::LiftOff {
        return (c, [[0.0; 2]; 2]);
    }
    let dw0 = -2.0 * sp.q;
    let mut signed = sp.q * (sp.last + sp.first);
    let mut dt_om = 0.0;
    for j in 0..sp.n {
        let Pt { th, c: co, .. } = sp.pts[j];
        signed += 2.0 * sp.before[j] * th;
        dt_om -= 2.0 * (c.w_hat * co - w_r) / (c.v_h_hat * sp.sa) * p.r_w;
    }
    let mut dt = [-sp.scale * signed, dt_om];
    if sp.lam < 1.0 {
        let v_r = omega_r * p.r_w;
        let (lam, sr) = (sp.lam, sp.sr);
        let w0 = 2.0 * (c.w_hat * sp.sq - w_r * sp.q);
        dt[0] = lam * dt[0] + (1.0 - lam) * sr * dw0;
        dt[1] *= lam;
        if (v_r / p.v_lock).abs() < 1.0 {
            dt[1] -= (1.0 - lam) * w0 * p.r_w / p.v_lock;
        }
    }
    let kk = p.n * p.cn_k;
    let mr = p.mu * p.r_w * kk;
    (c, [[kk * dw0, 0.0], [mr * dt[0], mr * dt[1]]])
}
