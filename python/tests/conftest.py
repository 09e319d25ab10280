"""Shared helpers: the CLI binary the Python results are checked against.

GWIMPACT_BIN names the binary (.ci/run sets it and a missing one fails);
otherwise <repo>/target/release/gwimpact is used when it exists, and the
comparisons with the CLI are skipped when it does not.
"""

import csv
import io
import math
import re
import os
import pathlib
import subprocess
import threading
import time

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def cli():
    """Runs the gwimpact binary: cli(*args) -> CompletedProcess (text)."""
    given = os.environ.get("GWIMPACT_BIN")
    path = pathlib.Path(given) if given else REPO / "target" / "release" / "gwimpact"
    if not path.is_file():
        if given:
            pytest.fail(f"GWIMPACT_BIN={given} does not exist")
        pytest.skip(f"no CLI binary at {path} (cargo build --release, or set GWIMPACT_BIN)")

    def run(*args):
        return subprocess.run(
            [str(path), *map(str, args)], capture_output=True, text=True, timeout=600
        )

    return run


@pytest.fixture(scope="session")
def cli_csv(cli):
    """cli_csv(*args) -> (header, rows): the CSV the command prints or writes to --out."""

    def run(*args, out=None):
        p = cli(*args)
        assert p.returncode == 0, p.stderr
        text = pathlib.Path(out).read_text() if out else p.stdout
        reader = csv.reader(io.StringIO(text))
        header = next(reader)
        return header, list(reader)

    return run


def as_keywords(message):
    """The CLI's message as Python words it: the parameter after 'invalid'
    and every --flag in snake case (start-gap -> start_gap, --v-hi -> v_hi)."""
    message = re.sub(r"--([a-z][a-z0-9-]*)", lambda m: m.group(1).replace("-", "_"), message)
    return re.sub(r"(^|: )invalid ([a-z0-9-]+) = ",
                  lambda m: f"{m.group(1)}invalid {m.group(2).replace('-', '_')} = ", message)


@pytest.fixture(scope="session")
def cli_error(cli):
    """cli_error(*args) -> the message the CLI prints after 'error: ', in the
    Python keywords' words (as_keywords), which is what Python must raise."""

    def run(*args):
        p = cli(*args)
        assert p.returncode == 2, (p.returncode, p.stdout, p.stderr)
        lines = [l for l in p.stderr.splitlines() if l.startswith("error: ")]
        assert lines, p.stderr
        return as_keywords(lines[-1][len("error: "):])

    return run


def parse_cell(text, like):
    """A CSV cell read as the type of the Python value `like`."""
    if isinstance(like, (bool, np.bool_)):
        return {"true": True, "false": False}[text]
    if isinstance(like, (int, np.integer)):
        return int(text)
    if isinstance(like, (float, np.floating)):
        return math.nan if text == "" else float(text)
    return text


def same(a, b):
    """Equal, NaN equal to NaN (exact: the CSV's numbers round-trip)."""
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return a == b


def assert_columns_match(py, header, rows):
    """The Python dict of arrays `py` holds exactly the CLI's CSV rows."""
    assert list(py) == header
    n = len(rows)
    for name, column in py.items():
        assert isinstance(column, np.ndarray) and column.shape == (n,), name
        j = header.index(name)
        for i in range(n):
            want = parse_cell(rows[i][j], column[i])
            got = column[i].item() if isinstance(column[i], np.generic) else column[i]
            assert same(got, want), f"{name}[{i}]: python {got!r}, CLI {rows[i][j]!r}"


def assert_python_runs_during(work):
    """Runs work() while another Python thread ticks every millisecond, and
    checks that the thread ran during it (the GIL was not held throughout):
    at least a fifth of the ticks it would make alone."""
    ticks, stop = [], False

    def count():
        while not stop:
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    try:
        start = time.perf_counter()
        work()
        end = time.perf_counter()
    finally:
        stop = True
        t.join()
    during = [x for x in ticks if start < x < end]
    assert len(during) > 0.2 * (end - start) / 0.001
