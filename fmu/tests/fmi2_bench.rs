//! Benchmark (ignored; run by `scripts/bench-fmi`): over the same simulated time, communication
//! steps equal to the internal `dt` — with every output read after each step, as a master
//! does — cost at most 10 % more than one long fmi2DoStep. Measured on the packaged library,
//! default (Wouri) parameters. The clock is this thread's CPU time (other processes on the
//! machine do not count), the best of several rounds.
//! With RAILBRIDGE_BENCH_CHECK=1 it fails above 1.10; otherwise it reports the ratio.

mod fmi2_support;

use fmi2_support::*;
use railbridge_fmu::model::Parameters;

/// CPU time of the calling thread [s], from /proc (clock ticks of 10 ms).
fn thread_cpu_seconds() -> f64 {
    let stat = std::fs::read_to_string("/proc/thread-self/stat").expect("/proc/thread-self/stat");
    // Fields after the command name "(...)": state is field 3, utime 14, stime 15.
    let rest: Vec<&str> = stat[stat.rfind(')').unwrap() + 2..].split(' ').collect();
    let ticks: f64 = rest[11].parse::<f64>().unwrap() + rest[12].parse::<f64>().unwrap();
    ticks / 100.0
}

fn timed(api: &Fmi2, steps: usize, per_step: bool) -> f64 {
    let dt = Parameters::default().dt;
    let s = Slave::new(api);
    s.initialize();
    let start = thread_cpu_seconds();
    if per_step {
        for k in 0..steps {
            assert_eq!(s.step(k as f64 * dt, dt), fmi2OK, "{}", s.log.errors());
            std::hint::black_box(s.outputs());
        }
    } else {
        assert_eq!(s.step(0.0, steps as f64 * dt), fmi2OK, "{}", s.log.errors());
        std::hint::black_box(s.outputs());
    }
    thread_cpu_seconds() - start
}

#[test]
#[ignore = "a measurement: scripts/bench-fmi"]
fn communication_step_equal_to_dt_costs_at_most_ten_percent_more() {
    let dir = tempfile::tempdir().unwrap();
    let api = Fmi2::load(&extract_library(packaged_fmu(), dir.path()));
    let steps = 4000;
    let (mut long, mut short) = (f64::MAX, f64::MAX);
    for _ in 0..5 {
        long = long.min(timed(&api, steps, false));
        short = short.min(timed(&api, steps, true));
    }
    let ratio = short / long;
    println!(
        "{steps} steps of dt, CPU time: {long:.2} s as one doStep, {short:.2} s as {steps} doSteps with all outputs read: ratio {ratio:.3}"
    );
    if std::env::var_os("RAILBRIDGE_BENCH_CHECK").is_some() {
        assert!(
            ratio <= 1.10,
            "communication step = dt costs {ratio:.3} times one long step"
        );
    }
}

/// The same comparison on `model::System` directly: separates the physics' own per-call cost
/// (advance_to, outputs) from the FMI layer's.
#[test]
#[ignore = "a measurement: scripts/bench-fmi"]
fn the_same_split_without_fmi() {
    use railbridge_fmu::model::System;
    let p = Parameters::default();
    let dt = p.dt;
    let steps = 4000;
    let run = |mode: u8| {
        let mut system = System::new(p.clone()).unwrap();
        let start = thread_cpu_seconds();
        match mode {
            0 => system.advance_to(steps as f64 * dt).unwrap(),
            _ => {
                for k in 0..steps {
                    system.advance_to(k as f64 * dt + dt).unwrap();
                    if mode == 2 {
                        std::hint::black_box(system.outputs());
                    }
                }
            }
        }
        thread_cpu_seconds() - start
    };
    let best = |mode| (0..5).map(|_| run(mode)).fold(f64::MAX, f64::min);
    let (long, stepped, with_outputs) = (best(0), best(1), best(2));
    println!(
        "physics alone, CPU time: one advance_to {long:.2} s, {steps} advance_to {stepped:.2} s (ratio {:.3}), \
         with outputs() after each {with_outputs:.2} s (ratio {:.3})",
        stepped / long,
        with_outputs / long
    );
}
