//! Tests of the Co-Simulation integrator (ROS34PW2) against closed forms,
//! its order conditions, empirical order, robustness and state round trip.

use nalgebra::{SMatrix, SVector};
use usm_contact::solver::ros34pw2;
use usm_contact::solver::*;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

// ---------------------------------------------------------------------------
// Allocation counter, per thread (the test harness allocates on other threads).

struct Counting;
thread_local! {
    static ALLOCS: Cell<u64> = const { Cell::new(0) };
}
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        let _ = ALLOCS.try_with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        let _ = ALLOCS.try_with(|c| c.set(c.get() + 1));
        unsafe { System.realloc(p, l, n) }
    }
}
#[global_allocator]
static GLOBAL: Counting = Counting;
fn allocs() -> u64 {
    ALLOCS.with(|c| c.get())
}

// ---------------------------------------------------------------------------
// Helpers.

/// The rotor's number of states, of most test problems here.
const N: usize = 3;

/// max_i |x_i − e_i| / (atol_i + rtol·|e_i|): the error in units of the tolerance.
fn err_in_tol<const M: usize>(integ: &Integrator<M>, x: &[f64; M], exact: &[f64; M]) -> f64 {
    let atol = integ.atol();
    (0..M)
        .map(|i| (x[i] - exact[i]).abs() / (atol[i] + integ.rtol() * exact[i].abs()))
        .fold(0.0, f64::max)
}

fn max_abs_diff<const M: usize>(a: &[f64; M], b: &[f64; M]) -> f64 {
    (0..M).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max)
}

/// Closed form of x'' + 2ζω x' + ω² x = a + c sin(Ωt), x(0) = x0, x'(0) = v0
/// (underdamped): returns (x, x').
#[allow(clippy::too_many_arguments)]
fn forced_oscillator(
    zeta: f64,
    w: f64,
    a: f64,
    c: f64,
    big_w: f64,
    x0: f64,
    v0: f64,
    t: f64,
) -> (f64, f64) {
    let d = (w * w - big_w * big_w).powi(2) + (2.0 * zeta * w * big_w).powi(2);
    let pa = c * (w * w - big_w * big_w) / d;
    let pb = -c * 2.0 * zeta * w * big_w / d;
    let xs = a / (w * w);
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let c1 = x0 - xs - pb;
    let c2 = (v0 - pa * big_w + zeta * w * c1) / wd;
    let e = (-zeta * w * t).exp();
    let (s, co) = (wd * t).sin_cos();
    let (sp, cp) = (big_w * t).sin_cos();
    let x = xs + pa * sp + pb * cp + e * (c1 * co + c2 * s);
    let v = pa * big_w * cp - pb * big_w * sp
        + e * (-zeta * w * (c1 * co + c2 * s) + wd * (-c1 * s + c2 * co));
    (x, v)
}

/// A rotor-like model with the time scales of the motor (Table I defaults):
/// Hertz-like one-sided contact (stiffness ≈ 4.3e8 N/m at F_N = 400 N),
/// m_R = 0.1 kg, d_Z = 2000 N·s/m, a ripple |sin(ω_s t)| at 2·f_s with kinks,
/// and a torque/speed characteristic with run-up ≈ 0.1–1 ms.
fn rotor(ripple: f64) -> impl FnMut(f64, &[f64; N]) -> [f64; N] {
    let (m, d, f_n, j): (f64, f64, f64, f64) = (0.1, 2000.0, 400.0, 1e-4);
    let delta_eq = 1.5 * f_n / 4.3e8;
    let kc = f_n / delta_eq.powf(1.5);
    let w0 = 0.5e-6; // stator surface height the rotor presses on
    let ws = 2.0 * std::f64::consts::PI * 45e3;
    let (mu, rw, omega0, m_load) = (0.3, 0.044, 7.0, 2.0);
    move |t: f64, x: &[f64; N]| {
        let pen = w0 - x[0];
        let fc = if pen > 0.0 { kc * pen.powf(1.5) } else { 0.0 };
        let fc = fc * (1.0 + ripple * (ws * t).sin().abs());
        let torque = mu * fc * rw * (1.0 - x[2] / omega0);
        [x[1], (fc - f_n - d * x[1]) / m, (torque - m_load) / j]
    }
}
const ROTOR_NOMINAL: [f64; N] = [1e-6, 1e-3, 5.0];
fn rotor_x0() -> [f64; N] {
    [0.0, 0.0, 0.0]
}

// ---------------------------------------------------------------------------
// Coefficients.

#[test]
fn order_conditions_and_l_stability() {
    type M4 = SMatrix<f64, 4, 4>;
    type V4 = SVector<f64, 4>;
    let a = M4::from_fn(|i, j| ros34pw2::ALPHA[i][j]);
    let g = M4::from_fn(|i, j| {
        if i == j {
            ros34pw2::GAMMA
        } else {
            ros34pw2::GAMMA_IJ[i][j]
        }
    });
    let b = V4::from_fn(|i, _| ros34pw2::B[i]);
    let bh = V4::from_fn(|i, _| ros34pw2::B_HAT[i]);
    let one = V4::repeat(1.0);
    let c = a * one;
    let c2 = c.component_mul(&c);
    let tol = 1e-14;
    let check = |name: &str, v: f64, want: f64| {
        assert!((v - want).abs() < tol, "{name}: {v} vs {want}");
    };
    // Order 3 of the W-method: the exact solution has no term in the
    // arbitrary matrix W, so every elementary weight with Γ must vanish.
    check("b·1", b.dot(&one), 1.0);
    check("b·c", b.dot(&c), 0.5);
    check("b·c²", b.dot(&c2), 1.0 / 3.0);
    check("b·Ac", b.dot(&(a * c)), 1.0 / 6.0);
    check("b·Γ1", b.dot(&(g * one)), 0.0);
    check("b·ΓΓ1", b.dot(&(g * g * one)), 0.0);
    check("b·Γc", b.dot(&(g * c)), 0.0);
    check("b·AΓ1", b.dot(&(a * g * one)), 0.0);
    // Embedded order 2 (as a W-method).
    check("b̂·1", bh.dot(&one), 1.0);
    check("b̂·c", bh.dot(&c), 0.5);
    check("b̂·Γ1", bh.dot(&(g * one)), 0.0);
    // The embedded method must not be of order 3, or the estimate is void.
    assert!((bh.dot(&c2) - 1.0 / 3.0).abs() > 1e-3);
    // L-stability: R(∞) = 1 − bᵀ(A+Γ)⁻¹1 = 0 (and for the embedded method too).
    let inv = (a + g).try_inverse().expect("A+Γ invertible");
    check("R(∞)", 1.0 - b.dot(&(inv * one)), 0.0);
    // The embedded method is only A-stable-ish at infinity: |R̂(∞)| < 1.
    let rh_inf = 1.0 - bh.dot(&(inv * one));
    println!("R̂(∞) = {rh_inf}");
    assert!(rh_inf.abs() < 1.0, "R̂(∞) = {rh_inf}");
    // A-stability spot check: |R(iy)| ≤ 1 on the imaginary axis.
    for k in 0..200 {
        let y = 10f64.powf(-3.0 + 0.05 * k as f64);
        // R(z) = 1 + z bᵀ (I − z(A+Γ))⁻¹ 1, evaluated in complex arithmetic.
        use nalgebra::Complex;
        let z = Complex::new(0.0, y);
        let m = SMatrix::<Complex<f64>, 4, 4>::from_fn(|i, j| {
            let id = if i == j { 1.0 } else { 0.0 };
            Complex::new(id, 0.0) - z * (a[(i, j)] + g[(i, j)])
        });
        let s = m
            .lu()
            .solve(&SVector::<Complex<f64>, 4>::repeat(Complex::new(1.0, 0.0)))
            .expect("solvable");
        let r = Complex::new(1.0, 0.0)
            + z * (0..4).fold(Complex::new(0.0, 0.0), |acc, i| acc + s[i] * b[i]);
        assert!(r.norm() <= 1.0 + 1e-12, "|R({y}i)| = {}", r.norm());
    }
}

// ---------------------------------------------------------------------------
// Closed forms.

#[test]
fn exponential_decay_error_follows_tolerance() {
    let mut f = |_t: f64, x: &[f64; N]| [-x[0], -2.0 * x[1], -0.5 * x[2]];
    let t1: f64 = 5.0;
    let exact = [(-t1).exp(), (-2.0 * t1).exp(), (-0.5 * t1).exp()];
    let mut prev = f64::INFINITY;
    for k in 4..=8 {
        let rtol = 10f64.powi(-k);
        let mut integ = Integrator::new(rtol, [1.0; N]);
        let mut x = [1.0; N];
        integ.advance(&mut f, 0.0, &mut x, t1).unwrap();
        let e = err_in_tol(&integ, &x, &exact);
        let abs = max_abs_diff(&x, &exact);
        println!(
            "decay rtol {rtol:e}: err {abs:.3e} = {e:.2} tol, {:?}",
            integ.stats()
        );
        assert!(e < 5.0, "rtol {rtol:e}: error {e} tolerances");
        assert!(abs < 0.5 * prev, "error must fall with the tolerance");
        prev = abs;
    }
}

#[test]
fn damped_oscillator_error_follows_tolerance() {
    let (zeta, w) = (0.05, 2.0 * std::f64::consts::PI);
    let mut f = |_t: f64, x: &[f64; N]| [x[1], -2.0 * zeta * w * x[1] - w * w * x[0], -3.0 * x[2]];
    let t1 = 3.0;
    let (xe, ve) = forced_oscillator(zeta, w, 0.0, 0.0, 1.0, 1.0, 0.0, t1);
    let exact = [xe, ve, (-3.0 * t1).exp()];
    let mut prev = f64::INFINITY;
    for k in 4..=8 {
        let rtol = 10f64.powi(-k);
        let mut integ = Integrator::new(rtol, [1.0, w, 1.0]);
        let mut x = [1.0, 0.0, 1.0];
        integ.advance(&mut f, 0.0, &mut x, t1).unwrap();
        let e = err_in_tol(&integ, &x, &exact);
        let abs = max_abs_diff(&x, &exact);
        println!(
            "oscillator rtol {rtol:e}: err {abs:.3e} = {e:.2} tol, {:?}",
            integ.stats()
        );
        assert!(e < 20.0, "rtol {rtol:e}: error {e} tolerances");
        assert!(abs < 0.5 * prev, "error must fall with the tolerance");
        prev = abs;
    }
}

#[test]
fn stiff_linear_system_takes_few_steps() {
    // x' = P D P⁻¹ x with eigenvalues −1e7, −1, −10, coupled (non-normal).
    type M3 = SMatrix<f64, 3, 3>;
    let p = M3::new(1.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 0.0, 2.0);
    let pinv = p.try_inverse().unwrap();
    let lam = [-1e7, -1.0, -10.0];
    let a = p * M3::from_diagonal(&SVector::from(lam)) * pinv;
    let mut f = move |_t: f64, x: &[f64; N]| {
        let y = a * SVector::from(*x);
        [y[0], y[1], y[2]]
    };
    let x0 = [1.0, 2.0, -1.0];
    let t1 = 5.0;
    let z0 = pinv * SVector::from(x0);
    let ze = SVector::<f64, 3>::from_fn(|i, _| z0[i] * (lam[i] * t1).exp());
    let xe = p * ze;
    let exact = [xe[0], xe[1], xe[2]];
    let mut integ = Integrator::new(1e-6, [1.0; N]);
    let mut x = x0;
    integ.advance(&mut f, 0.0, &mut x, t1).unwrap();
    let st = integ.stats();
    let e = err_in_tol(&integ, &x, &exact);
    println!("stiff: err {e:.2} tol, {st:?}");
    assert!(e < 20.0, "error {e} tolerances");
    // An explicit method would need > 1e7 steps; accuracy alone needs ~100.
    assert!(st.steps < 200, "{st:?}");
    assert!(st.rejected < 20, "{st:?}");
    // The stiff transient is over after ~1e-6 s: the late steps are large.
    assert!(integ.step_size().unwrap() > 0.05);
}

#[test]
fn forced_oscillator_matches_closed_form() {
    let (zeta, w, big_w) = (0.1, 5.0, 3.0);
    let mut f = move |t: f64, x: &[f64; N]| {
        [
            x[1],
            (big_w * t).sin() - 2.0 * zeta * w * x[1] - w * w * x[0],
            (big_w * t).cos(),
        ]
    };
    let t1 = 10.0;
    let (xe, ve) = forced_oscillator(zeta, w, 0.0, 1.0, big_w, 1.0, 0.0, t1);
    let exact = [xe, ve, (big_w * t1).sin() / big_w];
    for rtol in [1e-4, 1e-6, 1e-8] {
        let mut integ = Integrator::new(rtol, [1.0, w, 1.0]);
        let mut x = [1.0, 0.0, 0.0];
        integ.advance(&mut f, 0.0, &mut x, t1).unwrap();
        let e = err_in_tol(&integ, &x, &exact);
        println!("forced rtol {rtol:e}: {e:.2} tol, {:?}", integ.stats());
        assert!(e < 20.0, "rtol {rtol:e}: error {e} tolerances");
    }
}

#[test]
fn rotor_scaled_forced_oscillator_with_stiff_speed() {
    // m ẅ + d ẇ + k w = F0 + F1 sin(2π·90 kHz·t) at the motor's scales
    // (w ~ 1e-6 m), plus ω̇ = −1e7 (ω − 5): tolerances must follow the nominals.
    let (m, d, k, f0, f1): (f64, f64, f64, f64, f64) = (0.1, 2000.0, 4.3e8, 400.0, 20.0);
    let w = (k / m).sqrt();
    let zeta = d / (2.0 * (k * m).sqrt());
    let big_w = 2.0 * std::f64::consts::PI * 90e3;
    let lam = 1e7;
    let mut f = move |t: f64, x: &[f64; N]| {
        [
            x[1],
            (f0 + f1 * (big_w * t).sin() - d * x[1] - k * x[0]) / m,
            -lam * (x[2] - 5.0),
        ]
    };
    let t1 = 0.5e-3;
    let (xe, ve) = forced_oscillator(zeta, w, f0 / m, f1 / m, big_w, 0.0, 0.0, t1);
    let exact = [xe, ve, 5.0 + (0.0 - 5.0) * (-lam * t1).exp()];
    let mut integ = Integrator::new(1e-6, ROTOR_NOMINAL);
    let mut x = [0.0; N];
    integ.advance(&mut f, 0.0, &mut x, t1).unwrap();
    let e = err_in_tol(&integ, &x, &exact);
    println!(
        "rotor-scale oscillator: {e:.2} tol, x {x:?} vs {exact:?}, {:?}",
        integ.stats()
    );
    assert!(e < 20.0, "error {e} tolerances");
}

// ---------------------------------------------------------------------------
// Communication-step independence, steady state, Jacobian reuse.

fn run_pieces(ripple: f64, rtol: f64, t_end: f64, pieces: u64) -> ([f64; N], Stats) {
    let mut f = rotor(ripple);
    let mut integ = Integrator::new(rtol, ROTOR_NOMINAL);
    let mut x = rotor_x0();
    for k in 0..pieces {
        // Communication points computed, not accumulated.
        let ta = t_end * k as f64 / pieces as f64;
        let tb = t_end * (k + 1) as f64 / pieces as f64;
        integ.advance(&mut f, ta, &mut x, tb).unwrap();
    }
    (x, integ.stats())
}

#[test]
fn result_independent_of_communication_step() {
    let rtol = 1e-6;
    let t_end = 1e-3;
    let reference = run_pieces(0.05, 1e-9, t_end, 1).0;
    let one = run_pieces(0.05, rtol, t_end, 1);
    let micro = run_pieces(0.05, rtol, t_end, 1000); // T/1000 = 1 µs pieces
    let odd = run_pieces(0.05, rtol, t_end, 333); // not commensurate with the carrier
    let integ = Integrator::new(rtol, ROTOR_NOMINAL);
    for (name, (x, st)) in [("1", one), ("1000 × 1 µs", micro), ("333", odd)] {
        let e = err_in_tol(&integ, &x, &reference);
        println!("{name} pieces: {e:.2} tol vs reference, {st:?}");
        assert!(e < 20.0, "{name}: {e} tolerances off the reference");
    }
    let d1 = err_in_tol(&integ, &one.0, &micro.0);
    let d2 = err_in_tol(&integ, &one.0, &odd.0);
    println!("1 vs 1000: {d1:.2} tol, 1 vs 333: {d2:.2} tol");
    assert!(d1 < 20.0 && d2 < 20.0);
    // 1 µs pieces are below the natural step: about one step each, no more.
    assert!(micro.1.steps <= 1000 + one.1.steps, "{:?}", micro.1);
}

#[test]
fn steady_state_takes_communication_sized_steps() {
    // Ideal wave (no ripple): the solution settles and, in 1 ms communication
    // steps, each call should take one step once the transient is over —
    // the clipped last step must not shrink the remembered step size.
    let mut f = rotor(0.0);
    let mut integ = Integrator::new(1e-6, ROTOR_NOMINAL);
    let mut x = rotor_x0();
    let dt = 1e-3;
    let mut late_steps = 0;
    for k in 0..60u64 {
        let before = integ.stats().steps;
        integ
            .advance(&mut f, k as f64 * dt, &mut x, (k + 1) as f64 * dt)
            .unwrap();
        if k >= 40 {
            late_steps += integ.stats().steps - before;
        }
    }
    let st = integ.stats();
    println!("steady: x {x:?}, h {:?}, {st:?}", integ.step_size());
    assert!(late_steps <= 20, "{late_steps} steps in the last 20 calls");
    assert!(integ.step_size().unwrap() >= dt);
    assert!(st.jacobians * 3 < st.steps, "Jacobian reused: {st:?}");
    // Expected steady state: axial balance and torque = load.
    assert!((x[2] - 7.0 * (1.0 - 2.0 / (0.3 * 400.0 * 0.044))).abs() < 1e-4);
    assert!(x[1].abs() < 1e-8);
}

#[test]
fn clipped_step_keeps_step_size_memory() {
    let mut f = rotor(0.0);
    let mut integ = Integrator::new(1e-6, ROTOR_NOMINAL);
    let mut x = rotor_x0();
    integ.advance(&mut f, 0.0, &mut x, 0.05).unwrap();
    let h = integ.step_size().unwrap();
    assert!(h > 1e-3, "settled: h = {h}");
    // A short communication step clips; the memory must survive it.
    integ.advance(&mut f, 0.05, &mut x, 0.05 + 1e-7).unwrap();
    assert!(
        integ.step_size().unwrap() >= h,
        "{:?} < {h}",
        integ.step_size()
    );
}

#[test]
fn max_step_is_respected() {
    let mut f = rotor(0.0);
    let mut integ = Integrator::new(1e-6, ROTOR_NOMINAL);
    integ.set_max_step(1e-6);
    let mut x = rotor_x0();
    integ.advance(&mut f, 0.0, &mut x, 1e-3).unwrap();
    assert!(integ.stats().steps >= 1000, "{:?}", integ.stats());
}

/// The FD-Jacobian path gives today the bits it gave before the solver was
/// restructured (values recorded from that code): a refactoring that
/// changes a single rounding shows up here.
#[test]
fn results_bit_identical_to_recorded() {
    let cases = [
        (
            0.0,
            [0xbeae0afcea33ea35, 0x3ceb4d28ad02bd14, 0x401164d93641e9f5],
            (1499, 39, 6866, 188),
            4542503522391573472,
        ),
        (
            0.05,
            // Re-recorded when ∂f/∂t's difference step became the step h
            // instead of √eps·t (same step counts; ω_R changed by 3e-13).
            [0xbead10cb321ffa7a, 0xbed79612e44d9928, 0x401164d65a5d3b7f],
            (19248, 1780, 92453, 2530),
            4515876467320315388,
        ),
    ];
    for (ripple, x_bits, (steps, rejected, rhs_evals, jacobians), h_bits) in cases {
        let mut f = rotor(ripple);
        let mut integ = Integrator::new(1e-6, ROTOR_NOMINAL);
        let mut x = rotor_x0();
        for k in 0..300u64 {
            let (ta, tb) = (k as f64 * 1e-5, (k + 1) as f64 * 1e-5);
            integ.advance(&mut f, ta, &mut x, tb).unwrap();
        }
        let want = Stats {
            steps,
            rejected,
            rhs_evals,
            jacobians,
            // a closure reports no work of its own: one unit a call
            work: rhs_evals + jacobians,
        };
        assert_eq!(x.map(f64::to_bits), x_bits, "ripple {ripple}: {x:?}");
        assert_eq!(integ.stats(), want, "ripple {ripple}");
        assert_eq!(integ.step_size().map(f64::to_bits), Some(h_bits));
    }
}

// ---------------------------------------------------------------------------
// Empirical order of the fixed-step method.

/// y0' = −2t y0² (y0 = 1/(1+t²)), y'' + y = cos t (y = t sin t / 2).
fn order_problem(t: f64, x: &[f64; N]) -> [f64; N] {
    [-2.0 * t * x[0] * x[0], x[2], -x[1] + t.cos()]
}
fn order_exact(t: f64) -> [f64; N] {
    [
        1.0 / (1.0 + t * t),
        0.5 * t * t.sin(),
        0.5 * (t.sin() + t * t.cos()),
    ]
}

/// Fixed-step integration; `jac_mode`: 0 = fresh FD Jacobian every step,
/// 1 = a wrong one (½·∂f/∂x, ∂f/∂t = 0), testing the W-property.
/// `embedded`: advance with the order-2 solution instead.
#[allow(clippy::needless_range_loop)]
fn fixed_step_error(n: u32, jac_mode: u8, embedded: bool) -> f64 {
    let (t0, t1) = (0.0, 2.0);
    let h = (t1 - t0) / n as f64;
    let mut f = order_problem;
    let mut x = order_exact(t0);
    let nominal = [1.0; N];
    for k in 0..n {
        let t = t0 + h * k as f64;
        let f0 = f(t, &x);
        let mut jac = ros34pw2::fd_jacobian(&mut f, t, &x, &f0, h, &nominal).unwrap();
        if jac_mode == 1 {
            for r in jac.dfdx.iter_mut() {
                for v in r.iter_mut() {
                    *v *= 0.5;
                }
            }
            jac.dfdt = [0.0; N];
        }
        let r = ros34pw2::step(&mut f, t, &x, &f0, h, &jac, &nominal).unwrap();
        for i in 0..N {
            x[i] = if embedded {
                r.x1[i] - r.err[i]
            } else {
                r.x1[i]
            };
        }
    }
    max_abs_diff(&x, &order_exact(t1))
}

fn observed_orders(jac_mode: u8, embedded: bool) -> Vec<f64> {
    let ns = [10, 20, 40, 80, 160];
    let errs: Vec<f64> = ns
        .iter()
        .map(|&n| fixed_step_error(n, jac_mode, embedded))
        .collect();
    let orders: Vec<f64> = errs.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    let es: Vec<String> = errs.iter().map(|e| format!("{e:.2e}")).collect();
    println!("jac {jac_mode} embedded {embedded}: errors {es:?}, orders {orders:.3?}");
    orders
}

#[test]
fn empirical_order_is_three() {
    let o = observed_orders(0, false);
    let last = *o.last().unwrap();
    assert!((last - 3.0).abs() < 0.15, "order {o:?}");
}

#[test]
fn empirical_order_is_three_with_wrong_jacobian() {
    // W-method: the order does not depend on the Jacobian being exact.
    let o = observed_orders(1, false);
    let last = *o.last().unwrap();
    assert!((last - 3.0).abs() < 0.2, "order {o:?}");
}

#[test]
fn embedded_order_is_two() {
    let o = observed_orders(0, true);
    let last = *o.last().unwrap();
    assert!((last - 2.0).abs() < 0.2, "order {o:?}");
}

#[test]
fn l_stable_step_damps_infinitely_stiff_mode() {
    // y' = λ(y − cos t) with λh = −1e12: one step lands on the slow manifold.
    let lam = -1e12;
    let mut f = move |t: f64, x: &[f64; N]| [lam * (x[0] - t.cos()), -x[1], 0.0];
    let (t, h) = (0.3, 0.1);
    let x = [5.0, 1.0, 0.0];
    let f0 = f(t, &x);
    let jac = ros34pw2::fd_jacobian(&mut f, t, &x, &f0, h, &[1.0; N]).unwrap();
    let r = ros34pw2::step(&mut f, t, &x, &f0, h, &jac, &[1.0; N]).unwrap();
    assert!((r.x1[0] - (t + h).cos()).abs() < 1e-4, "{:?}", r.x1);
}

// ---------------------------------------------------------------------------
// Robustness.

#[test]
fn nan_rhs_gives_error() {
    let mut f = |_t: f64, _x: &[f64; N]| [f64::NAN, 0.0, 0.0];
    let mut integ = Integrator::new(1e-6, [1.0; N]);
    let mut x = [1.0; N];
    let r = integ.advance(&mut f, 0.0, &mut x, 1.0);
    assert!(
        matches!(r, Err(SolverError::NonFinite { t }) if t == 0.0),
        "{r:?}"
    );
    assert_eq!(x, [1.0; N]);
    println!("{}", r.unwrap_err());
}

#[test]
fn nan_later_gives_error_not_a_loop() {
    // Finite up to t = 0.5, NaN beyond: the step before must fail cleanly.
    let mut calls = 0u64;
    let mut f = |t: f64, x: &[f64; N]| {
        calls += 1;
        if t > 0.5 {
            [f64::INFINITY, 0.0, 0.0]
        } else {
            [-x[0], 0.0, 1.0]
        }
    };
    let mut integ = Integrator::new(1e-6, [1.0; N]);
    let mut x = [1.0, 0.0, 0.0];
    let r = integ.advance(&mut f, 0.0, &mut x, 1.0);
    println!("{r:?} after {calls} calls, x {x:?}");
    match r {
        Err(SolverError::NonFinite { t }) => {
            assert!(t <= 0.5);
            // x is the accepted state at t.
            assert!((x[2] - t).abs() < 1e-6 && (x[0] - (-t).exp()).abs() < 1e-5);
        }
        other => panic!("expected NonFinite, got {other:?}"),
    }
    assert!(calls < 10_000);
}

#[test]
fn non_finite_input_gives_error() {
    let mut f = |_t: f64, x: &[f64; N]| [-x[0], 0.0, 0.0];
    let mut integ = Integrator::new(1e-6, [1.0; N]);
    let mut x = [f64::NAN, 0.0, 0.0];
    assert!(matches!(
        integ.advance(&mut f, 0.0, &mut x, 1.0),
        Err(SolverError::NonFinite { .. })
    ));
    let mut x = [1.0, 0.0, 0.0];
    assert!(matches!(
        integ.advance(&mut f, 0.0, &mut x, f64::INFINITY),
        Err(SolverError::NonFinite { .. })
    ));
    assert!(matches!(
        integ.advance(&mut f, 1.0, &mut x, 0.5),
        Err(SolverError::StepTooSmall { .. })
    ));
    assert_eq!(integ.advance(&mut f, 1.0, &mut x, 1.0), Ok(()));
}

#[test]
fn too_many_steps_is_reported() {
    let mut f = |_t: f64, x: &[f64; N]| [-x[0], 0.0, 0.0];
    let mut integ = Integrator::new(1e-6, [1.0; N]);
    integ.set_max_step(1e-3);
    integ.set_max_steps(10);
    let mut x = [1.0, 0.0, 0.0];
    let r = integ.advance(&mut f, 0.0, &mut x, 1.0);
    match r {
        Err(SolverError::TooManySteps { t }) => {
            assert!(t > 0.0 && t < 0.02);
            assert!((x[0] - (-t).exp()).abs() < 1e-6);
        }
        other => panic!("expected TooManySteps, got {other:?}"),
    }
}

/// x' = −x whose every evaluation reports `cost` work units beyond
/// itself (a quadrature inside f), counted in `done`.
struct Costly {
    cost: u64,
    done: u64,
}

impl Rhs<N> for Costly {
    fn f(&mut self, _t: f64, x: &[f64; N]) -> [f64; N] {
        self.done += self.cost;
        [-x[0], 0.0, 0.0]
    }
    fn work(&self) -> u64 {
        self.done
    }
}

#[test]
fn the_work_cap_counts_what_the_rhs_reports() {
    let run = |cost: u64| {
        let mut f = Costly { cost, done: 7 };
        let mut integ = Integrator::new(1e-6, [1.0; N]);
        integ.set_max_step(1e-4);
        integ.set_max_work(10_000);
        let mut x = [1.0, 0.0, 0.0];
        let r = integ.advance(&mut f, 0.0, &mut x, 1.0);
        (r, x, integ.stats(), f.done - 7)
    };
    // Unit cost: 1 + 1 per evaluation, 4 evaluations a step: about 1 200
    // steps in 10 000 units, of the 10 000 the interval needs.
    let (r, x, st, reported) = run(1);
    let Err(SolverError::TooManySteps { t }) = r else {
        panic!("expected TooManySteps, got {r:?}")
    };
    assert!(
        (x[0] - (-t).exp()).abs() < 1e-6,
        "x at its last accepted point {t}"
    );
    assert_eq!(st.work, st.rhs_evals + st.jacobians + reported);
    // The cap bounds the call's work: at most one attempt's beyond it.
    assert!((10_000..10_000 + 8).contains(&st.work), "{st:?}");
    // Reported at 99 more a call: the same cap stops 50 times sooner.
    let (r2, _, st2, reported2) = run(99);
    let Err(SolverError::TooManySteps { t: t2 }) = r2 else {
        panic!("expected TooManySteps, got {r2:?}")
    };
    assert_eq!(st2.work, st2.rhs_evals + reported2 + st2.jacobians);
    assert!((10_000..10_000 + 4 * 100).contains(&st2.work), "{st2:?}");
    assert!(t2 < t / 40.0 && t2 > t / 60.0, "t {t} against {t2}");
    // No cap (the default): the interval ends, and work is still counted.
    let mut f = Costly { cost: 3, done: 0 };
    let mut integ = Integrator::new(1e-6, [1.0; N]);
    let mut x = [1.0, 0.0, 0.0];
    integ.advance(&mut f, 0.0, &mut x, 1.0).unwrap();
    let st = integ.stats();
    assert_eq!(st.work, 4 * st.rhs_evals + st.jacobians);
}

#[test]
fn step_too_small_is_reported() {
    // x' = x², x(0) = 1 blows up at t = 1: steps shrink until they vanish
    // against t.
    let mut f = |_t: f64, x: &[f64; N]| [x[0] * x[0], 0.0, 0.0];
    let mut integ = Integrator::new(1e-6, [1.0; N]);
    let mut x = [1.0, 0.0, 0.0];
    let r = integ.advance(&mut f, 0.0, &mut x, 2.0);
    println!("{r:?} x {x:?} {:?}", integ.stats());
    match r {
        Err(SolverError::StepTooSmall { t, h }) => {
            // The numerical blow-up is a little late (global error near the pole).
            assert!((t - 1.0).abs() < 1e-4 && h < 1e-13, "t {t} h {h}");
            assert!(x[0] > 1e9, "x {x:?} at {t}");
        }
        other => panic!("expected StepTooSmall, got {other:?}"),
    }
    assert!(integ.stats().steps + integ.stats().rejected < 100_000);
}

#[test]
fn advance_does_not_allocate() {
    let mut f = rotor(0.05);
    let mut integ = Integrator::new(1e-6, ROTOR_NOMINAL);
    let mut x = rotor_x0();
    integ.advance(&mut f, 0.0, &mut x, 1e-5).unwrap();
    let before = allocs();
    for k in 1..200u64 {
        integ
            .advance(&mut f, k as f64 * 1e-5, &mut x, (k + 1) as f64 * 1e-5)
            .unwrap();
    }
    // A fresh integrator: the starting step and the first Jacobian too.
    let mut fresh = Integrator::new(1e-6, ROTOR_NOMINAL);
    fresh.advance(&mut f, 2e-3, &mut x, 3e-3).unwrap();
    assert_eq!(allocs() - before, 0, "heap allocations inside advance");
    // The counter does count (so the assertion above can fail).
    let v: Vec<u8> = std::hint::black_box(Vec::with_capacity(10));
    assert!(allocs() > before && v.capacity() >= 10);
}

// ---------------------------------------------------------------------------
// Serialisation.

#[test]
fn serde_round_trip_continues_bit_for_bit() {
    let mut f = rotor(0.05);
    // Tolerances with long decimal expansions, to catch lossy float text.
    let mut integ = Integrator::new(
        1.234_567_890_123_456_7e-6,
        [1.000_000_000_000_000_2e-6, 3.3e-3 / 3.0, 7.1],
    );
    let mut x = rotor_x0();
    let n = 100u64;
    let dt = 1e-5;
    for k in 0..n / 2 {
        integ
            .advance(&mut f, k as f64 * dt, &mut x, (k + 1) as f64 * dt)
            .unwrap();
    }
    let json = serde_json::to_string(&integ).unwrap();
    let mut restored: Integrator<N> = serde_json::from_str(&json).unwrap();
    // The restored value writes the same text (a signed zero or a last
    // digit lost in the round trip would show here).
    assert_eq!(serde_json::to_string(&restored).unwrap(), json);
    let mut cloned = integ.clone();
    assert_eq!(restored, integ);
    assert!(integ.step_size().is_some() && integ.stats().jacobians > 0);
    let (mut xr, mut xc) = (x, x);
    let (mut fr, mut fc) = (rotor(0.05), rotor(0.05));
    for k in n / 2..n {
        let (ta, tb) = (k as f64 * dt, (k + 1) as f64 * dt);
        integ.advance(&mut f, ta, &mut x, tb).unwrap();
        restored.advance(&mut fr, ta, &mut xr, tb).unwrap();
        cloned.advance(&mut fc, ta, &mut xc, tb).unwrap();
    }
    let bits = |v: &[f64; N]| v.map(f64::to_bits);
    assert_eq!(bits(&x), bits(&xr));
    assert_eq!(bits(&x), bits(&xc));
    assert_eq!(restored, integ);
    assert_eq!(cloned, integ);
    // And the JSON of the continued runs is identical too.
    assert_eq!(
        serde_json::to_string(&restored).unwrap(),
        serde_json::to_string(&integ).unwrap()
    );
}

/// Replaces the first `from` in the JSON of `integ` by `to` and parses it.
fn tampered(integ: &Integrator<N>, from: &str, to: &str) -> Result<Integrator<N>, String> {
    let json = serde_json::to_string(integ).unwrap();
    assert!(json.contains(from), "{from} not in {json}");
    serde_json::from_str(&json.replacen(from, to, 1)).map_err(|e| e.to_string())
}

#[test]
fn validate_refuses_what_the_solver_never_produces() {
    let mut f = rotor(0.0);
    let mut integ = Integrator::new(1e-6, ROTOR_NOMINAL);
    let mut x = rotor_x0();
    integ.set_max_step(1e-4);
    integ.advance(&mut f, 0.0, &mut x, 1e-3).unwrap();
    assert_eq!(integ.validate(), Ok(()));
    let json = serde_json::to_string(&integ).unwrap();
    // No float in the JSON that the parser cannot carry (infinity would be null).
    assert!(json.contains("\"h_max\":0.0001"), "{json}");
    let mut uncapped = integ.clone();
    uncapped.set_max_step(f64::INFINITY);
    assert_eq!(uncapped.validate(), Ok(()));
    let back: Integrator<N> =
        serde_json::from_str(&serde_json::to_string(&uncapped).unwrap()).unwrap();
    assert_eq!(back, uncapped);
    let rtol = "\"rtol\":1e-6";
    let h_max = "\"h_max\":0.0001";
    let cases = [
        (rtol, "\"rtol\":0.5"),
        (rtol, "\"rtol\":1e-14"),
        (rtol, "\"rtol\":-1e-6"),
        ("\"nominal\":[", "\"nominal\":[-"),
        ("\"atol\":[", "\"atol\":[-"),
        ("\"h\":", "\"h\":-1.0,\"_h\":"),
        (h_max, "\"h_max\":0.0"),
        (h_max, "\"h_max\":-1e-4"),
        ("\"max_steps\":1000000", "\"max_steps\":0"),
    ];
    for (from, to) in cases {
        // Each parses: it is validate that refuses it.
        let i = tampered(&integ, from, to).unwrap_or_else(|e| panic!("{to}: {e}"));
        let r = i.validate();
        assert!(r.is_err(), "{to}: accepted");
        println!("{to}: {}", r.unwrap_err());
    }
    // Non-finite numbers (a non-finite Jacobian among them) cannot even be
    // written in JSON: the parser refuses them.
    assert!(tampered(&integ, h_max, "\"h_max\":1e999").is_err());
    assert!(tampered(&integ, rtol, "\"rtol\":NaN").is_err());
    assert!(tampered(&integ, "\"dfdx\":[[", "\"dfdx\":[[-1e999,").is_err());
}

#[test]
fn new_sanitises_arguments() {
    let i = Integrator::new(f64::NAN, [0.0, f64::INFINITY, -2.0]);
    assert_eq!(i.rtol(), 1e-6);
    assert_eq!(i.atol(), [1e-6, 1e-6, 2e-6]);
    assert_eq!(Integrator::new(1.0, [1.0; N]).rtol(), 0.1);
    let a = Integrator::new(1e-6, [1e-6, 1e-3, 5.0]).atol();
    for (v, want) in a.iter().zip([1e-12, 1e-9, 5e-6]) {
        assert!((v / want - 1.0).abs() < 1e-15, "{a:?}");
    }
}

#[test]
fn equilibrium_distance_is_the_scaled_newton_step_and_needs_stability() {
    // x' = A (x − x*) with A stable: the distance is ‖x − x*‖ in tolerance units.
    let xs = [1e-6, 0.0, 2.0];
    let stable = move |_t: f64, x: &[f64; N]| {
        [
            x[1],
            -4e8 * (x[0] - xs[0]) - 2e4 * x[1],
            -3e3 * (x[2] - xs[2]),
        ]
    };
    let mut integ = Integrator::new(1e-4, ROTOR_NOMINAL);
    let x = [xs[0], 0.0, xs[2] + 1e-3];
    let d = integ
        .equilibrium_distance(&mut { stable }, 0.0, &x)
        .unwrap();
    let want = integ.distance(&x, &xs);
    println!("distance {d} vs {want}");
    assert!((d - want).abs() < 1e-6 * want, "{d} vs {want}");
    // The same point of an unstable system is no equilibrium to hold.
    let unstable = move |_t: f64, x: &[f64; N]| {
        [
            x[1],
            -4e8 * (x[0] - xs[0]) - 2e4 * x[1],
            3e3 * (x[2] - xs[2]),
        ]
    };
    let mut integ = Integrator::new(1e-4, ROTOR_NOMINAL);
    assert_eq!(integ.equilibrium_distance(&mut { unstable }, 0.0, &x), None);
    // A neutral direction (singular Jacobian) neither.
    let neutral = move |_t: f64, x: &[f64; N]| [x[1], -4e8 * (x[0] - xs[0]) - 2e4 * x[1], 0.0];
    let mut integ = Integrator::new(1e-4, ROTOR_NOMINAL);
    assert_eq!(integ.equilibrium_distance(&mut { neutral }, 0.0, &x), None);
}

// ---------------------------------------------------------------------------
// Other numbers of states: 9 (the stator's), solved by the LU path.

const N9: usize = 9;
type M9 = SMatrix<f64, N9, N9>;

/// x' = A x with A = P D P⁻¹, eigenvalues from −1e7 to −0.5, P coupling
/// neighbours (non-normal): returns A, P, P⁻¹ and the eigenvalues.
fn stiff_nine() -> (M9, M9, M9, [f64; N9]) {
    let lam = [-1e7, -0.5, -1e5, -1.0, -1e3, -2.0, -10.0, -3.0, -5.0];
    let p = M9::from_fn(|i, j| {
        if i == j {
            1.0
        } else if j == (i + 1) % N9 {
            0.5
        } else if j == (i + 4) % N9 {
            -0.25
        } else {
            0.0
        }
    });
    let pinv = p.try_inverse().expect("P invertible");
    let a = p * M9::from_diagonal(&SVector::from(lam)) * pinv;
    (a, p, pinv, lam)
}

#[test]
fn stiff_nine_state_system_matches_closed_form() {
    let (a, p, pinv, lam) = stiff_nine();
    let mut f = move |_t: f64, x: &[f64; N9]| -> [f64; N9] { (a * SVector::from(*x)).into() };
    let x0 = [1.0, 2.0, -1.0, 0.5, 0.0, -2.0, 1.5, 1.0, -0.5];
    let t1 = 5.0;
    let z0 = pinv * SVector::from(x0);
    let exact: [f64; N9] =
        (p * SVector::<f64, N9>::from_fn(|i, _| z0[i] * (lam[i] * t1).exp())).into();
    let mut prev = f64::INFINITY;
    for rtol in [1e-4, 1e-6, 1e-8] {
        let mut integ = Integrator::new(rtol, [1.0; N9]);
        let mut x = x0;
        integ.advance(&mut f, 0.0, &mut x, t1).unwrap();
        let st = integ.stats();
        let e = err_in_tol(&integ, &x, &exact);
        let abs = max_abs_diff(&x, &exact);
        println!("stiff 9: rtol {rtol:e}: {e:.2} tol ({abs:.2e}), {st:?}");
        assert!(e < 20.0, "rtol {rtol:e}: error {e} tolerances");
        assert!(abs < 0.5 * prev, "error must fall with the tolerance");
        prev = abs;
        // An explicit method would need > 1e7 steps.
        assert!(st.steps < 2000, "{st:?}");
        assert_eq!(st.rhs_evals, {
            // per attempt 3 stages, per Jacobian N + 1, per accepted step
            // one f0, plus the first f0 and the starting-step probe
            3 * (st.steps + st.rejected) + 10 * st.jacobians + st.steps + 1
        });
    }
}

/// Smooth non-autonomous problems with closed forms, side by side:
/// y' = −2t y² (twice, 1/(1+t²)), a resonantly forced oscillator
/// (t sin t / 2), a rotation (cos t, −sin t), and an oscillator driven by the
/// state x₆ = t (cos t + 0.1, sin t + 0.1 t).
fn nine_problem(t: f64, x: &[f64; N9]) -> [f64; N9] {
    [
        -2.0 * t * x[0] * x[0],
        x[2],
        -x[1] + t.cos(),
        x[4],
        -x[3],
        -2.0 * t * x[5] * x[5],
        1.0,
        -x[8] + 0.1 * x[6],
        x[7],
    ]
}
fn nine_exact(t: f64) -> [f64; N9] {
    let r = 1.0 / (1.0 + t * t);
    let (s, c) = t.sin_cos();
    [
        r,
        0.5 * t * s,
        0.5 * (s + t * c),
        c,
        -s,
        r,
        t,
        c + 0.1,
        s + 0.1 * t,
    ]
}

#[test]
fn empirical_order_is_three_for_nine_states() {
    let ns = [10u32, 20, 40, 80, 160];
    let errs: Vec<f64> = ns
        .iter()
        .map(|&n| {
            let (t0, t1) = (0.0, 2.0);
            let h = (t1 - t0) / f64::from(n);
            let mut f = nine_problem;
            let mut x = nine_exact(t0);
            for k in 0..n {
                let t = t0 + h * f64::from(k);
                let f0 = f(t, &x);
                let jac = ros34pw2::fd_jacobian(&mut f, t, &x, &f0, h, &[1.0; N9]).unwrap();
                x = ros34pw2::step(&mut f, t, &x, &f0, h, &jac, &[1.0; N9])
                    .unwrap()
                    .x1;
            }
            max_abs_diff(&x, &nine_exact(t1))
        })
        .collect();
    let orders: Vec<f64> = errs.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    println!("9 states: errors {errs:?}, orders {orders:.3?}");
    let last = *orders.last().unwrap();
    assert!((last - 3.0).abs() < 0.15, "order {orders:?}");
}

#[test]
fn equilibrium_distance_beyond_three_states() {
    // Stable, at its equilibrium: Some(0) for any N (the Cayley-transform
    // test of usm_solver's stability.rs beyond N = 3).
    let (a, ..) = stiff_nine();
    let mut f = move |_t: f64, x: &[f64; N9]| -> [f64; N9] { (a * SVector::from(*x)).into() };
    let mut integ = Integrator::new(1e-6, [1.0; N9]);
    assert_eq!(
        integ.equilibrium_distance(&mut f, 0.0, &[0.0; N9]),
        Some(0.0)
    );
    // x' = −x off its equilibrium by 1e-6 in x₀: the Newton step is the
    // offset, RMS over two components of 1e-6 / (1e-6 (1 + 1e-6)) and 0.
    let mut g = |_t: f64, x: &[f64; 2]| [-x[0], -x[1]];
    let mut integ = Integrator::new(1e-6, [1.0; 2]);
    let d = integ
        .equilibrium_distance(&mut g, 0.0, &[1e-6, 0.0])
        .unwrap();
    let want = std::f64::consts::FRAC_1_SQRT_2 / (1.0 + 1e-6);
    assert!((d - want).abs() < 1e-12, "{d} vs {want}");
    // Unstable (x' = x) or marginal (a rotation): not known to be stable.
    let mut up = |_t: f64, x: &[f64; 2]| [x[0], 0.5 * x[1]];
    let mut integ = Integrator::new(1e-6, [1.0; 2]);
    assert_eq!(integ.equilibrium_distance(&mut up, 0.0, &[0.0; 2]), None);
    let mut turn = |_t: f64, x: &[f64; 2]| [x[1], -x[0]];
    let mut integ = Integrator::new(1e-6, [1.0; 2]);
    assert_eq!(integ.equilibrium_distance(&mut turn, 0.0, &[0.0; 2]), None);
}

#[test]
fn nine_state_round_trip_continues_bit_for_bit_without_allocating() {
    let (a, ..) = stiff_nine();
    let mut f = move |t: f64, x: &[f64; N9]| -> [f64; N9] {
        let mut d: [f64; N9] = (a * SVector::from(*x)).into();
        d[0] += (1e3 * t).sin();
        d
    };
    let mut integ = Integrator::new(1e-6, [1.0; N9]);
    let mut x = [1.0; N9];
    integ.advance(&mut f, 0.0, &mut x, 1e-3).unwrap();
    let json = serde_json::to_string(&integ).unwrap();
    let mut restored: Integrator<N9> = serde_json::from_str(&json).unwrap();
    assert_eq!(restored.validate(), Ok(()));
    let mut xr = x;
    let before = allocs();
    for k in 1..50u64 {
        let (ta, tb) = (k as f64 * 1e-3, (k + 1) as f64 * 1e-3);
        integ.advance(&mut f, ta, &mut x, tb).unwrap();
        restored.advance(&mut f, ta, &mut xr, tb).unwrap();
    }
    assert_eq!(allocs() - before, 0, "heap allocations inside advance");
    assert_eq!(x.map(f64::to_bits), xr.map(f64::to_bits));
    assert_eq!(restored, integ);
}

// ---------------------------------------------------------------------------
// A Jacobian from the right-hand side (Rhs::jacobian).

/// Manufactured linear non-autonomous problem x' = A x + g(t) with the
/// solution x(t) = (sin 2t, cos t, 1/(1+t)): g = x' − A x. Its exact
/// Jacobian is ∂f/∂x = A, ∂f/∂t = g'(t) = x'' − A x'.
const LIN_A: [[f64; N]; N] = [[-2.0, 1.0, 0.0], [-1.0, -3.0, 0.5], [0.2, 0.0, -10.0]];
fn lin_x(t: f64) -> [[f64; N]; 3] {
    let (s2, c2) = (2.0 * t).sin_cos();
    let (s, c) = t.sin_cos();
    let r = 1.0 / (1.0 + t);
    // x, x', x''
    [
        [s2, c, r],
        [2.0 * c2, -s, -r * r],
        [-4.0 * s2, -c, 2.0 * r * r * r],
    ]
}
fn mat_vec(a: &[[f64; N]; N], v: &[f64; N]) -> [f64; N] {
    std::array::from_fn(|i| (0..N).map(|j| a[i][j] * v[j]).sum())
}
fn lin_f(t: f64, x: &[f64; N]) -> [f64; N] {
    let [xe, dxe, _] = lin_x(t);
    let (ax, axe) = (mat_vec(&LIN_A, x), mat_vec(&LIN_A, &xe));
    std::array::from_fn(|i| ax[i] + dxe[i] - axe[i])
}
fn lin_jac(t: f64, _x: &[f64; N]) -> Option<Jacobian<N>> {
    let [_, dxe, ddxe] = lin_x(t);
    let adxe = mat_vec(&LIN_A, &dxe);
    Some(Jacobian {
        dfdx: LIN_A,
        dfdt: std::array::from_fn(|i| ddxe[i] - adxe[i]),
    })
}

/// Integrates the linear problem over [0, 2] through `advance` in `n` equal
/// steps: `n` calls, each one step (a loose tolerance lets the proposal
/// exceed the interval, so every step is clipped to it): the error at
/// t = 2 and the stats.
fn lin_fixed_steps<R: Rhs<N>>(f: &mut R, n: u32) -> (f64, Stats) {
    let mut integ = Integrator::new(0.1, [1e3; N]);
    let mut x = lin_x(0.0)[0];
    for k in 0..n {
        let (ta, tb) = (
            2.0 * f64::from(k) / f64::from(n),
            2.0 * f64::from(k + 1) / f64::from(n),
        );
        integ.advance(f, ta, &mut x, tb).unwrap();
    }
    let st = integ.stats();
    assert_eq!((st.steps, st.rejected), (u64::from(n), 0), "fixed steps");
    (max_abs_diff(&x, &lin_x(2.0)[0]), st)
}

#[test]
fn exact_jacobian_path_keeps_order_three() {
    let ns = [10u32, 20, 40, 80, 160];
    let mut calls = 0u64;
    let mut exact = WithJacobian(lin_f, |t: f64, x: &[f64; N]| {
        calls += 1;
        lin_jac(t, x)
    });
    let mut orders = Vec::new();
    let mut prev: Option<(f64, f64)> = None;
    for &n in &ns {
        let (e_exact, st) = lin_fixed_steps(&mut exact, n);
        let (e_fd, st_fd) = lin_fixed_steps(&mut lin_f, n);
        // No differences: f only for the three stages, and per call f0
        // (and the starting step's probe in the first).
        assert_eq!(st.rhs_evals, 3 * st.steps + st.steps + 1, "{st:?}");
        assert_eq!(st_fd.rhs_evals, st.rhs_evals + 4 * st_fd.jacobians);
        assert_eq!(st.jacobians, st_fd.jacobians);
        // A linear f: differences are exact but for rounding, and so is
        // the agreement of the two paths.
        assert!(
            (e_exact - e_fd).abs() < 1e-3 * e_fd + 1e-12,
            "{e_exact} vs {e_fd}"
        );
        if let Some((pe, pf)) = prev {
            orders.push(((pe / e_exact).log2(), (pf / e_fd).log2()));
        }
        prev = Some((e_exact, e_fd));
    }
    println!("orders (exact, FD): {orders:.3?}");
    let calls_made = calls;
    assert!(calls_made > 0, "the Jacobian hook was used");
    let (last_exact, last_fd) = *orders.last().unwrap();
    assert!((last_exact - 3.0).abs() < 0.15, "{orders:?}");
    assert!((last_fd - 3.0).abs() < 0.15, "{orders:?}");
}

#[test]
fn jacobian_none_is_the_fd_default_bit_for_bit() {
    // A right-hand side that declines to give its Jacobian runs exactly as
    // the plain closure (whose bits results_bit_identical_to_recorded pins).
    let run = |with_hook: bool| {
        let mut f = rotor(0.05);
        let mut declining = WithJacobian(rotor(0.05), |_t: f64, _x: &[f64; N]| None);
        let mut integ = Integrator::new(1e-6, ROTOR_NOMINAL);
        let mut x = rotor_x0();
        for k in 0..100u64 {
            let (ta, tb) = (k as f64 * 1e-5, (k + 1) as f64 * 1e-5);
            if with_hook {
                integ.advance(&mut declining, ta, &mut x, tb).unwrap();
            } else {
                integ.advance(&mut f, ta, &mut x, tb).unwrap();
            }
        }
        (x.map(f64::to_bits), integ)
    };
    let (a, ia) = run(false);
    let (b, ib) = run(true);
    assert_eq!(a, b);
    assert_eq!(ia, ib);
}

#[test]
fn non_finite_exact_jacobian_gives_error() {
    let mut f = WithJacobian(
        |_t: f64, x: &[f64; N]| [-x[0], 0.0, 0.0],
        |_t: f64, _x: &[f64; N]| {
            Some(Jacobian {
                dfdx: [[f64::NAN; N]; N],
                dfdt: [0.0; N],
            })
        },
    );
    let mut integ = Integrator::new(1e-6, [1.0; N]);
    let mut x = [1.0, 0.0, 0.0];
    let r = integ.advance(&mut f, 0.0, &mut x, 1.0);
    assert!(
        matches!(r, Err(SolverError::NonFinite { t }) if t == 0.0),
        "{r:?}"
    );
    assert_eq!(x, [1.0, 0.0, 0.0]);
}

// ---------------------------------------------------------------------------
// Quadrature components (`Quadrature`, `advance_with_quadrature`).

/// [`order_problem`] with three integrands of known integral over [0, t]:
/// x0 (atan t), x1·x2 = d/dt(x1²/2) (x1(t)²/2) and t·x0 (ln(1 + t²)/2).
struct OrderQuad;

impl Rhs<N> for OrderQuad {
    fn f(&mut self, t: f64, x: &[f64; N]) -> [f64; N] {
        order_problem(t, x)
    }
}

impl Quadrature<N, 3> for OrderQuad {
    fn f_and_g(&mut self, t: f64, x: &[f64; N]) -> ([f64; N], [f64; 3]) {
        (order_problem(t, x), [x[0], x[1] * x[2], t * x[0]])
    }
}

fn order_integrals(t: f64) -> [f64; 3] {
    let x1 = order_exact(t)[1];
    [t.atan(), 0.5 * x1 * x1, 0.5 * (1.0 + t * t).ln()]
}

/// Fixed steps as the integrator takes them: g at the step's start and
/// at the three stages `step` evaluates, weighted by `quadrature`; the
/// Jacobian exact (0) or wrong (1, as in [`fixed_step_error`]).
fn fixed_step_quadrature_error(n: u32, jac_mode: u8) -> f64 {
    let (t0, t1) = (0.0, 2.0);
    let h = (t1 - t0) / n as f64;
    let mut x = order_exact(t0);
    let mut q = [0.0; 3];
    for k in 0..n {
        let t = t0 + h * k as f64;
        let (f0, g0) = OrderQuad.f_and_g(t, &x);
        let mut jac = ros34pw2::fd_jacobian(&mut order_problem, t, &x, &f0, h, &[1.0; N]).unwrap();
        if jac_mode == 1 {
            jac.dfdx.iter_mut().flatten().for_each(|v| *v *= 0.5);
            jac.dfdt = [0.0; N];
        }
        let mut g = [g0; ros34pw2::S];
        let mut stage = 0;
        let mut fc = |tt: f64, xx: &[f64; N]| {
            stage += 1;
            let (v, gi) = OrderQuad.f_and_g(tt, xx);
            g[stage] = gi;
            v
        };
        x = ros34pw2::step(&mut fc, t, &x, &f0, h, &jac, &[1.0; N])
            .unwrap()
            .x1;
        let dq = ros34pw2::quadrature(&g, h);
        for c in 0..3 {
            q[c] += dq[c];
        }
    }
    max_abs_diff(&q, &order_integrals(t1))
}

#[test]
fn quadrature_components_converge_with_order_three() {
    for jac_mode in [0, 1] {
        let ns = [10, 20, 40, 80, 160];
        let errs: Vec<f64> = ns
            .iter()
            .map(|&n| fixed_step_quadrature_error(n, jac_mode))
            .collect();
        let orders: Vec<f64> = errs.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
        println!("quadrature, jac {jac_mode}: errors {errs:?}, orders {orders:.3?}");
        let last = *orders.last().unwrap();
        assert!(
            (last - 3.0).abs() < 0.2,
            "jac {jac_mode}: orders {orders:?}"
        );
    }
}

/// The quadrature rides along: the same states, steps and statistics as
/// `advance` to the bit, and the integrals to the tolerance.
#[test]
fn quadrature_leaves_the_solution_alone_and_meets_the_tolerance() {
    for rtol in [1e-6, 1e-9] {
        let (mut a, mut b) = (
            Integrator::new(rtol, [1.0; N]),
            Integrator::new(rtol, [1.0; N]),
        );
        let (mut xa, mut xb) = (order_exact(0.0), order_exact(0.0));
        let mut q = [0.0; 3];
        for k in 0..20 {
            let (t0, t1) = (0.1 * k as f64, 0.1 * (k + 1) as f64);
            a.advance(&mut order_problem, t0, &mut xa, t1).unwrap();
            b.advance_with_quadrature(&mut OrderQuad, t0, &mut xb, &mut q, t1)
                .unwrap();
        }
        assert_eq!(xa.map(f64::to_bits), xb.map(f64::to_bits));
        assert_eq!(a.stats(), b.stats());
        assert_eq!(a, b);
        let exact = order_integrals(2.0);
        let err = max_abs_diff(&q, &exact);
        // The states' own global error at this tolerance, about 10 rtol.
        assert!(
            err < 30.0 * rtol,
            "rtol {rtol:e}: {q:?} vs {exact:?}, error {err:e}"
        );
    }
}
