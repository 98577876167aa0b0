//! The data files the physics reads: turbofan definitions in `engines/` and component maps
//! in `maps/` of a resources folder. This repository's folder is `resources/` at its root;
//! an FMU carries a copy in its own `resources/` (the packager copies it) and finds it only
//! through the resource location the importer gives, never through a path of the build
//! machine. Library functions therefore take the folder as an argument; [`repository`] is
//! the one place that names this repository's folder, for the command-line tools, tests,
//! benchmarks and examples.

use std::path::{Component, Path, PathBuf};

/// Sub-folder of the turbofan definitions (JSON, [`crate::turbofan::EngineDefinition`]).
pub const ENGINES: &str = "engines";
/// Sub-folder of the component maps (JSON, [`crate::turbofan::map`]).
pub const MAPS: &str = "maps";

/// This repository's resources folder (a path of the machine the crate was built on: for
/// tools and tests run from the checkout, never for an FMU).
pub fn repository() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("resources")
}

/// Why a definition file name was refused.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum DefinitionFileError {
    /// Not a plain file name: empty, `.`/`..`, a path separator or an absolute path.
    #[error("\"{name}\" is not a plain file name")]
    NotAFileName { name: String },
    /// No such file in the folder.
    #[error("there is no file \"{name}\" in {folder}")]
    Missing { name: String, folder: String },
    /// The name is a link that leads out of the folder.
    #[error("\"{name}\" leads out of {folder}")]
    OutsideFolder { name: String, folder: String },
}

/// The path of the turbofan definition `file_name` in `resources/engines/`, refused unless
/// the name is a plain file name (no separator, no `..`, not absolute) of a file that is,
/// after following links, inside that folder.
pub fn engine_definition(
    resources: &Path,
    file_name: &str,
) -> Result<PathBuf, DefinitionFileError> {
    let folder = resources.join(ENGINES);
    let shown = || folder.display().to_string();
    let mut components = Path::new(file_name).components();
    let plain = matches!(
        (components.next(), components.next()),
        (Some(Component::Normal(c)), None) if c == file_name
    ) && !file_name.contains(['/', '\\']);
    if !plain {
        return Err(DefinitionFileError::NotAFileName {
            name: file_name.into(),
        });
    }
    let path = folder.join(file_name);
    let missing = || DefinitionFileError::Missing {
        name: file_name.into(),
        folder: shown(),
    };
    let real_folder = folder.canonicalize().map_err(|_| missing())?;
    let real_path = path.canonicalize().map_err(|_| missing())?;
    if !real_path.starts_with(&real_folder) {
        return Err(DefinitionFileError::OutsideFolder {
            name: file_name.into(),
            folder: shown(),
        });
    }
    if !real_path.is_file() {
        return Err(missing());
    }
    Ok(path)
}

/// The file names in `resources/engines/`, sorted (what a definition may be).
pub fn engine_definitions(resources: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(resources.join(ENGINES))
        .into_iter()
        .flatten()
        .flatten()
        .filter(|e| e.path().is_file())
        .filter_map(|e| e.file_name().into_string().ok())
        .collect();
    names.sort();
    names
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_plain_names_of_files_in_the_folder_are_accepted() {
        let resources = repository();
        let found = engine_definition(&resources, "pycycle_mixedflow.json").unwrap();
        assert_eq!(found, resources.join("engines/pycycle_mixedflow.json"));
        for name in [
            "",
            ".",
            "..",
            "../../../../etc/hostname",
            "/etc/hostname",
            "engines/pycycle_mixedflow.json",
            "..\\maps\\AXI5.json",
            "./pycycle_mixedflow.json",
        ] {
            assert!(
                matches!(
                    engine_definition(&resources, name),
                    Err(DefinitionFileError::NotAFileName { .. })
                ),
                "{name:?}"
            );
        }
        assert!(matches!(
            engine_definition(&resources, "no_such_engine.json"),
            Err(DefinitionFileError::Missing { .. })
        ));
        assert!(engine_definitions(&resources).contains(&"pycycle_mixedflow.json".to_string()));
    }

    #[cfg(unix)]
    #[test]
    fn a_link_out_of_the_folder_is_refused() {
        let resources = std::env::temp_dir().join(format!("tbcc-resources-{}", std::process::id()));
        let engines = resources.join(ENGINES);
        std::fs::create_dir_all(&engines).unwrap();
        let outside = resources.join("outside.json");
        std::fs::write(&outside, "{}").unwrap();
        let link = engines.join("link.json");
        let _ = std::fs::remove_file(&link);
        std::os::unix::fs::symlink(&outside, &link).unwrap();
        let result = engine_definition(&resources, "link.json");
        std::fs::remove_dir_all(&resources).unwrap();
        assert!(
            matches!(result, Err(DefinitionFileError::OutsideFolder { .. })),
            "{result:?}"
        );
    }
}
