//! FMI 2.0's own hostile case (docs/reliability.md, "Inputs along their
//! derivatives obey the bounds"): input derivatives that
//! carry the extrapolated inputs past their bounds within a Co-Simulation
//! step. FMI 3.0 has no input derivatives (no fmi3SetInputDerivatives), so
//! it has no counterpart there.

use fmi2_shell::VarInfo;

use super::Fmu;
use crate::generator::{Call, Described, Driver, Fmi, Source, State, Status, DISCARD, ERROR, OK};

/// `x` within `info`'s range.
fn in_range(info: &VarInfo, x: f64) -> bool {
    info.min.is_none_or(|m| x >= m) && info.max.is_none_or(|m| x <= m)
}

impl<S: Source> Driver<'_, '_, Fmu, S> {
    /// Every Real of the model, read without counting the calls (the status
    /// and the values, bit for bit).
    fn all_reals(&self) -> (Status, Vec<u64>) {
        let vrs = self.fmu.reals();
        let mut out = vec![0.0; vrs.len()];
        // SAFETY: our live instance, arrays of nvr elements.
        let s = unsafe { self.fmu.call(self.c, Call::GetReal(&vrs, &mut out)) };
        (s, out.iter().map(|x| x.to_bits()).collect())
    }

    /// Input derivatives set at the start of a Co-Simulation step long
    /// enough for the extrapolated input to pass its bound by a factor 1.5
    /// to 4 of the distance: of order 1, of order 2, or both, as a parabola
    /// that peaks past the bound halfway and is back at its value at the
    /// step's end (an end-only check misses it). The step must be refused
    /// (Discard or Error) with the state unchanged, or end where the
    /// extrapolated input stayed within its range (OK, or a Discard that
    /// stopped before the bound). Where an FMU does not bound them
    /// (`Fmu::input_derivatives_bounded` false), a violation is counted in
    /// `Stats::known_defect_item2`, not failed.
    pub(super) fn input_derivative_overrun(&mut self) {
        let inputs = self.ranged(true);
        if self.me || self.state != State::EventOrStepComplete || inputs.is_empty() {
            return;
        }
        let v = self.src.pick(&inputs);
        let info = &self.fmu.desc.variables[v as usize];
        let is_max = self.src.chance(50);
        let (Some(b), Some(t0)) = (if is_max { info.max } else { info.min }, self.time()) else {
            return;
        };
        let (s, u) = self.get_reals(&[v]);
        if s != OK {
            return;
        }
        let u = u[0];
        let gap = if b == u {
            (if is_max { 1.0 } else { -1.0 }) * b.abs().max(1.0) * 1e-3
        } else {
            b - u
        };
        let tau = 10f64.powi(-(self.src.below(3) as i32) - 4);
        let factor = 1.5 + self.src.below(26) as f64 / 10.0;
        let h = tau * factor;
        // [u′, u″]: past the bound by `factor` at the end (orders 1, 2), or
        // at the peak h/2 of u + d1 s − d1 s²/h (both orders)
        let d = match self.src.below(10) {
            0..=5 => [gap / tau, 0.0],
            6..=7 => [0.0, 2.0 * gap / (tau * tau)],
            _ => {
                let d1 = 4.0 * factor * gap / h;
                [d1, -2.0 * d1 / h]
            }
        };
        let at = |t: f64| u + d[0] * (t - t0) + 0.5 * d[1] * (t - t0).powi(2);
        let peak = |t1: f64| {
            let mut ts = vec![t0, t1];
            if d[1] != 0.0 && t0 - d[0] / d[1] < t1 {
                ts.push(t0 - d[0] / d[1]);
            }
            ts.into_iter().map(at).find(|x| !in_range(info, *x))
        };
        let orders: Vec<i32> = [1, 2]
            .into_iter()
            .filter(|&k| d[k as usize - 1] != 0.0)
            .collect();
        if self.set_input_derivatives(v, &orders, d) != OK {
            return;
        }
        let before = self.all_reals();
        let (s, last) = self.step(t0, h);
        self.stats.overrun_steps += 1;
        let unchanged = || self.all_reals() == before;
        let violation = match s {
            OK => peak(t0 + h).map(|x| {
                format!(
                    "returned OK with {} extrapolated to {x:e} within it",
                    info.name
                )
            }),
            DISCARD if last > t0 => peak(last).map(|x| {
                format!(
                    "stopped at {last:e} with {} extrapolated to {x:e}",
                    info.name
                )
            }),
            DISCARD if last == t0 && !unchanged() => {
                Some("was discarded at its start but changed the state".into())
            }
            ERROR if self.all_reals().0 == OK && !unchanged() => {
                Some("returned Error but changed the state".into())
            }
            _ => None,
        };
        if self.state == State::EventOrStepComplete {
            // Back to a held input, so that the sequence's next steps cost
            // what ordinary steps cost.
            self.set_input_derivatives(v, &orders, [0.0; 2]);
        }
        if let Some(what) = violation {
            let name = info.name;
            self.overrun_found(format!(
                "fmi2DoStep({t0:e}, {h:e}) after [d/dt, d2/dt2] {name} = {d:?} {what}"
            ));
        }
    }

    /// fmi2SetRealInputDerivatives of input `v` for `orders` (1, 2 or
    /// both), `values` being [u′, u″].
    fn set_input_derivatives(&mut self, v: u32, orders: &[i32], values: [f64; 2]) -> Status {
        let (c, f) = (self.c, &self.fmu.api);
        let vrs = vec![v; orders.len()];
        let vals: Vec<f64> = orders.iter().map(|&k| values[k as usize - 1]).collect();
        let name = self.fmu.desc.variables[v as usize].name;
        let detail = format!("[{name}], orders {orders:?}, {vals:?}");
        self.call("fmi2SetRealInputDerivatives", detail, || {
            // SAFETY: our live instance, arrays of orders.len() elements.
            unsafe {
                (f.fmi2SetRealInputDerivatives)(
                    c,
                    vrs.as_ptr(),
                    vrs.len(),
                    orders.as_ptr(),
                    vals.as_ptr(),
                )
            }
        })
    }

    /// A step carried an input past its bound: a violation, or the known
    /// defect of inputs extrapolated past their bounds where the FMU says so
    /// (recorded, clearly marked).
    fn overrun_found(&mut self, what: String) {
        if self.fmu.input_derivatives_bounded {
            self.fail(&what);
        }
        self.stats.known_defect_item2 += 1;
        self.log.push(format!(
            "KNOWN DEFECT (input derivatives carried past the bounds), not failed: {what}"
        ));
    }
}
