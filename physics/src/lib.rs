//! The physics of the stator/rotor interface: plain Rust, no FMI, no `unsafe`.
//!
//! Equation numbers refer to Maas, Ide, Grotstollen, "Characteristics of
//! inverter-fed ultrasonic motors — optimization of stator/rotor-interface";
//! section numbers (§) to `docs/contact-model.md`, parameter sources to
//! `docs/parameters.md`.
#![forbid(unsafe_code)]

pub mod average;
pub mod compliant;
pub mod contact;
pub mod equilibrium;
pub mod excitation;
pub mod ideal;
pub mod jacobian;
pub mod law;
pub mod params;
pub mod roots;
pub mod rotor;
pub mod steady;

pub use average::{period_average, Averaged, Envelope};
pub use contact::{evaluate, Contact, ContactCase, ModalMotion};
pub use equilibrium::{axial_equilibrium, Excitation};
pub use excitation::Sinusoidal;
pub use jacobian::{contact_jacobian, ContactJacobian};
pub use params::{ContactParams, RotorParams};
pub use rotor::{rotor_rhs, RotorState};

/// Why a physics computation could not give an answer.
#[derive(Debug, Clone, PartialEq)]
pub enum PhysicsError {
    /// A parameter or input is outside its physical range (name, value).
    OutOfRange(&'static str, f64),
    /// An iteration did not converge (what, detail).
    NoConvergence(&'static str, String),
}

impl std::fmt::Display for PhysicsError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PhysicsError::OutOfRange(name, v) => {
                write!(f, "{name} = {v} is out of its physical range")
            }
            PhysicsError::NoConvergence(what, detail) => {
                write!(f, "{what} did not converge: {detail}")
            }
        }
    }
}

impl std::error::Error for PhysicsError {}
