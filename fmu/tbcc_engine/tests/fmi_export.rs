//! Importer-style tests of the packed TbccEngine FMU: its binary, its interface, every state
//! transition and every error path of the C API, FMU states, threads and memory.

use fmi_export::{FmuModel, ModelDescription};
use fmi_importer::{CallbackFunctions, FmuState, Instance, DISCARD, ERROR, OK, WARNING};
use std::ffi::{c_int, CString};
use std::process::Command;
use tbcc_engine_model::TbccEngine;

/// One TbccEngine FMU loaded for the whole test binary.
fn engine() -> &'static fmi_importer::Fmu {
    fmi_importer::packed::shared("TbccEngine")
}

fn binary() -> std::path::PathBuf {
    engine().dir.join("binaries/linux64/TbccEngine.so")
}

fn tool_output(tool: &str, args: &[&str]) -> String {
    let out = Command::new(tool)
        .args(args)
        .arg(binary())
        .output()
        .unwrap_or_else(|e| panic!("{tool} is needed for this test (binutils): {e}"));
    assert!(out.status.success(), "{tool} failed");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn binary_exports_exactly_the_fmi2_functions() {
    let symbols = tool_output("nm", &["-D", "--defined-only"]);
    let mut exported: Vec<&str> = symbols
        .lines()
        .filter_map(|l| {
            let mut parts = l.split_whitespace();
            let (_, kind, name) = (parts.next()?, parts.next()?, parts.next()?);
            (kind == "T").then_some(name)
        })
        .collect();
    exported.sort();
    let mut expected = fmi_importer::FUNCTION_NAMES.to_vec();
    expected.sort();
    assert_eq!(exported, expected);
}

#[test]
fn binary_needs_no_glibc_newer_than_2_17() {
    let dynamic = tool_output("objdump", &["-T"]);
    let newest = dynamic
        .split(|c: char| c.is_whitespace() || c == '(' || c == ')')
        .filter_map(|w| w.strip_prefix("GLIBC_"))
        .filter_map(|v| {
            let mut it = v.split('.').map(|x| x.parse::<u32>().ok());
            Some((it.next()??, it.next().flatten().unwrap_or(0)))
        })
        .max()
        .expect("the binary links glibc");
    assert!(newest <= (2, 17), "needs GLIBC_{}.{}", newest.0, newest.1);
}

#[test]
fn binary_is_never_unloaded() {
    // -z nodelete: see rust-lang/rust issue 91979 (unloading with live threads crashes).
    let dynamic = tool_output("readelf", &["-d"]);
    assert!(dynamic.contains("NODELETE"), "{dynamic}");
}

#[test]
fn binary_holds_no_path_of_the_repository_resources() {
    // The FMU finds its data through the importer's resource location only.
    let bytes = std::fs::read(binary()).unwrap();
    let repository = tbcc::resources::repository();
    let path = repository.to_str().unwrap().as_bytes();
    assert!(
        !bytes.windows(path.len()).any(|w| w == path),
        "the binary contains {}",
        repository.display()
    );
}

#[test]
fn platform_and_version() {
    let fmu = engine();
    assert_eq!(fmu.types_platform(), "default");
    assert_eq!(fmu.version(), "2.0");
}

#[test]
fn committed_and_packed_model_descriptions_are_current() {
    let fresh = ModelDescription::new(TbccEngine::info()).unwrap().xml;
    let committed = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../modelDescription/TbccEngine.xml"),
    )
    .unwrap();
    assert!(
        committed == fresh,
        "modelDescription/TbccEngine.xml is stale: run `cargo run --release -p fmu` and commit it"
    );
    let packed = std::fs::read_to_string(engine().dir.join("modelDescription.xml")).unwrap();
    assert!(packed == fresh, "the packed FMU is stale: rebuild it");
}

#[test]
fn instantiate_refuses_wrong_guid_type_and_name_with_a_message() {
    let fmu = engine();
    let uri = fmu.resource_uri();
    let err = fmu
        .instantiate_with("x", "{wrong}", &uri, true)
        .err()
        .unwrap();
    assert!(err.0.contains("GUID {wrong} does not match"), "{err}");

    let callbacks = CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    let guid = CString::new(fmu.description.guid.clone()).unwrap();
    let name = CString::new("x").unwrap();
    let res = CString::new(uri).unwrap();
    let f = &fmu.functions;
    unsafe {
        // Model exchange is not offered; a null name is refused; both without a logger.
        assert!((f.fmi2Instantiate)(
            name.as_ptr(),
            0,
            guid.as_ptr(),
            res.as_ptr(),
            &callbacks,
            0,
            0
        )
        .is_null());
        assert!((f.fmi2Instantiate)(
            std::ptr::null(),
            1,
            guid.as_ptr(),
            res.as_ptr(),
            &callbacks,
            0,
            0
        )
        .is_null());
        // A NULL logger and a NULL resource location are accepted.
        let c = (f.fmi2Instantiate)(
            name.as_ptr(),
            1,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!((f.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0), OK);
        (f.fmi2FreeInstance)(c);
        // Null instance pointers give fmi2Error, never a crash.
        assert_eq!((f.fmi2DoStep)(std::ptr::null_mut(), 0.0, 1.0, 0), ERROR);
        (f.fmi2FreeInstance)(std::ptr::null_mut());
    }
}

#[test]
fn every_importer_spelling_of_the_resource_location_is_understood() {
    let fmu = engine();
    let path = std::fs::canonicalize(fmu.dir.join("resources")).unwrap();
    let p = path.display().to_string();
    for uri in [
        format!("file://{p}"),
        format!("file:///{p}"),
        format!("file:{p}"),
        format!("file://localhost{p}"),
    ] {
        let instance = fmu
            .instantiate_with("uri", &fmu.description.guid, &uri, true)
            .unwrap();
        assert!(
            !instance
                .messages()
                .iter()
                .any(|m| m.message.contains("ignored")),
            "{uri}: {:?}",
            instance.messages()
        );
    }
}

fn vr(name: &str) -> u32 {
    engine().description.vr(name).unwrap()
}

fn started() -> Instance<'static> {
    let instance = engine().instantiate("test", true).unwrap();
    instance.initialize(0.0, None).unwrap();
    instance
}

#[test]
fn calls_in_a_wrong_state_are_refused_and_change_nothing() {
    let fmu = engine();
    let i = fmu.instantiate("states", true).unwrap();
    let f = i.f();
    let c = i.component;
    let mach = [vr("flight.Mach")];
    let refused = |status: c_int, what: &str| {
        assert_eq!(status, ERROR, "{what} should be refused");
        assert!(
            i.last_message().contains("may not be called in state"),
            "{what}: {}",
            i.last_message()
        );
    };
    unsafe {
        // Instantiated
        refused(i.do_step(0.0, 0.1), "DoStep before initialization");
        refused(
            i.exit_initialization_mode(),
            "ExitInitializationMode before entering",
        );
        refused(i.terminate(), "Terminate before initialization");
        refused(
            i.get_real(&mach).unwrap_err().0,
            "GetReal before initialization",
        );
        refused((f.fmi2CancelStep)(c), "CancelStep");
        assert_eq!(i.setup_experiment(0.0, Some(10.0)), OK);
        assert_eq!(i.enter_initialization_mode(), OK);
        // InitializationMode
        refused(
            i.setup_experiment(0.0, None),
            "SetupExperiment in initialization",
        );
        refused(
            i.enter_initialization_mode(),
            "EnterInitializationMode twice",
        );
        refused(i.do_step(0.0, 0.1), "DoStep in initialization");
        assert!(
            i.get_real(&mach).is_ok(),
            "outputs are readable in initialization mode"
        );
        assert_eq!(i.exit_initialization_mode(), OK);
        // StepComplete
        refused(i.exit_initialization_mode(), "ExitInitializationMode twice");
        refused(
            i.setup_experiment(0.0, None),
            "SetupExperiment after initialization",
        );
        assert_eq!(i.do_step(0.0, 0.5), OK);
        assert_eq!(i.terminate(), OK);
        // Terminated
        refused(i.do_step(0.5, 0.5), "DoStep after Terminate");
        refused(i.terminate(), "Terminate twice");
        refused(i.set_real(&mach, &[1.0]), "SetReal after Terminate");
        assert!(
            i.get_real(&mach).is_ok(),
            "values stay readable after Terminate"
        );
        // Reset returns to Instantiated with start values.
        assert_eq!(i.reset(), OK);
        refused(i.do_step(0.0, 0.1), "DoStep after Reset");
        assert_eq!(i.set_real(&mach, &[2.0]), OK);
        i.initialize(0.0, None).unwrap();
        assert_eq!(i.do_step(0.0, 0.1), OK);
    }
}

#[test]
fn reset_restores_start_values() {
    let i = started();
    let vrs = [vr("flight.Mach"), vr("freestream.Tt")];
    let before = i.get_real(&vrs).unwrap();
    assert_eq!(i.set_real(&vrs[..1], &[3.0]), OK);
    // A jump from Mach 0 to 3 may warn (the engine reports what it could not solve).
    assert!(i.do_step(0.0, 0.1) <= WARNING, "{}", i.last_message());
    assert_ne!(i.get_real(&vrs).unwrap(), before);
    assert_eq!(i.reset(), OK);
    i.initialize(0.0, None).unwrap();
    assert_eq!(i.get_real(&vrs).unwrap(), before);
}

#[test]
fn bad_arguments_give_an_error_that_names_the_problem_and_leave_the_instance_usable() {
    let i = started();
    let f = i.f();
    let c = i.component;
    let mach = vr("flight.Mach");
    let temperature = vr("ambient.T");
    let expect = |status: c_int, needle: &str| {
        assert_eq!(status, ERROR, "expected an error mentioning {needle}");
        assert!(
            i.last_message().contains(needle),
            "'{}' lacks '{needle}'",
            i.last_message()
        );
    };
    unsafe {
        let mut x = [0.0f64; 1];
        expect(
            (f.fmi2GetReal)(c, std::ptr::null(), 1, x.as_mut_ptr()),
            "vr[] is NULL",
        );
        expect(
            (f.fmi2GetReal)(c, [mach].as_ptr(), 1, std::ptr::null_mut()),
            "value[] is NULL",
        );
        assert_eq!(
            (f.fmi2GetReal)(c, std::ptr::null(), 0, std::ptr::null_mut()),
            OK,
            "null arrays with n = 0 are legal"
        );
        assert_eq!(
            (f.fmi2SetReal)(c, std::ptr::null(), 0, std::ptr::null()),
            OK
        );
    }
    expect(
        i.get_real(&[9999]).unwrap_err().0,
        "value reference 9999 is not a variable of TbccEngine",
    );
    expect(
        i.get_integer(&[mach]).unwrap_err().0,
        "flight.Mach (value reference",
    );
    expect(
        i.set_real(&[temperature], &[300.0]),
        "ambient.T is a Continuous Output variable and cannot be set",
    );
    expect(
        i.set_real(&[mach], &[f64::NAN]),
        "flight.Mach = NaN is outside its valid range [0, 5]",
    );
    expect(
        i.set_real(&[mach], &[f64::INFINITY]),
        "flight.Mach = inf is outside",
    );
    expect(
        i.set_real(&[mach], &[7.5]),
        "flight.Mach = 7.5 is outside its valid range [0, 5]",
    );
    expect(
        i.set_real(&[vr("flight.altitude")], &[-100.0]),
        "flight.altitude = -100 is outside its valid range [0, 30000]",
    );
    // A refused multi-value call sets none of its values.
    expect(
        i.set_real(&[mach, vr("flight.altitude")], &[1.0, 1e9]),
        "flight.altitude = 1e9 is outside",
    );
    assert_eq!(i.get_real(&[mach]).unwrap(), vec![0.0]);
    expect(i.do_step(5.0, 0.1), "is not the instance's time 0");
    expect(i.do_step(0.0, 0.0), "must be a positive finite number");
    expect(i.do_step(0.0, -1.0), "must be a positive finite number");
    expect(i.do_step(0.0, f64::NAN), "must be a positive finite number");
    expect(
        i.set_debug_logging(true, &["logNoSuchThing"]),
        "unknown log category 'logNoSuchThing'",
    );
    // After all of this the instance steps normally.
    assert_eq!(i.set_real(&[mach], &[0.8]), OK);
    assert_eq!(i.do_step(0.0, 0.1), OK);
    assert!(i.get_real(&[vr("freestream.V")]).unwrap()[0] > 200.0);
}

#[test]
fn log_messages_are_never_read_as_printf_formats() {
    let i = started();
    let status = i.set_debug_logging(true, &["%s%s%s%n%n"]);
    assert_eq!(status, ERROR);
    assert!(
        i.last_message().contains("'%s%s%s%n%n'"),
        "{}",
        i.last_message()
    );
}

#[test]
fn unsupported_capabilities_return_an_explained_error() {
    let i = started();
    let f = i.f();
    let vrs = [vr("ambient.T")];
    let mut out = [0.0];
    unsafe {
        assert_eq!(
            (f.fmi2GetDirectionalDerivative)(
                i.component,
                vrs.as_ptr(),
                1,
                vrs.as_ptr(),
                1,
                out.as_ptr(),
                out.as_mut_ptr()
            ),
            ERROR
        );
        assert!(i
            .last_message()
            .contains("providesDirectionalDerivative is false"));
        assert_eq!(
            (f.fmi2SetRealInputDerivatives)(
                i.component,
                vrs.as_ptr(),
                1,
                [1].as_ptr(),
                out.as_ptr()
            ),
            ERROR
        );
        assert_eq!(
            (f.fmi2GetRealOutputDerivatives)(
                i.component,
                vrs.as_ptr(),
                1,
                [1].as_ptr(),
                out.as_mut_ptr()
            ),
            ERROR
        );
    }
}

#[test]
fn status_queries_report_what_a_synchronous_slave_knows() {
    let i = started();
    let f = i.f();
    assert_eq!(i.do_step(0.0, 0.25), OK);
    unsafe {
        let mut t = 0.0;
        assert_eq!((f.fmi2GetRealStatus)(i.component, 2, &mut t), OK);
        assert_eq!(t, 0.25);
        let mut b = 7;
        assert_eq!((f.fmi2GetBooleanStatus)(i.component, 3, &mut b), OK);
        assert_eq!(b, 0);
        let mut s = 7;
        assert_eq!((f.fmi2GetStatus)(i.component, 0, &mut s), OK);
        assert_eq!(s, OK);
        let mut n = 0;
        assert_eq!((f.fmi2GetIntegerStatus)(i.component, 0, &mut n), DISCARD);
        assert_eq!(
            (f.fmi2GetRealStatus)(i.component, 2, std::ptr::null_mut()),
            ERROR
        );
    }
}

/// Drives an instance through a varying flight condition and returns every output, bitwise.
fn flight(i: &Instance, steps: usize, phase: f64) -> Vec<u64> {
    let d = &engine().description;
    let outputs: Vec<u32> = d
        .variables
        .iter()
        .filter(|v| v.causality == "output" && v.type_name == "Real")
        .map(|v| v.value_reference)
        .collect();
    let inputs = [
        vr("flight.Mach"),
        vr("flight.altitude"),
        vr("flight.deltaISA"),
    ];
    let h = 0.01;
    let mut out = Vec::new();
    for k in 0..steps {
        let t = k as f64 * h;
        let mach = 2.5 + 2.4 * (0.37 * t + phase).sin();
        let altitude = 15_000.0 + 14_000.0 * (0.11 * t + 2.0 * phase).cos();
        assert_eq!(
            i.set_real(&inputs, &[mach, altitude, 10.0 * phase.sin()]),
            OK
        );
        assert!(i.do_step(t, h) <= WARNING, "{}", i.last_message());
        out.extend(i.get_real(&outputs).unwrap().into_iter().map(f64::to_bits));
    }
    out
}

#[test]
fn fmu_state_round_trip_is_bit_identical() {
    let i = started();
    flight(&i, 50, 0.3);
    let mut state: FmuState = std::ptr::null_mut();
    assert_eq!(i.get_state(&mut state), OK);
    let t0 = 0.5;
    let run = |i: &Instance| -> Vec<u64> {
        // The flight helper starts at t = 0; continue from t0 instead.
        let d = &engine().description;
        let outputs: Vec<u32> = d
            .variables
            .iter()
            .filter(|v| v.causality == "output" && v.type_name == "Real")
            .map(|v| v.value_reference)
            .collect();
        let mut out = Vec::new();
        for k in 0..40 {
            let t = t0 + k as f64 * 0.01;
            assert_eq!(
                i.set_real(&[vr("flight.Mach")], &[1.0 + 0.05 * k as f64]),
                OK
            );
            assert!(i.do_step(t, 0.01) <= WARNING, "{}", i.last_message());
            out.extend(i.get_real(&outputs).unwrap().into_iter().map(f64::to_bits));
        }
        out
    };
    let first = run(&i);
    assert_eq!(i.set_state(state), OK);
    assert_eq!(
        run(&i),
        first,
        "restoring the state and stepping again gives the same bits"
    );

    let bytes = i.serialize_state(state).unwrap();
    let mut restored: FmuState = std::ptr::null_mut();
    assert_eq!(i.deserialize_state(&bytes, &mut restored), OK);
    assert_eq!(i.set_state(restored), OK);
    assert_eq!(
        run(&i),
        first,
        "a deserialized state restores the same bits"
    );

    // Foreign, truncated or corrupted bytes are refused without harm.
    let mut other: FmuState = std::ptr::null_mut();
    assert_eq!(
        i.deserialize_state(&bytes[..bytes.len() - 1], &mut other),
        ERROR
    );
    let mut corrupted = bytes.clone();
    corrupted[bytes.len() / 2] ^= 0x40;
    assert_eq!(i.deserialize_state(&corrupted, &mut other), ERROR);
    assert!(
        i.last_message().contains("checksum") || i.last_message().contains("decode"),
        "{}",
        i.last_message()
    );
    assert_eq!(i.deserialize_state(b"hello", &mut other), ERROR);
    assert!(other.is_null());

    // A pointer the instance never made, and a freed one, are refused.
    let mut bogus = 0x1234usize as FmuState;
    assert_eq!(i.set_state(bogus), ERROR);
    assert_eq!(i.free_state(&mut bogus), ERROR);
    let stale = state;
    assert_eq!(i.free_state(&mut state), OK);
    assert!(state.is_null());
    assert_eq!(i.set_state(stale), ERROR);
    assert_eq!(i.free_state(&mut restored), OK);
    assert!(
        i.do_step(0.9, 0.01) <= WARNING,
        "the instance is still usable"
    );
}

#[test]
fn thirty_two_instances_on_threads_equal_a_serial_run() {
    let fmu = engine();
    let serial: Vec<Vec<u64>> = (0..32)
        .map(|k| {
            let i = fmu.instantiate(&format!("serial {k}"), false).unwrap();
            i.initialize(0.0, None).unwrap();
            flight(&i, 300, k as f64 * 0.1)
        })
        .collect();
    let parallel: Vec<Vec<u64>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..32)
            .map(|k| {
                scope.spawn(move || {
                    let i = fmu.instantiate(&format!("thread {k}"), false).unwrap();
                    i.initialize(0.0, None).unwrap();
                    flight(&i, 300, k as f64 * 0.1)
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(parallel, serial);
}

#[test]
fn engine_definition_is_confined_to_the_resources_engines_folder() {
    let definition = [vr("engine.definition")];
    for value in [
        "../../../../etc/hostname",
        "/etc/hostname",
        "engines/pycycle_mixedflow.json",
        "../maps/AXI5.json",
        "..",
        "",
        "no_such_engine.json",
    ] {
        let i = engine().instantiate("definition", true).unwrap();
        assert_eq!(i.set_string(&definition, &[value]), OK, "{value:?}");
        assert_eq!(i.setup_experiment(0.0, None), OK);
        assert_eq!(
            i.enter_initialization_mode(),
            ERROR,
            "{value:?} was accepted"
        );
        let message = i.last_message();
        for needle in [
            format!("engine.definition = \"{value}\" is not allowed"),
            "resources/engines/".to_string(),
            "pycycle_mixedflow.json".to_string(),
        ] {
            assert!(message.contains(&needle), "{value:?}: {message}");
        }
    }
    // The plain name of a file in the folder is accepted.
    let i = engine().instantiate("definition", true).unwrap();
    assert_eq!(i.set_string(&definition, &["pycycle_mixedflow.json"]), OK);
    assert_eq!(i.setup_experiment(0.0, None), OK);
    assert_eq!(i.enter_initialization_mode(), OK, "{}", i.last_message());
}

#[test]
fn throttle_meaning_out_of_range_is_refused_and_both_meanings_initialize() {
    let meaning = [vr("control.throttleMeaning")];
    let i = engine().instantiate("meaning", true).unwrap();
    for value in [-1, 2] {
        assert_eq!(i.set_integer(&meaning, &[value]), ERROR, "{value} accepted");
        let message = i.last_message();
        assert!(
            message.contains(&format!(
                "control.throttleMeaning = {value} is outside its valid range [0, 1]"
            )),
            "{message}"
        );
    }
    // The refused values left the default.
    assert_eq!(i.setup_experiment(0.0, None), OK);
    assert_eq!(i.enter_initialization_mode(), OK, "{}", i.last_message());
    assert_eq!(i.get_integer(&meaning).unwrap(), vec![0]);
    for value in [0, 1] {
        let i = engine().instantiate("meaning", true).unwrap();
        assert_eq!(i.set_integer(&meaning, &[value]), OK);
        assert_eq!(i.set_real(&[vr("control.throttle")], &[0.7]), OK);
        assert_eq!(i.setup_experiment(0.0, None), OK);
        assert_eq!(i.enter_initialization_mode(), OK, "{}", i.last_message());
        assert_eq!(i.exit_initialization_mode(), OK, "{}", i.last_message());
        assert_eq!(i.get_integer(&meaning).unwrap(), vec![value]);
        assert_eq!(i.do_step(0.0, 0.1), OK, "{}", i.last_message());
        assert!(i.get_real(&[vr("thrust.installed")]).unwrap()[0].is_finite());
    }
}
