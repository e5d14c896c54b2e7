#include <spsph/solver/KernelTimers.hpp>

#include <Kokkos_Core.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <unordered_map>

namespace spsph {

namespace {

using Clock = std::chrono::steady_clock;

/// The hooks are C function pointers: the state of the one live KernelTimers is file-global.
struct TimerState {
  bool live = false, stopped = false;
  Clock::time_point started, ended;
  std::unordered_map<std::string, std::size_t> index;  // name -> entries
  std::vector<KernelTimers::Entry> entries;
  std::unordered_map<std::uint64_t, std::pair<std::size_t, Clock::time_point>> running;  // id -> entry, start
  std::uint64_t next_id = 1;
  std::pair<std::size_t, Clock::time_point> copy;  // deep copies do not nest and carry no id
  bool copying = false;                            // a deep copy is under way
};

TimerState& state() {
  static TimerState s;
  return s;
}

std::size_t entry_of(const std::string& name) {
  auto& s = state();
  const auto it = s.index.find(name);
  if (it != s.index.end()) return it->second;
  s.entries.push_back({name, 0, 0.0});
  s.index.emplace(name, s.entries.size() - 1);
  return s.entries.size() - 1;
}

void begin(const std::string& name, std::uint64_t* id) {
  auto& s = state();
  *id = s.next_id++;
  s.running.emplace(*id, std::make_pair(entry_of(name), Clock::now()));
}

void end(std::uint64_t id) {
  const auto now = Clock::now();
  auto& s = state();
  const auto it = s.running.find(id);
  if (it == s.running.end()) return;
  auto& e = s.entries[it->second.first];
  ++e.calls;
  e.seconds += std::chrono::duration<double>(now - it->second.second).count();
  s.running.erase(it);
}

void begin_kernel(const char* name, const uint32_t, uint64_t* id) { begin(name ? name : "(unnamed)", id); }
void end_kernel(uint64_t id) { end(id); }
void begin_fence(const char* name, const uint32_t, uint64_t* id) {
  const auto& s = state();
  // Kokkos fences around every kernel while hooks are set, and inside deep copies: those fences
  // are part of the kernel's or the copy's interval, not time of their own.
  if (s.copying || !s.running.empty()) {
    *id = 0;  // never running: its end is ignored
    return;
  }
  begin(std::string("fence ") + (name ? name : ""), id);
}
void begin_copy(Kokkos_Profiling_SpaceHandle, const char* dst, const void*, Kokkos_Profiling_SpaceHandle,
                const char* src, const void*, uint64_t) {
  auto& s = state();
  s.copy = {entry_of(std::string("deep_copy ") + (dst ? dst : "") + " <- " + (src ? src : "")), Clock::now()};
  s.copying = true;
}
void end_copy() {
  const auto now = Clock::now();
  auto& s = state();
  if (!s.copying) return;
  s.copying = false;
  auto& e = s.entries[s.copy.first];
  ++e.calls;
  e.seconds += std::chrono::duration<double>(now - s.copy.second).count();
}

void install(bool on) {
  namespace tools = Kokkos::Tools::Experimental;
  tools::set_begin_parallel_for_callback(on ? &begin_kernel : nullptr);
  tools::set_end_parallel_for_callback(on ? &end_kernel : nullptr);
  tools::set_begin_parallel_reduce_callback(on ? &begin_kernel : nullptr);
  tools::set_end_parallel_reduce_callback(on ? &end_kernel : nullptr);
  tools::set_begin_parallel_scan_callback(on ? &begin_kernel : nullptr);
  tools::set_end_parallel_scan_callback(on ? &end_kernel : nullptr);
  tools::set_begin_fence_callback(on ? &begin_fence : nullptr);
  tools::set_end_fence_callback(on ? &end_kernel : nullptr);
  tools::set_begin_deep_copy_callback(on ? &begin_copy : nullptr);
  tools::set_end_deep_copy_callback(on ? &end_copy : nullptr);
}

std::string seconds_text(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", s);
  return b;
}

}  // namespace

KernelTimers::KernelTimers() {
  auto& s = state();
  if (s.live) throw std::logic_error("KernelTimers: another one is already timing");
  s = TimerState{};
  s.live = true;
  s.started = Clock::now();
  install(true);
}

KernelTimers::~KernelTimers() {
  stop();
  state().live = false;
}

void KernelTimers::stop() {
  auto& s = state();
  if (s.stopped) return;
  install(false);
  s.stopped = true;
  s.ended = Clock::now();
}

std::vector<KernelTimers::Entry> KernelTimers::entries() const {
  auto sorted = state().entries;
  std::stable_sort(sorted.begin(), sorted.end(), [](const Entry& a, const Entry& b) { return a.seconds > b.seconds; });
  return sorted;
}

double KernelTimers::elapsed() const {
  const auto& s = state();
  return std::chrono::duration<double>((s.stopped ? s.ended : Clock::now()) - s.started).count();
}

void KernelTimers::report(std::ostream& out, long steps, std::size_t rows) const {
  const auto all = entries();
  const double wall = elapsed();
  double in_kernels = 0;
  for (const auto& e : all) in_kernels += e.seconds;
  out << "kernel timers: " << seconds_text(wall) << " s wall over " << steps << " steps, " << seconds_text(in_kernels)
      << " s in " << all.size() << " timed kernels, copies and fences\n";
  char line[320];
  std::snprintf(line, sizeof line, "  %7s %9s %10s %11s  %s\n", "% wall", "seconds", "calls", "us/step", "name");
  out << line;
  const auto row = [&](double seconds, long calls, const std::string& name) {
    const double per_step = steps > 0 ? 1e6 * seconds / static_cast<double>(steps) : 0.0;
    std::snprintf(line, sizeof line, "  %7.2f %9.3f %10ld %11.1f  %s\n", wall > 0 ? 100 * seconds / wall : 0.0, seconds,
                  calls, per_step, name.c_str());
    out << line;
  };
  double rest = 0;
  long rest_calls = 0;
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (k < rows)
      row(all[k].seconds, all[k].calls, all[k].name);
    else
      rest += all[k].seconds, rest_calls += all[k].calls;
  }
  if (all.size() > rows) row(rest, rest_calls, "(" + std::to_string(all.size() - rows) + " more)");
  row(std::max(0.0, wall - in_kernels), 0, "(outside any kernel: host code, output, set-up of launches)");
}

}  // namespace spsph
