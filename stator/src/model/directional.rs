//! fmi2GetDirectionalDerivative of USMStator: the state derivatives exact
//! (the formulation's ∂f/∂x and ∂f/∂u, or one difference of unit step for
//! an input the right-hand side is affine in), the outputs by central
//! differences, the integrals 0; the why and the accuracy: docs/stator.md,
//! "Directional derivatives".
#![forbid(unsafe_code)]
use super::variables::{get_output, Inputs, Variables};
use super::vars::{input, Direction, Wanted, N_STATES, N_UNKNOWNS};

/// The central differences' step, in units of the scale of the
/// direction's largest component.
pub const RELATIVE_STEP: f64 = 1e-6;

/// The rows `wanted` along `d` of [`UNKNOWNS`](super::vars::UNKNOWNS):
/// the state derivatives' exact, the computed outputs' by central
/// differences of the model evaluated at (x, u) ± ε d (ε: the generated
/// `Direction::difference_step`).
pub(super) fn rows(v: &Variables, d: &Direction, wanted: &Wanted) -> [f64; N_UNKNOWNS] {
    let mut rows = [0.0; N_UNKNOWNS];
    if wanted.any_derivative() {
        rows[..N_STATES].copy_from_slice(&rate_along(v, d));
    }
    let (u0, gain) = (v.inputs.to_array(), v.params.sensor_gain);
    let eps = d.difference_step(&u0, RELATIVE_STEP);
    let at = |s: f64| {
        let mut w = v.clone();
        let (x, u) = d.displaced(&v.x, &u0, s * eps);
        (w.x, w.inputs) = (x, Inputs::from_array(u));
        w.evaluate_with(&w.params()).out
    };
    let mut sides = None;
    for (r, c) in wanted.computed() {
        let (ahead, behind) = sides.get_or_insert_with(|| (at(1.0), at(-1.0)));
        rows[r] = (get_output(c, ahead, gain) - get_output(c, behind, gain)) / (2.0 * eps);
    }
    rows
}

/// (∂f/∂x) dx + (∂f/∂u) du in the FMU's state order (the other
/// formulation's states have none).
fn rate_along(v: &Variables, d: &Direction) -> [f64; N_STATES] {
    let (p, f, map) = (v.params(), v.formulated(), v.params.formulation.state_map());
    let (j, dx) = (f.jacobian(&p), map.gather(&d.dx));
    let mut rate: [f64; 9] = std::array::from_fn(|r| (0..9).map(|c| j[r][c] * dx[c]).sum());
    let (per_f_s, per_shift) = f.frequency_and_shift_rates(&p);
    let exact = [(input::f_s, per_f_s), (input::phase_shift, Some(per_shift))];
    let (f0, u0) = (f.outputs(&p).dx, v.inputs.to_array());
    for (k, &du) in d.du.iter().enumerate().filter(|(_, du)| **du != 0.0) {
        let column = match exact.iter().find(|(slot, _)| *slot == k) {
            Some((_, Some(column))) => *column,
            _ => {
                // affine in this input: the difference over a unit step
                let mut shifted = v.clone();
                let mut u = u0;
                u[k] += 1.0;
                shifted.inputs = Inputs::from_array(u);
                let f1 = shifted.formulated().outputs(&shifted.params()).dx;
                std::array::from_fn(|r| f1[r] - f0[r])
            }
        };
        (0..9).for_each(|r| rate[r] += du * column[r]);
    }
    map.spread(&rate)
}
