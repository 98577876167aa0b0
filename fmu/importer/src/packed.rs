//! The FMUs `cargo run --release -p fmu` packs into `target/fmu/` (or `$CARGO_TARGET_DIR/fmu/`),
//! unpacked and loaded exactly as an importer loads them: what the integration tests and the
//! benchmarks of every crate of this workspace drive.

use crate::Fmu;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, OnceLock};

/// Where the packager writes the FMUs (respects CARGO_TARGET_DIR).
pub fn fmu_dir() -> PathBuf {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target"));
    target.join("fmu")
}

/// The packed FMU `model`, unpacked into a folder of this process and thread, and loaded.
/// Panics (this is for tests) when it has not been packed.
pub fn load(model: &str) -> Fmu {
    let fmu = fmu_dir().join(format!("{model}.fmu"));
    assert!(
        fmu.exists(),
        "{} is missing: build it first with `cargo run --release -p fmu`",
        fmu.display()
    );
    let dir = std::env::temp_dir().join(format!(
        "tbcc-test-{}-{model}-{}",
        std::process::id(),
        std::thread::current()
            .name()
            .unwrap_or("main")
            .replace("::", "-")
    ));
    let _ = std::fs::remove_dir_all(&dir);
    crate::unpack(&fmu, &dir).expect("unpack");
    Fmu::load(&dir).expect("load the FMU binary")
}

/// The packed FMU `model`, loaded once for the whole process.
pub fn shared(model: &str) -> &'static Fmu {
    static LOADED: OnceLock<Mutex<HashMap<String, &'static Fmu>>> = OnceLock::new();
    let mut loaded = LOADED
        .get_or_init(Default::default)
        .lock()
        .unwrap_or_else(|e| e.into_inner());
    loaded
        .entry(model.to_string())
        .or_insert_with(|| Box::leak(Box::new(load(model))))
}
