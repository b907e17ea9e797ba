#!/usr/bin/env python3
"""The MPI runner's overhead and balance, as BENCHMARKS.md records them.

1. Overhead: `reproduce table1` (375 tasks) run locally on 2 threads and under
   `mpirun -np 3` (rank 0 stores, 2 workers of 1 thread each), REPS times each,
   alternating; the median wall times and their ratio.
2. Balance: a spec whose tasks differ about 10x in cost (paper problems 7 and 24, 20
   runs, hbmo-tabu, aco and pso) under `mpirun -np 3`; each worker's CPU time (as the
   run prints it) and the busiest worker's over the mean.

    scripts/bench_mpi.py SWARMBENCH_BINARY [REPS]
"""
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

MPIRUN = ["mpirun", "--oversubscribe", "--allow-run-as-root", "--mca", "btl", "self,vader", "-np", "3"]
UNEVEN = """name = "mpi-uneven"
runs = 20
master_seed = 12
[world]
paper_problem = [7, 24]
[[algorithms]]
name = "hbmo-tabu"
[[algorithms]]
name = "aco"
[[algorithms]]
name = "pso"
"""


def timed(command):
    start = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"bench_mpi: {' '.join(command)} failed: {done.stderr.strip()}")
    return time.perf_counter() - start, done.stdout


def main():
    binary = os.path.abspath(sys.argv[1])
    reps = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    with tempfile.TemporaryDirectory() as work:
        local, mpi = [], []
        for i in range(reps):
            for name, command, times in (
                    ("local", [binary, "reproduce", "table1", "--threads", "2", "--quiet"], local),
                    ("mpi", MPIRUN + [binary, "reproduce", "table1", "--mpi", "--quiet"], mpi)):
                db = os.path.join(work, f"{name}-{i}.db")
                seconds, _ = timed(command + ["--db", db])
                times.append(seconds)
        lm, mm = statistics.median(local), statistics.median(mpi)
        print("| run of `reproduce table1` (375 tasks) | median wall (s) | runs |")
        print("|---|---:|---|")
        print(f"| local, `--threads 2` | {lm:.2f} | {', '.join(f'{t:.2f}' for t in local)} |")
        print(f"| `mpirun -np 3` (1 coordinator, 2 workers x 1 thread) | {mm:.2f} | {', '.join(f'{t:.2f}' for t in mpi)} |")
        print(f"\nratio MPI / local: {mm / lm:.3f} (target <= 1.15)\n")

        spec = os.path.join(work, "uneven.toml")
        with open(spec, "w") as f:
            f.write(UNEVEN)
        seconds, out = timed(MPIRUN + [binary, "run", spec, "--mpi", "--quiet", "--db", os.path.join(work, "u.db")])
        workers = [(int(r), int(n), float(c)) for r, n, c in
                   re.findall(r"rank (\d+) \([^)]*\): (\d+) tasks, ([0-9.]+) s CPU", out)]
        coordinator = re.search(r"rank 0 \(storing\): ([0-9.]+) s CPU", out).group(1)
        mean = statistics.mean(c for _, _, c in workers)
        print("| uneven spec (problems 7 and 24, 120 tasks) | tasks | CPU (s) |")
        print("|---|---:|---:|")
        for rank, n, cpu in workers:
            print(f"| worker rank {rank} | {n} | {cpu:.2f} |")
        print(f"| rank 0, storing | | {float(coordinator):.2f} |")
        print(f"\nbusiest worker / mean: {max(c for _, _, c in workers) / mean:.3f} (target <= 1.2); "
              f"wall {seconds:.2f} s")


if __name__ == "__main__":
    main()
