// The dataset on disk: NAME.xy, NAME.gt and index.json per case, written and read back.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

// Boost 1.74's JSON parser includes the deprecated <boost/bind.hpp>, which announces the
// deprecation unless told to keep its global placeholders.
#define BOOST_BIND_GLOBAL_PLACEHOLDERS
#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include "io/json.hpp"
#include "recurve/dataset.hpp"
#include "recurve/point_io.hpp"

namespace recurve {
namespace {

// Shortest decimal text that reads back as the same double.
std::string formatDouble(double v) {
  char buffer[40];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, v);
    if (std::strtod(buffer, nullptr) == v) break;
  }
  return buffer;
}

std::ofstream openOutput(const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw Error(path.string() + ": cannot write file");
  return out;
}

}  // namespace

void writeDatasetIndex(std::ostream& out, const std::vector<DatasetCase>& cases,
                       std::uint64_t seed) {
  out << "{\n  \"seed\": " << seed << ",\n  \"cases\": [\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const DatasetCase& c = cases[i];
    out << "    ";
    json::ObjectWriter entry(out, json::ObjectWriter::Spacing::spaced);
    entry.field("name", c.name)
        .field("class", c.featureClass)
        .field("shape", c.shape)
        .field("sampling", c.sampling);
    entry.key("noise") << formatDouble(c.noise);
    entry.field("points", c.points.size()).field("edges", c.truth.size()).close();
    out << (i + 1 < cases.size() ? "," : "") << "\n";
  }
  out << "  ]\n}\n";
}

std::vector<DatasetIndexEntry> parseDatasetIndex(std::istream& in) {
  namespace pt = boost::property_tree;
  pt::ptree root;
  try {
    pt::read_json(in, root);
  } catch (const pt::json_parser_error& e) {
    throw Error("index.json: line " + std::to_string(e.line()) + ": " + e.message());
  }
  const auto cases = root.get_child_optional("cases");
  if (!cases) throw Error("index.json: no \"cases\" array");
  std::vector<DatasetIndexEntry> out;
  for (const auto& [key, item] : *cases) {
    (void)key;
    DatasetIndexEntry entry;
    try {
      entry.name = item.get<std::string>("name");
      entry.featureClass = item.get<std::string>("class");
      entry.shape = item.get<std::string>("shape", "");
      entry.sampling = item.get<std::string>("sampling", "");
      entry.noise = item.get<double>("noise", 0.0);
    } catch (const pt::ptree_error& e) {
      throw Error("index.json: case " + std::to_string(out.size()) + ": " + e.what());
    }
    if (entry.name.empty() || entry.name.find_first_of("/\\") != std::string::npos)
      throw Error("index.json: case " + std::to_string(out.size()) + ": bad name '" + entry.name +
                  "'");
    out.push_back(std::move(entry));
  }
  return out;
}

void writeDatasetPoints(std::ostream& out, const std::vector<Point>& points) {
  for (const Point& p : points) out << formatDouble(p.x) << " " << formatDouble(p.y) << "\n";
}

void writeDatasetEdges(std::ostream& out, const std::vector<Edge>& edges) {
  for (const auto& [a, b] : edges) out << a << " " << b << "\n";
}

std::vector<DatasetCase> loadDataset(const std::string& dirName) {
  const std::filesystem::path dir(dirName);
  std::ifstream indexFile(dir / "index.json");
  if (!indexFile) throw FileError((dir / "index.json").string() + ": cannot open file");
  std::vector<DatasetCase> cases;
  for (const DatasetIndexEntry& entry : parseDatasetIndex(indexFile)) {
    DatasetCase c;
    c.name = entry.name;
    c.featureClass = entry.featureClass;
    c.shape = entry.shape;
    c.sampling = entry.sampling;
    c.noise = entry.noise;
    c.points = loadPoints((dir / (entry.name + ".xy")).string()).points;
    c.truth = loadEdges((dir / (entry.name + ".gt")).string());
    cases.push_back(std::move(c));
  }
  return cases;
}

void writeDatasetFiles(const std::string& dirName, const std::vector<DatasetCase>& cases,
                       std::uint64_t seed) {
  const std::filesystem::path dir(dirName);
  std::error_code failure;
  std::filesystem::create_directories(dir, failure);
  if (failure) throw Error(dirName + ": cannot create directory: " + failure.message());
  for (const DatasetCase& c : cases) {
    auto points = openOutput(dir / (c.name + ".xy"));
    writeDatasetPoints(points, c.points);
    auto truth = openOutput(dir / (c.name + ".gt"));
    writeDatasetEdges(truth, c.truth);
    if (!points || !truth) throw Error(dirName + ": write failed for case " + c.name);
  }
  auto index = openOutput(dir / "index.json");
  writeDatasetIndex(index, cases, seed);
  if (!index) throw Error(dirName + ": write failed for index.json");
}

}  // namespace recurve
