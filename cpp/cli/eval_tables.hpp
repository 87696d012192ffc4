// The tables `recurve eval` writes, in markdown, csv or json.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "recurve/dataset.hpp"
#include "recurve/evaluation.hpp"

namespace recurve::cli {

// A dataset's results: per algorithm, feature class and noise level (summariseEvaluation);
// in json that summary and then every case's record.
void writeDatasetEvaluation(std::ostream& out, const std::vector<DatasetCase>& cases,
                            const std::vector<CaseEvaluation>& results, const std::string& format);

// One point set's results (`eval --truth`): a row per algorithm, in json each run's case
// record.
void writeCaseEvaluation(std::ostream& out, const std::vector<DatasetCase>& cases,
                         const std::vector<CaseEvaluation>& results, const std::string& format);

}  // namespace recurve::cli
