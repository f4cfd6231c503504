//! Helpers shared by the physics crate's integration tests.
pub mod reference;
