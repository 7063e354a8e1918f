// Case configuration: values read from the options database, and every kind of bad input
// reported as a ConfigError that names the key and the problem.
#include "config/case_config.hpp"
#include "config/case_key.hpp"
#include "config/yaml_precheck.hpp"
#include "core/error.hpp"

#include <catch2/catch.hpp>

#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

using namespace mps;

namespace {

const std::string kValid = "-tank_length 0.8 -tank_width 0.35 -tank_height 0.5 -fluid_depth 0.25 "
                           "-particles_spacing 0.025 -time_end 1 -time_dt 1e-3 ";

/// A private options database, destroyed at the end of the scope.
struct Database {
  PetscOptions db = nullptr;
  Database() { REQUIRE(PetscOptionsCreate(&db) == 0); }
  ~Database() { PetscOptionsDestroy(&db); }
};

/// Reads a case from an options string in a private database.
CaseConfig readFrom(const std::string &options, const std::string &case_file = "cases/test_case.yaml") {
  Database d;
  REQUIRE(PetscOptionsInsertString(d.db, options.c_str()) == 0);
  rejectUnknownCaseOptions(d.db);
  return readCaseConfig(case_file, d.db);
}

/// Reads a case from YAML text (as PETSc's loader flattens a case file) in a private database.
CaseConfig readYaml(const std::string &yaml, const std::string &case_file = "cases/test_case.yaml") {
  Database d;
  REQUIRE(PetscOptionsInsertStringYAML(d.db, yaml.c_str()) == 0);
  rejectUnknownCaseOptions(d.db);
  return readCaseConfig(case_file, d.db);
}

std::string errorOf(const std::string &options) {
  try {
    readFrom(options);
  } catch (const ConfigError &e) {
    return e.what();
  }
  return "no error";
}

} // namespace

TEST_CASE("a valid case is read with its defaults", "[config]") {
  const CaseConfig c = readFrom(kValid + "-motion_omega 4.49 -motion_roll_amplitude 4 -probes_P 0,0.175,0.0575");
  CHECK(c.case_name == "test_case");
  CHECK(c.tank_size.x == 0.8);
  CHECK(c.fluid_hi.z == 0.25);
  CHECK(c.density == 1000.0);
  CHECK(c.mps.re_laplacian == 2.1);
  CHECK(c.motion.dof[static_cast<int>(Dof::Roll)].amplitude == Approx(4 * M_PI / 180));
  CHECK(c.motion.dof[static_cast<int>(Dof::Roll)].omega == 4.49);
  CHECK(c.motion.rotates());
  CHECK_FALSE(c.motion.translates());
  CHECK(c.motion.center.x == Approx(0.4));
  REQUIRE(c.probes.size() == 1);
  CHECK(c.probes[0].name == "P");
  CHECK(c.output_dir == "out/test_case");
  CHECK(c.probe_mode == ProbeMode::Wall);
  CHECK(c.probe_footprint == 1.0);
  CHECK(c.mps.density_time_scale == 0.0);
  CHECK(c.stepCount() == 1000);
}

TEST_CASE("the model's time scales are fixed in l0 / sqrt(g d), whatever time.dt is asked for", "[config]") {
  const CaseConfig c = readFrom(kValid);
  const double crossing = c.spacing / std::sqrt(c.gravity * 0.25); // fluid.depth 0.25 m
  CHECK(c.depth() == Approx(0.25));
  CHECK(c.densityTimeScale() == Approx(kDensityTimeFactor * crossing));
  CHECK(readFrom(kValid + "-time_dt 1e-4").densityTimeScale() == Approx(c.densityTimeScale()));
  CHECK(readFrom(kValid + "-mps_density_time_scale 3e-3").densityTimeScale() == 3e-3);
  CHECK(c.calmStep() == Approx(kCalmStepFactor * crossing));
  // a collision's exchange: all of it each step (Lee et al.), or the share dt / tau of it
  CHECK(c.mps.collision_relaxation == CollisionRelaxation::TimeScale);
  CHECK(collisionShare(CollisionRelaxation::Step, 1e-4, 1e-3) == 1.0);
  CHECK(collisionShare(CollisionRelaxation::TimeScale, 1e-4, 1e-3) == Approx(0.1));
  CHECK(collisionShare(CollisionRelaxation::TimeScale, 2e-3, 1e-3) == 1.0); // never more than all of it
  CHECK(readFrom(kValid + "-mps_collision_relaxation step").mps.collision_relaxation == CollisionRelaxation::Step);
}

TEST_CASE("bad values are reported with the key that holds them", "[config]") {
  CHECK_THAT(errorOf("-tank_width 0.35 -tank_height 0.5"), Catch::Contains("missing required key 'tank.length'"));
  CHECK_THAT(errorOf(kValid + "-tank_length -1"), Catch::Contains("tank.length must be positive"));
  CHECK_THAT(errorOf(kValid + "-tank_length abc"), Catch::Contains("'abc' is not a number"));
  CHECK_THAT(errorOf(kValid + "-fluid_depth 0.6"), Catch::Contains("fluid.depth 0.6 exceeds tank.height"));
  CHECK_THAT(errorOf(kValid + "-fluid_depth 0.5"), Catch::Contains("fills the tank"));
  CHECK_THAT(errorOf(kValid + "-time_dt 0"), Catch::Contains("time.dt must be positive"));
  CHECK_THAT(errorOf(kValid + "-particles_spacing 0"), Catch::Contains("particles.spacing must be positive"));
  CHECK_THAT(errorOf(kValid + "-probes_P 0,0.175,0.9"), Catch::Contains("probe 'P' at z = 0.9 lies outside the tank"));
  CHECK_THAT(errorOf(kValid + "-probes_P 0,0.175"), Catch::Contains("expected a list of 3 numbers"));
  CHECK_THAT(errorOf(kValid + "-probes_P 0.3,0.175,0.0575"),
             Catch::Contains("probe 'P' lies 0.0575 m from the nearest tank wall"));
  CHECK_THAT(errorOf(kValid + "-output_probe_mode cloud"), Catch::Contains("output.probe_mode must be"));
  CHECK_THAT(errorOf(kValid + "-output_probe_footprint 0"), Catch::Contains("output.probe_footprint must be positive"));
  CHECK_THAT(errorOf(kValid + "-mps_density_time_scale -1"), Catch::Contains("mps.density_time_scale must not be"));
  CHECK(readFrom(kValid + "-probes_P 0.3,0.175,0.0575 -output_probe_mode sphere").probes.size() == 1);
  CHECK_THAT(errorOf(kValid + "-motion_surge_amplitude 0.02"), Catch::Contains("no omega"));
  CHECK_THAT(errorOf(kValid + "-mps_gradient sideways"), Catch::Contains("mps.gradient must be"));
}

TEST_CASE("fluid outside the tank is an error", "[config]") {
  const std::string box = "-tank_length 0.8 -tank_width 0.35 -tank_height 0.5 -particles_spacing 0.025 "
                          "-time_end 1 -time_dt 1e-3 ";
  CHECK_THAT(errorOf(box + "-fluid_box 0,0,0,0.9,0.35,0.2"), Catch::Contains("lies outside the tank"));
  CHECK_THAT(errorOf(box + "-fluid_box 0.5,0,0,0.2,0.35,0.2"), Catch::Contains("fluid.box is empty"));
  CHECK_THAT(errorOf(kValid + "-fluid_box 0,0,0,0.2,0.35,0.2"), Catch::Contains("not both"));
}

TEST_CASE("a misspelled option is an error, not ignored", "[config]") {
  CHECK_THAT(errorOf(kValid + "-tank_lenght 0.8"), Catch::Contains("unknown option -tank_lenght"));
  CHECK(isKnownCaseKey("ppe_ksp_rtol"));
  CHECK(isKnownCaseKey("probes_Sensor1"));
  CHECK_FALSE(isKnownCaseKey("probes_"));
  CHECK_FALSE(isInCaseSection("log_view"));
}

TEST_CASE("the YAML pre-check names file and line", "[config]") {
  const std::string dir = MPS_TEST_DATA_DIR;
  CHECK_NOTHROW(precheckCaseFile(dir + "/valid_case.yaml"));
  const auto keys = flattenYamlKeys(dir + "/valid_case.yaml");
  REQUIRE(keys.size() == 12);
  CHECK(keys[0].name == "tank_length");
  CHECK(keys.back().name == "probes_P");
  CHECK(keys.back().line == 10);
  try {
    precheckCaseFile(dir + "/unknown_key.yaml");
    FAIL("no error for an unknown key");
  } catch (const ConfigError &e) {
    CHECK_THAT(e.what(), Catch::Contains("unknown_key.yaml:3: unknown key 'fluid.depht'"));
  }
  try {
    precheckCaseFile(dir + "/malformed.yaml");
    FAIL("no error for malformed YAML");
  } catch (const ConfigError &e) {
    CHECK_THAT(e.what(), Catch::Contains("malformed.yaml:") && Catch::Contains("YAML syntax error"));
  }
  CHECK_THROWS_WITH(precheckCaseFile(dir + "/no_such_file.yaml"), Catch::Contains("cannot open case file"));
}

TEST_CASE("motion.file: read relative to the case folder, must cover the run, one source per DOF", "[config]") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mpslosh_test_cases";
  std::filesystem::create_directories(dir / "data");
  std::ofstream(dir / "data" / "pulse.csv") << "time,surge,roll\n0,0,0\n0.5,0.01,1\n1.0,0.02,2\n1.5,0.01,1\n2.0,0,0\n";
  const std::string case_file = (dir / "case.yaml").string();
  auto read = [&](const std::string &options) { return readFrom(options, case_file); };
  auto error = [&](const std::string &options) -> std::string {
    try {
      read(options);
    } catch (const ConfigError &e) {
      return e.what();
    }
    return "no error";
  };
  const CaseConfig c = read(kValid + "-motion_file data/pulse.csv");
  CHECK(c.motion.fromTable(static_cast<int>(Dof::Surge)));
  CHECK(c.motion.fromTable(static_cast<int>(Dof::Roll)));
  CHECK_FALSE(c.motion.fromTable(static_cast<int>(Dof::Sway)));
  CHECK(c.motion.table.value[static_cast<int>(Dof::Roll)][2] == Approx(2 * M_PI / 180));
  CHECK(c.motion.translates());
  CHECK(c.motion.rotates());
  CHECK_THAT(toYaml(c), Catch::Contains("file: ") && Catch::Contains("pulse.csv"));
  CHECK_THAT(error(kValid + "-motion_file data/pulse.csv -time_end 3"),
             Catch::Contains("ends at t = 2 s, before time.end = 3 s"));
  CHECK_THAT(error(kValid + "-motion_file data/pulse.csv -motion_omega 4 -motion_surge_amplitude 0.01"),
             Catch::Contains("motion.surge is given twice"));
  CHECK_THAT(error(kValid + "-motion_file data/missing.csv"), Catch::Contains("cannot open"));
}

TEST_CASE("wave gauges are read with their position and checked against the tank", "[config]") {
  const CaseConfig c = readFrom(kValid + "-gauges_wall 0.05,0.175");
  REQUIRE(c.gauges.size() == 1);
  CHECK(c.gauges[0].name == "wall");
  CHECK(c.gauges[0].x == 0.05);
  CHECK(c.gauges[0].y == 0.175);
  CHECK_THAT(toYaml(c), Catch::Contains("gauges:\n  wall: [0.05, 0.175]"));
  CHECK_THAT(errorOf(kValid + "-gauges_wall 0.9,0.175"),
             Catch::Contains("gauge 'wall' at x = 0.9 lies outside the tank"));
  CHECK_THAT(errorOf(kValid + "-gauges_wall 0.1"), Catch::Contains("expected a list of 2 numbers"));
  CHECK(isKnownCaseKey("gauges_G1"));
  CHECK(isKnownCaseKey("motion_file"));
}


TEST_CASE("tank.dimensions 2: the x-z plane, its motions, probes and gauges", "[config][plane]") {
  const std::string plane = kValid + "-tank_dimensions 2 ";
  const CaseConfig three = readFrom(kValid);
  CHECK(three.dimensions == 3);
  const CaseConfig c = readFrom(plane + "-motion_omega 4 -motion_surge_amplitude 0.01 -motion_heave_amplitude 0.01 "
                                        "-motion_pitch_amplitude 2 -probes_P 0,0.3,0.0575 -gauges_G 0.05,0.01");
  CHECK(c.dimensions == 2);
  REQUIRE(c.probes.size() == 1);
  CHECK(c.probes[0].position.y == 0.175); // on the plane, whatever y the case gave
  CHECK(c.probes[0].position.z == 0.0575);
  REQUIRE(c.gauges.size() == 1);
  CHECK(c.gauges[0].y == 0.175);
  CHECK_THAT(toYaml(c), Catch::Contains("dimensions: 2"));
  for (const char *dof : {"sway", "roll", "yaw"})
    CHECK_THAT(errorOf(plane + "-motion_omega 4 -motion_" + dof + "_amplitude 1"),
               Catch::Contains(std::string("motion.") + dof + ".amplitude is set, but tank.dimensions 2 runs the x-z plane"));
  CHECK_THAT(errorOf(plane + "-probes_side 0.4,0.35,0.1"), Catch::Contains("probe 'side' lies on the y wall at y = 0.35"));
  CHECK_THAT(errorOf(plane + "-probes_side 0.4,0,0.1"), Catch::Contains("probe 'side' lies on the y wall at y = 0"));
  CHECK(readFrom(plane + "-probes_corner 0,0,0.1").probes.size() == 1); // on the x wall too: kept
  CHECK_THAT(errorOf(kValid + "-tank_dimensions 1"), Catch::Contains("tank.dimensions"));
  // a width too narrow for 4 particles is no error in 2D: the width is not resolved
  CHECK(readFrom(plane + "-tank_width 0.05").dimensions == 2);
  CHECK_THAT(errorOf(kValid + "-tank_width 0.05"), Catch::Contains("too coarse"));
  // a motion file's sway column is refused too
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mpslosh_test_plane";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "sway.csv") << "time,surge,sway\n0,0,0\n0.5,0.01,0.01\n1.0,0.02,0.02\n2.0,0.01,0.01\n";
  try {
    readFrom(plane + "-motion_file sway.csv", (dir / "case.yaml").string());
    FAIL("a sway column in 2D was accepted");
  } catch (const ConfigError &e) {
    CHECK_THAT(e.what(), Catch::Contains("has a sway column, but tank.dimensions 2"));
  }
}

TEST_CASE("the key table: every default lies in its range, is one of its choices and reads back", "[config]") {
  for (const CaseKey &key : caseKeys()) {
    INFO(key.name);
    CHECK(isKnownCaseKey(key.isPattern() ? key.flatName() + "x" : key.flatName()));
    CHECK(isInCaseSection(key.flatName()));
    CHECK_FALSE(key.meaning.empty());
    CHECK_FALSE(key.unit.empty());
    if (key.required) CHECK_FALSE(key.fallback);
    if (!key.fallback) continue;
    if (const auto *v = std::get_if<double>(&*key.fallback)) CHECK(key.range.contains(*v));
    if (const auto *v = std::get_if<std::string>(&*key.fallback))
      CHECK(std::any_of(key.choices.begin(), key.choices.end(), [&](const Choice &c) { return c.name == *v; }));
  }
  const CaseConfig d = defaultCaseConfig();
  CHECK(d.mps.re_laplacian == 2.1); // the improved scheme (ARCHITECTURE.md, "The default scheme"); the paper's: 4.01
  CHECK(d.mps.gradient_form == GradientForm::CorrectedMinimum);
  CHECK(d.mps.surface_condition == SurfaceCondition::HalfLayer);
  CHECK(d.mps.repulsion_radius == 1.0);
  CHECK(d.mps.collision_distance == 0.9);
  CHECK(d.mps.surface_high == 0.97);
  CHECK(d.balance.interval == 50);
  CHECK(d.checkpoint_keep == 2);
  CHECK(d.output_fields.size() == 6);
  CHECK(d.mps.clamp_negative_pressure);
}

TEST_CASE("the key table's ranges and choices give one-line messages naming the key", "[config]") {
  CHECK_THAT(errorOf(kValid + "-particles_skin 3"), Catch::Contains("particles.skin must lie in (0, 2] l0, got 3"));
  CHECK_THAT(errorOf(kValid + "-time_courant 0.6"), Catch::Contains("time.courant must lie in [0, 0.5], got 0.6"));
  CHECK_THAT(errorOf(kValid + "-parallel_rebalance_threshold 0.5"),
             Catch::Contains("parallel.rebalance_threshold must be 0 or above 1, got 0.5"));
  CHECK(readFrom(kValid + "-parallel_rebalance_threshold 0").balance.threshold == 0.0);
  CHECK_THAT(errorOf(kValid + "-output_checkpoint_keep 0"), Catch::Contains("output.checkpoint_keep must be at least 1, got 0"));
  CHECK_THAT(errorOf(kValid + "-output_checkpoint_keep 1.5"), Catch::Contains("expected a whole number"));
  CHECK_THAT(errorOf(kValid + "-fluid_viscosity -1"), Catch::Contains("fluid.viscosity must not be negative, got -1"));
  CHECK_THAT(errorOf(kValid + "-mps_re_laplacian 2"), Catch::Contains("mps.re_laplacian must lie in [re_gradient, 8) l0"));
  CHECK_THAT(errorOf(kValid + "-parallel_partitioner rcb"),
             Catch::Contains("parallel.partitioner must be 'metis' (") && Catch::Contains("got 'rcb'"));
  CHECK_THAT(errorOf(kValid + "-output_fields velocity,speed"), Catch::Contains("output.fields: unknown value 'speed'"));
  CHECK(readFrom(kValid + "-output_fields position,pressure").output_fields == std::vector<std::string>{"pressure"});
}

TEST_CASE("PETSc parses the values; its symbolic numbers and non-finite values are refused", "[config]") {
  CHECK(readFrom(kValid + "-mps_gamma 2.5e-2").mps.gamma == 0.025);
  for (const char *bad : {"PETSC_DEFAULT", "DECIDE", "nan", "inf", "1e400", "0.5x", "1,2"})
    CHECK_THAT(errorOf(kValid + "-mps_gamma " + bad), Catch::Contains("key 'mps.gamma': '" + std::string(bad) + "' is not a number"));
  CHECK_THAT(errorOf(kValid + "-motion_center 0.4,PETSC_DEFAULT,0.2"),
             Catch::Contains("key 'motion.center': 'PETSC_DEFAULT' is not a number"));
  CHECK_THAT(errorOf(kValid + "-motion_center 0.4,0.1,0.2,0.3"), Catch::Contains("expected a list of 3 numbers, got 4"));
  CHECK(readFrom(kValid + "-motion_center 0.4,0.1,0.2").motion.center.y == 0.1);
  CHECK_FALSE(readFrom(kValid + "-mps_clamp_negative_pressure no").mps.clamp_negative_pressure);
  CHECK(readFrom(kValid + "-mps_clamp_negative_pressure").mps.clamp_negative_pressure);
  CHECK_THAT(errorOf(kValid + "-mps_clamp_negative_pressure maybe"), Catch::Contains("'maybe' is not true or false"));
}

TEST_CASE("blanks around a number are no error (a sweep.csv row ends in \\r\\n)", "[config]") {
  Database d;
  REQUIRE(PetscOptionsInsertString(d.db, kValid.c_str()) == 0);
  REQUIRE(PetscOptionsSetValue(d.db, "-motion_omega", "3.23333\r") == 0);
  REQUIRE(PetscOptionsSetValue(d.db, "-motion_center", " 0.4, 0.1 ,0.2\r") == 0);
  REQUIRE(PetscOptionsSetValue(d.db, "-mps_clamp_negative_pressure", "false\r") == 0);
  const CaseConfig c = readCaseConfig("cases/test_case.yaml", d.db);
  CHECK(c.motion.omega == 3.23333);
  CHECK(c.motion.center.y == 0.1);
  CHECK_FALSE(c.mps.clamp_negative_pressure);
}

TEST_CASE("case_resolved.yaml reads back as the same case, with the solver's options", "[config]") {
  const CaseConfig c = readFrom(kValid + "-motion_omega 4.49 -motion_surge_amplitude 0.0575 -motion_roll_amplitude 4 "
                                         "-motion_roll_phase 90 -probes_P 0,0.175,0.0575 -gauges_left 0.05,0.175 "
                                         "-output_fields velocity,pressure -output_probe_mode sphere "
                                         "-mps_gradient minimum -parallel_partitioner slabs -ppe_ksp_rtol 1e-6 "
                                         "-ppe_ksp_monitor");
  const std::string yaml = toYaml(c);
  CHECK_THAT(yaml, Catch::Contains("  roll: {amplitude: 4, omega: 4.49, phase: 90}"));
  CHECK_THAT(yaml, Catch::Contains("ppe:\n") && Catch::Contains("  ksp_rtol: 1e-6\n") &&
                       Catch::Contains("  ksp_monitor: \"\"\n"));
  const CaseConfig again = readYaml(yaml);
  CHECK(toYaml(again) == yaml);
  CHECK(again.motion.dof[static_cast<int>(Dof::Roll)].phase == Approx(M_PI / 2));
  CHECK(again.probe_mode == ProbeMode::Sphere);
  CHECK(again.balance.partitioner == Partitioner::Slabs);
  const std::string with_settings = toYaml(c, {{{"ksp_type", "cg"}, {"ksp_rtol", "1e-06"}}, {"ksp_rtoll"}});
  CHECK_THAT(with_settings, Catch::Contains("ppe:\n  ksp_type: cg\n  ksp_rtol: 1e-06\n  ksp_monitor: \"\"\n"));
  CHECK_THAT(with_settings, Catch::EndsWith("# ppe options the solver had not read when it was set up (misspelled?): "
                                            "ksp_rtoll\n"));
}

TEST_CASE("every case file in cases/ is accepted", "[config]") {
  int read = 0;
  for (const auto &entry : std::filesystem::directory_iterator(MPS_CASES_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string path = entry.path().string();
    INFO(path);
    CHECK_NOTHROW(precheckCaseFile(path));
    Database d;
    REQUIRE(PetscOptionsInsertFileYAML(PETSC_COMM_SELF, d.db, path.c_str(), PETSC_TRUE) == 0);
    CHECK_NOTHROW(rejectUnknownCaseOptions(d.db));
    CHECK_NOTHROW(readCaseConfig(path, d.db));
    ++read;
  }
  CHECK(read >= 20);
}

TEST_CASE("the case-file key table merges rows that differ only in the key", "[config]") {
  const std::string table = caseKeysMarkdown();
  CHECK_THAT(table, Catch::StartsWith("| key | type | unit | default | range | meaning |\n|---|"));
  CHECK_THAT(table, Catch::Contains("| `motion.surge.omega`, `motion.sway.omega`, `motion.heave.omega`, "));
  CHECK_THAT(table, Catch::Contains("| `mps.gamma` | number | - | `0.01` | [0, 1] |"));
  CHECK_THAT(table, Catch::Contains("\\|F\\|0"));
}

TEST_CASE("ppe options keep values with blanks and a leading '-' as the case file gives them", "[config]") {
  // the values come from PETSc's own record of the options (PetscOptionsLeftGet): a monitor file
  // whose name holds blanks and " -c" is one value, not a value and an option -c.txt
  const CaseConfig c = readFrom(kValid + "-probes_P 0,0.175,0.1 -ppe_ksp_rtol 1e-7", "cases/test_case.yaml");
  Database d;
  REQUIRE(PetscOptionsInsertString(d.db, (kValid + "-probes_P 0,0.175,0.1").c_str()) == 0);
  REQUIRE(PetscOptionsSetValue(d.db, "-ppe_ksp_monitor", "ascii:/tmp/a b -c.txt") == 0);
  REQUIRE(PetscOptionsSetValue(d.db, "-ppe_ksp_rtol", "-1e-7") == 0);
  const CaseConfig spaced = readCaseConfig("cases/test_case.yaml", d.db);
  std::map<std::string, std::string> options;
  for (const SolverOption &o : spaced.solver_options) options[o.name] = o.value;
  CHECK(options.size() == 2);
  CHECK(options["ksp_monitor"] == "ascii:/tmp/a b -c.txt");
  CHECK(options["ksp_rtol"] == "-1e-7");
  CHECK(spaced.probes.size() == 1);
  REQUIRE(c.solver_options.size() == 1);
  CHECK(c.solver_options[0].value == "1e-7");
}
