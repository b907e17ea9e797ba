"""`python3 -m swarmbench [--load FILE.py ...] COMMAND ARGS...`: the swarmbench command
line with the algorithms that FILE.py registers (swarmbench.register_algorithm at its top
level), so that `run`, `replay`, `report` and `check` see optimizers written in Python.
Each FILE is run as a module named after it, so its `if __name__ == "__main__":` part
does not run."""
import importlib.util
import os
import sys

import swarmbench


def main(argv):
    args = list(argv)
    while args and args[0].startswith("--load"):
        flag = args.pop(0)
        path = flag.split("=", 1)[1] if "=" in flag else (args.pop(0) if args else "")
        if not path.endswith(".py") or not os.path.isfile(path):
            print(f"swarmbench: error: --load: '{path}' is not a Python file (FILE.py)", file=sys.stderr)
            return 2
        name = os.path.splitext(os.path.basename(path))[0]
        spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module  # its classes are then named name.Class, as when run as a script
        sys.path.insert(0, os.path.dirname(os.path.abspath(path)))
        spec.loader.exec_module(module)
    if not args:
        args = ["--help"]
    try:
        swarmbench.command(*args)
    except swarmbench.Error as e:
        print(f"swarmbench: error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt as e:
        print(f"swarmbench: {e}", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
