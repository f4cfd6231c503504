//! One hostile Co-Simulation step found by the fuzzer: USMDrive at its
//! defaults (phase_shift +90°, M_L 0) but phase 2's C_p = 1e-5 F, one 1 ms
//! step from rest at the FMU's 1e-8: the solver's work and the wall time.
//! `cargo run --release -p usm_drive_physics --example hostile_step`.
use std::time::Instant;
use usm_drive_physics::{DriveParams, Inputs, State, Stepper};

fn main() {
    let mut p = DriveParams::default();
    p.stator.phase[1].c_p = 1e-5;
    let u = Inputs {
        phase_shift: std::f64::consts::FRAC_PI_2,
        m_l: 0.0,
        ..Inputs::RATED
    };
    let mut s = State::at_rest(&p, &u).unwrap();
    let mut st = Stepper::new(1e-8, p.formulation).unwrap();
    let t0 = Instant::now();
    let r = st.advance(&p, &u, &mut s, 0.0, 1e-3);
    let st2 = st.stats();
    println!(
        "{:?}: wall {:.3} s, steps {}, rejected {}, rhs {}, jacobians {}, work units {} ({:.3} us each)",
        r.map_err(|e| e.to_string()),
        t0.elapsed().as_secs_f64(),
        st2.steps,
        st2.rejected,
        st2.rhs_evals,
        st2.jacobians,
        st2.work,
        t0.elapsed().as_secs_f64() * 1e6 / st2.work as f64
    );
}
