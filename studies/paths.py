"""Where the built binaries and FMUs are: $CARGO_TARGET_DIR or <repo>/target, as cargo and
the packager put them."""

import os
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[1]


def target_dir():
    return Path(os.environ.get("CARGO_TARGET_DIR", REPO_ROOT / "target")).resolve()


def binary(name, target=None):
    """A release binary of the workspace; a clear error when it is not built."""
    path = (target or target_dir()) / "release" / name
    if not path.is_file():
        raise FileNotFoundError(
            f"{path} is missing: build it with `cargo run --release -p fmu -- --no-run` "
            f"(and `cargo build --release --bins` for tbcc-turbofan)")
    return path
