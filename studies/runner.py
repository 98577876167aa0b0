"""The study runner: one Dask task per run (a mission or a deck point), on a local cluster
of this machine's cores or on an existing scheduler, gathered into one CSV table.

* The table has one row per run: a key naming the run, its parameters, the figures, and
  `status` ("ok", "warning": it ran but warned, or "failed"), `message` and `wall_time`
  [s]. Rows are appended as runs
  end, so an interrupted study keeps what it did; at the end the table is rewritten in the
  study's order.
* A failed run (the binary's error, a timeout, a lost worker) is a row with status
  "failed" and its message; it never stops the study.
* Rerunning the same study into the same table skips every run it already holds (failed
  ones too, unless `retry_failed`).
"""

import csv
import math
import os
import sys
import time
import uuid
from dataclasses import dataclass, field
from pathlib import Path

RESULT_COLUMNS = ["status", "message", "wall_time"]


@dataclass
class Run:
    """One run of a study: its key (unique in the study), parameters (columns of the table)
    and the task: `function(*args)` returns the row of figures."""
    key: str
    parameters: dict
    function: object
    args: tuple = field(default_factory=tuple)


def key_of(parameters):
    """A run's key from its parameters: `name=value` joined by `;`, in the given order."""
    return ";".join(f"{name}={value}" for name, value in parameters.items())


class Table:
    """The CSV table of a study."""

    def __init__(self, path, parameter_columns, figure_columns):
        self.path = Path(path)
        self.columns = ["key", *parameter_columns, *figure_columns, *RESULT_COLUMNS]
        self.rows = {}
        if self.path.exists() and self.path.stat().st_size > 0:
            with open(self.path, newline="") as f:
                reader = csv.DictReader(f)
                if reader.fieldnames != self.columns:
                    raise ValueError(
                        f"{self.path} holds another study (its columns are "
                        f"{reader.fieldnames}); give another output file")
                for row in reader:
                    self.rows[row["key"]] = row  # the last row of a key wins
        else:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            with open(self.path, "w", newline="") as f:
                csv.writer(f).writerow(self.columns)

    def done(self, key, retry_failed=False):
        row = self.rows.get(key)
        return row is not None and (row["status"] != "failed" or not retry_failed)

    @staticmethod
    def cell(value):
        """A value as the table's text: empty for none, true/false for booleans."""
        if value is None:
            return ""
        if isinstance(value, bool):
            return "true" if value else "false"
        return str(value)

    def append(self, row):
        text = {c: self.cell(row.get(c)) for c in self.columns}
        self.rows[row["key"]] = text
        with open(self.path, "a", newline="") as f:
            csv.DictWriter(f, self.columns).writerow(text)

    def rewrite(self, order):
        """One row per key, the keys of `order` first in that order."""
        keys = [k for k in order if k in self.rows]
        keys += [k for k in self.rows if k not in set(keys)]
        tmp = self.path.with_suffix(self.path.suffix + ".tmp")
        with open(tmp, "w", newline="") as f:
            writer = csv.DictWriter(f, self.columns)
            writer.writeheader()
            for k in keys:
                writer.writerow(self.rows[k])
        os.replace(tmp, self.path)


class Progress:
    """A text progress bar on standard error: a redrawn line on a terminal, a line every
    tenth of the way otherwise."""

    WIDTH = 30

    def __init__(self, total, stream=sys.stderr):
        self.total, self.done, self.failed = total, 0, 0
        self.stream = stream
        self.started = time.perf_counter()
        self.tty = stream.isatty()
        self.next_report = 0

    def update(self, failed):
        self.done += 1
        self.failed += failed
        if not self.tty and self.done < self.next_report and self.done < self.total:
            return
        self.next_report = self.done + max(1, self.total // 10)
        elapsed = time.perf_counter() - self.started
        rate = self.done / elapsed if elapsed > 0 else 0.0
        eta = (self.total - self.done) / rate if rate > 0 else math.inf
        filled = round(self.WIDTH * self.done / max(self.total, 1))
        line = (f"[{'#' * filled}{'.' * (self.WIDTH - filled)}] {self.done}/{self.total} "
                f"{self.failed} failed  {rate:.2f} runs/s  ETA {eta:.0f} s")
        self.stream.write(("\r" + line) if self.tty else (line + "\n"))
        if self.tty and self.done == self.total:
            self.stream.write("\n")
        self.stream.flush()


def connect(scheduler=None, workers=None):
    """A Dask client: on the scheduler at `scheduler` (e.g. tcp://10.0.0.5:8786) if given,
    else on a new local cluster of `workers` processes (default: one per core) with one
    thread each, bound to 127.0.0.1. Returns (client, cluster or None).

    The scheduler and the workers of an existing cluster unpickle the tasks, which name
    functions of this package: they need the checkout on their PYTHONPATH (it must be at
    the same path everywhere anyway, for the binaries and the packed SSP)."""
    from dask.distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler, timeout="30s"), None
    cluster = LocalCluster(
        n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
        host="127.0.0.1", dashboard_address=None)
    return Client(cluster), cluster


def run_study(client, runs, table, retry_failed=False, progress=True):
    """Runs every run of `runs` that `table` does not hold yet on `client`'s workers, one
    task each, appending each row as it ends. Returns (ran, skipped, failed) counts."""
    from dask.distributed import as_completed

    keys = [r.key for r in runs]
    if len(set(keys)) != len(keys):
        raise ValueError("two runs of the study have the same key")
    todo = [r for r in runs if not table.done(r.key, retry_failed)]
    skipped = len(runs) - len(todo)
    if skipped:
        print(f"{skipped} of {len(runs)} runs are in {table.path} already: skipped",
              file=sys.stderr)
    bar = Progress(len(todo)) if progress and todo else None
    # A run is a process with side effects, not a value to cache: each task key is new
    # (two studies on one scheduler never share results) and names the run for the
    # dashboard.
    token = uuid.uuid4().hex[:8]
    futures = {
        client.submit(r.function, *r.args, key=f"run-{token}-{i}-{r.key}", pure=False): r
        for i, r in enumerate(todo)
    }
    failed = 0
    for future in as_completed(futures):
        run = futures[future]
        try:
            figures = future.result()
        except Exception as e:  # a lost worker or a task that raised: recorded, not fatal
            figures = {"status": "failed", "message": f"{type(e).__name__}: {e}"}
        row = {"key": run.key, **run.parameters, **figures}
        failed += row["status"] == "failed"
        table.append(row)
        if bar:
            bar.update(row["status"] == "failed")
    table.rewrite(keys)
    return len(todo), skipped, failed
