"""mpslosh-post: the post-processing scripts (scripts/*.py) as subcommands of one command.

usage: mpslosh-post SUBCOMMAND [ARGS ...]     (or: python3 -m mpslosh_py.cli SUBCOMMAND [ARGS ...])
       mpslosh-post SUBCOMMAND --help         the script's own help

A subcommand runs its script as `/usr/bin/python3 scripts/SCRIPT.py ARGS` does: by path (runpy, as
__main__, with the scripts' folder first on the import path), so each script keeps its own argument
parsing, help, output and exit status. The scripts are found beside this package, in the checkout
that `pip install -e .` (pyproject.toml) points at; a non-editable install has no scripts to run.
"""
import ast
import os
import re
import runpy
import sys
import textwrap

SCRIPTS_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# subcommand: script in SCRIPTS_DIR (paraview_read.py is left out: pvpython runs it, for check_output.py;
# snapshot needs a python3 that imports paraview, Debian's python3-paraview)
COMMANDS = {
    "validate": "validate.py",
    "plot": "plot_probes.py",
    "compare": "compare_impacts.py",
    "estimate": "estimate.py",
    "sweep": "sweep.py",
    "study-table": "study_table.py",
    "check-run": "check_run.py",
    "still-water": "still_water.py",
    "extrema": "extrema.py",
    "plot-runs": "plot_runs.py",
    "plot-energy": "plot_energy.py",
    "plot-fields": "plot_fields.py",
    "plot-impacts": "plot_impacts.py",
    "pressure-profile": "pressure_profile.py",
    "lattice-stability": "lattice_stability.py",
    "check-output": "check_output.py",
    "snapshot": "paraview_snapshot.py",
    "summary": "summary_value.py",
    "make-impact-reference": "make_impact_reference.py",
    "make-spheric10-motion": "make_spheric10_motion.py",
    "make-surge-pulse-motion": "make_surge_pulse_motion.py",
}


def script_path(command):
    return os.path.join(SCRIPTS_DIR, COMMANDS[command])


def summary(path):
    """A script's docstring (read, not imported) to its first full stop or colon (not a key's: `a.b: c`)."""
    try:
        with open(path, encoding="utf-8") as f:
            doc = ast.get_docstring(ast.parse(f.read())) or ""
    except (OSError, SyntaxError):
        return "(not found)"
    first = " ".join(doc.split("\n\n")[0].split())
    first = re.split(r"\.\s+(?=[A-Z])", first)[0]
    for colon in re.finditer(r":\s", first):
        if not re.search(r"[._/]", first[:colon.start()].rsplit(" ", 1)[-1]):
            return first[:colon.start()]
    return first.rstrip(".")


USAGE = "usage: mpslosh-post SUBCOMMAND [ARGS ...]"


def usage():
    width = max(len(c) for c in COMMANDS) + 2
    lines = [USAGE, "",
             "mpslosh's post-processing: each subcommand runs a script of " + SCRIPTS_DIR + ";",
             "`mpslosh-post SUBCOMMAND --help` shows that script's own help.", "", "subcommands:"]
    for command, script in COMMANDS.items():
        lines += textwrap.wrap(f"{summary(script_path(command))} ({script})", 100, break_long_words=False,
                               break_on_hyphens=False, initial_indent="  " + command.ljust(width),
                               subsequent_indent=" " * (2 + width))
    return "\n".join(lines)


def run(command, args):
    """Run the script of `command` with arguments `args` as its __main__; its exit status, 0 if it returns."""
    path = script_path(command)
    if not os.path.isfile(path):
        sys.exit(f"mpslosh-post: {path} not found: mpslosh-post runs the scripts of a checkout; "
                 "install it from the repository root with pip install -e . (pyproject.toml)")
    saved_argv, saved_path = sys.argv[:], sys.path[:]
    sys.argv = [path] + list(args)
    sys.path.insert(0, SCRIPTS_DIR)  # what python3 SCRIPT.py puts first: the scripts import each other
    try:
        runpy.run_path(path, run_name="__main__")
    finally:
        sys.argv, sys.path[:] = saved_argv, saved_path
    return 0


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv and argv[0] in COMMANDS:
        return run(argv[0], argv[1:])
    if argv and argv[0] in ("-h", "--help"):
        print(usage())
        return 0
    problem = f"unknown subcommand {argv[0]!r}" if argv else "a subcommand is needed"
    print(f"{USAGE}\nmpslosh-post: error: {problem} (mpslosh-post --help lists them)", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
