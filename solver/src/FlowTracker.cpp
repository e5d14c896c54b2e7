// flow.csv, free_surface.csv and the run-out metrics of a 2D flow (moving nodes).

#include "RunOutput.hpp"

#include <algorithm>
#include <cmath>

namespace spsph::setup {

namespace {

const std::vector<std::string> flow_columns{"kinetic_energy", "front_x", "max_height", "fracture_gaps",
                                            "clumped_nodes"};
const std::vector<std::string> surface_columns{"x", "height"};

}  // namespace

FlowTracker::FlowTracker(double dx) : dx_(dx) {}

void FlowTracker::open(const std::filesystem::path& directory, const std::optional<std::filesystem::path>& continued) {
  if (continued) {
    flow_.emplace(directory / "flow.csv", flow_columns, *continued / "flow.csv", flow_rows_);
    surface_.emplace(directory / "free_surface.csv", surface_columns, *continued / "free_surface.csv", surface_rows_);
  } else {
    flow_.emplace(directory / "flow.csv", flow_columns);
    surface_.emplace(directory / "free_surface.csv", surface_columns);
  }
}

void FlowTracker::archive_state(io::StateArchive& archive) {
  using io::archive_value;
  if (flow_) flow_rows_ = flow_->rows(), surface_rows_ = surface_->rows();
  archive_value(archive, "flow/rows", flow_rows_);
  archive_value(archive, "flow/free_surface_rows", surface_rows_);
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
    archive_value(archive, std::string("flow/") + name, *value);
  for (auto [name, value] : {std::pair{"fracture_gaps", &gaps_},
                             {"fracture_gaps_max", &max_gaps_},
                             {"clumped_nodes", &clumped_},
                             {"clumped_nodes_max", &max_clumped_}})
    archive_value(archive, std::string("flow/") + name, *value);
  io::archive_series(archive, "flow/profile_height", profile_.height);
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

void FlowTracker::record_frame(double time, const std::vector<double>& xy) {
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
  flow_->write(time, {kinetic_, front_, top, static_cast<double>(gaps_), static_cast<double>(clumped_)});
}

void FlowTracker::close() {
  flow_->close();
  surface_->close();
}

void FlowTracker::add_to(io::RunSummary& summary) const {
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
}

}  // namespace spsph::setup
