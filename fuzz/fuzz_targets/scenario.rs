//! Scenario reader: any bytes → parse, validate, assemble, diagnostics; must return, never panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = uam_comfort::dynamics::diagnostics::load_and_assemble(text);
    }
});
