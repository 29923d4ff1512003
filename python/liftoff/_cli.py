"""The `liftoff` command of a pip-installed package: runs the program shipped in liftoff/bin/
with this Python for its plots and reports (docs/install.md)."""
import os
import sys


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    exe = os.path.join(here, "bin", "liftoff")
    if not os.access(exe, os.X_OK):
        sys.stderr.write("error: %s is missing: this liftoff package was not installed with pip install .\n" % exe)
        return 2
    env = dict(os.environ)
    env.setdefault("LIFTOFF_PYTHON", sys.executable)
    os.execve(exe, ["liftoff"] + sys.argv[1:], env)


if __name__ == "__main__":
    sys.exit(main())
