// The dataset on disk: NAME.xy, NAME.gt and index.json per case, written and read back.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

// Boost 1.74's JSON parser includes the deprecated <boost/bind.hpp>, which announces the
// deprecation unless told to keep its global placeholders.
#define BOOST_BIND_GLOBAL_PLACEHOLDERS
#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include "io/json.hpp"
#include "io/shortest_decimal.hpp"
#include "recurve/dataset.hpp"
#include "recurve/point_io.hpp"

namespace recurve {
namespace {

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

using Tree = boost::property_tree::ptree;

// Boost's tree keeps every JSON value as text, an array as children with empty keys and
// an object as children with names; these tell them apart so that a value of the wrong
// kind is refused instead of read as empty or as 0.
bool isArray(const Tree& node) {
  return node.data().empty() && std::all_of(node.begin(), node.end(),
                                            [](const auto& child) { return child.first.empty(); });
}

bool isObject(const Tree& node) {
  return node.data().empty() && !node.empty() &&
         std::all_of(node.begin(), node.end(),
                     [](const auto& child) { return !child.first.empty(); });
}

// A string field: absent is `fallback` when there is one, else an Error; an object or
// array, or a control character (a NUL would cut a file name short), is an Error.
std::string stringField(const Tree& item, const std::string& field, const std::string& where,
                        const char* fallback) {
  const auto child = item.get_child_optional(Tree::path_type(field, '\0'));
  if (!child) {
    if (fallback) return fallback;
    throw Error(where + "." + field + " is missing");
  }
  if (!child->empty()) throw Error(where + "." + field + " must be a string");
  const std::string& text = child->data();
  if (std::any_of(text.begin(), text.end(),
                  [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7F; }))
    throw Error(where + "." + field + " holds a control character: '" + excerptLine(text) + "'");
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
  // An empty array and "" read the same; neither is a dataset.
  if (!isArray(*cases) || cases->empty())
    throw Error(name + ": \"cases\" must be a non-empty array of cases, got " +
                (cases->data().empty()
                     ? std::string(cases->empty() ? "an empty array" : "an object")
                     : "'" + excerptLine(cases->data()) + "'"));
  std::vector<DatasetIndexEntry> out;
  for (const auto& [key, item] : *cases) {
    (void)key;
    const std::string where = name + ": cases[" + std::to_string(out.size()) + "]";
    if (!isObject(item)) throw Error(where + " must be an object");
    DatasetIndexEntry entry;
    entry.name = stringField(item, "name", where, nullptr);
    entry.featureClass = stringField(item, "class", where, nullptr);
    entry.shape = stringField(item, "shape", where, "");
    entry.sampling = stringField(item, "sampling", where, "");
    if (const auto noise = item.get_child_optional("noise")) {
      const std::string& text = noise->data();
      char* end = nullptr;
      errno = 0;
      // Decimal only: strtod would also read hexadecimal and "inf" out of a string.
      const bool decimal =
          !text.empty() && text.find_first_not_of("0123456789+-.eE") == std::string::npos;
      const double value = decimal ? std::strtod(text.c_str(), &end) : 0;
      if (!noise->empty() || !decimal || end != text.c_str() + text.size())
        throw Error(where + ".noise must be a number, got '" + excerptLine(text) + "'");
      if (!std::isfinite(value) || errno == ERANGE || value < 0)
        throw Error(where + ".noise must be a finite number of at least 0, got '" +
                    excerptLine(text) + "'");
      entry.noise = value;
    }
    if (const auto list = item.get_child_optional("outliers")) {
      for (const auto& [unused, index] : *list) {
        (void)unused;
        const std::string& text = index.data();
        // Digits only, as in the truth files.
        if (!index.empty() || text.empty() || text.size() > 9 ||
            text.find_first_not_of("0123456789") != std::string::npos)
          throw Error(where + ".outliers: '" + excerptLine(text) + "' is not a point index");
        entry.outliers.push_back(static_cast<std::uint32_t>(std::stoul(text)));
      }
    }
    if (entry.name.empty() || entry.name.find_first_of("/\\") != std::string::npos)
      throw Error(where + ".name: bad name '" + excerptLine(entry.name) +
                  "' (a file name without / or \\)");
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
    entry.key("noise") << shortestDecimal(c.noise);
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
  for (const Point& p : points) out << shortestDecimal(p.x) << " " << shortestDecimal(p.y) << "\n";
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

namespace {

void writeCaseFiles(const std::filesystem::path& dir, const std::vector<DatasetCase>& cases,
                    std::uint64_t seed) {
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

// The whole dataset is written into a new folder beside `dir` and renamed into place:
// rename(2) replaces only a missing or empty directory, so of two runs racing for one
// folder exactly one lands and the other fails, and no reader sees half a dataset.
void writeFresh(const std::string& dirName, const std::vector<DatasetCase>& cases,
                std::uint64_t seed) {
  namespace fs = std::filesystem;
  std::error_code failure;
  const fs::path dir = fs::weakly_canonical(fs::absolute(dirName, failure), failure);
  if (failure || !dir.has_filename())
    throw Error(dirName + ": cannot name the dataset folder: " + failure.message());
  fs::create_directories(dir.parent_path(), failure);
  if (failure) throw Error(dirName + ": cannot create directory: " + failure.message());
  std::string pattern =
      (dir.parent_path() / ("." + dir.filename().string() + ".tmp-XXXXXX")).string();
  errno = 0;
  if (!mkdtemp(pattern.data()))
    throw Error(dirName + ": cannot create a temporary folder beside it: " + reason(errno));
  const fs::path temporary(pattern);
  const mode_t mask = umask(0);
  umask(mask);
  // mkdtemp makes the folder private; the dataset gets the permissions of a new folder.
  fs::permissions(temporary, fs::perms::all & ~static_cast<fs::perms>(mask), failure);
  try {
    writeCaseFiles(temporary, cases, seed);
  } catch (...) {
    fs::remove_all(temporary, failure);
    throw;
  }
  fs::rename(temporary, dir, failure);
  if (failure) {
    std::error_code ignored;
    fs::remove_all(temporary, ignored);
    if (failure == std::errc::directory_not_empty || failure == std::errc::file_exists)
      throw Error(dirName + ": not empty any more (another run wrote into it meanwhile); " +
                  "nothing was written");
    throw Error(dirName + ": cannot move the dataset into place: " + failure.message());
  }
}

// Written in place, over files of the same names, while an exclusively created lock file
// keeps a second run out.
void writeOver(const std::string& dirName, const std::vector<DatasetCase>& cases,
               std::uint64_t seed) {
  namespace fs = std::filesystem;
  const fs::path dir(dirName);
  std::error_code failure;
  fs::create_directories(dir, failure);
  if (failure) throw Error(dirName + ": cannot create directory: " + failure.message());
  const fs::path lock = dir / kDatasetLockName;
  errno = 0;
  const int fd = ::open(lock.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) {
    if (errno == EEXIST)
      throw Error(dirName + ": another recurve dataset run is writing into it (" + lock.string() +
                  " exists; remove it if no run is)");
    throw Error(lock.string() + ": cannot create the lock file: " + reason(errno));
  }
  ::close(fd);
  try {
    writeCaseFiles(dir, cases, seed);
  } catch (...) {
    fs::remove(lock, failure);
    throw;
  }
  fs::remove(lock, failure);
}

}  // namespace

void writeDatasetFiles(const std::string& dirName, const std::vector<DatasetCase>& cases,
                       std::uint64_t seed, DatasetWrite mode) {
  if (mode == DatasetWrite::fresh)
    writeFresh(dirName, cases, seed);
  else
    writeOver(dirName, cases, seed);
}

}  // namespace recurve
