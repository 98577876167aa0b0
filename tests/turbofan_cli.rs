//! The command-line tools `tbcc-turbofan` and `tbcc-installed-table`: a point as JSON
//! (performance and 22 stations, the OD point of pyCycle's case matching the library's
//! solution) and a deck as CSV; bad input is an error message and a failure exit code, not
//! a panic: an unknown or misspelled option and a value outside its range are refused
//! naming the option, `--help` is generated, and `--engine` means the same in every
//! subcommand.

use std::process::Command;

fn tool(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_tbcc-turbofan"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn point_prints_performance_and_every_station() {
    // pyCycle's OD point of its mixed-flow case: 35 000 ft geopotential, M 0.8, T4 3100 R,
    // T_ab 3400 R.
    let out = tool(&[
        "point",
        "--engine",
        "pycycle_mixedflow.json",
        "--mach",
        "0.8",
        "--altitude-m",
        "10668",
        "--tt4",
        "1722.2222222222222",
        "--t-ab",
        "1888.8888888888889",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let stations = json["stations"].as_array().unwrap();
    assert_eq!(stations.len(), 22);
    assert_eq!(stations[0]["station"], "0");
    assert_eq!(stations[21]["station"], "9");
    let fn_n = json["solution"]["performance"]["net_thrust_n"]
        .as_f64()
        .unwrap();
    // pyCycle OD Fn 22794.8 N; the model is within 1.5 % (tests/turbofan_pycycle.rs).
    assert!((fn_n / 22_794.844_590_362_33 - 1.0).abs() < 0.015, "{fn_n}");
}

#[test]
fn deck_writes_one_csv_row_per_grid_point() {
    let out = tool(&[
        "deck",
        "--mach",
        "0,0.8",
        "--altitude-m",
        "0,10000",
        "--throttle",
        "1,0",
        "--geometric",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 1 + 8);
    assert!(lines[0].starts_with("mach,altitude_m,throttle"));
    for line in &lines[1..] {
        // Commas inside the quoted error message of a failed point do not separate.
        let mut quoted = false;
        let separators = line
            .chars()
            .filter(|&c| {
                if c == '"' {
                    quoted = !quoted;
                }
                c == ',' && !quoted
            })
            .count();
        assert_eq!(separators, 10, "{line}");
    }
}

#[test]
fn bad_input_fails_with_a_message() {
    // Refused by the model: the tool's own message.
    let out = tool(&[
        "point",
        "--mach",
        "0.5",
        "--altitude-m",
        "0",
        "--tt4",
        "2900",
    ]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).starts_with("tbcc-turbofan: "));
    // Refused by the parser: each message names the option.
    for (args, option) in [
        (
            &["point", "--mach", "nan", "--altitude-m", "0"][..],
            "--mach",
        ),
        (
            &["point", "--mach", "0.5", "--altitude-m", "99000"],
            "--altitude-m",
        ),
        (
            &[
                "point",
                "--mach",
                "0.5",
                "--altitude-m",
                "0",
                "--throttle",
                "2",
            ],
            "--throttle",
        ),
        (&["point", "--mach"], "--mach"),
        (&["point", "--altitude-m", "0"], "--mach"),
        // Misspelled: was silently ignored (and the default used) before clap.
        (
            &[
                "point",
                "--mach",
                "0.5",
                "--altitude-m",
                "0",
                "--throtle",
                "0.5",
            ],
            "--throtle",
        ),
        (
            &[
                "point",
                "--mach",
                "0.5",
                "--altitude-m",
                "0",
                "--throttle",
                "0.5",
                "--tt4",
                "1500",
            ],
            "--tt4",
        ),
        (
            &[
                "deck",
                "--mach",
                "0,9",
                "--altitude-m",
                "0",
                "--throttle",
                "1",
            ],
            "--mach",
        ),
        (
            &[
                "combined",
                "--mach",
                "2",
                "--altitude-m",
                "1000",
                "--mode",
                "7",
            ],
            "--mode",
        ),
        (
            &[
                "combined",
                "--mach",
                "2",
                "--altitude-m",
                "1000",
                "--transition-mach",
                "4",
            ],
            "--transition-mach",
        ),
        (
            &[
                "combined",
                "--mach",
                "2",
                "--altitude-m",
                "1000",
                "--scale",
                "0",
            ],
            "--scale",
        ),
        (&["pointt", "--mach", "2"], "pointt"),
    ] {
        let out = tool(args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(option), "{args:?}: {stderr}");
    }
}

#[test]
fn help_is_generated_for_every_subcommand() {
    let out = tool(&["--help"]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    for subcommand in ["point", "deck", "combined"] {
        assert!(text.contains(subcommand), "{text}");
        let out = tool(&[subcommand, "--help"]);
        assert!(out.status.success(), "{subcommand}");
        let text = String::from_utf8_lossy(&out.stdout);
        for option in ["--engine <FILE>", "--geometric", "--delta-isa <K>"] {
            assert!(text.contains(option), "{subcommand} --help: {text}");
        }
    }
    // No subcommand: the usage and a failure.
    let out = tool(&[]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("Usage"));
}

#[test]
fn engine_is_a_path_or_a_resource_name_in_every_subcommand() {
    let name = "pycycle_mixedflow.json";
    let path = format!("{}/resources/engines/{name}", env!("CARGO_MANIFEST_DIR"));
    let point = |engine: &str| {
        let out = tool(&[
            "point",
            "--mach",
            "0.8",
            "--altitude-m",
            "10000",
            "--engine",
            engine,
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        json["solution"]["performance"]["net_thrust_n"]
            .as_f64()
            .unwrap()
    };
    assert_eq!(point(name), point(&path));
    let installed = |engine: &str| {
        combined(&[
            "--mach",
            "0.3",
            "--altitude-m",
            "0",
            "--seconds",
            "0",
            "--engine",
            engine,
        ])["outputs"]["installed_thrust"]
            .as_f64()
            .unwrap()
    };
    assert_eq!(installed(name), installed(&path));
    for subcommand in ["point", "combined"] {
        let out = tool(&[
            subcommand,
            "--mach",
            "0.8",
            "--altitude-m",
            "0",
            "--engine",
            "nonesuch.json",
        ]);
        assert!(!out.status.success());
        assert!(
            String::from_utf8_lossy(&out.stderr).contains("nonesuch.json"),
            "{subcommand}"
        );
    }
}

#[test]
fn installed_table_refuses_unknown_options_and_values_out_of_range() {
    let table = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_tbcc-installed-table"))
            .args(args)
            .output()
            .unwrap()
    };
    let out = table(&["--mach", "3,4"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(String::from_utf8_lossy(&out.stdout).lines().count(), 2 + 2);
    for (args, option) in [
        (&["--mach", "3", "--ph", "0.5"][..], "--ph"),
        (&["--phi", "1.5"], "--phi"),
        (&["--q0", "50000", "--altitude", "20000"], "--altitude"),
        (&["--q0", "1e9"], "--q0"),
    ] {
        let out = table(args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(option), "{args:?}: {stderr}");
    }
}

/// Installed outputs of a `combined` run.
fn combined(args: &[&str]) -> serde_json::Value {
    let mut all = vec!["combined", "--geometric"];
    all.extend_from_slice(args);
    let out = tool(&all);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for (name, value) in json["outputs"].as_object().unwrap() {
        if let Some(x) = value.as_f64() {
            assert!(x.is_finite(), "{name} = {x}");
        }
    }
    json
}

#[test]
fn combined_solves_ramjet_and_turbofan_points_in_the_mode_the_logic_selects() {
    // Ramjet cruise, Mach 4 at 21.4 km (50 kPa): the ramjet alone, installed thrust
    // positive and below its net thrust by the installation drags.
    let ramjet = combined(&["--mach", "4", "--altitude-m", "21370", "--mode", "2"]);
    let o = &ramjet["outputs"];
    assert_eq!(o["mode"], 2);
    assert_eq!(o["turbofan_flow"], 0.0);
    let installed = o["installed_thrust"].as_f64().unwrap();
    let net = o["net_thrust"].as_f64().unwrap();
    let drag = o["total_drag"].as_f64().unwrap();
    assert!(installed > 0.0 && (net - drag - installed).abs() < 1e-6 * net);
    assert!(ramjet["warnings"].as_array().unwrap().is_empty());
    // Take-off: the turbofan alone.
    let turbofan = combined(&["--mach", "0.3", "--altitude-m", "0", "--seconds", "1"]);
    assert_eq!(turbofan["outputs"]["mode"], 0);
    assert_eq!(turbofan["outputs"]["ramjet_flow"], 0.0);
    // A point is trimmed to the steady state of the mode the automatic logic selects
    // there: at Mach 2.6 above the transition Mach the ramjet, settled two seconds later ...
    let above = [
        "--mach",
        "2.6",
        "--altitude-m",
        "15870",
        "--afterburner",
        "1",
        "--seconds",
        "2",
    ];
    let o = &combined(&above)["outputs"];
    assert_eq!(o["mode"], 2);
    assert_eq!(o["turbofan_flow"], 0.0);
    assert!(o["ramjet_flow"].as_f64().unwrap() > 0.0);
    // ... and inside the hysteresis band below a transition Mach of 2.65 the turbofan.
    let band = [&above[..], &["--transition-mach", "2.65"]].concat();
    let o = &combined(&band)["outputs"];
    assert_eq!(o["mode"], 0);
    assert!(o["turbofan_flow"].as_f64().unwrap() > 0.0);
    assert_eq!(o["ramjet_flow"], 0.0);
}
