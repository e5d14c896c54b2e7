// The run output layer: HDF5 + XDMF frames, probes CSV, summary JSON, and their all-or-nothing
// appearance under final names.

#include <spsph/io/AtomicFile.hpp>
#include <spsph/io/FrameWriter.hpp>
#include <spsph/io/ProbeWriter.hpp>
#include <spsph/io/SummaryWriter.hpp>

#include "XdmfReference.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using spsph::io::FieldBlock;
using spsph::io::FrameWriter;
using spsph::io::ParticleFrame;

namespace {

class OutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::random_device random;
    dir_ =
        fs::temp_directory_path() / ("spsph_output_" + std::string(info->name()) + "_" + std::to_string(random()) +
                                     "_" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(dir_)) {
      names.push_back(fs::relative(entry.path(), dir_).string());
    }
    return names;
  }

  fs::path dir_;
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Deterministic, distinct, non-round values so that any mix-up or rounding shows.
std::vector<double> sample_values(std::size_t n, double seed) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = seed + std::sqrt(2.0) * static_cast<double>(i) + 1.0 / (3.0 + i);
  return v;
}

constexpr std::size_t kNodes = 5;
constexpr std::size_t kColumn = 3;

std::vector<ParticleFrame> sample_frame(int frame) {
  const double s = 100.0 * frame;
  ParticleFrame nodes{"nodes", 2, kNodes, {}, {}};
  nodes.fields = {{"position", 2, sample_values(kNodes * 2, s + 1)},
                  {"velocity", 2, sample_values(kNodes * 2, s + 2)},
                  {"stress", 4, sample_values(kNodes * 4, s + 3)},
                  {"pressure", 1, sample_values(kNodes, s + 4)}};
  ParticleFrame column{"column", 1, kColumn, {}, {}};
  column.fields = {{"position", 1, sample_values(kColumn, s + 5)}, {"density", 1, sample_values(kColumn, s + 6)}};
  return {nodes, column};
}

const double kTimes[2] = {0.5, 1.25};
const long kSteps[2] = {0, 40};

void write_sample(FrameWriter& writer) {
  for (int f = 0; f < 2; ++f) writer.write_frame(kSteps[f], kTimes[f], sample_frame(f));
}

// ---- HDF5 reading ------------------------------------------------------------------------------

struct Dataset {
  std::vector<hsize_t> dims;
  std::vector<double> values;
};

Dataset read_dataset(hid_t file, const std::string& path) {
  Dataset out;
  const hid_t ds = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(ds, 0) << path;
  if (ds < 0) return out;
  const hid_t space = H5Dget_space(ds);
  const int rank = H5Sget_simple_extent_ndims(space);
  out.dims.resize(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space, out.dims.data(), nullptr);
  hsize_t n = 1;
  for (const hsize_t d : out.dims) n *= d;
  out.values.resize(n);
  EXPECT_GE(H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.values.data()), 0) << path;
  H5Sclose(space);
  H5Dclose(ds);
  return out;
}

template <class T>
T read_scalar_attribute(hid_t file, const std::string& object, const char* name, hid_t mem_type) {
  T value{};
  const hid_t attr = H5Aopen_by_name(file, object.c_str(), name, H5P_DEFAULT, H5P_DEFAULT);
  EXPECT_GE(attr, 0) << object << " @" << name;
  if (attr < 0) return value;
  EXPECT_GE(H5Aread(attr, mem_type, &value), 0);
  H5Aclose(attr);
  return value;
}

std::string read_string_attribute(hid_t file, const char* name) {
  const hid_t attr = H5Aopen_by_name(file, "/", name, H5P_DEFAULT, H5P_DEFAULT);
  EXPECT_GE(attr, 0) << name;
  if (attr < 0) return {};
  const hid_t type = H5Aget_type(attr);
  EXPECT_EQ(H5Tget_class(type), H5T_STRING);
  std::string value(H5Tget_size(type), '\0');
  H5Aread(attr, type, value.data());
  H5Tclose(type);
  H5Aclose(attr);
  return value.substr(0, value.find('\0'));
}

hsize_t link_count(hid_t file, const std::string& group) {
  H5G_info_t info{};
  const hid_t g = H5Gopen2(file, group.c_str(), H5P_DEFAULT);
  if (g < 0) return 0;
  H5Gget_info(g, &info);
  H5Gclose(g);
  return info.nlinks;
}

// ---- JSON checking -----------------------------------------------------------------------

// Minimal strict JSON reader: objects, strings, numbers, null, true/false (what summary.json uses).
struct Json {
  enum Type { Null, Number, String, Object, Bool } type = Null;
  double number = 0;
  std::string string;
  std::vector<std::pair<std::string, Json>> object;
  const Json& at(const std::string& key) const {
    for (const auto& [k, v] : object) {
      if (k == key) return v;
    }
    throw std::runtime_error("no key " + key);
  }
};

class JsonParser {
 public:
  explicit JsonParser(const std::string& text) : s_(text) {}
  Json parse() {
    Json value = parse_value();
    skip_space();
    if (i_ != s_.size()) throw std::runtime_error("trailing text");
    return value;
  }

 private:
  void skip_space() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\t' || s_[i_] == '\r')) ++i_;
  }
  void expect(char c) {
    skip_space();
    if (i_ >= s_.size() || s_[i_] != c)
      throw std::runtime_error(std::string("expected ") + c + " at " + std::to_string(i_));
    ++i_;
  }
  Json parse_value() {
    skip_space();
    if (i_ >= s_.size()) throw std::runtime_error("unexpected end");
    Json v;
    const char c = s_[i_];
    if (c == '{') {
      v.type = Json::Object;
      ++i_;
      skip_space();
      if (s_[i_] == '}') return ++i_, v;
      while (true) {
        skip_space();
        std::string key = parse_string();
        expect(':');
        v.object.emplace_back(key, parse_value());
        skip_space();
        if (s_[i_] == ',') {
          ++i_;
          continue;
        }
        expect('}');
        return v;
      }
    }
    if (c == '"') {
      v.type = Json::String;
      v.string = parse_string();
      return v;
    }
    if (s_.compare(i_, 4, "null") == 0) return i_ += 4, v;
    if (s_.compare(i_, 4, "true") == 0) return i_ += 4, v.type = Json::Bool, v;
    // Number, checked against the JSON grammar before conversion.
    const std::size_t start = i_;
    if (s_[i_] == '-') ++i_;
    const auto digits = [&] {
      const std::size_t d = i_;
      while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
      if (i_ == d) throw std::runtime_error("bad number at " + std::to_string(d));
    };
    digits();
    if (i_ < s_.size() && s_[i_] == '.') ++i_, digits();
    if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
      ++i_;
      if (s_[i_] == '+' || s_[i_] == '-') ++i_;
      digits();
    }
    v.type = Json::Number;
    v.number = std::strtod(s_.substr(start, i_ - start).c_str(), nullptr);
    return v;
  }
  std::string parse_string() {
    if (s_[i_] != '"') throw std::runtime_error("expected string at " + std::to_string(i_));
    ++i_;
    std::string out;
    while (true) {
      if (i_ >= s_.size()) throw std::runtime_error("unterminated string");
      const char c = s_[i_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) throw std::runtime_error("raw control character in string");
      if (c != '\\') {
        out += c;
        continue;
      }
      const char e = s_[i_++];
      switch (e) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          const int code = std::stoi(s_.substr(i_, 4), nullptr, 16);
          if (code >= 0x80) throw std::runtime_error("test parser handles only ASCII \\u escapes");
          out += static_cast<char>(code);
          i_ += 4;
          break;
        }
        default:
          throw std::runtime_error("bad escape");
      }
    }
  }
  const std::string& s_;
  std::size_t i_ = 0;
};

}  // namespace

// ---- FrameWriter -------------------------------------------------------------------------------

TEST_F(OutputTest, FramesRoundTripThroughHdf5) {
  FrameWriter writer(dir_ / "out");
  write_sample(writer);
  EXPECT_EQ(writer.frames(), 2u);
  writer.close();
  EXPECT_EQ(writer.h5_path(), dir_ / "out" / "output.h5");
  ASSERT_TRUE(fs::exists(writer.h5_path()));

  const hid_t file = H5Fopen(writer.h5_path().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_EQ(read_string_attribute(file, "spsph_format"), "1");
  EXPECT_EQ(link_count(file, "/frames"), 2u);
  for (int f = 0; f < 2; ++f) {
    const std::string frame = f == 0 ? "/frames/000000" : "/frames/000001";
    EXPECT_EQ(read_scalar_attribute<double>(file, frame, "time", H5T_NATIVE_DOUBLE), kTimes[f]);
    EXPECT_EQ(read_scalar_attribute<std::int64_t>(file, frame, "step", H5T_NATIVE_INT64), kSteps[f]);
    EXPECT_EQ(link_count(file, frame), 2u);
    for (const ParticleFrame& set : sample_frame(f)) {
      const std::string set_path = frame + "/" + set.set;
      EXPECT_EQ(read_scalar_attribute<std::int32_t>(file, set_path, "dim", H5T_NATIVE_INT32), set.dim);
      EXPECT_EQ(link_count(file, set_path), set.fields.size());
      for (const FieldBlock& field : set.fields) {
        SCOPED_TRACE(set_path + "/" + field.name);
        const Dataset data = read_dataset(file, set_path + "/" + field.name);
        ASSERT_EQ(data.dims.size(), 2u);
        EXPECT_EQ(data.dims[0], set.count);
        EXPECT_EQ(data.dims[1], static_cast<hsize_t>(field.components));
        EXPECT_EQ(data.values, field.values);  // exact: doubles stored as doubles
      }
    }
  }
  // The XDMF helpers: connectivity per count, zeros per count that needs them (1D coordinates,
  // 2D stress), and no copies of any field.
  EXPECT_EQ(H5Lexists(file, "/xdmf/frames", H5P_DEFAULT), 0);
  for (const std::size_t count : {kNodes, kColumn}) {
    SCOPED_TRACE(count);
    const Dataset ids = read_dataset(file, "/xdmf/connectivity/" + std::to_string(count));
    ASSERT_EQ(ids.dims, (std::vector<hsize_t>{count}));
    for (std::size_t i = 0; i < count; ++i) EXPECT_EQ(ids.values[i], static_cast<double>(i));
    const Dataset zeros = read_dataset(file, "/xdmf/zeros/" + std::to_string(count));
    ASSERT_EQ(zeros.dims, (std::vector<hsize_t>{count, 1}));
    EXPECT_EQ(zeros.values, std::vector<double>(count, 0.0));
  }
  H5Fclose(file);
}

namespace {

namespace xdmf = spsph::test::xdmf;

/// The Temporal collection of each set (pointers into `root`), checking the layout around them: Xdmf 3.0, one
/// Domain, one Spatial collection named `stem` holding only Temporal collections.
std::vector<const xdmf::Element*> temporal_collections(const xdmf::Element& root, const std::string& stem) {
  EXPECT_EQ(root.tag, "Xdmf");
  EXPECT_EQ(root.attribute("Version"), "3.0");
  const xdmf::Element& top = root.one("Domain").one("Grid");
  EXPECT_EQ(top.attribute("Name"), stem);
  EXPECT_EQ(top.attribute("GridType"), "Collection");
  EXPECT_EQ(top.attribute("CollectionType"), "Spatial");
  const std::vector<const xdmf::Element*> sets = top.all("Grid");
  for (const xdmf::Element* set : sets) {
    EXPECT_EQ(set->attribute("GridType"), "Collection");
    EXPECT_EQ(set->attribute("CollectionType"), "Temporal");
  }
  return sets;
}

/// `values` (count x components) with columns chosen by `columns` (-1: zero).
std::vector<double> select_columns(const std::vector<double>& values, std::size_t count, int components,
                                   const std::vector<int>& columns) {
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) {
    for (const int c : columns) out.push_back(c < 0 ? 0.0 : values[i * static_cast<std::size_t>(components) + c]);
  }
  return out;
}

const xdmf::Element& attribute_named(const xdmf::Element& grid, const std::string& name) {
  for (const xdmf::Element* a : grid.all("Attribute")) {
    if (a->attribute("Name") == name) return *a;
  }
  throw std::runtime_error("no attribute " + name);
}

// ParaView's symmetric-tensor order xx, yy, zz, xy, yz, xz taken from each dimension's stored
// stress (StressLayout: 1D xx, yy, zz; 2D xx, yy, xy, zz; 3D xx, yy, zz, xy, yz, xz).
const std::vector<int> kStressColumns[4] = {{}, {0, 1, 2, -1, -1, -1}, {0, 1, 3, 2, -1, -1}, {0, 1, 2, 3, 4, 5}};

}  // namespace

TEST_F(OutputTest, XdmfIndexKeepsEachSetsNameThroughTime) {
  FrameWriter writer(dir_, "run");
  write_sample(writer);
  writer.close();
  EXPECT_EQ(writer.xdmf_path(), dir_ / "run.xmf");
  const std::string xml = read_text(writer.xdmf_path());
  EXPECT_EQ(xml.find(".partial"), std::string::npos);
  const xdmf::Element root = xdmf::parse(xml);

  // One Temporal collection per set, named after it, in the frame's order; every grid in it has
  // the set's name (ParaView's XDMF Reader names the block after the collection).
  const auto sets = temporal_collections(root, "run");
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0]->attribute("Name"), "nodes");
  EXPECT_EQ(sets[1]->attribute("Name"), "column");
  for (std::size_t s = 0; s < sets.size(); ++s) {
    const auto grids = sets[s]->all("Grid");
    ASSERT_EQ(grids.size(), 2u);
    for (int f = 0; f < 2; ++f) {
      const xdmf::Element& grid = *grids[f];
      const ParticleFrame set = sample_frame(f)[s];
      SCOPED_TRACE(set.set + " frame " + std::to_string(f));
      EXPECT_EQ(grid.attribute("Name"), set.set);
      EXPECT_EQ(grid.attribute("GridType"), "Uniform");
      EXPECT_EQ(std::stod(grid.one("Time").attribute("Value")), kTimes[f]);
      EXPECT_EQ(grid.one("Information").attribute("Name"), "step");
      EXPECT_EQ(std::stol(grid.one("Information").attribute("Value")), kSteps[f]);
      const xdmf::Element& topology = grid.one("Topology");
      EXPECT_EQ(topology.attribute("TopologyType"), "Polyvertex");
      EXPECT_EQ(topology.attribute("NumberOfElements"), std::to_string(set.count));
      const xdmf::Values ids = xdmf::evaluate(topology.one("DataItem"), dir_);
      ASSERT_EQ(ids.data.size(), set.count);
      for (std::size_t i = 0; i < set.count; ++i) EXPECT_EQ(ids.data[i], static_cast<double>(i));

      // Geometry: 2D positions as stored (XY); 1D x as stored and y = z = 0 (X_Y_Z).
      const xdmf::Element& geometry = grid.one("Geometry");
      const auto coordinates = geometry.all("DataItem");
      if (set.dim == 2) {
        EXPECT_EQ(geometry.attribute("GeometryType"), "XY");
        ASSERT_EQ(coordinates.size(), 1u);
        EXPECT_EQ(xdmf::evaluate(*coordinates[0], dir_).data, set.fields[0].values);
      } else {
        EXPECT_EQ(geometry.attribute("GeometryType"), "X_Y_Z");
        ASSERT_EQ(coordinates.size(), 3u);
        EXPECT_EQ(xdmf::evaluate(*coordinates[0], dir_).data, set.fields[0].values);
        EXPECT_EQ(xdmf::evaluate(*coordinates[1], dir_).data, std::vector<double>(set.count, 0.0));
        EXPECT_EQ(xdmf::evaluate(*coordinates[2], dir_).data, std::vector<double>(set.count, 0.0));
      }

      // Every other field once, with the type and values ParaView reads correctly.
      EXPECT_EQ(grid.all("Attribute").size(), set.fields.size() - 1);
      for (std::size_t k = 1; k < set.fields.size(); ++k) {
        const FieldBlock& field = set.fields[k];
        SCOPED_TRACE(field.name);
        const xdmf::Element& attribute = attribute_named(grid, field.name);
        EXPECT_EQ(attribute.attribute("Center"), "Node");
        const xdmf::Values shown = xdmf::evaluate(attribute.one("DataItem"), dir_);
        EXPECT_EQ(shown.rows, set.count);
        if (field.name == "stress") {
          EXPECT_EQ(attribute.attribute("AttributeType"), "Matrix");
          EXPECT_EQ(attribute.one("Information").attribute("Value"), "xx yy zz xy yz xz");
          EXPECT_EQ(shown.columns, 6u);
          EXPECT_EQ(shown.data, select_columns(field.values, set.count, 4, kStressColumns[2]));
        } else if (field.name == "velocity") {  // 2D: as stored, the reader pads it
          EXPECT_EQ(attribute.attribute("AttributeType"), "Vector");
          EXPECT_EQ(shown.columns, 2u);
          EXPECT_EQ(shown.data, field.values);
        } else {
          EXPECT_EQ(attribute.attribute("AttributeType"), "Scalar");
          EXPECT_EQ(shown.columns, 1u);
          EXPECT_EQ(shown.data, field.values);
        }
      }
    }
  }

  // Exactly the two final files, nothing left over.
  std::vector<std::string> names = files();
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"run.h5", "run.xmf"}));
}

TEST_F(OutputTest, XdmfShowsStressAndVectorsInEachDimension) {
  // One set per dimension: stress (StressLayout's count), a Vector of `dim` components.
  constexpr std::size_t n = 4;
  std::vector<ParticleFrame> sets;
  for (int dim = 1; dim <= 3; ++dim) {
    const int stress = dim == 1 ? 3 : dim == 2 ? 4 : 6;
    ParticleFrame set{"set" + std::to_string(dim) + "d", dim, n, {}, {}};
    set.fields = {{"position", dim, sample_values(n * dim, 10.0 * dim)},
                  {"velocity", dim, sample_values(n * dim, 20.0 * dim), spsph::io::FieldKind::Vector},
                  {"stress", stress, sample_values(n * stress, 30.0 * dim), spsph::io::FieldKind::Components}};
    sets.push_back(set);
  }
  FrameWriter writer(dir_);
  writer.write_frame(3, 0.75, sets);
  writer.close();
  const std::string xml = read_text(writer.xdmf_path());
  const xdmf::Element root = xdmf::parse(xml);
  const auto collections = temporal_collections(root, "output");
  ASSERT_EQ(collections.size(), 3u);
  for (int dim = 1; dim <= 3; ++dim) {
    const ParticleFrame& set = sets[dim - 1];
    SCOPED_TRACE(set.set);
    const xdmf::Element& grid = collections[dim - 1]->one("Grid");
    const xdmf::Element& velocity = attribute_named(grid, "velocity");
    EXPECT_EQ(velocity.attribute("AttributeType"), "Vector");
    const xdmf::Values v = xdmf::evaluate(velocity.one("DataItem"), dir_);
    // 1D: joined with zeros to 3 components (ParaView misreads a 1-component Vector); 2D: as
    // stored (ParaView pads it); 3D: as stored.
    const std::vector<int> shown = dim == 1   ? std::vector<int>{0, -1, -1}
                                   : dim == 2 ? std::vector<int>{0, 1}
                                              : std::vector<int>{0, 1, 2};
    EXPECT_EQ(v.columns, shown.size());
    EXPECT_EQ(v.data, select_columns(set.fields[1].values, n, dim, shown));

    const xdmf::Element& stress = attribute_named(grid, "stress");
    EXPECT_EQ(stress.attribute("AttributeType"), "Matrix");
    const xdmf::Values s = xdmf::evaluate(stress.one("DataItem"), dir_);
    EXPECT_EQ(s.columns, 6u);
    EXPECT_EQ(s.data, select_columns(set.fields[2].values, n, set.fields[2].components, kStressColumns[dim]));
  }
  // 3D stress is stored in ParaView's order already: referenced as stored, nothing joined.
  EXPECT_NE(xml.find("Dimensions=\"4 6\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">output.h5:/frames/"
                     "000000/set3d/stress<"),
            std::string::npos);
}

TEST_F(OutputTest, XdmfLeavesOutEmptySetsButKeepsTheirName) {
  // "late" has no particles in frame 0 and 2 in frame 1; "never" is always empty.
  FrameWriter writer(dir_);
  for (int f = 0; f < 2; ++f) {
    const std::size_t late_count = f == 0 ? 0 : 2;
    ParticleFrame late{"late", 2, late_count, {{"position", 2, sample_values(late_count * 2, f)}}, {}};
    ParticleFrame never{"never", 2, 0, {{"position", 2, {}}}, {}};
    std::vector<ParticleFrame> frame = sample_frame(f);
    frame.insert(frame.begin(), {late, never});
    writer.write_frame(kSteps[f], kTimes[f], frame);
  }
  writer.close();
  const xdmf::Element root = xdmf::parse(read_text(writer.xdmf_path()));
  const auto collections = temporal_collections(root, "output");
  ASSERT_EQ(collections.size(), 3u);  // first appearance with particles: nodes, column (frame 0), late
  EXPECT_EQ(collections[0]->attribute("Name"), "nodes");
  EXPECT_EQ(collections[1]->attribute("Name"), "column");
  EXPECT_EQ(collections[2]->attribute("Name"), "late");
  const auto late = collections[2]->all("Grid");
  ASSERT_EQ(late.size(), 1u);
  EXPECT_EQ(late[0]->attribute("Name"), "late");
  EXPECT_EQ(std::stod(late[0]->one("Time").attribute("Value")), kTimes[1]);
}

TEST_F(OutputTest, FieldKindOverridesTheXdmfPresentation) {
  FrameWriter writer(dir_);
  ParticleFrame set{"sp", 2, 2, {}, {}};
  set.fields = {{"position", 2, {0, 0, 1, 1}},
                {"voigt", 3, {1, 2, 3, 4, 5, 6}, spsph::io::FieldKind::Components},
                {"force", 3, {1, 2, 3, 4, 5, 6}}};
  writer.write_frame(7, 0.25, {set});
  writer.close();
  const std::string xml = read_text(writer.xdmf_path());
  EXPECT_NE(xml.find("<Attribute Name=\"voigt\" AttributeType=\"Matrix\""), std::string::npos);
  EXPECT_NE(xml.find("<Attribute Name=\"force\" AttributeType=\"Vector\""), std::string::npos);
  EXPECT_NE(xml.find("output.h5:/frames/000000/sp/force<"), std::string::npos);  // already 3D: as stored
  EXPECT_EQ(xml.find("Function"), std::string::npos);                            // nothing to join: no zeros either
}

TEST_F(OutputTest, AbandonedFrameWriterLeavesNoFiles) {
  {
    FrameWriter writer(dir_);
    write_sample(writer);
    EXPECT_TRUE(fs::exists(dir_ / "output.h5.partial"));
  }
  EXPECT_EQ(files(), std::vector<std::string>{});
}

TEST_F(OutputTest, AbandonedRerunKeepsThePreviousCompleteOutput) {
  {
    FrameWriter writer(dir_);
    writer.write_frame(0, 0.0, sample_frame(0));
    writer.close();
  }
  const std::string xml = read_text(dir_ / "output.xmf");
  {
    FrameWriter writer(dir_);
    write_sample(writer);
  }
  EXPECT_EQ(read_text(dir_ / "output.xmf"), xml);
  std::vector<std::string> names = files();
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"output.h5", "output.xmf"}));
}

TEST_F(OutputTest, InconsistentFramesThrowNamingTheField) {
  FrameWriter writer(dir_);
  const auto message_of = [&](const std::vector<ParticleFrame>& sets) -> std::string {
    try {
      writer.write_frame(1, 0.1, sets);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "(no exception)";
  };

  std::vector<ParticleFrame> bad = sample_frame(0);
  bad[0].fields[1].values.pop_back();  // velocity: 9 values for 5 x 2
  std::string message = message_of(bad);
  EXPECT_NE(message.find("'velocity'"), std::string::npos) << message;
  EXPECT_NE(message.find("'nodes'"), std::string::npos) << message;
  EXPECT_NE(message.find("9 values"), std::string::npos) << message;

  bad = sample_frame(0);
  bad[1].fields[0].components = 2;  // 1D position with 2 components
  bad[1].fields[0].values.resize(kColumn * 2);
  message = message_of(bad);
  EXPECT_NE(message.find("'position'"), std::string::npos) << message;
  EXPECT_NE(message.find("'column'"), std::string::npos) << message;

  bad = sample_frame(0);
  bad[0].fields.erase(bad[0].fields.begin());  // no position
  message = message_of(bad);
  EXPECT_NE(message.find("'position'"), std::string::npos) << message;

  bad = sample_frame(0);
  bad[0].fields[2].components = 3;  // 2D stress with 3 components (StressLayout<2> has 4)
  bad[0].fields[2].values.resize(kNodes * 3);
  message = message_of(bad);
  EXPECT_NE(message.find("'stress'"), std::string::npos) << message;
  EXPECT_NE(message.find("expected 4"), std::string::npos) << message;

  bad = sample_frame(0);
  bad[0].fields[2].name = "a/b";
  message = message_of(bad);
  EXPECT_NE(message.find("'a/b'"), std::string::npos) << message;

  // Nothing half-written: the writer goes on with frame 000000.
  writer.write_frame(5, 2.0, sample_frame(1));
  writer.close();
  EXPECT_EQ(writer.frames(), 1u);
  const hid_t file = H5Fopen(writer.h5_path().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_EQ(link_count(file, "/frames"), 1u);
  EXPECT_EQ(read_scalar_attribute<double>(file, "/frames/000000", "time", H5T_NATIVE_DOUBLE), 2.0);
  H5Fclose(file);
  EXPECT_THROW(writer.write_frame(6, 3.0, sample_frame(1)), std::runtime_error);  // closed
}

TEST_F(OutputTest, Hdf5FailureThrowsNamingTheFile) {
  fs::create_directories(dir_ / "output.h5.partial");  // H5Fcreate cannot truncate a directory
  try {
    FrameWriter writer(dir_);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    // The system's reason, not HDF5's error stack (Hdf5Util.cpp: fail).
    EXPECT_NE(message.find("Is a directory"), std::string::npos) << message;
    EXPECT_EQ(message.find("H5F"), std::string::npos) << message;
    EXPECT_NE(message.find("output.h5.partial"), std::string::npos) << message;
  }
  EXPECT_FALSE(fs::exists(dir_ / "output.h5"));
  EXPECT_FALSE(fs::exists(dir_ / "output.xmf"));
}

TEST_F(OutputTest, H5lsListsTheDatasets) {
  if (std::system("command -v h5ls > /dev/null 2>&1") != 0) GTEST_SKIP() << "h5ls not on PATH";
  FrameWriter writer(dir_);
  write_sample(writer);
  writer.close();
  const fs::path listing = dir_ / "h5ls.txt";
  const std::string command = "h5ls -r '" + writer.h5_path().string() + "' > '" + listing.string() + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_text(listing);
  const std::string text = read_text(listing);
  for (const char* line :
       {"/frames/000000/nodes/position Dataset {5, 2}", "/frames/000000/nodes/velocity Dataset {5, 2}",
        "/frames/000001/nodes/stress Dataset {5, 4}", "/frames/000001/nodes/pressure Dataset {5, 1}",
        "/frames/000001/column/position Dataset {3, 1}", "/frames/000001/column/density Dataset {3, 1}"}) {
    EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
  }
}

// ---- ProbeWriter -------------------------------------------------------------------------------

TEST_F(OutputTest, ProbesCsvIsExactAndRoundTrips) {
  const std::vector<std::vector<double>> rows = {{0.0, 1.5, -2.0}, {0.1, 1.0 / 3.0, 1e-300}, {2.5, -0.0, 6.02e23}};
  {
    spsph::io::ProbeWriter probes(dir_ / "probes.csv", {"u_top", "p,mid"});
    for (const auto& row : rows) probes.write(row[0], {row[1], row[2]});
    EXPECT_THROW(probes.write(3.0, {1.0}), std::runtime_error);  // wrong count: nothing written
    EXPECT_FALSE(fs::exists(dir_ / "probes.csv"));
    probes.close();
    EXPECT_EQ(probes.rows(), 3u);
  }
  const std::string text = read_text(dir_ / "probes.csv");
  EXPECT_EQ(text,
            "time,u_top,\"p,mid\"\n"
            "0,1.5,-2\n"
            "0.10000000000000001,0.33333333333333331,1e-300\n"
            "2.5,-0,6.02e+23\n");
  EXPECT_EQ(files(), std::vector<std::string>{"probes.csv"});

  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  for (const auto& row : rows) {
    ASSERT_TRUE(std::getline(lines, line));
    std::istringstream cells(line);
    std::string cell;
    for (const double expected : row) {
      ASSERT_TRUE(std::getline(cells, cell, ','));
      EXPECT_EQ(std::strtod(cell.c_str(), nullptr), expected) << cell;
    }
  }
}

TEST_F(OutputTest, AbandonedProbeWriterLeavesNoFiles) {
  {
    spsph::io::ProbeWriter probes(dir_ / "probes.csv", {"a"});
    probes.write(0.0, {1.0});
    EXPECT_TRUE(fs::exists(dir_ / "probes.csv.partial"));
  }
  EXPECT_EQ(files(), std::vector<std::string>{});
}

// ---- summary.json ------------------------------------------------------------------------------

TEST_F(OutputTest, SummaryJsonIsCompleteEscapedAndValid) {
  spsph::io::RunSummary s;
  s.case_name = "slope \"A\"\\b\nline2\ttab\x01";
  s.backend = "OpenMP";
  s.threads = 2;
  s.n_nodes = 1234;
  s.n_stress_points = 5678;
  s.steps = 90000;
  s.final_time = 0.1;
  s.wall_seconds = std::numeric_limits<double>::quiet_NaN();
  s.node_steps_per_s = 1.5e7;
  s.extra_strings = {{"method", "stress_particle_sph"}, {"material", "drucker_prager"}};
  s.metrics = {{"runout_m", 2.375}, {"max_velocity", std::numeric_limits<double>::infinity()}, {"tiny", 5e-324}};
  const fs::path file = dir_ / "summary.json";
  spsph::io::write_summary_json(file, s);
  EXPECT_EQ(files(), std::vector<std::string>{"summary.json"});

  const std::string text = read_text(file);
  Json json;
  ASSERT_NO_THROW(json = JsonParser(text).parse()) << text;
  ASSERT_EQ(json.type, Json::Object);
  std::vector<std::string> keys;
  for (const auto& member : json.object) keys.push_back(member.first);
  EXPECT_EQ(keys,
            (std::vector<std::string>{"case", "backend", "threads", "n_nodes", "n_stress_points", "steps", "final_time",
                                      "wall_seconds", "node_steps_per_s", "method", "material", "metrics"}));
  EXPECT_EQ(json.at("case").string, s.case_name);
  EXPECT_NE(text.find(R"("slope \"A\"\\b\nline2\ttab\u0001")"), std::string::npos) << text;
  EXPECT_EQ(json.at("backend").string, "OpenMP");
  EXPECT_EQ(json.at("threads").number, 2);
  EXPECT_EQ(json.at("n_nodes").number, 1234);
  EXPECT_EQ(json.at("n_stress_points").number, 5678);
  EXPECT_EQ(json.at("steps").number, 90000);
  EXPECT_EQ(json.at("final_time").number, 0.1);
  EXPECT_EQ(json.at("wall_seconds").type, Json::Null);
  EXPECT_NE(text.find("\"wall_seconds\": null"), std::string::npos);
  EXPECT_EQ(json.at("node_steps_per_s").number, 1.5e7);
  EXPECT_EQ(json.at("method").string, "stress_particle_sph");
  EXPECT_EQ(json.at("material").string, "drucker_prager");
  const Json& metrics = json.at("metrics");
  ASSERT_EQ(metrics.type, Json::Object);
  ASSERT_EQ(metrics.object.size(), 3u);
  EXPECT_EQ(metrics.at("runout_m").number, 2.375);
  EXPECT_EQ(metrics.at("max_velocity").type, Json::Null);
  EXPECT_EQ(metrics.at("tiny").number, 5e-324);

  // Empty metrics still give an object; repeated keys are refused (before anything is written).
  spsph::io::RunSummary empty;
  EXPECT_NO_THROW(JsonParser(spsph::io::summary_json(empty)).parse().at("metrics"));
  empty.extra_strings = {{"backend", "x"}};
  EXPECT_THROW(spsph::io::write_summary_json(dir_ / "bad.json", empty), std::runtime_error);
  EXPECT_EQ(files(), std::vector<std::string>{"summary.json"});
}

// ---- AtomicFile --------------------------------------------------------------------------------

TEST_F(OutputTest, AtomicFileAppearsOnlyOnCommit) {
  const fs::path target = dir_ / "data.txt";
  spsph::io::write_file_atomically(target, "old");
  {
    spsph::io::AtomicFile file(target);
    EXPECT_EQ(file.temp_path(), dir_ / "data.txt.partial");
    std::ofstream(file.temp_path()) << "new";
  }  // not committed: temporary removed, old content kept
  EXPECT_EQ(read_text(target), "old");
  EXPECT_EQ(files(), std::vector<std::string>{"data.txt"});
  {
    spsph::io::AtomicFile file(target);
    std::ofstream(file.temp_path()) << "new";
    file.commit();
    EXPECT_TRUE(file.committed());
  }
  EXPECT_EQ(read_text(target), "new");
  EXPECT_EQ(files(), std::vector<std::string>{"data.txt"});
  spsph::io::AtomicFile missing(dir_ / "never.txt");
  EXPECT_THROW(missing.commit(), std::runtime_error);
}
