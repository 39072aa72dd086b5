//! A short run of the packaged FMU's library under valgrind memcheck: no invalid access, no
//! definite leak. The test re-runs its own binary under valgrind, where the ignored test
//! `run_under_valgrind` drives the library.

mod fmi2_support;

use std::process::Command;

use fmi2_support::*;

#[test]
#[ignore = "run by memcheck_finds_no_invalid_access_and_no_definite_leak, inside valgrind"]
fn run_under_valgrind() {
    let library = std::env::var_os("RAILBRIDGE_VALGRIND_LIBRARY").expect("set by the parent test");
    let api = Fmi2::load(std::path::Path::new(&library));
    {
        let s = Slave::new(&api);
        assert_eq!(s.set_string("spans", "25.8"), fmi2OK);
        assert_eq!(s.set_real("approach_length", 10.0), fmi2OK);
        assert_eq!(s.set_integer("roughness", 2), fmi2OK);
        s.initialize();
        s.run(0.0, 0.003, 4);
        let state = s.get_state();
        let bytes = s.serialize(state);
        s.run(0.012, 0.003, 2);
        let copy = s.deserialize(&bytes).unwrap();
        assert_eq!(s.set_state(copy), fmi2OK);
        assert_eq!(s.string("spans"), "25.8");
        assert_eq!(s.step(0.5, 0.1), fmi2Error, "an error path, logged");
        s.free_state(state); // `copy` is left to fmi2FreeInstance
        assert_eq!(s.terminate(), fmi2OK);
    }
}

#[test]
fn memcheck_finds_no_invalid_access_and_no_definite_leak() {
    let valgrind = Command::new("valgrind").arg("--version").output();
    assert!(
        valgrind.is_ok_and(|o| o.status.success()),
        "valgrind is needed for this test: apt-get install valgrind (.ci/run does)"
    );
    let dir = tempfile::tempdir().unwrap();
    let library = extract_library(packaged_fmu(), dir.path());
    let output = Command::new("valgrind")
        .args([
            "--tool=memcheck",
            "--leak-check=full",
            "--show-leak-kinds=definite",
            "--errors-for-leak-kinds=definite",
            "--error-exitcode=99",
        ])
        .arg(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "run_under_valgrind",
            "--ignored",
            "--test-threads=1",
            "--nocapture",
        ])
        .env("RAILBRIDGE_VALGRIND_LIBRARY", &library)
        .output()
        .expect("run valgrind");
    let report = String::from_utf8_lossy(&output.stderr);
    let stdout = String::from_utf8_lossy(&output.stdout);
    let summary: Vec<&str> = report
        .lines()
        .filter(|l| {
            l.contains("ERROR SUMMARY") || l.contains("definitely lost") || l.contains("Invalid")
        })
        .collect();
    eprintln!("valgrind: {}", summary.join(" | "));
    assert!(
        stdout.contains("1 passed"),
        "the run inside valgrind failed:\n{stdout}\n{report}"
    );
    assert!(output.status.success(), "memcheck found errors:\n{report}");
    assert!(report.contains("ERROR SUMMARY: 0 errors"), "{report}");
    assert!(
        !report.contains("Invalid read") && !report.contains("Invalid write"),
        "{report}"
    );
}
