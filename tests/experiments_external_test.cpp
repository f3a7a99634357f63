// External planners (planners/EXTERNAL.md): the reply parser, a protocol round trip whose request is checked
// field by field against a map written here, examples/planners/grid.py through a real sweep with
// one entry per failure class beside it, config validation, and `vigil place --command`.
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "common/input_error.hpp"
#include "experiments/external/external_planner.hpp"
#include "experiments/pipeline/pipeline.hpp"
#include "experiments/sweep/config.hpp"
#include "tests/test_support.hpp"

namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

const fs::path kRepo = fs::path(VIGIL_TEST_DATA).parent_path().parent_path();
const fs::path kScripts = fs::path(VIGIL_TEST_DATA) / "external";
const fs::path kGrid = kRepo / "examples" / "planners" / "grid.py";
// The Debian python3 that scripts/setup installs, when present: a version manager's shim on PATH
// can take a second per start, and these tests start Python about a hundred times.
const std::string kPython = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";

fs::path scratch() {
  static const fs::path dir = [] {
    auto d = fs::temp_directory_path() / ("vigil_external_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }
// Appended rather than `"'" + p.string() + "'"`, for which GCC 12's inlined std::string
// operator+ gives a false -Wrestrict warning.
std::string q(const fs::path& p) {
  std::string quoted = "'";
  quoted += p.string();
  quoted += "'";
  return quoted;
}

// --- the reply ----------------------------------------------------------------------------------

std::string reply_error(const std::string& text) {
  try {
    vigil::external::parse_reply(text, "OUT");
  } catch (const vigil::external::ExternalPlannerError& e) {
    EXPECT_EQ(e.kind, "external_output") << e.what();
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << text;
  return "";
}

TEST(ExternalReply, ShapesAndMessages) {
  const auto ok = vigil::external::parse_reply(R"({"guards": [[1, 2.5], [-3e2, 0]], "stats": {"n": 2}, "protocol": 1})", "OUT");
  ASSERT_EQ(ok.guards.size(), 2u);
  EXPECT_EQ(ok.guards[1].x, -300.0);
  EXPECT_EQ(ok.stats, json({{"n", 2}}));
  EXPECT_TRUE(vigil::external::parse_reply(R"({"guards": []})", "OUT").guards.empty());

  EXPECT_NE(reply_error("").find("OUT: is empty"), std::string::npos);
  EXPECT_NE(reply_error("hello").find("OUT:1: invalid JSON"), std::string::npos);
  EXPECT_NE(reply_error("{\"guards\": [[NaN, 0]]}").find("NaN and Infinity are not JSON"), std::string::npos);
  EXPECT_NE(reply_error("{\n\"guards\": [[1e400, 0]]}").find("OUT:2: invalid JSON"), std::string::npos);
  EXPECT_NE(reply_error("[[1, 2]]").find("OUT: $: expected an object"), std::string::npos);
  EXPECT_NE(reply_error(R"({"guard": [[1, 2]]})").find("$: unknown key \"guard\""), std::string::npos);
  EXPECT_NE(reply_error(R"({"stats": {}})").find("$: missing required key \"guards\""), std::string::npos);
  EXPECT_NE(reply_error(R"({"guards": {"x": 1}})").find("$.guards: expected a list"), std::string::npos);
  EXPECT_NE(reply_error(R"({"guards": [[1, 2], [1, "2"]]})").find("$.guards[1]: expected a pair of finite numbers"),
            std::string::npos);
  EXPECT_NE(reply_error(R"({"guards": [[1, 2, 3]]})").find("$.guards[0]:"), std::string::npos);
  EXPECT_NE(reply_error(R"({"guards": [[1, 2]], "stats": [1]})").find("$.stats: expected an object"), std::string::npos);
  EXPECT_NE(reply_error(R"({"guards": [], "protocol": 2})").find("$.protocol: this harness speaks protocol 1"),
            std::string::npos);
}

// --- the protocol round trip --------------------------------------------------------------------

// A 10 x 8 m room with a 2 x 2 m pillar, written here: the expected W needs no code of ours.
const char* kRoom = "[SCALE]\n1\n\n[BORDER]\n0 0\n10 0\n10 8\n0 8\n\n[OBSTACLE]\n3 3\n3 5\n5 5\n5 3\n";

double shoelace(const json& ring) {
  double twice = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const auto& a = ring[i];
    const auto& b = ring[(i + 1) % ring.size()];
    twice += a[0].get<double>() * b[1].get<double>() - b[0].get<double>() * a[1].get<double>();
  }
  return twice / 2;
}

std::set<std::pair<double, double>> vertex_set(const json& ring) {
  std::set<std::pair<double, double>> out;
  for (const auto& p : ring) out.insert({p[0].get<double>(), p[1].get<double>()});
  return out;
}

struct EchoRun {
  json request;
  std::size_t request_bytes = 0;
  json solution;
};

EchoRun echo(const fs::path& map_file, const std::string& range, double robot_radius, std::uint64_t seed,
             const json& guards) {
  const auto env = vigil::experiments::load_environment(map_file.string(), {}, {vigil::experiments::kPaperRelevance, robot_radius});
  const auto echo_to = scratch() / ("echo-" + range + "-" + std::to_string(robot_radius) + ".json");
  vigil::experiments::PlacementSpec spec;
  spec.algorithm = "external";
  spec.range = {range == "inf" ? INFINITY : std::stod(range), 24};
  spec.seed = seed;
  spec.overrides = {{"echo_to", echo_to.string()},
                    {"guards", guards},
                    {"stats", {{"note", "ünïcode ok"}, {"list", {1, 2.5, nullptr}}}},
                    {"typo_is_fine", "the harness does not check"}};
  spec.command = vigil::external::Command{{kPython, (kScripts / "echo.py").string()}, 60};
  EchoRun run;
  run.solution = vigil::experiments::place_guards(env, spec);
  const std::string text = vigil::test::read_text(echo_to);
  run.request = json::parse(text);
  run.request_bytes = text.size();
  return run;
}

TEST(ExternalProtocol, RoundTripEveryField) {
  const auto map_file = scratch() / "room.txt";
  write(map_file, kRoom);
  // W's eight vertices see all of W at d = inf (every point sees a vertex of its polygon).
  const json guards = {{0, 0}, {10, 0}, {10, 8}, {0, 8}, {3, 3}, {3, 5}, {5, 5}, {5, 3}};
  const std::uint64_t seed = 18446744073709551557ull;  // beyond 2^63: must arrive unchanged
  const auto run = echo(map_file, "inf", 0, seed, guards);
  const json& r = run.request;

  std::set<std::string> keys;
  for (const auto& item : r.items()) keys.insert(item.key());
  EXPECT_EQ(keys, (std::set<std::string>{"protocol", "map", "map_file", "workspace", "range", "disk_vertices", "seed", "params"}));
  EXPECT_EQ(r["protocol"], 1);
  EXPECT_EQ(r["map"], map_file.string());
  EXPECT_EQ(r["map_file"], fs::absolute(map_file).lexically_normal().string());
  EXPECT_EQ(r["range"], "inf");
  EXPECT_EQ(r["disk_vertices"], 24);
  EXPECT_EQ(r["seed"].get<std::uint64_t>(), seed);
  EXPECT_EQ(r["params"]["typo_is_fine"], "the harness does not check");
  EXPECT_EQ(r["params"]["guards"], guards);
  EXPECT_EQ(r["params"]["stats"]["note"], "ünïcode ok");

  const json& w = r["workspace"];
  EXPECT_EQ(w["units"], "m");
  EXPECT_EQ(w["relevance"], 0.05);
  EXPECT_EQ(w["robot_radius"], 0.0);
  EXPECT_NEAR(w["area"].get<double>(), 80.0 - 4.0, 1e-9);
  ASSERT_EQ(w["parts"].size(), 1u);
  const json& part = w["parts"][0];
  EXPECT_EQ(vertex_set(part["outer"]), (std::set<std::pair<double, double>>{{0, 0}, {10, 0}, {10, 8}, {0, 8}}));
  EXPECT_EQ(part["outer"].size(), 4u);  // first vertex not repeated
  EXPECT_NEAR(shoelace(part["outer"]), 80.0, 1e-9);  // counter-clockwise: positive
  ASSERT_EQ(part["holes"].size(), 1u);
  EXPECT_EQ(vertex_set(part["holes"][0]), (std::set<std::pair<double, double>>{{3, 3}, {3, 5}, {5, 5}, {5, 3}}));
  EXPECT_NEAR(shoelace(part["holes"][0]), -4.0, 1e-9);  // clockwise: negative
  EXPECT_NE(w["orientation"].get<std::string>().find("counter-clockwise"), std::string::npos);

  // What came back: the guards as given, verified complete, the stats and the log.
  const json& s = run.solution;
  EXPECT_EQ(s["algorithm"], "external");
  EXPECT_EQ(s["command"], json({kPython, (kScripts / "echo.py").string()}));
  EXPECT_EQ(s["guards"], guards);
  EXPECT_GT(s["coverage"]["covered_fraction"].get<double>(), 1 - 1e-9);
  EXPECT_EQ(s["params"], r["params"]);
  EXPECT_EQ(s["stats"]["planner"]["reply"], r["params"]["stats"]);
  EXPECT_EQ(s["stats"]["planner"]["exit_status"], 0);
  EXPECT_EQ(s["log"], "echo: received " + std::to_string(run.request_bytes) + " bytes\n");
}

TEST(ExternalProtocol, TheWorkspaceAfterTheRobotRadiusShrink) {
  const auto map_file = scratch() / "room.txt";
  write(map_file, kRoom);
  // The shrunk room's four corners see all of it at a range beyond its diagonal (11.4 m).
  const json guards = {{0.5, 0.5}, {9.5, 7.5}, {0.5, 7.5}, {9.5, 0.5}};
  const auto run = echo(map_file, "12.5", 0.5, 1, guards);
  const json& w = run.request["workspace"];
  EXPECT_EQ(run.request["range"], 12.5);
  EXPECT_EQ(w["robot_radius"], 0.5);
  ASSERT_EQ(w["parts"].size(), 1u);
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (const auto& p : w["parts"][0]["outer"]) {
    xmin = std::min(xmin, p[0].get<double>()), xmax = std::max(xmax, p[0].get<double>());
    ymin = std::min(ymin, p[1].get<double>()), ymax = std::max(ymax, p[1].get<double>());
  }
  EXPECT_NEAR(xmin, 0.5, 1e-6);
  EXPECT_NEAR(xmax, 9.5, 1e-6);
  EXPECT_NEAR(ymin, 0.5, 1e-6);
  EXPECT_NEAR(ymax, 7.5, 1e-6);
  ASSERT_EQ(w["parts"][0]["holes"].size(), 1u);
  const auto& hole = w["parts"][0]["holes"][0];
  EXPECT_LT(shoelace(hole), 0);
  for (const auto& p : hole) {  // the pillar grown by 0.5 m: within [2.5, 5.5]^2, outside [3, 5]^2
    const double x = p[0].get<double>(), y = p[1].get<double>();
    EXPECT_TRUE(x >= 2.5 - 1e-6 && x <= 5.5 + 1e-6 && y >= 2.5 - 1e-6 && y <= 5.5 + 1e-6) << x << " " << y;
    EXPECT_FALSE(x > 3 + 1e-6 && x < 5 - 1e-6 && y > 3 + 1e-6 && y < 5 - 1e-6) << x << " " << y;
  }
  // 9 x 7 minus the grown pillar: 2 x 2 + four 2 x 0.5 strips + a disk of radius 0.5 (polygonal).
  EXPECT_NEAR(w["area"].get<double>(), 63.0 - (4.0 + 4.0 + M_PI * 0.25), 0.02);
  EXPECT_NEAR(shoelace(w["parts"][0]["outer"]) + shoelace(hole), w["area"].get<double>(), 1e-6);
}

TEST(ExternalProtocol, FailuresOfThePipelineCarryTheirKind) {
  const auto env = vigil::experiments::load_environment("generated:office:1", {}, {vigil::experiments::kPaperRelevance, 0});
  auto run = [&](const std::string& mode, double timeout) -> std::pair<std::string, std::string> {
    vigil::experiments::PlacementSpec spec;
    spec.algorithm = "external";
    spec.range = {5, 24};
    spec.command = vigil::external::Command{{kPython, (kScripts / "misbehave.py").string(), mode}, timeout};
    try {
      vigil::experiments::place_guards(env, spec);
    } catch (const vigil::external::ExternalPlannerError& e) {
      return {e.kind, e.what()};
    }
    return {"accepted", ""};
  };
  EXPECT_EQ(run("exit3", 60).first, "external_exit");
  EXPECT_NE(run("exit3", 60).second.find("giving up on purpose"), std::string::npos);
  EXPECT_EQ(run("kill9", 60).first, "external_signal");
  EXPECT_EQ(run("sleep", 0.5).first, "external_timeout");
  EXPECT_EQ(run("garbage", 60).first, "external_output");
  EXPECT_EQ(run("nan", 60).first, "external_output");
  EXPECT_EQ(run("pair", 60).first, "external_output");
  EXPECT_EQ(run("far", 60).first, "external_outside");
  EXPECT_EQ(run("few", 60).first, "external_coverage");
  const auto flood = run("flood", 60);
  EXPECT_EQ(flood.first, "external_output");
  EXPECT_NE(flood.second.find("wrote more than 67108864 bytes to standard output, the limit"), std::string::npos) << flood.second;

  vigil::experiments::PlacementSpec spec;  // a program that vanished after the config was loaded
  spec.algorithm = "external";
  spec.range = {5, 24};
  spec.command = vigil::external::Command{{(scratch() / "vanished.py").string()}, 60};
  try {
    vigil::experiments::place_guards(env, spec);
    ADD_FAILURE() << "accepted";
  } catch (const vigil::external::ExternalPlannerError& e) {
    EXPECT_EQ(e.kind, "external_start") << e.what();
  }
}

TEST(ExternalProtocol, GridPlannerIsDeterministicAndCovers) {
  for (const std::string map : {"generated:office:1", "generated:hall:1", "generated:maze:1"}) {
    const auto env = vigil::experiments::load_environment(map, {}, {vigil::experiments::kPaperRelevance, 0});
    for (const double d : {double(INFINITY), 5.0, 2.0}) {
      vigil::experiments::PlacementSpec spec;
      spec.algorithm = "external";
      spec.range = {d, 24};
      spec.command = vigil::external::Command{{kPython, kGrid.string()}, 120};
      const auto a = vigil::experiments::place_guards(env, spec);  // throws unless exactly covered
      const auto b = vigil::experiments::place_guards(env, spec);
      EXPECT_EQ(vigil::experiments::without_timings(a), vigil::experiments::without_timings(b)) << map << " d=" << d;
      EXPECT_GT(a["coverage"]["covered_fraction"].get<double>(), 1 - 1e-9);  // complete up to slivers ≤ ε_A
      std::printf("grid.py %s d=%g: %zu guards\n", map.c_str(), d, a["guards"].size());
    }
  }
}

// --- configs ------------------------------------------------------------------------------------

std::string config_error(const std::string& algorithms, const fs::path& dir) {
  const std::string text = R"({"maps": ["generated:office:1"], "ranges": [5], "seeds": 1, "algorithms": )" + algorithms + "}";
  try {
    vigil::sweep::parse_config_text(text, (dir / "c.json").string(), {});
  } catch (const vigil::InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(ExternalConfig, EntriesAreValidatedWithJsonPaths) {
  const auto dir = scratch() / "configs";
  fs::create_directories(dir);
  const std::string c = (dir / "c.json").string();
  EXPECT_EQ(config_error(R"([{"label": "X", "planner": "cpp", "command": ["true"]}])", dir),
            c + ": $.algorithms[0]: expected exactly one of \"planner\" (a built-in planner) and \"command\" (an external "
                "planner, planners/EXTERNAL.md)");
  EXPECT_EQ(config_error(R"([{"label": "X"}])", dir).rfind(c + ": $.algorithms[0]: expected exactly one of", 0), 0u);
  EXPECT_EQ(config_error(R"([{"label": "X", "command": []}])", dir), c + ": $.algorithms[0].command: expected a non-empty list");
  EXPECT_EQ(config_error(R"([{"label": "X", "command": "python3 x.py"}])", dir),
            c + ": $.algorithms[0].command: expected a list, got string");
  EXPECT_EQ(config_error(R"([{"label": "X", "command": ["python3", 3]}])", dir),
            c + ": $.algorithms[0].command[1]: expected a string, got number");
  EXPECT_EQ(config_error(R"([{"label": "X", "command": ["vigil-no-such-program-xyz"]}])", dir),
            c + ": $.algorithms[0].command[0]: \"vigil-no-such-program-xyz\" is not found on PATH");
  EXPECT_EQ(config_error(R"([{"label": "X", "command": ["./missing.py"]}])", dir),
            c + ": $.algorithms[0].command[0]: " + (dir / "missing.py").string() + ": no such file");
  EXPECT_EQ(config_error(R"([{"label": "X", "command": ["python3", ""]}])", dir),
            c + ": $.algorithms[0].command[1]: expected a non-empty string");
  EXPECT_EQ(config_error(R"([{"label": "X", "command": ["true"], "timeout_s": 0}])", dir),
            c + ": $.algorithms[0].timeout_s: expected a time limit in seconds > 0, got 0");
  EXPECT_EQ(config_error(R"([{"label": "X", "command": ["true"], "timeout_s": "1"}])", dir),
            c + ": $.algorithms[0].timeout_s: expected a time limit in seconds, got string");
  EXPECT_EQ(config_error(R"([{"label": "X", "planner": "cpp", "timeout_s": 5}])", dir),
            c + ": $.algorithms[0].timeout_s: applies to a \"command\" entry only");
  EXPECT_EQ(config_error(R"([{"label": "X", "command": ["true"], "params": [1]}])", dir),
            c + ": $.algorithms[0].params: expected an object, got array");
  EXPECT_EQ(config_error(R"([{"label": "X", "command": ["true"], "parms": {}}])", dir).rfind(
                c + ": $.algorithms[0]: unknown key \"parms\" (known: ", 0),
            0u);
}

TEST(ExternalConfig, RelativePathsAreResolvedAgainstTheConfigsFolder) {
  const auto dir = scratch() / "resolve";
  fs::create_directories(dir / "sub");
  write(dir / "sub" / "plan.py", "import sys\n");
  write(dir / "run.sh", "#!/bin/sh\n");
  fs::permissions(dir / "run.sh", fs::perms::owner_all);
  const std::string text = R"({"maps": ["generated:office:1"], "ranges": [5], "seeds": [4], "algorithms": [
    {"label": "A", "command": ["python3", "sub/plan.py", "--fast", "not-a-file", "sub"], "params": {"k": [1, "x"]}},
    {"label": "B", "command": ["./run.sh", "-v"], "timeout_s": 7.5}]})";
  const auto config = vigil::sweep::parse_config_text(text, (dir / "c.json").string(), {});
  ASSERT_EQ(config.algorithms.size(), 2u);
  const auto& a = config.algorithms[0];
  ASSERT_TRUE(a.command);
  EXPECT_EQ(a.planner, "external");
  EXPECT_EQ(a.command->argv, (std::vector<std::string>{"python3", (dir / "sub" / "plan.py").string(), "--fast",
                                                      "not-a-file", (dir / "sub").string()}));
  EXPECT_EQ(a.command->timeout_s, 600);
  EXPECT_EQ(a.params, json({{"k", {1, "x"}}}));
  EXPECT_EQ(config.algorithms[1].command->argv, (std::vector<std::string>{(dir / "run.sh").string(), "-v"}));
  EXPECT_EQ(config.algorithms[1].command->timeout_s, 7.5);
  // The resolved config states the absolute words and loads again to itself.
  const json& resolved = config.resolved["algorithms"][0];
  EXPECT_EQ(resolved["command"][1], (dir / "sub" / "plan.py").string());
  EXPECT_EQ(resolved["timeout_s"], 600.0);
  EXPECT_FALSE(resolved.contains("planner"));
  const auto again = vigil::sweep::parse_config(config.resolved, "/elsewhere/config.json", {});
  EXPECT_EQ(again.resolved, config.resolved);
}

// --- a real sweep: grid.py beside every failure class ---------------------------------------------

std::map<std::string, json> records_of(const fs::path& runs) {
  std::map<std::string, json> out;
  std::ifstream in(runs);
  for (std::string line; std::getline(in, line);) {
    const json r = json::parse(line);
    out[r["job"].get<std::string>()] = r;
  }
  return out;
}

TEST(ExternalSweep, GridPlannerAndEveryFailureClass) {
  VIGIL_REQUIRE_EXE();
  const auto dir = scratch() / "sweep";
  fs::create_directories(dir);
  const std::string misbehave = (kScripts / "misbehave.py").string();
  auto entry = [&](const std::string& label, const std::string& mode, double timeout = 60) {
    return json{{"label", label}, {"command", {kPython, misbehave, mode}}, {"timeout_s", timeout}, {"seeds", {1}}};
  };
  // grid.py by a path relative to the config's folder, so that resolution is exercised too.
  fs::copy_file(kGrid, dir / "grid.py", fs::copy_options::overwrite_existing);
  const json config = {
      {"maps", {"generated:office:1", "generated:hall:1"}},
      {"ranges", {"inf", 5}},
      {"seeds", 2},
      {"algorithms",
       {{{"label", "CPP"}, {"planner", "cpp"}, {"seeds", {1}}},
        {{"label", "GRID"}, {"command", {kPython, "grid.py"}}},
        entry("EXIT3", "exit3"), entry("KILL9", "kill9"), entry("SLOW", "sleep", 1), entry("GARBAGE", "garbage"),
        entry("NAN", "nan"), entry("PAIR", "pair"), entry("FAR", "far"), entry("FEW", "few")}},
      {"tsp", {{"seed", 1}}}};
  write(dir / "config.json", config.dump(2));
  const auto out = dir / "out";
  const auto sweep = vigil::test::run_vigil("sweep " + q(dir / "config.json") + " --out " + q(out) + " -j 2");
  ASSERT_EQ(sweep.exit_code, 0) << sweep.output;
  const auto records = records_of(out / "runs.jsonl");
  ASSERT_EQ(records.size(), 4u * (1 + 2 + 8)) << sweep.output;

  struct Expect {
    std::string kind, text;
  };
  const std::map<std::string, Expect> expected = {
      {"EXIT3", {"external_exit", "exited with status 3; standard error ends: misbehave: giving up on purpose"}},
      {"KILL9", {"external_signal", "killed by signal 9"}},
      {"SLOW", {"external_timeout", "timed out after 1 s (process group sent SIGTERM, then SIGKILL after 2 s; ended by signal"}},
      {"GARBAGE", {"external_output", ":1: invalid JSON: "}},
      {"NAN", {"external_output", "NaN and Infinity are not JSON"}},
      {"PAIR", {"external_output", "$.guards[1]: expected a pair of finite numbers [x, y], got [1.0,\"two\"]"}},
      {"FAR", {"external_outside", "$.guards[1]: [1000000000.0,0.0] lies outside the workspace W"}},
      {"FEW", {"external_coverage", "uncovered pieces"}},
  };
  int grid_ok = 0;
  for (const auto& [id, r] : records) {
    const std::string label = r["algorithm"];
    if (label == "CPP") {
      EXPECT_EQ(r["status"], "ok") << id;
      continue;
    }
    EXPECT_EQ(r["planner"], "external") << id;
    ASSERT_TRUE(r.contains("command")) << id;
    if (label == "GRID") {
      EXPECT_EQ(r["status"], "ok") << id << ": " << r.value("error", "");
      EXPECT_EQ(r["command"], json({kPython, (dir / "grid.py").string()}));
      EXPECT_GT(r["coverage"]["covered_fraction"].get<double>(), 1 - 1e-9) << id;
      EXPECT_GT(r["tour"]["length"].get<double>(), 0) << id;
      EXPECT_EQ(r["log"], "") << id;
      EXPECT_TRUE(r["stats"]["planner"]["reply"].contains("grid_points")) << id;
      ++grid_ok;
      continue;
    }
    const auto& e = expected.at(label);
    EXPECT_EQ(r["status"], "failed") << id;
    EXPECT_EQ(r["error_kind"], e.kind) << id << ": " << r.value("error", "");
    EXPECT_NE(r["error"].get<std::string>().find(e.text), std::string::npos) << id << ": " << r["error"];
    EXPECT_NE(r["error"].get<std::string>().find("external planner `" + kPython + " " + misbehave + " "), std::string::npos) << id;
    EXPECT_TRUE(r.contains("log")) << id;
    if (label == "EXIT3") {
      EXPECT_EQ(r["log"], "misbehave: giving up on purpose\n");
    }
  }
  EXPECT_EQ(grid_ok, 8);

  // The tables: GRID beside CPP, every failure listed with its reason.
  const auto tables = vigil::test::run_vigil("tables " + q(out));
  ASSERT_EQ(tables.exit_code, 0) << tables.output;
  const std::string failures = vigil::test::read_text(out / "tables" / "failures.md");
  EXPECT_NE(failures.find("32 of 44 records failed"), std::string::npos) << failures;
  for (const auto& [label, e] : expected) {
    EXPECT_NE(failures.find("hall-1/d=5/" + label + "/seed=1"), std::string::npos) << label;
    EXPECT_NE(failures.find(e.kind), std::string::npos) << label;
  }
  bool grid_in_a_table = false;
  for (const auto& f : fs::directory_iterator(out / "tables"))
    if (f.path().extension() == ".md" && f.path().filename() != "failures.md" &&
        vigil::test::read_text(f.path()).find("| GRID |") != std::string::npos)
      grid_in_a_table = true;
  EXPECT_TRUE(grid_in_a_table);
}

// --- vigil place --command ----------------------------------------------------------------------

TEST(ExternalCli, PlaceWithACommand) {
  VIGIL_REQUIRE_EXE();
  const auto solution = scratch() / "place.json";
  const auto ok = vigil::test::run_vigil("place generated:office:1 --range 5 --command " +
                                         q(kPython + " " + kGrid.string()) + " --param spacing=1.5 -o " + q(solution));
  ASSERT_EQ(ok.exit_code, 0) << ok.output;
  const json s = json::parse(vigil::test::read_text(solution));
  EXPECT_EQ(s["algorithm"], "external");
  EXPECT_EQ(s["params"], json({{"spacing", 1.5}}));
  EXPECT_EQ(s["stats"]["planner"]["reply"]["spacing"], 1.5);
  EXPECT_GT(s["coverage"]["covered_fraction"].get<double>(), 1 - 1e-9);

  const std::string misbehave = kPython + " " + (kScripts / "misbehave.py").string();
  auto place = [&](const std::string& flags) { return vigil::test::run_vigil("place generated:office:1 --range 5 " + flags); };
  const auto exit3 = place("--command " + q(misbehave + " exit3"));
  EXPECT_EQ(exit3.exit_code, 1) << exit3.output;
  EXPECT_NE(exit3.output.find("exited with status 3; standard error ends: misbehave: giving up on purpose"), std::string::npos)
      << exit3.output;
  EXPECT_EQ(place("--command " + q(misbehave + " garbage")).exit_code, 1);
  EXPECT_EQ(place("--command " + q(misbehave + " far")).exit_code, 1);
  const auto few = place("--command " + q(misbehave + " few"));
  EXPECT_EQ(few.exit_code, 4) << few.output;
  EXPECT_NE(few.output.find("[external_coverage]"), std::string::npos) << few.output;
  const auto slow = place("--timeout 0.5 --command " + q(misbehave + " sleep"));
  EXPECT_EQ(slow.exit_code, 1) << slow.output;
  EXPECT_NE(slow.output.find("timed out after 0.5 s"), std::string::npos) << slow.output;

  // vigil plan shares the option code: place + tour.
  const auto plan = vigil::test::run_vigil("plan generated:hall:1 --range 5 --command " + q(kPython + " " + kGrid.string()) +
                                           " -o " + q(scratch() / "plan.json"));
  ASSERT_EQ(plan.exit_code, 0) << plan.output;
  EXPECT_TRUE(json::parse(vigil::test::read_text(scratch() / "plan.json")).contains("tour"));

  // Bad command lines: exit 2, nothing run.
  EXPECT_EQ(place("--algorithm cpp --command true").exit_code, 2);
  EXPECT_EQ(place("").exit_code, 2);
  EXPECT_EQ(place("--command true --samples 3").exit_code, 2);
  EXPECT_EQ(place("--command true --reduce").exit_code, 2);
  EXPECT_EQ(place("--algorithm cpp --timeout 3").exit_code, 2);
  EXPECT_EQ(place("--command true --timeout 0").exit_code, 2);
  const auto missing = place("--command vigil-no-such-program-xyz");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("--command: command[0]: \"vigil-no-such-program-xyz\" is not found on PATH"), std::string::npos)
      << missing.output;
  EXPECT_EQ(place("--command " + q("python3 \"unterminated")).exit_code, 2);
}

}  // namespace
