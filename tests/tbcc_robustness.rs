//! Robustness of the TbccEngine FMU in its declared envelope, through the C API of the
//! packed FMU: 10^4 random input points and 100 random input histories (steps, ramps,
//! reversals, step sizes 1e-4 s to 1 s). Every fmi2DoStep returns fmi2OK or fmi2Warning
//! (what the engine could not solve is logged as a warning), every output is finite, and the
//! instance goes on; inputs
//! outside the declared ranges are refused at fmi2SetReal/fmi2SetInteger.

mod support;

use fmi_importer::{Instance, Vr, ERROR, OK, WARNING};

/// A small deterministic generator (SplitMix64), so that a failure can be replayed.
struct Random(u64);

impl Random {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn between(&mut self, low: f64, high: f64) -> f64 {
        low + (high - low) * self.next()
    }

    /// Log-uniform in [low, high].
    fn log_between(&mut self, low: f64, high: f64) -> f64 {
        (low.ln() + (high.ln() - low.ln()) * self.next()).exp()
    }
}

struct Engine<'a> {
    instance: Instance<'a>,
    inputs: [Vr; 5],
    mode: Vr,
    reals: Vec<(String, Vr)>,
    integers: Vec<Vr>,
    booleans: Vec<Vr>,
    time: f64,
}

impl Engine<'_> {
    fn set(&self, values: [f64; 5], mode: i32) {
        assert_eq!(
            self.instance.set_real(&self.inputs, &values),
            OK,
            "{values:?}"
        );
        assert_eq!(self.instance.set_integer(&[self.mode], &[mode]), OK);
    }

    /// One step; returns whether it warned (returned or logged a warning). Panics on
    /// anything but OK or Warning, or on a non-finite output.
    fn step(&mut self, h: f64, context: &str) -> bool {
        self.instance.clear_messages();
        let status = self.instance.do_step(self.time, h);
        assert!(
            status == OK || status == WARNING,
            "{context}: fmi2DoStep returned {status}: {}",
            self.instance.last_message()
        );
        let logged = self.instance.messages().iter().any(|m| m.status == WARNING);
        if status == WARNING {
            assert!(logged, "{context}: a warning without a message");
        }
        self.time += h;
        let vrs: Vec<Vr> = self.reals.iter().map(|(_, vr)| *vr).collect();
        let values = self.instance.get_real(&vrs).expect("fmi2GetReal");
        for ((name, _), value) in self.reals.iter().zip(values) {
            assert!(value.is_finite(), "{context}: {name} = {value}");
        }
        let modes = self
            .instance
            .get_integer(&self.integers)
            .expect("fmi2GetInteger");
        assert!(
            modes.iter().all(|&m| (0..=3).contains(&m)),
            "{context}: {modes:?}"
        );
        self.instance
            .get_boolean(&self.booleans)
            .expect("fmi2GetBoolean");
        status == WARNING || logged
    }
}

fn engine(fmu: &fmi_importer::Fmu) -> Engine<'_> {
    let description = &fmu.description;
    let vr = |name: &str| description.vr(name).expect(name);
    let instance = fmu.instantiate("robustness", true).expect("instantiate");
    instance.initialize(0.0, None).expect("initialize");
    let of = |kind: &str, causality: &str| {
        description
            .variables
            .iter()
            .filter(|v| v.type_name == kind && v.causality == causality)
            .map(|v| (v.name.clone(), v.value_reference))
            .collect::<Vec<_>>()
    };
    Engine {
        instance,
        inputs: [
            vr("flight.Mach"),
            vr("flight.altitude"),
            vr("flight.deltaISA"),
            vr("control.throttle"),
            vr("control.afterburner"),
        ],
        mode: vr("control.mode"),
        reals: of("Real", "output"),
        integers: of("Integer", "output")
            .into_iter()
            .map(|(_, v)| v)
            .collect(),
        booleans: of("Boolean", "output")
            .into_iter()
            .map(|(_, v)| v)
            .collect(),
        time: 0.0,
    }
}

fn random_inputs(random: &mut Random) -> ([f64; 5], i32) {
    (
        [
            random.between(0.0, 5.0),
            random.between(0.0, 30_000.0),
            random.between(-35.0, 35.0),
            random.next(),
            if random.next() < 0.5 {
                0.0
            } else {
                random.next()
            },
        ],
        (random.next() * 3.0) as i32,
    )
}

#[test]
fn ten_thousand_random_points_step_with_ok_or_warning_and_finite_outputs() {
    let fmu = support::engine();
    let mut engine = engine(fmu);
    let mut random = Random(2011);
    let mut warned = 0;
    for k in 0..10_000 {
        let (values, mode) = random_inputs(&mut random);
        engine.set(values, mode);
        let h = random.log_between(1e-4, 1.0);
        if engine.step(h, &format!("point {k}: {values:?}, mode {mode}, step {h}")) {
            warned += 1;
        }
    }
    println!("10000 random points: {warned} steps warned, the rest OK");
}

#[test]
fn a_hundred_random_histories_step_with_ok_or_warning_and_finite_outputs() {
    let fmu = support::engine();
    let mut random = Random(1968);
    let (mut steps, mut warned) = (0, 0);
    for history in 0..100 {
        let mut engine = engine(fmu);
        let (mut from, mut mode) = random_inputs(&mut random);
        for segment in 0..6 {
            let (to, next_mode) = random_inputs(&mut random);
            let kind = (random.next() * 3.0) as u32; // 0 step, 1 ramp, 2 reversal
            let h = random.log_between(1e-4, 1.0);
            let count = 10 + (random.next() * 20.0) as usize;
            for i in 0..count {
                let s = (i + 1) as f64 / count as f64;
                let fraction = match kind {
                    0 => 1.0,
                    1 => s,
                    _ => 1.0 - (2.0 * s - 1.0).abs(),
                };
                let mut values = from;
                for (v, (a, b)) in values.iter_mut().zip(from.iter().zip(to)) {
                    *v = a + fraction * (b - a);
                }
                engine.set(values, if kind == 0 { next_mode } else { mode });
                let context =
                    format!("history {history} segment {segment} step {i}: {values:?}, h {h}");
                warned += usize::from(engine.step(h, &context));
                steps += 1;
            }
            if kind != 2 {
                from = to;
                mode = next_mode;
            }
        }
        assert_eq!(engine.instance.terminate(), OK, "history {history}");
    }
    println!("100 random histories: {steps} steps, {warned} warned, the rest OK");
}

#[test]
fn inputs_outside_their_ranges_are_refused_and_change_nothing() {
    let fmu = support::engine();
    let engine = engine(fmu);
    let description = &fmu.description;
    let vr = |name: &str| description.vr(name).expect(name);
    engine.set([0.8, 1000.0, 0.0, 0.7, 0.0], 0);
    for (name, value) in [
        ("flight.Mach", 5.5),
        ("flight.Mach", -0.1),
        ("flight.altitude", 31_000.0),
        ("control.throttle", 1.2),
        ("control.afterburner", -0.5),
        ("control.throttle", f64::NAN),
    ] {
        assert_eq!(
            engine.instance.set_real(&[vr(name)], &[value]),
            ERROR,
            "{name} = {value}"
        );
        let message = engine.instance.last_message();
        assert!(message.contains(name), "{message}");
    }
    assert_eq!(
        engine.instance.set_integer(&[vr("control.mode")], &[3]),
        ERROR
    );
    let kept = engine
        .instance
        .get_real(&[vr("flight.Mach"), vr("control.throttle")])
        .unwrap();
    assert_eq!(kept, vec![0.8, 0.7]);
}
