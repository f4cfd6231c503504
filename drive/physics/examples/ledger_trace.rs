//! The ledger's residual along the rated start-up, step by step, and the
//! solver's work: `cargo run --release -p usm_drive_physics --example
//! ledger_trace -- TOL H T_END [inst]`.
use usm_drive_physics::ledger::{closure, stored};
use usm_drive_physics::{DriveParams, Formulation, Inputs, State, StatorParams, Stepper, Waveform};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let tol: f64 = a.get(1).map_or(1e-6, |s| s.parse().unwrap());
    let h: f64 = a.get(2).map_or(1e-3, |s| s.parse().unwrap());
    let t_end: f64 = a.get(3).map_or(20e-3, |s| s.parse().unwrap());
    let f = if a.get(4).is_some_and(|s| s == "inst") {
        Formulation::Instantaneous
    } else {
        Formulation::Envelope
    };
    let p = DriveParams {
        stator: StatorParams::default().with_waveform(Waveform::Fundamental),
        formulation: f,
        ..DriveParams::default()
    };
    let u = Inputs::RATED;
    let mut s = State::at_rest(&p, &u).unwrap();
    let s0 = s;
    let mut st = Stepper::new(tol, f).unwrap();
    let n = (t_end / h).round() as usize;
    let start = std::time::Instant::now();
    for k in 0..n {
        let prev = s;
        let t0 = k as f64 * h;
        st.advance(&p, &u, &mut s, t0, (k + 1) as f64 * h - t0)
            .unwrap();
        let c = closure(
            &prev.energy,
            &stored(&p, &u, &prev.x),
            &s.energy,
            &stored(&p, &u, &s.x),
        );
        let tot = closure(
            &s0.energy,
            &stored(&p, &u, &s0.x),
            &s.energy,
            &stored(&p, &u, &s.x),
        );
        if n <= 40 || k % (n / 20) == 0 {
            println!(
                "t {:.4e}: step residual {:.3e} J (stator {:.3e}), total {:.3e} of input {:.4e} J; steps {}",
                (k + 1) as f64 * h,
                c.residual,
                c.stator_residual,
                tot.residual / tot.input,
                tot.input,
                st.stats().steps
            );
        }
    }
    let el = start.elapsed().as_secs_f64();
    let tot = closure(
        &s0.energy,
        &stored(&p, &u, &s0.x),
        &s.energy,
        &stored(&p, &u, &s.x),
    );
    let r = |v: f64| v / tot.input;
    println!(
        "of the input: residual {:.2e}, stator {:.2e}, port {:.2e}, rotor {:.2e}, axial {:.2e}; layer/port {:.2e}",
        r(tot.residual),
        r(tot.stator_residual),
        r(tot.port_residual),
        r(tot.rotor_residual),
        r(tot.axial_residual),
        r(tot.layer_and_port)
    );
    println!(
        "{:?}: {} s simulated in {el:.4} s wall ({:.0}x real time), {:?}",
        f,
        t_end,
        t_end / el,
        st.stats()
    );
}
