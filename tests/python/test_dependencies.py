"""ModelStructure of both FMUs says what is true: an output that does not list an input does
not move when that input changes (between communication steps), and an initial unknown that
does not list an input or parameter does not move when that known starts elsewhere. And the
mission's coupling has no algebraic loop: following the declared dependencies through the
SSP's connections never returns to where it started.

Every (known, unknown) pair the XML declares independent is tried, for every known with a
numeric or Boolean value; the test reports how many pairs it checked.
"""

import math

import pytest

import interop
import mission
from conftest import fmu_directory


@pytest.fixture(scope="module", params=interop.MODELS)
def packed(request, tmp_path_factory):
    return interop.Packed(request.param, tmp_path_factory.mktemp(request.param))


def declared(unknowns):
    """Unknown name -> set of names of the knowns it lists."""
    return {u.variable.name: {d.name for d in (u.dependencies or [])} for u in unknowns}


def same(a, b):
    return a == b or (isinstance(a, float) and math.isclose(a, b, rel_tol=0.0, abs_tol=0.0))


# A running state for each model, away from its start: the vehicle with its engines giving
# thrust, the engine after a short run.
RUNNING = {
    "TbccEngine": ({"flight.Mach": 0.8, "flight.altitude": 5000.0}, 0.02, 10),
    "HypersonicVehicle": ({"engine.thrust": 3.0e5, "engine.fuelFlow": 5.0}, 0.01, 200),
}


def test_outputs_do_not_move_with_inputs_they_do_not_list(packed):
    d = packed.description
    dependencies = declared(d.outputs)
    assert all(u.dependencies is not None for u in d.outputs), \
        "every output lists its dependencies (an absent attribute means all knowns)"
    inputs = [v for v in d.modelVariables if v.causality == "input" and v.type != "String"]
    knowns, step, steps = RUNNING[packed.model]
    s = packed.instance()
    try:
        s.initialize()
        for name, value in knowns.items():
            s.set(name, value)
        s.step(step, steps)
        base_inputs = s.get([v.name for v in inputs])
        outputs = list(dependencies)
        base = s.get(outputs)
        checked = 0
        for v in inputs:
            independent = [o for o in outputs if v.name not in dependencies[o]]
            if not independent:
                continue
            s.set(v.name, interop.other_value(v, base_inputs[v.name]))
            moved = s.get(independent)
            for o in independent:
                assert same(moved[o], base[o]), (
                    f"{packed.model}: {o} declares no dependency on {v.name}, but moved from "
                    f"{base[o]!r} to {moved[o]!r} when {v.name} changed")
                checked += 1
            s.set(v.name, base_inputs[v.name])
        print(f"{packed.model}: {checked} independent (input, output) pairs checked")
        assert checked > 0
    finally:
        s.free()


def test_initial_unknowns_do_not_move_with_knowns_they_do_not_list(packed):
    d = packed.description
    dependencies = declared(d.initialUnknowns)
    unknowns = list(dependencies)
    knowns = [v for v in d.modelVariables
              if v.type != "String" and (v.causality == "input" or
                                         (v.causality == "parameter" and v.initial != "calculated"))]
    reference = packed.instance("reference")
    try:
        reference.initialize()
        base = reference.get(unknowns)
    finally:
        reference.free()
    checked, refused = 0, []
    for v in knowns:
        independent = [u for u in unknowns if v.name not in dependencies[u]]
        if not independent:
            continue
        moved = None
        # Up a tenth of the range, or down when the model refuses that combination.
        for value in interop.other_values(v, interop.start_value(v)):
            s = packed.instance(f"moved {v.name}")
            try:
                s.initialize({v.name: value})
                moved = s.get(independent)
                break
            except Exception:
                continue
            finally:
                s.free()
        if moved is None:
            refused.append(v.name)
            continue
        for u in independent:
            assert same(moved[u], base[u]), (
                f"{packed.model}: initial unknown {u} declares no dependency on {v.name}, but "
                f"moved from {base[u]!r} to {moved[u]!r} when {v.name} started elsewhere")
            checked += 1
    print(f"{packed.model}: {checked} independent (known, initial unknown) pairs checked; "
          f"no other valid start found for {refused}")
    assert checked > 0
    assert not refused, refused


def test_the_mission_coupling_has_no_algebraic_loop(tmp_path):
    directory, _ = fmu_directory()
    system = mission.read_system(directory / "TbccMission.ssp")
    outputs = {}
    for component, (source, _) in system.components.items():
        model = source.rsplit("/", 1)[-1].removesuffix(".fmu")
        d = interop.Packed(model, tmp_path / component).description
        outputs[component] = declared(d.outputs)
    # Direct feed-through edges: (component, input) -> (component, output) when the output
    # lists the input, and output -> connected input.
    edges = {}
    for component, deps in outputs.items():
        for output, inputs in deps.items():
            for i in inputs:
                edges.setdefault((component, i), []).append((component, output))
    for start, end in system.connections:
        edges.setdefault(start, []).append(end)

    def cycle_from(node, path):
        if node in path:
            return path[path.index(node):] + [node]
        for nxt in edges.get(node, []):
            found = cycle_from(nxt, path + [node])
            if found:
                return found
        return None

    for node in list(edges):
        loop = cycle_from(node, [])
        assert loop is None, f"algebraic loop through {' -> '.join('.'.join(n) for n in loop)}"
