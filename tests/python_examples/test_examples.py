"""examples/python as a user runs them: each script in its own python3, then the command
line over its database. Run by ctest (test `python_examples`)."""
import os
import sqlite3
import subprocess
import sys

import pytest

SOURCE = os.environ["SWARMBENCH_SOURCE_DIR"]
BIN = os.environ["SWARMBENCH_BIN"]
EXAMPLES = os.path.join(SOURCE, "examples", "python")


def python(*args, **kw):
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, **kw)


@pytest.fixture(scope="module")
def random_search(tmp_path_factory):
    out = tmp_path_factory.mktemp("random-search")
    r = python(os.path.join(EXAMPLES, "random_search.py"), out)
    assert r.returncode == 0, r.stderr
    return out, r


def test_random_search_runs_table1s_worlds_within_the_budget(random_search):
    out, r = random_search
    db = out / "random-search.db"
    with sqlite3.connect(f"file:{db}?mode=ro", uri=True) as c:
        per_algorithm = dict(c.execute("SELECT v.algorithm, count(*) FROM runs JOIN tasks t USING (task_id) "
                                       "JOIN variants v ON v.variant = t.variant GROUP BY v.algorithm"))
        problems = c.execute("SELECT count(DISTINCT problem) FROM conditions").fetchone()[0]
        over = c.execute("SELECT count(*), sum(s.evaluations + c.screen_cost * s.screen_calls > "
                         "c.budget_per_robot * c.robots) FROM steps s JOIN tasks t USING (task_id) "
                         "JOIN conditions c ON c.condition = t.condition WHERE s.evaluations IS NOT NULL").fetchone()
        plugin = c.execute("SELECT DISTINCT plugin, version FROM plugin_runs").fetchall()
    assert problems == 25 and per_algorithm == {"np-random-search": 50, "hbmo-tabu": 50, "aco": 50, "pso": 50}
    assert over[0] > 10000 and over[1] == 0  # every decision's evaluations and screens within its budget
    assert plugin == [("python:random_search.RandomSearch", "1.0")]
    assert " 0 over their budget" in r.stdout
    assert (out / "random-search-report" / "index.html").is_file()
    assert (out / "random-search-report" / "random-search" / "claims.md").is_file()


def test_the_command_line_reads_it_with_the_registration(random_search, tmp_path):
    out, _ = random_search
    db = str(out / "random-search.db")
    load = ["-m", "swarmbench", "--load", os.path.join(EXAMPLES, "random_search.py")]
    r = python(*load, "replay", db, "0")
    assert r.returncode == 0 and "values bitwise equal" in r.stdout, r.stderr
    r = python(*load, "report", db, "-o", tmp_path / "report")
    assert r.returncode == 0 and (tmp_path / "report" / "index.md").is_file(), r.stderr
    r = subprocess.run([BIN, "report", db, "-o", tmp_path / "plain"], capture_output=True, text=True)
    assert r.returncode == 1 and "python3 -m swarmbench --load FILE.py report" in r.stderr, r.stderr
    assert not (tmp_path / "plain").exists()


@pytest.mark.parametrize("example,algorithm", [("random_search.py", "np-random-search"), ("de.py", "np-de")])
def test_the_examples_pass_the_contract_check(example, algorithm):
    r = python("-m", "swarmbench", "--load", os.path.join(EXAMPLES, example), "check", algorithm)
    assert r.returncode == 0 and "5 of 5 checks passed" in r.stdout, r.stdout + r.stderr


def test_de_through_ask_tell(tmp_path):
    r = python(os.path.join(EXAMPLES, "de.py"))
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("np-de") and "pagmo-de" in r.stdout


def test_the_sweep_plots_atpd_against_n(tmp_path):
    r = python(os.path.join(EXAMPLES, "sweep.py"), tmp_path)
    assert r.returncode == 0, r.stderr
    assert "n=3:" in r.stdout and "n=8:" in r.stdout
    png = tmp_path / "sweep-atpd.png"
    assert png.is_file() and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
