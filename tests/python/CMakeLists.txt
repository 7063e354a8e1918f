# scripts/mpslosh_py (readers, metrics, theory, plots, the mpslosh-post command) on small synthetic
# inputs with analytic answers, under pytest. Debian's python3: pytest, numpy, h5py, matplotlib
# (scripts/install-deps.sh). No executable needed, nor pip install -e . (pyproject.toml). Run in the
# build tree, without pytest's cache, so that nothing is left in the source tree.
add_test(NAME python-mpslosh-py
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_mpslosh_py.py
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python-mpslosh-py PROPERTIES LABELS "unit;python" TIMEOUT 120)
