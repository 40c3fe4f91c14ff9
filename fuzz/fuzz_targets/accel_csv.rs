//! Acceleration CSV reader: any bytes → read (m/s² and g) and the unit check; never panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use uam_comfort::iso2631::signal_csv::{CsvOptions, read_accel_csv, unit_warnings};

fuzz_target!(|data: &[u8]| {
    for in_g in [false, true] {
        let options = CsvOptions {
            in_g,
            ..CsvOptions::default()
        };
        if let Ok(record) = read_accel_csv(data, &options) {
            let _ = unit_warnings(&record, &options);
        }
    }
});
