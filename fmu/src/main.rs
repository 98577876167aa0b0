//! `cargo run --release -p fmu`: builds every FMU of the project and packs it.
//!
//! For each model it builds the release cdylib with cargo-zigbuild for linux64 against glibc
//! 2.17 (so the binary loads on old distributions) and with cargo and mingw-w64 for win64
//! (x86_64-pc-windows-gnu; the Rust target is added with rustup when missing), writes modelDescription.xml from the model's variable
//! table (and the committed copy under `modelDescription/`), packs
//! `target/fmu/<Model>.fmu` with the binary, resources and documentation, then loads the
//! packed FMU as an importer does and runs its default experiment. Then it packs the SSP
//! system `ssp/TbccMission` with both FMUs into `target/fmu/TbccMission.ssp` and runs the
//! default mission from it ([`fmu::mission`]): CSV and plots in `target/mission/`, the plots
//! also in `docs/img/`. `-- --no-run` only builds and packs; `-- --mission-only` only runs
//! the mission from the packed SSP, and `--no-plots` leaves the plots out; with
//! `--mission-only`, `--set component.variable=value` overrides a parameter of the mission
//! and `--out DIR` puts its results elsewhere (`--help` lists the options).
//!
//! Missing build tools are installed on first use into `target/tools/`: cargo-zigbuild from
//! crates.io and zig from the `ziglang` package on PyPI.

use fmi_export::{documentation, FmuModel, ModelDescription};
use fmi_importer::{Fmu, OK, WARNING};
use fmu::readme;
use std::path::{Path, PathBuf};
use std::process::Command;

/// One exported model: its name, the cdylib crate that exports it and its resources.
struct Export {
    description: ModelDescription,
    package: &'static str,
    /// The cdylib's name: `lib<name>.so` on Linux, `<name>.dll` on Windows.
    library: &'static str,
    /// The folder (relative to the repository) copied into the FMU's `resources/`.
    resources: Option<&'static str>,
    overview: &'static str,
}

fn exports() -> Result<Vec<Export>, String> {
    Ok(vec![
        Export {
            description: ModelDescription::new(tbcc_engine_model::TbccEngine::info())
                .map_err(|e| e.to_string())?,
            package: "tbcc-engine-fmu",
            library: "tbcc_engine",
            // The physics crate's engine definitions and maps (tbcc::resources).
            resources: Some("resources"),
            overview:
                "<p>The engine a vehicle trajectory simulation couples to: it takes the flight \
                   condition (Mach, altitude, temperature offset) and the power setting every \
                   communication step and returns installed thrust, airflow, fuel flow and the \
                   engine state. See the project README and docs/ for the model, its stations, \
                   equations and valid ranges.</p>",
        },
        Export {
            description: ModelDescription::new(hypersonic_vehicle_model::HypersonicVehicle::info())
                .map_err(|e| e.to_string())?,
            package: "hypersonic-vehicle-fmu",
            library: "hypersonic_vehicle",
            resources: None,
            overview:
                "<p>The vehicle the TBCC engine flies in: a point mass in the vertical plane \
                   with the NASA winged-cone aerodynamics and its own guidance (take-off roll, \
                   climb-out, constant-dynamic-pressure climb, speed hold). It takes the \
                   installed thrust and fuel flow of one engine and returns flight.Mach, \
                   flight.altitude and control.throttle under the engine's own input names. \
                   See docs/vehicle.md in the project for the equations, data and ranges.</p>",
        },
    ])
}

/// A platform the FMUs carry a binary for.
struct Platform {
    /// The Rust target triple.
    target: &'static str,
    /// What cargo-zigbuild is given (the triple with the glibc version), or None for a plain
    /// cargo build with the target's default linker.
    zig_target: Option<&'static str>,
    /// The linker a plain cargo build needs, and the Debian package that has it.
    linker: Option<(&'static str, &'static str)>,
    /// The FMI 2.0 folder under `binaries/` and the binary's extension.
    folder: &'static str,
    extension: &'static str,
}

/// linux64 linked against glibc 2.17 (what manylinux2014 and CentOS 7 have), and win64
/// (x86_64-pc-windows-gnu: it needs only the system DLLs of Windows). The win64 DLL is linked
/// by mingw-w64's GNU ld, Rust's default for that target, which exports exactly what rustc
/// lists in its .def file; zig's lld drops that file and then exports every symbol.
const PLATFORMS: [Platform; 2] = [
    Platform {
        target: "x86_64-unknown-linux-gnu",
        zig_target: Some("x86_64-unknown-linux-gnu.2.17"),
        linker: None,
        folder: "linux64",
        extension: "so",
    },
    Platform {
        target: "x86_64-pc-windows-gnu",
        zig_target: None,
        linker: Some(("x86_64-w64-mingw32-gcc", "gcc-mingw-w64-x86-64")),
        folder: "win64",
        extension: "dll",
    },
];

impl Platform {
    fn library_file(&self, library: &str) -> String {
        match self.extension {
            "so" => format!("lib{library}.so"),
            extension => format!("{library}.{extension}"),
        }
    }
}

/// Installs the Rust standard library of `target` with rustup when it is missing.
fn rust_target(target: &str) -> Result<(), String> {
    let installed = Command::new("rustup")
        .args(["target", "list", "--installed"])
        .output()
        .map(|o| {
            String::from_utf8_lossy(&o.stdout)
                .lines()
                .any(|l| l == target)
        })
        .unwrap_or(false);
    if installed {
        return Ok(());
    }
    eprintln!("installing the Rust target {target} with rustup (first build only)");
    run(Command::new("rustup").args(["target", "add", target]))
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmu/ has a parent")
        .to_path_buf()
}

fn target_dir(root: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"))
}

fn run(command: &mut Command) -> Result<(), String> {
    let status = command
        .status()
        .map_err(|e| format!("cannot run {command:?}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{command:?} failed with {status}"))
    }
}

fn succeeds(command: &mut Command) -> bool {
    command
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false)
}

/// cargo-zigbuild and zig, installed into `target/tools` when the machine lacks them.
fn build_tools(target: &Path) -> Result<(PathBuf, Option<PathBuf>), String> {
    let tools = target.join("tools");
    let local_zigbuild = tools.join("bin/cargo-zigbuild");
    let zigbuild = if local_zigbuild.exists() {
        local_zigbuild
    } else if succeeds(Command::new("cargo-zigbuild").arg("--version")) {
        PathBuf::from("cargo-zigbuild")
    } else {
        eprintln!(
            "installing cargo-zigbuild into {} (first build only)",
            tools.display()
        );
        run(Command::new("cargo")
            .args(["install", "--locked", "--quiet", "cargo-zigbuild", "--root"])
            .arg(&tools))?;
        local_zigbuild
    };
    if succeeds(Command::new("zig").arg("version")) {
        return Ok((zigbuild, None));
    }
    let python = tools.join("venv/bin/python");
    if !succeeds(Command::new(&python).args(["-m", "ziglang", "version"])) {
        eprintln!(
            "installing zig (PyPI package ziglang) into {} (first build only)",
            tools.display()
        );
        run(Command::new("python3")
            .args(["-m", "venv"])
            .arg(tools.join("venv")))?;
        run(Command::new(&python).args([
            "-m",
            "pip",
            "install",
            "--quiet",
            "--disable-pip-version-check",
            "ziglang",
        ]))?;
    }
    Ok((zigbuild, Some(python)))
}

fn build_library(
    root: &Path,
    target: &Path,
    export: &Export,
    platform: &Platform,
) -> Result<PathBuf, String> {
    rust_target(platform.target)?;
    let mut command = match platform.zig_target {
        Some(zig_target) => {
            let (zigbuild, python) = build_tools(target)?;
            let mut command = Command::new(zigbuild);
            command.args(["zigbuild", "--target", zig_target]);
            if let Some(python) = python {
                command.env("CARGO_ZIGBUILD_PYTHON_PATH", python);
            }
            command
        }
        None => {
            if let Some((linker, package)) = platform.linker {
                if !succeeds(Command::new(linker).arg("--version")) {
                    return Err(format!(
                        "the {} binary needs the linker {linker}: on Debian, apt-get install \
                         --no-install-recommends {package}",
                        platform.folder
                    ));
                }
            }
            let mut command = Command::new("cargo");
            command.args(["build", "--target", platform.target]);
            command
        }
    };
    command
        .current_dir(root)
        .args(["--release", "--quiet", "-p", export.package]);
    run(&mut command)?;
    Ok(target
        .join(platform.target)
        .join("release")
        .join(platform.library_file(export.library)))
}

fn add_file(
    zip: &mut zip::ZipWriter<std::fs::File>,
    name: &str,
    bytes: &[u8],
) -> Result<(), String> {
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    zip.start_file(name, options)
        .map_err(|e| format!("{name}: {e}"))?;
    std::io::Write::write_all(zip, bytes).map_err(|e| format!("{name}: {e}"))
}

/// Every file under `dir`, as paths relative to it with `/` separators, sorted.
fn files_under(dir: &Path) -> Vec<(String, PathBuf)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for entry in entries.flatten() {
            let path = entry.path();
            if path.is_dir() {
                stack.push(path);
            } else if let Ok(rel) = path.strip_prefix(dir) {
                let name = rel
                    .components()
                    .map(|c| c.as_os_str().to_string_lossy())
                    .collect::<Vec<_>>()
                    .join("/");
                out.push((name, path));
            }
        }
    }
    out.sort();
    out
}

fn update_readme(root: &Path, export: &Export) -> Result<(), String> {
    let path = root.join("README.md");
    let readme = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let updated = readme::with_variable_table(&readme, &export.description.info)?;
    if updated != readme {
        std::fs::write(&path, updated).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    Ok(())
}

/// Packs the FMU with one binary per platform, given as (platform, built library).
fn pack(
    root: &Path,
    target: &Path,
    export: &Export,
    libraries: &[(&Platform, PathBuf)],
) -> Result<PathBuf, String> {
    let name = export.description.info.name;
    let xml = &export.description.xml;
    let committed = root.join("modelDescription").join(format!("{name}.xml"));
    std::fs::create_dir_all(committed.parent().unwrap()).map_err(|e| e.to_string())?;
    std::fs::write(&committed, xml).map_err(|e| format!("{}: {e}", committed.display()))?;

    let out_dir = target.join("fmu");
    std::fs::create_dir_all(&out_dir).map_err(|e| e.to_string())?;
    let path = out_dir.join(format!("{name}.fmu"));
    let file = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    add_file(&mut zip, "modelDescription.xml", xml.as_bytes())?;
    for (platform, library) in libraries {
        let binary = std::fs::read(library).map_err(|e| format!("{}: {e}", library.display()))?;
        let entry = format!("binaries/{}/{name}.{}", platform.folder, platform.extension);
        add_file(&mut zip, &entry, &binary)?;
    }
    let page = documentation::html_page(
        &export.description.info,
        &export.description.guid,
        export.overview,
    );
    add_file(&mut zip, "documentation/index.html", page.as_bytes())?;
    let resource_files = export
        .resources
        .map_or_else(Vec::new, |folder| files_under(&root.join(folder)));
    if resource_files.is_empty() {
        // Importers pass a resources URI either way; keep the folder so it exists.
        zip.add_directory("resources/", zip::write::SimpleFileOptions::default())
            .map_err(|e| e.to_string())?;
    }
    for (rel, file) in resource_files {
        let bytes = std::fs::read(&file).map_err(|e| format!("{}: {e}", file.display()))?;
        add_file(&mut zip, &format!("resources/{rel}"), &bytes)?;
    }
    zip.finish()
        .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

/// Loads the packed FMU as an importer does and runs its default experiment, printing the
/// outputs at a few communication points.
fn smoke_run(target: &Path, fmu_path: &Path) -> Result<(), String> {
    let unpacked = target
        .join("fmu")
        .join("unpacked")
        .join(fmu_path.file_stem().unwrap_or_default());
    let _ = std::fs::remove_dir_all(&unpacked);
    fmi_importer::unpack(fmu_path, &unpacked).map_err(|e| e.to_string())?;
    let fmu = Fmu::load(&unpacked).map_err(|e| e.to_string())?;
    let d = &fmu.description;
    let instance = fmu.instantiate("smoke", false).map_err(|e| e.to_string())?;
    instance
        .initialize(d.start_time, Some(d.stop_time))
        .map_err(|e| e.to_string())?;
    let outputs: Vec<_> = d
        .variables
        .iter()
        .filter(|v| v.causality == "output" && v.type_name == "Real")
        .collect();
    let vrs: Vec<u32> = outputs.iter().map(|v| v.value_reference).collect();
    let steps = ((d.stop_time - d.start_time) / d.step_size).round() as usize;
    let report_every = (steps / 4).max(1);
    println!(
        "{} default experiment: {} s to {} s, step {} s",
        d.model_name, d.start_time, d.stop_time, d.step_size
    );
    let print_row = |t: f64, values: &[f64]| {
        let cells: Vec<String> = values.iter().map(|v| format!("{v:>14.6}")).collect();
        println!("{t:>8.3} {}", cells.join(" "));
    };
    let headers: Vec<String> = outputs.iter().map(|v| format!("{:>14}", v.name)).collect();
    println!("{:>8} {}", "time [s]", headers.join(" "));
    let read = |t: f64| {
        instance
            .get_real(&vrs)
            .map_err(|(s, m)| format!("fmi2GetReal at t = {t}: status {s}: {m}"))
    };
    print_row(d.start_time, &read(d.start_time)?);
    for k in 0..steps {
        let t = d.start_time + k as f64 * d.step_size;
        let status = instance.do_step(t, d.step_size);
        if status != OK && status != WARNING {
            return Err(format!(
                "fmi2DoStep at t = {t} returned {status}: {}",
                instance.last_message()
            ));
        }
        if (k + 1) % report_every == 0 || k + 1 == steps {
            let t_end = t + d.step_size;
            print_row(t_end, &read(t_end)?);
        }
    }
    instance.terminate();
    Ok(())
}

/// The command line of the packager.
#[derive(clap::Parser)]
#[command(
    about = "Builds and packs the FMUs and the SSP of the default mission, then runs them",
    long_about = None
)]
struct Args {
    /// Build and pack only: no default experiments, no mission
    #[arg(long, conflicts_with = "mission_only")]
    no_run: bool,
    /// Only run the mission from the packed target/fmu/TbccMission.ssp (no build)
    #[arg(long)]
    mission_only: bool,
    /// Leave the mission's plots out
    #[arg(long)]
    no_plots: bool,
    /// Override a parameter or input of a mission component, e.g.
    /// TbccEngine.transition.Mach=3.0 or HypersonicVehicle.guidance.dynamicPressure=30000 (repeatable)
    #[arg(
        long = "set",
        value_name = "COMPONENT.VARIABLE=VALUE",
        requires = "mission_only"
    )]
    overrides: Vec<fmu::mission::overrides::Override>,
    /// Folder of the mission's CSV, summary.json and plots [default: target/mission]; the
    /// README and docs/img are updated only by the default mission into the default folder
    #[arg(long, value_name = "DIR", requires = "mission_only")]
    out: Option<PathBuf>,
    /// Latest end of the mission [s] instead of the SSP's stopTime (it still ends at the
    /// vehicle's guidance.targetMach)
    #[arg(long, value_name = "S", requires = "mission_only")]
    stop_time: Option<f64>,
}

fn main() {
    let args = <Args as clap::Parser>::parse();
    let skip_run = args.no_run;
    let plots = !args.no_plots;
    let root = workspace_root();
    let target = target_dir(&root);
    if args.mission_only {
        let options = fmu::mission::Options {
            overrides: args.overrides,
            out: args.out,
            plots,
            stop_time: args.stop_time,
        };
        if let Err(message) = fmu::mission::run(&root, &target, &options) {
            eprintln!("fmu: {message}");
            std::process::exit(1);
        }
        return;
    }
    let result = exports().and_then(|exports| {
        for export in &exports {
            let libraries = PLATFORMS
                .iter()
                .map(|p| Ok((p, build_library(&root, &target, export, p)?)))
                .collect::<Result<Vec<_>, String>>()?;
            let fmu = pack(&root, &target, export, &libraries)?;
            update_readme(&root, export)?;
            println!("wrote {}", fmu.display());
            if !skip_run {
                smoke_run(&target, &fmu)?;
            }
        }
        let ssp = fmu::mission::pack(&root, &target)?;
        println!("wrote {}", ssp.display());
        if !skip_run {
            fmu::mission::run_default(&root, &target, plots)?;
        }
        Ok(())
    });
    if let Err(message) = result {
        eprintln!("fmu: {message}");
        std::process::exit(1);
    }
}
