#pragma once
// The command line between spsph and Kokkos: Kokkos::initialize reads --help (printing its own
// option list) and --threads=N wherever they are, so spsph hands it only the --kokkos-* options,
// plus the thread count of spsph's --threads; and it names an unknown subcommand.

#include <CLI/CLI.hpp>

#include <ostream>
#include <string>
#include <vector>

namespace spsph::app {

/// argv split into Kokkos' options (--kokkos-*) and the rest (each with argv[0] first).
struct SplitArguments {
  SplitArguments(int argc, char* argv[]);
  std::vector<char*> spsph, kokkos;
  bool kokkos_help = false;  // --kokkos-help was given
};

/// `spsph --kokkos-help`: Kokkos' option list; returns the exit code.
int print_kokkos_help(const SplitArguments& args);

/// 0 when the first word that is no option names a subcommand of `app` (or --help / --version
/// asks for no subcommand); otherwise prints an error naming the word (or the missing
/// subcommand) and the subcommands to `err`, and returns 2.
int check_subcommand_word(const CLI::App& app, const SplitArguments& args, std::ostream& err);

/// Kokkos initialised with its options and `threads` (0: its default) for the object's lifetime.
class KokkosSession {
 public:
  KokkosSession(const SplitArguments& args, int threads, std::ostream& err);
  ~KokkosSession();
  KokkosSession(const KokkosSession&) = delete;
  KokkosSession& operator=(const KokkosSession&) = delete;
  bool ok() const { return ok_; }

 private:
  bool ok_ = false;
};

}  // namespace spsph::app
