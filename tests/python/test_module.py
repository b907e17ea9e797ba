"""The Python module against the command line: the same engine, the same numbers.

Run by ctest (test `python_module`) with PYTHONPATH at the built module and
SWARMBENCH_BIN at the built CLI."""
import os
import re
import subprocess
import sys

import numpy as np
import pytest

import swarmbench

BIN = os.environ["SWARMBENCH_BIN"]


def cli(*args):
    return subprocess.run([BIN, *args], check=True, capture_output=True, text=True).stdout


def cli_metric(text, name):
    return re.search(rf"^  {name} +(\S+)", text, re.M).group(1)


def test_algorithms_are_the_clis():
    listed = {a["name"] for a in swarmbench.algorithms()}
    assert {"hbmo-tabu", "aco", "pso", "orca", "greedy"} <= listed
    text = cli("algorithms")
    for name in listed:
        assert name in text
    hbmo = next(a for a in swarmbench.algorithms() if a["name"] == "hbmo-tabu")
    assert hbmo["kind"] == "searcher" and any(p["name"] == "alpha" for p in hbmo["params"])


@pytest.mark.parametrize("problem,run,algorithm", [(7, 2, "hbmo-tabu"), (3, 1, "pso"), (12, 4, "orca")])
def test_simulate_equals_the_cli_bit_for_bit(problem, run, algorithm):
    e = swarmbench.simulate(problem=problem, run=run, algorithm=algorithm)
    text = cli("simulate", "--problem", str(problem), "--run", str(run), "--algorithm", algorithm)
    assert repr(e.tpd) == cli_metric(text, "TPD")
    assert repr(e.autd) == cli_metric(text, "AUTD")


def test_parameters_and_screen_cost_reach_the_episode():
    args = dict(problem=5, run=1, algorithm="hbmo-tabu", params={"alpha": 0.8}, screen_cost=0)
    e = swarmbench.simulate(**args)
    text = cli("simulate", "--problem", "5", "--run", "1", "--algorithm", "hbmo-tabu", "--param", "alpha=0.8",
               "--screen-cost", "0")
    assert repr(e.tpd) == cli_metric(text, "TPD")
    assert e.tpd != swarmbench.simulate(problem=5, run=1, algorithm="hbmo-tabu").tpd


def test_the_trajectory_is_consistent_with_the_metrics():
    e = swarmbench.simulate(problem=13, run=1, algorithm="aco")
    frames = e.steps + 1
    assert e.positions.shape == (frames, e.robots, 2)
    assert e.goals.shape == (frames, e.robots, 2)
    assert e.boxes.shape[0] == frames and e.boxes.shape[1] == len(e.box_sides)
    assert e.captured.shape == (frames, e.robots)
    assert int(e.captured[-1].sum()) == e.captured_robots
    for kind, rows in e.collision_events.items():
        assert rows.shape == (e.collisions[kind], 4)
    # Each robot's path length is the sum of its moves until its capture.
    moves = np.linalg.norm(np.diff(e.positions, axis=0), axis=2).sum(axis=0)
    np.testing.assert_allclose(moves, e.path_length, rtol=1e-9, atol=1e-9)
    assert len(e.utd) >= e.steps + 1
    assert e.evaluations > 0


def test_bad_input_names_the_field():
    with pytest.raises(swarmbench.Error, match="problem: 26 is out of range"):
        swarmbench.simulate(problem=26)
    with pytest.raises(swarmbench.Error, match="psoo"):
        swarmbench.simulate(algorithm="psoo")
    with pytest.raises(swarmbench.Error, match="alpha"):
        swarmbench.simulate(algorithm="hbmo-tabu", params={"alpha": 7})
    with pytest.raises(swarmbench.Error, match="screen_cost"):
        swarmbench.simulate(screen_cost=2)


def test_import_and_metrics_need_no_numpy():
    # A python3 without NumPy (a pyenv or venv one) still imports the package and runs
    # episodes; only the arrays need NumPy.
    code = ("import sys; sys.modules['numpy'] = None; import swarmbench; "
            "print(repr(swarmbench.simulate(problem=7, run=2, algorithm='hbmo-tabu').tpd))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == cli_metric(cli("simulate", "--problem", "7", "--run", "2", "--algorithm", "hbmo-tabu"),
                                          "TPD")
