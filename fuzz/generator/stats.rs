//! What a run saw: the counts of [`Stats`], and the coverage every run must reach.

use std::time::Duration;

/// What a run saw, for the report.
#[derive(Debug, Default, Clone)]
pub struct Stats {
    pub sequences: u64,
    pub calls: u64,
    pub ok: u64,
    pub warnings: u64,
    pub discards: u64,
    /// fmi2DoStep's statuses, of all calls above.
    pub steps_ok: u64,
    pub steps_discarded: u64,
    /// Steps of at least 1 ms that returned fmi2OK (many carrier periods).
    pub long_steps_ok: u64,
    /// Model Exchange state-vector calls (set, get, derivatives, nominals)
    /// that returned fmi2OK.
    pub state_vectors_ok: u64,
    pub errors: u64,
    pub refused_by_table: u64,
    pub bit_flips_refused: u64,
    pub edits_accepted: u64,
    pub edits_refused: u64,
    /// Parameters and inputs set at a bound and accepted; set one ulp
    /// beyond a bound and refused.
    pub corners_accepted: u64,
    pub corners_beyond_refused: u64,
    /// Co-Simulation steps after input derivatives that carry an input
    /// past its bound within the step.
    pub overrun_steps: u64,
    /// KNOWN DEFECT, inputs carried past their bounds along their
    /// derivatives (docs/reliability.md), recorded and not failed while
    /// `Fmu::input_derivatives_bounded` is false: such a step returned OK
    /// with the extrapolated input out of range (or changed the state
    /// while refusing).
    pub known_defect_item2: u64,
    /// KNOWN DEFECT, a value at a described bound refused (the documented
    /// ranges, docs/reliability.md, "Bounded doStep"), recorded and not failed while
    /// `Fmu::at_bounds_accepted` is false: a value exactly at a bound of
    /// the description refused before initialisation ended.
    pub known_defect_item1: u64,
    /// Forged states by payload field: (accepted, refused).
    pub forged: std::collections::BTreeMap<String, (u64, u64)>,
    /// Directional derivatives with extreme seeds that returned OK (finite).
    pub extreme_seeds_ok: u64,
    /// Calls with a foreign pointer as the component (all refused).
    pub foreign_refused: u64,
    pub max_call: Duration,
    pub max_call_what: String,
}

impl Stats {
    /// The generator reached the places every FMU has, or it tested
    /// nothing: long steps that succeed, accepted Model Exchange state
    /// vectors, calls outside the state table, bit flips of saved states,
    /// hand-edited states both accepted and refused.
    pub fn assert_coverage(&self) {
        assert!(self.long_steps_ok > 0, "no step of 1 ms or more succeeded");
        assert!(self.state_vectors_ok > 0, "no ME state vector was accepted");
        assert!(self.refused_by_table > 0, "no call outside the table");
        assert!(self.bit_flips_refused > 0, "no bit flip tried");
        assert!(
            self.edits_accepted > 0 && self.edits_refused > 0,
            "hand-edited states: none accepted or none refused"
        );
        assert!(
            self.corners_accepted > 0,
            "no parameter at a bound accepted"
        );
        assert!(
            self.corners_beyond_refused > 0,
            "no value beyond a bound tried"
        );
        assert!(
            self.forged.values().any(|&(_, r)| r > 0),
            "no forged state refused"
        );
        assert!(self.foreign_refused > 0, "no foreign pointer tried");
    }
}
