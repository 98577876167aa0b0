//! Tests of the generic layer with a small model whose failures can be switched on: the
//! causality rules for parameters, model errors, discards, non-finite outputs and panics,
//! and the ways back from the Error state that the standard allows.

use super::abi;
use super::instance::StateHandle;
use super::*;
use serde::{Deserialize, Serialize};

crate::variable_table! {
    enum TestVar {
        Input => Variable::real("u", "input").input(1.0).range(-10.0, 10.0),
        Gain => Variable::real("k", "fixed parameter").parameter(2.0).range(0.0, 100.0),
        Offset => Variable::real("b", "tunable parameter").tunable_parameter(0.0),
        Failure => Variable::integer("failure", "0 none, 1 error, 2 panic, 3 discard, 4 NaN output").input(0).range(0.0, 4.0),
        Output => Variable::real("y", "output").output().depends_on_inputs(NO_INPUT),
        Label => Variable::string("label", "a string parameter").parameter("x"),
        Flag => Variable::boolean("flag", "a Boolean input").input(false),
    }
}

/// y = k x + b follows from the state and the parameters: it depends on no input.
const NO_INPUT: [TestVar; 0] = [];

/// The longest step the test model takes [s].
const LARGEST_STEP: f64 = 1000.0;

#[derive(Clone, Default, Serialize, Deserialize)]
struct Integrator {
    state: f64,
}

impl FmuModel for Integrator {
    fn info() -> ModelInfo {
        ModelInfo {
            name: "Integrator",
            description: "y = k x + b with dx/dt = u",
            version: "1",
            variables: TestVar::definitions(),
            units: vec![],
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 1.0,
                step_size: 0.1,
            },
        }
    }

    /// The initial state comes from `resources/initial_state.txt` when the FMU ships one,
    /// which is how the tests see that the resource location reaches the model.
    fn instantiate(context: &Context) -> Result<Self, ModelError> {
        let file = context
            .resource_dir
            .as_ref()
            .map(|d| d.join("initial_state.txt"));
        let state = match file.filter(|f| f.exists()) {
            Some(f) => std::fs::read_to_string(&f)
                .ok()
                .and_then(|t| t.trim().parse().ok())
                .ok_or_else(|| ModelError::error(format!("{} holds no number", f.display())))?,
            None => 0.0,
        };
        Ok(Integrator { state })
    }

    fn largest_step(&self, _: &Values) -> Option<f64> {
        Some(LARGEST_STEP)
    }

    fn evaluate(&mut self, _: f64, v: &mut Values, _: &Logger) -> Result<Status, ModelError> {
        let y = v.real(TestVar::Gain) * self.state + v.real(TestVar::Offset);
        v.set_real(TestVar::Output, y);
        Ok(Status::Ok)
    }

    fn do_step(
        &mut self,
        t: f64,
        h: f64,
        v: &mut Values,
        log: &Logger,
    ) -> Result<Status, ModelError> {
        match v.integer(TestVar::Failure) {
            1 => return Err(ModelError::error("the model failed")),
            2 => panic!("the model panicked"),
            3 => return Err(ModelError::discard("the model cannot go on")),
            _ => {}
        }
        self.state += v.real(TestVar::Input) * h;
        self.evaluate(t + h, v, log)?;
        if v.integer(TestVar::Failure) == 4 {
            v.set_real(TestVar::Output, f64::NAN);
        }
        Ok(Status::Ok)
    }
}

fn description() -> &'static ModelDescription {
    static D: std::sync::OnceLock<ModelDescription> = std::sync::OnceLock::new();
    D.get_or_init(|| ModelDescription::new(Integrator::info()).unwrap())
}

fn instance() -> (
    Instance<Integrator>,
    std::sync::Arc<std::sync::Mutex<Vec<Record>>>,
) {
    let (logger, records) = Logger::capture("test");
    (
        Instance::new(description(), logger, Context::default()).unwrap(),
        records,
    )
}

fn last(records: &std::sync::Mutex<Vec<Record>>) -> String {
    records
        .lock()
        .unwrap()
        .last()
        .map(|r| r.message.clone())
        .unwrap_or_default()
}

fn vr(v: TestVar) -> u32 {
    v.value_reference()
}

fn get_y(i: &mut Instance<Integrator>) -> Result<f64, Status> {
    let mut y = [0.0];
    match i.get(
        "get",
        VariableType::Real,
        &[vr(TestVar::Output)],
        &mut y,
        |s| match s {
            Scalar::Real(x) => *x,
            _ => f64::NAN,
        },
    ) {
        s if s <= Status::Warning => Ok(y[0]),
        s => Err(s),
    }
}

fn initialized() -> (
    Instance<Integrator>,
    std::sync::Arc<std::sync::Mutex<Vec<Record>>>,
) {
    let (mut i, r) = instance();
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    (i, r)
}

#[test]
fn parameters_follow_their_variability() {
    let (mut i, records) = instance();
    let set = |i: &mut Instance<Integrator>, v: TestVar, x: f64| {
        i.set("set", VariableType::Real, &[vr(v)], vec![Scalar::Real(x)])
    };
    assert_eq!(
        set(&mut i, TestVar::Gain, 3.0),
        Status::Ok,
        "fixed parameters are set before initialization"
    );
    assert_eq!(
        i.set(
            "set",
            VariableType::String,
            &[vr(TestVar::Label)],
            vec![Scalar::String("y".into())]
        ),
        Status::Ok
    );
    let flag = [vr(TestVar::Flag)];
    assert_eq!(
        i.set(
            "set",
            VariableType::Boolean,
            &flag,
            vec![Scalar::Boolean(true)]
        ),
        Status::Ok
    );
    assert_eq!(
        i.set("set", VariableType::Real, &flag, vec![Scalar::Real(1.0)]),
        Status::Error,
        "a Boolean is not set as Real"
    );
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(
        set(&mut i, TestVar::Gain, 4.0),
        Status::Ok,
        "and in initialization mode"
    );
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(
        set(&mut i, TestVar::Gain, 5.0),
        Status::Error,
        "but not after it"
    );
    assert!(
        last(&records)
            .contains("k is a Fixed Parameter variable and cannot be set in state StepComplete"),
        "{}",
        last(&records)
    );
    assert_eq!(
        set(&mut i, TestVar::Offset, 1.0),
        Status::Ok,
        "tunable parameters change between steps"
    );
    assert_eq!(get_y(&mut i), Ok(1.0), "and the outputs follow at once");
    assert_eq!(set(&mut i, TestVar::Gain, 500.0), Status::Error);
    assert_eq!(
        i.state(),
        State::StepComplete,
        "a refused call changes nothing"
    );
    assert_eq!(i.do_step(0.0, 0.5), Status::Ok);
    assert_eq!(get_y(&mut i), Ok(4.0 * 0.5 + 1.0));
}

#[test]
fn a_model_error_leaves_only_what_the_error_state_allows() {
    let (mut i, records) = initialized();
    assert_eq!(i.do_step(0.0, 0.1), Status::Ok);
    let mut saved: StateHandle<Integrator> = std::ptr::null_mut();
    assert_eq!(i.get_state(&mut saved), Status::Ok);
    assert_eq!(
        i.set(
            "set",
            VariableType::Integer,
            &[vr(TestVar::Failure)],
            vec![Scalar::Integer(1)]
        ),
        Status::Ok
    );
    assert_eq!(i.do_step(0.1, 0.1), Status::Error);
    assert!(last(&records).contains("the model failed"));
    assert_eq!(i.state(), State::Error);
    assert!(i.allow(Function::DoStep, "fmi2DoStep").is_err());
    assert!(i.allow(Function::Terminate, "fmi2Terminate").is_err());
    assert!(i.allow(Function::GetValues, "fmi2GetReal").is_ok());
    // fmi2SetFMUstate brings back the instance as it was, step-complete and usable.
    assert_eq!(i.set_state(saved), Status::Ok);
    assert_eq!(i.state(), State::StepComplete);
    assert_eq!(i.do_step(0.1, 0.1), Status::Ok);
    assert_eq!(i.free_state(&mut saved), Status::Ok);
}

#[test]
fn a_discard_fails_the_step_and_asks_to_terminate() {
    let (mut i, _) = initialized();
    assert_eq!(
        i.set(
            "set",
            VariableType::Integer,
            &[vr(TestVar::Failure)],
            vec![Scalar::Integer(3)]
        ),
        Status::Ok
    );
    assert_eq!(i.do_step(0.0, 0.1), Status::Discard);
    assert_eq!(i.state(), State::StepFailed);
    assert!(i.terminate_requested());
    assert_eq!(i.last_successful_time(), 0.0);
    assert!(i.allow(Function::Terminate, "fmi2Terminate").is_ok());
    assert!(i.allow(Function::DoStep, "fmi2DoStep").is_err());
}

#[test]
fn a_non_finite_output_never_leaves_the_fmu() {
    let (mut i, records) = initialized();
    assert_eq!(
        i.set(
            "set",
            VariableType::Integer,
            &[vr(TestVar::Failure)],
            vec![Scalar::Integer(4)]
        ),
        Status::Ok
    );
    assert_eq!(i.do_step(0.0, 0.1), Status::Error);
    assert!(
        last(&records).contains("the model computed y = NaN"),
        "{}",
        last(&records)
    );
    assert_eq!(
        get_y(&mut i),
        Err(Status::Error),
        "reading it in the Error state is refused too"
    );
    assert_eq!(i.reset(), Status::Ok);
    assert_eq!(i.state(), State::Instantiated);
}

#[test]
fn a_panic_is_caught_at_the_c_boundary_and_reset_recovers() {
    let d = description();
    unsafe {
        let guid = std::ffi::CString::new(d.guid.clone()).unwrap();
        let c = abi::instantiate::<Integrator>(
            d,
            c"p".as_ptr(),
            1,
            guid.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(
            abi::enter_initialization_mode::<Integrator>(c),
            Status::Ok as i32
        );
        assert_eq!(
            abi::exit_initialization_mode::<Integrator>(c),
            Status::Ok as i32
        );
        let failure = [vr(TestVar::Failure)];
        let set = |value: i32| {
            abi::set_values::<Integrator, i32>(
                c,
                "fmi2SetInteger",
                VariableType::Integer,
                failure.as_ptr(),
                1,
                [value].as_ptr(),
                Scalar::Integer,
            )
        };
        assert_eq!(set(2), Status::Ok as i32);
        assert_eq!(
            abi::do_step::<Integrator>(c, 0.0, 0.1),
            Status::Error as i32,
            "the panic became fmi2Error"
        );
        assert_eq!(
            abi::do_step::<Integrator>(c, 0.0, 0.1),
            Status::Error as i32,
            "no stepping in the Error state"
        );
        assert_eq!(abi::reset::<Integrator>(c), Status::Ok as i32);
        assert_eq!(
            abi::enter_initialization_mode::<Integrator>(c),
            Status::Ok as i32
        );
        assert_eq!(
            abi::exit_initialization_mode::<Integrator>(c),
            Status::Ok as i32
        );
        assert_eq!(abi::do_step::<Integrator>(c, 0.0, 0.1), Status::Ok as i32);
        abi::free_instance::<Integrator>(c);
    }
}

#[test]
fn the_xml_follows_the_table() {
    let xml = &description().xml;
    assert!(xml.contains(r#"<ScalarVariable name="k" valueReference="1" description="fixed parameter" causality="parameter" variability="fixed" initial="exact">"#), "{xml}");
    assert!(
        xml.contains(r#"<Real min="0.0" max="100.0" start="2.0"/>"#),
        "{xml}"
    );
    assert!(xml.contains(r#"causality="output" variability="continuous" initial="calculated">"#));
    assert!(
        xml.contains(r#"<Integer min="0" max="4" start="0"/>"#),
        "{xml}"
    );
    assert!(xml.contains(r#"canGetAndSetFMUstate="true""#));
}

#[test]
fn the_model_reads_its_resources_through_the_resource_location() {
    let dir = std::env::temp_dir().join(format!("fmi layer resources {}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("initial_state.txt"), "1.5").unwrap();
    let d = description();
    let guid = std::ffi::CString::new(d.guid.clone()).unwrap();
    // Spaces percent-encoded, as fmpy and libcosim send them.
    let uri = format!("file://{}", dir.display()).replace(' ', "%20");
    let uri = std::ffi::CString::new(uri).unwrap();
    unsafe {
        let c = abi::instantiate::<Integrator>(
            d,
            c"r".as_ptr(),
            1,
            guid.as_ptr(),
            uri.as_ptr(),
            std::ptr::null(),
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(abi::enter_initialization_mode::<Integrator>(c), 0);
        assert_eq!(abi::exit_initialization_mode::<Integrator>(c), 0);
        let mut y = [0.0];
        let vrs = [vr(TestVar::Output)];
        let status = abi::get_values::<Integrator, f64>(
            c,
            "fmi2GetReal",
            VariableType::Real,
            vrs.as_ptr(),
            1,
            y.as_mut_ptr(),
            |s| match s {
                Scalar::Real(x) => *x,
                _ => f64::NAN,
            },
        );
        assert_eq!(status, 0);
        assert_eq!(
            y[0],
            2.0 * 1.5,
            "y = k x with x read from the resources folder"
        );
        abi::free_instance::<Integrator>(c);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn model_structure_lists_the_declared_dependencies() {
    let xml = &description().xml;
    let section = |name: &str| {
        let start = xml.find(&format!("<{name}>")).unwrap();
        let end = xml.find(&format!("</{name}>")).unwrap();
        xml[start..end].to_string()
    };
    // y (index 5) depends on no input between steps, and at initialization on the
    // parameters k, b and label (indices 2, 3 and 6), never on the inputs u and failure.
    assert!(
        section("Outputs").contains(r#"<Unknown index="5" dependencies=""/>"#),
        "{xml}"
    );
    assert!(
        section("InitialUnknowns").contains(r#"<Unknown index="5" dependencies="2 3 6"/>"#),
        "{xml}"
    );
}

#[test]
fn dependencies_on_what_is_not_a_known_are_refused() {
    let mut info = Integrator::info();
    info.variables[vr(TestVar::Output) as usize] = Variable::real("y", "output")
        .output()
        .depends_on([TestVar::Output]);
    let message = info.check().unwrap_err().to_string();
    assert!(
        message.contains("y depends on value reference 4"),
        "{message}"
    );
    let mut info = Integrator::info();
    info.variables[vr(TestVar::Output) as usize] = Variable::real("y", "output")
        .output()
        .depends_on_inputs([TestVar::Gain]);
    let message = info.check().unwrap_err().to_string();
    assert!(message.contains("which is not an input"), "{message}");
}

#[test]
fn inputs_within_round_off_of_their_range_are_clamped_and_others_refused() {
    let (mut i, records) = initialized();
    i.set_debug_logging(true, &["logAll"]);
    let u = [vr(TestVar::Input)];
    let set = |i: &mut Instance<Integrator>, x: f64| {
        i.set("fmi2SetReal", VariableType::Real, &u, vec![Scalar::Real(x)])
    };
    let read = |i: &mut Instance<Integrator>| {
        let mut x = [0.0];
        let status = i.get("fmi2GetReal", VariableType::Real, &u, &mut x, |s| match s {
            Scalar::Real(x) => *x,
            _ => f64::NAN,
        });
        assert_eq!(status, Status::Ok);
        x[0]
    };
    // u is in [-10, 10]: round-off is 1e-6 of the width 20.
    for (x, bound) in [
        (10.0 + 1.0e-5, 10.0),
        (10.0 + 2.0e-5, 10.0),
        (-10.0 - 1.9e-5, -10.0),
        (f64::from(10.0f32 + 1.0e-6), 10.0),
    ] {
        assert_eq!(set(&mut i, x), Status::Ok, "{x} is round-off");
        assert_eq!(read(&mut i), bound, "{x} is clamped to {bound}");
        let message = last(&records);
        assert!(
            message.contains("u = ") && message.contains("by round-off only"),
            "{message}"
        );
    }
    assert_eq!(set(&mut i, 0.5), Status::Ok);
    for x in [
        10.0 + 3.0e-5,
        -10.1,
        1e300,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ] {
        assert_eq!(set(&mut i, x), Status::Error, "{x} is refused");
        assert!(
            last(&records).contains("outside its valid range [-10, 10]"),
            "{}",
            last(&records)
        );
        assert_eq!(read(&mut i), 0.5, "a refused value changes nothing");
    }
}

#[test]
fn a_step_longer_than_the_largest_is_refused_and_the_instance_stays_usable() {
    let (mut i, records) = initialized();
    for step in [1.0e4, 1.0e100, 1.79e308, f64::MAX] {
        assert_eq!(i.do_step(0.0, step), Status::Error, "{step}");
        let message = last(&records);
        assert!(
            message.contains("the largest step") && message.contains("1000 s"),
            "{message}"
        );
        assert_eq!(i.state(), State::StepComplete);
        assert_eq!(i.time(), 0.0);
    }
    assert_eq!(i.do_step(0.0, LARGEST_STEP), Status::Ok);
    assert_eq!(i.time(), LARGEST_STEP);
}
