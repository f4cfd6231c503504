//! Design data of the stator ring and the inverter (what one would read from a
//! drawing and data sheets), and the modal/circuit parameters derived from
//! them. Every default is an assumption: the paper gives none of these; see
//! docs/stator.md for the derivations.
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Permittivity of vacuum ε0, F/m.
pub const EPS0: f64 = 8.854_187_812_8e-12;

/// Drawing and data-sheet values. Lengths in m, moduli in Pa, densities in
/// kg/m³.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StatorDesign {
    /// Number of wavelengths n on the ring (Table I: 11).
    pub n: f64,
    /// Mean radius of the ring = contact radius R_w (Table I: 44 mm).
    pub r_w: f64,
    /// Distance a from the neutral plane to the contact surface (Table I: 4.5 mm);
    /// fixes the tooth height once the section is chosen.
    pub a: f64,
    /// Radial width b of ring and ceramic.
    pub width: f64,
    /// Thickness h_b of the steel base (the part that carries bending).
    pub h_base: f64,
    /// Fraction of the circumference filled by teeth (mass only, no stiffness).
    pub tooth_fill: f64,
    /// Steel: Young's modulus, Poisson ratio, density.
    pub e_steel: f64,
    pub nu_steel: f64,
    pub rho_steel: f64,
    /// PZT: thickness t_p, density, compliance s11^E (1/Pa), |d31| (m/V),
    /// free relative permittivity ε33^T/ε0, coupling k31, loss tangent tan δ.
    pub t_pzt: f64,
    pub rho_pzt: f64,
    pub s11_e: f64,
    pub d31: f64,
    pub eps33_t_rel: f64,
    pub k31: f64,
    pub tan_delta: f64,
    /// Fraction of the circumference covered by one phase's electrodes
    /// (λ/2 segments, alternately poled, centred on that mode's antinodes).
    pub coverage: f64,
    /// Mechanical quality factor Q_m of each bending mode, unloaded,
    /// electrodes shorted.
    pub q_mech: f64,
    /// Frequency at which L resonates with C_p: L = 1/((2π f_LC)² C_p), Hz.
    pub f_lc: f64,
    /// Quality factor of the series coil at f_nom: R_L = 2π f_nom L / Q_L.
    pub q_coil: f64,
    /// Nominal switching frequency (where tan δ and Q_L are taken), Hz.
    pub f_nom: f64,
}

impl Default for StatorDesign {
    fn default() -> Self {
        StatorDesign {
            n: 11.0,
            r_w: 0.044,
            a: 4.5e-3,
            width: 10e-3,
            h_base: 3.72e-3,
            tooth_fill: 0.5,
            e_steel: 210e9,
            nu_steel: 0.3,
            rho_steel: 7850.0,
            t_pzt: 0.5e-3,
            rho_pzt: 7600.0,
            s11_e: 11.5e-12,
            d31: 97e-12,
            eps33_t_rel: 1000.0,
            k31: 0.30,
            tan_delta: 0.004,
            coverage: 0.42,
            q_mech: 300.0,
            f_lc: 45e3,
            q_coil: 100.0,
            f_nom: 45e3,
        }
    }
}

/// The cross-section quantities behind the modal parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Section {
    /// Wavenumber k = n / R_w, 1/m.
    pub k: f64,
    /// Neutral axis above the steel/PZT interface, m.
    pub z_neutral: f64,
    /// Tooth height h_t = a − (h_b − z_n), m.
    pub h_tooth: f64,
    /// Bending stiffness per unit width (steel + PZT), N·m.
    pub ei_per_width: f64,
    /// Mass per unit area (base + teeth + PZT), kg/m².
    pub mass_per_area: f64,
    /// Euler–Bernoulli frequency and the Timoshenko factor applied to it.
    pub f_euler_bernoulli: f64,
    pub timoshenko: f64,
    /// Vibrating mass of the ring, kg.
    pub ring_mass: f64,
}

impl StatorDesign {
    /// Composite section of the ring (steel base on a PZT layer, teeth as mass).
    pub fn section(&self) -> Section {
        let k = self.n / self.r_w;
        let e_p = 1.0 / self.s11_e;
        let (hb, tp) = (self.h_base, self.t_pzt);
        let ea = self.e_steel * hb + e_p * tp;
        // z measured up from the steel/PZT interface; PZT centroid at −t_p/2.
        let zn = (self.e_steel * hb * hb / 2.0 - e_p * tp * tp / 2.0) / ea;
        let ei = self.e_steel * (hb.powi(3) / 12.0 + hb * (hb / 2.0 - zn).powi(2))
            + e_p * (tp.powi(3) / 12.0 + tp * (tp / 2.0 + zn).powi(2));
        let h_tooth = self.a - (hb - zn);
        let mass_per_area = self.rho_steel * (hb + self.tooth_fill * h_tooth) + self.rho_pzt * tp;
        let omega_eb = k * k * (ei / mass_per_area).sqrt();
        // First-order Timoshenko correction (shear + rotary inertia), with the
        // section's radius of gyration r² = EI/EA and shear factor 5/6.
        let g = self.e_steel / (2.0 * (1.0 + self.nu_steel));
        let r2 = ei / ea;
        let timoshenko = 1.0 / (1.0 + k * k * r2 * (1.0 + self.e_steel / (5.0 / 6.0 * g))).sqrt();
        Section {
            k,
            z_neutral: zn,
            h_tooth,
            ei_per_width: ei,
            mass_per_area,
            f_euler_bernoulli: omega_eb / (2.0 * PI),
            timoshenko,
            ring_mass: mass_per_area * self.width * 2.0 * PI * self.r_w,
        }
    }

    /// Modal and circuit parameters of one phase (both phases equal).
    pub fn phase(&self) -> PhaseParams {
        let s = self.section();
        // Modal coordinate = surface displacement amplitude; mode shape sin(kx̂)
        // uniform over the width: ∫ρ sin² = half the ring mass.
        let m = 0.5 * s.ring_mass;
        let omega0 = 2.0 * PI * s.f_euler_bernoulli * s.timoshenko;
        let k = m * omega0 * omega0;
        let d = (k * m).sqrt() / self.q_mech;
        // Piezo bending moment per width e31·u·z_p on λ/2 segments of matching
        // sign: α = e31 z_p k² b ∫|sin k x̂| dx̂ = 4 e31 z_p k² b c R_w.
        let e31 = self.d31 / self.s11_e;
        let z_p = s.z_neutral + self.t_pzt / 2.0;
        let alpha = 4.0 * e31 * z_p * s.k * s.k * self.width * self.coverage * self.r_w;
        let area = self.coverage * self.width * 2.0 * PI * self.r_w;
        let c_p = self.eps33_t_rel * (1.0 - self.k31 * self.k31) * EPS0 * area / self.t_pzt;
        let w_nom = 2.0 * PI * self.f_nom;
        let r_s = self.tan_delta / (w_nom * c_p);
        let w_lc = 2.0 * PI * self.f_lc;
        let l = 1.0 / (w_lc * w_lc * c_p);
        let r_l = w_nom * l / self.q_coil;
        PhaseParams {
            m,
            k,
            d,
            alpha,
            c_p,
            r_s,
            l,
            r_l,
        }
    }
}

/// One phase: bending mode i and the resonant circuit that feeds it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PhaseParams {
    /// Modal mass m, kg.
    pub m: f64,
    /// Modal stiffness k (electrodes shorted), N/m.
    pub k: f64,
    /// Modal damping d, N·s/m.
    pub d: f64,
    /// Force factor α: force α·u on the mode, current α·ẇ into the ceramic, N/V.
    pub alpha: f64,
    /// Clamped capacitance C_p of the phase's ceramic, F.
    pub c_p: f64,
    /// Dielectric loss as a resistance in series with C_p, R_s = tan δ/(ω_nom C_p), Ω.
    pub r_s: f64,
    /// Series inductance L of the resonant circuit, H.
    pub l: f64,
    /// Its resistance R_L, Ω.
    pub r_l: f64,
}

impl PhaseParams {
    /// Mechanical resonance with shorted electrodes, ω_m = √(k/m), rad/s.
    pub fn omega_mech(&self) -> f64 {
        (self.k / self.m).sqrt()
    }
    /// Mechanical Q = √(k m)/d.
    pub fn q_mech(&self) -> f64 {
        (self.k * self.m).sqrt() / self.d
    }
    /// Series resonance of L with C_p (mechanics blocked), rad/s.
    pub fn omega_lc(&self) -> f64 {
        1.0 / (self.l * self.c_p).sqrt()
    }
    /// Q of that series circuit, √(L/C_p)/(R_L + R_s).
    pub fn q_lc(&self) -> f64 {
        (self.l / self.c_p).sqrt() / (self.r_l + self.r_s)
    }
    /// Effective coupling k_eff² = α²/(α² + k C_p).
    pub fn k_eff(&self) -> f64 {
        let a2 = self.alpha * self.alpha;
        (a2 / (a2 + self.k * self.c_p)).sqrt()
    }
    /// The phase as a two-degree-of-freedom system in (q, w), q the charge
    /// through L: M z̈ + D ż + K z = f, f = (v_s, F_d). Returns (M, D, K).
    pub fn mdk(&self) -> ([f64; 2], [[f64; 2]; 2], [[f64; 2]; 2]) {
        let (a, c, rs) = (self.alpha, self.c_p, self.r_s);
        let mass = [self.l, self.m];
        let damp = [[self.r_l + rs, -a * rs], [-a * rs, self.d + a * a * rs]];
        let stiff = [[1.0 / c, -a / c], [-a / c, self.k + a * a / c]];
        (mass, damp, stiff)
    }
}

/// The inverter's output waveform.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Waveform {
    /// Half-bridge square wave ±V_dc/2.
    Square,
    /// Its fundamental only, (4/π)(V_dc/2) sin θ.
    Fundamental,
}

/// Both phases and the inverter's waveform.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StatorParams {
    pub phase: [PhaseParams; 2],
    pub waveform: Waveform,
}

impl Default for StatorParams {
    fn default() -> Self {
        StatorParams::from_design(&StatorDesign::default())
    }
}

impl StatorParams {
    /// Symmetric stator from a design, square-wave inverter.
    pub fn from_design(d: &StatorDesign) -> Self {
        let p = d.phase();
        StatorParams {
            phase: [p, p],
            waveform: Waveform::Square,
        }
    }
    /// The stator as an FMU's parameters and inputs give it (USMStator's
    /// and USMDrive's one mapping): its phases' parameters (m_i, k_i, d_i,
    /// α_i, C_pi, R_si, L_i, R_Li of phase i, as their generated family
    /// `Parameters::phase()` gives them), each modal stiffness drifted by
    /// the input k_drift, k_i (1 + k_drift) — the resonance moving with
    /// temperature or wear, f_m by about k_drift/2 — and the waveform.
    #[inline]
    pub fn drifted(phase: [PhaseParams; 2], waveform: Waveform, k_drift: f64) -> Self {
        let stiffness = 1.0 + k_drift;
        StatorParams {
            phase: phase.map(|p| PhaseParams {
                k: p.k * stiffness,
                ..p
            }),
            waveform,
        }
    }
    pub fn with_waveform(mut self, w: Waveform) -> Self {
        self.waveform = w;
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_drift_scales_each_stiffness_alone() {
        let mut b = StatorDesign::default().phase();
        b.m *= 1.1;
        b.k *= 1.2;
        let a = StatorDesign::default().phase();
        let s = StatorParams::drifted([a, b], Waveform::Fundamental, 0.25);
        assert_eq!(s.waveform, Waveform::Fundamental);
        for (p, q) in s.phase.iter().zip([a, b]) {
            assert_eq!(p.k, q.k * 1.25);
            assert_eq!(PhaseParams { k: q.k, ..*p }, q);
        }
        assert_eq!(
            StatorParams::drifted([a, b], Waveform::Square, 0.0).phase,
            [a, b]
        );
    }
}
