//! Parameters of the interface (Table I) and of the rotor (docs/parameters.md).
use serde::{Deserialize, Serialize};

/// Contact-interface parameters, Table I of the paper.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ContactParams {
    /// n: number of wavelengths (nodal diameters) on the contact circle.
    pub n: f64,
    /// a: distance of the stator surface from the neutral plane, m.
    pub a: f64,
    /// c_N/k: stiffness of the contact layer, N/m (Table I: 8950 N/mm).
    pub cn_k: f64,
    /// R_w: mean radius of the contact area, m.
    pub r_w: f64,
    /// μ: Coulomb friction coefficient.
    pub mu: f64,
    /// v_lock: crest-speed scale below which the self-locking treatment of a
    /// still stator acts (m/s, assumed, not in the paper); with
    /// v̂_h ≥ v_lock the contact is pure Coulomb.
    pub v_lock: f64,
}

impl ContactParams {
    /// Table I of the paper.
    pub const TABLE_I: ContactParams = ContactParams {
        n: 11.0,
        a: 4.5e-3,
        cn_k: 8.95e6,
        r_w: 0.044,
        mu: 0.12,
        v_lock: 1e-4,
    };

    /// k = n / R_w, wave number on the contact circle, 1/m.
    #[inline]
    pub fn k(&self) -> f64 {
        self.n / self.r_w
    }

    /// c_N = (c_N/k)·k, N/m² (force per metre of arc per metre of overlap).
    #[inline]
    pub fn c_n(&self) -> f64 {
        self.cn_k * self.k()
    }
}

impl Default for ContactParams {
    fn default() -> Self {
        Self::TABLE_I
    }
}

/// Rotor parameters: not in Table I, engineering estimates (docs/parameters.md).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RotorParams {
    /// m_R: rotor mass, kg.
    pub m_r: f64,
    /// d_Z: axial damping, N·s/m.
    pub d_z: f64,
    /// J: rotor (and load) inertia, kg·m².
    pub j: f64,
}

impl RotorParams {
    pub const DEFAULT: RotorParams = RotorParams {
        m_r: 0.1,
        d_z: 2000.0,
        j: 1e-4,
    };
}

impl Default for RotorParams {
    fn default() -> Self {
        Self::DEFAULT
    }
}
