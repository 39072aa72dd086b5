//! 1000 instantiate / initialize / step / FMU-state / free cycles of the packaged FMU's library
//! in one process leave resident memory where it was (the figure is printed).
//!
//! Alone in its test binary, so that no other test's allocations move the figure.

mod fmi2_support;

use fmi2_support::*;

/// Resident set size of this process [KiB], from /proc/self/status.
fn resident_kib() -> i64 {
    let status = std::fs::read_to_string("/proc/self/status").expect("/proc/self/status");
    let line = status
        .lines()
        .find(|l| l.starts_with("VmRSS:"))
        .expect("VmRSS");
    line.split_whitespace().nth(1).unwrap().parse().unwrap()
}

fn cycle(api: &Fmi2) {
    let s = Slave::new(api);
    assert_eq!(s.set_string("spans", "25.8"), fmi2OK);
    assert_eq!(s.set_real("approach_length", 10.0), fmi2OK);
    s.initialize();
    s.run(0.0, 0.002, 5);
    let state = s.get_state();
    let bytes = s.serialize(state);
    let copy = s.deserialize(&bytes).expect("deserialize");
    assert_eq!(s.set_state(copy), fmi2OK);
    s.free_state(state);
    // `copy` is left for fmi2FreeInstance to free, as a careless host would.
    assert_eq!(s.reset(), fmi2OK);
}

#[test]
fn a_thousand_cycles_do_not_grow_resident_memory() {
    let dir = tempfile::tempdir().unwrap();
    let api = Fmi2::load(&extract_library(packaged_fmu(), dir.path()));
    // Warm-up: allocator arenas, lazily built tables, the loader.
    for _ in 0..100 {
        cycle(&api);
    }
    let before = resident_kib();
    for _ in 0..1000 {
        cycle(&api);
    }
    let after = resident_kib();
    let growth = after - before;
    eprintln!(
        "resident memory: {before} KiB before, {after} KiB after 1000 cycles: growth {growth} KiB"
    );
    // One leaked model or state per cycle would be several MiB over 1000 cycles.
    assert!(
        growth < 1024,
        "resident memory grew by {growth} KiB over 1000 cycles"
    );
}
