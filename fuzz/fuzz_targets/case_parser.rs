//! The case parser: arbitrary bytes as case text, as `riserdyn check FILE` reads them.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        riserdyn_fuzz::check_case(text, "fuzz.toml", &[]);
    }
});
