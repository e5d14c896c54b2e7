// flow.csv, free_surface.csv and the run-out metrics of a 2D flow (moving nodes).

#include "RunOutput.hpp"

#include <algorithm>
#include <cmath>

namespace spsph::setup {

namespace {

const std::vector<std::string> surface_columns{"x", "height"};

}  // namespace

FlowTracker::FlowTracker(double dx, std::size_t phase, std::string suffix, std::string prefix,
                         std::optional<std::array<double, 2>> window)
    : dx_(dx), phase_(phase), suffix_(std::move(suffix)), prefix_(std::move(prefix)), window_(window) {}

std::deque<FlowTracker> flow_trackers(const io::CaseConfig& config, int dim) {
  std::deque<FlowTracker> trackers;
  if (dim != 2) return trackers;
  std::optional<std::array<double, 2>> window;
  if (config.output.has_flow_window) window = config.output.flow_window;
  if (config.phases.empty()) {
    if (config.method.update_positions) trackers.emplace_back(config.dx, 0, "", "", window);
    return trackers;
  }
  for (std::size_t p = 0; p < config.phases.size(); ++p)
    if (config.phases[p].method.update_positions)
      trackers.emplace_back(config.dx, p, "_" + config.phase_names[p], config.phase_names[p] + ".", window);
  return trackers;
}

void FlowTracker::open(const std::filesystem::path& directory, const std::optional<std::filesystem::path>& continued) {
  std::vector<std::string> columns{"kinetic_energy", "front_x", "max_height", "fracture_gaps", "clumped_nodes"};
  if (window_)
    for (const char* c : {"max_velocity_x", "window_height", "window_nodes", "window_max_velocity_x"})
      columns.push_back(c);
  const std::string flow = "flow" + suffix_ + ".csv", surface = "free_surface" + suffix_ + ".csv";
  if (continued) {
    flow_.emplace(directory / flow, columns, *continued / flow, flow_rows_);
    surface_.emplace(directory / surface, surface_columns, *continued / surface, surface_rows_);
  } else {
    flow_.emplace(directory / flow, columns);
    surface_.emplace(directory / surface, surface_columns);
  }
}

void FlowTracker::archive_state(io::StateArchive& archive) {
  using io::archive_value;
  if (flow_) flow_rows_ = flow_->rows(), surface_rows_ = surface_->rows();
  const std::string group = "flow" + suffix_ + "/";
  archive_value(archive, group + "rows", flow_rows_);
  archive_value(archive, group + "free_surface_rows", surface_rows_);
  for (auto [name, value] : {std::pair{"kinetic_energy", &kinetic_},
                             {"peak_kinetic_energy", &peak_},
                             {"peak_time", &peak_time_},
                             {"stop_time", &stop_time_},
                             {"front_x", &front_},
                             {"initial_front_x", &initial_front_},
                             {"fracture_time", &fracture_time_},
                             {"clumping_time", &clumping_time_},
                             {"profile_x0", &profile_.x0},
                             {"profile_bin", &profile_.bin}})
    archive_value(archive, group + name, *value);
  if (window_)
    for (auto [name, value] : {std::pair{"peak_velocity_x", &peak_velocity_x_},
                               {"peak_velocity_x_time", &peak_velocity_x_time_},
                               {"window_arrival_time", &window_arrival_}})
      archive_value(archive, group + name, *value);
  for (auto [name, value] : {std::pair{"fracture_gaps", &gaps_},
                             {"fracture_gaps_max", &max_gaps_},
                             {"clumped_nodes", &clumped_},
                             {"clumped_nodes_max", &max_clumped_}})
    archive_value(archive, group + name, *value);
  io::archive_series(archive, group + "profile_height", profile_.height);
}

void FlowTracker::track_energy(double time, double kinetic) {
  kinetic_ = kinetic;
  if (kinetic > peak_) {
    peak_ = kinetic, peak_time_ = time;
    stop_time_ = std::numeric_limits<double>::quiet_NaN();
  } else if (std::isnan(stop_time_) && kinetic < 1e-3 * peak_) {
    stop_time_ = time;
  }
}

void FlowTracker::record_frame(double time, const std::vector<double>& xy, const std::vector<double>& uv) {
  profile_ = free_surface_profile(xy, dx_);
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t b = 0; b < profile_.height.size(); ++b) {
    if (std::isnan(profile_.height[b])) continue;
    surface_->write(time, {profile_.x0 + (b + 0.5) * dx_, profile_.height[b]});
    top = std::max(top, profile_.height[b]);
  }
  front_ = front_position(xy, 2 * dx_);
  if (std::isnan(initial_front_)) initial_front_ = front_;
  gaps_ = count_interior_gaps(xy, 2 * dx_, 2.5 * dx_);
  max_gaps_ = std::max(max_gaps_, gaps_);
  if (gaps_ > 0 && std::isnan(fracture_time_)) fracture_time_ = time;
  clumped_ = count_clumped_nodes(xy, 0.5 * dx_);
  max_clumped_ = std::max(max_clumped_, clumped_);
  if (clumped_ > 0 && std::isnan(clumping_time_)) clumping_time_ = time;
  std::vector<double> row{kinetic_, front_, top, static_cast<double>(gaps_), static_cast<double>(clumped_)};
  if (window_) {
    // The camera window: the highest node in [x_min, x_max], how many there are, the fastest u_x.
    double max_u = -std::numeric_limits<double>::infinity(), window_top = nan, window_u = nan;
    long inside = 0;
    for (std::size_t i = 0; 2 * i < xy.size(); ++i) {
      const double x = xy[2 * i], y = xy[2 * i + 1], u = uv[2 * i];
      max_u = std::max(max_u, u);
      if (x < (*window_)[0] || x > (*window_)[1]) continue;
      ++inside;
      window_top = std::isnan(window_top) ? y : std::max(window_top, y);
      window_u = std::isnan(window_u) ? u : std::max(window_u, u);
    }
    if (xy.empty()) max_u = nan;
    if (!(max_u <= peak_velocity_x_)) peak_velocity_x_ = max_u, peak_velocity_x_time_ = time;
    if (inside > 0 && std::isnan(window_arrival_)) window_arrival_ = time;
    for (double v : {max_u, window_top, static_cast<double>(inside), window_u}) row.push_back(v);
  }
  flow_->write(time, row);
}

void FlowTracker::close() {
  flow_->close();
  surface_->close();
}

void FlowTracker::add_to(io::RunSummary& summary) const {
  const std::size_t first_metric = summary.metrics.size(), first_series = summary.series.size();
  summary.metrics.push_back({"front_x", front_});
  summary.metrics.push_back({"runout", front_ - initial_front_});
  summary.metrics.push_back({"peak_kinetic_energy", peak_});
  summary.metrics.push_back({"peak_kinetic_energy_time", peak_time_});
  summary.metrics.push_back({"stop_time", stop_time_});
  summary.metrics.push_back({"fracture_gaps", static_cast<double>(gaps_)});
  summary.metrics.push_back({"fracture_gaps_max", static_cast<double>(max_gaps_)});
  summary.metrics.push_back({"fracture_time", fracture_time_});
  summary.metrics.push_back({"clumped_nodes", static_cast<double>(clumped_)});
  summary.metrics.push_back({"clumped_nodes_max", static_cast<double>(max_clumped_)});
  summary.metrics.push_back({"clumping_time", clumping_time_});
  std::vector<double> x, h;
  for (std::size_t b = 0; b < profile_.height.size(); ++b)
    if (!std::isnan(profile_.height[b])) x.push_back(profile_.x0 + (b + 0.5) * dx_), h.push_back(profile_.height[b]);
  summary.series.push_back({"free_surface_x", x});
  summary.series.push_back({"free_surface_height", h});
  if (window_) {
    summary.metrics.push_back({"peak_velocity_x", peak_velocity_x_});
    summary.metrics.push_back({"peak_velocity_x_time", peak_velocity_x_time_});
    summary.metrics.push_back({"window_arrival_time", window_arrival_});
  }
  for (std::size_t m = first_metric; m < summary.metrics.size(); ++m)
    summary.metrics[m].first = prefix_ + summary.metrics[m].first;
  for (std::size_t m = first_series; m < summary.series.size(); ++m)
    summary.series[m].first = prefix_ + summary.series[m].first;
}

}  // namespace spsph::setup
