"""The win64 binaries in both FMUs (binaries/win64/<model>.dll, cross-built by
`cargo run -p fmu` for x86_64-pc-windows-gnu):

* each exports exactly the 34 FMI 2.0 functions the linux64 binary exports, and imports only
  DLLs that come with Windows itself (objdump -p);
* loaded under Wine by a small C importer built with mingw-w64 (c/step_fmu.c), it runs the
  model's default experiment to the same outputs as the linux64 binary loaded by the same
  importer built with gcc: every Real output at every tenth of the run within 1e-9 relative
  (plus 1e-9 of the output's largest magnitude, for outputs that pass through zero).

Needs Debian's wine64 and gcc-mingw-w64-x86-64 (scripts/test installs them). Wine 8.0, the
one of Debian 12, lacks bcryptprimitives.dll, a system DLL of Windows since Windows 8 that
the Rust standard library imports; the test then puts a stand-in (c/bcryptprimitives.c)
beside the importer, where Windows looks for a DLL first.
"""

import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import interop
import mission

REL = 1e-9
SOURCES = Path(__file__).resolve().parent / "c"
# DLLs that Windows 8 and later carry (the Win32 API, its API sets and the C runtime of the
# OS), as the Rust standard library of x86_64-pc-windows-gnu links them.
SYSTEM_DLLS = {"kernel32.dll", "ntdll.dll", "msvcrt.dll", "advapi32.dll", "bcrypt.dll",
               "bcryptprimitives.dll", "userenv.dll", "ws2_32.dll"}
SYSTEM_API_SET = re.compile(r"api-ms-win-core-[a-z0-9-]+\.dll")


def tool(*candidates):
    for c in candidates:
        found = shutil.which(c) or (c if os.path.isfile(c) and os.access(c, os.X_OK) else None)
        if found:
            return found
    pytest.fail(f"none of {candidates} is installed (Debian: apt-get install wine64 "
                f"gcc-mingw-w64-x86-64; scripts/test does this)", pytrace=False)


@pytest.fixture(scope="module")
def importers(tmp_path_factory):
    out = tmp_path_factory.mktemp("importer")
    linux, windows = out / "step_fmu", out / "step_fmu.exe"
    source = str(SOURCES / "step_fmu.c")
    subprocess.run([tool("gcc"), "-O1", "-Wall", "-Werror", "-o", str(linux), source, "-ldl"],
                   check=True)
    mingw = tool("x86_64-w64-mingw32-gcc")
    subprocess.run([mingw, "-O1", "-Wall", "-Werror", "-o", str(windows), source], check=True)
    wine_has_it = any(Path("/usr/lib").glob("**/wine/**/bcryptprimitives.dll"))
    if not wine_has_it:
        subprocess.run([mingw, "-Wall", "-Werror", "-shared", "-o",
                        str(out / "bcryptprimitives.dll"), str(SOURCES / "bcryptprimitives.c"),
                        "-ladvapi32"], check=True)
    print(f"Wine {'has' if wine_has_it else 'lacks'} bcryptprimitives.dll")
    return linux, windows


@pytest.fixture(scope="module")
def wine():
    prefix = mission.target_dir() / "wine-prefix"
    prefix.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ, WINEPREFIX=str(prefix), WINEDEBUG="-all", WINEDLLOVERRIDES="mscoree,mshtml=")
    return tool("wine64", "/usr/lib/wine/wine64", "wine"), env


@pytest.fixture(scope="module", params=interop.MODELS)
def packed(request, tmp_path_factory):
    return interop.Packed(request.param, tmp_path_factory.mktemp(request.param))


def dll(packed):
    path = Path(packed.unzipped) / "binaries" / "win64" / f"{packed.model}.dll"
    assert path.is_file(), f"{packed.path} carries no {path.name} in binaries/win64"
    return path


def objdump(path):
    return subprocess.run(["objdump", "-p", str(path)], capture_output=True, text=True,
                          check=True).stdout


def test_dll_exports_exactly_the_fmi2_functions_and_needs_only_system_dlls(packed):
    text = objdump(dll(packed))
    table = text.split("[Ordinal/Name Pointer] Table", 1)
    assert len(table) == 2, "the DLL has no export table"
    exported = sorted(re.findall(r"^\s+\[\s*\d+\]\s+(\S+)$", table[1].split("\n\n", 1)[0], re.M))
    so = Path(packed.unzipped) / "binaries" / "linux64" / f"{packed.model}.so"
    nm = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True,
                        text=True, check=True).stdout
    linux = sorted(parts[2] for parts in (line.split() for line in nm.splitlines())
                   if len(parts) == 3 and parts[1] == "T")
    assert len(linux) == 34 and all(n.startswith("fmi2") for n in linux), linux
    assert exported == linux
    imported = {m.lower() for m in re.findall(r"DLL Name: (\S+)", text)}
    assert imported, "no import table found"
    foreign = {m for m in imported if m not in SYSTEM_DLLS and not SYSTEM_API_SET.fullmatch(m)}
    assert not foreign, f"needs DLLs Windows does not carry: {foreign}"
    print(f"{packed.model}.dll: {len(exported)} exports, imports {sorted(imported)}")


def run_importer(command, env=None):
    done = subprocess.run(command, capture_output=True, text=True, timeout=600, env=env)
    assert done.returncode == 0, f"{command[0]} failed ({done.returncode}): {done.stderr[-2000:]}"
    rows = [list(map(float, line.split())) for line in done.stdout.splitlines() if line.strip()]
    return np.array(rows)


def test_dll_under_wine_gives_the_outputs_of_the_linux_binary(packed, importers, wine):
    linux_importer, windows_importer = importers
    wine_command, wine_env = wine
    d = packed.description
    experiment = d.defaultExperiment
    outputs = [v for v in d.modelVariables if v.causality == "output" and v.type == "Real"]
    arguments = [d.guid]
    timing = [str(experiment.startTime), str(experiment.stopTime), str(experiment.stepSize)]
    vrs = [str(v.valueReference) for v in outputs]
    resources = Path(packed.unzipped).resolve() / "resources"
    so = Path(packed.unzipped) / "binaries" / "linux64" / f"{packed.model}.so"
    linux = run_importer([str(linux_importer), str(so), *arguments, resources.as_uri(),
                          *timing, *vrs])
    # Wine maps the Unix root to drive Z:.
    windows_uri = "file:///Z:" + resources.as_posix()
    windows = run_importer([wine_command, str(windows_importer), "Z:" + str(dll(packed)),
                            *arguments, windows_uri, *timing, *vrs], env=wine_env)
    assert windows.shape == linux.shape and linux.shape[0] == 11, (windows.shape, linux.shape)
    assert np.array_equal(windows[:, 0], linux[:, 0])
    scale = np.max(np.abs(linux[:, 1:]), axis=0)
    deviation = np.abs(windows[:, 1:] - linux[:, 1:]) / (np.abs(linux[:, 1:]) + scale + 1e-300)
    worst = np.unravel_index(np.argmax(deviation), deviation.shape)
    name = outputs[worst[1]].name
    print(f"{packed.model}: win64 under Wine against linux64, {deviation.size} values: worst "
          f"relative deviation {deviation[worst]:.3e} ({name} at t = {linux[worst[0], 0]} s)")
    assert deviation[worst] <= REL, (
        f"{name} at t = {linux[worst[0], 0]} s: win64 {windows[worst[0], worst[1] + 1]!r}, "
        f"linux64 {linux[worst[0], worst[1] + 1]!r}")
