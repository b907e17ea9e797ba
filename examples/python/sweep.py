"""A notebook-style sweep: ATPD against the team size n, for a Python optimizer and two
shipped ones (docs/python.md).

    PYTHONPATH=build/release/python python3 examples/python/sweep.py [OUT]

runs n = 3, 5, 8 robots x 3 runs into OUT/sweep.db (default results/), loads it with
swarmbench.open, and plots ATPD against n with matplotlib when it is installed, with
gnuplot otherwise, into OUT/sweep-atpd.png.
"""
import os
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import de  # noqa: E402  registers np-de
import swarmbench  # noqa: E402

SPEC = {
    "name": "sweep",
    "description": "ATPD against n: np-de, pso and hbmo-tabu",
    "runs": 3, "master_seed": 4,
    "world": {"robots": [3, 5, 8], "obstacles": 6, "horizon": 60},
    "algorithms": [{"name": "np-de", "params": {"population": 12}}, {"name": "pso"}, {"name": "hbmo-tabu"}],
}


def atpd_by_n(runs):
    """{algorithm: (n values, ATPD at each)} from the runs table."""
    out = {}
    for algorithm in np.unique(runs["algorithm"]):
        mine = runs[runs["algorithm"] == algorithm]
        ns = np.unique(mine["n_robots"])
        out[str(algorithm)] = (ns, np.array([mine["tpd"][mine["n_robots"] == n].mean() for n in ns]))
    return out


def plot(series, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        plt = None
    if plt is not None:
        for algorithm, (ns, atpd) in series.items():
            plt.plot(ns, atpd, marker="o", label=algorithm)
        plt.xlabel("robots n")
        plt.ylabel("ATPD")
        plt.legend()
        plt.savefig(path, dpi=120)
        return "matplotlib"
    if shutil.which("gnuplot") is None:
        raise SystemExit("neither matplotlib nor gnuplot is installed: no plot")
    data = path + ".dat"
    with open(data, "w") as f:
        for algorithm, (ns, atpd) in series.items():
            f.write(f"# {algorithm}\n" + "".join(f"{n} {a!r}\n" for n, a in zip(ns, atpd)) + "\n\n")
    plots = ", ".join(f"'{data}' index {i} with linespoints title '{a}'" for i, a in enumerate(series))
    script = (f"set terminal pngcairo size 800,500\nset output '{path}'\nset xlabel 'robots n'\n"
              f"set ylabel 'ATPD'\nset key top left\nset grid\nplot {plots}\n")
    subprocess.run(["gnuplot"], input=script, text=True, check=True)
    return "gnuplot"


def main(out):
    os.makedirs(out, exist_ok=True)
    db = swarmbench.run(SPEC, db=os.path.join(out, "sweep.db"))
    series = atpd_by_n(swarmbench.open(db, pandas=False).runs)
    for algorithm, (ns, atpd) in series.items():
        print(f"{algorithm:10}" + "".join(f"  n={n}: {a:8.2f}" for n, a in zip(ns, atpd)))
    path = os.path.join(out, "sweep-atpd.png")
    print(f"ATPD against n ({plot(series, path)}): {path}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "results")
