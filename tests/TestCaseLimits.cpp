// Bad input found by fuzzing the bundled cases (issue 12), each refused up front with its key (and
// line): absurd TOML nesting (it crashed toml++), extents and particle counts that cannot fit in
// memory (they hung the set-up or ended in std::bad_alloc), physically absurd values, probes far
// from the material, end times whose step count overflows; and the set-up checks that only `spsph
// run` made before (a boundary selecting no node), which `spsph validate` now makes too.

#include "BundledCaseText.hpp"

#include <spsph/io/CaseFile.hpp>
#include <spsph/solver/RunCase.hpp>

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace {

using spsph::io::CaseError;

std::string bundled(const std::string& name) { return spsph::test::bundled_case_text(name); }

/// 1-based line of the first occurrence of `needle` in `text`.
int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

CaseError parse_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    spsph::io::parse_case_string(text, "c.toml", overrides);
  } catch (const CaseError& e) {
    return e;
  }
  ADD_FAILURE() << "the case parsed";
  return CaseError("", "", 0, "");
}

void expect_refused(const std::string& text, const std::vector<std::string>& overrides, const std::string& key,
                    const std::string& problem_part) {
  const CaseError e = parse_error(text, overrides);
  EXPECT_EQ(e.key(), key) << e.what();
  EXPECT_NE(e.problem().find(problem_part), std::string::npos) << e.what();
}

/// Lowers this process's soft RLIMIT_DATA for the object's lifetime.
class ScopedDataLimit {
 public:
  explicit ScopedDataLimit(double bytes) {
    getrlimit(RLIMIT_DATA, &saved_);
    rlimit lower = saved_;
    const auto b = static_cast<rlim_t>(bytes);
    if (lower.rlim_cur == RLIM_INFINITY || lower.rlim_cur > b) lower.rlim_cur = b;
    setrlimit(RLIMIT_DATA, &lower);
  }
  ~ScopedDataLimit() { setrlimit(RLIMIT_DATA, &saved_); }

 private:
  rlimit saved_{};
};

std::string repeated(const std::string& first, const std::string& next, std::size_t n) {
  std::string s = first;
  for (std::size_t i = 1; i < n; ++i) s += next;
  return s;
}

// ------------------------------------------------------------------------------------------------
// Nesting

TEST(CaseLimits, KeysAndHeadersNested50000DeepAreRefusedWithTheirLine) {
  const std::string base = bundled("bar1d_dyka1995_std");
  const std::string deep = repeated("a", ".a", 50000);
  const std::vector<std::string> lines = {
      deep + " = 1",                                                               // dotted key
      "[" + deep + "]",                                                            // table header
      "[[" + deep + "]]",                                                          // array-of-tables header
      "x = " + repeated("{a = ", "{a = ", 50000) + "1" + std::string(50000, '}'),  // inline tables
      "x = " + std::string(50000, '[') + std::string(50000, ']'),                  // arrays
      "x = " + repeated("{a.a = ", "{a.a = ", 40) + "1" + std::string(40, '}'),    // 80 deep with dotted keys
  };
  for (const auto& line : lines) {
    const std::string text = base + "\n" + line + "\n";
    const CaseError e = parse_error(text);
    EXPECT_EQ(e.line(), line_of(text, line.substr(0, 20))) << e.what();
    EXPECT_NE(e.problem().find("nested more than 64 levels deep"), std::string::npos)
        << std::string(e.what()).substr(0, 200);
  }
}

TEST(CaseLimits, NestingUpToTheLimitGoesOnToTheUsualChecks) {
  const std::string base = bundled("bar1d_dyka1995_std");
  // 64 levels at the top (before any table header): not refused for its depth, but as an unknown
  // key, as before; 65 are.
  const CaseError at_limit = parse_error(repeated("a", ".a", 64) + " = 1\n" + base);
  EXPECT_NE(at_limit.problem().find("unknown key"), std::string::npos) << at_limit.what();
  const CaseError beyond = parse_error(repeated("a", ".a", 65) + " = 1\n" + base);
  EXPECT_NE(beyond.problem().find("nested more than 64"), std::string::npos) << beyond.what();
  EXPECT_EQ(beyond.line(), 1);
  // Brackets, braces and dots inside strings and comments are no nesting.
  const std::string noise = std::string("name = \"") + std::string(100, '[') + repeated("a", ".a", 100) + "\" # " +
                            std::string(100, '{') + " ''' \"\"\"\n";
  EXPECT_EQ(spsph::io::parse_case_string(noise + base, "c.toml").name,
            std::string(100, '[') + repeated("a", ".a", 100));
}

TEST(CaseLimits, OverridesNestedTooDeepAreRefused) {
  const std::string base = bundled("bar1d_dyka1995_std");
  EXPECT_NE(parse_error(base, {repeated("a", ".a", 50000) + "=1"}).problem().find("nested more than 64"),
            std::string::npos);
  EXPECT_NE(
      parse_error(base, {"x=" + std::string(100, '[') + std::string(100, ']')}).problem().find("nested more than 64"),
      std::string::npos);
}

// ------------------------------------------------------------------------------------------------
// Extents and memory

TEST(CaseLimits, WallsFarAwayOrTooLongForMemoryAreRefused) {
  const std::string c = bundled("collapse_cohesive_coarse");
  for (const char* x : {"2e9", "1e308", "-2147483647"})
    expect_refused(c, {std::string("wall[0].points=[[0.0, 2.5], [0.0, 0.0], [") + x + ", 0.0]]"}, "wall[0].points[2]",
                   "from the origin");
  // 9e7 m of floor at dx = 0.08: 4.5e9 dummy nodes.
  expect_refused(c, {"wall[0].points=[[0.0, 2.5], [0.0, 0.0], [9e7, 0.0]]"}, "wall[0].points", "dummy nodes");
  // A 2 km floor is fine (the dummy lattice is found without scanning the walls' bounding box).
  EXPECT_NO_THROW(spsph::io::parse_case_string(c, "c.toml", {"wall[0].points=[[0.0, 2.5], [0.0, 0.0], [2e3, 0.0]]"}));
}

TEST(CaseLimits, BlocksTooLargeForMemoryOrFarAwayAreRefused) {
  const std::string c = bundled("collapse_cohesive_coarse");
  expect_refused(c, {"block[0].count=[2147483647, 2147483647]"}, "block[0].count", "from the origin");
  expect_refused(c, {"dx=1e-6", "block[0].count=[2147483647, 2147483647]"}, "block[0].count", "at most");
  {
    // 4e8 nodes of a 1D bar: about 520 GB; under a 64 GB limit on this process's data, whatever the
    // machine's memory.
    const ScopedDataLimit limit(64e9);
    expect_refused(bundled("bar1d_dyka1995_std"), {"block[0].count=[400000000]"}, "block[0].count", "of memory");
  }
  EXPECT_NO_THROW(spsph::io::parse_case_string(bundled("bar1d_dyka1995_std"), "b.toml", {"block[0].count=[400000]"}));
  expect_refused(c, {"block[0].origin=[1e308, 0.0]"}, "block[0].origin", "from the origin");
  expect_refused(c, {"block[0].origin=[5e7, 0.0]", "dx=1e-3"}, "block[0].origin", "can still be resolved");
  for (const char* dx : {"1e308", "1e-300", "2e4"}) expect_refused(c, {std::string("dx=") + dx}, "dx", "must be in");
}

// ------------------------------------------------------------------------------------------------
// Physically absurd values

TEST(CaseLimits, GravityBeyondAThousandGIsRefusedWithItsLine) {
  const std::string c = bundled("collapse_cohesive_coarse");
  const std::string original = "acceleration = [0.0, -9.81]";
  for (const char* g : {"[0.0, -4.29e9]", "[0.0, 1e308]", "[-8000.0, -8000.0]"}) {
    std::string edited = c;
    edited.replace(edited.find(original), original.size(), std::string("acceleration = ") + g);
    const CaseError e = parse_error(edited);
    EXPECT_EQ(e.key(), "gravity.acceleration") << e.what();
    EXPECT_EQ(e.line(), line_of(edited, "acceleration = ")) << e.what();
    EXPECT_NE(e.problem().find("about 1000 g"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(spsph::io::parse_case_string(c, "c.toml", {"gravity.acceleration=[0.0, -1962.0]"}));  // 200 g
}

TEST(CaseLimits, AbsurdMaterialsSpeedsAndSpacingsAreRefused) {
  expect_refused(bundled("collapse_cohesive_coarse"), {"material.density=1e308"}, "material.density", "beyond");
  expect_refused(bundled("collapse_cohesive_coarse"), {"material.young_modulus=1e20"}, "material.young_modulus",
                 "beyond");
  expect_refused(bundled("bar1d_dyka1995_std"), {"initial_velocity[0].velocity=[1e308]"},
                 "initial_velocity[0].velocity", "beyond");
  expect_refused(bundled("slope_elastic_std"), {"boundary[0].fixed_velocity.x=2e4"}, "boundary[0].fixed_velocity.x",
                 "beyond");
  // Read as a long, kept in an int by the phase: 2147483648 became negative (exit 1 in the set-up).
  expect_refused(bundled("collapse_cohesive_coarse_sp"), {"stress_points.motion_filter_steps=2147483648"},
                 "stress_points.motion_filter_steps", "must be in [1, 2147483647]");
}

TEST(CaseLimits, ProbesFarFromTheMaterialAreRefused) {
  const std::string s = bundled("slope_elastic_std");
  for (const char* point : {"[1e308, 0.0]", "[0.0, -1e308]", "[0.0, 14.5]", "[-3.3, 5.0]"})
    expect_refused(s, {std::string("probe[0].point=") + point}, "probe[0].point", "from the nearest node");
  // Just outside the nodes (x = -1.5 m at dx = 0.5 m, h = 0.8 dx: 4 h = 1.6 m) is a probe of the edge.
  EXPECT_NO_THROW(spsph::io::parse_case_string(s, "s.toml", {"probe[0].point=[-1.5, 0.0]"}));
}

// ------------------------------------------------------------------------------------------------
// Set-up checks shared by validate and run

spsph::CaseSetupError setup_error(const spsph::io::CaseConfig& config, const spsph::RunOptions& options = {}) {
  try {
    spsph::check_run_length(config, options);
    spsph::check_case_set_up(config);
  } catch (const spsph::CaseSetupError& e) {
    return e;
  }
  ADD_FAILURE() << "the set-up passed";
  return spsph::CaseSetupError("");
}

TEST(CaseLimits, EndTimesWhoseStepCountOverflowsAreRefusedNamingTheOption) {
  const auto config = spsph::io::parse_case_string(bundled("bar1d_dyka1995_std"), "b.toml");
  for (const double end : {1e308, std::numeric_limits<double>::infinity(), std::nan(""), -1.0, 0.0, 1e9}) {
    spsph::RunOptions options;
    options.end_time = end;
    const std::string what = setup_error(config, options).what();
    EXPECT_EQ(what.rfind("--end-time: ", 0), 0u) << what;
  }
  spsph::RunOptions options;
  options.end_time = 1e8;  // 2.5e14 steps of 4e-7 s: long, but countable
  EXPECT_NO_THROW(spsph::check_run_length(config, options));
  const auto long_case = spsph::io::parse_case_string(bundled("bar1d_dyka1995_std"), "b.toml", {"time.end_time=1e308"});
  const std::string what = setup_error(long_case).what();
  EXPECT_NE(what.find("b.toml: time.end_time: 1e+308 s needs"), std::string::npos) << what;
}

TEST(CaseLimits, OutputAndCheckpointIntervalsShorterThanAStepAreRefused) {
  // 1e-308 s: the run never got past its first frame (the next due time stayed put).
  const auto tiny =
      spsph::io::parse_case_string(bundled("slope_elastic_std"), "s.toml", {"time.output_interval=1e-308"});
  const std::string what = setup_error(tiny).what();
  EXPECT_NE(what.find("s.toml: time.output_interval: 1e-308 s is shorter than a step"), std::string::npos) << what;
  const auto checkpoints =
      spsph::io::parse_case_string(bundled("slope_elastic_std"), "s.toml", {"output.checkpoint_interval=1e-308"});
  const std::string checkpoint_what = setup_error(checkpoints).what();
  EXPECT_NE(checkpoint_what.find("s.toml: output.checkpoint_interval: 1e-308 s is shorter than a step"),
            std::string::npos)
      << checkpoint_what;
  spsph::RunOptions every;
  every.checkpoint_interval = 1e-9;
  const std::string option_what =
      setup_error(spsph::io::parse_case_string(bundled("slope_elastic_std"), "s.toml"), every).what();
  EXPECT_EQ(option_what.rfind("--checkpoint-every: 1e-09 s is shorter than a step", 0), 0u) << option_what;
  for (const char* interval : {"0.0", "1e-3", "0.5"})  // none, every step (dt = 1e-3 s), every 500 steps
    EXPECT_NO_THROW(
        spsph::check_run_length(spsph::io::parse_case_string(bundled("slope_elastic_std"), "s.toml",
                                                             {std::string("time.output_interval=") + interval}),
                                spsph::RunOptions{}))
        << interval;
}

TEST(CaseLimits, SetUpCheckFindsWhatOnlyRunFoundBefore) {
  // A box selector that lies in the material's bounding box of no node: the case reader cannot
  // know, the node lattice does.
  const auto config = spsph::io::parse_case_string(
      bundled("slope_elastic_std"), "s.toml",
      {"boundary[0].faces=[]", "boundary[0].box_min=[0.1, 0.1]", "boundary[0].box_max=[0.2, 0.2]"});
  const std::string what = setup_error(config).what();
  EXPECT_NE(what.find("its selector matches no node"), std::string::npos) << what;
  for (const char* name : {"bar1d_dyka1995_sp", "slope_elastic_sp", "collapse_cohesive_coarse_sp"})
    EXPECT_NO_THROW(spsph::check_case_set_up(spsph::io::parse_case_string(bundled(name), "c.toml"))) << name;
}

}  // namespace
