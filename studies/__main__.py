"""`python -m studies`: trade studies of the TBCC engine on Dask (docs/studies.md).

    python -m studies missions --set TbccEngine.transition.Mach=2,3 --set HypersonicVehicle.aero.dragFactor=1,1.1
    python -m studies transition            # the paper's study, figures and summary
    python -m studies deck --mach 0.5,1,2 --altitude 0,10000 --throttle 0.5,1
    python -m studies bench                 # missions per second on one and two workers

Every study runs on a local cluster of this machine's cores unless --scheduler names an
existing Dask scheduler (tcp://HOST:8786); the checkout (binaries, packed SSP, this
package) must then be at the same path on every machine and on the PYTHONPATH of the
scheduler and the workers.
"""

import argparse
import sys
import time
from pathlib import Path

from . import deck, missions, paths, plots, tasks
from .runner import Table, connect, run_study

SUMMARY_BEGIN = "<!-- studies:transition:begin -->"
SUMMARY_END = "<!-- studies:transition:end -->"


def numbers(text):
    try:
        return [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a comma-separated list of numbers")


def study_options(parser, table):
    parser.add_argument("--scheduler", metavar="ADDRESS",
                        help="address of a running Dask scheduler (default: a local cluster)")
    parser.add_argument("--workers", type=int, metavar="N",
                        help="workers of the local cluster (default: one per core)")
    parser.add_argument("--out", type=Path, metavar="CSV",
                        default=paths.target_dir() / "studies" / table,
                        help=f"the table (default: target/studies/{table})")
    parser.add_argument("--retry-failed", action="store_true",
                        help="run again the runs the table holds as failed")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")


def run(args, runs, parameter_columns, figure_columns):
    table = Table(args.out, parameter_columns, figure_columns)
    client, cluster = connect(args.scheduler, args.workers)
    try:
        ran, skipped, failed = run_study(client, runs, table, args.retry_failed,
                                         not args.no_progress)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    print(f"{ran} runs ({failed} failed), {skipped} skipped: {table.path}")
    return table


def missions_command(args):
    sweeps = [missions.parse_values(s) for s in args.set]
    names = [name for name, _ in sweeps]
    run(args, missions.mission_runs(missions.grid(sweeps), args.stop_time), names,
        tasks.MISSION_FIGURES)


def replace_between(text, begin, end, body):
    a, b = text.index(begin), text.index(end)
    return text[:a + len(begin)] + "\n" + body + text[b:]


def transition_command(args):
    runs = missions.paper_runs(pressures=args.q)
    table = run(args, runs, [missions.DYNAMIC_PRESSURE, missions.TRANSITION],
                tasks.MISSION_FIGURES)
    tt2_limit = missions.engine_parameter_start("limits.Tt2Max")
    assessed = missions.assess([table.rows[r.key] for r in runs], tt2_limit)
    summary = missions.summary_markdown(assessed, tt2_limit)
    figures = plots.transition_figures(assessed, tt2_limit, args.figures)
    args.out.with_suffix(".md").write_text(summary)
    print(summary)
    print("figures: " + ", ".join(str(f) for f in figures))
    if args.publish:
        doc = paths.REPO_ROOT / "docs" / "studies.md"
        doc.write_text(replace_between(doc.read_text(), SUMMARY_BEGIN, SUMMARY_END, summary))
        print(f"summary written into {doc}")


def deck_command(args):
    runs = deck.deck_runs(args.mode, args.mach, args.altitude, args.throttle, args.afterburner,
                          args.scale, args.seconds)
    run(args, runs, deck.PARAMETER_COLUMNS, tasks.deck_columns())


def bench_command(args):
    """Missions per second on 1 and 2 workers of a local cluster: the same missions each
    time (transition.Mach spread over its range), into a fresh table."""
    machs = [f"{2.0 + 1.5 * i / max(args.missions - 1, 1):.3f}" for i in range(args.missions)]
    runs = missions.mission_runs([{missions.TRANSITION: m} for m in machs])
    out = paths.target_dir() / "studies" / "bench"
    out.mkdir(parents=True, exist_ok=True)
    for workers in args.workers_list:
        path = out / f"bench_{workers}.csv"
        path.unlink(missing_ok=True)
        table = Table(path, [missions.TRANSITION], tasks.MISSION_FIGURES)
        client, cluster = connect(None, workers)
        try:
            client.wait_for_workers(workers)
            started = time.perf_counter()
            ran, _, failed = run_study(client, runs, table, progress=False)
            elapsed = time.perf_counter() - started
        finally:
            client.close()
            cluster.close()
        walls = [float(r["wall_time"]) for r in table.rows.values()]
        print(f"{workers} worker(s): {ran} missions ({failed} failed) in {elapsed:.1f} s: "
              f"{ran / elapsed:.3f} missions/s (one mission {min(walls):.2f}-{max(walls):.2f} s)")


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m studies", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("missions", help="a grid of overrides of the default mission")
    p.add_argument("--set", action="append", required=True,
                   metavar="COMPONENT.VARIABLE=V1,V2,...",
                   help="values of a vehicle or engine parameter (repeatable: the grid is "
                        "every combination)")
    p.add_argument("--stop-time", type=float, metavar="S",
                   help="latest end of each mission [s] (default: the SSP's stopTime)")
    study_options(p, "missions.csv")
    p.set_defaults(func=missions_command)

    p = sub.add_parser("transition", help="the paper's transition-Mach study")
    p.add_argument("--q", type=numbers, default=missions.PAPER_PRESSURES, metavar="PA,...",
                   help="dynamic pressures of the climbs (default 30000,50000,70000)")
    p.add_argument("--figures", type=Path, default=paths.target_dir() / "studies",
                   metavar="DIR", help="folder of the figures (default: target/studies)")
    p.add_argument("--publish", action="store_true",
                   help="figures into docs/img and the summary into docs/studies.md")
    study_options(p, "transition.csv")
    p.set_defaults(func=transition_command)

    p = sub.add_parser("deck", help="installed engine deck of the combined engine")
    p.add_argument("--mode", type=lambda t: [int(x) for x in numbers(t)], default=[1, 2],
                   metavar="1,2", help="1 turbofan only, 2 ramjet only (default both)")
    p.add_argument("--mach", type=numbers, default=[0.5 * i for i in range(11)],
                   metavar="LIST", help="flight Mach numbers (default 0 to 5 by 0.5)")
    p.add_argument("--altitude", type=numbers, default=[2500.0 * i for i in range(13)],
                   metavar="LIST", help="geometric altitudes [m] (default 0 to 30 km by 2.5)")
    p.add_argument("--throttle", type=numbers, default=[0.25, 0.5, 0.75, 1.0], metavar="LIST")
    p.add_argument("--afterburner", type=numbers, default=[0.0], metavar="LIST")
    p.add_argument("--scale", type=float, default=1.0, help="engine.scale (default 1)")
    p.add_argument("--seconds", type=float, default=15.0,
                   help="time flown at the inputs before the point is taken (default 15 s)")
    study_options(p, "deck.csv")
    p.set_defaults(func=deck_command)

    p = sub.add_parser("bench", help="missions per second on one and two local workers")
    p.add_argument("--missions", type=int, default=4)
    p.add_argument("--workers-list", type=lambda t: [int(x) for x in t.split(",")],
                   default=[1, 2], metavar="1,2")
    p.set_defaults(func=bench_command)

    args = parser.parse_args(argv)
    if getattr(args, "publish", False):
        args.figures = paths.REPO_ROOT / "docs" / "img"
    try:
        args.func(args)
    except (FileNotFoundError, ValueError) as e:
        print(f"python -m studies: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
