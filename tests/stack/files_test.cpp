// The run's files: written and read back by the one reader of each format;
// malformed plan files name the file and the line or JSON pointer; provenance.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "hand_plans.hpp"
#include "parkstack/core/error.hpp"
#include "parkstack/core/number_text.hpp"
#include "parkstack/scenarios/load.hpp"
#include "parkstack/stack/files.hpp"
#include "parkstack/stack/setup.hpp"

using namespace parkstack;

namespace {

class Files : public ::testing::Test {
 protected:
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("parkstack_files_" + std::to_string(::getpid()));
  void SetUp() override { std::filesystem::create_directories(dir); }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::filesystem::path write(const std::string& name, const std::string& text) {
    stack::write_text(dir / name, text);
    return dir / name;
  }
  std::string error_of(const std::filesystem::path& plan, const core::Scenario& s) {
    try {
      (void)stack::read_plan(plan, s);
    } catch (const core::InputError& e) {
      return e.what();
    }
    return "no error";
  }
};

TEST(Sha256, FipsTestVectors) {
  EXPECT_EQ(stack::sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(stack::sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(stack::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(stack::sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_F(Files, PlanJsonReadsBackExactlyAndCarriesProvenance) {
  const auto scenario_file = test::kScenarioRoot / "tpcap/Case1.csv";  // recentred on load
  stack::Setup setup = stack::load_setup(scenario_file);
  setup.config.planner.max_iterations = 100000;
  setup.config.planner.time_budget_s = 300.0;
  const stack::RunResult r = stack::run(setup.scenario, setup.config);
  ASSERT_TRUE(r.plan && r.plan->status == planner::PlanStatus::found);
  const stack::Provenance prov = stack::collect_provenance(scenario_file.string());
  const auto file = write("plan.json", stack::plan_json(*r.plan, setup.config, setup.scenario, prov));
  const stack::PlanFile back = stack::read_plan(file, setup.scenario);
  ASSERT_EQ(back.path.points.size(), r.plan->path.points.size());
  for (std::size_t i = 0; i < back.path.points.size(); ++i) {
    // The recentring is undone on the way out and redone on the way in: equal to rounding.
    EXPECT_NEAR(back.path.points[i].pose.x, r.plan->path.points[i].pose.x, 1e-6);
    EXPECT_NEAR(back.path.points[i].pose.y, r.plan->path.points[i].pose.y, 1e-6);
    EXPECT_EQ(back.path.points[i].direction, r.plan->path.points[i].direction);
    EXPECT_EQ(back.path.points[i].curvature, r.plan->path.points[i].curvature);
  }
  const auto j = nlohmann::json::parse(std::ifstream(file));
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  EXPECT_EQ(j["provenance"]["host"], host);
  EXPECT_EQ(j["provenance"]["scenario_sha256"], stack::sha256_hex(scenarios::read_text_file(scenario_file)));
  EXPECT_EQ(j["provenance"]["parkstack_version"], PARKSTACK_VERSION);
  EXPECT_EQ(j["config"]["seed"], setup.config.seed);
  EXPECT_EQ(j["config"]["planner"]["nn"], "euclidean");
  EXPECT_EQ(j["config"]["planner"]["rs"], "ours");
  EXPECT_EQ(j["config"]["tracking"]["plan_radius_factor"], 1.1);
  EXPECT_EQ(j["config"]["goal_tolerance"]["position_m"], setup.scenario.goal_tolerance.position_m);
}

TEST_F(Files, AFailedPlanWritesNullsAndOmplOptionsLeaveArrtOut) {
  stack::Setup setup = stack::load_setup(test::kScenarioRoot / "paper/parallel_no_obstacle.json");
  setup.config.planner.planner = planner::PlannerKind::ompl_rrtconnect;
  setup.config.planner.max_iterations = 2;
  const stack::RunResult r = stack::run(setup.scenario, setup.config);
  const stack::Provenance prov = stack::collect_provenance(setup.file);
  const auto plan = nlohmann::json::parse(stack::plan_json(*r.plan, setup.config, setup.scenario, prov));
  EXPECT_EQ(plan["status"], "timeout");
  EXPECT_TRUE(plan["cost_m"].is_null());
  EXPECT_TRUE(plan["time_to_first_path_s"].is_null());
  EXPECT_FALSE(plan["config"]["planner"].contains("nn"));
  const auto verdict = nlohmann::json::parse(stack::verdict_json(r, setup.config, setup.scenario, prov));
  EXPECT_EQ(verdict["pass"], false);
  EXPECT_FALSE(verdict["driven"].get<bool>());
  EXPECT_TRUE(verdict["final_position_error_m"].is_null());
  EXPECT_TRUE(verdict["plan_check"].is_null());
  EXPECT_EQ(verdict["reasons"][0].get<std::string>().rfind("no path: no path within 2 iterations", 0), 0u);
  const auto file = write("verdict.json", verdict.dump());
  const stack::VerdictFile back = stack::read_verdict_json(file);
  EXPECT_FALSE(back.pass);
  EXPECT_FALSE(back.final_position_error_m.has_value());
  EXPECT_EQ(back.scenario_sha256, prov.scenario.sha256);
}

TEST_F(Files, CsvPlansWithAndWithoutDirection) {
  const core::Scenario s = scenarios::parse_json(test::corridor_json(false), "corridor.json");
  // Forward 6 m, then 2 m back: the direction column is inferred from the motion.
  const core::Path p = test::integrate({0, 0, 0}, {{0.0, 6.0}, {0.0, -2.0}});
  const stack::PlanFile with = stack::read_plan(write("with.csv", test::to_csv(p, true)), s);
  const stack::PlanFile without = stack::read_plan(write("without.csv", test::to_csv(p, false)), s);
  ASSERT_EQ(with.path.points.size(), p.points.size());
  ASSERT_EQ(without.path.points.size(), p.points.size());
  EXPECT_EQ(with.path.cusp_count(), 1);
  EXPECT_EQ(without.path.cusp_count(), 1);
  for (std::size_t i = 0; i + 1 < p.points.size(); ++i)
    if (p.points[i].pose != p.points[i + 1].pose) {
      EXPECT_EQ(without.path.points[i].direction, p.points[i].direction) << i;
    }
}

TEST_F(Files, MalformedPlansNameTheFileAndTheLineOrPointer) {
  const core::Scenario s = scenarios::parse_json(test::corridor_json(false), "corridor.json");
  const std::string d = dir.string() + "/";
  EXPECT_EQ(error_of(write("h.csv", "x,y\n0,0\n"), s), d + "h.csv: line 1: expected the header x,y,heading or x,y,heading,direction");
  EXPECT_EQ(error_of(write("r.csv", "x,y,heading\n0,0,0\n1,zero,0\n"), s),
            d + "r.csv: line 3: expected 3 comma-separated finite numbers");
  EXPECT_EQ(error_of(write("d.csv", "x,y,heading,direction\n0,0,0,2\n"), s), d + "d.csv: line 2: direction must be 1 or -1");
  // A blank line is skipped but counted: the error names the file's own line.
  EXPECT_EQ(error_of(write("b.csv", "x,y,heading,direction\n0,0,0,1\n\n1,0,0,2\n"), s), d + "b.csv: line 4: direction must be 1 or -1");
  EXPECT_EQ(error_of(write("e.csv", "x,y,heading\n"), s), d + "e.csv: line 2: no poses after the header");
  EXPECT_EQ(error_of(write("p.json", R"({"path": [[0,0,0,1], [1,0,0]]})"), s),
            d + "p.json: /path/1: must be [x, y, heading, direction]");
  EXPECT_EQ(error_of(write("q.json", R"({"path": [[0,0,0,1], [1,0,"a",1]]})"), s),
            d + "q.json: /path/1/2: must be a finite number");
  EXPECT_EQ(error_of(write("n.json", R"({"status": "timeout", "path": []})"), s),
            d + "n.json: /path: is empty (the plan's status is timeout)");
  EXPECT_EQ(error_of(write("t.json", "{\"path\": [[0,0"), s).rfind(d + "t.json: (root): invalid JSON", 0), 0u);
  EXPECT_EQ(error_of(dir / "missing.csv", s), d + "missing.csv: (root): no such file");
  EXPECT_EQ(error_of(dir, s), dir.string() + ": (root): is a directory, not a file");
  EXPECT_EQ(error_of(write("x.txt", "x"), s), d + "x.txt: (root): unknown plan extension '.txt' (expected .json or .csv)");
}

TEST_F(Files, TraceCsvRoundTrips) {
  const core::Scenario s = scenarios::parse_json(test::corridor_json(false), "corridor.json");
  core::Trace t;
  t.rows = {{0.0, {0, 0, 0}, 0.0, 0.0, 1, 1.5, false}, {0.01, {0.001, 0, 0.0001}, 0.1, 0.02, -1, 0.25, true}};
  const core::Trace back = stack::read_trace_csv(write("trace.csv", stack::trace_csv(t, s)), s);
  ASSERT_EQ(back.rows.size(), 2u);
  EXPECT_EQ(back.rows[1].gear, -1);
  EXPECT_TRUE(back.rows[1].contact);
  EXPECT_DOUBLE_EQ(back.rows[1].steer, 0.02);
  EXPECT_THROW(stack::read_trace_csv(write("bad.csv", "t,x\n"), s), core::InputError);
}

// Doubles spread log-uniformly over 1e-9 to 1e12 m, of both signs, with every
// bit of the mantissa random: the scales from a step's centimetres to a TPCAP
// case near 4.5e9 m and past it.
std::vector<double> doubles_over_every_scale(std::size_t n) {
  std::mt19937_64 rng(20261219);
  std::uniform_real_distribution<double> exponent(-9.0, 12.0);
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) {
    double v = std::pow(10.0, exponent(rng));
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    bits = (bits & ~((std::uint64_t{1} << 52) - 1)) | (rng() & ((std::uint64_t{1} << 52) - 1));  // a random mantissa
    std::memcpy(&v, &bits, sizeof v);
    out.push_back(rng() % 2 ? -v : v);
  }
  return out;
}

bool bit_equal(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(ExactText, EveryScaleReadsBackToTheSameDouble) {
  int differing = 0;
  for (const double v : doubles_over_every_scale(100000)) differing += !bit_equal(std::stod(core::exact_text(v)), v);
  EXPECT_EQ(differing, 0);
  EXPECT_EQ(core::exact_text(1.0), "1");
  EXPECT_EQ(core::exact_text(-1.0), "-1");
  EXPECT_EQ(core::exact_text(0.1), "0.1");
  EXPECT_TRUE(bit_equal(std::stod(core::exact_text(-0.0)), -0.0));
}

// The reader's side: every exact_text reads back through finite_number; anything not wholly a finite number is refused.
TEST(FiniteNumber, ReadsExactTextBackAndRefusesTheRest) {
  int differing = 0;
  for (const double v : doubles_over_every_scale(10000)) differing += !bit_equal(*core::finite_number(core::exact_text(v)), v);
  EXPECT_EQ(differing, 0);
  EXPECT_EQ(core::finite_number(" 2.5"), 2.5);
  for (const char* bad : {"", " ", "1x", "2.5 ", "nan", "inf", "-inf", "1e999", "--1", "0x"})
    EXPECT_FALSE(core::finite_number(bad).has_value()) << "'" << bad << "'";
}

// trace.csv through its writer and its one reader, every column at every scale.
TEST_F(Files, TraceCsvIsLosslessAtEveryScale) {
  const core::Scenario s = scenarios::parse_json(test::corridor_json(false), "corridor.json");
  const std::vector<double> v = doubles_over_every_scale(20000 * 9);
  core::Trace t;
  for (std::size_t i = 0; i + 9 <= v.size(); i += 9)
    t.rows.push_back({v[i], {v[i + 1], v[i + 2], v[i + 3]}, v[i + 4], v[i + 5], i % 2 ? 1 : -1, v[i + 6], i % 3 == 0,
                      v[i + 7], v[i + 8], v[i], static_cast<int>(i % 7)});
  const core::Trace back = stack::read_trace_csv(write("trace.csv", stack::trace_csv(t, s)), s);
  ASSERT_EQ(back.rows.size(), t.rows.size());
  int differing = 0;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const stack::TraceValues a = stack::trace_values(t.rows[r], s), b = stack::trace_values(back.rows[r], s);
    for (std::size_t c = 0; c < a.size(); ++c) differing += !bit_equal(a[c], b[c]);
  }
  EXPECT_EQ(differing, 0);
}

}  // namespace

TEST_F(Files, ATreeOf300000NodesStaysUnderTheReadersLimit) {
  // 300,000 edges of five poses each (what the planner records per node, about
  // 1 m of arc), written compactly to the millimetre and read back whole.
  stack::Setup setup = stack::load_setup(test::kScenarioRoot / "tpcap/Case1.csv");  // recentred: the offset applies
  planner::PlanResult r;
  r.status = planner::PlanStatus::timeout;
  for (int e = 0; e < 300000; ++e) {
    std::vector<core::Pose> edge;
    for (int i = 0; i < 5; ++i) edge.push_back({-12.3456789 + 0.001 * e, 45.678901 + 0.25 * i, 0.0});
    r.tree_edges.push_back(std::move(edge));
  }
  const auto file = write("plan.json", stack::plan_json(r, setup.config, setup.scenario, {}));
  EXPECT_LT(std::filesystem::file_size(file), 32u << 20);  // half the 64 MiB a reader takes
  const stack::PlanFile back = stack::read_plan(file, setup.scenario, /*allow_no_path=*/true);
  ASSERT_EQ(back.tree.size(), r.tree_edges.size());
  for (const std::size_t e : {std::size_t{0}, std::size_t{123456}, std::size_t{299999}})
    for (std::size_t i = 0; i < 5; ++i) {
      EXPECT_NEAR(back.tree[e][i].x, r.tree_edges[e][i].x, 0.0005 + 1e-9);  // to the millimetre
      EXPECT_NEAR(back.tree[e][i].y, r.tree_edges[e][i].y, 0.0005 + 1e-9);
    }
  const auto j = nlohmann::json::parse(std::ifstream(file));  // still one valid JSON document
  EXPECT_EQ(j["status"], "timeout");
}
