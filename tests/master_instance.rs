//! The master's library API on an FMU it did not make: the Dahlquist test FMU of tests/fmus
//! (C, built by tests/fmus/build.py), driven through the typestate instance. The reference is
//! the closed form of explicit Euler on dx/dt = k x: x_n = x0 (1 + k h)^n.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::{Arc, OnceLock};

use railbridge::binding::Status;
use railbridge::instance::{
    Fmu, Instance, InstanceError, InstanceOptions, StepComplete, StepOutcome,
};

const X: u32 = 0;
const K: u32 = 1;
const X_MAX: u32 = 3;

/// Dahlquist.fmu, built once per test run by tests/fmus/build.py (the one builder the pytest
/// tests use too) into Cargo's scratch folder for integration tests.
fn dahlquist_fmu() -> &'static Path {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| {
        let repo = Path::new(env!("CARGO_MANIFEST_DIR"));
        let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("master_instance");
        let status = Command::new("python3")
            .arg(repo.join("tests/fmus/build.py"))
            .arg("--out")
            .arg(&out)
            .arg("Dahlquist")
            .stdout(std::process::Stdio::null())
            .status()
            .expect("python3 runs tests/fmus/build.py (it needs python3 and cc)");
        assert!(status.success(), "tests/fmus/build.py Dahlquist failed");
        out.join("Dahlquist.fmu")
    })
}

fn open(path: &Path) -> Arc<Fmu> {
    match Fmu::open(path) {
        Ok(fmu) => fmu,
        Err(error) => panic!("{}: {error}", path.display()),
    }
}

/// An instance of Dahlquist with rate `k`, initialized at t = 0 (x = x0 = 1).
fn initialized(fmu: &Arc<Fmu>, k: f64, x_max: f64) -> Instance<StepComplete> {
    let mut instance = Instance::new(fmu, &InstanceOptions::default()).expect("fmi2Instantiate");
    instance
        .setup_experiment(None, 0.0, None)
        .expect("fmi2SetupExperiment");
    instance
        .set_real(&[K, X_MAX], &[k, x_max])
        .expect("fmi2SetReal");
    instance
        .enter_initialization_mode()
        .expect("fmi2EnterInitializationMode")
        .exit_initialization_mode()
        .expect("fmi2ExitInitializationMode")
}

fn state(instance: &mut Instance<StepComplete>) -> f64 {
    let mut x = [f64::NAN];
    instance.get_real(&[X], &mut x).expect("fmi2GetReal");
    x[0]
}

fn assert_close(got: f64, expected: f64) {
    assert!(
        (got - expected).abs() <= 1e-13 * expected.abs(),
        "x = {got:e}, closed form {expected:e}"
    );
}

#[test]
fn steps_follow_the_closed_form_and_outputs_stay_readable_after_terminate() {
    let fmu = open(dahlquist_fmu());
    assert_eq!(fmu.description().model_name, "Dahlquist");
    let (k, h) = (-2.0, 0.02);
    let mut instance = initialized(&fmu, k, 1e300);
    assert_eq!(state(&mut instance), 1.0);
    for n in 0..50 {
        let outcome = instance.do_step(f64::from(n) * h, h).expect("fmi2DoStep");
        assert_eq!(outcome, StepOutcome::Complete);
    }
    let x_end = state(&mut instance);
    assert_close(x_end, (1.0 + k * h).powi(50));
    let mut terminated = instance.terminate().expect("fmi2Terminate");
    let mut x = [f64::NAN];
    terminated
        .get_real(&[X], &mut x)
        .expect("fmi2GetReal after fmi2Terminate");
    assert_eq!(x[0], x_end);
}

#[test]
fn an_instance_keeps_the_unpacked_archive_until_it_is_dropped() {
    let fmu = open(dahlquist_fmu());
    let unpacked = fmu.archive().root().to_path_buf();
    assert!(unpacked.join("modelDescription.xml").is_file());
    let mut instance = initialized(&fmu, -1.0, 1e300);
    drop(fmu);
    assert!(
        unpacked.is_dir(),
        "the archive was removed while an instance lives"
    );
    instance
        .do_step(0.0, 0.5)
        .expect("fmi2DoStep after the Fmu handle was dropped");
    assert_close(state(&mut instance), 0.5);
    drop(instance);
    assert!(
        !unpacked.exists(),
        "the unpacked archive outlived its last instance"
    );
}

#[test]
fn two_instances_of_one_fmu_keep_their_own_state() {
    let fmu = open(dahlquist_fmu());
    let mut slow = initialized(&fmu, -0.5, 1e300);
    let mut fast = initialized(&fmu, -4.0, 1e300);
    let h = 0.1;
    for n in 0..10 {
        let t = f64::from(n) * h;
        slow.do_step(t, h).expect("fmi2DoStep (slow)");
        fast.do_step(t, h).expect("fmi2DoStep (fast)");
    }
    assert_close(state(&mut slow), (1.0 - 0.5 * h).powi(10));
    assert_close(state(&mut fast), (1.0 - 4.0 * h).powi(10));
}

#[test]
fn an_error_status_of_do_step_is_an_error_with_the_fmus_message() {
    let fmu = open(dahlquist_fmu());
    // x_n = 1.1^n passes x_max = 1.5 at n = 5.
    let mut instance = initialized(&fmu, 1.0, 1.5);
    for n in 0..4 {
        let outcome = instance
            .do_step(f64::from(n) * 0.1, 0.1)
            .expect("fmi2DoStep");
        assert_eq!(outcome, StepOutcome::Complete);
    }
    let error = instance
        .do_step(0.4, 0.1)
        .expect_err("the fifth step exceeds x_max");
    assert_eq!(error.status(), Some(Status::Error));
    let message = error.to_string();
    assert!(message.contains("fmi2DoStep"), "{message}");
    assert!(message.contains("the state x exceeds x_max"), "{message}");
}

#[test]
fn a_guid_mismatch_fails_instantiate_with_the_fmus_message() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let bad = dir.path().join("WrongGuid.fmu");
    rewrite_model_description(dahlquist_fmu(), &bad, |xml| {
        xml.replace(
            "{5a1f3c2e-0d4b-4e8a-9c61-d2a7b3e40001}",
            "{00000000-0000-0000-0000-000000000000}",
        )
    });
    let fmu = open(&bad);
    let error = Instance::new(&fmu, &InstanceOptions::default())
        .expect_err("the binary refuses another GUID");
    assert!(
        matches!(error, InstanceError::Instantiate { .. }),
        "{error:?}"
    );
    let message = error.to_string();
    assert!(message.contains("GUID does not match"), "{message}");
}

/// Copies the FMU at FROM to TO with its modelDescription.xml passed through EDIT.
fn rewrite_model_description(from: &Path, to: &Path, edit: impl Fn(&str) -> String) {
    let mut source = zip::ZipArchive::new(std::fs::File::open(from).expect("open the FMU"))
        .expect("the FMU is a zip");
    let mut target = zip::ZipWriter::new(std::fs::File::create(to).expect("create the copy"));
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    for i in 0..source.len() {
        let mut entry = source.by_index(i).expect("an entry");
        let name = entry.name().to_string();
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).expect("read the entry");
        if name == "modelDescription.xml" {
            let xml = String::from_utf8(bytes).expect("UTF-8 XML");
            bytes = edit(&xml).into_bytes();
        }
        target.start_file(name, options).expect("start an entry");
        target.write_all(&bytes).expect("write the entry");
    }
    target.finish().expect("finish the zip");
}
