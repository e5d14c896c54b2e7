// spsph — thin command-line driver. Each subcommand lives in its own file; this one only parses.
//
//   spsph info [--json]      versions, enabled Kokkos backends, concurrency, build type
//
// Kokkos options (--kokkos-threads=N, ...) are accepted before or after the subcommand.

#include "InfoCommand.hpp"

#include <spsph/core/BuildInfo.hpp>

#include <CLI/CLI.hpp>
#include <Kokkos_Core.hpp>

#include <iostream>

int main(int argc, char* argv[]) {
  CLI::App app{"spsph: Stress-Particle SPH for soil failure and landslide run-out"};
  app.set_version_flag("--version", spsph::build_info().spsph_version);
  app.require_subcommand(1);
  app.allow_extras(false);

  spsph::app::InfoOptions info_options;
  auto* info = app.add_subcommand("info", "Print versions, Kokkos backends, concurrency and build type");
  info->add_flag("--json", info_options.json, "Print as JSON");

  // Kokkos strips its own --kokkos-* arguments from argv.
  Kokkos::ScopeGuard kokkos(argc, argv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (info->parsed()) return spsph::app::run_info(info_options, std::cout);
  return 2;
}
