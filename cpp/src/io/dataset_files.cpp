// The dataset on disk: NAME.xy, NAME.gt and index.json per case, written and read back.
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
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

std::string reason(int error) { return error ? std::strerror(error) : "input/output error"; }

// Writes one file and closes it, so that a failure to flush (a full disk, a link to
// /dev/full) is seen here and not lost in a destructor.
void writeFile(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw WriteError("write error: " + path.string() + ": " + reason(errno));
  write(out);
  errno = 0;
  out.close();
  if (!out) throw WriteError("write error: " + path.string() + ": " + reason(errno));
}

// index.json is a few kilobytes (156 cases); these bound what a hostile one can cost.
constexpr std::size_t kMaxIndexBytes = 1 << 20;
constexpr int kMaxIndexDepth = 32;

// Reads at most kMaxIndexBytes of the index and refuses nesting deeper than
// kMaxIndexDepth before Boost's recursive parser sees it: 50,000 '[' would overflow the
// stack. Errors are Error starting with `name: `.
std::string readIndexText(std::istream& in, const std::string& name) {
  std::string text;
  std::streambuf* buffer = in.rdbuf();
  for (int c; buffer && (c = buffer->sbumpc()) != std::char_traits<char>::eof();) {
    if (text.size() == kMaxIndexBytes)
      throw Error(name + ": larger than " + std::to_string(kMaxIndexBytes >> 20) +
                  " MiB, not a dataset index");
    text += static_cast<char>(c);
  }
  int depth = 0;
  std::size_t line = 1;
  bool inString = false, escaped = false;
  for (const char c : text) {
    line += c == '\n';
    if (inString) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxIndexDepth)
        throw Error(name + ": line " + std::to_string(line) + ": nested deeper than " +
                    std::to_string(kMaxIndexDepth) + " levels");
    } else if (c == ']' || c == '}') {
      depth = std::max(depth - 1, 0);
    }
  }
  return text;
}

std::vector<DatasetIndexEntry> parseIndex(std::istream& input, const std::string& name) {
  namespace pt = boost::property_tree;
  std::istringstream in(readIndexText(input, name));
  pt::ptree root;
  try {
    pt::read_json(in, root);
  } catch (const pt::json_parser_error& e) {
    throw Error(name + ": line " + std::to_string(e.line()) + ": " + e.message());
  }
  const auto cases = root.get_child_optional("cases");
  if (!cases) throw Error(name + ": no \"cases\" array");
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
      if (const auto list = item.get_child_optional("outliers")) {
        for (const auto& [unused, index] : *list) {
          (void)unused;
          const auto value = index.get_value_optional<std::uint32_t>();
          if (!value || !index.empty())
            throw Error(name + ": case " + std::to_string(out.size()) + ": field outliers: '" +
                        excerptLine(index.data()) + "' is not a point index");
          entry.outliers.push_back(*value);
        }
      }
    } catch (const pt::ptree_error& e) {
      throw Error(name + ": case " + std::to_string(out.size()) + ": " + e.what());
    }
    if (entry.name.empty() || entry.name.find_first_of("/\\") != std::string::npos)
      throw Error(name + ": case " + std::to_string(out.size()) + ": bad name '" +
                  excerptLine(entry.name) + "'");
    out.push_back(std::move(entry));
  }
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
    entry.field("points", c.points.size()).field("edges", c.truth.size());
    entry.key("outliers") << "[";
    for (std::size_t k = 0; k < c.outliers.size(); ++k) out << (k ? ", " : "") << c.outliers[k];
    out << "]";
    entry.close();
    out << (i + 1 < cases.size() ? "," : "") << "\n";
  }
  out << "  ]\n}\n";
}

std::vector<DatasetIndexEntry> parseDatasetIndex(std::istream& in) {
  return parseIndex(in, "index.json");
}

void writeDatasetPoints(std::ostream& out, const std::vector<Point>& points) {
  for (const Point& p : points) out << formatDouble(p.x) << " " << formatDouble(p.y) << "\n";
}

void writeDatasetEdges(std::ostream& out, const std::vector<Edge>& edges) {
  for (const auto& [a, b] : edges) out << a << " " << b << "\n";
}

void writeDatasetOutliers(std::ostream& out, const std::vector<std::uint32_t>& outliers) {
  for (const std::uint32_t i : outliers) out << i << "\n";
}

std::vector<DatasetCase> loadDataset(const std::string& dirName) {
  namespace fs = std::filesystem;
  const fs::path dir(dirName);
  std::error_code failure;
  const fs::file_status status = fs::status(dir, failure);
  if (fs::exists(status) && !fs::is_directory(status))
    throw FileError(dirName + ": not a directory (a dataset is a folder with index.json)");
  const fs::path indexPath = dir / "index.json";
  if (fs::is_directory(fs::status(indexPath, failure)))
    throw FileError(indexPath.string() + ": is a directory");
  errno = 0;
  std::ifstream indexFile(indexPath, std::ios::binary);
  if (!indexFile) throw FileError(indexPath.string() + ": cannot open file: " + reason(errno));
  std::vector<DatasetIndexEntry> entries;
  try {
    entries = parseIndex(indexFile, indexPath.string());
  } catch (const std::ios_base::failure& e) {
    throw FileError(indexPath.string() + ": read error: " + e.code().message());
  } catch (const Error& e) {
    throw FileError(e.what());
  }
  std::vector<DatasetCase> cases;
  for (const DatasetIndexEntry& entry : entries) {
    DatasetCase c;
    c.name = entry.name;
    c.featureClass = entry.featureClass;
    c.shape = entry.shape;
    c.sampling = entry.sampling;
    c.noise = entry.noise;
    c.points = loadPoints((dir / (entry.name + ".xy")).string()).points;
    c.truth = loadEdges((dir / (entry.name + ".gt")).string());
    c.outliers = entry.outliers;
    std::sort(c.outliers.begin(), c.outliers.end());
    for (const std::uint32_t i : c.outliers)
      if (i >= c.points.size())
        throw FileError(indexPath.string() + ": case " + entry.name + ": outlier " +
                        std::to_string(i) + " is past the last of its " +
                        std::to_string(c.points.size()) + " points");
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
    writeFile(dir / (c.name + ".xy"),
              [&](std::ostream& out) { writeDatasetPoints(out, c.points); });
    writeFile(dir / (c.name + ".gt"), [&](std::ostream& out) { writeDatasetEdges(out, c.truth); });
    if (!c.outliers.empty())
      writeFile(dir / (c.name + ".out"),
                [&](std::ostream& out) { writeDatasetOutliers(out, c.outliers); });
  }
  writeFile(dir / "index.json", [&](std::ostream& out) { writeDatasetIndex(out, cases, seed); });
}

}  // namespace recurve
