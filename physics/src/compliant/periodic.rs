//! The compliant layer's period averages for any sinusoidal excitation
//! (docs/contact-model.md §11.3): element passages in the element's own time.
//!
//! With w_R and ω_R held the layer's field u(x̂, t) is T_s-periodic at every
//! stator position (the element there at t + T_s has lived the history of
//! the one there at t, shifted by a period) and λ-periodic in x̂. Every
//! element passes the wave's trough (θ = π) once per passage, out of contact
//! as long as the contact is never full, so each passage starts undeflected.
//! A passage is labelled by the instant t_c it leaves the trough; those
//! leaving in [t_c, t_c + dt_c) are ρ dt_c per wavelength, ρ = |θ̇_e|/k with
//! θ̇_e = k v_R − φ̇ the element's rate in the wave frame (φ̇ =
//! ŵ1ŵ2ω_s sin φm/ŵ², one sign throughout). So, per wavelength,
//!
//!   ⟨X⟩ = (1/T_s) ∫₀^{T_s} ρ(t_c) I_X(t_c) dt_c,   I_X = ∫_passage X dt,
//!
//! and the passages leaving at t_c + T_s/2 are those at t_c moved by half a
//! wavelength (w(x̂, t + T_s/2) = w(x̂ + λ/2, t)): one half period of t_c,
//! trapezoid rule (periodic integrand, kinks where a zone is born).
//!
//! An element in contact at the trough (the contact is full at t_c) carries
//! its deflection into the next passage; its passage starts drift by
//! k v_R T_s/θ̇_e per period, so its state at the trough is, to that order,
//! the fixed point of the passage map y_c → y_end (`carried_passage`).
//!
//! Along a passage (t from t_c to the next trough,
//! t_c + T_s − k v_R T_s/θ̇_e, the element at kx̂ = π + φ(t_c) + k v_R (t − t_c)) the stator field at its root is the closed form of the
//! modes (1), (2): δ = w1 sin kx̂ + w2 cos kx̂ − w_R, s = v_h − v_R, and the
//! stick trajectory y = y_a + K(P(t) − P(t_a)) with P a primitive of s,
//! P = u_h − v_R a k² W − v_R t, u_h = −a k (w1 cos kx̂ − w2 sin kx̂) the
//! surface's horizontal displacement and W = −(ẇ1 sin kx̂ + ẇ2 cos kx̂)/ω_s²
//! a primitive of w along the element's path to a relative (k v_R/ω_s)²
//! (≈ 1e-7 at the rated point). Zone ends (contact entry and exit, stick
//! end G_± = y ∓ δ = 0, re-stick H_σ = σ K s − δ̇ = 0) are located on a grid
//! of [`GRID`] points per period and refined by Newton inside the bracket
//! (the derivatives in closed form); each
//! zone is integrated by 3- to 6-point Gauss–Legendre on panels of at most
//! T_s/[`PANELS`], the fewest nodes that keep the 6-point rule's error on
//! the longest panel (`RULES`).
#![allow(clippy::neg_cmp_op_on_partial_ord)]
use super::{CompliantAveraged, Layer};
use crate::average::{amplitude_range, Averaged};
use crate::equilibrium::mean_axial_force;
use crate::excitation::Sinusoidal;
use crate::params::ContactParams;
use crate::PhysicsError;
use std::f64::consts::PI;

/// Passage starts per half period of the default average.
pub const DEFAULT_PASSAGES: usize = 24;
/// Grid points per period on which zone ends are searched.
pub const GRID: usize = 32;
/// Newton's stop on a zone end in the average, a fraction of the grid's
/// bracket (T_s/GRID): a last step of 7e-13 s, after which Newton's
/// quadratic convergence leaves far less; it saves about a Newton step per
/// zone end against 1e-9 (the accuracy table unchanged; the gain, ~12 %
/// in user time, is within criterion's noise here: docs §11.7).
pub const ZONE_TOL: f64 = 1e-6;
/// Gauss panels per period (at most T_s/PANELS long).
pub const PANELS: usize = 4;

/// Gauss–Legendre rules on [−1, 1], 3 to 6 nodes (the positive half: nodes,
/// weights; 0 is a node of the odd ones), and the largest ω h for which
/// each is used on a panel of length h. The integrands hold frequencies up
/// to ω = 2ω_s; an n-node rule's error on a panel is ~c_n (ωh)^{2n} of the
/// amplitude, c_n = (n!)⁴/((2n+1)((2n)!)³) (c_3 = 5.0e-7, c_4 = 5.6e-10,
/// c_5 = 4.0e-13, c_6 = 1.9e-16). Six nodes on the longest panel, T_s/4
/// (ωh = π), leave 1.7e-10; each rule is used up to the ωh at which it
/// leaves no more (0.266, 0.864, 1.84, π), so a zone shorter than a panel —
/// most are — takes fewer nodes at the same bound.
struct Rule {
    x: &'static [f64],
    w: &'static [f64],
    max_omega_h: f64,
}

const RULES: [Rule; 4] = [
    Rule {
        x: &[0.0, 0.774_596_669_241_483_4],
        w: &[0.888_888_888_888_888_8, 0.555_555_555_555_555_6],
        max_omega_h: 0.266,
    },
    Rule {
        x: &[0.339_981_043_584_856_3, 0.861_136_311_594_052_6],
        w: &[0.652_145_154_862_546_1, 0.347_854_845_137_453_9],
        max_omega_h: 0.864,
    },
    Rule {
        x: &[0.0, 0.538_469_310_105_683_1, 0.906_179_845_938_664],
        w: &[
            0.568_888_888_888_888_9,
            0.478_628_670_499_366_5,
            0.236_926_885_056_189_1,
        ],
        max_omega_h: 1.84,
    },
    Rule {
        x: &[
            0.238_619_186_083_196_9,
            0.661_209_386_466_264_5,
            0.932_469_514_203_152,
        ],
        w: &[
            0.467_913_934_572_691,
            0.360_761_573_048_138_6,
            0.171_324_492_379_170_4,
        ],
        max_omega_h: f64::INFINITY,
    },
];

/// The fewest-node rule that keeps a panel of ωh within the bound of [`RULES`].
fn rule_for(omega_h: f64) -> &'static Rule {
    RULES
        .iter()
        .find(|r| omega_h <= r.max_omega_h)
        .unwrap_or(&RULES[3])
}

/// One element's passage: its motion through the stator field.
pub(super) struct Track {
    /// ŵ1, ŵ2 and (sin φm, cos φm).
    w_hat: (f64, f64),
    sin_cos_phi: (f64, f64),
    omega_s: f64,
    kappa: f64,
    pub(super) t_c: f64,
    /// sin kx̂, cos kx̂ at t_c.
    s0: f64,
    c0: f64,
    w_r: f64,
    pub(super) v_r: f64,
    ak: f64,
    /// K = c_T/(μ c_N).
    pub(super) k_stick: f64,
    /// How often [`Track::at`] evaluated the field: the passage's cost,
    /// counted for a solver's work budget (`law::period_average_counted`).
    evaluations: std::cell::Cell<u64>,
}

/// The field at the element's root at one instant.
#[derive(Clone, Copy, Default)]
pub(super) struct Pt {
    t: f64,
    pub(super) delta: f64,
    pub(super) delta_dot: f64,
    /// δ̈ and v̇_h, for Newton on the zone ends.
    delta_ddot: f64,
    v_h_dot: f64,
    pub(super) v_h: f64,
    /// P: primitive of s = v_h − v_R.
    prim: f64,
    pub(super) skx: f64,
    pub(super) ckx: f64,
    /// sin ω_s t, cos ω_s t.
    s1: f64,
    c1: f64,
}

impl Track {
    pub(super) fn at(&self, t: f64) -> Pt {
        self.evaluations.set(self.evaluations.get() + 1);
        let ws = self.omega_s;
        let (s1, c1) = (ws * t).sin_cos();
        let (sp, cp) = self.sin_cos_phi;
        let (s2, c2) = (s1 * cp + c1 * sp, c1 * cp - s1 * sp);
        let (w1, w2) = (self.w_hat.0 * s1, self.w_hat.1 * s2);
        let (w1d, w2d) = (self.w_hat.0 * ws * c1, self.w_hat.1 * ws * c2);
        let (sk, ck) = small_sin_cos(self.kappa * (t - self.t_c));
        let (s, c) = (self.s0 * ck + self.c0 * sk, self.c0 * ck - self.s0 * sk);
        let wave_w = -(w1d * s + w2d * c) / (ws * ws);
        Pt {
            t,
            delta: w1 * s + w2 * c - self.w_r,
            delta_dot: w1d * s + w2d * c + self.kappa * (w1 * c - w2 * s),
            delta_ddot: -(ws * ws + self.kappa * self.kappa) * (w1 * s + w2 * c)
                + 2.0 * self.kappa * (w1d * c - w2d * s),
            v_h_dot: self.ak * (ws * ws * (w1 * c - w2 * s) + self.kappa * (w1d * s + w2d * c)),
            v_h: -self.ak * (w1d * c - w2d * s),
            // u_h − v_R a k² W − v_R (t − t_c), with v_R a k² = a k κ.
            prim: -self.ak * (w1 * c - w2 * s)
                - self.ak * self.kappa * wave_w
                - self.v_r * (t - self.t_c),
            skx: s,
            ckx: c,
            s1,
            c1,
        }
    }
}

/// sin x, cos x; by their series for the element's drift k v_R (t − t_c),
/// a few 1e-3 rad over a passage (exact to rounding below 1e-2).
#[inline]
fn small_sin_cos(x: f64) -> (f64, f64) {
    if x.abs() < 1e-2 {
        let x2 = x * x;
        (
            x * (1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0))),
            1.0 - x2 / 2.0 * (1.0 - x2 / 12.0 * (1.0 - x2 / 30.0)),
        )
    } else {
        x.sin_cos()
    }
}

/// The state along a passage.
#[derive(Clone, Copy, PartialEq, Debug)]
pub(super) enum Mode {
    Out,
    /// Sliding at y = σ δ.
    Slip(f64),
    /// Sticking: y = y_a + K (P − P_a).
    Stick {
        y_a: f64,
        p_a: f64,
    },
}

/// What a passage integrates to (per unit element density).
#[derive(Clone, Copy, Default)]
pub(super) struct Sums {
    /// ∫τ, ∫v_h τ, ∫F_d1 cos ω t, ∫F_d1 sin, ∫F_d2 cos, ∫F_d2 sin, loss, stick time, contact time.
    pub(super) v: [f64; 9],
}

pub(super) struct Ctx<'a> {
    pub(super) p: &'a ContactParams,
    pub(super) c_n: f64,
    pub(super) mu_cn: f64,
    pub(super) period: f64,
    /// How long after leaving the trough no element can touch: the phase
    /// from θ = π to the first θ where contact is possible at some instant,
    /// at the largest rate |θ̇_e| (0 where the contact is ever full).
    dry: f64,
    /// Where Newton stops on a zone end, a fraction of its grid bracket.
    pub(super) zone_tol: f64,
}

impl Mode {
    pub(super) fn y(&self, tr: &Track, pt: &Pt) -> f64 {
        match *self {
            Mode::Out => 0.0,
            Mode::Slip(sg) => sg * pt.delta,
            Mode::Stick { y_a, p_a } => y_a + tr.k_stick * (pt.prim - p_a),
        }
    }

    /// The functions whose sign change ends this mode, at pt (the end is
    /// where one turns ≤ 0), for each of the mode's exits, with their
    /// time derivatives.
    fn ends(&self, tr: &Track, pt: &Pt) -> [(f64, f64); 2] {
        match *self {
            Mode::Out => [(-pt.delta, -pt.delta_dot), (1.0, 0.0)],
            Mode::Slip(sg) => [
                (pt.delta, pt.delta_dot),
                (
                    sg * tr.k_stick * (pt.v_h - tr.v_r) - pt.delta_dot,
                    sg * tr.k_stick * pt.v_h_dot - pt.delta_ddot,
                ),
            ],
            Mode::Stick { .. } => {
                let y = self.y(tr, pt);
                let y_dot = tr.k_stick * (pt.v_h - tr.v_r);
                [
                    (pt.delta - y, pt.delta_dot - y_dot),
                    (pt.delta + y, pt.delta_dot + y_dot),
                ]
            }
        }
    }
}

/// A root of f in (a, b) with f(a) > 0 ≥ f(b), given f': Newton from the
/// regula-falsi point inside the shrinking bracket, bisection when it
/// leaves it; stopped at a step of `rel_tol` of the bracket's first width (the
/// error squares with each step).
fn newton_in(
    f: impl Fn(f64) -> (f64, f64),
    (mut a, mut b): (f64, f64),
    fa: f64,
    fb: f64,
    rel_tol: f64,
) -> f64 {
    let tol = rel_tol * (b - a);
    let mut x = if fa - fb > 0.0 {
        (a * fb - b * fa) / (fb - fa)
    } else {
        0.5 * (a + b)
    };
    for _ in 0..60 {
        let (fx, dfx) = f(x);
        if fx > 0.0 {
            a = x;
        } else {
            b = x;
        }
        let newton = x - fx / dfx;
        let next = if newton > a && newton < b {
            newton
        } else {
            0.5 * (a + b)
        };
        if (next - x).abs() <= tol || b - a <= tol {
            return next;
        }
        x = next;
    }
    b
}

/// The next mode after `mode` ended through exit `which` at pt.
fn next_mode(mode: Mode, which: usize, tr: &Track, pt: &Pt) -> Mode {
    let stick_at = |y_a: f64| Mode::Stick { y_a, p_a: pt.prim };
    match mode {
        Mode::Out => {
            let rate = tr.k_stick * (pt.v_h - tr.v_r);
            if rate.abs() > pt.delta_dot {
                Mode::Slip(rate.signum())
            } else {
                stick_at(0.0)
            }
        }
        Mode::Slip(sg) => {
            if which == 0 {
                Mode::Out
            } else {
                stick_at(sg * pt.delta.max(0.0))
            }
        }
        Mode::Stick { .. } => Mode::Slip(if which == 0 { 1.0 } else { -1.0 }),
    }
}

fn integrate_zone(cx: &Ctx, tr: &Track, mode: Mode, a: &Pt, b: &Pt, out: &mut Sums) {
    if mode == Mode::Out {
        return;
    }
    let panels = ((b.t - a.t) / (cx.period / PANELS as f64)).ceil().max(1.0) as usize;
    let h = (b.t - a.t) / panels as f64;
    let ak = cx.p.a * cx.p.k();
    let rule = rule_for(2.0 * std::f64::consts::TAU / cx.period * h);
    let mut acc = [0.0; 6];
    for j in 0..panels {
        let mid = a.t + (j as f64 + 0.5) * h;
        for (&x, &w) in rule.x.iter().zip(rule.w) {
            let nodes = [mid - 0.5 * h * x, mid + 0.5 * h * x];
            for &t in &nodes[..if x == 0.0 { 1 } else { 2 }] {
                let pt = tr.at(t);
                let tau = cx.mu_cn * mode.y(tr, &pt);
                let pr = cx.c_n * pt.delta.max(0.0);
                let fd1 = -pr * pt.skx + ak * tau * pt.ckx;
                let fd2 = -pr * pt.ckx - ak * tau * pt.skx;
                let ww = 0.5 * h * w;
                acc[0] += ww * tau;
                acc[1] += ww * pt.v_h * tau;
                acc[2] += ww * fd1 * pt.c1;
                acc[3] += ww * fd1 * pt.s1;
                acc[4] += ww * fd2 * pt.c1;
                acc[5] += ww * fd2 * pt.s1;
            }
        }
    }
    for (o, x) in out.v.iter_mut().zip(acc) {
        *o += x;
    }
    out.v[8] += b.t - a.t;
    match mode {
        Mode::Slip(_) => {
            let (ya, yb) = (mode.y(tr, a), mode.y(tr, b));
            out.v[6] +=
                acc[1] - tr.v_r * acc[0] - cx.mu_cn / tr.k_stick * 0.5 * (yb * yb - ya * ya);
        }
        Mode::Stick { .. } => out.v[7] += b.t - a.t,
        Mode::Out => {}
    }
}

/// The mode an element starts a passage in with state y_c at pt.
fn start_mode(pt: &Pt, y_c: f64) -> Mode {
    if pt.delta <= 0.0 {
        Mode::Out
    } else if y_c.abs() < pt.delta {
        Mode::Stick {
            y_a: y_c,
            p_a: pt.prim,
        }
    } else {
        Mode::Slip(y_c.signum())
    }
}

/// One passage from t_c (state y_c at the trough) to `end`, the next
/// trough: its zones, integrated, and the state y at the end.
pub(super) fn passage(
    cx: &Ctx,
    tr: &Track,
    y_c: f64,
    end: f64,
) -> Result<(Sums, f64, Mode), PhysicsError> {
    recorded_passage(cx, tr, y_c, end, None)
}

/// [`passage`], also pushing into `rec` its first mode and every change
/// (the instant from which a mode holds, the mode).
pub(super) fn recorded_passage(
    cx: &Ctx,
    tr: &Track,
    y_c: f64,
    end: f64,
    mut rec: Option<&mut Vec<(f64, Mode)>>,
) -> Result<(Sums, f64, Mode), PhysicsError> {
    let mut out = Sums::default();
    let h = cx.period / GRID as f64;
    let mut a = tr.at(tr.t_c);
    let mut mode = start_mode(&a, y_c);
    if mode == Mode::Out && cx.dry > 0.0 {
        a = tr.at(tr.t_c + cx.dry);
    }
    if let Some(r) = rec.as_deref_mut() {
        r.push((a.t, mode));
    }
    let mut zone_a = a;
    let mut zones = 0;
    let mut next_grid = a.t + h;
    // The exit functions at the scan's start: a zone starts inside (> 0)
    // even where the value there rounds to 0 or below.
    let mut fl = [f64::MIN_POSITIVE; 2];
    let mut grid_pt: Option<Pt> = None;
    while a.t < end {
        let b = *grid_pt.get_or_insert_with(|| tr.at(next_grid.min(end)));
        let fb = mode.ends(tr, &b);
        let hit = (0..2)
            .filter(|&i| fb[i].0 <= 0.0)
            .map(|i| {
                let f = |t: f64| mode.ends(tr, &tr.at(t))[i];
                let fa = fl[i].max(f64::MIN_POSITIVE);
                (newton_in(f, (a.t, b.t), fa, fb[i].0, cx.zone_tol), i)
            })
            .min_by(|x, y| x.0.total_cmp(&y.0));
        let Some((t_end, which)) = hit else {
            a = b;
            fl = [fb[0].0, fb[1].0];
            next_grid += h;
            grid_pt = None;
            continue;
        };
        let e = tr.at(t_end);
        integrate_zone(cx, tr, mode, &zone_a, &e, &mut out);
        mode = next_mode(mode, which, tr, &e);
        if let Some(r) = rec.as_deref_mut() {
            r.push((t_end, mode));
        }
        zones += 1;
        if zones > 64 {
            return Err(PhysicsError::NoConvergence(
                "compliant layer passage",
                "more than 64 stick/slip zones".into(),
            ));
        }
        a = e;
        zone_a = e;
        fl = [f64::MIN_POSITIVE; 2];
    }
    integrate_zone(cx, tr, mode, &zone_a, &a, &mut out);
    Ok((out, mode.y(tr, &a), mode))
}

/// A passage whose element is in contact at the trough (the contact is full
/// there): it carries the state of its previous passage. The passage starts
/// drift by k v_R T_s/θ̇ per period, so that state is, to that order, the
/// fixed point of the passage map y_c → y_end, reached as soon as the
/// passage has slipped (after which it forgets y_c): iterated from 0.
/// Returns the passage's sums and that state at its start.
pub(super) fn carried_passage(
    cx: &Ctx,
    tr: &Track,
    end: f64,
    scale: f64,
) -> Result<(Sums, f64), PhysicsError> {
    let mut y_c = 0.0;
    for _ in 0..8 {
        let (s, y_end, _) = passage(cx, tr, y_c, end)?;
        if (y_end - y_c).abs() <= 1e-12 * scale {
            return Ok((s, y_c));
        }
        y_c = y_end;
    }
    Err(PhysicsError::NoConvergence(
        "compliant layer in full contact",
        "the deflection carried through the trough has no fixed point (the element never slips)"
            .into(),
    ))
}

/// What every passage of one held state shares.
pub(super) struct Setup<'a> {
    pub(super) cx: Ctx<'a>,
    exc: &'a Sinusoidal,
    carrier: crate::excitation::Carrier,
    pub(super) omega_s: f64,
    pub(super) k: f64,
    pub(super) kappa: f64,
    /// ŵ1ŵ2 ω_s sin φm: φ̇ = cross/ŵ².
    pub(super) cross: f64,
    pub(super) w_max: f64,
    w_r: f64,
    pub(super) v_r: f64,
    k_stick: f64,
}

impl<'a> Setup<'a> {
    /// The held state's setup; `None` where the rotor is lifted off at
    /// every instant (w_R ≥ ŵ_max); an error where the wave does not
    /// outrun the rotor at every instant.
    pub(super) fn new(
        p: &'a ContactParams,
        layer: &Layer,
        exc: &'a Sinusoidal,
        w_r: f64,
        omega_r: f64,
    ) -> Result<Option<Self>, PhysicsError> {
        let (w_min, w_max) = amplitude_range(exc);
        if w_r >= w_max {
            return Ok(None);
        }
        let omega_s = exc.omega_s();
        let k = p.k();
        let (v_r, kappa) = (omega_r * p.r_w, k * omega_r * p.r_w);
        let cross = exc.w1_hat * exc.w2_hat * omega_s * exc.phi_m.sin();
        if !(cross.abs() / (w_max * w_max) > 2.0 * kappa.abs()) {
            return Err(PhysicsError::OutOfRange(
                "omega_R (the wave does not outrun the rotor at every instant: a standing wave, phi_m near 0, or a rotor near the wave speed)",
                omega_r,
            ));
        }
        let dry = if w_r > -w_min {
            // Contact needs cos θ_e > w_R/ŵ(t), which is at least w_R/ŵ_max for
            // w_R ≥ 0 and w_R/ŵ_min for w_R < 0.
            let bound = w_r / if w_r >= 0.0 { w_max } else { w_min };
            let reach = PI - bound.clamp(-1.0, 1.0).acos();
            reach / (kappa.abs() + cross.abs() / (w_min * w_min))
        } else {
            0.0
        };
        Ok(Some(Setup {
            cx: Ctx {
                p,
                c_n: p.c_n(),
                mu_cn: p.mu * p.c_n(),
                period: 1.0 / exc.f_s,
                dry,
                zone_tol: ZONE_TOL,
            },
            exc,
            carrier: exc.carrier(),
            omega_s,
            k,
            kappa,
            cross,
            w_max,
            w_r,
            v_r,
            k_stick: layer.k_stick(p),
        }))
    }

    /// θ̇_e = k v_R − φ̇ at t: the element's rate in the wave frame.
    pub(super) fn rate(&self, t: f64) -> f64 {
        let m = self.carrier.at_phase(self.omega_s * t);
        self.kappa - self.cross / (m.w1 * m.w1 + m.w2 * m.w2)
    }

    /// The passage of the element leaving the trough at t_c, and whether
    /// it is in contact there (so that it carries its deflection).
    pub(super) fn track(&self, t_c: f64) -> (Track, bool) {
        let m = self.carrier.at_phase(self.omega_s * t_c);
        let w_hat = m.w1.hypot(m.w2);
        let tr = Track {
            w_hat: (self.exc.w1_hat, self.exc.w2_hat),
            sin_cos_phi: self.exc.phi_m.sin_cos(),
            omega_s: self.omega_s,
            kappa: self.kappa,
            t_c,
            s0: -m.w1 / w_hat,
            c0: -m.w2 / w_hat,
            w_r: self.w_r,
            v_r: self.v_r,
            ak: self.cx.p.a * self.k,
            k_stick: self.k_stick,
            evaluations: std::cell::Cell::new(0),
        };
        (tr, -w_hat - self.w_r > 0.0)
    }
}

/// Period averages of the compliant law for a (non-ideal) sinusoidal
/// excitation, w_R (m) and ω_R (rad/s) held, with `passages` passage starts
/// per half period (trapezoid rule).
pub fn period_average(
    p: &ContactParams,
    layer: &Layer,
    exc: &Sinusoidal,
    w_r: f64,
    omega_r: f64,
    passages: usize,
) -> Result<CompliantAveraged, PhysicsError> {
    period_average_counted(p, layer, exc, w_r, omega_r, passages, &mut 0)
}

/// [`period_average`], the field evaluations of its passages added to
/// `evaluations` (what it cost, for a solver's work budget; those of a
/// passage that failed too).
pub fn period_average_counted(
    p: &ContactParams,
    layer: &Layer,
    exc: &Sinusoidal,
    w_r: f64,
    omega_r: f64,
    passages: usize,
    evaluations: &mut u64,
) -> Result<CompliantAveraged, PhysicsError> {
    let Some(su) = Setup::new(p, layer, exc, w_r, omega_r)? else {
        return Ok(CompliantAveraged::default());
    };
    let period = su.cx.period;
    let mut acc = [0.0; 9];
    for j in 0..passages {
        let t_c = 0.5 * period * j as f64 / passages as f64;
        let (tr, full_at_trough) = su.track(t_c);
        // ρ = |k v_R − φ̇|/k, φ̇ = ŵ1ŵ2 ω_s sin φm / ŵ².
        let rate = su.rate(t_c);
        let rho = rate.abs() / su.k;
        // The next trough: one period on, less the element's drift
        // k v_R T_s at the rate θ̇_e (periodic), to first order in it.
        let end = t_c + period - su.kappa * period / rate;
        let s = if full_at_trough {
            carried_passage(&su.cx, &tr, end, su.w_max).map(|r| r.0)
        } else {
            passage(&su.cx, &tr, 0.0, end).map(|r| r.0)
        };
        *evaluations += tr.evaluations.get();
        let s = s?;
        for (a, x) in acc.iter_mut().zip(s.v) {
            *a += rho * x;
        }
    }
    let scale = p.n / passages as f64;
    Ok(CompliantAveraged {
        avg: Averaged {
            f_rz: mean_axial_force(p, exc, w_r).0,
            m_r: p.r_w * scale * acc[0],
            p_t: scale * acc[1],
            p_n: 0.0,
            f_d1_cos: 2.0 * scale * acc[2],
            f_d1_sin: 2.0 * scale * acc[3],
            f_d2_cos: 2.0 * scale * acc[4],
            f_d2_sin: 2.0 * scale * acc[5],
        },
        friction_loss: scale * acc[6],
        stick_fraction: if acc[8] > 0.0 { acc[7] / acc[8] } else { 0.0 },
    })
}
