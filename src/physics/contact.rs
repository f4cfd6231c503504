//! Instantaneous contact for the general non-ideal wave (§2–§5, eq. 3–8, 12),
//! in closed form: no loop over x, no allocation.
//!
//! API CONTRACT (used by the FMI shell; keep the signatures):
//! `evaluate(&ContactParams, &ModalMotion, w_r, omega_r) -> Contact`.
use super::params::ContactParams;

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
/// two cases the paper does not number.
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

/// Instantaneous contact outputs for modal motion `m`, axial rotor position
/// `w_r` (m) and rotor angular velocity `omega_r` (rad/s).
pub fn evaluate(p: &ContactParams, m: &ModalMotion, w_r: f64, omega_r: f64) -> Contact {
    let _ = (p, m, w_r, omega_r);
    Contact::default()
}
