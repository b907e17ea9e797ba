"""Optimizers written in Python: registered beside the C++ ones, under the C++ meter,
replayable, and failing alone. Run by ctest (test `python_module`)."""
import os
import sqlite3
import threading

import numpy as np
import pytest

import swarmbench

OBSERVED = []  # (remaining before, asked, given) of every evaluate call of the greedy search
LOCK = threading.Lock()


class Greedy:
    """Asks for more than any budget: screens every candidate, then evaluates huge batches."""

    def __init__(self, batch):
        self.batch = batch

    def minimize(self, ev, warm, rng):
        while True:
            X = rng.uniform(ev.lower[:, None], ev.upper[:, None], size=(ev.dimension, self.batch))
            if ev.has_screen:
                for j in range(3):
                    ev.is_tabu(X[:, j])
            before = ev.remaining
            f = ev.evaluate(X)
            with LOCK:
                OBSERVED.append((before, X.shape[1], len(f)))


class Seeded:
    """Random search whose every number comes from rng."""

    def minimize(self, ev, warm, rng):
        ev.evaluate(warm)
        while ev.remaining > 0:
            ev.evaluate(rng.uniform(ev.lower[:, None], ev.upper[:, None], size=(ev.dimension, 8)))


class FailsOnSomeWorlds:
    def minimize(self, ev, warm, rng):
        if ev.budget > 300:  # 80 per robot: more than 3 robots
            raise ZeroDivisionError("deliberately, on a large team")
        ev.evaluate(warm)


class OnePlusOne:
    """A (1+1)-ES as an ask/tell optimizer."""

    def __init__(self, lower, upper, rng, sigma):
        self.lower, self.upper, self.rng = lower, upper, rng
        self.sigma = sigma * (upper - lower)
        self.x, self.f = (lower + upper) / 2, np.inf

    def ask(self):
        return np.clip(self.x + self.sigma * self.rng.standard_normal(self.x.shape), self.lower, self.upper)

    def tell(self, X, f):
        j = int(np.argmin(f))
        if f[j] < self.f:
            self.x, self.f = X[:, j].copy(), f[j]


@pytest.fixture(scope="module", autouse=True)
def registered():
    swarmbench.register_algorithm("py-greedy", Greedy, params={"batch": swarmbench.Param(500, range=(1, 100000))})
    swarmbench.register_algorithm("py-seeded", Seeded, version="2.1")
    swarmbench.register_algorithm("py-fails", FailsOnSomeWorlds)
    swarmbench.register_algorithm("py-es", swarmbench.AskTell(OnePlusOne),
                                  params={"sigma": swarmbench.Param(0.2, range=(0.0, 1.0))})


def spec(name, algorithm, runs=2, **planner):
    return {"name": name, "runs": runs, "master_seed": 5,
            "world": {"robots": [3, 5], "obstacles": 4, "horizon": 30},
            "planner": planner, "algorithms": [{"name": algorithm}]}


def stored(db, sql):
    with sqlite3.connect(f"file:{db}?mode=ro", uri=True) as c:
        return c.execute(sql).fetchall()


def test_registered_like_a_plugin():
    listed = {a["name"]: a for a in swarmbench.algorithms()}
    assert listed["py-seeded"]["kind"] == "searcher"
    assert listed["py-seeded"]["origin"] == "plugin python:test_optimizers.Seeded 2.1"
    assert listed["py-greedy"]["params"][0]["range"] == "[1, 100000], integer"
    with pytest.raises(swarmbench.Error, match="py-seeded"):
        swarmbench.register_algorithm("py-seeded", Seeded)  # a name is taken once


def test_parameters_are_validated_by_the_registry():
    with pytest.raises(swarmbench.Error, match=r"py-greedy.batch.*\[1, 100000\]"):
        swarmbench.simulate(problem=1, algorithm="py-greedy", params={"batch": 0})
    with pytest.raises(swarmbench.Error, match="py-greedy.*batchh.*did you mean 'batch'"):
        swarmbench.simulate(problem=1, algorithm="py-greedy", params={"batchh": 3})


@pytest.mark.parametrize("screen_cost", [0, 1])
def test_the_budget_holds_at_both_screen_costs(tmp_path, screen_cost):
    OBSERVED.clear()
    db = swarmbench.run(spec("greedy", "py-greedy", screen_cost=screen_cost), db=tmp_path / "g.db", threads=2,
                        quiet=True)
    # Python was given what the budget afforded, never more, and asked well past it.
    assert OBSERVED and all(given == min(asked, before) for before, asked, given in OBSERVED)
    rows = stored(db, "SELECT c.budget_per_robot, c.robots, c.screen_cost, s.evaluations, s.screen_calls "
                      "FROM steps s JOIN tasks t USING (task_id) JOIN conditions c ON c.condition = t.condition "
                      "WHERE s.evaluations IS NOT NULL")  # the last step decides nothing
    assert len(rows) > 100
    # A step's budget is budget_per_robot for each robot still planning: the greedy search
    # spends all of it and never more.
    assert all(0 < e + cost * s <= per_robot * robots for per_robot, robots, cost, e, s in rows)
    assert all((e + cost * s) % per_robot == 0 for per_robot, _, cost, e, s in rows)
    if screen_cost == 1:
        assert all(s > 0 for *_, s in rows)


def test_same_seed_same_values_and_replay_is_bit_for_bit(tmp_path):
    first = swarmbench.run(spec("seeded", "py-seeded"), db=tmp_path / "a.db", threads=2, quiet=True)
    second = swarmbench.run(spec("seeded", "py-seeded"), db=tmp_path / "b.db", threads=1, quiet=True)
    columns = "task_id, tpd, autd, evaluations, path_length, success, captured"
    a = stored(first, f"SELECT {columns} FROM runs ORDER BY task_id")
    assert len(a) == 4 and a == stored(second, f"SELECT {columns} FROM runs ORDER BY task_id")
    assert stored(first, "SELECT DISTINCT plugin, version FROM plugin_runs") == [("python:test_optimizers.Seeded", "2.1")]
    swarmbench.replay(first)
    swarmbench.replay(first, task=3)


def test_the_command_line_without_the_registration_names_it(tmp_path):
    import subprocess
    db = swarmbench.run(spec("seeded", "py-seeded", runs=1), db=tmp_path / "a.db", quiet=True)
    r = subprocess.run([os.environ["SWARMBENCH_BIN"], "replay", db, "--all"], capture_output=True, text=True)
    assert r.returncode == 1 and "python:test_optimizers.Seeded" in r.stderr, r.stderr


def test_an_exception_fails_its_task_and_the_run_goes_on(tmp_path):
    db = tmp_path / "f.db"
    with pytest.raises(swarmbench.Error, match=r"ZeroDivisionError: deliberately.*and 1 more failed tasks"):
        swarmbench.run(spec("fails", "py-fails"), db=db, threads=2, quiet=True)
    failures = stored(db, "SELECT task_id, message FROM failures ORDER BY task_id")
    assert [t for t, _ in failures] == [2, 3]  # the 5-robot condition's two runs
    assert all("py-fails: minimize raised ZeroDivisionError: deliberately, on a large team (at " in m
               and "test_optimizers.py:" in m for _, m in failures)
    assert [t for (t,) in stored(db, "SELECT task_id FROM runs ORDER BY task_id")] == [0, 1]


def test_ask_tell_searches_within_the_budget():
    e = swarmbench.simulate(problem=4, run=1, algorithm="py-es")
    again = swarmbench.simulate(problem=4, run=1, algorithm="py-es")
    assert e.tpd == again.tpd and e.evaluations == again.evaluations
    assert e.evaluations > 0
    narrow = swarmbench.simulate(problem=4, run=1, algorithm="py-es", params={"sigma": 0.01})
    assert narrow.tpd != e.tpd


def test_the_evaluator_is_read_only_and_dies_with_its_decision():
    kept = {}

    class Probe:
        def minimize(self, ev, warm, rng):
            kept["ev"] = ev
            kept["checks"] = []
            for name in ("lower", "upper"):
                a = getattr(ev, name)
                try:
                    a[0] = 7.0
                    kept["checks"].append(f"{name} writable")
                except ValueError:
                    pass
                try:
                    setattr(ev, name, a)
                    kept["checks"].append(f"{name} settable")
                except AttributeError:
                    pass
            try:
                ev.remaining = 10**9
                kept["checks"].append("remaining settable")
            except AttributeError:
                pass
            try:
                ev.evaluate(np.full((ev.dimension, 1), 1e9))
                kept["checks"].append("out of bounds evaluated")
            except ValueError:
                pass
            ev.evaluate(warm)

    swarmbench.register_algorithm("py-probe", Probe)
    swarmbench.simulate(problem=2, run=1, algorithm="py-probe")
    assert kept["checks"] == []
    with pytest.raises(ValueError, match="after its minimize"):
        kept["ev"].evaluate(np.zeros((2, 1)))


def test_report_runs_in_process_and_the_plain_cli_names_what_it_needs(tmp_path):
    import subprocess
    db = swarmbench.run(spec("seeded", "py-seeded"), db=tmp_path / "a.db", quiet=True)
    out = tmp_path / "report"
    r = subprocess.run([os.environ["SWARMBENCH_BIN"], "report", db, "-o", out], capture_output=True, text=True)
    assert r.returncode == 1 and "python:test_optimizers.Seeded" in r.stderr and "--load FILE.py" in r.stderr
    assert not out.exists()
    swarmbench.command("report", db, "-o", out)  # in-process, with the registration: Figure 5 replays py-seeded
    assert (out / "seeded" / "episode.svg").is_file()


def test_a_screen_call_is_charged_screen_cost_and_check_budget_is_asked():
    charges = {}

    class Screens:
        def __init__(self, batch):
            self.batch = batch

        def check_budget(self, budget):
            if self.batch > budget:
                raise ValueError(f"py-screens.batch: {self.batch} is out of range for a budget of {budget}")

        def minimize(self, ev, warm, rng):
            before = (ev.remaining, ev.used, ev.screened)
            tabu = ev.is_tabu(warm[:, 0])
            charges[ev.screen_cost] = (before, (ev.remaining, ev.used, ev.screened), type(tabu))
            ev.evaluate(warm)

    swarmbench.register_algorithm("py-screens", Screens, params={"batch": swarmbench.Param(1, range=(1, 10**6))})
    for cost in (0, 1):
        swarmbench.simulate(problem=3, run=1, algorithm="py-screens", screen_cost=cost)
    (r0, u0, s0), (r1, u1, s1), kind = charges[1]
    assert (r1, u1, s1) == (r0 - 1, u0, s0 + 1) and kind is bool  # one evaluation's worth, at cost 1
    (r0, u0, s0), (r1, u1, s1), _ = charges[0]
    assert (r1, u1, s1) == (r0, u0, s0 + 1)  # free at cost 0, and still counted
    with pytest.raises(swarmbench.Error, match="py-screens.batch: 100000 is out of range for a budget of 80"):
        swarmbench.simulate(problem=3, run=1, algorithm="py-screens", params={"batch": 100000})


def test_check_holds_python_optimizers_to_the_contract(capfd):
    swarmbench.command("check", "py-seeded")
    assert "5 of 5 checks passed" in capfd.readouterr().out

    class GlobalRandom:
        """Draws from NumPy's global state, not from rng: not replayable."""

        def minimize(self, ev, warm, rng):
            ev.evaluate(warm)
            while ev.remaining > 0:
                ev.evaluate(np.random.uniform(ev.lower[:, None], ev.upper[:, None], size=(ev.dimension, 4)))

    swarmbench.register_algorithm("py-global-random", GlobalRandom)
    with pytest.raises(swarmbench.Error, match="check"):
        swarmbench.command("check", "py-global-random")
    out = capfd.readouterr().out
    assert "FAIL  determinism" in out or "fail  determinism" in out, out
