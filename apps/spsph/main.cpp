// spsph — thin command-line driver. Each subcommand lives in its own file; this one only parses.
//
//   spsph info [--json]                      versions, Kokkos backends, threads, build type
//   spsph run [CASE] [--out DIR] [--end-time T] [--max-steps N] [--set key=value]... [--threads N] [--quiet]
//             [--checkpoint-every T] [--restart OUT/checkpoint.h5] [--overwrite] [--timers]
//   spsph validate CASE [--set key=value]... check a case without running it
//   spsph cases                              list the bundled cases
//   spsph render OUTPUT.h5 [--frame N|last] [--set S] [--field F] [--out FILE.png] ...
//                                            a PNG picture of one frame of a run's output
//   spsph compare A/output.h5 B/output.h5 [--rtol R] [--atol A] [--quiet]
//                                            the same within a tolerance? (exit 0, or 1: they differ)
//   spsph --threads N SUBCOMMAND ...         N threads (OpenMP); also after `run`
//   spsph --kokkos-help                      Kokkos' own options (--kokkos-threads=N, ...), accepted too
//
// CASE is a case file (TOML, docs/case-format.md) or the name of a bundled case. Exit codes: 0 ok,
// 1 run-time failure, 2 bad input, 3 the run diverged, 130/143 stopped by SIGINT/SIGTERM. OpenMP
// threads wait passively after a short spin unless OMP_WAIT_POLICY is set (ParallelSettings.hpp).

#include "BundledCases.hpp"
#include "CaseCommands.hpp"
#include "CommandLine.hpp"
#include "CompareCommand.hpp"
#include "InfoCommand.hpp"
#include "RenderCommand.hpp"

#include <spsph/core/BuildInfo.hpp>
#include <spsph/core/ParallelSettings.hpp>

#include <CLI/CLI.hpp>
#include <Kokkos_Core.hpp>

#include <csignal>
#include <cstdlib>
#include <exception>
#include <iostream>

int main(int argc, char* argv[]) {
  // Kokkos's OpenMP backend warns on stdout unless OMP_PROC_BIND is set; without a choice from the
  // user, run unbound (what the OpenMP runtime does anyway) and keep the output clean.
  setenv("OMP_PROC_BIND", "false", /*overwrite=*/0);
  // A file over the size limit (ulimit -f) should fail a write with EFBIG, reported like a full
  // disk, rather than kill the process.
  std::signal(SIGXFSZ, SIG_IGN);
  spsph::choose_default_wait_policy(argv);  // may re-execute spsph, before any OpenMP region

  // Kokkos' options go to Kokkos alone: Kokkos::initialize would also take --help (printing its
  // own option list) and --threads from spsph's command line.
  spsph::app::SplitArguments args(argc, argv);
  if (args.kokkos_help) return spsph::app::print_kokkos_help(args);

  CLI::App app{"spsph: Stress-Particle SPH for soil failure and landslide run-out"};
  app.set_version_flag("--version", spsph::build_info().spsph_version);
  app.require_subcommand(1);
  app.failure_message(
      [](const CLI::App*, const CLI::Error& e) { return "error: " + std::string(e.what()) + " (see spsph --help)\n"; });
  app.footer("Kokkos' own options (--kokkos-threads=N, ...): spsph --kokkos-help");
  int threads = 0;  // 0: Kokkos' default (OMP_NUM_THREADS, or every core)
  const auto threads_help = "Number of threads (OpenMP; default: OMP_NUM_THREADS, or every core)";
  app.add_option("--threads", threads, threads_help)->check(CLI::Range(1, 4096));

  spsph::app::InfoOptions info_options;
  auto* info = app.add_subcommand("info", "Print versions, Kokkos backends, threads and build type");
  info->add_flag("--json", info_options.json, "Print as JSON");

  spsph::app::RunCommandOptions run_options;
  auto* run = app.add_subcommand(
      "run", "Run a case (default: the built-in " + std::string(spsph::app::default_case_name) + ")");
  run->add_option("case", run_options.case_path, "Case file (.toml) or bundled case name");
  run->add_option("--out", run_options.output_directory, "Output directory (default: out/<case name>)");
  run->add_option("--end-time", run_options.end_time, "Override time.end_time [s]");
  run->add_option("--max-steps", run_options.max_steps, "Stop at step N (counted from t = 0, also after a restart)");
  run->add_option("--set", run_options.overrides, "Override a case key: --set time.end_time=2e-5 (repeatable)");
  run->add_option("--threads", threads, threads_help)->check(CLI::Range(1, 4096));
  run->add_flag("--quiet", run_options.quiet, "No progress output");
  run->add_option("--checkpoint-every", run_options.checkpoint_every,
                  "Write checkpoint.h5 every T simulated seconds (overrides output.checkpoint_interval)");
  run->add_option("--restart", run_options.restart,
                  "Continue the run of this checkpoint.h5 (the case stored in it, or CASE if it is the same)");
  run->add_flag("--overwrite", run_options.overwrite, "Replace a previous run's output in the output directory");
  run->add_flag("--timers", run_options.timers,
                "Time the stepping loop kernel by kernel (Kokkos profiling hooks) and print where the time went");

  spsph::app::RunCommandOptions validate_options;
  auto* validate = app.add_subcommand("validate", "Check a case file without running it");
  validate->add_option("case", validate_options.case_path, "Case file (.toml) or bundled case name")->required();
  validate->add_option("--set", validate_options.overrides, "Override a case key (repeatable)");

  auto* cases = app.add_subcommand("cases", "List the bundled cases");

  spsph::app::RenderCommandOptions render_options;
  auto* render = app.add_subcommand("render", "Draw one frame of a run's output.h5 as a PNG picture");
  render->add_option("input", render_options.input, "The run's HDF5 output (output.h5)")->required();
  render->add_option("--frame", render_options.frame, "Frame number, 'first' or 'last' (default: last)");
  render->add_option("--set", render_options.set, "Particle set (default: nodes)");
  render->add_option("--field", render_options.field,
                     "Dataset or alias: eps_p (default), sxx, syy, sxy, szz, ux, uy, speed, disp, disp_x, x, y, ...; "
                     "phase: every phase's nodes, soil and water apart");
  render->add_option("--component", render_options.component, "Component K (0-based) of a multi-component dataset");
  render->add_option("--out", render_options.output,
                     "PNG file (default: <input stem>_<field>_<frame>.png beside the input)");
  render->add_option("--width", render_options.width, "Image width in pixels (default: 1200)");
  render->add_option("--range", render_options.range, "Colour range MIN MAX (default: the field's min and max)")
      ->expected(2);
  render
      ->add_option("--viewport", render_options.viewport,
                   "XMIN XMAX YMIN YMAX in metres (default: bounding box + margin)")
      ->expected(4);
  render->add_option("--diameter", render_options.diameter,
                     "Particle disc diameter in metres (default: the initial spacing, from frame 0)");
  render->add_flag("--quiet", render_options.quiet, "Do not print what was written");

  spsph::app::CompareCommandOptions compare_options;
  auto* compare = app.add_subcommand(
      "compare", "Compare two runs' output.h5 dataset by dataset (exit 1 where they differ past the tolerance)");
  compare->add_option("a", compare_options.a, "The first run's output.h5")->required();
  compare->add_option("b", compare_options.b, "The second run's output.h5")->required();
  compare->add_option("--rtol", compare_options.rtol,
                      "Relative tolerance: |a - b| <= atol + rtol x the largest |value| of the dataset in that frame "
                      "(default: 1e-10)");
  compare->add_option("--atol", compare_options.atol, "Absolute tolerance, in each dataset's unit (default: 0)");
  compare->add_flag("--quiet", compare_options.quiet, "Print only the verdict line");

  if (const int rc = spsph::app::check_subcommand_word(app, args, std::cerr); rc != 0) return rc;
  try {
    app.parse(static_cast<int>(args.spsph.size()), args.spsph.data());
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  const spsph::app::KokkosSession kokkos(args, threads, std::cerr);
  if (!kokkos.ok()) return 2;
  try {
    if (info->parsed()) return spsph::app::run_info(info_options, std::cout);
    if (run->parsed()) return spsph::app::run_run(run_options, std::cout, std::cerr);
    if (validate->parsed()) return spsph::app::run_validate(validate_options, std::cout, std::cerr);
    if (cases->parsed()) return spsph::app::run_cases(std::cout);
    if (render->parsed()) return spsph::app::run_render(render_options, std::cout, std::cerr);
    if (compare->parsed()) return spsph::app::run_compare(compare_options, std::cout, std::cerr);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
