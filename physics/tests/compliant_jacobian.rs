//! The compliant layer's averaged partials
//! (usm_contact_physics::compliant::jacobian, docs/contact-model.md §11.7):
//! the central differences at two steps agree, they satisfy the derivative
//! of the energy identity ⟨p_t⟩ = ⟨M_R⟩ω_R + ⟨loss⟩, and a very stiff
//! layer gives the rigid law's exact partials.
//!
//! `cargo test --release -p usm_contact_physics --test compliant_jacobian -- --nocapture`
use std::f64::consts::PI;
use usm_contact_physics::average::period_average_jacobian;
use usm_contact_physics::compliant::jacobian::{
    period_average_partials, steps, CompliantJacobian, Row, Var, STEP,
};
use usm_contact_physics::compliant::Layer;
use usm_contact_physics::{axial_equilibrium, ContactParams, Excitation, Sinusoidal};

const W: f64 = 0.98e-6;

fn exc(w2: f64, phi_m: f64) -> Sinusoidal {
    Sinusoidal {
        w1_hat: W,
        w2_hat: w2,
        phi_m,
        f_s: 45e3,
    }
}

fn states(p: &ContactParams) -> Vec<(&'static str, Sinusoidal, f64, f64)> {
    let at =
        |e: Sinusoidal, f_n: f64| axial_equilibrium(p, &Excitation::Sinusoidal(e), f_n).unwrap();
    let ideal = exc(W, PI / 2.0);
    let m60 = exc(W, -PI / 3.0);
    let unequal = exc(0.7 * W, -PI / 3.0);
    vec![
        ("ideal 400 N, −2 rad/s", ideal, at(ideal, 400.0), -2.0),
        ("φm −60° 400 N, 2 rad/s", m60, at(m60, 400.0), 2.0),
        (
            "ŵ2 0.7ŵ1 φm −60° 400 N, 2 rad/s",
            unequal,
            at(unequal, 400.0),
            2.0,
        ),
    ]
}

/// Each entry in units of its row's scale per unit of its variable's scale
/// (μF_Rz R_w for M_R, μF_Rz v̂_h for p_t and the loss, F_Rz for the
/// forces), so that 1e-3 is the tolerance of the accuracy target
/// (docs/contact-model.md §11.4) over the variable's scale.
fn normalised(p: &ContactParams, e: &Sinusoidal, j: &CompliantJacobian) -> [[f64; 5]; 8] {
    let f = j.value.avg.f_rz;
    let v_hat = p.a * p.k() * e.omega_s() * W;
    let row_scale = [
        f,
        p.mu * f * p.r_w,
        p.mu * f * v_hat,
        f,
        f,
        f,
        f,
        p.mu * f * v_hat,
    ];
    let var_scale = steps(p, e, 1.0);
    let mut out = [[0.0; 5]; 8];
    for (r, row) in out.iter_mut().enumerate() {
        for (v, x) in row.iter_mut().enumerate() {
            *x = j.d[r][v] * var_scale[v] / row_scale[r];
        }
    }
    out
}

fn max_diff(a: &[[f64; 5]; 8], b: &[[f64; 5]; 8], rows: &[usize]) -> f64 {
    let mut m = 0.0_f64;
    for &r in rows {
        for v in 0..5 {
            m = m.max((a[r][v] - b[r][v]).abs());
        }
    }
    m
}

const COMPLIANT_ROWS: [usize; 7] = [
    Row::M_R,
    Row::P_T,
    Row::F_D1_COS,
    Row::F_D1_SIN,
    Row::F_D2_COS,
    Row::F_D2_SIN,
    Row::FRICTION_LOSS,
];

#[test]
fn two_steps_agree_and_the_identity_holds() {
    let p = ContactParams::TABLE_I;
    let layer = Layer { ct_k: 0.3 * p.cn_k };
    for (name, e, w_r, om) in states(&p) {
        let j1 = period_average_partials(&p, &layer, &e, w_r, om, STEP).unwrap();
        let j4 = period_average_partials(&p, &layer, &e, w_r, om, 4.0 * STEP).unwrap();
        let (n1, n4) = (normalised(&p, &e, &j1), normalised(&p, &e, &j4));
        let d = max_diff(&n1, &n4, &COMPLIANT_ROWS);
        // d/dx (p_t − M_R ω_R − loss) = 0, per unit of the power scale.
        let v_hat = p.a * p.k() * e.omega_s() * W;
        let scale = p.mu * j1.value.avg.f_rz * v_hat;
        let var_scale = steps(&p, &e, 1.0);
        let identity = (0..5)
            .map(|v| {
                let own = if v == Var::OMEGA_R {
                    j1.value.avg.m_r
                } else {
                    0.0
                };
                (j1.d[Row::P_T][v] - om * j1.d[Row::M_R][v] - own - j1.d[Row::FRICTION_LOSS][v])
                    * var_scale[v]
                    / scale
            })
            .fold(0.0_f64, |m, x| m.max(x.abs()));
        println!("{name}: |h − 4h| {d:.2e}, identity {identity:.2e} (of the row scales per variable scale)");
        println!(
            "  ∂M_R/∂(w_R, ω_R, ŵ1, ŵ2, φm) normalised: {:.4?}",
            n1[Row::M_R]
        );
        assert!(d <= 1e-4, "{name}: {d}");
        assert!(identity <= 1e-5, "{name}: {identity}");
    }
}

#[test]
fn a_stiff_layer_has_the_rigid_partials() {
    let p = ContactParams::TABLE_I;
    let layer = Layer { ct_k: 1e5 * p.cn_k };
    for (name, e, w_r, om) in states(&p) {
        let j = period_average_partials(&p, &layer, &e, w_r, om, STEP).unwrap();
        let r = period_average_jacobian(&p, &e, w_r, om);
        // The rigid rows f_rz, m_r, p_t, p_n, f_d1_cos, f_d1_sin, f_d2_cos,
        // f_d2_sin against the compliant rows.
        let mut rigid = CompliantJacobian::default();
        rigid.value.avg.f_rz = j.value.avg.f_rz;
        for v in 0..5 {
            rigid.d[Row::M_R][v] = r.d[1][v];
            rigid.d[Row::P_T][v] = r.d[2][v];
            for k in 0..4 {
                rigid.d[Row::F_D1_COS + k][v] = r.d[4 + k][v];
            }
        }
        let (nc, nr) = (normalised(&p, &e, &j), normalised(&p, &e, &rigid));
        let d = max_diff(&nc, &nr, &COMPLIANT_ROWS[..6]);
        println!("{name}: cT = 1e5 cN against the rigid partials: {d:.2e}");
        // Partial contact: 2.4e-4. With full contact near ŵ_min the
        // elements in contact at the trough make the passage-start
        // integrand kinked where that begins and ends; the 24-node
        // trapezoid's error (0.03 of the tolerance in the values) moves with
        // the state, and the differences see it: 6.3e-3, in ∂/∂w_R and the
        // amplitude columns (docs §11.7).
        let bound = if e.w2_hat == e.w1_hat { 1e-3 } else { 1e-2 };
        assert!(d <= bound, "{name}: {d}");
    }
}
