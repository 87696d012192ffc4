// Runs algorithms over ground-truth cases and summarises the metrics, for `recurve eval`,
// the regression tests and the app.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "recurve/dataset.hpp"
#include "recurve/metrics.hpp"
#include "recurve/types.hpp"

namespace recurve {

struct CaseEvaluation {
  std::size_t caseIndex = 0;  // into the evaluated cases
  std::string algorithm;
  Metrics metrics;
  double milliseconds = 0;  // reconstruct()'s own timing
  // Set when the algorithm threw on this case; the metrics are then those of an empty
  // reconstruction (F1 0, distances 1).
  std::string error;
};

// One configuration to evaluate: an algorithm with its parameters, reported under `label`
// (CaseEvaluation::algorithm, EvaluationSummary::algorithm), e.g. "cncur (delta=1.8)".
struct EvaluationRun {
  std::string label;
  Options options;
};

// Every run on every case, run by run, in order. Throws Error for an unknown algorithm id
// or a bad parameter (unknown name, out of range) before running anything; an algorithm
// failing on one case is recorded in that case's `error` and does not stop the run.
// `progress`, when set, is called after each case.
std::vector<CaseEvaluation> evaluateDataset(
    const std::vector<DatasetCase>& cases, const std::vector<EvaluationRun>& runs,
    const std::function<void(const CaseEvaluation&)>& progress = {});

// The same for algorithms by id with their default parameters, each labelled by its id.
std::vector<CaseEvaluation> evaluateDataset(
    const std::vector<DatasetCase>& cases, const std::vector<std::string>& algorithmIds,
    const std::function<void(const CaseEvaluation&)>& progress = {});

struct EvaluationSummary {
  std::string algorithm;
  // A feature class, or kAllClean / kAllNoisy for the totals over the cases without and
  // with noise.
  std::string featureClass;
  double noise = 0;  // rows of a class are split by noise level; 0 for the totals
  std::size_t cases = 0;
  std::size_t exact = 0;
  std::size_t failures = 0;  // cases on which the algorithm threw
  double exactPercent = 0;
  std::size_t topologyCorrect = 0;  // cases with the truth's pieces and cycles
  double topologyPercent = 0;
  double meanPrecision = 0;
  double meanRecall = 0;
  double meanF1 = 0;
  double meanHausdorff = 0;
  double meanRms = 0;
  double meanMilliseconds = 0;
  // Over every case of the row together: truth outliers, those left with no edge, and
  // points left with no edge; recall and precision as in Metrics (1 when undefined).
  std::size_t outliers = 0;
  std::size_t outliersLeftOut = 0;
  std::size_t leftOut = 0;
  double outlierRecall = 1;
  double outlierPrecision = 1;
};

inline constexpr const char* kAllClean = "all clean";
inline constexpr const char* kAllNoisy = "all noisy";
inline constexpr const char* kAllWithOutliers = "all with outliers";

// Per algorithm (in the order evaluated): one row per feature class and noise level (the
// classes of datasetClasses() first, in that order, then any others in order of first
// appearance; noise ascending), then the kAllClean and kAllNoisy totals when there are
// such cases.
std::vector<EvaluationSummary> summariseEvaluation(const std::vector<DatasetCase>& cases,
                                                   const std::vector<CaseEvaluation>& results);

}  // namespace recurve
