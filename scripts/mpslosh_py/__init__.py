"""mpslosh's Python side: reading run folders, signal metrics, linear theory and figures.

  readers  probes.csv, summary.json, case_resolved.yaml, fields_index.csv and the HDF5 files
           (standard library at import: check_run.py uses it under any python3)
  metrics  period peaks, binned RMS differences, lags, least-squares harmonics, running means,
           crossings and extrema (numpy)
  theory   linear potential-flow sloshing in a rectangular tank (numpy)
  plots    the figures of validate.py, plot_probes.py, plot_runs.py and sweep.py (matplotlib)
  cli      mpslosh-post: the scripts beside this folder as subcommands (standard library)

The scripts beside this folder import it (`from mpslosh_py import readers`): Python puts a
script's own folder first on the import path, so they need no install. pyproject.toml installs the
package and mpslosh-post (pip install -e .). Checked by tests/python/test_mpslosh_py.py (pytest,
ctest python-mpslosh-py).
"""
