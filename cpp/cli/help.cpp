// `recurve --help`: the usage of every subcommand, the input and output formats, and the
// algorithms with their parameters from the registry.
#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "recurve/reconstruct.hpp"

namespace recurve::cli {

namespace {

// An eval item with parameters, from the registry: the first parameter the app presets
// (e.g. ID:NAME=VALUE with CNCUR's delta), or the first parameter at its default.
std::string evalItemExample() {
  const ParamInfo* chosen = nullptr;
  const AlgorithmInfo* of = nullptr;
  for (const AlgorithmInfo& a : algorithms())
    for (const ParamInfo& p : a.params)
      if (!chosen || (p.preset && !chosen->preset)) chosen = &p, of = &a;
  if (!chosen) return "";
  std::ostringstream text;
  text << " (e.g. " << of->id << ":" << chosen->name << "="
       << chosen->preset.value_or(chosen->defaultValue) << ")";
  return text.str();
}

// The registry's point limits, one sentence each.
std::string pointLimits() {
  std::string text;
  for (const AlgorithmInfo& a : algorithms()) {
    if (a.pointLimit.points == 0) continue;
    text += a.id + " takes at most\n" + std::to_string(a.pointLimit.points) +
            " points here; eval without --algorithms skips it on larger cases, with a note.\n";
  }
  return text;
}

}  // namespace

void printHelp(std::ostream& out) {
  out << "Usage:\n"
         "  recurve reconstruct [--algorithm ID] [--delta D] [--PARAM VALUE ...]\n"
         "                      [--format edges|polylines|json|svg] [--stages]\n"
         "                      [--legend [--truth FILE.gt]] INPUT|-\n"
         "                          ID defaults to "
      << Options().algorithm
      << ", which needs no parameters; --stages\n"
         "                          (with --format json) adds the algorithm's named stages;\n"
         "                          svg is in the points' own coordinates, and --legend draws\n"
         "                          the algorithm, its parameters and, with --truth, the score\n"
         "  recurve algorithms      list algorithms: id, name, description and whether a live\n"
         "                          session updates in place (incremental) or recomputes "
         "(global),\n"
         "                          each followed by its parameters (one per line, after a tab)\n"
         "  recurve algorithms --format json\n"
         "                          every descriptor whole, its About texts included\n"
         "  recurve bench [--sizes N,N,...] [--algorithms a,b,...] [--repeats R]\n"
         "                [--shape curve|curve-outliers|collinear|grid]\n"
         "                          time reconstruct() and the Delaunay triangulation alone on\n"
         "                          points along a closed curve; one JSON object per line\n"
         "  recurve bench-edits [--sizes N,N,...] [--algorithms a,b,...] [--edits E]\n"
         "                      [--repeats R]\n"
         "                          time Session edits on the same points: median, 99th\n"
         "                          percentile and max ms per move, single-point insert and\n"
         "                          remove (each with its changes()), against reconstruct()\n"
         "                          from scratch; one JSON object per line\n"
         "  recurve dataset OUTDIR [--seed S] [--force]\n"
         "                          write the ground-truth benchmark: NAME.xy, NAME.gt (`i j`\n"
         "                          per line, 0-based) and index.json (class, noise, sampling);\n"
         "                          an OUTDIR that is not empty needs --force to be written over;\n"
         "                          a run into the same OUTDIR at the same time fails, not mixes\n"
         "  recurve eval DATASET_DIR [--algorithms a,b,...] [--format markdown|csv|json]\n"
         "                          run every algorithm on every case of a dataset; per\n"
         "                          algorithm and feature class: percent exact, percent with\n"
         "                          the truth's topology (pieces and cycles), mean F1,\n"
         "                          Hausdorff and RMS distance (fraction of the bounding-box\n"
         "                          diagonal) and time. An algorithm may carry parameters,\n"
         "                          ID:NAME=VALUE[:NAME=VALUE...]"
      << evalItemExample()
      << ",\n"
         "                          reported as `ID (NAME=VALUE; ...)`; without, defaults\n"
         "  recurve eval --truth FILE.gt [--algorithm A] [--format ...] POINTS.xy\n"
         "                          the same metrics for one point set\n"
         "  recurve --help\n\n"
         "INPUT is text, one point per line: `x y`, separated by whitespace or a comma.\n"
         "Blank lines and lines starting with '#' are skipped. '-' reads standard input.\n"
         "A line may hold 4096 bytes, an input 256 MiB and 4,000,000 points; control bytes in\n"
         "a point line are refused. Numbers are decimal (no hexadecimal). The text is UTF-8,\n"
         "or UTF-16 with its byte order mark; LF, CRLF and CR end lines. "
      << pointLimits()
      << "INPUT may also be JSON, an object whose \"points\" is [[x, y], ...], as the app's\n"
         "Curves (JSON) export and case files hold them; its other fields are skipped.\n\n"
         "Formats:\n"
         "  edges      `i j` per line: 0-based indices of the points in input order, i<j, sorted\n"
         "             (default)\n"
         "  polylines  one chain per line: `closed|open i j k ...`\n"
         "  json       {\"edges\": [[i,j],...], \"polylines\": [...], \"stats\": {...}}; with\n"
         "             --stages also \"stages\": [{\"id\", \"caption\", \"edges\", \"circles\":\n"
         "             [[x,y,r],...], \"points\": [[x,y],...]}, ...], the last one's edges the "
         "result's\n"
         "  svg        the points and the curves as an SVG drawing\n\n"
         "Bad input is reported as `file:line: message` on standard error, exit code 2, and so\n"
         "is an option given twice. A failed write is `write error: ...`, exit code 1.\n\n"
         "Algorithms:\n";
  for (const auto& a : algorithms()) {
    out << "  " << std::left << std::setw(14) << a.id << a.description << "\n";
    for (const auto& p : a.params) {
      out << "    --" << std::setw(10) << p.name << p.description << " [" << p.min << ", " << p.max
          << "]";
      if (!p.optional) out << ", default " << p.defaultValue;
      out << "\n";
    }
  }
}

}  // namespace recurve::cli
