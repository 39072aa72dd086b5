//! Fuzz target: the master's modelDescription.xml parser on arbitrary bytes. Any input must
//! give `Ok` or `Err`; a panic, an abort, a leak or a hang is a finding (libFuzzer stops on it
//! and writes the input to fuzz/artifacts/model_description/).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|bytes: &[u8]| {
    let _ = railbridge::model_description::parse(bytes);
});
