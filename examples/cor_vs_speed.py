"""COR against impact speed for the three Table 1 surfaces, v_c marked.

    pip install ./python pandas matplotlib
    python examples/cor_vs_speed.py [examples/cor_vs_speed.png]

A 400-speed geometric sweep from 0.01 to 1 m/s per surface (default scene:
1.6 mg slider, 100 um pad, 6.5 nm start gap) into one pandas DataFrame, e
(= v_out / v_in, 0 when the slider sticks) against speed on a log axis, and
each surface's sticking threshold v_c from gwimpact.threshold as a dashed line.
"""

import sys

import gwimpact
import matplotlib

matplotlib.use("Agg")  # files only, no window
import matplotlib.pyplot as plt
import pandas as pd


def main(out="examples/cor_vs_speed.png"):
    speeds = gwimpact.velocities(0.01, 1.0, 400, log=True)  # m/s
    df = pd.DataFrame(gwimpact.sweep("all", speeds))  # one row per (surface, speed)
    fig, ax = plt.subplots(figsize=(7, 4.5), layout="constrained")
    for (name, rows), color in zip(df.groupby("surface", sort=False), ["C0", "C1", "C2"]):
        v_c = gwimpact.threshold(name)["v_crit"]  # m/s
        ax.plot(rows["velocity"], rows["e"], color=color, label=f"{name} (v_c = {v_c:.4g} m/s)")
        ax.axvline(v_c, color=color, linestyle="--", linewidth=0.8)
    ax.set_xscale("log")
    ax.set_xlabel("impact speed v_in [m/s]")
    ax.set_ylabel("coefficient of restitution e = v_out / v_in")
    ax.set_ylim(0, 1)
    ax.set_title("gwimpact: COR against impact speed (dashed: sticking threshold v_c)")
    ax.legend(loc="lower right")
    fig.savefig(out, dpi=120)
    print(f"wrote {out}: {len(df)} impacts, {df['outcome'].value_counts().to_dict()}")


if __name__ == "__main__":
    main(*sys.argv[1:])
