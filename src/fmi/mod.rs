//! The FMI 2.0 shell: the C ABI ([`abi`], the only `unsafe` in the crate),
//! the state machine and variable access ([`instance`]), the mapping of
//! variables onto the physics ([`model`]), and logging ([`logger`]).

pub mod abi;
pub mod instance;
pub mod logger;
pub mod model;
pub mod vars;
