//! Shared by the drive's tests: runs of the drive from rest.
#![allow(dead_code)]
use usm_drive_physics::{DriveParams, Formulation, Inputs, State, StatorParams, Stepper, Waveform};

/// A run of the drive from rest under `u` at communication step `h` to
/// `t_end`, tolerance `tol`: the state at every communication point.
pub fn run(p: &DriveParams, u: &Inputs, tol: f64, h: f64, t_end: f64) -> Vec<(f64, State)> {
    let mut s = State::at_rest(p, u).unwrap();
    let mut st = Stepper::new(tol, p.formulation).unwrap();
    let n = (t_end / h).round() as usize;
    let mut out = vec![(0.0, s)];
    for k in 0..n {
        let t0 = k as f64 * h;
        st.advance(p, u, &mut s, t0, (k + 1) as f64 * h - t0)
            .unwrap();
        out.push(((k + 1) as f64 * h, s));
    }
    out
}

/// The drive's default parameters (the two FMUs' defaults, which
/// tests/equivalence.rs checks) with `formulation` and `waveform`.
pub fn params(formulation: Formulation, waveform: Waveform) -> DriveParams {
    DriveParams {
        stator: StatorParams::default().with_waveform(waveform),
        formulation,
        ..DriveParams::default()
    }
}
