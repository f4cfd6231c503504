//! The core's averaged steady-state solver (`physics::steady`) on a grid, as
//! JSON: the oracle of tests/python/test_sweep.py for pack/sweep.
//!
//! cargo run --release --example steady_json -- \
//!     --w-hat 0.8e-6,0.98e-6 --f-n 100,200,300 --phi-m-deg -90 --loads 0,0.1,0.2
//!
//! `--loads` are fractions of the Coulomb limit μ F_N R_w, signed by the
//! driving direction of the wave (as pack/sweep does). Prints one JSON object
//! {"params": {...}, "points": [{w_hat, F_N, phi_m_deg, load, M_L, omega_R,
//! torque, P_m, p_t, eta, kx0, ok, error}]} on stdout (non-finite numbers as
//! null). Default parameters: Table I, f_s 45 kHz.
use serde_json::{json, Value};
use usm_contact::physics::steady::{driving_direction, steady_state, Operating};
use usm_contact::physics::{ContactParams, Sinusoidal};

/// The grid (see the module doc).
#[derive(clap::Parser)]
struct Args {
    /// Wave amplitudes ŵ1 = ŵ2, m.
    #[arg(long, value_delimiter = ',', default_value = "0.98e-6")]
    w_hat: Vec<f64>,
    /// Axial forces F_N, N.
    #[arg(long, value_delimiter = ',', default_value = "400")]
    f_n: Vec<f64>,
    /// Temporal phases φm, degrees.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "-90",
        allow_negative_numbers = true
    )]
    phi_m_deg: Vec<f64>,
    /// Loads as fractions of μ F_N R_w.
    #[arg(long, value_delimiter = ',', default_value = "0,0.2,0.4")]
    loads: Vec<f64>,
    /// Carrier frequency, Hz.
    #[arg(long, default_value_t = 45e3)]
    f_s: f64,
}

/// One grid point, solved.
fn point(p: &ContactParams, exc: &Sinusoidal, f_n: f64, phi_deg: f64, load: f64) -> Value {
    let m_l = driving_direction(exc) * load * p.mu * f_n * p.r_w;
    let mut v =
        json!({"w_hat": exc.w1_hat, "F_N": f_n, "phi_m_deg": phi_deg, "load": load, "M_L": m_l});
    let extra = match steady_state(p, exc, f_n, Operating::Torque(m_l)) {
        Ok(s) => json!({"omega_R": s.omega_r, "torque": s.torque, "P_m": s.p_m, "p_t": s.p_t,
                        "eta": s.eta, "kx0": s.kx0, "ok": true, "error": null}),
        Err(e) => json!({"ok": false, "error": e.to_string()}),
    };
    if let (Some(o), Value::Object(e)) = (v.as_object_mut(), extra) {
        o.extend(e);
    }
    v
}

fn main() {
    let a = <Args as clap::Parser>::parse();
    let p = ContactParams::TABLE_I;
    let mut points = Vec::new();
    for &w in &a.w_hat {
        for &f_n in &a.f_n {
            for &ph in &a.phi_m_deg {
                let exc = Sinusoidal {
                    w1_hat: w,
                    w2_hat: w,
                    phi_m: ph.to_radians(),
                    f_s: a.f_s,
                };
                points.extend(a.loads.iter().map(|&l| point(&p, &exc, f_n, ph, l)));
            }
        }
    }
    let out = json!({
        "params": {"n": p.n, "a": p.a, "cN_k": p.cn_k, "R_w": p.r_w, "mu": p.mu, "f_s": a.f_s},
        "points": points,
    });
    println!("{out}");
}
