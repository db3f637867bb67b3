// The command line as a user meets it: exit statuses, one-line errors, and no result files after a
// bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include "ascent/io/mission_file.hpp"

namespace fs = std::filesystem;

namespace {

struct Outcome {
  int status;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

Outcome run_cli(const std::string& args, const fs::path& work) {
  fs::create_directories(work);
  const fs::path out = work / "stdout.txt", err = work / "stderr.txt";
  const std::string command = "cd \"" + work.string() + "\" && \"" + ASCENT_CLI_PATH + "\" " +
                              args + " > \"" + out.string() + "\" 2> \"" + err.string() + "\"";
  const int raw = std::system(command.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

// A folder `name` of this process's scratch folder, empty; the whole scratch folder is removed
// when the process ends (the runs leave megabytes of results in it).
fs::path scratch(const std::string& name) {
  static const struct Root {
    fs::path path = fs::temp_directory_path() / ("ascent_cli_" + std::to_string(::getpid()));
    ~Root() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  } root;
  const fs::path p = root.path / name;
  fs::remove_all(p);
  return p;
}

/// An example's text with its data files named by absolute paths, for a copy elsewhere.
std::string with_examples_data(std::string text) {
  // NOTE: appended piece by piece: operator+ chains trip GCC 12's false -Wrestrict.
  std::string absolute = "\"";
  absolute += ASCENT_EXAMPLES_DIR;
  absolute += "/data/";
  const std::string data = "\"data/";
  for (std::size_t p = 0; (p = text.find(data, p)) != std::string::npos; p += absolute.size())
    text.replace(p, data.size(), absolute);
  return text;
}

}  // namespace

TEST(Cli, VersionAndHelp) {
  const Outcome v = run_cli("--version", scratch("version"));
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out, std::string("ascent ") + ASCENT_VERSION + "\n");
  const Outcome h = run_cli("--help", scratch("help"));
  EXPECT_EQ(h.status, 0);
  for (const char* command : {"run", "validate", "plot", "atmosphere"})
    EXPECT_NE(h.out.find(command), std::string::npos) << command;
  EXPECT_EQ(run_cli("--no-such-option", scratch("bad_option")).status, 2);
}

TEST(Cli, RunWritesEveryResultFile) {
  const fs::path work = scratch("run");
  const Outcome r =
      run_cli("run \"" + std::string(ASCENT_EXAMPLES_DIR) + "/calisto.toml\" --out out", work);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  for (const char* f : {"trajectory.csv", "events.csv", "summary.json", "ground_track.kml"})
    EXPECT_GT(fs::file_size(work / "out" / f), 100u) << f;
  EXPECT_FALSE(fs::exists(work / "out" / "trajectory.csv.part"));
  EXPECT_NE(r.out.find("apogee"), std::string::npos);
  // With no mission, the bundled Calisto flies into ./calisto.
  const fs::path work2 = scratch("default");
  ASSERT_EQ(run_cli("run", work2).status, 0);
  EXPECT_TRUE(fs::exists(work2 / "calisto" / "summary.json"));
}

// A run first removes what an earlier run left (so a failed run leaves nothing to pass for its
// own), but only once the mission file has been read: a bad file leaves the folder as it was.
TEST(Cli, RunReplacesEarlierResultsOnlyAfterTheMissionIsRead) {
  const fs::path work = scratch("replace");
  const char* results[] = {"trajectory.csv", "events.csv", "summary.json", "ground_track.kml"};
  fs::create_directories(work / "out");
  for (const char* f : results) std::ofstream(work / "out" / f) << "stale\n";
  std::ofstream(work / "out" / "trajectory.png") << "a plot\n";
  std::ofstream(work / "bad.toml") << "[mission\n";
  EXPECT_EQ(run_cli("run bad.toml --out out", work).status, 2);
  for (const char* f : results) EXPECT_EQ(slurp(work / "out" / f), "stale\n") << f;

  const Outcome r =
      run_cli("run \"" + std::string(ASCENT_EXAMPLES_DIR) + "/calisto.toml\" --out out", work);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(work / "out" / "trajectory.csv").rfind("time_s,stage,", 0), 0u);
  EXPECT_EQ(slurp(work / "out" / "events.csv").rfind("event,label,", 0), 0u);
  EXPECT_EQ(slurp(work / "out" / "summary.json").rfind("{", 0), 0u);
  EXPECT_EQ(slurp(work / "out" / "ground_track.kml").rfind("<?xml", 0), 0u);
  EXPECT_EQ(slurp(work / "out" / "trajectory.png"), "a plot\n");  // the plots are not results
}

// `run --plots` names its folder after the mission file, and the plotting interpreter once took
// that name through /bin/sh: a mission named `m$(touch PWNED).toml` ran `touch`. The name must
// reach the script as text (the interpreter is started with an argument vector).
TEST(Cli, PlotsNeverHandAFolderNameToAShell) {
  const fs::path work = scratch("injection");
  fs::create_directories(work / "data");
  for (const char* f : {"Cesaroni_M1670.eng", "calisto_drag_curve.csv"})
    fs::copy_file(fs::path(ASCENT_EXAMPLES_DIR) / "data" / f, work / "data" / f);
  const std::string name = "m$(touch PWNED)`touch PWNED2`";
  fs::copy_file(fs::path(ASCENT_EXAMPLES_DIR) / "calisto.toml", work / (name + ".toml"));
  // Single quotes keep the test's own shell from expanding the name.
  const Outcome r = run_cli("run '" + name + ".toml' --plots", work);
  EXPECT_FALSE(fs::exists(work / "PWNED"));
  EXPECT_FALSE(fs::exists(work / "PWNED2"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(work / name / "summary.json"));
  EXPECT_TRUE(fs::exists(work / name / "height.png")) << r.err;
  const Outcome p = run_cli("plot '" + name + "'", work);
  EXPECT_EQ(p.status, 0) << p.err;
  EXPECT_FALSE(fs::exists(work / "PWNED"));
  EXPECT_FALSE(fs::exists(work / "PWNED2"));
}

TEST(Cli, AtmosphereTable) {
  const Outcome r = run_cli("atmosphere --from 0 --to 10000 --step 5000", scratch("atm"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("288.1500"), std::string::npos) << r.out;  // T0 of US 1976
  EXPECT_EQ(run_cli("atmosphere --step 0", scratch("atm2")).status, 2);
}

// Every malformed mission of the corpus: exit status 2, one line on stderr naming the file (the
// exact text is asserted by the MissionFileCorpus tests), and no result folder.
TEST(Cli, EveryMalformedMissionExitsWithStatus2AndWritesNothing) {
  const fs::path corpus = fs::path(ASCENT_TEST_DATA_DIR) / "mission_errors";
  int n = 0;
  for (const auto& entry : fs::directory_iterator(corpus)) {
    if (entry.path().extension() != ".toml") continue;
    ++n;
    const std::string name = entry.path().stem().string();
    const fs::path work = scratch("corpus_" + name);
    std::string expected;
    try {
      ascent::io::read_mission(entry.path());
    } catch (const ascent::io::InputError& e) {
      expected = e.what();
    }
    ASSERT_FALSE(expected.empty()) << name << " is not malformed";
    for (const char* verb : {"run", "validate", "target", "optimize"}) {
      const std::string args = std::string(verb) + " \"" + entry.path().string() + "\"" +
                               (std::string(verb) != "validate" ? " --out out" : "");
      const Outcome r = run_cli(args, work);
      EXPECT_EQ(r.status, 2) << name << " " << verb;
      EXPECT_EQ(r.err, expected + "\n") << name << " " << verb;
      EXPECT_TRUE(r.out.empty()) << name;
      EXPECT_FALSE(fs::exists(work / "out")) << name << ": a result folder was written";
    }
  }
  EXPECT_GE(n, 25);
}

// `ascent target`: a progress line per iteration, the solved files, exit status 0.
TEST(Cli, TargetWritesTheSolutionAndTheSolvedFlight) {
  const fs::path work = scratch("target");
  const Outcome r = run_cli(
      "target \"" + std::string(ASCENT_EXAMPLES_DIR) + "/orbital_launcher_target.toml\" --out out",
      work);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_EQ(r.out.rfind("iteration 1 (flights 1): steering.phases[1].elevation_deg[1][1] = 84;", 0),
            0u)
      << r.out;
  EXPECT_NE(r.out.find("targeting: goals met after"), std::string::npos) << r.out;
  for (const char* f : {"solved.toml", "iterations.csv", "trajectory.csv", "events.csv",
                        "summary.json", "ground_track.kml"})
    EXPECT_GT(fs::file_size(work / "out" / f), 100u) << f;
  const std::string csv = slurp(work / "out" / "iterations.csv");
  EXPECT_EQ(csv.rfind("flight,iteration,kind,steering.phases[1].elevation_deg[1][1],"
                      "residual_orbit.apoapsis_height_m,residual_orbit.periapsis_height_m,"
                      "objective\n1,1,iterate,84,",
                      0),
            0u)
      << csv;
}

// Goals out of reach (a 300 km apoapsis, where the kick's bounds give 375 km at least): exit
// status 3, the best point written, and each goal missed named with its miss.
TEST(Cli, TargetOutOfReachExitsWithStatus3AndNamesTheGoalMissed) {
  const fs::path work = scratch("target_out_of_reach");
  fs::create_directories(work);
  std::string text = slurp(fs::path(ASCENT_EXAMPLES_DIR) / "orbital_launcher_target.toml");
  const std::string goal = "value = 500000.0";
  ASSERT_NE(text.find(goal), std::string::npos);
  text.replace(text.find(goal), goal.size(), "value = 300000.0");
  std::ofstream(work / "low.toml") << with_examples_data(text);
  const Outcome r = run_cli("target low.toml --out out", work);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("ascent: error: targeting did not converge"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("goal missed: orbit.apoapsis_height_m "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(", goal = 300000 ± 500: off by "), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("goal missed: orbit.periapsis_height_m"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(work / "out" / "solved.toml"));
  EXPECT_TRUE(fs::exists(work / "out" / "summary.json"));
}

// `ascent optimize` of a file without an objective, and a goal that the flight does not report:
// exit status 2, one message at the table or the goal, nothing written.
TEST(Cli, TargetingBadInputExitsWithStatus2AndWritesNothing) {
  const fs::path work = scratch("optimize_no_objective");
  const std::string file = std::string(ASCENT_EXAMPLES_DIR) + "/orbital_launcher_target.toml";
  const Outcome r = run_cli("optimize \"" + file + "\" --out out", work);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("orbital_launcher_target.toml:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(": error: ascent optimize needs an 'objective' in [targeting]"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(work / "out"));

  // A goal the start point's flight does not report: Calisto has no orbit.
  const fs::path work2 = scratch("target_goal_not_reported");
  fs::create_directories(work2);
  std::string text = slurp(fs::path(ASCENT_EXAMPLES_DIR) / "calisto_target.toml");
  text.replace(text.find("\"impact.latitude_deg\""), std::string("\"impact.latitude_deg\"").size(),
               "\"orbit.inclination_deg\"");
  std::ofstream(work2 / "no_orbit.toml") << with_examples_data(text);
  const Outcome g = run_cli("target no_orbit.toml --out out", work2);
  EXPECT_EQ(g.status, 2);
  EXPECT_NE(g.err.find("no_orbit.toml:"), std::string::npos) << g.err;
  EXPECT_NE(g.err.find(": error: the flight at the start point reports no orbit.inclination_deg"),
            std::string::npos)
      << g.err;
  EXPECT_FALSE(fs::exists(work2 / "out"));
}

TEST(Cli, CheckRunsTheVerificationSuite) {
  const Outcome r = run_cli("check", scratch("check"));
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("checks pass"), std::string::npos);
  EXPECT_EQ(r.out.find("FAIL"), std::string::npos);
}

TEST(Cli, AnalyticProjectilePrintsTheClosedForms) {
  const Outcome r =
      run_cli("analytic projectile --speed-m-s 100 --elevation-deg 45", scratch("an"));
  ASSERT_EQ(r.status, 0) << r.err;
  // v0² / g at 45°: 100² / 9.80665 = 1019.71621 m.
  EXPECT_NE(r.out.find("1019.71621 m"), std::string::npos) << r.out;
  EXPECT_EQ(run_cli("analytic projectile --speed-m-s -1", scratch("an2")).status, 2);
}

TEST(Cli, MonteCarloWritesItsStudy) {
  const fs::path work = scratch("mc");
  const Outcome r = run_cli("montecarlo \"" + std::string(ASCENT_EXAMPLES_DIR) +
                                "/calisto_dispersed.toml\" --samples 20 --threads 2 --out mc",
                            work);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"samples.csv", "statistics.json", "dispersion.kml"})
    EXPECT_TRUE(fs::exists(work / "mc" / f)) << f;
}
