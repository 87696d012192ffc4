// The ground-truth benchmark dataset: point sets sampled from known curves together with
// the edges a perfect reconstruction returns. Generated in memory, so the CLI can write it
// to files and the app can use it directly; identical for a seed on every platform.
#pragma once

#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "recurve/types.hpp"

namespace recurve {

constexpr std::uint64_t kDefaultDatasetSeed = 1;

// One point set with its ground truth.
//
// Truth: the samples of each curve are joined in order along the curve (closed curves
// also join their last sample to their first). Corners, curve ends, crossings and
// junctions are always samples, and where curves cross or meet (figure eight, crossing
// lines, T junction, ...) both curves share that one sample, so the truth graph has a
// vertex of degree 3 or 4 there and no two truth edges cross. Noise moves the samples
// after the truth is fixed: the truth stays "consecutive samples along the curve".
struct DatasetCase {
  std::string name;           // unique, usable as a file name, e.g. "corners-star5-sparse"
  std::string featureClass;   // one of datasetClasses()
  std::string shape;          // e.g. "star5"
  std::string sampling;       // "dense" or "sparse"
  double noise = 0;           // Gaussian sigma as a fraction of the clean bounding-box diagonal
  std::vector<Point> points;  // in shuffled order: position carries no connectivity
  std::vector<Edge> truth;    // sorted, unique, first < second
  // Stray points (the outliers class): sorted indices into `points`, with no truth edge.
  std::vector<std::uint32_t> outliers;
};

// The feature classes in display order: smooth, open, components, corners, crossings,
// density, noise, outliers.
const std::vector<std::string>& datasetClasses();

// Every class with at least 8 shapes at two sampling densities each (the noise class at
// sigma 0.003, 0.01 and 0.03; the outliers class clean and at 0.003, with 1% to 10% stray
// points). Shape parameters, rotation, sampling phase, noise and the
// shuffle are drawn from `seed` with portable arithmetic only, so the result is the same
// bit for bit in the native and the WebAssembly builds.
std::vector<DatasetCase> generateDataset(std::uint64_t seed = kDefaultDatasetSeed);

// What index.json records about a case.
struct DatasetIndexEntry {
  std::string name;
  std::string featureClass;
  std::string shape;
  std::string sampling;
  double noise = 0;
  std::vector<std::uint32_t> outliers;  // point indices with no truth edge
};

// index.json: {"seed": S, "cases": [{"name", "class", "shape", "sampling", "noise",
// "points", "edges", "outliers"}, ...]}; "outliers" lists the stray points' indices (an
// empty list, or absent, when there are none).
void writeDatasetIndex(std::ostream& out, const std::vector<DatasetCase>& cases,
                       std::uint64_t seed);
// Throws Error naming the problem when the text is not such an index.
std::vector<DatasetIndexEntry> parseDatasetIndex(std::istream& in);

// NAME.xy: `x y` per line with enough digits to read back the same doubles.
void writeDatasetPoints(std::ostream& out, const std::vector<Point>& points);
// NAME.gt: `i j` per line (0-based), readable with parseEdges.
void writeDatasetEdges(std::ostream& out, const std::vector<Edge>& edges);
// NAME.out (only for cases with stray points): one 0-based point index per line.
void writeDatasetOutliers(std::ostream& out, const std::vector<std::uint32_t>& outliers);

// How writeDatasetFiles treats the directory. fresh: it must be missing or empty; the
// dataset is written into a temporary folder beside it and renamed into place, so a
// concurrent run into the same folder fails (Error naming it) instead of mixing files.
// overwrite: written in place over files of the same names, while a lock file
// (kDatasetLockName, removed afterwards) makes a concurrent run fail.
enum class DatasetWrite { fresh, overwrite };
inline constexpr const char* kDatasetLockName = ".recurve-dataset.lock";

// A dataset directory: NAME.xy and NAME.gt per case and index.json. A directory that
// cannot be created is an Error naming it, a failed write a WriteError (point_io.hpp)
// naming the file. Reading throws FileError naming the file for a missing, malformed or
// too deeply nested one (index.json included), or a field of the wrong kind (a noise that
// is not a finite number, a name with a control character, "cases" that is not a
// non-empty array); parseDatasetIndex throws Error starting "index.json: ".
void writeDatasetFiles(const std::string& dir, const std::vector<DatasetCase>& cases,
                       std::uint64_t seed, DatasetWrite mode = DatasetWrite::fresh);
std::vector<DatasetCase> loadDataset(const std::string& dir);

}  // namespace recurve
