//! CLI integration tests of `uam-comfort simulate`: the JSON contract, the rating equal to
//! `rate-signal` on the same samples, and the refusals of bad input naming line or field.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::f64::consts::PI;
use std::path::PathBuf;
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_uam-comfort"))
}

fn temp_file(name: &str, contents: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("uam-comfort-sim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, contents).unwrap();
    path
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// 12 s of a 5 Hz shaker acceleration with a 1-cos bump, sampled at 250 Hz.
fn rig_loads_csv() -> String {
    let mut s = String::from("t,shaker/uz\n");
    for k in 0..3001 {
        let t = k as f64 / 250.0;
        let bump = if (3.0..3.5).contains(&t) {
            2.0 * (1.0 - (2.0 * PI * (t - 3.0) / 0.5).cos())
        } else {
            0.0
        };
        s.push_str(&format!(
            "{t},{}\n",
            0.8 * (2.0 * PI * 5.0 * t).sin() + bump
        ));
    }
    s
}

/// The `rating` of `simulate --json` is exactly (every number, every label) what `rate-signal
/// --json` prints for the seat signals written with `--seat-csv`: both rate the same samples
/// through one record builder and one JSON builder. `time_s` and `outputs` follow the contract.
#[test]
fn rating_equals_rate_signal_on_the_same_samples() {
    let loads = temp_file("rig.csv", &rig_loads_csv());
    let seat =
        std::env::temp_dir().join(format!("uam-comfort-sim-seat-{}.csv", std::process::id()));
    let out = run(&[
        "simulate",
        "assets/scenarios/seat-rig.json",
        "--loads",
        loads.to_str().unwrap(),
        "--output",
        "pilot/seat_pad/uz,pilot/head/uz",
        "--seat-csv",
        seat.to_str().unwrap(),
        "--json",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let sim: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let time = sim["time_s"].as_array().unwrap();
    assert_eq!(time.len(), 3001);
    let outputs = sim["outputs"].as_array().unwrap();
    assert_eq!(outputs.len(), 2);
    assert_eq!(outputs[0]["name"], "pilot/seat_pad/az");
    assert_eq!(outputs[0]["values"].as_array().unwrap().len(), 3001);
    let rs = run(&["rate-signal", seat.to_str().unwrap(), "--json"]);
    assert!(rs.status.success(), "{}", stderr(&rs));
    let rated: serde_json::Value = serde_json::from_slice(&rs.stdout).unwrap();
    assert_eq!(sim["rating"], rated);
    assert!(rated["axes"]["z"]["vdv"].as_f64().unwrap() > 0.0);
    // The seat-pad output and the rated z signal are the same samples.
    let csv = std::fs::read_to_string(&seat).unwrap();
    let z: Vec<f64> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
        .collect();
    let pad: Vec<f64> = outputs[0]["values"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    for (a, b) in z.iter().zip(&pad) {
        assert!(
            (a - b).abs() <= 1e-15 * a.abs().max(1e-300) * 4.0,
            "{a} vs {b}"
        );
    }
}

/// A speed schedule on the paper's UAM runs and reports its seat rating; refusals name the
/// field: negative speed, an unknown rotor, a sample rate below twice the highest line.
#[test]
fn schedule_runs_and_bad_schedules_are_refused() {
    let ok = run(&[
        "simulate",
        "assets/scenarios/paper-uam.json",
        "--schedule",
        "assets/schedules/paper-uam-spin-up.json",
        "--duration",
        "3",
        "--fs",
        "200",
        "--output",
        "pilot/seat_pad/uz",
        "--json",
    ]);
    assert!(ok.status.success(), "{}", stderr(&ok));
    let v: serde_json::Value = serde_json::from_slice(&ok.stdout).unwrap();
    assert_eq!(v["time_s"].as_array().unwrap().len(), 601);
    assert!(v["rating"]["axes"]["z"]["mtvv"].as_f64().is_some());
    let cases = [
        (
            r#"{"rotors": [{"select": "wing_left/engine_inner", "speed_hz": [[0, 5], [1, -2]]}]}"#,
            vec![],
            "rotors[0].speed_hz[1][1]: speed must be finite, >= 0",
        ),
        (
            r#"{"rotors": [{"select": "nope", "speed_hz": [[0, 5]]}]}"#,
            vec![],
            "rotors[0].select: 'nope' names no rotor and no group",
        ),
        (
            r#"{"rotors": [{"select": "wing_left/engine_inner", "speed_hz": [[0, 5], [0, 6]]}]}"#,
            vec![],
            "rotors[0].speed_hz[1][0]: time not strictly increasing",
        ),
        (r#"{"bogus": 1}"#, vec![], "bogus: unknown field"),
        (
            r#"{"duration_s": 1}"#,
            vec!["--fs", "15"],
            "--fs: 15 Hz is below twice the highest load line",
        ),
    ];
    for (i, (text, extra, expected)) in cases.iter().enumerate() {
        let path = temp_file(&format!("bad{i}.json"), text);
        let mut args = vec![
            "simulate",
            "assets/scenarios/paper-uam.json",
            "--schedule",
            path.to_str().unwrap(),
        ];
        args.extend(extra.iter());
        let out = run(&args);
        assert_eq!(out.status.code(), Some(2), "{text}");
        let e = stderr(&out);
        assert!(e.contains(expected), "{text}: {e}");
    }
}

/// A load record is refused with its line and column: non-monotonic time, a column that names
/// no input, NaN; and a duration beyond the record.
#[test]
fn bad_load_records_are_refused_with_line_and_column() {
    let cases = [
        (
            "t,shaker/uz\n0,1\n0.1,2\n0.1,3\n",
            "line 4, column 1: 0.1 not after the previous 0.1",
        ),
        (
            "t,shaker/ux\n0,1\n0.1,2\n",
            "line 1, column 2: 'shaker/ux' names no input",
        ),
        (
            "t,shaker/uz\n0,1\n0.1,NaN\n",
            "line 3, column 2 ('shaker/uz'): not finite",
        ),
    ];
    for (i, (text, expected)) in cases.iter().enumerate() {
        let path = temp_file(&format!("bad{i}.csv"), text);
        let out = run(&[
            "simulate",
            "assets/scenarios/seat-rig.json",
            "--loads",
            path.to_str().unwrap(),
        ]);
        assert_eq!(out.status.code(), Some(2), "{text}");
        let e = stderr(&out);
        assert!(e.contains(expected), "{text}: {e}");
    }
    let path = temp_file("short.csv", "t,shaker/uz\n0,0\n1,1\n2,0\n");
    let out = run(&[
        "simulate",
        "assets/scenarios/seat-rig.json",
        "--loads",
        path.to_str().unwrap(),
        "--duration",
        "5",
    ]);
    assert!(stderr(&out).contains("--duration: 5 s is longer than the load record"));
}

/// The app's preset events run the same simulation as the CLI: the core's `seat_transient` on
/// the paper's UAM spin-up and gust equals `simulate --schedule` of the same schedule (a_v and
/// every axis's a_w, MTVV, VDV to 1e-14 relative: JSON float parsing only).
#[test]
fn app_events_equal_the_cli_schedule() {
    use uam_comfort::analyses::transient::{PresetEvent, seat_transient};
    let text = std::fs::read_to_string("assets/scenarios/paper-uam.json").unwrap();
    let (spec, asm, _) = uam_comfort::dynamics::diagnostics::load_and_assemble(&text).unwrap();
    for event in [PresetEvent::SpinUp, PresetEvent::Gust] {
        let mut schedule = event.schedule(&spec.operation_or_default());
        schedule.duration_s = Some(3.0);
        let core = seat_transient(&spec, &asm.system, &schedule).unwrap();
        let rating = core.rating.unwrap();
        let path = temp_file(
            &format!("event-{event:?}.json"),
            &serde_json::to_string(&schedule).unwrap(),
        );
        let out = run(&[
            "simulate",
            "assets/scenarios/paper-uam.json",
            "--schedule",
            path.to_str().unwrap(),
            "--output",
            "pilot/seat_pad/uz",
            "--json",
        ]);
        assert!(out.status.success(), "{}", stderr(&out));
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let close = |a: f64, b: &serde_json::Value| {
            let b = b.as_f64().unwrap();
            assert!(
                (a - b).abs() <= 1e-14 * a.abs().max(1e-300),
                "{event:?}: {a} vs {b}"
            );
        };
        close(rating.a_v_m_s2, &v["rating"]["a_v"]);
        for a in &rating.axes {
            let j = &v["rating"]["axes"][a.axis.name()];
            close(a.metrics.a_w, &j["a_w"]);
            close(a.metrics.vdv, &j["vdv"]);
            close(a.metrics.mtvv.unwrap(), &j["mtvv"]);
        }
    }
}

/// `--load-psd`: the printed response r.m.s. and seat a_w are the library's `Σ|H|²S` and
/// `√∫|W|²S df` on the same table and state space (1e-14 relative: JSON float parsing only);
/// a negative PSD is refused with its line and column.
#[test]
fn load_psd_prints_the_library_psd_and_refuses_negative_values() {
    use uam_comfort::analyses::load_csv::LoadRecord;
    use uam_comfort::analyses::random_response::{response_psd, weighted_rms};
    use uam_comfort::dynamics::signals::{resolve_all, resolve_input, resolve_output};
    use uam_comfort::dynamics::state_space::build_state_space;
    use uam_comfort::iso2631::Weighting;
    let freq: Vec<f64> = (1..=400).map(|k| 0.2 * k as f64).collect();
    let psd: Vec<f64> = freq
        .iter()
        .map(|f| 0.01 / (1.0 + (f / 20.0).powi(2)))
        .collect();
    let mut text = String::from("f,shaker/uz\n");
    for (f, s) in freq.iter().zip(&psd) {
        text.push_str(&format!("{f},{s}\n"));
    }
    let path = temp_file("psd.csv", &text);
    let out = run(&[
        "simulate",
        "assets/scenarios/seat-rig.json",
        "--load-psd",
        path.to_str().unwrap(),
        "--json",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let scenario = std::fs::read_to_string("assets/scenarios/seat-rig.json").unwrap();
    let (spec, asm, _) = uam_comfort::dynamics::diagnostics::load_and_assemble(&scenario).unwrap();
    let sys = asm.system;
    let inputs = resolve_all(&sys, "inputs", &spec.inputs, resolve_input).unwrap();
    let outputs = resolve_all(&sys, "outputs", &spec.outputs, resolve_output).unwrap();
    let ss = build_state_space(&sys, &inputs, &outputs).unwrap();
    let r = response_psd(
        &ss,
        &LoadRecord {
            t_s: freq.clone(),
            columns: vec![(0, psd)],
        },
    )
    .unwrap();
    let pad = outputs
        .iter()
        .position(|o| o.signal.name == "pilot/seat_pad/az")
        .unwrap();
    let close = |a: f64, b: f64| assert!((a - b).abs() <= 1e-14 * a.abs(), "{a} vs {b}");
    close(
        weighted_rms(&freq, &r.psd[pad], None),
        v["outputs"][pad]["rms"].as_f64().unwrap(),
    );
    close(
        weighted_rms(&freq, &r.psd[pad], Some(Weighting::Wk)),
        v["rating"]["axes"]["z"]["a_w"].as_f64().unwrap(),
    );
    let bad = temp_file("psd-bad.csv", "f,shaker/uz\n1,0.1\n2,-1\n");
    let out = run(&[
        "simulate",
        "assets/scenarios/seat-rig.json",
        "--load-psd",
        bad.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("line 3, column 2 ('shaker/uz'): a PSD cannot be negative"));
}

/// Reads a CSV of numbers with a header (the scipy reference files).
fn read_reference(path: &str) -> Vec<Vec<f64>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect()
}

/// A measured floor acceleration as a base input (`--base-accel`): the 0.5 → 20 Hz chirp of
/// `tests/fixtures/time/lsim-chirp.csv` as a universal-file dataset 58 written by pyuff (12
/// digits) and as a `t,az` CSV drives the seat rig's shaker; the seat, seat-pad and head
/// accelerations equal scipy.signal.lsim of the exported state space with linear input
/// interpolation (an independent first-order hold) at every stored sample to 1e-9 of each
/// output's peak (input rounding 5e-13; the in-library test of the same run measures 2.4e-11).
#[test]
fn base_acceleration_from_a_universal_file_or_csv_matches_lsim() {
    let reference = read_reference("tests/fixtures/time/lsim-chirp.csv");
    let mut csv = String::from("t,az\n");
    for k in 0..2001 {
        let t = k as f64 / 200.0;
        let u = (2.0 * PI * (0.5 * t + 19.5 * t * t / 20.0)).sin();
        csv.push_str(&format!("{t},{u:e}\n"));
    }
    let csv_path = temp_file("floor.csv", &csv);
    for file in [
        "tests/fixtures/time/seat-rig-chirp.unv",
        csv_path.to_str().unwrap(),
    ] {
        let out = run(&[
            "simulate",
            "assets/scenarios/seat-rig.json",
            "--base-accel",
            file,
            "--base-node",
            "shaker",
            "--json",
        ]);
        assert!(out.status.success(), "{file}: {}", stderr(&out));
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["sample_rate_hz"].as_f64().unwrap(), 200.0, "{file}");
        assert_eq!(v["time_s"].as_array().unwrap().len(), 2001);
        let names = ["pilot/seat/az", "pilot/seat_pad/az", "pilot/head/az"];
        let mut worst = 0.0_f64;
        for (o, name) in names.iter().enumerate() {
            let out = v["outputs"]
                .as_array()
                .unwrap()
                .iter()
                .find(|x| x["name"] == *name)
                .unwrap_or_else(|| panic!("{name} in {}", v["outputs"]));
            let y: Vec<f64> = out["values"]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect();
            let peak = reference.iter().map(|r| r[2 + o].abs()).fold(0.0, f64::max);
            for row in &reference {
                let k = (row[0] * 200.0).round() as usize;
                let err = (y[k] - row[2 + o]).abs();
                worst = worst.max(err / peak);
                assert!(err <= 1e-9 * peak, "{file} {name} at {} s: {err:e}", row[0]);
            }
        }
        eprintln!("{file}: worst error {worst:.2e} of the peak");
        assert!(v["rating"]["axes"]["z"]["a_w"].as_f64().unwrap() > 0.0);
    }
}

/// A floor acceleration for a base the scenario does not have, a record with a NaN, and a
/// universal file without a time response are refused naming the base, line or dataset.
#[test]
fn bad_floor_accelerations_are_refused() {
    let rows: String = (0..200)
        .map(|k| format!("{},{}\n", f64::from(k) / 100.0, k % 3))
        .collect();
    let ok = temp_file("floor-ok.csv", &format!("t,az\n{rows}"));
    let out = run(&[
        "simulate",
        "assets/scenarios/seat-rig.json",
        "--base-accel",
        ok.to_str().unwrap(),
        "--base-node",
        "table",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("base 'table': the scenario has no such base (bases: shaker)"),
        "{}",
        stderr(&out)
    );
    let nan = temp_file("floor-nan.csv", &format!("t,az\n0,0\n0.005,NaN\n{rows}"));
    let out = run(&[
        "simulate",
        "assets/scenarios/seat-rig.json",
        "--base-accel",
        nan.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("line 3"), "{}", stderr(&out));
    let out = run(&[
        "simulate",
        "assets/scenarios/seat-rig.json",
        "--base-accel",
        "tests/fixtures/uff/stick.unv",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("stick.unv: dataset 58: no time response"),
        "{}",
        stderr(&out)
    );
}
