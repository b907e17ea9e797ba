"""Optimizers written in Python, registered beside the C++ ones and metered alike."""
import hashlib
import inspect
import math
import os
import sys


from . import _core
from ._core import Error


REGISTERED = set()  # the names registered from Python in this process


class Param:
    """One parameter of a Python algorithm: its default, and what it may be.

    The kind follows the default: a bool is a flag, an int an integer, a float a real
    number (each within the closed `range`, unbounded when None), a str one of `choices`.
    The factory is called with each parameter as that Python type.
    """

    def __init__(self, default, range=None, choices=None, description=""):
        self.default, self.range, self.choices, self.description = default, range, choices, description

    def declaration(self, algorithm, name):
        """(name, kind, default, lo, hi, choices, description) for the registry."""
        field = f"{algorithm}.{name}"
        d = self.default
        if isinstance(d, bool):
            return (name, "flag", float(d), 0.0, 1.0, [], self.description)
        if isinstance(d, str):
            choices = [str(c) for c in (self.choices or [])]
            if d not in choices:
                raise Error(f"{field}: the default '{d}' is not one of its choices {choices}")
            return (name, "choice", float(choices.index(d)), 0.0, float(len(choices) - 1), choices, self.description)
        if self.choices is not None:
            raise Error(f"{field}: choices need a str default (a choice's name)")
        if not isinstance(d, (int, float)):
            raise Error(f"{field}: a default of type {type(d).__name__}; allowed bool, int, float or str")
        lo, hi = self.range if self.range is not None else (-math.inf, math.inf)
        if not (lo <= d <= hi):
            raise Error(f"{field}: the default {d} is out of its range [{lo}, {hi}]")
        return (name, "integer" if isinstance(d, int) else "real", float(d), float(lo), float(hi), [], self.description)


def _identity(factory):
    """What provenance records of a Python algorithm: its qualified name, and the
    SHA-256 of the file that defines it (replay refuses a database made by another)."""
    target = getattr(factory, "make", factory) if isinstance(factory, AskTell) else factory
    module = getattr(target, "__module__", None) or "__main__"
    try:
        source = inspect.getsourcefile(target)
        with open(source, "rb") as f:
            digest = hashlib.sha256(f.read()).hexdigest()
    except (TypeError, OSError):
        source, digest = None, ""  # defined where no file holds it (python3 -c, a REPL)
    # A script's classes are named by its file, as `python3 -m swarmbench --load` names them.
    shown = os.path.splitext(os.path.basename(source))[0] if module == "__main__" and source else module
    name = f"python:{shown}.{getattr(target, '__qualname__', type(target).__name__)}"
    version = str(getattr(sys.modules.get(module), "__version__", "0"))
    return name, version, digest


def register_algorithm(name, factory, params=None, description=None, version=None):
    """Registers a Python optimizer as algorithm `name`, for simulate(), run() and every
    command run through this process.

    `factory(**params)` returns an object with `minimize(evaluator, warm_start, rng)`:
    at each decision it searches `evaluator` (a swarmbench.Evaluator, which meters every
    question against the decision's budget) starting from the columns of `warm_start`,
    drawing randomness only from `rng` (a numpy.random.Generator seeded from the run's
    seed). Its answer is the best point it evaluated. An optional `check_budget(budget)`
    raises ValueError when its settings cannot work within `budget` evaluations.
    `params` maps each parameter's name to a Param (or a bare default).
    """
    if not callable(factory):
        raise Error(f"{name}: the factory is a {type(factory).__name__}, not a class or function")
    declared = []
    for pname, p in (params or {}).items():
        declared.append((p if isinstance(p, Param) else Param(p)).declaration(name, str(pname)))
    identity, module_version, digest = _identity(factory)
    if description is None:
        doc = inspect.getdoc(factory.make if isinstance(factory, AskTell) else factory) or ""
        description = doc.strip().splitlines()[0] if doc.strip() else f"a Python optimizer ({identity})"
    _core.register_python_algorithm(name, factory, declared, description, identity,
                                    str(version) if version is not None else module_version, digest)
    REGISTERED.add(name)


class AskTell:
    """Hosts an optimizer that proposes and is told (Nevergrad-style) as a minimize().

    `make(lower, upper, rng, **params)` returns an object with `ask()`, giving candidates
    of shape (dimension,) or (dimension, m), and `tell(X, f)`, told the candidates that
    were evaluated (columns) and their values. Each decision makes a fresh one, tells it
    the warm start's values, then asks and tells until the budget is spent.

        swarmbench.register_algorithm("my-es", swarmbench.AskTell(MyEs), params={...})
    """

    def __init__(self, make):
        if not callable(make):
            raise Error(f"AskTell: make is a {type(make).__name__}, not a class or function")
        self.make = make

    def __call__(self, **params):
        return _AskTellSearch(self.make, params)


class _AskTellSearch:
    def __init__(self, make, params):
        self.make, self.params = make, params

    def minimize(self, evaluator, warm_start, rng):
        import numpy as np  # only where arrays are made: `import swarmbench` works without NumPy
        opt = self.make(evaluator.lower, evaluator.upper, rng, **self.params)
        if warm_start.shape[1] > 0:
            f = evaluator.evaluate(warm_start)
            opt.tell(warm_start[:, : len(f)], f)
        while evaluator.remaining > 0:
            X = np.asarray(opt.ask(), dtype=float)
            X = X.reshape(X.shape[0], -1)
            if X.shape[1] == 0:
                raise Error("AskTell: ask() returned no candidate")
            f = evaluator.evaluate(X)
            opt.tell(X[:, : len(f)], f)
