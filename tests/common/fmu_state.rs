//! The shell's serialised FMU state for tests that forge one: the header
//! line (`fmi2_shell FMU state crc32=XXXXXXXX`) and the JSON payload after
//! it. Shared by the FMUs' tests (USMContact's tests/fmi_abi/harness.rs,
//! USMDrive's drive/tests/misuse.rs).
#![allow(dead_code)]

/// The JSON payload of serialised bytes (after the header line).
pub fn payload(bytes: &[u8]) -> &[u8] {
    let nl = bytes
        .iter()
        .position(|&b| b == b'\n')
        .expect("a header line");
    &bytes[nl + 1..]
}

/// Serialised FMU-state bytes with the header's CRC-32 recomputed for the
/// (possibly edited) JSON payload after the header line: a hand-built state
/// that only the invariant checks can refuse.
pub fn reframe(bytes: &[u8]) -> Vec<u8> {
    let payload = payload(bytes);
    let mut out = b"fmi2_shell FMU state crc32=".to_vec();
    out.extend_from_slice(format!("{:08x}\n", fmi2_shell::instance::crc32(payload)).as_bytes());
    out.extend_from_slice(payload);
    out
}
