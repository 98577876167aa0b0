#!/usr/bin/env python3
"""Convert the NASA component maps shipped with pyCycle into JSON files for the Rust model.

pyCycle (NASA Glenn, PyPI package ``om-pycycle``) ships its compressor and turbine
performance maps as Python modules under ``pycycle/maps/``.  Their headers say they are
Python versions of NPSS map files (axi-5.map, axi-3_2.map, npc01.map, lpt2269.map and the
maps of the NPSS high-bypass turbofan example, "HBTF").  This script imports those modules
from the installed package and writes one JSON file per map into
``resources/maps/``, read by ``src/turbofan/map/file.rs``.

Each JSON file holds
  * ``source``: package name and version, the module and object, the origin as the
    module's header states it, and the paper describing pyCycle;
  * the grid axes with pyCycle's names: ``alphaMap``, then ``NcMap`` and ``RlineMap``
    (compressors) or ``NpMap`` and ``PRmap`` (turbines);
  * the tables, indexed [alpha][speed][second axis]: ``WcMap``, ``PRmap``, ``effMap``
    (compressors) or ``WpMap``, ``effMap`` (turbines);
  * ``design_point``: the map coordinates pyCycle's map components evaluate in design
    mode (alphaMap from the map's input defaults, NcMap/RlineMap or NpMap/PRmap from
    ``defaults``), and ``published_defaults``: the ``defaults`` dictionary verbatim;
  * ``RlineStall`` (compressors): the R-line pyCycle takes as the stall (surge) line
    for the SMN/SMW margins; pyCycle's maps carry no other surge-line data.
  * ``units``: the units pyCycle attaches to the map quantities.

Install (once; the venv lives outside the repository):
    python3 -m venv /work/venv-pycycle
    /work/venv-pycycle/bin/pip install "numpy<2.4" om-pycycle==4.4.0

Run (from the repository root; re-running overwrites the JSON files with identical content):
    /work/venv-pycycle/bin/python scripts/convert_maps.py [--out DIR]
"""

import argparse
import ast
import importlib
import importlib.metadata
import inspect
import json
import pathlib

import numpy as np

PYCYCLE_PAPER = (
    "E. S. Hendricks and J. S. Gray, 'pyCycle: A Tool for Efficient Optimization of "
    "Gas Turbine Engine Cycles', Aerospace 6(8):87, 2019, doi:10.3390/aerospace6080087"
)

HBTF_NOTE = (
    "the module has no header note; it belongs to pyCycle's HBTF map set, whose other "
    "modules (Fan_map, HPC_map, LPT_map) state 'Python version of HBTF ... map from NPSS'"
)

# (pyCycle module, object name, kind, note used when the module has no header).
# Every map module pyCycle 4.4.0 ships under pycycle/maps/.
MAPS = [
    ("pycycle.maps.axi5", "AXI5", "compressor", None),
    ("pycycle.maps.axi3_2", "AXI3_2", "compressor", None),
    ("pycycle.maps.ncp01", "NCP01", "compressor", None),
    ("pycycle.maps.Fan_map", "FanMap", "compressor", None),
    ("pycycle.maps.LPC_map", "LPCMap", "compressor", HBTF_NOTE),
    ("pycycle.maps.HPC_map", "HPCMap", "compressor", None),
    ("pycycle.maps.HPT_map", "HPTMap", "turbine", HBTF_NOTE),
    ("pycycle.maps.LPT_map", "LPTMap", "turbine", None),
    ("pycycle.maps.hpt1269", "HPT1269", "turbine",
     "the module has no header note; it is named after NPSS's hpt1269.map, the partner "
     "of lpt2269 whose header states 'Python version of lpt2269.map Turbine map from NPSS'"),
    ("pycycle.maps.lpt2269", "LPT2269", "turbine", None),
]

AXES = {
    "compressor": ("NcMap", "RlineMap"),
    "turbine": ("NpMap", "PRmap"),
}
TABLES = {
    "compressor": ("WcMap", "PRmap", "effMap"),
    "turbine": ("WpMap", "effMap"),
}

DEFAULT_OUT = pathlib.Path(__file__).resolve().parent.parent / "resources/maps"


def module_header(module):
    """First bare string statement of the module source (pyCycle puts its origin note there,
    after the imports, so it is not the module's __doc__)."""
    for node in ast.parse(inspect.getsource(module)).body:
        if isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant):
            if isinstance(node.value.value, str):
                return node.value.value.strip()
    return None


def to_json(value, indent=""):
    """Pretty JSON with each innermost list of numbers on one line, so tables stay readable."""
    inner = indent + "  "
    if isinstance(value, dict):
        items = [f"{inner}{json.dumps(k)}: {to_json(v, inner)}" for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + indent + "}"
    if isinstance(value, list) and value and isinstance(value[0], list):
        items = [inner + to_json(v, inner) for v in value]
        return "[\n" + ",\n".join(items) + "\n" + indent + "]"
    return json.dumps(value)


def as_list(array):
    return np.asarray(array, dtype=float).tolist()


def convert(module_name, object_name, kind, missing_header_note, version):
    module = importlib.import_module(module_name)
    data = getattr(module, object_name)
    speed_axis, second_axis = AXES[kind]
    input_defaults = {p["name"]: float(p["default"]) for p in data.param_data}

    header = module_header(module)
    if header is None and missing_header_note is None:
        raise ValueError(f"{module_name} has no header note: add one to MAPS")
    origin = header if header is not None else missing_header_note
    result = {
        "name": object_name,
        "kind": kind,
        "source": {
            "package": "om-pycycle",
            "version": version,
            "module": module_name,
            "object": object_name,
            "origin": origin,
            "reference": PYCYCLE_PAPER,
            "converted_by": "scripts/convert_maps.py",
        },
        "units": {name: unit for name, unit in data.units.items()},
        "design_point": {
            "alphaMap": input_defaults["alphaMap"],
            speed_axis: float(data.defaults[speed_axis]),
            second_axis: float(data.defaults[second_axis]),
        },
        "published_defaults": {k: float(v) for k, v in data.defaults.items()},
        "alphaMap": as_list(data.alphaMap),
        speed_axis: as_list(getattr(data, speed_axis)),
        second_axis: as_list(getattr(data, second_axis)),
    }
    if kind == "compressor":
        result["RlineStall"] = float(data.RlineStall)
    shape = (len(data.alphaMap), len(result[speed_axis]), len(result[second_axis]))
    for table in TABLES[kind]:
        values = np.asarray(getattr(data, table), dtype=float)
        if values.shape != shape:
            raise ValueError(f"{object_name}.{table} has shape {values.shape}, axes give {shape}")
        if not np.all(np.isfinite(values)):
            raise ValueError(f"{object_name}.{table} holds non-finite values")
        result[table] = values.tolist()
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=DEFAULT_OUT,
                        help=f"output directory (default {DEFAULT_OUT})")
    args = parser.parse_args()
    version = importlib.metadata.version("om-pycycle")
    args.out.mkdir(parents=True, exist_ok=True)
    for module_name, object_name, kind, note in MAPS:
        path = args.out / f"{object_name}.json"
        converted = convert(module_name, object_name, kind, note, version)
        path.write_text(to_json(converted) + "\n")
        print(f"wrote {path} ({kind}, pyCycle {version})")


if __name__ == "__main__":
    main()
