// spsph-fuzz-cases: feeds mutated copies of the bundled cases to `spsph validate`, and the valid
// ones (plus a few bad command-line options) to a short `spsph run`, as a new user would try them.
// Every outcome must be exit 0, or exit 2 with a one-line "error: ..." message (never a crash, a
// hang, exit 1 or an exception's text); `validate` accepting a case that `run` then refuses is a
// defect too. Prints the counts and every defect (its mutant is kept in the work directory);
// exits 1 on any defect.
//
//   spsph-fuzz-cases --spsph EXE --cases DIR --work DIR [--mutants N] [--runs N] [--seed S] [--jobs J]

#include "CaseMutator.hpp"
#include "ChildProcess.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace spsph::fuzz;

namespace {

struct Options {
  std::string spsph, cases, work;
  std::size_t mutants = 3000, runs = 300;
  std::uint64_t seed = 12;
  int jobs = 2;
  std::size_t memory_limit_mb = 4096;
};

Options parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--spsph")
      o.spsph = v;
    else if (k == "--cases")
      o.cases = v;
    else if (k == "--work")
      o.work = v;
    else if (k == "--mutants")
      o.mutants = std::stoul(v);
    else if (k == "--runs")
      o.runs = std::stoul(v);
    else if (k == "--seed")
      o.seed = std::stoull(v);
    else if (k == "--jobs")
      o.jobs = std::stoi(v);
    else if (k == "--memory-limit-mb")
      o.memory_limit_mb = std::stoul(v);
    else
      throw std::invalid_argument("unknown option " + k);
  }
  if (o.spsph.empty() || o.cases.empty() || o.work.empty())
    throw std::invalid_argument("usage: spsph-fuzz-cases --spsph EXE --cases DIR --work DIR [--mutants N] [--runs N]");
  return o;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// What a clean refusal looks like: exit 2 and one line "error: ...", with none of the words a C++
/// exception or the runtime leaves behind.
std::string refusal_problem(const Outcome& o) {
  const std::string& e = o.err;
  if (e.rfind("error: ", 0) != 0) return "the message does not start with 'error: '";
  if (e.empty() || e.back() != '\n' || e.find('\n') != e.size() - 1) return "the message is not one line";
  for (const char* word : {"terminate called", "what()", "std::", "vector::", "bad_alloc", "basic_string", "_M_",
                           "Kokkos::", "exception", "Aborted"})
    if (e.find(word) != std::string::npos) return std::string("the message shows '") + word + "'";
  return "";
}

std::string describe(const Outcome& o) {
  if (o.timed_out) return "timed out after " + std::to_string(static_cast<int>(o.seconds)) + " s";
  if (o.signal) return "killed by signal " + std::to_string(o.signal);
  return "exit " + std::to_string(o.exit_code);
}

std::string first_line(const std::string& s) {
  const std::string line = s.substr(0, s.find('\n'));
  return line.size() > 300 ? line.substr(0, 300) + "..." : line;
}

struct Tally {
  std::map<int, std::size_t> exits;  // exit code -> count (clean outcomes)
  std::vector<std::string> defects;
  std::string counts() const {
    std::string s;
    for (const auto& [code, n] : exits) s += "exit " + std::to_string(code) + ": " + std::to_string(n) + ", ";
    return s + "defects: " + std::to_string(defects.size());
  }
};

struct Job {
  std::string label;  // the mutant's file and what was done to it
  fs::path case_file, out_dir;
  bool validated = false;  // a run of a case `validate` accepted
};

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  try {
    opt = parse_options(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  // One thread per spsph process (the fuzz runs --jobs of them at once), never spinning.
  setenv("OMP_NUM_THREADS", "1", 1);
  setenv("OMP_WAIT_POLICY", "passive", 1);
  setenv("OMP_PROC_BIND", "false", 1);

  std::vector<std::pair<std::string, std::string>> bases;  // name, text
  for (const auto& entry : fs::directory_iterator(opt.cases))
    if (entry.path().extension() == ".toml") bases.emplace_back(entry.path().stem().string(), read_file(entry.path()));
  std::sort(bases.begin(), bases.end());
  if (bases.empty()) {
    std::cerr << "no *.toml in " << opt.cases << "\n";
    return 2;
  }
  fs::remove_all(opt.work);
  fs::create_directories(opt.work);
  Limits limits;
  limits.address_space_bytes = opt.memory_limit_mb << 20;

  // 1. validate: every mutant.
  CaseMutator mutator(opt.seed);
  std::vector<Job> jobs;
  std::vector<Command> commands;
  for (std::size_t i = 0; i < opt.mutants; ++i) {
    const auto& [name, text] = bases[i % bases.size()];
    const Mutant m = mutator.mutate(text);
    char file[32];
    std::snprintf(file, sizeof file, "m%05zu.toml", i);
    const fs::path path = fs::path(opt.work) / file;
    std::ofstream(path, std::ios::binary) << m.text;
    jobs.push_back({std::string(file) + " (" + name + ": " + m.description + ")", path, {}});
    const std::string log = (fs::path(opt.work) / file).string();
    commands.push_back({{opt.spsph, "validate", path.string()}, log + ".out", log + ".err"});
  }
  Tally validate;
  std::vector<bool> accepted(jobs.size(), false);
  limits.wall = std::chrono::seconds(120);  // a hang, not a loaded machine (validate takes 0.1-0.3 s)
  run_all(commands, opt.jobs, limits, [&](std::size_t i, const Outcome& o) {
    std::string problem;
    if (o.exit_code == 0 && !o.timed_out && !o.signal) {
      if (o.out.find(": ok (") == std::string::npos) problem = "exit 0 without 'ok'";
      accepted[i] = problem.empty();
    } else if (o.exit_code == 2 && !o.timed_out) {
      problem = refusal_problem(o);
    } else {
      problem = describe(o);
    }
    if (problem.empty()) {
      ++validate.exits[o.exit_code];
      fs::remove(jobs[i].case_file.string() + ".out");
      fs::remove(jobs[i].case_file.string() + ".err");
      if (!accepted[i]) fs::remove(jobs[i].case_file);
    } else {
      validate.defects.push_back("validate " + jobs[i].label + ": " + problem + ": " + first_line(o.err));
    }
  });

  // 2. run: the first valid mutants, 2 steps each, and bad command-line options on a small case.
  std::vector<Job> runs;
  commands.clear();
  for (std::size_t i = 0; i < jobs.size() && runs.size() < opt.runs; ++i) {
    if (!accepted[i]) continue;
    Job r = jobs[i];
    r.out_dir = fs::path(opt.work) / ("run" + std::to_string(i));
    r.validated = true;
    runs.push_back(r);
    commands.push_back(
        {{opt.spsph, "run", r.case_file.string(), "--max-steps", "2", "--quiet", "--out", r.out_dir.string()},
         r.out_dir.string() + ".out",
         r.out_dir.string() + ".err"});
  }
  const std::string deep(200, 'a');
  std::string deep_key = "a";
  for (int d = 0; d < 100; ++d) deep_key += ".a";
  const std::vector<std::vector<std::string>> option_mutants = {
      {"--end-time", "inf"},
      {"--end-time", "1e308"},
      {"--end-time", "nan"},
      {"--end-time", "-1"},
      {"--end-time", "0"},
      {"--end-time", "1e-300"},
      {"--end-time", "1e30"},
      {"--max-steps", "0"},
      {"--max-steps", "-1"},
      {"--max-steps", "99999999999999999999"},
      {"--set", "time.end_time=inf"},
      {"--set", "time.end_time=1e308"},
      {"--set", "time.dt=1e-300"},
      {"--set", "time.max_steps=0"},
      {"--set", "time.dt=1e308"},
      {"--set", deep_key + "=1"},
      {"--set", "x={a.a.a.a.a.a.a.a=1}"},
      {"--set", "gravity.acceleration=[1e308]"},
      {"--set", "dx=1e308"},
      {"--threads", "0"},
      {"--threads", "-1"},
      {"--threads", "abc"},
      {"--threads", "1"},
      {"--frobnicate"},
      {"--checkpoint-every", "1e-308"},
      {"--checkpoint-every", "inf"},
      {"--checkpoint-every", "0"},
      {"--set", "output.checkpoint_interval=1e-308"},
      {"--restart", "no_such_checkpoint.h5"},
      {"--set"},
  };
  for (std::size_t k = 0; k < option_mutants.size(); ++k) {
    Job r;
    r.label = "run bar1d_dyka1995_std";
    for (const auto& a : option_mutants[k]) r.label += " " + (a.size() > 40 ? a.substr(0, 37) + "..." : a);
    r.out_dir = fs::path(opt.work) / ("option" + std::to_string(k));
    Command c{{opt.spsph, "run", "bar1d_dyka1995_std", "--quiet", "--out", r.out_dir.string()},
              r.out_dir.string() + ".out",
              r.out_dir.string() + ".err"};
    c.argv.insert(c.argv.end(), option_mutants[k].begin(), option_mutants[k].end());
    if (option_mutants[k][0] != "--max-steps") c.argv.insert(c.argv.end(), {"--max-steps", "2"});
    runs.push_back(r);
    commands.push_back(c);
  }
  Tally run;
  std::vector<fs::path> keep;               // the case files of run defects
  std::vector<std::string> diverged;        // clean, but worth a look: valid cases that blow up at once
  limits.wall = std::chrono::seconds(300);  // 2 steps of the largest case take about 1 s
  run_all(commands, opt.jobs, limits, [&](std::size_t i, const Outcome& o) {
    const Job& r = runs[i];
    std::string problem;
    if (o.exit_code == 0 && !o.timed_out && !o.signal) {
      if (!fs::exists(r.out_dir / "summary.json")) problem = "exit 0 without summary.json";
      for (const auto& f : fs::directory_iterator(r.out_dir))
        if (f.path().extension() == ".partial") problem = "exit 0 with " + f.path().filename().string() + " left";
    } else if ((o.exit_code == 2 || o.exit_code == 3) && !o.timed_out) {
      // 3: the run diverged (issue 12's blow-up detection), a clean outcome of a valid case.
      problem = refusal_problem(o);
      if (problem.empty() && o.exit_code == 2 && r.validated) problem = "validate accepted it, run refused it";
    } else {
      problem = describe(o);
    }
    if (problem.empty()) {
      ++run.exits[o.exit_code];
      if (o.exit_code == 3) diverged.push_back(r.label + ": " + first_line(o.err));
      fs::remove_all(r.out_dir);
      fs::remove(r.out_dir.string() + ".out");
      fs::remove(r.out_dir.string() + ".err");
    } else {
      run.defects.push_back("run " + r.label + ": " + problem + ": " + first_line(o.err));
      keep.push_back(r.case_file);
    }
  });
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (accepted[i] && std::find(keep.begin(), keep.end(), jobs[i].case_file) == keep.end())
      fs::remove(jobs[i].case_file);  // kept only for defects

  std::cout << "fuzz: " << opt.mutants << " mutants of " << bases.size() << " bundled cases (seed " << opt.seed
            << ") to spsph validate: " << validate.counts() << "\n"
            << "fuzz: " << runs.size() - option_mutants.size() << " valid mutants and " << option_mutants.size()
            << " bad options to spsph run --max-steps 2: " << run.counts() << "\n";
  for (const auto& d : diverged) std::cout << "diverged (exit 3, clean) " << d << "\n";
  for (const auto* t : {&validate, &run})
    for (const auto& d : t->defects) std::cout << "DEFECT " << d << "\n";
  if (!validate.defects.empty() || !run.defects.empty()) {
    std::cout << "the defects' mutants are kept in " << opt.work << "\n";
    return 1;
  }
  return 0;
}
