//! The Model Exchange calls of the driver, both versions.

use super::{real, Call, Described, Driver, Fmi, Source, State, Status, ERROR, OK};

/// The state vectors Model Exchange reads.
#[derive(Clone, Copy)]
pub(super) enum Vector {
    Derivatives,
    States,
    Nominals,
}

impl Vector {
    fn read(self, out: &mut [f64]) -> Call<'_> {
        match self {
            Vector::Derivatives => Call::GetDerivatives(out),
            Vector::States => Call::GetContinuousStates(out),
            Vector::Nominals => Call::GetNominals(out),
        }
    }
}

impl<F: Fmi, S: Source> Driver<'_, '_, F, S> {
    pub(super) fn me_call(&mut self) {
        let nx = self.nx();
        match self.src.below(9) {
            0 => {
                if self.invoke(String::new(), Call::EnterEventMode) == OK {
                    self.state = State::EventOrStepComplete;
                }
            }
            1 => {
                self.invoke(String::new(), Call::UpdateDiscreteStates);
            }
            2 => self.enter_continuous_time_mode(),
            3 => {
                let t = real(self.src, None);
                self.invoke(format!("{t:e}"), Call::SetTime(t));
            }
            4 => {
                let states = self.fmu.desc().states;
                let x: Vec<f64> = (0..nx)
                    .map(|k| {
                        let info = states.get(k).and_then(|&v| self.fmu.info(v));
                        real(self.src, info)
                    })
                    .collect();
                let call = Call::SetContinuousStates(&x);
                let (f, s) = (F::name(&call), self.invoke(format!("{x:?}"), call));
                self.right_length(f, nx, s);
            }
            5 => self.me_read(nx, Vector::Derivatives),
            6 => self.me_read(nx, Vector::States),
            7 => self.me_read(nx, Vector::Nominals),
            _ => {
                self.invoke(String::new(), Call::CompletedIntegratorStep);
            }
        }
    }

    /// The length of a state vector: mostly the model's, sometimes one
    /// off or zero (which the FMU must refuse).
    pub(super) fn nx(&mut self) -> usize {
        let n = self.fmu.desc().n_states;
        match self.src.below(10) {
            0 => n + 1,
            1 => n.saturating_sub(1),
            2 => 0,
            _ => n,
        }
    }

    /// A state vector of the wrong length is refused, whatever the state.
    pub(super) fn right_length(&mut self, f: &str, nx: usize, s: Status) {
        if nx != self.fmu.desc().n_states && s != ERROR {
            self.fail(&format!("{f} with nx = {nx} returned {s}"));
        }
        if s == OK {
            self.stats.state_vectors_ok += 1;
        }
    }

    /// A state vector of `nx` read: finite with OK, refused at a wrong length.
    pub(super) fn me_read(&mut self, nx: usize, which: Vector) {
        let mut buf = vec![0.0; nx];
        let f = F::name(&which.read(&mut []));
        let s = self.invoke(format!("nx = {nx}"), which.read(&mut buf));
        self.finite(f, s, &buf);
        self.right_length(f, nx, s);
    }
}
