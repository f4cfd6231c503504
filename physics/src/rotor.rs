//! Rotor dynamics (9), (10) as a right-hand side over (w_R, ẇ_R, ω_R).
use super::params::RotorParams;

/// Index of each state in the state vector.
pub struct RotorState;
impl RotorState {
    pub const W_R: usize = 0;
    pub const W_R_DOT: usize = 1;
    pub const OMEGA_R: usize = 2;
}

/// d/dt (w_R, ẇ_R, ω_R) for contact force `f_rz` (N), driving torque `m_r`
/// (N·m), axial force `f_n` (N) and load torque `m_l` (N·m):
/// m_R ẅ_R + d_Z ẇ_R = F_Rz − F_N (9);  J ω̇_R = M_R − M_L (10).
#[inline]
pub fn rotor_rhs(
    r: &RotorParams,
    x: &[f64; 3],
    f_rz: f64,
    m_r: f64,
    f_n: f64,
    m_l: f64,
) -> [f64; 3] {
    let w_r_dot = x[RotorState::W_R_DOT];
    [
        w_r_dot,
        (f_rz - f_n - r.d_z * w_r_dot) / r.m_r,
        (m_r - m_l) / r.j,
    ]
}
