#!/usr/bin/python3
"""Checks of scripts/mpslosh_py (readers, metrics, theory, plots, the mpslosh-post command) on small
synthetic inputs with analytic answers (ctest python-mpslosh-py).

usage: /usr/bin/python3 -m pytest -q tests/python/test_mpslosh_py.py [-k NAME]
       (/usr/bin/python3 tests/python/test_mpslosh_py.py [PYTEST ARGS] runs the same)

Debian's python3 with pytest, numpy, h5py and matplotlib (scripts/install-deps.sh); a test whose
module is missing is reported as skipped. Each test writes into its own tmp_path. The package need
not be installed: scripts/ is put first on the import path, as for a script run directly.
"""
import json
import math
import os
import shutil
import subprocess
import sys

import pytest

np = pytest.importorskip("numpy")

SCRIPTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts")
sys.path.insert(0, SCRIPTS)
from mpslosh_py import cli, launch, metrics, plots, readers, theory  # noqa: E402


def write(folder, name, text):
    path = os.path.join(folder, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)
    return path


def near(a, b, tolerance):
    return abs(a - b) <= tolerance


# ---------------------------------------------------------------- readers

def probes_csv(tmp, folder, times, columns):
    """A probes.csv as mpslosh writes it (%.6f) into tmp/folder."""
    lines = ["time," + ",".join(columns)]
    for k, t in enumerate(times):
        lines.append(f"{t:.6f}," + ",".join(f"{values[k]:.6f}" for values in columns.values()))
    return write(tmp, os.path.join(folder, "probes.csv"), "\n".join(lines) + "\n")


def test_probe_columns_keep_names_order_and_values(tmp_path):
    path = probes_csv(tmp_path, "run_a", [0.002, 0.004, 0.006], {"Sensor1": [1.5, -2.25, 3.0], "gauge_left_m": [0.6, 0.61, 0.59]})
    for where in (path, os.path.dirname(path)):  # the file or its run folder
        c = readers.probe_columns(where)
        assert list(c) == ["time", "Sensor1", "gauge_left_m"], list(c)
        assert c["time"] == [0.002, 0.004, 0.006] and c["Sensor1"] == [1.5, -2.25, 3.0], c
    table = readers.probe_table(path)
    assert isinstance(table["gauge_left_m"], np.ndarray) and table["gauge_left_m"][1] == 0.61
    matrix = readers.probe_matrix(path)
    assert matrix.shape == (3, 3) and matrix[2, 0] == 0.006 and matrix[1, 1] == -2.25, matrix


def test_probe_matrix_of_a_header_only_file(tmp_path):
    path = write(tmp_path, "run_empty/probes.csv", "time,P\n")
    assert readers.probe_matrix(path).shape == (0, 2)
    assert readers.probe_columns(path) == {"time": [], "P": []}


def test_readers_import_without_numpy(tmp_path):
    # check_run.py reads probes.csv with a python3 that may have no numpy (ctest's Python3_EXECUTABLE)
    code = ("import sys; sys.path.insert(0, sys.argv[1]); from mpslosh_py import readers; "
            "readers.probe_columns(sys.argv[2]); readers.read_summary(sys.argv[3]); "
            "print(sorted(m for m in ('numpy', 'h5py', 'matplotlib') if m in sys.modules))")
    path = probes_csv(tmp_path, "run_b", [0.1], {"P": [1.0]})
    write(tmp_path, "run_b/summary.json", '{"case": "x"}')
    out = subprocess.run([sys.executable, "-c", code, SCRIPTS, path, os.path.dirname(path)],
                         capture_output=True, text=True, check=True).stdout.strip()
    assert out == "[]", out


def test_step_cost_of_a_summary(tmp_path):
    # 2 steps of 1000 fluid particles on 2 ranks: 0.3 s of stages (Output left out) is 150 us a
    # particle-step; 10 MB on the largest rank is 20.48 KB a particle
    run = os.path.dirname(write(tmp_path, "run_cost/summary.json", json.dumps({
        "steps": 2, "fluid_particles": 1000, "ranks": 2, "peak_rss_mb_max_rank": 10.0, "ksp_iterations_mean": 7.5,
        "stage_seconds_max_rank": {"Pressure": 0.2, "Neighbors": 0.1, "Output": 5.0}})))
    c = readers.step_cost(run)
    assert math.isclose(c["us_per_particle_step"], 150.0) and math.isclose(c["kb_per_particle"], 20.48), c
    assert c["ksp_iterations"] == 7.5 and math.isclose(c["pressure_share"], 2 / 3), c


def test_read_resolved_and_excitation_omega(tmp_path):
    path = write(tmp_path, "resolved.yaml",
                 "# x\ntank: {length: 0.8, width: 0.35, height: 0.5}\nfluid:\n  box: [0, 0, 0, 0.8, 0.35, 0.25]\n"
                 "motion:\n  center: [0.4, 0.175, 0.25]\n  surge: {amplitude: 0, omega: 1, phase: 0}\n"
                 "  sway: {amplitude: 0.01, omega: 3.772, phase: 0}\n"
                 "gauges:\n  wall: [0, 0.175]\nrestart: false\noutput: {dir: out/x, every: 0}\n")
    c = readers.read_resolved(path)
    assert c["tank"]["length"] == 0.8 and c["fluid"]["box"][5] == 0.25, c
    assert c["motion"]["sway"]["omega"] == 3.772 and c["gauges"]["wall"] == [0.0, 0.175], c
    assert c["restart"] is False and c["output"]["dir"] == "out/x", c
    assert readers.excitation_omega(c) == 3.772  # surge has no amplitude: the first DOF with one
    assert readers.excitation_omega({"motion": {"file": "m.csv"}}) is None


def test_read_resolved_reads_exponents_as_numbers_and_drops_comments(tmp_path):
    # mpslosh writes 1e-06 (no dot), which YAML 1.1 alone reads as a string; a comment after a
    # value is no part of it (study_table.py reads particles.spacing through this)
    pytest.importorskip("yaml")
    path = write(tmp_path, "resolved_e.yaml", "# resolved\nparticles:\n  spacing: 0.004  # l0\nfluid:\n  viscosity: 8.96e-07\n"
                 "ppe:\n  ksp_rtol: 1e-06\n  pc_hypre_boomeramg_coarsen_type: PMIS\noutput:\n  frame: earth\n"
                 "# ppe options the solver had not read when it was set up (misspelled?): ksp_x\n")
    c = readers.read_resolved(path)
    assert c["particles"]["spacing"] == 0.004 and c["fluid"]["viscosity"] == 8.96e-07, c
    assert c["ppe"]["ksp_rtol"] == 1e-06 and isinstance(c["ppe"]["ksp_rtol"], float), c
    assert c["ppe"]["pc_hypre_boomeramg_coarsen_type"] == "PMIS" and c["output"]["frame"] == "earth", c


def test_read_summary_refuses_what_json_has_no_name_for(tmp_path):
    # mpslosh writes a figure that is not finite as null; Python's json alone would take NaN
    run = os.path.dirname(write(tmp_path, "run_nan/summary.json", '{"max_velocity": NaN}'))
    with pytest.raises(ValueError, match="not JSON"):
        readers.read_summary(run)
    write(tmp_path, "run_nan/summary.json", '{"max_velocity": null}')
    assert readers.read_summary(run)["max_velocity"] is None


def test_summary_value_prints_one_figure(tmp_path, capsys):
    import summary_value  # scripts/summary_value.py, which slurm/site.sh runs
    run = os.path.dirname(write(tmp_path, "run_s/summary.json", '{"steps": 12, "completed": false, "stages": {"a": 1}}'))
    for key, printed in (("steps", "12\n"), ("completed", "false\n"), ("stages", ""), ("absent", "")):
        summary_value.main([run, key])
        assert capsys.readouterr().out == printed, key
    write(tmp_path, "run_s/summary.json", '{"steps": NaN}')  # not JSON: nothing, exit 0
    summary_value.main([run, "steps"])
    assert capsys.readouterr().out == ""


def test_mpirun_command_and_environment():
    cores = os.cpu_count() or 1
    assert launch.mpirun_command("mpslosh", 1, ["c.yaml", "-force"]) == ["mpirun", "-np", "1", "mpslosh", "c.yaml", "-force"]
    assert launch.mpirun_command("mpslosh", cores + 1)[1] == "--oversubscribe"  # more ranks than cores
    assert "--oversubscribe" not in launch.mpirun_command("mpslosh", cores + 1, oversubscribe=False)
    assert launch.mpirun_command("x", 2, mpirun="/usr/bin/mpiexec")[0] == "/usr/bin/mpiexec"
    quiet, shared = launch.mpi_env(), launch.mpi_env(shared=True)
    assert quiet["OMPI_ALLOW_RUN_AS_ROOT"] == "1" and quiet["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] == "1"
    assert "OMPI_MCA_mpi_yield_when_idle" not in quiet or os.environ.get("OMPI_MCA_mpi_yield_when_idle")
    assert shared["OMPI_MCA_mpi_yield_when_idle"] == "1" and shared["OMPI_MCA_rmaps_base_oversubscribe"] == "1"


def test_run_mpslosh_reports_a_hung_run(tmp_path):
    fake = write(tmp_path, "fake_mpirun", "#!/bin/sh\necho \"$@\"\nsleep 5\n")
    os.chmod(fake, 0o755)
    result = launch.run_mpslosh("mpslosh", 1, ["c.yaml"], mpirun=fake, timeout=0.5)
    assert result.returncode == -9 and "hung" in result.stderr, result
    write(tmp_path, "fake_mpirun", "#!/bin/sh\necho \"$@\"\n")
    done = launch.run_mpslosh("mpslosh", 1, ["c.yaml"], mpirun=fake, timeout=10)
    assert done.returncode == 0 and done.stdout.split() == ["-np", "1", "mpslosh", "c.yaml"], done


def test_read_run(tmp_path):
    probes_csv(tmp_path, "run_c", [0.5, 1.0], {"P": [10.0, 20.0]})
    write(tmp_path, "run_c/summary.json", '{"case": "free_decay_coarse", "spacing": 0.025}')
    write(tmp_path, "run_c/case_resolved.yaml", "gravity: 9.81\n")
    data, summary, config = readers.read_run(os.path.join(tmp_path, "run_c"))
    assert list(data) == ["time", "P"] and data["P"][1] == 20.0
    assert summary["spacing"] == 0.025 and config["gravity"] == 9.81


def test_fields_and_checkpoint(tmp_path):
    h5py = pytest.importorskip("h5py")
    run = os.path.join(tmp_path, "run_d")
    os.makedirs(os.path.join(run, "fields"))
    write(tmp_path, "run_d/fields_index.csv", "time,step,step_file,walls_file\n0,0,fields/s0.h5,fields/w0.h5\n"
          "0.05,25,fields/s1.h5,fields/w0.h5\n")
    with h5py.File(os.path.join(run, "fields/s1.h5"), "w") as h5:
        h5["/fluid/position"] = np.arange(6.0).reshape(2, 3)
        h5["/fluid/pressure"] = np.array([1.0, 2.0])
        for k, v in (("rotation", np.eye(3).ravel()), ("translation", np.zeros(3)), ("center", np.ones(3))):
            h5["/tank/" + k] = v
    with h5py.File(os.path.join(run, "fields/w0.h5"), "w") as h5:
        h5["/wall/position"] = np.zeros((4, 3))
    rows = readers.fields_index(run)
    assert [r["time"] for r in rows] == ["0", "0.05"] and rows[1]["step_file"] == "fields/s1.h5", rows
    fluid, p_fluid, wall, p_wall, pose = readers.output_fields(run, rows[1])
    assert fluid.shape == (2, 3) and list(p_fluid) == [1.0, 2.0] and wall.shape == (4, 3) and p_wall is None
    assert list(pose["center"]) == [1.0, 1.0, 1.0]
    checkpoint = os.path.join(run, "checkpoint.h5")
    with h5py.File(checkpoint, "w") as h5:
        h5["/particles/id"] = np.array([7, 3, 5])
        h5["/particles/pressure"] = np.array([70.0, 30.0, 50.0])
        for k in ("position", "velocity"):
            h5["/particles/" + k] = np.arange(9.0).reshape(3, 3)
        h5["/particles/kind"] = np.array([0, 1, 0], dtype=np.uint8)
    state = readers.checkpoint_particles(checkpoint)
    assert list(state["id"]) == [3, 5, 7] and list(state["pressure"]) == [30.0, 50.0, 70.0], state  # by id
    assert list(state["position"][0]) == [3.0, 4.0, 5.0]


# ---------------------------------------------------------------- metrics: peaks and envelopes

def test_period_peaks_of_a_sine():
    # y = (1 + 0.1 k) sin(2 pi t / T) in period k: the peak at T/4 of every period (a sample), its height known
    T, dt = 1.2, 0.001
    t = np.arange(0, 5.3, dt)
    y = (1 + 0.1 * np.floor(t / T)) * np.sin(2 * math.pi * t / T)
    peaks = metrics.period_peaks(t, y, T)
    assert len(peaks) == 4, peaks  # complete periods in 5.3 s
    for k, p in enumerate(peaks):
        assert near(p["time_s"], k * T + T / 4, dt), p
        assert near(p["peak"], 1 + 0.1 * k, 1e-6), p
        assert p["window_s"] == [round(k * T, 4), round((k + 1) * T, 4)], p
    starts = [m[0] for m in metrics.period_maxima(t, y, T, start=0.3)]
    assert np.allclose(starts, [0.3, 1.5, 2.7, 3.9], atol=1e-12), starts
    s = metrics.peak_summary(t, y, T)
    assert near(s["mean_of_peaks"], 1.15, 1e-6) and near(s["mean_of_peaks_after_first"], 1.2, 1e-6), s
    assert near(metrics.mean_period_peak(t, y, T), 1.2, 1e-6)
    assert metrics.peak_summary(t, y, None)["mean_of_peaks"] is None
    assert math.isnan(metrics.mean_period_peak(t[:1000], y[:1000], T))  # no period after the first


def test_crests_centred_on_the_reference_not_on_period_windows():
    # crests 1.45 s apart, the period windows 1.3 s (Faltinsen's gauge beats): crest 3 at 4.0 s
    # lies beyond [2.6, 3.9), whose largest sample is crest 2's falling flank at 2.6 s
    T, dt = 1.3, 0.002
    t = np.arange(0, 5.0, dt)
    y = 0.1 * np.cos(2 * math.pi * (t - 1.1) / 1.45)
    crests = metrics.centred_crests(t, y, T)
    assert np.allclose([c[0] for c in crests], [1.1, 2.55, 4.0], atol=dt), crests
    windowed = [m[1] for m in metrics.period_maxima(t, y, T)]
    assert near(windowed[2], 2.6, dt), windowed  # the flank the centred crests avoid
    run = 0.12 * np.cos(2 * math.pi * (t - 1.15) / 1.45)  # 0.05 s late, 20 % high
    rows = metrics.crests_against(t, run, t[::25], y[::25], T)  # a sparse reference, as digitised
    assert len(rows) == 3, rows
    for row in rows:
        assert near(row["time_s"] - row["reference_time_s"], 0.05, 2 * dt), row
        assert near(row["relative_error"], 0.2, 0.005), row


def test_crests_of_a_record_cut_by_its_ends():
    # crests at k T; a record from 0.1 T to 2.3 T holds those at T and 2 T, the window of 2 T
    # (to 2.5 T) cut by the end: whole_window=True finds T only, whole_window=False both; the
    # first sample (a falling flank, the largest of its cut window) never counts
    T, dt = 1.0, 0.002
    t = np.arange(0.1, 2.3 + 1e-9, dt)
    y = np.cos(2 * math.pi * t / T)
    assert np.allclose([c[0] for c in metrics.centred_crests(t, y, T)], [1.0], atol=dt)
    assert np.allclose([c[0] for c in metrics.centred_crests(t, y, T, whole_window=False)], [1.0, 2.0], atol=dt)
    # a record that ends on a rising flank (2.8 T): its last sample, the largest of its cut window, does not count
    t = np.arange(0.1, 2.8 + 1e-9, dt)
    y = np.cos(2 * math.pi * t / T)
    crests = metrics.centred_crests(t, y, T, whole_window=False)
    assert np.allclose([c[0] for c in crests], [1.0, 2.0], atol=dt), crests
    rows = metrics.crests_against(t, 1.5 * y, t, y, T, whole_window=False)
    assert len(rows) == 2 and all(near(r["relative_error"], 0.5, 1e-9) for r in rows), rows


def test_rms_at_reference_points():
    # a run on a fine grid against sparse points: the run interpolated at them, only those in [t0, t1]
    t = np.linspace(0, 10, 10001)
    t_ref = np.array([0.5, 2.0, 3.3, 7.1, 9.5])
    y_ref = np.array([1.0, -1.0, 2.0, 0.5, 100.0])
    run = 2.0 * t
    inside = t_ref <= 8.0
    expected = math.sqrt(np.mean((2.0 * t_ref[inside] - y_ref[inside]) ** 2))
    assert near(metrics.rms_at_points(t, run, t_ref, y_ref, 0.0, 8.0), expected, 1e-9)
    assert near(metrics.rms_at_points(t, run, t_ref, y_ref, 1.0, 3.3), math.sqrt((5.0 ** 2 + 4.6 ** 2) / 2), 1e-9)
    assert metrics.rms_at_points(t, run, t_ref, y_ref, 4.0, 5.0) is None


def test_mean_half_range_and_high_frequency_rms():
    T, dt = 1.4, 0.002
    t = np.arange(0, 8, dt)
    slow = 300 * np.sin(2 * math.pi * t / T)
    # a 0.05 s moving average attenuates a sine by sinc(pi 0.05 / T)
    x = math.pi * 0.05 / T
    assert near(metrics.mean_half_range(t, slow, T), 300 * math.sin(x) / x, 1.0), metrics.mean_half_range(t, slow, T)
    assert metrics.high_frequency_rms(t, slow, T) < 3  # 1 % of the amplitude: what a 0.1 s mean leaves
    rough = slow + 20 * np.where(np.arange(len(t)) % 2 == 0, 1.0, -1.0)  # +-20 at every other sample
    assert near(metrics.high_frequency_rms(t, rough, T), 20, 0.5), metrics.high_frequency_rms(t, rough, T)
    assert near(metrics.mean_half_range(t, rough, T), metrics.mean_half_range(t, slow, T), 1.0)
    start_up = np.where(t < T, 2.0, 1.0) * slow  # the first period is left out
    assert near(metrics.mean_half_range(t, start_up, T), metrics.mean_half_range(t, slow, T), 1e-9)


def test_running_means():
    t = np.arange(0, 1, 0.01)
    assert metrics.window_samples(t, 0.2, 3) == 20 and metrics.window_samples(t, 0.001, 3) == 3
    line = 2.0 * t + 1.0
    smooth = metrics.running_mean(t, line, 0.2)  # 21 samples
    assert np.all(np.isnan(smooth[:10])) and np.all(np.isnan(smooth[-10:])) and not np.isnan(smooth[10:-10]).any()
    assert np.allclose(smooth[10:-10], line[10:-10])  # a centred mean keeps a straight line
    same = metrics.moving_average(np.ones(10), 3)
    assert np.allclose(same, [2 / 3] + [1.0] * 8 + [2 / 3]), same  # zero-padded ends


def test_gridded_running_mean_of_an_unevenly_sampled_line_and_a_dry_offset():
    # a line sampled at a varying step, as a Courant-limited run's probes are: the gridded mean
    # keeps it away from the zero-padded ends; the offset is the mean over the window before `at`
    t = np.cumsum(np.r_[0.0, np.where(np.arange(400) % 2, 1e-3, 3e-3)])
    line = 5.0 * t - 2.0
    grid, mean = metrics.gridded_running_mean(t, line, 0.1, 0.7, 0.005)
    assert len(grid) == 6000 and near(grid[1] - grid[0], 1e-4, 1e-12), (len(grid), grid[:2])
    inner = slice(50, -50)
    # an even window (50 samples) is centred half a grid step early: the mean is the line there
    expected = 5.0 * (grid[inner] - 0.5e-4) - 2.0
    assert np.allclose(mean[inner], expected, atol=1e-9), np.max(np.abs(mean[inner] - expected))
    _, raw = metrics.gridded_running_mean(t, line, 0.1, 0.7, 0.0)  # no width: as interpolated
    assert np.allclose(raw, 5.0 * grid - 2.0)
    step = np.where(t < 0.6, -100.0, 2000.0)  # dry at -100 Pa, then an impact
    assert near(metrics.offset_before(t, step, 0.7), -100.0, 1e-12)  # over [0.1, 0.55]: dry only
    assert -100.0 < metrics.offset_before(t, step, 0.9) < 2000.0  # over [0.3, 0.75]: both


def test_spheric_reference_splits_the_envelopes(tmp_path):
    folder = os.path.join(tmp_path, "validation", "spheric-test10-roll-sloshing")
    rows = "\n".join(f"{0.0025 * k:.4f},{(100.0 if k % 2 == 0 else -100.0) + k},{1 if k % 2 == 0 else 0}" for k in range(8))
    write(tmp_path, os.path.join(folder, "exp_pressure_sensor1_lateral_water_1x_time_sorted.csv"),
          "# a comment\n# another\ntime_s,pressure_Pa,even_row\n" + rows + "\n")
    ref = readers.spheric_reference(os.path.join(tmp_path, "validation"))
    assert ref["rows"].shape == (8, 3) and ref["upper"].shape == (4, 3) and ref["lower"].shape == (4, 3)
    assert np.all(ref["upper"][:, 2] == 1) and np.all(ref["lower"][:, 2] == 0)
    # the midline at the upper envelope's times: (100 + k) and the lower envelope interpolated
    # between its neighbours (-100 + k -/+ 1), whose mean is -100 + k: the midline is k
    assert np.allclose(ref["midline"][1:, 1], ref["upper"][1:, 0] / 0.0025), ref["midline"]
    assert [t for t, _ in readers.SPHERIC_IMPACTS] == [2.375, 4.067, 5.672, 7.303]


def test_local_extrema_of_a_sine():
    T, dt = 0.8, 0.001
    t = np.arange(0, 4, dt)
    y = np.sin(2 * math.pi * t / T)
    times, values = metrics.local_extrema(t, y, 200, np.max)
    assert np.allclose(times, [T / 4 + k * T for k in range(5)], atol=dt), times
    assert np.allclose(values, 1.0, atol=1e-5)
    times, _ = metrics.local_extrema(t, y, 200, np.min)
    assert np.allclose(times, [3 * T / 4 + k * T for k in range(4)], atol=dt), times


def test_local_extrema_count_a_flat_crest_once():
    # two adjacent samples that tie at every crest: one extremum each, at the first of the two
    t = np.arange(0, 4, 0.001)
    y = np.sin(2 * math.pi * t / 0.8)
    y = np.round(y, 3)  # plateaus of equal samples at the crests and troughs
    times, values = metrics.local_extrema(t, y, 200, np.max)
    assert len(times) == 5, times
    assert np.allclose(np.diff(times), 0.8, atol=0.01), times
    assert np.allclose(values, 1.0)
    times, _ = metrics.local_extrema(t, y, 200, np.min)
    assert len(times) == 5, times  # the last trough's plateau starts before the end margin
    assert np.allclose(np.diff(times), 0.8, atol=0.01), times


def test_impact_figures_of_a_triangular_pulse():
    # 1000 Pa at 2.0005 s falling to 0 at +-10 ms, sampled every 1 ms off the 5 ms bin edges:
    # impulse 10 Pa s at its apex; the bin [2.000, 2.005) holds 1000, 900, ..., 600 (mean 800),
    # the one before it 550, ..., 950 (750)
    t = 1.9005 + 0.001 * np.arange(200)
    p = np.maximum(0.0, 1000.0 * (1 - np.abs(t - 2.0005) / 0.01))
    f = metrics.impact_figures(t, p, 1.95, 2.05)
    assert math.isclose(f["impulse"], 10.0, rel_tol=1e-9) and math.isclose(f["centroid"], 2.0005, rel_tol=1e-9), f
    assert math.isclose(f["envelope"], 800.0) and math.isclose(f["envelope_at"], 2.0025), f
    assert f["peak"] == 1000.0 and math.isclose(f["peak_at"], 2.0005), f
    late = metrics.impact_figures(t, p, 2.001, 2.05)  # the window cuts the rise off
    assert math.isclose(late["peak"], 900.0) and late["impulse"] < 5.0, late


def test_upward_crossings():
    T = 1.166
    t = np.linspace(0, 8 * T, 8001)  # whole periods: the mean is 0
    period, crossings = metrics.upward_crossing_period(t, np.sin(2 * math.pi * (t - 0.3) / T))
    assert near(period, T, 1e-4), period
    assert np.allclose(crossings, [0.3 + k * T for k in range(8)], atol=1e-4), crossings


def test_noisy_decay_period():
    # a decaying oscillation of period 1.166 s buried in particle-like noise: the raw crossings are
    # far too many; the 0.2 s running mean with 10 % hysteresis finds the period within 1 %
    rng = np.random.default_rng(1)
    t = np.arange(0, 6, 0.002)
    y = 200 * np.exp(-0.7 * t / 1.166) * np.sin(2 * math.pi * t / 1.166) + rng.normal(0, 30, t.size)
    raw, _ = metrics.upward_crossing_period(t, y)
    assert raw < 0.5
    smooth = metrics.running_mean(t, y, 0.2)
    ok = np.isfinite(smooth)
    period, crossings = metrics.upward_crossing_period(t[ok], smooth[ok], hysteresis=0.1)
    assert near(period / 1.166, 1, 0.01), period
    assert 3 <= len(crossings) <= 5


# ---------------------------------------------------------------- metrics: against a reference

def test_fit_harmonics_recovers_amplitude_and_phase():
    t = np.linspace(0, 10, 5001)
    y = 2.0 + 0.5 * np.sin(3.0 * t + 0.3) + 0.2 * np.sin(5.0 * t - 2.0)
    fit = metrics.fit_harmonics(t, y, [3.0, 5.0])
    assert near(fit["mean"], 2.0, 1e-9)
    assert near(fit["omega_3.0000"]["amplitude"], 0.5, 1e-9), fit
    assert near(fit["omega_3.0000"]["phase_deg"], math.degrees(0.3), 1e-6), fit
    assert near(fit["omega_5.0000"]["amplitude"], 0.2, 1e-9), fit
    assert near(fit["omega_5.0000"]["phase_deg"], math.degrees(-2.0), 1e-6), fit


def test_binned_rms_differences():
    t = np.arange(0, 1, 0.001)
    y = np.sin(7 * t)
    assert near(metrics.rms_difference(t, y + 3.0, t, y, 0.1, 0.9), 3.0, 1e-12)
    # a reference on another grid: the same curve, bins of the same 5 ms, differences of the bin means only
    t_ref = np.arange(0, 1, 0.0025)
    assert metrics.rms_difference(t, y, t_ref, np.sin(7 * t_ref), 0.1, 0.9) < 0.005
    assert metrics.rms_difference(t, y, t + 5.0, y, 0.1, 0.9) is None  # no common bin
    centres, means = metrics.bin_mean(t, 2 * t, 0.0, 0.1)
    assert len(centres) == 20 and np.allclose(means, 2 * (centres - 0.0005)), means  # mean of samples 0..4 ms
    # upper envelope: min/max pairs in each bin; the envelope RMS sees only the maxima
    t_pair = np.repeat(np.arange(0.0005, 1, 0.005), 2)
    y_pair = np.tile([-1.0, 1.0], len(t_pair) // 2)
    _, top = metrics.bin_max(t_pair, y_pair, 0.0, 1.0)
    assert np.all(top == 1.0)
    assert near(metrics.envelope_rms_difference(t_pair, y_pair + 0.5, t_pair, y_pair, 0.0, 1.0), 0.5, 1e-12)


def test_best_lag():
    t = np.linspace(0, 10, 5001)
    lag = metrics.best_lag(t, np.sin(3.0 * (t - 0.1)), t, np.sin(3.0 * t), 1.0, 9.0, 0.5)
    assert near(lag["lag_s"], 0.1, 0.006) and lag["correlation"] > 0.99, lag
    lag = metrics.best_lag(t, np.sin(3.0 * (t + 0.2)), t, np.sin(3.0 * t), 1.0, 9.0, 0.5)
    assert near(lag["lag_s"], -0.2, 0.006), lag


# ---------------------------------------------------------------- validate.py: Bouscasse et al. (2013)

BOUSCASSE_OMEGA = 2.0949  # rad/s, cases/shallow_bouscasse2013*.yaml


def bouscasse_shape(phase):
    """A periodic gauge record of t/T with crests of 0.03 m at t/T = k + 0.87 exactly (both harmonics peak there)."""
    x = 2 * math.pi * (np.asarray(phase) - 0.87)
    return 0.02 * np.cos(x) + 0.01 * np.cos(2 * x)


def bouscasse_reference_dir(tmp):
    """A reference file in the format of Bouscasse's (comments, t/T and elevation columns) in tmp:
    87 points over t/T 8.547 ... 10.998, unevenly spaced, with the three crests among them."""
    rng = np.random.default_rng(5)
    phase = np.sort(np.r_[8.547, 10.998, 8.87, 9.87, 10.87, rng.uniform(8.56, 10.99, 82)])
    rows = "\n".join(f"{p:.3f} {bouscasse_shape(p):.6f}" for p in phase)
    folder = os.path.join(tmp, "validation_bouscasse")
    write(tmp, os.path.join(folder, "bouscasse2013-shallow-sloshing", "bouscasse2013_series5_wave_elevation_digitised_pysph.txt"),
          "# Bouscasse et al. (2013), synthetic\n# col1: t/T [-]  col2: elevation [m]\n" + rows + "\n")
    return folder


def bouscasse_run(t, eta):
    """What validate.bouscasse reads of a run: probes (the gauge's height) and case_resolved.yaml."""
    config = {"fluid": {"box": [0, 0, 0, 1.0, 0.1, 0.03]}, "gravity": 9.81,
              "motion": {"surge": {"amplitude": 0.07, "omega": BOUSCASSE_OMEGA, "phase": 0.0}},
              "gauges": {"left": [0.05, 0.05]}}
    return {"time": t, "gauge_left_m": 0.03 + eta}, config


def test_bouscasse_reader_and_family(tmp_path):
    import validate
    folder = bouscasse_reference_dir(tmp_path)
    phase, eta = readers.bouscasse_reference(folder)
    assert len(phase) == 87 and phase[0] == 8.547 and phase[-1] == 10.998 and np.all(np.diff(phase) >= 0), phase
    assert near(eta[np.searchsorted(phase, 9.87)], 0.03, 1e-9)
    assert validate.family_of("shallow_bouscasse2013_coarse") == "shallow_bouscasse2013"
    assert validate.CASES[validate.family_of("shallow_bouscasse2013")] is validate.bouscasse


def test_bouscasse_metric_of_the_reference_itself_and_of_a_late_high_copy(tmp_path):
    import validate
    folder = bouscasse_reference_dir(tmp_path)
    T = 2 * math.pi / BOUSCASSE_OMEGA
    phase_ref, eta_ref = readers.bouscasse_reference(folder)
    t_ref = phase_ref * T
    # the reference itself, interpolated onto a 1 ms grid that holds its points: RMS 0, no lag,
    # the three crests (t/T 8.87, 9.87, 10.87; the first and last within half a period of the
    # record's ends) exact
    grid = np.union1d(np.round(np.arange(0, 33.5, 1e-3), 6), t_ref)
    data, config = bouscasse_run(grid, np.interp(grid, t_ref, eta_ref))
    metrics_, curves = validate.bouscasse(data, config, folder)
    ref = metrics_["gauge_left_m"]["reference"]
    assert np.allclose(ref["window_periods"], [8.547, 10.998], atol=1e-12), ref["window_periods"]
    # (the lag search steps 5 ms from minus half a period, -1.4996 s: its nearest lag to 0 is 0.4 ms)
    assert ref["rms_difference"] < 1e-12 and near(ref["lag"]["lag_s"], 0.0, 0.0025) and ref["lag"]["correlation"] > 0.9999, ref
    assert np.allclose([c["reference_time_s"] / T for c in ref["crests"]], [8.87, 9.87, 10.87], atol=1e-9), ref["crests"]
    for c in ref["crests"]:
        assert c["time_s"] == c["reference_time_s"] and abs(c["relative_error"]) < 1e-9, c
    assert curves[0][4][0] is not None and np.allclose(curves[0][4][0], t_ref)
    # 20 % high and 0.3 s late (the analytic shape on a 1 ms grid): lag +0.3 s (positive: the run is
    # late), every crest 0.3 s late and 20 % high, the RMS that of the two at the digitised points
    t = np.arange(0, 33.5, 1e-3)
    data, config = bouscasse_run(t, 1.2 * bouscasse_shape((t - 0.3) / T))
    ref = validate.bouscasse(data, config, folder)[0]["gauge_left_m"]["reference"]
    assert near(ref["lag"]["lag_s"], 0.3, 0.006) and ref["lag"]["correlation"] > 0.999, ref["lag"]
    assert len(ref["crests"]) == 3, ref["crests"]
    for c in ref["crests"]:
        assert near(c["time_s"] - c["reference_time_s"], 0.3, 1.5e-3) and near(c["relative_error"], 0.2, 1e-3), c
    expected = math.sqrt(np.mean((1.2 * bouscasse_shape(phase_ref - 0.3 / T) - eta_ref) ** 2))
    assert near(ref["rms_difference"], expected, 1e-5), (ref["rms_difference"], expected)
    # a run that stops before the record: no comparison, no error
    data, config = bouscasse_run(t[t < 5.0], bouscasse_shape(t[t < 5.0] / T))
    out = validate.bouscasse(data, config, folder)[0]["gauge_left_m"]
    assert out["reference"]["window_s"] is None and "before the digitised record" in out["reference"]["note"], out
    assert out["mean_of_peaks"] is not None  # the per-period peaks of what there is


# ---------------------------------------------------------------- linear theory

def test_natural_frequency():
    # the values the validation README quotes
    assert near(theory.natural_frequency(1, 0.8, 0.25), 5.389, 1e-3)
    assert near(theory.natural_frequency(1, 0.9, 0.093), 3.2775, 1e-3)
    assert near(theory.natural_frequency(1, 1.73, 0.6), 3.767, 1e-3)


def test_quasi_static_limit():
    # omega << omega_1: the surface tilts with the inertial force f = -X'' = A omega^2 sin(omega t)
    # (towards +x): at the left wall eta = -(f / g) L / 2 and the dynamic pressure is -rho f L / 2
    A, w, L, h = 0.01, 0.05, 0.8, 0.25
    eta, p = theory.linear_surge_steady_amplitude(0.0, 0.1, A, w, L, h)
    assert near(eta / (-A * w * w / 9.81 * L / 2), 1, 1e-3)
    assert near(p / (-1000 * A * w * w * L / 2), 1, 1e-3)
    eta_mid, _ = theory.linear_surge_steady_amplitude(0.4, 0.1, A, w, L, h)
    assert abs(eta_mid) < 1e-9  # the node of the odd modes


def test_surface_pressure_is_rho_g_eta_and_start_from_rest():
    A, w, L, h = 0.01, 3.772, 0.8, 0.25
    t = np.linspace(0, 3, 301)
    eta, p_surface = theory.linear_surge(t, 0.0, h, A, w, L, h)
    assert np.max(np.abs(p_surface - 1000 * 9.81 * eta)) < 1e-9
    assert abs(eta[0]) < 1e-12  # at rest at t = 0
    # steady amplitude at the wall for 0.7 omega_1: 10.4 mm, as cases/surge_linear_small.yaml states
    eta_s, p_s = theory.linear_surge_steady_amplitude(0.0, 0.0575, A, w, L, h)
    assert near(eta_s, -0.0104, 2e-4) and near(p_s, -87, 2)  # in antiphase with X = A sin(omega t)


def test_a_sudden_start_leaves_the_water_level_at_rest():
    # X = A cos(omega t) (phase 90 deg, Faltinsen's surge): a jump of the acceleration at t = 0, yet
    # the surface starts level and at rest (eta = 0, eta' = 0); later it follows the same steady
    # response as the sine start, shifted by the phase
    A, w, L, h = 0.032, 4.8332, 1.73, 0.6
    t = np.array([0.0, 1e-4, 2e-4])
    eta, _ = theory.linear_surge(t, 0.05, h, A, w, L, h, modes=400, phase=0.5 * math.pi)
    assert abs(eta[0]) < 1e-4 * A, eta  # the frame term alone would read A omega^2 (x - L/2) / g = -0.062 m
    assert abs(eta[2] - eta[0]) / 2e-4 < 1e-3, eta
    s = np.linspace(0, 3, 7)
    shifted = theory.linear_surge(s, 0.05, h, A, w, L, h, from_rest=False, phase=0.5 * math.pi)[0]
    plain = theory.linear_surge(s + 0.5 * math.pi / w, 0.05, h, A, w, L, h, from_rest=False)[0]
    assert np.allclose(shifted, plain, atol=1e-12)


def test_start_from_rest_adds_the_free_modes():
    # from rest minus steady state: each odd mode n at omega_n, at the wall (x = 0) of elevation
    # amplitude |c_n| A omega^3 omega_n / ((omega_n^2 - omega^2) g), c_n = -4 L / (n pi)^2
    A, w, L, h, g = 0.01, 3.772, 0.8, 0.25, 9.81
    t = np.linspace(0, 20, 20001)
    free = theory.linear_surge(t, 0.0, h, A, w, L, h)[0] - theory.linear_surge(t, 0.0, h, A, w, L, h, from_rest=False)[0]
    w1, w3 = theory.natural_frequency(1, L, h), theory.natural_frequency(3, L, h)
    fit = metrics.fit_harmonics(t, free, [w1, w3])
    for n, wn in ((1, w1), (3, w3)):
        expected = 4 * L / (n * math.pi) ** 2 * A * w**3 * wn / ((wn**2 - w**2) * g)
        assert near(fit[f"omega_{wn:.4f}"]["amplitude"] / expected, 1, 2e-3), (n, fit, expected)
        assert near(fit[f"omega_{wn:.4f}"]["phase_deg"], 0, 0.5), fit
    # at rest the surface does not move: elevation of order t^2, the steady state's of order t
    eta_rest = theory.linear_surge([1e-4], 0.0, h, A, w, L, h)[0][0]
    eta_steady = theory.linear_surge([1e-4], 0.0, h, A, w, L, h, from_rest=False)[0][0]
    assert abs(eta_rest) < 1e-2 * abs(eta_steady), (eta_rest, eta_steady)


# ---------------------------------------------------------------- still water

def test_step_alternation_and_rms_speed():
    n = np.arange(50)
    assert metrics.step_alternation_rms(3.0 + 0.5 * n) < 1e-12  # a straight line does not alternate
    assert abs(metrics.step_alternation_rms(7.0 * (-1.0) ** n) - 14.0) < 1e-12  # 2 |a|
    assert abs(metrics.rms_speed(0.5 * 70.0 * 0.02 ** 2, 70.0) - 0.02) < 1e-15  # KE = M v^2 / 2


def test_still_water_figures_of_a_run(tmp_path):
    import still_water
    # hydrostatics at the probe: 1000 * 9.81 * (0.25 - 0.05) = 1962 Pa; the run reads it 1 % high
    # with a +-10 Pa alternation over 1-2 s, and the fluid (70 kg) moves at 0.01 m/s
    t = np.round(np.arange(1, 2001) * 1e-3, 6)
    p = 1.01 * 1962.0 + 10.0 * (-1.0) ** np.arange(len(t))
    probes_csv(tmp_path, "run_sw", list(t), {"P": list(p)})
    write(tmp_path, "run_sw/summary.json", '{"fluid_particles": 4480, "spacing": 0.025}')
    write(tmp_path, "run_sw/case_resolved.yaml", "gravity: 9.81\nfluid:\n  box: [0, 0, 0, 0.8, 0.35, 0.25]\n"
          "  density: 1000\nprobes:\n  P: [0, 0.175, 0.05]\n")
    kinetic = 0.5 * 4480 * 1000 * 0.025 ** 3 * 0.01 ** 2
    write(tmp_path, "run_sw/energy.csv", "time,kinetic_J\n" + "".join(f"{x},{kinetic}\n" for x in t))
    f = still_water.still_water(os.path.join(tmp_path, "run_sw"), 1.0, 2.0, "P")
    assert abs(f["mean"] - 0.01) < 1e-6, f
    assert abs(f["alternation_pa"] - 20.0) < 1e-6, f
    assert abs(f["speed_mean"] - 0.01) < 1e-12 and abs(f["speed_share"] - 0.01 / np.sqrt(9.81 * 0.25)) < 1e-12, f


def test_impact_groups_compare_medians(tmp_path):
    import compare_impacts
    # three replicates against two: peaks 100, 300, 200 (median 200, spread -50 and +50 %) against
    # 150 and 250 (median 200): the medians agree although single runs differ by up to a factor 3
    def run(name, peak, impulse):
        write(tmp_path, name + "/validation.json", json.dumps({"metrics": {"Sensor1": {"reference": {"impacts": [
            {"reference_time_s": 4.067, "peak_Pa": peak, "impulse_Pa_s": impulse, "max_5ms_mean_Pa": peak / 2}]}}}}))
        return compare_impacts.read_impacts(os.path.join(tmp_path, name))
    a = [run("imp_a1", 100.0, 10.0), run("imp_a2", 300.0, 12.0), run("imp_a3", 200.0, 11.0)]
    b = [run("imp_b1", 150.0, 10.0), run("imp_b2", 250.0, 10.0)]
    rows = {row[2]: row for row in compare_impacts.comparison_rows(a, b)}
    assert rows["peak"][4] == (200.0, 100.0, 300.0) and abs(rows["peak"][6]) < 1e-12, rows["peak"]
    assert compare_impacts.spread_percent(rows["peak"][4]) == (-50.0, 50.0)
    assert abs(rows["impulse"][6] - 10.0) < 1e-9, rows["impulse"]  # 11 against 10
    # a group twice another, replicate by replicate: every resampled ratio of medians is +100 %
    assert compare_impacts.bootstrap_ratio_interval([2.0, 2.0, 2.0], [1.0, 1.0], 200) == (100.0, 100.0)
    # spread replicates: the interval holds the ratio of the medians (200 / 200) and is wide
    low, high = compare_impacts.bootstrap_ratio_interval([100.0, 300.0, 200.0], [150.0, 250.0], 2000)
    assert low < 0.0 < high and low <= -25.0 and high >= 33.0, (low, high)
    assert compare_impacts.bootstrap_ratio_interval([100.0, 300.0, 200.0], [150.0, 250.0], 2000) == (low, high)
    # against the experiment: medians of validate.py's errors; a missing onset leaves "-"
    def errors(peak, onset):
        return {4.067: {"peak_error_rel": peak, "time_error_s": 0.01, "impulse_error_rel": peak / 2,
                        "impulse_error_rel_offset_corrected": -peak / 2, "onset_s": onset}}
    lines = compare_impacts.experiment_lines("G", [errors(0.1, -0.02), errors(-0.3, None), errors(0.2, -0.04)])
    assert lines[0] == "G, peaks: +10 % (mean of magnitudes 10.0 %)", lines[0]
    assert lines[2] == "G, impulses raw: +5 % (mean of magnitudes 5.0 %)", lines[2]
    assert lines[4].endswith(": -30 ms"), lines[4]
    assert compare_impacts.experiment_lines("G", [errors(0.1, None)])[4].endswith(": -"), "no onset at all"


def test_study_table_rows_and_observed_order(tmp_path):
    import study_table
    # an error that halves with l0 is first order, one that quarters is second order
    rows = [(0.04, {"e": 0.4}), (0.02, {"e": -0.2}), (0.01, {"e": 0.05}), (0.005, {"e": 0.0})]
    orders = study_table.observed_orders(rows, "e")
    assert near(orders[0][2], 1.0, 1e-12) and near(orders[1][2], 2.0, 1e-12), orders
    assert orders[2][2] is None, "a zero error has no order"
    # a free-decay run as validate.py and mpslosh leave it: its row names D, l0 and the errors
    run = os.path.join(tmp_path, "study_fd")
    write(tmp_path, "study_fd/case_resolved.yaml", "tank:\n  dimensions: 2\nparticles:\n  spacing: 0.0125   # m\n")
    write(tmp_path, "study_fd/summary.json", json.dumps({"dimensions": 2, "fluid_particles": 1280, "steps": 6000,
                                                "wall_time_s": 75.5, "us_per_particle_step": 9.83}))
    write(tmp_path, "study_fd/validation.json", json.dumps({"family": "free_decay", "metrics": {
        "theory": {}, "P": {"period_error_rel": -0.0113, "log_decrement": 0.0096}}}))
    family, spacing, cells, values = study_table.row_of(run)
    assert family == "free_decay" and spacing == 0.0125 and cells["D"] == "2", cells
    assert cells["P: period (%), log decrement"] == "-1.13, 0.010", cells
    assert values["P_period"] == -0.0113


def test_convergence_orders_and_run_metrics(tmp_path):
    from mpslosh_py import convergence as cv
    h = [0.04, 0.02, 0.01]
    # e = 3 h^2 exactly: least squares and every neighbour pair give 2, and |e| falls
    e = [3 * x ** 2 for x in h]
    assert near(cv.observed_order(h, e), 2.0, 1e-12) and all(near(p, 2.0, 1e-12) for p in cv.successive_orders(h, e))
    assert cv.falls_monotonically(h, [0.4, -0.2, 0.05]) and not cv.falls_monotonically(h, [0.4, 0.5, 0.1])
    assert cv.observed_order(h, [None, 0.0, 0.1]) is None, "one usable point has no slope"
    # f = 1 + 0.5 h: differences 0.01 and 0.005 at r = 2, first order without knowing the limit 1
    assert near(cv.self_convergence_order(h, [1 + 0.5 * x for x in h]), 1.0, 1e-12)
    assert cv.self_convergence_order(h, [1.0, 1.1, 1.0]) is None, "oscillating values have no order"
    # f = 2 - 4 h^2: Richardson's value at l0 = 0 with p = 2 is the limit 2 exactly; with p = 1 it is not
    f = [2 - 4 * x ** 2 for x in h]
    assert near(cv.richardson_extrapolation(h, f, 2.0), 2.0, 1e-12)
    assert not near(cv.richardson_extrapolation(h, f, 1.0), 2.0, 1e-4) and cv.richardson_extrapolation(h, f, None) is None
    med, lo, hi = cv.median_and_interval([1.0, 2.0, 3.0, 4.0, 5.0, None])
    assert med == 3.0 and near(lo, 1.2, 1e-12) and near(hi, 4.8, 1e-12), (med, lo, hi)
    # a still-water run read 1 % high over its window, 2 % low at its first sample
    t = np.round(np.arange(0, 600) * 1e-3, 6)
    p = np.full(len(t), 1.01 * 1962.0)
    p[0] = 0.98 * 1962.0
    probes_csv(tmp_path, "conv_hs", list(t), {"P": list(p)})
    write(tmp_path, "conv_hs/summary.json", '{"case": "hydrostatic_2d", "fluid_particles": 1280, "steps": 600}')
    write(tmp_path, "conv_hs/case_resolved.yaml", "gravity: 9.81\nfluid:\n  box: [0, 0, 0, 0.8, 0.35, 0.25]\n"
          "  density: 1000\nprobes:\n  P: [0, 0.175, 0.05]\n")
    family, values, _ = cv.run_metrics(os.path.join(tmp_path, "conv_hs"))
    assert family == "hydrostatic" and near(values["mean"], 0.01, 1e-9) and near(values["first_step"], -0.02, 1e-9)
    # a SPHERIC run's impacts as validate.py leaves them: signed errors by impact, the mean magnitude
    write(tmp_path, "conv_sp/summary.json", '{"case": "roll_spheric10_2d_coarse"}')
    write(tmp_path, "conv_sp/validation.json", json.dumps({"metrics": {"Sensor1": {"reference": {"impacts": [
        {"peak_error_rel": 0.1, "time_error_s": 0.01, "impulse_error_rel_offset_corrected": -0.2},
        {"peak_error_rel": -0.3, "time_error_s": -0.02, "impulse_error_rel_offset_corrected": 0.1}]}}}}))
    family, values, _ = cv.run_metrics(os.path.join(tmp_path, "conv_sp"))
    assert family == "roll_spheric10" and values["peak2"] == -0.3 and near(values["mean_abs_impulse"], 0.15, 1e-12)


# ---------------------------------------------------------------- lattice stability

def test_trapezoid_integrates_linear_exactly():
    x = np.linspace(0.0, 2.0, 7)
    assert near(metrics.trapezoid(3.0 * x + 1.0, x), 8.0, 1e-12)


def test_dam_break_front_is_the_furthest_fluid_near_the_bottom():
    from mpslosh_py import convergence as cv
    x = np.array([0.10, 0.45, 0.52, 0.70])
    z = np.array([0.01, 0.015, 0.05, 0.019])  # the third is a splash above the band
    assert cv.dam_break_front(x, z, 0.02) == 0.70
    assert cv.dam_break_front(x, z, 0.012) == 0.10
    assert math.isnan(cv.dam_break_front(x, z, 0.001))
    assert cv.family_of("dam_break_coarse") == "dam_break"


def test_lattice_stability_of_pair_repulsions():
    import lattice_stability as lattice
    # nearest neighbours only, f = 1: the layers above and below push with f/r each, 2 in all
    push, shells = lattice.layer_shear_push(lambda r: 1.0 if r < 1.01 else 0.0, 1.01)
    assert abs(push - 2.0) < 1e-9 and list(shells) == [(0, 0, 1)], (push, shells)
    # eq. 3's kernel at 2.1 l0 is unstable, the Wendland C2 gradient's force stable, k = 0 neutral
    eq3, _ = lattice.smallest_eigenvalue(lattice.eq3_kernel(2.1), 2.1, samples=5)
    wendland, where = lattice.smallest_eigenvalue(lattice.power_shape(2.1, 1, 3), 2.1, samples=5)
    assert eq3 < -1.0, eq3
    assert abs(wendland) < 1e-12 and not where.any(), (wendland, where)


# ---------------------------------------------------------------- plots

def test_plots_write_png_files(tmp_path):
    pytest.importorskip("matplotlib")
    t = np.linspace(0, 2, 201)
    y = np.sin(3 * t)
    written = []
    for name, draw in (
            ("histories", lambda png: plots.time_histories([("P", "pressure (Pa)", t, y, (t, 0.9 * y, "ref"))], "x", png)),
            ("probe", lambda png: plots.probe_history(t, y, "P", metrics.period_maxima(t, y, 1.0), "x", png)),
            ("runs", lambda png: plots.stacked_runs([(t, y, "a"), (t, -y, "b")], None, png)),
            ("response", lambda png: plots.response_curve([0.9, 1.0], [1.0, 2.0], [1.5, 2.5], "P", "x", png)),
            ("energy", lambda png: plots.energy_budget([("a", {"time": t, "change_J": -0.1 * t, "total_J": 10 - 0.1 * t,
                                                              "kinetic_J": 0.5 + 0.5 * y, "pressure_J": -0.1 * t,
                                                              "body_force_J": 0 * t})], "x", png))):
        png = os.path.join(tmp_path, name + ".png")
        draw(png)
        with open(png, "rb") as f:
            assert f.read(8) == b"\x89PNG\r\n\x1a\n", name
        written.append(name)
    assert len(written) == 5


# ---------------------------------------------------------------- mpslosh-post (mpslosh_py/cli.py)

CLI_SUBCOMMANDS = ("validate", "plot", "compare", "estimate", "sweep", "study-table", "check-run", "still-water",
                   "extrema")


@pytest.mark.parametrize("runner", ["python3 -m mpslosh_py.cli", "mpslosh-post"])
def test_cli_help_lists_the_subcommands(runner):
    # the module always; the entry point of pip install -e . when it is installed. PYTHONPATH makes
    # either run this checkout's package
    if runner == "mpslosh-post":
        command = [shutil.which("mpslosh-post") or pytest.skip("mpslosh-post not installed (pip install -e .)")]
    else:
        command = [sys.executable, "-m", "mpslosh_py.cli"]
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([SCRIPTS] + [p for p in [os.environ.get("PYTHONPATH")] if p]))
    out = subprocess.run(command + ["--help"], capture_output=True, text=True, env=env, timeout=60)
    assert out.returncode == 0, out.stderr
    listed = [line.split()[0] for line in out.stdout.splitlines() if line.startswith("  ") and not line.startswith("   ")]
    assert set(CLI_SUBCOMMANDS) <= set(listed) and listed == list(cli.COMMANDS), listed
    assert out.stdout.startswith("usage: mpslosh-post SUBCOMMAND"), out.stdout


@pytest.mark.parametrize("subcommand", list(cli.COMMANDS))
def test_cli_subcommand_help_is_the_scripts_own(subcommand, capsys):
    # mpslosh-post SUB --help is scripts/SCRIPT.py --help: its argparse prints the usage and exits 0
    path = sys.path[:]
    try:
        with pytest.raises(SystemExit) as stop:
            cli.main([subcommand, "--help"])
    except ModuleNotFoundError as missing:  # e.g. yaml for estimate.py and sweep.py, h5py for check_output.py
        pytest.skip(f"{cli.COMMANDS[subcommand]} needs {missing.name}")
    assert stop.value.code in (0, None), stop.value.code
    assert capsys.readouterr().out.startswith(f"usage: {cli.COMMANDS[subcommand]} ")
    assert sys.path == path  # the scripts' folder put first for the run only


def test_cli_runs_the_script_with_its_arguments(tmp_path, capsys):
    # mpslosh-post extrema RUN P --window 0.051 is scripts/extrema.py RUN P --window 0.051: a sine of
    # period 0.8 s, its crests at 0.2 s + k 0.8 s, 0.9933 high after the 51-sample mean (sinc)
    t = np.arange(0, 4, 0.001)
    probes_csv(tmp_path, "run_cli", list(t), {"P": list(np.sin(2 * math.pi * t / 0.8))})
    assert cli.main(["extrema", os.path.join(tmp_path, "run_cli"), "P", "--window", "0.051"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("max: 0.200 s (0.9933), 1.000 s (0.9933), ") and out[2].startswith("min: 0.600 s"), out
    assert out[1] == out[3] == "  periods: 0.800, 0.800, 0.800, 0.800 s", out
    with pytest.raises(SystemExit) as stop:  # the script's own argument errors and exit status
        cli.main(["extrema"])
    assert stop.value.code == 2
    assert cli.main(["no-such-subcommand"]) == 2 and cli.main([]) == 2


if __name__ == "__main__":
    sys.exit(pytest.main([__file__] + sys.argv[1:]))
