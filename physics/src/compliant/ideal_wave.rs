//! The compliant layer under the ideal wave, in closed form in the wave
//! frame (docs/contact-model.md §11.2).
//!
//! The ideal wave (ŵ1 = ŵ2, |φm| = 90°) is steady in the frame moving with
//! the crest: δ(θ) = ŵ cos θ − w_R, v_h(θ) = d_sp v̂_h cos θ (ψ ∈ {0, π}).
//! An element fixed on the rotor crosses that frame at the constant rate
//! Ω = θ̇ = k v_R − φ̇ (φ̇ = −d_sp ω_s), entering the contact at one edge
//! and leaving at the other. In the coordinate ϑ' = sgn(Ω)·θ, which grows
//! along the passage from −q to q (δ and v_h are even, so they keep their
//! form), the state y = c_T u/(μ c_N) obeys
//!
//! - stick: y' = A cos ϑ' + B, A = K' d_sp v̂_h, B = −K' v_R, K' = c_T/(μ c_N |Ω|),
//!   so y = C + A sin ϑ' + B ϑ' (closed form);
//! - slip: y = σ δ(ϑ'), σ = ±1, while σ y'_stick ≥ δ', i.e.
//!   H_σ = σ(A cos ϑ' + B) + ŵ sin ϑ' ≥ 0: the re-stick point is a root of
//!   a cos + b sin = c (closed form);
//! - a stick zone ends where G_± = y − (±δ) reaches 0; G_±' = A cos ϑ' + B
//!   ± ŵ sin ϑ' has its zeros in closed form, so G_± is monotone between
//!   known points and its first root is bracketed and found by Halley's
//!   iteration (G'' from the same sine and cosine); the critical points of a
//!   whole passage come from one atan2 and one acos (they are also the
//!   re-stick points).
//!
//! Entry (ϑ' = −q, δ = 0, y = 0): stick if |A cos q + B| ≤ ŵ sin q (the
//! envelope opens faster than the stick rate), else slip with σ = sgn(A cos q + B).
//! Exit: y → 0 with δ. Each zone's ∫y, ∫y cos ϑ', ∫y sin ϑ' follow from the
//! antiderivatives of a sine plus a linear term (stick) or of δ (slip).
use super::{trig_roots_pair, Ang, CompliantAveraged, CompliantContact, Layer, Zone, Zones};
use crate::average::Averaged;
use crate::contact::{directions, evaluate as rigid_evaluate, wave_parts, ModalMotion};
use crate::excitation::Sinusoidal;
use crate::params::ContactParams;
use crate::PhysicsError;

/// The steady passage of the ideal wave in the canonical coordinate ϑ'.
#[derive(Debug, Clone, Copy)]
pub struct Passage {
    pub w_hat: f64,
    pub w_r: f64,
    /// q = k·x0, rad.
    pub q: f64,
    /// Stick rate y' = A cos ϑ' + B, m/rad.
    pub a: f64,
    pub b: f64,
    /// K' = c_T/(μ c_N |Ω|), s·m/m per rad.
    pub k_prime: f64,
}

/// What one passage integrates to (canonical coordinate, length units).
#[derive(Debug, Clone, Copy, Default)]
pub struct Profile {
    pub zones: Zones,
    /// ∫ y dϑ', ∫ y cos ϑ' dϑ', ∫ y sin ϑ' dϑ' over the contact, m·rad.
    pub j: [f64; 3],
    /// Σ over slip zones of ∫ y s dϑ' − [y²/2]/K' (s = v_h − v_R), m²/s:
    /// times μ n (c_N/k) the friction loss.
    pub loss: f64,
    /// Stick length, rad of ϑ'.
    pub stick: f64,
}

impl Passage {
    fn delta(&self, x: &Ang) -> f64 {
        self.w_hat * x.c - self.w_r
    }

    /// G_sg = y_stick − sg·δ for the stick trajectory with constant c, and G'.
    fn g(&self, c: f64, sg: f64, x: &Ang) -> (f64, f64) {
        (
            c + self.a * x.s + self.b * x.x - sg * (self.w_hat * x.c - self.w_r),
            self.a * x.c + self.b + sg * self.w_hat * x.s,
        )
    }

    /// The first re-stick point after x0 of a slip at σ (H_σ turns negative), or q.
    /// H_σ's zeros are G_σ's critical points (H_σ = σ G_σ').
    fn restick(&self, crit: &Crit, sigma: f64, x0: f64, q: &Ang) -> Ang {
        for z in crit.of(sigma).iter().filter(|z| z.x > x0) {
            if -sigma * self.a * z.s + self.w_hat * z.c < 0.0 {
                return *z;
            }
        }
        *q
    }

    /// The end of a stick with constant c from x0 and the side it slips to
    /// (0 if it sticks to the exit). `zero` flags which G_± vanish at x0.
    fn stick_end(&self, crit: &Crit, c: f64, x0: &Ang, zero: [bool; 2], q: &Ang) -> (Ang, f64) {
        let mut best = (*q, 0.0);
        for (i, sg) in [1.0, -1.0].into_iter().enumerate() {
            let hi = best.0;
            // A G that vanishes at x0 starts inward (G_+ < 0 < G_−): its sign
            // there is −sg, whatever the rounding of its value; a critical
            // point recomputed next to x0 (the re-stick point is one) is x0.
            let mut l = *x0;
            let mut gl = if zero[i] { -sg } else { self.g(c, sg, &l).0 };
            let mut token = zero[i];
            let near = 1e-9 * (1.0 + x0.x.abs());
            for r in crit
                .of(sg)
                .iter()
                .filter(|r| r.x > x0.x + near && r.x < hi.x)
                .chain(std::iter::once(&hi))
            {
                let gr = self.g(c, sg, r).0;
                if gl * gr < 0.0 {
                    // Regula falsi for the first guess (unless gl is a sign token).
                    let guess = if token {
                        0.5 * (l.x + r.x)
                    } else {
                        l.x + (r.x - l.x) * gl / (gl - gr)
                    };
                    let root = self.g_root(c, sg, (l.x, r.x), gl.signum(), guess);
                    if root.x < best.0.x {
                        best = (root, sg);
                    }
                    break;
                }
                l = *r;
                gl = gr;
                token = false;
            }
        }
        best
    }

    /// The root of G_sg (stick constant c) in (a, b), given the sign of G at
    /// a (G(b) has the other) and a first guess: Halley's iteration (G'' is
    /// free: the same sine and cosine) inside the shrinking bracket,
    /// bisection when it leaves it. Its error cubes at each step, with a
    /// constant ~1/d², d the distance to the nearer end of the bracket (its
    /// ends are G's critical points or the zone's start, where G' may
    /// vanish: a stiff layer's stick zones are 1e-7 rad wide, their ends
    /// that close to a critical point), so a step below 1e-7 d (and 1e-7 of
    /// 1 + |x|) leaves ~1e-21 d after it: the stop; the sine and cosine
    /// of that last point follow from the previous ones by the addition
    /// theorems (the series of the step to d³, d², exact to rounding), so a
    /// root costs one sin_cos per iteration, two or three in all.
    fn g_root(&self, c: f64, sg: f64, (mut a, mut b): (f64, f64), sign_a: f64, x0: f64) -> Ang {
        let (a0, b0) = (a, b);
        let mut z = Ang::new(if x0 > a && x0 < b { x0 } else { 0.5 * (a + b) });
        for _ in 0..100 {
            let (g, g1) = self.g(c, sg, &z);
            if g == 0.0 {
                return z;
            }
            if (g < 0.0) == (sign_a < 0.0) {
                a = z.x;
            } else {
                b = z.x;
            }
            let g2 = -self.a * z.s + sg * self.w_hat * z.c;
            let halley = z.x - 2.0 * g * g1 / (2.0 * g1 * g1 - g * g2);
            if halley > a && halley < b {
                let d = halley - z.x;
                let near = (halley - a0).min(b0 - halley).min(1.0 + z.x.abs());
                if d.abs() <= 1e-7 * near {
                    let (sd, cd) = (d - d * d * d / 6.0, 1.0 - 0.5 * d * d);
                    return Ang {
                        x: halley,
                        s: z.s * cd + z.c * sd,
                        c: z.c * cd - z.s * sd,
                    };
                }
                z = Ang::new(halley);
            } else {
                let mid = 0.5 * (a + b);
                if b - a <= 1e-15 * (1.0 + mid.abs()) {
                    return Ang::new(mid);
                }
                z = Ang::new(mid);
            }
        }
        z
    }

    /// The zones and integrals of the passage, from entry to exit.
    pub fn solve(&self, v_h_hat_signed: f64, v_r: f64) -> Result<Profile, PhysicsError> {
        let mut pr = Profile::default();
        let q = Ang::new(self.q);
        let crit = Crit::new(self, &q);
        let r0 = self.a * q.c + self.b;
        let mut x = Ang {
            x: -q.x,
            s: -q.s,
            c: q.c,
        };
        // (slip side, stick constant): slip 0 means sticking with y = c + A sin + B x.
        let (mut side, mut c, mut zero) = if r0.abs() > self.w_hat * q.s {
            (r0.signum(), 0.0, [false; 2])
        } else {
            (0.0, self.a * q.s + self.b * q.x, [true; 2])
        };
        while x.x < q.x {
            if side != 0.0 {
                let end = self.restick(&crit, side, x.x, &q);
                self.add_slip(&mut pr, side, &x, &end, v_h_hat_signed, v_r);
                pr.zones.push(Zone {
                    from: x.x,
                    to: end.x,
                    slip: side as i8,
                })?;
                if end.x < q.x {
                    c = side * self.delta(&end) - self.a * end.s - self.b * end.x;
                    zero = if side > 0.0 {
                        [true, false]
                    } else {
                        [false, true]
                    };
                }
                x = end;
                side = 0.0;
            } else {
                let (end, sg) = self.stick_end(&crit, c, &x, zero, &q);
                self.add_stick(&mut pr, c, &x, &end);
                pr.zones.push(Zone {
                    from: x.x,
                    to: end.x,
                    slip: 0,
                })?;
                x = end;
                side = sg;
            }
        }
        Ok(pr)
    }

    fn add_stick(&self, pr: &mut Profile, c: f64, a: &Ang, b: &Ang) {
        let (aa, bb) = (self.a, self.b);
        let f = |z: &Ang| {
            let (x, s, co) = (z.x, z.s, z.c);
            [
                c * x - aa * co + 0.5 * bb * x * x,
                c * s + 0.5 * aa * s * s + bb * (x * s + co),
                -c * co + aa * (0.5 * x - 0.5 * s * co) + bb * (s - x * co),
            ]
        };
        let (fa, fb) = (f(a), f(b));
        for ((j, b), a) in pr.j.iter_mut().zip(fb).zip(fa) {
            *j += b - a;
        }
        pr.stick += b.x - a.x;
    }

    fn add_slip(&self, pr: &mut Profile, sigma: f64, a: &Ang, b: &Ang, vh: f64, v_r: f64) {
        let (w, wr) = (self.w_hat, self.w_r);
        let f = |z: &Ang| {
            let (x, s, co) = (z.x, z.s, z.c);
            [
                w * s - wr * x,
                w * (0.5 * x + 0.5 * s * co) - wr * s,
                0.5 * w * s * s + wr * co,
            ]
        };
        let (fa, fb) = (f(a), f(b));
        let jz = [
            sigma * (fb[0] - fa[0]),
            sigma * (fb[1] - fa[1]),
            sigma * (fb[2] - fa[2]),
        ];
        for (j, z) in pr.j.iter_mut().zip(jz) {
            *j += z;
        }
        let (da, db) = (self.delta(a).max(0.0), self.delta(b).max(0.0));
        pr.loss += vh * jz[1] - v_r * jz[0] - 0.5 * (db * db - da * da) / self.k_prime;
    }
}

/// The critical points of G_± in (−q, q), ascending: the zeros of
/// G_±' = A cos ϑ' + B ± ŵ sin ϑ', which are also those of H_± = ±G_±'
/// (the re-stick points). They do not depend on the stick constant, so one
/// passage needs them once: one atan2 and one acos for all its zones (the
/// two equations share r and acos(−B/r); their phases are ±atan2(ŵ, A)).
struct Crit {
    plus: ([Ang; 4], usize),
    minus: ([Ang; 4], usize),
}

impl Crit {
    fn new(pass: &Passage, q: &Ang) -> Self {
        let (plus, minus) = trig_roots_pair(pass.a, pass.w_hat, -pass.b, -q.x, q.x);
        Crit { plus, minus }
    }

    fn of(&self, sg: f64) -> &[Ang] {
        let (r, n) = if sg > 0.0 { &self.plus } else { &self.minus };
        &r[..*n]
    }
}

/// The instantaneous compliant contact of an ideal wave at the modal motion
/// `m` (its instant; the field is the steady one of the wave frame, so
/// M_R, p_t, the loss and the stick fraction do not depend on the instant).
/// `m` must be an instant of an ideal wave (ŵ, R and ψ ∈ {0, π} constant):
/// that is not checked here. Full contact (w_R ≤ −ŵ) is an error.
pub fn evaluate(
    p: &ContactParams,
    layer: &Layer,
    m: &ModalMotion,
    w_r: f64,
    omega_r: f64,
) -> Result<CompliantContact, PhysicsError> {
    let d = directions(m);
    let w_hat = d.w_hat;
    if w_r >= w_hat {
        return Ok(CompliantContact::default());
    }
    if w_r <= -w_hat {
        return Err(PhysicsError::OutOfRange(
            "w_R (full contact, not treated by the compliant layer)",
            w_r,
        ));
    }
    let k = p.k();
    let cos_psi = d.c_phi * d.c_beta - d.s_phi * d.s_beta;
    let d_sp = if cos_psi < 0.0 { 1.0 } else { -1.0 };
    let v_hat = p.a * k * d.r;
    let v_r = omega_r * p.r_w;
    // φ̇ = (w2 ẇ1 − w1 ẇ2)/ŵ²: the crest's rate; Ω the element's.
    let phi_dot = (m.w2 * m.w1_dot - m.w1 * m.w2_dot) / (w_hat * w_hat);
    let omega = k * v_r - phi_dot;
    if !(omega.abs() > 0.0) {
        return Err(PhysicsError::OutOfRange(
            "omega_R (the rotor keeps pace with the wave)",
            omega_r,
        ));
    }
    let dir = omega.signum();
    let k_prime = layer.k_stick(p) / omega.abs();
    // The pressure's outputs are the rigid law's, to the bit.
    let rigid = rigid_evaluate(p, m, w_r, omega_r);
    let [f_n, _, _] = wave_parts(p, &d, w_r, &rigid);
    let q = rigid.kx0;
    let pass = Passage {
        w_hat,
        w_r,
        q,
        a: k_prime * d_sp * v_hat,
        b: -k_prime * v_r,
        k_prime,
    };
    let pr = pass.solve(d_sp * v_hat, v_r)?;
    let nc = p.n * p.cn_k;
    let (t1, t2) = (-d_sp * pr.j[1], -d_sp * dir * pr.j[2]);
    let fric = nc * p.a * k * p.mu;
    let (f_d1, f_d2) = d.modal_forces(f_n, fric * t1, fric * t2);
    Ok(CompliantContact {
        f_rz: rigid.f_rz,
        m_r: p.mu * p.r_w * nc * pr.j[0],
        p_t: p.mu * nc * d_sp * v_hat * pr.j[1],
        p_n: rigid.p_n,
        f_d1,
        f_d2,
        friction_loss: p.mu * nc * pr.loss,
        stick_fraction: pr.stick / (2.0 * q),
        kx0: q,
    })
}

/// Period averages for an ideal wave: the steady field's outputs, and the
/// modal forces' fundamentals from their rigid rotation with the wave (the
/// instant ϑ = 0 gives all, as for the rigid law).
pub fn period_average(
    p: &ContactParams,
    layer: &Layer,
    exc: &Sinusoidal,
    w_r: f64,
    omega_r: f64,
) -> Result<CompliantAveraged, PhysicsError> {
    let c = evaluate(p, layer, &exc.at(0.0), w_r, omega_r)?;
    let sg = if exc.phi_m > 0.0 { 1.0 } else { -1.0 };
    Ok(CompliantAveraged {
        avg: Averaged {
            f_rz: c.f_rz,
            m_r: c.m_r,
            p_t: c.p_t,
            p_n: c.p_n,
            f_d1_cos: c.f_d1,
            f_d1_sin: sg * c.f_d2,
            f_d2_cos: c.f_d2,
            f_d2_sin: -sg * c.f_d1,
        },
        friction_loss: c.friction_loss,
        stick_fraction: c.stick_fraction,
    })
}
