"""Starting mpslosh under mpirun: the one place that knows Open MPI's environment and command line.

Standard library only (check_run.py and check_output.py run it under ctest with any python3).
"""
import os
import subprocess

# Open MPI refuses to run as root without these (the CI machines and this project's containers run as root)
_AS_ROOT = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1"}


def mpi_env(shared=False):
    """The environment for mpirun. shared=True for tests that run beside others on few cores: more
    ranks than cores are allowed (--oversubscribe), and an idle rank yields its core instead of
    busy-waiting (a timing wants neither: benchmarks leave shared off)."""
    env = dict(os.environ, **_AS_ROOT)
    if shared:
        env.update(OMPI_MCA_rmaps_base_oversubscribe="1", OMPI_MCA_mpi_yield_when_idle="1")
    return env


def mpirun_command(exe, ranks, args=(), mpirun="mpirun", oversubscribe=None):
    """[mpirun, -np, N, exe, *args]; --oversubscribe when asked, or (None) when N exceeds the cores."""
    if oversubscribe is None:
        oversubscribe = ranks > (os.cpu_count() or 1)
    return [mpirun, *(["--oversubscribe"] if oversubscribe else []), "-np", str(ranks), exe, *args]


def run_mpslosh(exe, ranks, args=(), mpirun="mpirun", shared=False, timeout=None, log=None):
    """Runs mpslosh and waits: with `log` (an open file) its output goes there, else it is captured
    (text). A run that outlives `timeout` seconds is returned with status -9 and says so on stderr."""
    cmd = mpirun_command(exe, ranks, args, mpirun)
    output = {"stdout": log, "stderr": subprocess.STDOUT} if log else {"capture_output": True, "text": True}
    try:
        return subprocess.run(cmd, timeout=timeout, env=mpi_env(shared), **output)
    except subprocess.TimeoutExpired:
        return subprocess.CompletedProcess(cmd, -9, "", f"hung: no exit within {timeout} s")
