// `recurve eval`: every chosen algorithm on every case of a dataset, or on one point set
// with its truth, scored against the truth.
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "eval_tables.hpp"
#include "recurve/dataset.hpp"
#include "recurve/evaluation.hpp"
#include "recurve/point_io.hpp"
#include "recurve/reconstruct.hpp"

namespace recurve::cli {

namespace {

// One item of `eval --algorithms`: `ID` or `ID:NAME=VALUE[:NAME=VALUE...]`, labelled
// `ID (NAME=VALUE; ...)` with the values as written. Malformed text is an Error naming
// the token (exit code 2, as for an unknown id or parameter, which the core reports).
EvaluationRun parseEvaluationRun(const std::string& spec) {
  std::vector<std::string> tokens;
  std::stringstream ss(spec);
  for (std::string token; std::getline(ss, token, ':');) tokens.push_back(token);
  if (!spec.empty() && spec.back() == ':') tokens.emplace_back();
  EvaluationRun run;
  run.options.algorithm = tokens.empty() ? "" : tokens[0];
  if (run.options.algorithm.empty())
    throw Error("algorithm spec '" + spec + "' has no algorithm id before ':'");
  std::string shown;
  for (std::size_t k = 1; k < tokens.size(); ++k) {
    const std::string& token = tokens[k];
    const auto eq = token.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == token.size())
      throw Error("bad parameter '" + token + "' in algorithm spec '" + spec +
                  "': expected NAME=VALUE");
    const std::string name = token.substr(0, eq), text = token.substr(eq + 1);
    double value = 0;
    if (!toNumber(text, value))
      throw Error("bad parameter '" + token + "' in algorithm spec '" + spec + "': '" + text +
                  "' is not a number");
    if (!run.options.params.emplace(name, value).second)
      throw Error("parameter '" + name + "' given twice in algorithm spec '" + spec + "'");
    shown += (shown.empty() ? "" : "; ") + name + "=" + text;
  }
  run.label = run.options.algorithm + (shown.empty() ? "" : " (" + shown + ")");
  return run;
}

// A dataset folder's cases, or, with a truth file, the one case of `input` and its truth.
std::vector<DatasetCase> loadCases(const std::string& input, const std::string& truthFile) {
  if (truthFile.empty()) return loadDataset(input);
  DatasetCase c;
  c.name = std::filesystem::path(input).stem().string();
  c.points = loadPoints(input).points;
  c.truth = loadEdges(truthFile);
  c.outliers = truthOutliers(c.points, c.truth);
  return {std::move(c)};
}

// The cases each run is scored on, by index into `cases`. Asked for by name (`chosen`),
// an algorithm over its point limit (pointLimitOf) stops the command, naming the case by
// `where`; in the default list (every algorithm) it is left out of those cases only, with
// a note, and scored on the rest.
std::vector<std::vector<std::size_t>> casesPerRun(
    const std::vector<EvaluationRun>& runs, const std::vector<DatasetCase>& cases, bool chosen,
    const std::function<std::string(const DatasetCase&)>& where) {
  std::vector<std::vector<std::size_t>> caseSets(runs.size());
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const std::size_t limit = pointLimitOf(runs[r].options.algorithm);
    std::vector<std::string> skipped;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const DatasetCase& c = cases[i];
      if (chosen || limit == 0 || c.points.size() <= limit)
        caseSets[r].push_back(i);
      else
        skipped.push_back(c.name + " (" + std::to_string(c.points.size()) + " points)");
      if (chosen) checkPointLimit(runs[r].options.algorithm, c.points.size(), where(c));
    }
    if (!skipped.empty()) {
      std::cerr << "note: " << runs[r].label << " skipped on " << skipped.size() << " of "
                << cases.size() << " cases, over the " << limit
                << " points it takes on the command line:";
      for (const std::string& name : skipped) std::cerr << " " << name;
      std::cerr << "\n";
    }
  }
  return caseSets;
}

// Every run on its cases (casesPerRun), run by run, with each result's caseIndex into
// `cases`; a run failing on a case is warned about as it happens.
std::vector<CaseEvaluation> evaluateRuns(const std::vector<EvaluationRun>& runs,
                                         const std::vector<DatasetCase>& cases,
                                         const std::vector<std::vector<std::size_t>>& caseSets) {
  // With no cases this only checks every run's id and parameters, so that a bad one
  // stops the command before any algorithm runs.
  evaluateDataset({}, runs);
  std::vector<CaseEvaluation> results;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    std::vector<DatasetCase> subset;
    const bool all = caseSets[r].size() == cases.size();
    if (!all)
      for (const std::size_t i : caseSets[r]) subset.push_back(cases[i]);
    const std::vector<DatasetCase>& these = all ? cases : subset;
    auto part = evaluateDataset(these, {runs[r]}, [&](const CaseEvaluation& e) {
      if (!e.error.empty()) {
        std::cerr << "warning: " << e.algorithm << " failed on " << these[e.caseIndex].name << ": "
                  << e.error << "\n";
      }
    });
    for (CaseEvaluation& e : part) {
      e.caseIndex = caseSets[r][e.caseIndex];
      results.push_back(std::move(e));
    }
  }
  return results;
}

}  // namespace

int runEval(int argc, char** argv) {
  std::string format = "markdown", truthFile, input;
  std::vector<std::string> ids;
  for (const auto& a : algorithms()) ids.push_back(a.id);
  std::string idsOption;  // --algorithm and --algorithms are one option under two names
  auto setIds = [&](const std::string& option) {
    return [&ids, &idsOption, option](const std::string& v) {
      if (!idsOption.empty())
        throw Error("eval options " + idsOption + " and " + option + " both given; give one");
      idsOption = option;
      ids = splitList(v);
      if (ids.empty()) throw UsageError(option + " needs at least one algorithm id");
    };
  };
  Command command{"eval",
                  {{"--algorithms", setIds("--algorithms")},
                   {"--algorithm", setIds("--algorithm")},
                   {"--format",
                    [&](const std::string& v) {
                      if (v != "markdown" && v != "csv" && v != "json")
                        throw UsageError("unknown eval format '" + v + "'");
                      format = v;
                    }},
                   {"--truth", [&](const std::string& v) { truthFile = v; }}},
                  nullptr,
                  {&input}};
  if (!parseArguments(command, argc, argv)) {
    printHelp(std::cout);
    return 0;
  }
  if (input.empty())
    throw UsageError(truthFile.empty() ? "missing DATASET_DIR" : "missing POINTS.xy");
  std::vector<EvaluationRun> runs;
  for (const std::string& spec : ids) runs.push_back(parseEvaluationRun(spec));

  std::vector<DatasetCase> cases;
  try {
    cases = loadCases(input, truthFile);
  } catch (const FileError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  const auto caseSets = casesPerRun(runs, cases, !idsOption.empty(), [&](const DatasetCase& c) {
    return truthFile.empty() ? input + ": case " + c.name : input;
  });
  std::vector<CaseEvaluation> results;
  try {
    results = evaluateRuns(runs, cases, caseSets);
  } catch (const InputError& e) {  // bad points or truth: name the file
    std::cerr << (truthFile.empty() ? input : input + " / " + truthFile) << ": " << e.what()
              << "\n";
    return 2;
  }

  std::ostringstream out;
  if (truthFile.empty())
    writeDatasetEvaluation(out, cases, results, format);
  else
    writeCaseEvaluation(out, cases, results, format);
  emit(out.str());
  return 0;
}

}  // namespace recurve::cli
