//! A second, independent importer — rust-fmi (the `fmi` crate, FMI 2 only) — loads the packaged
//! FMU, parses its model description, initializes and steps it, and round-trips an FMU state.

mod fmi2_support;

use std::ffi::CString;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::{FmiImport, FmiInstance, FmiStatus};

use fmi2_support::packaged_fmu;

#[test]
fn rust_fmi_loads_initializes_and_steps_the_fmu() {
    let import: Fmi2Import =
        fmi::import::from_path(packaged_fmu()).expect("rust-fmi reads the FMU");
    let md = import.model_description();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.guid, railbridge_fmu::fmi2::model_description::guid());
    let vr = |name: &str| md.model_variable_by_name(name).expect(name).value_reference;
    let (spans, approach, speed) = (vr("spans"), vr("approach_length"), vr("speed"));
    let (front_x, train_speed, deck_w1) = (vr("front_x"), vr("train_speed"), vr("deck_w[1]"));
    assert_eq!(
        md.model_structure.outputs.unknowns.len(),
        railbridge_fmu::fmi2::variables::TABLE.outputs().count()
    );

    let mut cs = import
        .instantiate_cs("rust-fmi", false, false)
        .expect("instantiate");
    cs.set_string(&[spans], &[CString::new("25.8 25.8").unwrap()])
        .expect("set spans");
    cs.set_real(&[approach, speed], &[20.0, 90.0])
        .expect("set reals");
    cs.setup_experiment(None, 0.0, None).expect("setup");
    Common::enter_initialization_mode(&mut cs).expect("enter");
    Common::exit_initialization_mode(&mut cs).expect("exit");

    let h = 0.01;
    let mut t = 0.0;
    for _ in 0..50 {
        cs.do_step(t, h, true).expect("doStep");
        t += h;
    }
    assert_eq!(cs.last_successful_time().expect("last successful time"), t);
    let mut values = [0.0; 3];
    cs.get_real(&[front_x, train_speed, deck_w1], &mut values)
        .expect("get");
    let expected_x = -20.0 + 90.0 / 3.6 * t;
    assert!(
        (values[0] - expected_x).abs() < 1e-9,
        "front_x {} vs {expected_x}",
        values[0]
    );
    assert_eq!(values[1], 90.0);
    assert!(values[2].is_finite());

    // FMU state through rust-fmi's own calls.
    let state = cs.get_fmu_state().expect("get state");
    let bytes = cs.serialize_fmu_state(&state).expect("serialize");
    let mut after = [0.0; 3];
    cs.do_step(t, 0.2, true).expect("step on");
    cs.get_real(&[front_x, train_speed, deck_w1], &mut after)
        .expect("get");
    let copy = cs.deserialize_fmu_state(&bytes).expect("deserialize");
    assert!(cs.set_fmu_state(&copy).ok().is_ok(), "set state");
    cs.do_step(t, 0.2, true).expect("step again");
    let mut again = [0.0; 3];
    cs.get_real(&[front_x, train_speed, deck_w1], &mut again)
        .expect("get");
    assert_eq!(again.map(f64::to_bits), after.map(f64::to_bits));
    FmiInstance::terminate(&mut cs).expect("terminate");
}
