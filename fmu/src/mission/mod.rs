//! The default mission, run by `cargo run --release -p fmu`: a fixed-step co-simulation master
//! that loads the FMUs of an SSP system (`target/fmu/TbccMission.ssp`) with the project's
//! importer (libloading, the FMI 2.0 C API) and couples them as libcosim's fixed-step
//! algorithm does, so that the two runs can be compared step for step:
//!
//! * start values and the SSP parameter values are set in the Instantiated state, then
//!   fmi2SetupExperiment and fmi2EnterInitializationMode;
//! * as many exchange passes as there are components (each pass reads every connected output,
//!   then sets every connected input), fmi2ExitInitializationMode and one more pass;
//! * every communication step, all components step from the same time with the inputs of the
//!   last pass (Jacobi), then one exchange pass.
//!
//! The recorded signals are read after each pass at the communication points.

pub mod overrides;
pub mod plot;
pub mod report;
pub mod ssd;

use fmi_importer::{Fmu, Instance, Vr, WARNING};
use ssd::{SystemStructure, Value};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Real,
    Integer,
    Boolean,
}

fn kind_of(type_name: &str) -> Result<Kind, String> {
    match type_name {
        "Real" => Ok(Kind::Real),
        "Integer" | "Enumeration" => Ok(Kind::Integer),
        "Boolean" => Ok(Kind::Boolean),
        other => Err(format!("variables of type {other} cannot be exchanged")),
    }
}

/// The variables a component reads at every pass, one list per type, and their values.
#[derive(Default)]
struct Reads {
    vrs: [Vec<Vr>; 3],
    values: [Vec<f64>; 3],
}

impl Reads {
    /// Position of a variable in the reads of its type, adding it when new.
    fn add(&mut self, kind: Kind, vr: Vr) -> (Kind, usize) {
        let list = &mut self.vrs[kind as usize];
        let at = list.iter().position(|&v| v == vr).unwrap_or_else(|| {
            list.push(vr);
            list.len() - 1
        });
        self.values[kind as usize].resize(list.len(), 0.0);
        (kind, at)
    }

    fn read(&mut self, instance: &Instance, component: &str) -> Result<(), String> {
        let fail = |(s, m): (i32, String)| format!("{component}: reading outputs: status {s}: {m}");
        let [reals, integers, booleans] = &self.vrs;
        if !reals.is_empty() {
            self.values[0] = instance.get_real(reals).map_err(fail)?;
        }
        if !integers.is_empty() {
            let v = instance.get_integer(integers).map_err(fail)?;
            self.values[1] = v.into_iter().map(f64::from).collect();
        }
        if !booleans.is_empty() {
            let v = instance.get_boolean(booleans).map_err(fail)?;
            self.values[2] = v.into_iter().map(|b| f64::from(u8::from(b))).collect();
        }
        Ok(())
    }

    fn get(&self, (kind, at): (Kind, usize)) -> f64 {
        self.values[kind as usize][at]
    }
}

/// One connected input: the component it belongs to, its value reference and type, and where
/// its source's value is read.
struct Link {
    to: usize,
    vr: Vr,
    kind: Kind,
    from: usize,
    source: (Kind, usize),
}

/// The signals recorded at every communication point.
pub struct Record {
    /// `component.variable`
    pub names: Vec<String>,
    pub time: Vec<f64>,
    /// One row per communication point, in the order of `names`.
    pub rows: Vec<Vec<f64>>,
}

impl Record {
    pub fn index(&self, name: &str) -> Result<usize, String> {
        self.names
            .iter()
            .position(|n| n == name)
            .ok_or_else(|| format!("no recorded signal {name}"))
    }

    pub fn column(&self, name: &str) -> Result<Vec<f64>, String> {
        let i = self.index(name)?;
        Ok(self.rows.iter().map(|r| r[i]).collect())
    }
}

fn check(status: i32, instance: &Instance, what: &str) -> Result<(), String> {
    if status <= WARNING {
        Ok(())
    } else {
        Err(format!(
            "{what} returned status {status}: {}",
            instance.last_message()
        ))
    }
}

fn set_value(instance: &Instance, vr: Vr, kind: Kind, x: f64) -> i32 {
    match kind {
        Kind::Real => instance.set_real(&[vr], &[x]),
        Kind::Integer => instance.set_integer(&[vr], &[x as i32]),
        Kind::Boolean => instance.set_boolean(&[vr], &[x != 0.0]),
    }
}

/// What a co-simulation run gives: the record and the wall time from fmi2Instantiate to
/// fmi2Terminate.
pub struct Run {
    pub record: Record,
    pub wall_time: Duration,
}

/// Runs the system of an unpacked SSP folder (`SystemStructure.ssd` and the FMUs it names),
/// recording `signals` (`component.variable`) at every communication point, until the
/// default experiment's stop time or the first communication point whose recorded row
/// `done` accepts. `progress` is called every tenth of the way to the stop time with the
/// time and the record so far.
pub fn simulate(
    ssp_dir: &Path,
    signals: &[&str],
    done: impl FnMut(&[f64]) -> bool,
    progress: impl FnMut(f64, &Record),
) -> Result<Run, String> {
    let system = read_system(ssp_dir)?;
    simulate_system(ssp_dir, &system, signals, done, progress)
}

/// The `SystemStructure.ssd` of an unpacked SSP folder.
pub fn read_system(ssp_dir: &Path) -> Result<SystemStructure, String> {
    let ssd_path = ssp_dir.join("SystemStructure.ssd");
    let xml =
        std::fs::read_to_string(&ssd_path).map_err(|e| format!("{}: {e}", ssd_path.display()))?;
    SystemStructure::parse(&xml)
}

/// [`simulate`] with the system given (its parameter values possibly overridden); the FMUs
/// are those it names under `ssp_dir`.
pub fn simulate_system(
    ssp_dir: &Path,
    system: &SystemStructure,
    signals: &[&str],
    mut done: impl FnMut(&[f64]) -> bool,
    mut progress: impl FnMut(f64, &Record),
) -> Result<Run, String> {
    let unpacked = RunDirectory::new(ssp_dir)?;
    let mut fmus = Vec::new();
    for c in &system.components {
        let dir = unpacked.path.join(&c.name);
        fmi_importer::unpack(&ssp_dir.join(&c.source), &dir).map_err(|e| e.to_string())?;
        fmus.push(Fmu::load(&dir).map_err(|e| format!("{}: {e}", c.name))?);
    }
    let component_index = |name: &str| {
        system
            .components
            .iter()
            .position(|c| c.name == name)
            .ok_or_else(|| format!("no component {name}"))
    };
    let variable = |component: usize, name: &str| {
        let v = fmus[component]
            .description
            .variable(name)
            .map_err(|e| format!("{}: {e}", system.components[component].name))?;
        Ok::<_, String>((v.value_reference, kind_of(&v.type_name)?))
    };

    let mut reads: Vec<Reads> = fmus.iter().map(|_| Reads::default()).collect();
    let mut links = Vec::new();
    for c in &system.connections {
        let from = component_index(&c.from.0)?;
        let to = component_index(&c.to.0)?;
        let (source_vr, source_kind) = variable(from, &c.from.1)?;
        let (vr, kind) = variable(to, &c.to.1)?;
        links.push(Link {
            to,
            vr,
            kind,
            from,
            source: reads[from].add(source_kind, source_vr),
        });
    }
    let mut recorded = Vec::new();
    for name in signals {
        let (component, variable_name) = name
            .split_once('.')
            .ok_or_else(|| format!("signal {name} is not component.variable"))?;
        let c = component_index(component)?;
        let (vr, kind) = variable(c, variable_name)?;
        recorded.push((c, reads[c].add(kind, vr)));
    }

    let start = system.start_time;
    let h = system.step_size;
    let steps = ((system.stop_time - start) / h).round() as usize;
    let mut record = Record {
        names: signals.iter().map(|s| s.to_string()).collect(),
        time: Vec::with_capacity(steps + 1),
        rows: Vec::with_capacity(steps + 1),
    };

    let clock = Instant::now();
    let mut instances = Vec::new();
    for (fmu, c) in fmus.iter().zip(&system.components) {
        instances.push(fmu.instantiate(&c.name, false).map_err(|e| e.to_string())?);
    }
    for ((instance, c), fmu) in instances.iter().zip(&system.components).zip(&fmus) {
        for (name, value) in &c.parameters {
            let v = fmu.description.variable(name).map_err(|e| e.to_string())?;
            let vr = v.value_reference;
            let status = match *value {
                Value::Real(x) => instance.set_real(&[vr], &[x]),
                Value::Integer(i) => instance.set_integer(&[vr], &[i]),
                Value::Boolean(b) => instance.set_boolean(&[vr], &[b]),
            };
            check(status, instance, &format!("{}: setting {name}", c.name))?;
        }
        check(
            instance.setup_experiment(start, Some(system.stop_time)),
            instance,
            "fmi2SetupExperiment",
        )?;
        check(
            instance.enter_initialization_mode(),
            instance,
            "fmi2EnterInitializationMode",
        )?;
    }

    let exchange = |reads: &mut Vec<Reads>| -> Result<(), String> {
        for ((r, instance), c) in reads.iter_mut().zip(&instances).zip(&system.components) {
            r.read(instance, &c.name)?;
        }
        for link in &links {
            let x = reads[link.from].get(link.source);
            let instance = &instances[link.to];
            check(
                set_value(instance, link.vr, link.kind, x),
                instance,
                "setting an input",
            )?;
        }
        Ok(())
    };
    for _ in 0..instances.len() {
        exchange(&mut reads)?;
    }
    for instance in &instances {
        check(
            instance.exit_initialization_mode(),
            instance,
            "fmi2ExitInitializationMode",
        )?;
    }
    exchange(&mut reads)?;
    let row = |reads: &Vec<Reads>| -> Vec<f64> {
        recorded.iter().map(|&(c, at)| reads[c].get(at)).collect()
    };
    record.time.push(start);
    record.rows.push(row(&reads));

    let report_every = (steps / 10).max(1);
    for k in 0..steps {
        let t = start + k as f64 * h;
        for (instance, c) in instances.iter().zip(&system.components) {
            let status = instance.do_step(t, h);
            check(
                status,
                instance,
                &format!("{}: fmi2DoStep at t = {t} s", c.name),
            )?;
        }
        exchange(&mut reads)?;
        record.time.push(start + (k + 1) as f64 * h);
        record.rows.push(row(&reads));
        if (k + 1) % report_every == 0 {
            progress(start + (k + 1) as f64 * h, &record);
        }
        if record.rows.last().is_some_and(|r| done(r)) {
            break;
        }
    }
    for instance in &instances {
        instance.terminate();
    }
    let wall_time = clock.elapsed();
    drop(instances);
    drop(fmus);
    drop(unpacked);
    Ok(Run { record, wall_time })
}

/// The folder one run unpacks its FMUs into, `unpacked/<process>-<run>` under the SSP folder,
/// removed when the run ends: runs on several threads or processes at once (the mission
/// bench's throughput, the studies' workers) must not unpack over each other's loaded binaries.
struct RunDirectory {
    path: PathBuf,
}

impl RunDirectory {
    fn new(ssp_dir: &Path) -> Result<Self, String> {
        static RUNS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let run = RUNS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let path = ssp_dir
            .join("unpacked")
            .join(format!("{}-{run}", std::process::id()));
        let _ = std::fs::remove_dir_all(&path);
        std::fs::create_dir_all(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(Self { path })
    }
}

impl Drop for RunDirectory {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.path);
    }
}

/// The SSP system of the default mission, in the repository and packed.
pub const MISSION: &str = "TbccMission";

/// Packs `ssp/TbccMission/SystemStructure.ssd` with the FMUs it names (taken from
/// `target/fmu/`, where its `resources/X.fmu` are packed) into `target/fmu/TbccMission.ssp`.
pub fn pack(root: &Path, target: &Path) -> Result<PathBuf, String> {
    let ssd_path = root.join("ssp").join(MISSION).join("SystemStructure.ssd");
    let xml =
        std::fs::read_to_string(&ssd_path).map_err(|e| format!("{}: {e}", ssd_path.display()))?;
    let system = SystemStructure::parse(&xml)?;
    let path = target.join("fmu").join(format!("{MISSION}.ssp"));
    let file = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let mut add = |name: &str, bytes: &[u8]| -> Result<(), String> {
        zip.start_file(name, options)
            .map_err(|e| format!("{name}: {e}"))?;
        std::io::Write::write_all(&mut zip, bytes).map_err(|e| format!("{name}: {e}"))
    };
    add("SystemStructure.ssd", xml.as_bytes())?;
    for c in &system.components {
        let fmu_name = Path::new(&c.source)
            .file_name()
            .ok_or_else(|| format!("{}: no FMU file in source {}", c.name, c.source))?;
        let fmu_path = target.join("fmu").join(fmu_name);
        let bytes = std::fs::read(&fmu_path).map_err(|e| format!("{}: {e}", fmu_path.display()))?;
        add(&c.source, &bytes)?;
    }
    zip.finish()
        .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

/// How [`run`] flies the mission and where its results go.
#[derive(Clone, Debug, Default)]
pub struct Options {
    /// Parameter values replacing or adding to the SSP's.
    pub overrides: Vec<overrides::Override>,
    /// Folder of mission.csv, summary.json and the plots; `target/mission` when `None`.
    pub out: Option<PathBuf>,
    /// Write the plots.
    pub plots: bool,
    /// Latest end of the mission [s], instead of the SSP's stopTime (the mission still
    /// ends where the vehicle reaches guidance.targetMach).
    pub stop_time: Option<f64>,
}

/// Runs the default mission from the packed SSP, writes `target/mission/mission.csv`,
/// `target/mission/summary.json` and, unless `plots` is false, the plots (copied to
/// `docs/img/`) and the summary table of the README; prints progress and the summary.
pub fn run_default(root: &Path, target: &Path, plots: bool) -> Result<report::Summary, String> {
    let options = Options {
        plots,
        ..Options::default()
    };
    run(root, target, &options)
}

/// Runs the mission of the packed SSP with `options.overrides`, writes mission.csv,
/// summary.json and (if `options.plots`) the plots into `options.out`. Only the default
/// mission into the default folder also updates the README's summary table and
/// `docs/img/`: a variant or a run elsewhere leaves the repository as it is.
pub fn run(root: &Path, target: &Path, options: &Options) -> Result<report::Summary, String> {
    let out = options
        .out
        .clone()
        .unwrap_or_else(|| target.join("mission"));
    let publish =
        options.out.is_none() && options.overrides.is_empty() && options.stop_time.is_none();
    let ssp_dir = out.join("ssp");
    let _ = std::fs::remove_dir_all(&ssp_dir);
    let ssp = target.join("fmu").join(format!("{MISSION}.ssp"));
    fmi_importer::unpack(&ssp, &ssp_dir).map_err(|e| e.to_string())?;
    let mut system = read_system(&ssp_dir)?;
    overrides::apply(&mut system, &ssp_dir, &options.overrides)?;
    if let Some(stop) = options.stop_time {
        if !(stop.is_finite() && stop > system.start_time) {
            return Err(format!(
                "--stop-time {stop}: not a time after the start time {} s",
                system.start_time
            ));
        }
        system.stop_time = stop;
    }
    let target_mach = report::target_mach(&system)?;
    println!(
        "{MISSION}: the {} from {}, to Mach {target_mach}",
        if options.overrides.is_empty() {
            "default mission".to_string()
        } else {
            let set: Vec<String> = options
                .overrides
                .iter()
                .map(|o| format!("{}.{}={}", o.component, o.variable, o.text))
                .collect();
            format!("mission with {}", set.join(", "))
        },
        ssp.display()
    );
    let mach = report::SIGNALS
        .iter()
        .position(|&s| s == report::MACH)
        .ok_or("the mission records no Mach number")?;
    let reached = |row: &[f64]| row[mach] >= target_mach;
    let run = simulate_system(&ssp_dir, &system, &report::SIGNALS, reached, |t, record| {
        let row = record.rows.last().map(Vec::as_slice).unwrap_or_default();
        let value = |name: &str| record.index(name).map(|i| row[i]).unwrap_or(f64::NAN);
        println!(
            "  t = {t:6.1} s  Mach {:5.2}  h {:6.0} m  mode {}  thrust {:7.1} kN/engine",
            value("HypersonicVehicle.flight.Mach"),
            value("HypersonicVehicle.flight.altitude"),
            value("TbccEngine.mode.current"),
            value("TbccEngine.thrust.installed") / 1000.0
        );
    })?;
    let record = &run.record;
    let steps = record.time.len() - 1;
    println!(
        "  {steps} communication steps of both FMUs through the C API in {:.3} s wall time",
        run.wall_time.as_secs_f64()
    );
    let summary = report::Summary::of(record)?;
    println!("{}", summary.text());
    let step = record.time[1] - record.time[0];
    let every = (CSV_INTERVAL / step).round().max(1.0) as usize;
    let csv = out.join("mission.csv");
    report::write_csv(record, every, &csv)?;
    let json = out.join("summary.json");
    std::fs::write(&json, summary.json()).map_err(|e| format!("{}: {e}", json.display()))?;
    println!("  wrote {} and {}", csv.display(), json.display());
    if !options.plots {
        return Ok(summary);
    }
    let transition = summary.transition_start.map(|(_, start)| {
        (
            start,
            summary.transition_end.map_or(summary.final_time, |e| e.1),
        )
    });
    let pngs = plot::plots(record, transition, &out)?;
    println!("  wrote {} plots into {}", pngs.len(), out.display());
    if !publish {
        return Ok(summary);
    }
    let readme_path = root.join("README.md");
    let readme = std::fs::read_to_string(&readme_path)
        .map_err(|e| format!("{}: {e}", readme_path.display()))?;
    let updated = report::with_readme_table(&readme, &summary)?;
    if updated != readme {
        std::fs::write(&readme_path, updated)
            .map_err(|e| format!("{}: {e}", readme_path.display()))?;
    }
    let docs = root.join("docs").join("img");
    std::fs::create_dir_all(&docs).map_err(|e| format!("{}: {e}", docs.display()))?;
    for png in &pngs {
        let copy = docs.join(png.file_name().unwrap_or_default());
        std::fs::copy(png, &copy).map_err(|e| format!("{}: {e}", copy.display()))?;
    }
    println!("  copied the plots to {}", docs.display());
    Ok(summary)
}

/// Time between the rows of mission.csv [s].
const CSV_INTERVAL: f64 = 0.1;
