//! `--set` overrides: a base case (the default case or a validation case) with a
//! sequence of `KEY=VALUE` arguments, mostly known keys with values of every TOML kind.
#![no_main]

use libfuzzer_sys::fuzz_target;
use riserdyn_fuzz::{OverrideInput, BASE_CASES};

fuzz_target!(|input: OverrideInput| {
    let (origin, text) = BASE_CASES[input.base];
    riserdyn_fuzz::check_case(text, origin, &input.overrides);
});
