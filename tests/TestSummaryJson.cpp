// summary.json read back (io/SummaryWriter.hpp): write then read gives the same summary, doubles
// bit for bit; the layout stays one member per line; bad files are refused naming the problem.
// (Key order, escaping and validity against an independent parser: TestOutput.)

#include <spsph/io/SummaryWriter.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using spsph::io::RunSummary;

namespace {

std::uint64_t bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

/// Bitwise equal, or `a` not finite and `b` NaN (null in the file).
::testing::AssertionResult same_double(double a, double b) {
  if (!std::isfinite(a) && std::isnan(b)) return ::testing::AssertionSuccess();
  if (bits(a) == bits(b)) return ::testing::AssertionSuccess();
  std::ostringstream m;
  m.precision(17);
  m << a << " (bits " << std::hex << bits(a) << ") read back as " << std::dec << b << " (bits " << std::hex << bits(b)
    << ")";
  return ::testing::AssertionFailure() << m.str();
}

void expect_same_summary(const RunSummary& a, const RunSummary& b) {
  EXPECT_EQ(a.case_name, b.case_name);
  EXPECT_EQ(a.backend, b.backend);
  EXPECT_EQ(a.threads, b.threads);
  EXPECT_EQ(a.n_nodes, b.n_nodes);
  EXPECT_EQ(a.n_stress_points, b.n_stress_points);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_TRUE(same_double(a.final_time, b.final_time));
  EXPECT_TRUE(same_double(a.wall_seconds, b.wall_seconds));
  EXPECT_TRUE(same_double(a.node_steps_per_s, b.node_steps_per_s));
  EXPECT_EQ(a.extra_strings, b.extra_strings);
  ASSERT_EQ(a.metrics.size(), b.metrics.size());
  for (std::size_t i = 0; i < a.metrics.size(); ++i) {
    EXPECT_EQ(a.metrics[i].first, b.metrics[i].first);
    EXPECT_TRUE(same_double(a.metrics[i].second, b.metrics[i].second)) << a.metrics[i].first;
  }
  ASSERT_EQ(a.series.size(), b.series.size());
  for (std::size_t i = 0; i < a.series.size(); ++i) {
    EXPECT_EQ(a.series[i].first, b.series[i].first);
    ASSERT_EQ(a.series[i].second.size(), b.series[i].second.size());
    for (std::size_t k = 0; k < a.series[i].second.size(); ++k)
      ASSERT_TRUE(same_double(a.series[i].second[k], b.series[i].second[k])) << a.series[i].first << "[" << k << "]";
  }
}

/// Doubles of every kind: random bit patterns (all exponents, subnormals), random values in the
/// ranges runs produce, and the awkward ones.
std::vector<double> test_doubles(std::size_t random_count) {
  std::vector<double> v = {0.0,
                           -0.0,
                           0.1,
                           1.0 / 3.0,
                           2.5,
                           1e-4,
                           1e21,
                           1e22,
                           123456789012345678.0,
                           1.1500000000000001,
                           200.29539802920988,
                           200.29539802921013,
                           std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::lowest(),
                           std::numeric_limits<double>::epsilon()};
  std::mt19937_64 random(12);
  std::uniform_real_distribution<double> moderate(-1e4, 1e4);
  while (v.size() < random_count) {
    std::uint64_t b = random();
    double d = 0;
    std::memcpy(&d, &b, sizeof d);
    if (std::isfinite(d)) v.push_back(d);
    v.push_back(moderate(random));
  }
  return v;
}

RunSummary sample_summary() {
  RunSummary s;
  s.case_name = "slope \"A\"\\b\nline2\ttab\x01 \xce\xb5_p";  // escapes and UTF-8
  s.backend = "OpenMP";
  s.threads = 2;
  s.n_nodes = 4'000'000'000u;  // beyond 32 bits
  s.n_stress_points = 5678;
  s.steps = -1;
  s.final_time = 2.5;
  s.wall_seconds = 52.293866182;
  s.node_steps_per_s = 597584.4258911673;
  s.extra_strings = {{"method", "stress_particle_sph"}, {"source", "/tmp/a b/c.toml"}, {"empty", ""}};
  s.metrics = {{"dt", 1e-4},
               {"kinetic_energy", 10.190004676973413},
               {"stop_time", std::numeric_limits<double>::quiet_NaN()},
               {"blown_up", std::numeric_limits<double>::infinity()},
               {"clumped_nodes", 8}};
  s.series = {{"free_surface_x", {0.04, 0.12, 1.4000000000000001}}, {"empty", {}}};
  return s;
}

class SummaryJsonTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device random;
    dir_ =
        fs::temp_directory_path() /
        ("spsph_summary_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
         std::to_string(random()) + "_" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

std::string error_of(const std::string& text) {
  try {
    spsph::io::parse_summary_json(text);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_F(SummaryJsonTest, WriteThenReadGivesTheSameSummary) {
  const RunSummary s = sample_summary();
  const fs::path file = dir_ / "summary.json";
  spsph::io::write_summary_json(file, s);
  const RunSummary back = spsph::io::read_summary_json(file);
  expect_same_summary(s, back);
  EXPECT_TRUE(std::isnan(back.metrics[2].second));  // null
  EXPECT_TRUE(std::isnan(back.metrics[3].second));  // infinity is written as null too
  // Reading and writing again gives the same text.
  EXPECT_EQ(spsph::io::summary_json(back), spsph::io::summary_json(s));
}

TEST_F(SummaryJsonTest, DoublesRoundTripBitForBit) {
  RunSummary s;
  s.case_name = "doubles";
  const std::vector<double> values = test_doubles(20000);
  s.series = {{"values", values}};
  for (std::size_t i = 0; i < 200; ++i) s.metrics.emplace_back("m" + std::to_string(i), values[i]);
  s.final_time = values[5];
  s.node_steps_per_s = values[7];
  const RunSummary back = spsph::io::parse_summary_json(spsph::io::summary_json(s));
  expect_same_summary(s, back);
}

TEST_F(SummaryJsonTest, OneMemberPerLineAndArraysOnOneLine) {
  const std::string text = spsph::io::summary_json(sample_summary());
  std::istringstream lines(text);
  std::vector<std::string> line;
  for (std::string l; std::getline(lines, l);) line.push_back(l);
  ASSERT_GE(line.size(), 20u);
  EXPECT_EQ(line.front(), "{");
  EXPECT_EQ(line.back(), "}");
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(line[1], R"(  "case": "slope \"A\"\\b\nline2\ttab\u0001 )"
                     "\xce\xb5"
                     R"(_p",)");
  EXPECT_EQ(line[2], R"(  "backend": "OpenMP",)");
  EXPECT_EQ(line[3], R"(  "threads": 2,)");
  EXPECT_EQ(line[4], R"(  "n_nodes": 4000000000,)");
  EXPECT_EQ(line[7], R"(  "final_time": 2.5,)");
  // Each metric on its own line, four spaces in; each series on one line.
  EXPECT_NE(text.find("\n  \"metrics\": {\n    \"dt\": 0.0001,\n    \"kinetic_energy\": 10.190004676973413,\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\n    \"stop_time\": null,\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n    \"free_surface_x\": [0.04, 0.12, 1.4000000000000001],\n    \"empty\": []\n  }\n}\n"),
            std::string::npos)
      << text;
  // No metrics: an empty object on one line.
  EXPECT_NE(spsph::io::summary_json(RunSummary{}).find("\n  \"metrics\": {}\n}"), std::string::npos);
}

TEST_F(SummaryJsonTest, ReadsTheLayoutOfEarlierVersions) {
  // Written by the hand-written writer before nlohmann-json: integral doubles without ".0",
  // exponents like 1e-04.
  const std::string old = R"({
  "case": "collapse_cohesive_coarse",
  "backend": "OpenMP",
  "threads": 1,
  "n_nodes": 1250,
  "n_stress_points": 0,
  "steps": 25000,
  "final_time": 2.5,
  "wall_seconds": 52.293866182,
  "node_steps_per_s": 597584.4258911673,
  "method": "standard_sph",
  "metrics": {
    "dt": 1e-04,
    "stop_time": null,
    "fracture_gaps": 0
  },
  "series": {
    "free_surface_x": [0.04, 1, 1.4000000000000001]
  }
}
)";
  const RunSummary s = spsph::io::parse_summary_json(old);
  EXPECT_EQ(s.case_name, "collapse_cohesive_coarse");
  EXPECT_EQ(s.steps, 25000);
  EXPECT_EQ(s.node_steps_per_s, 597584.4258911673);
  ASSERT_EQ(s.extra_strings.size(), 1u);
  EXPECT_EQ(s.extra_strings[0], (std::pair<std::string, std::string>{"method", "standard_sph"}));
  ASSERT_EQ(s.metrics.size(), 3u);
  EXPECT_EQ(s.metrics[0].second, 1e-4);
  EXPECT_TRUE(std::isnan(s.metrics[1].second));
  EXPECT_EQ(s.metrics[2].second, 0.0);
  ASSERT_EQ(s.series.size(), 1u);
  EXPECT_EQ(s.series[0].second, (std::vector<double>{0.04, 1.0, 1.4000000000000001}));
}

TEST_F(SummaryJsonTest, BadFilesAreRefusedNamingTheProblem) {
  const std::string good = spsph::io::summary_json(sample_summary());
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  EXPECT_NE(error_of("{\"case\": ").find("not valid JSON"), std::string::npos);
  EXPECT_NE(error_of("[1, 2]").find("not a JSON object"), std::string::npos);
  EXPECT_NE(error_of(replaced("  \"steps\": -1,\n", "")).find("no 'steps'"), std::string::npos);
  EXPECT_NE(error_of(replaced("\"threads\": 2", "\"threads\": 2.5")).find("'threads' is not an integer"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("\"threads\": 2", "\"threads\": 3000000000")).find("'threads' is out of range"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("\"n_stress_points\": 5678", "\"n_stress_points\": -1")).find("out of range"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("\"final_time\": 2.5", "\"final_time\": \"2.5\"")).find("'final_time' is not a number"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("\"method\": \"stress_particle_sph\"", "\"method\": 1")).find("'method' is not a string"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("\"dt\": 0.0001", "\"dt\": [1]")).find("'metrics.dt' is not a number"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("\"empty\": []", "\"empty\": 3")).find("'series.empty' is not an array"),
            std::string::npos);

  const fs::path missing = dir_ / "nothing.json";
  try {
    spsph::io::read_summary_json(missing);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  const fs::path broken = dir_ / "broken.json";
  std::ofstream(broken) << "{";
  try {
    spsph::io::read_summary_json(broken);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(broken.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos) << e.what();
  }
}

TEST_F(SummaryJsonTest, RepeatedKeysAreRefusedBeforeWriting) {
  RunSummary s = sample_summary();
  s.extra_strings.emplace_back("metrics", "x");
  EXPECT_THROW(spsph::io::summary_json(s), std::runtime_error);
  s = sample_summary();
  s.metrics.emplace_back("dt", 1.0);
  EXPECT_THROW(spsph::io::summary_json(s), std::runtime_error);
  s = sample_summary();
  s.series.emplace_back("empty", std::vector<double>{});
  EXPECT_THROW(spsph::io::write_summary_json(dir_ / "summary.json", s), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir_ / "summary.json"));
}
