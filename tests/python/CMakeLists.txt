# scripts/mpslosh_py (readers, metrics, theory, plots) on small synthetic inputs with analytic
# answers. Debian's python3: numpy, h5py, matplotlib (scripts/install-deps.sh). No executable needed.
add_test(NAME python-mpslosh-py COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_mpslosh_py.py)
set_tests_properties(python-mpslosh-py PROPERTIES LABELS "unit;python" TIMEOUT 120)
