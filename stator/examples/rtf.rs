//! Real-time factor of USMStator's Co-Simulation: simulated time over wall
//! time, per formulation and communication step, through the shell's
//! instance (what fmi2DoStep, fmi2SetReal and fmi2GetReal call) with a
//! coupling's traffic every step: the contact's reactions set (the linear
//! stand-in for the contact, fed back from the outputs), the outputs to the
//! contact read. Median of 7 runs.
//!
//!     cargo run --release -p usm_stator --example rtf
//!
//! With `once`, one run of one short case (instantaneous, square wave,
//! h = 2 us, 2 ms, fed back) for an instruction count:
//!
//!     valgrind --tool=callgrind target/release/examples/rtf once
use fmi2_shell::{Instance, Interface, Logger, Value};
use std::time::Instant;
use usm_stator::model::vars::Var;
use usm_stator::model::UsmStator;

const K_C: f64 = 2.61e8;
const D_C: f64 = 100.9;

fn real(i: &mut Instance<UsmStator>, v: Var) -> f64 {
    let mut out = [0.0];
    let _ = i.get(&[v as u32], &mut out, |_, x| Ok(x.as_f64()));
    out[0]
}

fn set(i: &mut Instance<UsmStator>, v: Var, x: f64) {
    let _ = i.set(&[v as u32], &[Value::Real(x)]);
}

/// Wall seconds per simulated second for `t_end` of simulated time.
fn run(formulation: i32, waveform: i32, h: f64, t_end: f64, feedback: bool) -> f64 {
    let mut i = Instance::<UsmStator>::new(Interface::CoSimulation, Logger::disabled());
    let _ = i.enter_initialization_mode();
    let _ = i.set(
        &[Var::formulation as u32, Var::waveform as u32],
        &[Value::Integer(formulation), Value::Integer(waveform)],
    );
    let _ = i.exit_initialization_mode();
    let n = (t_end / h).round() as usize;
    let omega = 2.0 * std::f64::consts::PI * 45e3;
    let start = Instant::now();
    for k in 0..n {
        if formulation == 1 {
            let w = [Var::w1, Var::w2, Var::w1_dot, Var::w2_dot].map(|v| real(&mut i, v));
            if feedback {
                set(&mut i, Var::F_d1, -K_C * w[0] - D_C * w[2]);
                set(&mut i, Var::F_d2, -K_C * w[1] - D_C * w[3]);
            }
        } else {
            let w = [Var::w1_hat, Var::w2_hat, Var::phi_m].map(|v| real(&mut i, v));
            if feedback {
                set(&mut i, Var::F_d1_sin, -K_C * w[0]);
                set(&mut i, Var::F_d2_sin, -K_C * w[1]);
                set(&mut i, Var::F_d1_cos, -D_C * omega * w[0]);
                set(&mut i, Var::F_d2_cos, -D_C * omega * w[1]);
            }
        }
        let _ = i.do_step(k as f64 * h, h);
    }
    let wall = start.elapsed().as_secs_f64();
    std::hint::black_box(real(&mut i, Var::w1));
    t_end / wall
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    if std::env::args().nth(1).as_deref() == Some("once") {
        println!("{:.1}", run(1, 1, 2e-6, 2e-3, true));
        return;
    }
    println!(
        "formulation  waveform     h        contact  real-time factor (median of 7)  us per step"
    );
    for (f, w, h, t_end, fb) in [
        (1, 1, 2e-6, 0.02, true),
        (1, 1, 5e-6, 0.02, true),
        (1, 2, 2e-6, 0.02, true),
        (1, 2, 5e-6, 0.02, true),
        (2, 1, 1e-4, 1.0, true),
        (2, 1, 1e-4, 1.0, false),
        (2, 1, 1e-3, 5.0, true),
    ] {
        let rtf = median((0..7).map(|_| run(f, w, h, t_end, fb)).collect());
        let name = if f == 1 { "instantaneous" } else { "envelope" };
        let wave = if w == 1 { "square" } else { "fundamental" };
        let contact = if fb { "fed back" } else { "none" };
        println!(
            "{name:13} {wave:11} {h:8.0e} {contact:9} {rtf:12.1}                    {:.2}",
            h / rtf * 1e6
        );
    }
}
