//! Issue 2, "Bad input": every bad parameter value makes `System::new` return a typed error
//! that names the parameter and shows its value — never a panic. Covers each class the issue
//! lists: zero / negative / NaN masses and stiffnesses (and the other physical constants),
//! `l_be` not a multiple of `l_re`, `spans` empty or unparsable, `dt` <= 0, `speed` < 0.

use railbridge_fmu::model::{
    BuildError, ParameterError, Parameters, System, TrackModel, VehicleModel, parse_spans,
};

type Mutation = fn(&mut Parameters);

/// (what to break, the parameter the error must name, the value it must show).
fn cases() -> Vec<(Mutation, &'static str, &'static str)> {
    vec![
        // Car masses, inertias, geometry, suspension.
        (|p| p.m_c = 0.0, "m_c", "0"),
        (|p| p.m_c = -4.0e4, "m_c", "-40000"),
        (|p| p.m_b = f64::NAN, "m_b", "NaN"),
        (|p| p.m_w = -1.0, "m_w", "-1"),
        (|p| p.i_c = 0.0, "I_c", "0"),
        (|p| p.i_b = f64::INFINITY, "I_b", "inf"),
        (|p| p.l_c = -6.0, "l_c", "-6"),
        (|p| p.k_p = 0.0, "k_p", "0"),
        (|p| p.k_s = -5.3e5, "k_s", "-530000"),
        (|p| p.c_p = -1.0, "c_p", "-1"),
        (|p| p.c_s = f64::NAN, "c_s", "NaN"),
        // Rail, fasteners, sleepers, ballast.
        (|p| p.m_r = 0.0, "m_r", "0"),
        (|p| p.m_s = -680.0, "m_s", "-680"),
        (|p| p.e_r = f64::NAN, "E_r", "NaN"),
        (|p| p.i_r = 0.0, "I_r", "0"),
        (|p| p.k_rs = 0.0, "k_rs", "0"),
        (|p| p.k_sb = -2.25e8, "k_sb", "-225000000"),
        (|p| p.k_sb_ground = Some(0.0), "k_sb_ground", "0"),
        (|p| p.c_sb_ground = Some(-1.0), "c_sb_ground", "-1"),
        (|p| p.c_rs = -7.5e4, "c_rs", "-75000"),
        (|p| p.l_sp = 0.0, "l_sp", "0"),
        (|p| p.l_re = f64::NAN, "l_re", "NaN"),
        // Deck.
        (|p| p.m_be = 0.0, "m_be", "0"),
        (|p| p.e_b = -40.52e9, "E_b", "-40520000000"),
        (|p| p.i_be = f64::NAN, "I_be", "NaN"),
        (|p| p.xi_b = -0.01, "xi_b", "-0.01"),
        (|p| p.l_be = 0.0, "l_be", "0"),
        // l_be not an integer multiple of l_re (ballasted track).
        (|p| p.l_be = 5.0, "l_be", "5"),
        (|p| p.l_be = 0.3, "l_be", "0.3"),
        // Spans: empty, or a bad length.
        (|p| p.spans = vec![], "spans", "\"\""),
        (|p| p.spans = vec![129.0, -3.0], "spans", "-3"),
        (|p| p.spans = vec![f64::NAN], "spans", "NaN"),
        // Integration and run.
        (|p| p.dt = 0.0, "dt", "0"),
        (|p| p.dt = -1e-3, "dt", "-0.001"),
        (|p| p.dt = f64::NAN, "dt", "NaN"),
        (|p| p.speed = -1.0, "speed", "-1"),
        (|p| p.speed = f64::NAN, "speed", "NaN"),
        (|p| p.approach_length = -1000.0, "approach_length", "-1000"),
        (|p| p.n_vehicles = 0, "n_vehicles", "0"),
        (|p| p.newmark_gamma = 0.3, "newmark_gamma", "0.3"),
        (|p| p.newmark_beta = 0.1, "newmark_beta", "0.1"),
        // The other vehicle models' own parameters.
        (
            |p| {
                p.vehicle_model = VehicleModel::SprungMass;
                p.sm_mass = 0.0;
            },
            "sm_mass",
            "0",
        ),
        (
            |p| {
                p.vehicle_model = VehicleModel::SprungMass;
                p.sm_k = f64::NAN;
            },
            "sm_k",
            "NaN",
        ),
        (
            |p| {
                p.vehicle_model = VehicleModel::MovingForce;
                p.p = f64::NAN;
            },
            "P",
            "NaN",
        ),
        // Direct track: the deck's own checks still apply.
        (
            |p| {
                p.track_model = TrackModel::Direct;
                p.m_be = -1.0;
            },
            "m_be",
            "-1",
        ),
    ]
}

#[test]
fn every_bad_value_is_a_typed_error_naming_the_parameter() {
    for (mutate, name, value) in cases() {
        let mut p = Parameters::default();
        mutate(&mut p);
        let result = std::panic::catch_unwind(|| System::new(p.clone()).map(|_| ()));
        let result = result.unwrap_or_else(|_| panic!("System::new panicked on bad {name}"));
        match result {
            Err(BuildError::Parameter(ParameterError::Invalid {
                name: got,
                value: shown,
                ..
            })) => {
                assert_eq!(got, name, "wrong parameter named for bad {name}");
                assert!(
                    shown.contains(value),
                    "{name}: value shown {shown:?}, want {value:?}"
                );
                let message = BuildError::Parameter(ParameterError::Invalid {
                    name: got,
                    value: shown.clone(),
                    why: "",
                })
                .to_string();
                assert!(
                    message.contains(name) && message.contains(value),
                    "{message}"
                );
            }
            Err(other) => panic!("bad {name}: not a parameter error: {other}"),
            Ok(()) => panic!("bad {name} ({value}) was accepted"),
        }
    }
}

#[test]
fn unparsable_spans_are_a_typed_error() {
    for text in ["", "   ", "129 abc", "129;129", "1e", "--3"] {
        let err = parse_spans(text).unwrap_err();
        let ParameterError::Invalid { name, value, .. } = &err;
        assert_eq!(*name, "spans");
        assert!(value.contains(text.trim()), "{value} / {text}");
        assert!(err.to_string().contains("spans"));
    }
}

#[test]
fn the_defaults_build() {
    assert!(System::new(Parameters::default()).is_ok());
}
