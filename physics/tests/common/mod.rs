//! Helpers shared by the physics crate's integration tests.
pub mod cases;
pub mod reference;
