"""Reading what mpslosh writes into an output folder.

Only the standard library at import: numpy and h5py are imported by the functions that return
arrays or read HDF5, so that check_run.py, which ctest runs with any python3, can read probes.csv
and summary.json.
"""
import csv
import json
import os

# The reference data of ../shared/validation (each folder's README says what and how).
# (default: shared/validation beside the checkout, as the project lays it out)
VALIDATION_DIR = os.environ.get("MPSLOSH_VALIDATION_DIR", os.path.normpath(
    os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared", "validation")))
# SPHERIC Test 10's Sensor-1 impacts in the measured run: (time s, peak Pa)
SPHERIC_IMPACTS = ((2.375, 3683.0), (4.067, 3890.0), (5.672, 2663.0), (7.303, 7148.0))


def probes_path(run_or_file):
    """probes.csv of a run folder, or the file itself."""
    return os.path.join(run_or_file, "probes.csv") if os.path.isdir(run_or_file) else run_or_file


def probe_columns(run_or_file):
    """probes.csv (time, then one column per probe or gauge) as {header name: list of floats}, in
    the file's column order."""
    with open(probes_path(run_or_file), newline="") as f:
        rows = csv.reader(f)
        names = next(rows)
        columns = {name: [] for name in names}
        for row in rows:
            for name, value in zip(names, row):
                columns[name].append(float(value))
    return columns


def probe_table(run_or_file):
    """probe_columns as numpy arrays."""
    import numpy as np
    return {name: np.array(values) for name, values in probe_columns(run_or_file).items()}


def probe_matrix(run_or_file):
    """probes.csv as one array of rows, the columns in the file's order (time first)."""
    import numpy as np
    columns = list(probe_columns(run_or_file).values())
    return np.column_stack(columns) if columns[0] else np.empty((0, len(columns)))


def _not_json(constant):
    raise ValueError(f"summary.json holds {constant}, which is not JSON (mpslosh writes a figure that is not finite as null)")


def read_summary(run):
    """summary.json of a run folder as a dict; strict JSON (NaN or Infinity is an error, as in
    every JSON reader but Python's)."""
    with open(os.path.join(run, "summary.json")) as f:
        return json.load(f, parse_constant=_not_json)


def step_cost(run):
    """A run's cost per step from its summary.json: us per fluid particle-step over the step's
    stages on the slowest rank (Output and Checkpoint left out), KB of peak memory per fluid
    particle (the largest rank's peak RSS times the ranks), the mean KSP iterations, and the
    Pressure stage's share of the step."""
    s = read_summary(run)
    stages = s["stage_seconds_max_rank"]
    step = sum(v for k, v in stages.items() if k not in ("Output", "Checkpoint"))
    return {"us_per_particle_step": 1e6 * step / (s["steps"] * s["fluid_particles"]),
            "kb_per_particle": 1024 * s["peak_rss_mb_max_rank"] * s["ranks"] / s["fluid_particles"],
            "ksp_iterations": s["ksp_iterations_mean"], "pressure_share": stages["Pressure"] / step,
            "fluid_particles": s["fluid_particles"]}


# ---------------------------------------------------------------- case files and case_resolved.yaml

_YAML_LOADER = None


def _yaml_loader():
    """PyYAML's safe loader, taught YAML 1.2's floats: mpslosh writes 1e-06 where YAML 1.1 (PyYAML's
    default) wants a dot in a float and would read a string."""
    global _YAML_LOADER
    if _YAML_LOADER is None:
        import re
        import yaml

        class Loader(yaml.SafeLoader):
            pass

        Loader.add_implicit_resolver("tag:yaml.org,2002:float", re.compile(
            r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)[eE][-+]?[0-9]+$"), list("-+0123456789."))
        _YAML_LOADER = Loader
    return _YAML_LOADER


def read_yaml(path):
    """A case file or case_resolved.yaml as nested dicts (PyYAML, imported here: the rest of this
    module needs the standard library only)."""
    import yaml
    with open(path) as f:
        return yaml.load(f, Loader=_yaml_loader()) or {}


def read_resolved(path):
    """case_resolved.yaml (every setting of a run, defaults included) as nested dicts."""
    return read_yaml(path)


def excitation_omega(config):
    """The forcing frequency: the omega of the harmonic DOFs (the first with an amplitude), or None."""
    for dof in ["surge", "sway", "heave", "roll", "pitch", "yaw"]:
        m = config.get("motion", {}).get(dof)
        if isinstance(m, dict) and m.get("amplitude", 0) != 0:
            return m["omega"]
    return None


def read_run(run):
    """probes.csv (as numpy arrays), summary.json and case_resolved.yaml of a run folder."""
    return probe_table(run), read_summary(run), read_resolved(os.path.join(run, "case_resolved.yaml"))


# ---------------------------------------------------------------- fields and checkpoints (HDF5)

def fields_index(run):
    """fields_index.csv: one dict per field output (time, step, step_file, walls_file, ... as text)."""
    with open(os.path.join(run, "fields_index.csv")) as f:
        return list(csv.DictReader(f))


def output_fields(run, row):
    """One field output (a row of fields_index): fluid positions and pressures, wall positions
    and pressures (None when not written), and the tank pose (rotation, translation, center);
    all in the tank frame."""
    import h5py
    import numpy as np
    with h5py.File(os.path.join(run, row["step_file"]), "r") as h5:
        fluid = h5["/fluid/position"][:]
        p_fluid = h5["/fluid/pressure"][:] if "/fluid/pressure" in h5 else np.zeros(len(fluid))
        p_wall = h5["/wall/pressure"][:] if "/wall/pressure" in h5 else None
        pose = {k: h5["/tank/" + k][:] for k in ("rotation", "translation", "center")}
    with h5py.File(os.path.join(run, row["walls_file"]), "r") as h5:
        wall = h5["/wall/position"][:]
    return fluid, p_fluid, wall, p_wall, pose


def checkpoint_particles(path):
    """A checkpoint's particles (id, position, velocity, pressure, kind), sorted by global id."""
    import h5py
    import numpy as np
    with h5py.File(path, "r") as f:
        g = f["particles"]
        order = np.argsort(g["id"][:])
        return {k: g[k][:][order] for k in ("id", "position", "velocity", "pressure", "kind")}


def spheric_reference(validation_dir=VALIDATION_DIR):
    """SPHERIC Test 10's measured Sensor 1 (its 5 ms envelopes) as numpy arrays: the rows of the
    time-sorted file (t, p, even_row), its upper envelope (even rows), its lower envelope, and
    the midline (the mean of the two, at the upper envelope's times) as (t, p)."""
    import numpy as np
    path = os.path.join(validation_dir, "spheric-test10-roll-sloshing",
                        "exp_pressure_sensor1_lateral_water_1x_time_sorted.csv")
    rows = np.loadtxt(path, delimiter=",", comments="#", skiprows=3)  # 2 comment lines, the header
    upper, lower = rows[rows[:, 2] == 1], rows[rows[:, 2] != 1]
    midline = np.column_stack([upper[:, 0], 0.5 * (upper[:, 1] + np.interp(upper[:, 0], lower[:, 0], lower[:, 1]))])
    return {"rows": rows, "upper": upper, "lower": lower, "midline": midline}


def bouscasse_reference(validation_dir=VALIDATION_DIR):
    """Bouscasse et al. (2013) Fig. 19, Series 5, as digitised for PySPH: the wave elevation above
    still water 0.05 m from the left wall (m) against t/T, T = 2 pi / omega the forcing period,
    as two numpy arrays (t/T, elevation), in the file's order (t/T 8.547 ... 10.998, 87 points,
    non-decreasing: a bore's front is two points at one t/T)."""
    import numpy as np
    path = os.path.join(validation_dir, "bouscasse2013-shallow-sloshing",
                        "bouscasse2013_series5_wave_elevation_digitised_pysph.txt")
    rows = np.loadtxt(path, comments="#")
    return rows[:, 0], rows[:, 1]
