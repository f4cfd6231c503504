//! The core's averaged steady-state solver (`physics::steady`) on a grid, as
//! JSON: the oracle of tests/python/test_sweep.py for pack/sweep.
//!
//! cargo run --release --example steady_json -- \
//!     --w-hat 0.8e-6,0.98e-6 --f-n 100,200,300 --phi-m-deg -90 --loads 0,0.1,0.2
//!
//! `--loads` are fractions of the Coulomb limit μ F_N R_w, signed by the
//! driving direction of the wave (as pack/sweep does). Prints one JSON object
//! {"params": {...}, "points": [{w_hat, F_N, phi_m, M_L, omega_R, torque, P_m,
//! p_t, eta, kx0, ok, error}]} on stdout. Default parameters: Table I, f_s 45 kHz.
use usm_contact::physics::steady::{driving_direction, steady_state, Operating};
use usm_contact::physics::{ContactParams, Sinusoidal};

fn list(s: &str) -> Vec<f64> {
    s.split(',')
        .filter(|x| !x.trim().is_empty())
        .map(|x| {
            x.trim()
                .parse()
                .unwrap_or_else(|_| panic!("not a number: {x}"))
        })
        .collect()
}

fn num(x: f64) -> String {
    if x.is_finite() {
        format!("{x:e}")
    } else {
        "null".into()
    }
}

fn main() {
    let mut w_hat = vec![0.98e-6];
    let mut f_n = vec![400.0];
    let mut phi_m = vec![-90.0];
    let mut loads = vec![0.0, 0.2, 0.4];
    let mut f_s = 45e3;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let v = args.next().unwrap_or_else(|| panic!("{a} needs a value"));
        match a.as_str() {
            "--w-hat" => w_hat = list(&v),
            "--f-n" => f_n = list(&v),
            "--phi-m-deg" => phi_m = list(&v),
            "--loads" => loads = list(&v),
            "--f-s" => f_s = v.parse().expect("--f-s HZ"),
            other => panic!("unknown argument {other}"),
        }
    }
    let p = ContactParams::TABLE_I;
    let mut out = Vec::new();
    for &w in &w_hat {
        for &fnn in &f_n {
            for &ph in &phi_m {
                let exc = Sinusoidal {
                    w1_hat: w,
                    w2_hat: w,
                    phi_m: ph.to_radians(),
                    f_s,
                };
                let d = driving_direction(&exc);
                for &l in &loads {
                    let m_l = d * l * p.mu * fnn * p.r_w;
                    let r = steady_state(&p, &exc, fnn, Operating::Torque(m_l));
                    let line = match r {
                        Ok(s) => format!(
                            "{{\"w_hat\": {}, \"F_N\": {}, \"phi_m_deg\": {}, \"load\": {}, \"M_L\": {}, \"omega_R\": {}, \"torque\": {}, \"P_m\": {}, \"p_t\": {}, \"eta\": {}, \"kx0\": {}, \"ok\": true, \"error\": null}}",
                            num(w), num(fnn), num(ph), num(l), num(m_l), num(s.omega_r), num(s.torque), num(s.p_m), num(s.p_t), num(s.eta), num(s.kx0)
                        ),
                        Err(e) => format!(
                            "{{\"w_hat\": {}, \"F_N\": {}, \"phi_m_deg\": {}, \"load\": {}, \"M_L\": {}, \"ok\": false, \"error\": {:?}}}",
                            num(w), num(fnn), num(ph), num(l), num(m_l), e.to_string()
                        ),
                    };
                    out.push(line);
                }
            }
        }
    }
    println!(
        "{{\"params\": {{\"n\": {}, \"a\": {}, \"cN_k\": {}, \"R_w\": {}, \"mu\": {}, \"f_s\": {}}},\n \"points\": [\n  {}\n ]}}",
        num(p.n), num(p.a), num(p.cn_k), num(p.r_w), num(p.mu), num(f_s),
        out.join(",\n  ")
    );
}
