"""A 10^4-point sweep from Python against the same sweep by the CLI.

    python examples/bench_sweep.py [--runs 7] [--bin target/release/gwimpact]

Each run is a fresh process, so both build the force table once (~13 ms):
- CLI:    `gwimpact sweep --surface smooth --v-min 0.04 --v-max 1 --points 10000 --log --out F`,
          wall time of the process;
- Python: `gwimpact.sweep("smooth", gwimpact.velocities(0.04, 1, 10000, log=True))`,
          the call alone (rows as numpy arrays) and the whole process (interpreter,
          numpy and gwimpact imports included).
Prints the medians and the ratios. Run on an otherwise idle machine.
"""

import argparse
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]

PY = """
import time, gwimpact
vs = gwimpact.velocities(0.04, 1, 10000, log=True)
t = time.perf_counter()
d = gwimpact.sweep("smooth", vs)
print(time.perf_counter() - t, len(d["e"]))
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=7)
    ap.add_argument("--bin", default=str(ROOT / "target" / "release" / "gwimpact"))
    a = ap.parse_args()
    out = pathlib.Path(tempfile.mkdtemp()) / "s.csv"
    cli = [a.bin, "sweep", "--surface", "smooth", "--v-min", "0.04", "--v-max", "1",
           "--points", "10000", "--log", "--out", str(out)]
    t_cli, t_call, t_proc = [], [], []
    for _ in range(a.runs):  # interleaved, so drifts of the machine hit both
        t = time.perf_counter()
        subprocess.run(cli, check=True, capture_output=True)
        t_cli.append(time.perf_counter() - t)
        t = time.perf_counter()
        p = subprocess.run([sys.executable, "-c", PY], check=True, capture_output=True, text=True)
        t_proc.append(time.perf_counter() - t)
        call, n = p.stdout.split()
        assert int(n) == 10000
        t_call.append(float(call))
    cli_s, call_s, proc_s = map(statistics.median, (t_cli, t_call, t_proc))
    print(f"runs: {a.runs} (medians)")
    print(f"CLI sweep, whole process:        {cli_s:.3f} s")
    print(f"Python gwimpact.sweep(), call:   {call_s:.3f} s  ({call_s / cli_s:.3f} x CLI)")
    print(f"Python, whole process:           {proc_s:.3f} s  ({proc_s / cli_s:.3f} x CLI)")


if __name__ == "__main__":
    main()
