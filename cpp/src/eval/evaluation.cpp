#include "recurve/evaluation.hpp"

#include <algorithm>
#include <map>
#include <tuple>

#include "algorithms/algorithm.hpp"
#include "recurve/reconstruct.hpp"

namespace recurve {

std::vector<CaseEvaluation> evaluateDataset(
    const std::vector<DatasetCase>& cases, const std::vector<EvaluationRun>& runs,
    const std::function<void(const CaseEvaluation&)>& progress) {
  // Unknown ids and bad parameters fail here, not as a failure on every case.
  for (const EvaluationRun& run : runs) checkedAlgorithm(run.options);
  std::vector<CaseEvaluation> out;
  out.reserve(cases.size() * runs.size());
  for (const EvaluationRun& run : runs) {
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const DatasetCase& c = cases[i];
      CaseEvaluation e;
      e.caseIndex = i;
      e.algorithm = run.label;
      std::vector<Edge> edges;
      try {
        const Result result = reconstruct(c.points, run.options);
        edges = result.edges;
        e.milliseconds = result.stats.milliseconds;
      } catch (const std::exception& failure) {  // CGAL failures derive from std::exception
        e.error = failure.what();
      }
      e.metrics = evaluateReconstruction(c.points, edges, c.truth, c.outliers);
      if (progress) progress(e);
      out.push_back(std::move(e));
    }
  }
  return out;
}

std::vector<CaseEvaluation> evaluateDataset(
    const std::vector<DatasetCase>& cases, const std::vector<std::string>& algorithmIds,
    const std::function<void(const CaseEvaluation&)>& progress) {
  std::vector<EvaluationRun> runs;
  for (const std::string& id : algorithmIds) {
    EvaluationRun run;
    run.label = id;
    run.options.algorithm = id;
    runs.push_back(std::move(run));
  }
  return evaluateDataset(cases, runs, progress);
}

namespace {

struct Accumulator {
  EvaluationSummary row;
  void add(const CaseEvaluation& e) {
    ++row.cases;
    row.exact += e.metrics.exact ? 1 : 0;
    row.topologyCorrect += e.metrics.topologyCorrect ? 1 : 0;
    row.failures += e.error.empty() ? 0 : 1;
    row.meanPrecision += e.metrics.precision;
    row.meanRecall += e.metrics.recall;
    row.meanF1 += e.metrics.f1;
    row.meanHausdorff += e.metrics.hausdorff;
    row.meanRms += e.metrics.rms;
    row.meanMilliseconds += e.milliseconds;
    row.outliers += e.metrics.truthOutliers;
    row.outliersLeftOut += e.metrics.outliersLeftOut;
    row.leftOut += e.metrics.leftOut;
  }
  EvaluationSummary finish() const {
    EvaluationSummary r = row;
    const double n = static_cast<double>(std::max<std::size_t>(r.cases, 1));
    r.exactPercent = 100.0 * static_cast<double>(r.exact) / n;
    r.topologyPercent = 100.0 * static_cast<double>(r.topologyCorrect) / n;
    r.meanPrecision /= n;
    r.meanRecall /= n;
    r.meanF1 /= n;
    r.meanHausdorff /= n;
    r.meanRms /= n;
    r.meanMilliseconds /= n;
    if (r.outliers > 0)
      r.outlierRecall = static_cast<double>(r.outliersLeftOut) / static_cast<double>(r.outliers);
    if (r.leftOut > 0)
      r.outlierPrecision = static_cast<double>(r.outliersLeftOut) / static_cast<double>(r.leftOut);
    return r;
  }
};

}  // namespace

std::vector<EvaluationSummary> summariseEvaluation(const std::vector<DatasetCase>& cases,
                                                   const std::vector<CaseEvaluation>& results) {
  // Class display rank: datasetClasses() first, then others as they appear.
  std::map<std::string, std::size_t> rank;
  for (const std::string& name : datasetClasses()) rank.emplace(name, rank.size());
  for (const DatasetCase& c : cases) rank.emplace(c.featureClass, rank.size());

  std::vector<std::string> order;  // algorithms as evaluated
  std::map<std::string, std::map<std::tuple<std::size_t, double>, Accumulator>> groups;
  std::map<std::string, Accumulator> clean, noisy, stray;
  for (const CaseEvaluation& e : results) {
    if (std::find(order.begin(), order.end(), e.algorithm) == order.end())
      order.push_back(e.algorithm);
    const DatasetCase& c = cases.at(e.caseIndex);
    Accumulator& group = groups[e.algorithm][{rank.at(c.featureClass), c.noise}];
    group.row.algorithm = e.algorithm;
    group.row.featureClass = c.featureClass;
    group.row.noise = c.noise;
    group.add(e);
    // Cases with stray points have a total of their own, so the clean and noisy totals
    // stay comparable with datasets that have none.
    Accumulator& total = !c.outliers.empty() ? stray[e.algorithm]
                         : c.noise > 0       ? noisy[e.algorithm]
                                             : clean[e.algorithm];
    total.row.algorithm = e.algorithm;
    total.row.featureClass = !c.outliers.empty() ? kAllWithOutliers
                             : c.noise > 0       ? kAllNoisy
                                                 : kAllClean;
    total.add(e);
  }
  std::vector<EvaluationSummary> out;
  for (const std::string& id : order) {
    for (const auto& entry : groups[id]) out.push_back(entry.second.finish());
    if (clean.count(id)) out.push_back(clean[id].finish());
    if (noisy.count(id)) out.push_back(noisy[id].finish());
    if (stray.count(id)) out.push_back(stray[id].finish());
  }
  return out;
}

}  // namespace recurve
