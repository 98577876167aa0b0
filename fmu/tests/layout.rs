//! The crate boundaries of docs/architecture.md hold: the physics crate has no FMI
//! dependency, and the export layer knows no model.

use std::path::Path;

/// The names in the `[dependencies]` table of the manifest at `path` (relative to the
/// repository).
fn dependencies(path: &str) -> Vec<String> {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path);
    let text = std::fs::read_to_string(&manifest).unwrap();
    let mut in_table = false;
    let mut names = Vec::new();
    for line in text.lines().map(str::trim) {
        if line.starts_with('[') {
            in_table = line == "[dependencies]";
        } else if in_table && !line.is_empty() && !line.starts_with('#') {
            if let Some((name, _)) = line.split_once('=') {
                names.push(name.trim().to_string());
            }
        }
    }
    assert!(
        !names.is_empty(),
        "{}: no [dependencies]",
        manifest.display()
    );
    names
}

#[test]
fn the_physics_crate_has_no_fmi_dependency() {
    let physics = dependencies("Cargo.toml");
    for fmi in [
        "fmi-export",
        "fmi-importer",
        "quick-xml",
        "postcard",
        "crc32fast",
    ] {
        assert!(!physics.iter().any(|d| d == fmi), "tbcc depends on {fmi}");
    }
}

#[test]
fn the_export_layer_and_the_importer_know_no_model_and_stay_apart() {
    let models = ["tbcc", "tbcc-engine-model", "hypersonic-vehicle-model"];
    for (manifest, other) in [
        ("fmu/fmi-export/Cargo.toml", "fmi-importer"),
        ("fmu/importer/Cargo.toml", "fmi-export"),
    ] {
        let names = dependencies(manifest);
        for forbidden in models.iter().chain([&other]) {
            assert!(
                !names.iter().any(|d| d == forbidden),
                "{manifest} depends on {forbidden}"
            );
        }
    }
}
