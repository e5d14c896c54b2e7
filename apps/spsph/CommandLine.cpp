#include "CommandLine.hpp"

#include <Kokkos_Core.hpp>

#include <cstdlib>
#include <cstring>
#include <exception>

namespace spsph::app {

namespace {

bool starts_with(const char* s, const char* prefix) { return std::strncmp(s, prefix, std::strlen(prefix)) == 0; }

/// Kokkos' option for the thread count: --kokkos-threads in 3.x, --kokkos-num-threads from 3.7 on
/// (Kokkos 4 still reads the old one, with a deprecation warning).
#if KOKKOS_VERSION >= 30700
constexpr const char* kKokkosThreadsOption = "--kokkos-num-threads=";
#else
constexpr const char* kKokkosThreadsOption = "--kokkos-threads=";
#endif

/// Kokkos' message without the lines it appends ("Traceback functionality not available").
std::string first_line(const char* message) {
  const std::string s = message;
  return s.substr(0, s.find('\n'));
}

/// " (given: --kokkos-threads=abc; see spsph --kokkos-help)", or "" without Kokkos options.
std::string given_options(const SplitArguments& args) {
  std::string given;
  for (std::size_t i = 1; i < args.kokkos.size(); ++i) given += (i > 1 ? " " : "") + std::string(args.kokkos[i]);
  return given.empty() ? "" : " (given: " + given + "; see spsph --kokkos-help)";
}

}  // namespace

SplitArguments::SplitArguments(int argc, char* argv[]) {
  spsph.push_back(argv[0]);
  kokkos.push_back(argv[0]);
  for (int i = 1; i < argc; ++i) {
    const bool for_kokkos = starts_with(argv[i], "--kokkos-");
    (for_kokkos ? kokkos : spsph).push_back(argv[i]);
    kokkos_help = kokkos_help || std::strcmp(argv[i], "--kokkos-help") == 0;
  }
}

int print_kokkos_help(const SplitArguments& args) {
  std::vector<char*> argv = args.kokkos;
  int argc = static_cast<int>(argv.size());
  try {
    Kokkos::initialize(argc, argv.data());  // prints the list
  } catch (const std::exception& e) {
    std::cerr << "error: Kokkos: " << first_line(e.what()) << "\n";
    return 2;
  }
  Kokkos::finalize();
  return 0;
}

int check_subcommand_word(const CLI::App& app, const SplitArguments& args, std::ostream& err) {
  std::string names;
  bool known = false;
  const char* word = nullptr;
  for (std::size_t i = 1; i < args.spsph.size() && !word; ++i) {
    const char* a = args.spsph[i];
    if (std::strcmp(a, "--help") == 0 || std::strcmp(a, "-h") == 0 || std::strcmp(a, "--version") == 0) return 0;
    if (std::strcmp(a, "--threads") == 0) ++i;  // its value
    if (a[0] != '-') word = a;
  }
  const auto subcommands = app.get_subcommands([](const CLI::App*) { return true; });
  for (const CLI::App* s : subcommands) {
    names += (names.empty() ? "" : ", ") + s->get_name();
    known = known || (word && s->get_name() == word);
  }
  if (known) return 0;
  if (word)
    err << "error: unknown subcommand '" << word << "'; expected one of " << names << " (see spsph --help)\n";
  else
    err << "error: a subcommand is required: one of " << names << " (see spsph --help)\n";
  return 2;
}

KokkosSession::KokkosSession(const SplitArguments& args, int threads, std::ostream& err) {
  std::vector<char*> argv = args.kokkos;
  std::string threads_option = kKokkosThreadsOption + std::to_string(threads);
  if (threads > 0) argv.push_back(threads_option.data());  // last: it wins over a --kokkos-threads
  int argc = static_cast<int>(argv.size());
  if (const char* env = std::getenv("KOKKOS_NUM_THREADS"); env && threads > 0 && std::to_string(threads) != env) {
    err << "error: --threads " << threads << ": KOKKOS_NUM_THREADS=" << env << " is set too; unset it or give the same "
        << "count\n";
    return;
  }
  try {
    Kokkos::initialize(argc, argv.data());
  } catch (const std::exception& e) {
    err << "error: Kokkos: " << first_line(e.what()) << given_options(args) << "\n";
    return;
  }
  if (argc > 1) {  // Kokkos removes the options it knows
    err << "error: unknown Kokkos option " << argv[1] << " (see spsph --kokkos-help)\n";
    Kokkos::finalize();
    return;
  }
  ok_ = true;
}

KokkosSession::~KokkosSession() {
  if (ok_) Kokkos::finalize();
}

}  // namespace spsph::app
