#include "RenderCommand.hpp"

#include "Hdf5Reader.hpp"

#include <spsph/io/ParticleRender.hpp>
#include <spsph/io/PngImage.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <utility>

namespace spsph::app {

namespace {

namespace fs = std::filesystem;

constexpr int exit_bad_input = 2;
constexpr int exit_failure = 1;

/// Bad input: the file, frame, set, field or an option (exit code 2).
using RenderInputError = Hdf5InputError;

std::string join(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& item : items) s += (s.empty() ? "" : ", ") + item;
  return s.empty() ? std::string("none") : s;
}

// ---- fields -------------------------------------------------------------------------------------

/// What --field (and --component) ask for: one component of a dataset, or the norm of a vector.
struct FieldChoice {
  std::string dataset;
  int component = -1;  // -1: the dataset is scalar (or `norm`)
  bool norm = false;   // |vector| over all components
  std::string label;   // drawn next to the colour bar
};

std::vector<std::string> stress_component_names(int dim) {
  if (dim == 1) return {"xx", "yy", "zz"};
  if (dim == 2) return {"xx", "yy", "xy", "zz"};
  return {"xx", "yy", "zz", "xy", "yz", "xz"};
}

/// Aliases as in the case files' probes (eps_p, sxx, ..., ux, disp, disp_x, x) plus speed.
FieldChoice resolve_field(const std::string& field, int dim) {
  auto axis = [&](char c) -> int {
    const int a = c - 'x';
    return (a >= 0 && a < dim) ? a : -1;
  };
  if (field == "eps_p") return {"plastic_strain", -1, false, "eps_p"};
  if (field == "speed") return {"velocity", -1, true, "speed |u|"};
  if (field == "disp") return {"displacement", -1, true, "|displacement|"};
  if (field.size() == 2 && field[0] == 'u' && axis(field[1]) >= 0) return {"velocity", axis(field[1]), false, field};
  if (field.size() == 6 && field.rfind("disp_", 0) == 0 && axis(field[5]) >= 0)
    return {"displacement", axis(field[5]), false, field};
  if (field.size() == 1 && axis(field[0]) >= 0) return {"position", axis(field[0]), false, field};
  if (field.size() == 3 && field[0] == 's') {
    const auto names = stress_component_names(dim);
    const auto it = std::find(names.begin(), names.end(), field.substr(1));
    if (it != names.end()) return {"stress", static_cast<int>(it - names.begin()), false, field};
  }
  return {field, -1, false, field};
}

/// The aliases `resolve_field` knows in `dim` dimensions, for error messages.
std::string aliases(int dim) {
  std::vector<std::string> names{"eps_p"};
  for (const auto& c : stress_component_names(dim)) names.push_back("s" + c);
  const std::string axes = std::string("xyz").substr(0, static_cast<std::size_t>(std::clamp(dim, 1, 3)));
  for (char a : axes) names.push_back(std::string("u") + a);
  names.push_back("speed");
  names.push_back("disp");
  for (char a : axes) names.push_back(std::string("disp_") + a);
  for (char a : axes) names.push_back(std::string(1, a));
  return join(names);
}

std::string default_output(const RenderCommandOptions& o, const std::string& frame_name) {
  fs::path p(o.input);
  std::string name = p.stem().string();
  if (o.set != "nodes") name += "_" + o.set;
  name += "_" + o.field;
  if (o.component) name += "_" + std::to_string(*o.component);
  name += "_" + frame_name + ".png";
  return (p.parent_path() / name).string();
}

/// Frame names are decimal numbers (000000, 000001, ...): the one numbered `wanted`, or "first" / "last".
std::string pick_frame(const std::vector<std::string>& frames, const std::string& wanted, const std::string& path) {
  std::vector<std::pair<long, std::string>> numbered;
  for (const auto& f : frames) {
    if (f.empty() || f.size() > 18 || f.find_first_not_of("0123456789") != std::string::npos) continue;
    numbered.emplace_back(std::stol(f), f);
  }
  std::sort(numbered.begin(), numbered.end());
  if (numbered.empty()) throw RenderInputError("'" + path + "' has no frames");
  const std::string range = numbered.size() == 1 ? "frame " + std::to_string(numbered.front().first)
                                                 : "frames " + std::to_string(numbered.front().first) + ".." +
                                                       std::to_string(numbered.back().first);
  if (wanted == "last") return numbered.back().second;
  if (wanted == "first") return numbered.front().second;
  long k = -1;
  if (!wanted.empty() && wanted.find_first_not_of("0123456789") == std::string::npos && wanted.size() < 10)
    k = std::stol(wanted);
  else
    throw RenderInputError("--frame must be a frame number, 'first' or 'last' (got '" + wanted + "'); '" + path +
                           "' has " + range);
  for (const auto& [number, name] : numbered)
    if (number == k) return name;
  throw RenderInputError("'" + path + "' has no frame " + wanted + " (it has " + range + ")");
}

/// x and y of every particle: 2D as stored, 1D at y = 0, 3D projected onto the x-y plane.
void split_positions(const H5Reader::Dataset& position, std::vector<double>& x, std::vector<double>& y) {
  x.resize(position.count);
  y.resize(position.count);
  const auto c = static_cast<std::size_t>(position.components);
  for (std::size_t i = 0; i < position.count; ++i) {
    x[i] = position.values[i * c];
    y[i] = c >= 2 ? position.values[i * c + 1] : 0.0;
  }
}

/// The options that need no file.
void check_options(const RenderCommandOptions& o) {
  if (!o.range.empty() && o.range.size() != 2) throw RenderInputError("--range takes two values: MIN MAX");
  if (o.range.size() == 2 && !(o.range[0] < o.range[1])) throw RenderInputError("--range: MIN must be below MAX");
  if (!o.viewport.empty() && o.viewport.size() != 4)
    throw RenderInputError("--viewport takes four values: XMIN XMAX YMIN YMAX");
  if (o.viewport.size() == 4 && !(o.viewport[0] < o.viewport[1] && o.viewport[2] < o.viewport[3]))
    throw RenderInputError("--viewport: need XMIN < XMAX and YMIN < YMAX");
  if (o.diameter && !(*o.diameter > 0)) throw RenderInputError("--diameter must be > 0");
  if (o.width < 200 || o.width > io::PngImage::max_extent)
    throw RenderInputError("--width must be in 200.." + std::to_string(io::PngImage::max_extent));
  if (o.component && *o.component < 0) throw RenderInputError("--component must be >= 0");
}

/// Applies --component to `choice`, then checks that the component it picks exists in `data`.
void choose_component(const RenderCommandOptions& o, const H5Reader::Dataset& data, int dim, FieldChoice& choice) {
  if (o.component) {
    if (choice.component >= 0 || choice.norm)
      throw RenderInputError("--component does not go with --field " + o.field + " (it picks its own component)");
    if (*o.component >= data.components)
      throw RenderInputError("--component " + std::to_string(*o.component) + " out of range: '" + choice.dataset +
                             "' has " + std::to_string(data.components) + " component" +
                             (data.components == 1 ? "" : "s") + " (0.." + std::to_string(data.components - 1) + ")");
    choice.component = *o.component;
    choice.label = choice.dataset + " (" + std::to_string(choice.component) + ")";
    if (choice.dataset == "stress" && choice.component < static_cast<int>(stress_component_names(dim).size()))
      choice.label = "s" + stress_component_names(dim)[static_cast<std::size_t>(choice.component)];
  }
  if (choice.component < 0 && !choice.norm && data.components > 1)
    throw RenderInputError("'" + choice.dataset + "' has " + std::to_string(data.components) +
                           " components: pick one with --component K (0.." + std::to_string(data.components - 1) + ")" +
                           (choice.dataset == "stress" ? ", or use sxx, syy, ..." : "") +
                           (choice.dataset == "velocity" ? ", or use ux, uy, speed" : ""));
  if (choice.component >= data.components)
    throw RenderInputError("'" + o.field + "' needs component " + std::to_string(choice.component) + " of '" +
                           choice.dataset + "', which has " + std::to_string(data.components));
}

/// One value per particle: the chosen component, or the norm over all components.
std::vector<double> particle_values(const H5Reader::Dataset& data, const FieldChoice& choice) {
  std::vector<double> value(data.count);
  const auto c = static_cast<std::size_t>(data.components);
  for (std::size_t i = 0; i < data.count; ++i) {
    if (choice.norm) {
      double s = 0;
      for (std::size_t k = 0; k < c; ++k) s += data.values[i * c + k] * data.values[i * c + k];
      value[i] = std::sqrt(s);
    } else {
      value[i] = data.values[i * c + static_cast<std::size_t>(std::max(choice.component, 0))];
    }
  }
  return value;
}

/// The frame time and field label to draw, the --range and --viewport given, and the disc diameter:
/// --diameter, else the initial lattice spacing.
io::RenderOptions render_options(const RenderCommandOptions& o, const H5Reader& file, double time,
                                 const std::string& label, const io::RenderInput& input) {
  io::RenderOptions ro;
  ro.width = o.width;
  ro.time = time;
  ro.field_label = label;
  if (o.range.size() == 2) {
    ro.range_min = o.range[0];
    ro.range_max = o.range[1];
  }
  if (o.viewport.size() == 4) ro.viewport = io::Viewport{o.viewport[0], o.viewport[1], o.viewport[2], o.viewport[3]};
  if (o.diameter) {
    ro.diameter = o.diameter;
  } else {
    // The initial lattice spacing (the case's dx): the median nearest distance in the first frame.
    const std::string first_set = "/frames/" + pick_frame(file.members("/frames"), "first", o.input) + "/" + o.set;
    std::vector<double> x0, y0;
    if (file.exists(first_set + "/position")) split_positions(file.read(first_set + "/position"), x0, y0);
    double d = io::median_nearest_distance(x0, y0);
    if (!(d > 0)) d = io::median_nearest_distance(input.x, input.y);
    if (d > 0) ro.diameter = d;
  }
  return ro;
}

/// --field phase: the node sets of every phase (or, with --set stress_points, their stress-point
/// sets) in one picture, each phase in its own colour, named by the set's "phase" attribute.
int render_phases(const RenderCommandOptions& o, const H5Reader& file, const std::string& frame_name,
                  std::ostream& out) {
  const std::string frame = "/frames/" + frame_name;
  const std::string suffix = o.set == "stress_points" ? "stress_points" : "nodes";
  if (o.set != "nodes" && o.set != "stress_points")
    throw RenderInputError("--field phase draws the phases' nodes or stress_points, not --set " + o.set);
  if (o.component) throw RenderInputError("--component does not go with --field phase");
  if (!o.range.empty()) throw RenderInputError("--range does not go with --field phase (its colours are fixed)");
  io::RenderInput input;
  std::vector<std::string> sets;
  for (const auto& name : file.members(frame)) {
    const bool phase_set =
        name == suffix || (name.rfind("phase", 0) == 0 && name.size() > suffix.size() + 1 &&
                           name.compare(name.size() - suffix.size() - 1, std::string::npos, "_" + suffix) == 0);
    if (!phase_set || !file.exists(frame + "/" + name + "/position")) continue;
    sets.push_back(name);
  }
  // "nodes" (phase 0) sorts after "phase1_nodes": put it first.
  std::stable_sort(sets.begin(), sets.end(),
                   [&](const std::string& a, const std::string& b) { return a == suffix && b != suffix; });
  if (sets.empty()) throw RenderInputError("frame " + frame_name + " of '" + o.input + "' has no " + suffix + " set");
  for (std::size_t k = 0; k < sets.size(); ++k) {
    std::vector<double> x, y;
    split_positions(file.read(frame + "/" + sets[k] + "/position"), x, y);
    input.x.insert(input.x.end(), x.begin(), x.end());
    input.y.insert(input.y.end(), y.begin(), y.end());
    input.value.insert(input.value.end(), x.size(), static_cast<double>(k));
    input.category_names.push_back(file.string_attribute(frame + "/" + sets[k], "phase", sets[k]));
  }
  if (file.exists(frame + "/dummy_nodes/position"))
    split_positions(file.read(frame + "/dummy_nodes/position"), input.grey_x, input.grey_y);
  RenderCommandOptions first = o;
  first.set = sets.front();
  const io::RenderOptions ro = render_options(first, file, file.double_attribute(frame, "time"), "phase", input);
  io::RenderLayout layout;
  const io::PngImage image = io::render_particles(input, ro, &layout);
  const std::string output = o.output.empty() ? default_output(o, frame_name) : o.output;
  io::write_png(output, image);
  if (!o.quiet) {
    out << "wrote " << output << " (" << image.width() << " x " << image.height() << " px): frame " << frame_name
        << ", t = " << file.double_attribute(frame, "time") << " s, phases";
    for (std::size_t k = 0; k < sets.size(); ++k) out << (k ? ", " : " ") << input.category_names[k];
    out << " (" << input.x.size() << " particles), viewport x " << layout.viewport.xmin << ".." << layout.viewport.xmax
        << " y " << layout.viewport.ymin << ".." << layout.viewport.ymax << "\n";
  }
  return 0;
}

int render(const RenderCommandOptions& o, std::ostream& out) {
  check_options(o);

  std::error_code ec;
  if (!fs::exists(o.input, ec)) throw RenderInputError("no such file '" + o.input + "'");
  if (fs::is_directory(o.input, ec)) throw RenderInputError("'" + o.input + "' is a directory; give its output.h5");

  QuietHdf5Errors quiet;
  const H5Reader file(o.input);
  if (!file.is_group("/frames")) throw RenderInputError("'" + o.input + "' has no /frames (not an spsph output file?)");
  const std::string frame_name = pick_frame(file.members("/frames"), o.frame, o.input);
  const std::string frame = "/frames/" + frame_name;
  const double time = file.double_attribute(frame, "time");

  if (o.field == "phase") return render_phases(o, file, frame_name, out);

  const std::string set = frame + "/" + o.set;
  if (o.set.empty() || o.set.find('/') != std::string::npos || !file.is_group(set))
    throw RenderInputError("frame " + frame_name + " of '" + o.input + "' has no set '" + o.set +
                           "' (available: " + join(file.members(frame)) + ")");
  if (!file.exists(set + "/position")) throw RenderInputError("set '" + o.set + "' has no position dataset");
  const auto position = file.read(set + "/position");
  const int dim = position.components;

  FieldChoice choice = resolve_field(o.field, dim);
  if (o.field.empty() || o.field.find('/') != std::string::npos || !file.exists(set + "/" + choice.dataset)) {
    std::string hint;
    if (choice.dataset != o.field) hint = " ('" + o.field + "' reads '" + choice.dataset + "')";
    throw RenderInputError("set '" + o.set + "' of frame " + frame_name + " has no field '" + o.field + "'" + hint +
                           " (available: " + join(file.members(set)) + "; also " + aliases(dim) + ")");
  }
  const auto data = file.read(set + "/" + choice.dataset);
  if (data.count != position.count)
    throw RenderInputError("'" + choice.dataset + "' has " + std::to_string(data.count) + " rows but the set has " +
                           std::to_string(position.count) + " particles");
  choose_component(o, data, dim, choice);

  io::RenderInput input;
  split_positions(position, input.x, input.y);
  input.value = particle_values(data, choice);
  // Wall / dummy nodes, when the run has them, in grey underneath.
  const std::string dummy_set = "dummy_nodes";
  if (o.set != dummy_set && file.exists(frame + "/" + dummy_set + "/position")) {
    const auto dummy = file.read(frame + "/" + dummy_set + "/position");
    split_positions(dummy, input.grey_x, input.grey_y);
  }
  if (input.x.empty()) throw RenderInputError("set '" + o.set + "' of frame " + frame_name + " has no particles");

  const io::RenderOptions ro = render_options(o, file, time, choice.label, input);

  io::RenderLayout layout;
  const io::PngImage image = io::render_particles(input, ro, &layout);
  const std::string output = o.output.empty() ? default_output(o, frame_name) : o.output;
  io::write_png(output, image);  // runtime_error: exit code 1
  if (!o.quiet) {
    out << "wrote " << output << " (" << image.width() << " x " << image.height() << " px): frame " << frame_name
        << ", t = " << time << " s, " << input.x.size() << " " << o.set;
    if (!input.grey_x.empty()) out << " + " << input.grey_x.size() << " " << dummy_set << " (grey)";
    out << ", " << choice.label << " from " << layout.range_min << " to " << layout.range_max << ", diameter "
        << layout.diameter << " m, viewport x " << layout.viewport.xmin << ".." << layout.viewport.xmax << " y "
        << layout.viewport.ymin << ".." << layout.viewport.ymax << "\n";
  }
  return 0;
}

}  // namespace

int run_render(const RenderCommandOptions& options, std::ostream& out, std::ostream& err) {
  try {
    return render(options, out);
  } catch (const RenderInputError& e) {
    err << "error: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const std::invalid_argument& e) {
    err << "error: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return exit_failure;
  }
}

}  // namespace spsph::app
