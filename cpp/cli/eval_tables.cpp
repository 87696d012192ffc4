// Each table is a list of columns, each naming its csv header, its JSON field and its
// markdown header and cell, so a metric is described once for all three formats.
#include "eval_tables.hpp"

#include <array>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <variant>

#include "io/json.hpp"

namespace recurve::cli {

namespace {

// A message, such as why a run failed: quoted in csv, where it may hold commas, and left
// out of the JSON when empty (nothing went wrong).
struct Message {
  std::string text;
};

// One cell as csv and JSON write it: text as it is, a number through the stream (csv and
// JSON at 10 significant digits), a flag as 1/0 in csv and true/false in JSON.
using Cell = std::variant<std::string, Message, bool, std::size_t, double>;

enum class Align { left, right };

template <class Row>
struct Column {
  std::string_view csv;       // the csv header; empty when not in the csv
  std::string_view json;      // the JSON field; empty when not in the JSON
  Cell (*value)(const Row&);  // what csv and JSON write
  // The markdown column: its header (empty when not in that table) and alignment, and the
  // cell: `text` when set, else the value, a number with `digits` decimals, a flag yes/no.
  std::string_view markdown = {};
  Align align = Align::left;
  int digits = 0;
  std::string (*text)(const Row&) = nullptr;
};

std::string fixed(double v, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << v;
  return out.str();
}

// A share as a percentage, or a dash when undefined (`of` is 0: no outliers, or no point
// left without an edge).
std::string percent(std::size_t of, double share) {
  return of == 0 ? std::string("–") : fixed(100 * share, 1);
}

// `value (truth)`, for a count beside the truth's.
std::string withTruth(std::size_t value, std::size_t truth) {
  return std::to_string(value) + " (" + std::to_string(truth) + ")";
}

bool isTotal(const EvaluationSummary& r) {
  return r.featureClass == kAllClean || r.featureClass == kAllNoisy ||
         r.featureClass == kAllWithOutliers;
}

std::string noiseLabel(double noise) {
  std::ostringstream out;
  out << noise;
  return out.str();
}

using Summary = EvaluationSummary;

constexpr Column<Summary> kSummaryColumns[] = {
    {"algorithm", "algorithm", [](const Summary& r) -> Cell { return r.algorithm; }, "algorithm"},
    {"class", "class", [](const Summary& r) -> Cell { return r.featureClass; }, "class",
     Align::left, 0,
     [](const Summary& r) { return isTotal(r) ? "**" + r.featureClass + "**" : r.featureClass; }},
    {"noise", "noise", [](const Summary& r) -> Cell { return r.noise; }, "noise", Align::right, 0,
     [](const Summary& r) { return isTotal(r) ? std::string() : noiseLabel(r.noise); }},
    {"cases", "cases", [](const Summary& r) -> Cell { return r.cases; }, "cases", Align::right},
    {"exact", "exact", [](const Summary& r) -> Cell { return r.exact; }},
    {"exact_percent", "exactPercent", [](const Summary& r) -> Cell { return r.exactPercent; },
     "exact %", Align::right, 1},
    {"topology", "topology", [](const Summary& r) -> Cell { return r.topologyCorrect; }},
    {"topology_percent", "topologyPercent",
     [](const Summary& r) -> Cell { return r.topologyPercent; }, "topology %", Align::right, 1},
    {"precision", "precision", [](const Summary& r) -> Cell { return r.meanPrecision; }},
    {"recall", "recall", [](const Summary& r) -> Cell { return r.meanRecall; }},
    {"f1", "f1", [](const Summary& r) -> Cell { return r.meanF1; }, "F1", Align::right, 3},
    {"hausdorff", "hausdorff", [](const Summary& r) -> Cell { return r.meanHausdorff; },
     "Hausdorff", Align::right, 4},
    {"rms", "rms", [](const Summary& r) -> Cell { return r.meanRms; }, "RMS", Align::right, 4},
    {"outliers", "outliers", [](const Summary& r) -> Cell { return r.outliers; }},
    {"outliers_left_out", "outliersLeftOut",
     [](const Summary& r) -> Cell { return r.outliersLeftOut; }},
    {"left_out", "leftOut", [](const Summary& r) -> Cell { return r.leftOut; }},
    {"outlier_recall", "outlierRecall", [](const Summary& r) -> Cell { return r.outlierRecall; },
     "outliers left out %", Align::right, 0,
     [](const Summary& r) { return percent(r.outliers, r.outlierRecall); }},
    {"outlier_precision", "outlierPrecision",
     [](const Summary& r) -> Cell { return r.outlierPrecision; }, "outlier precision %",
     Align::right, 0, [](const Summary& r) { return percent(r.leftOut, r.outlierPrecision); }},
    {"milliseconds", "milliseconds", [](const Summary& r) -> Cell { return r.meanMilliseconds; },
     "ms", Align::right, 2},
    {"failures", "failures", [](const Summary& r) -> Cell { return r.failures; }, "failed",
     Align::right},
};

// One algorithm's run on one case.
struct CaseRow {
  const DatasetCase& testCase;
  const CaseEvaluation& run;
  const Metrics& metrics() const { return run.metrics; }
};

// In the order of the csv and markdown tables; the JSON record, which also names the case,
// has an order of its own (kCaseRecord).
constexpr Column<CaseRow> kCaseColumns[] = {
    {"", "case", [](const CaseRow& r) -> Cell { return r.testCase.name; }},
    {"", "class", [](const CaseRow& r) -> Cell { return r.testCase.featureClass; }},
    {"", "shape", [](const CaseRow& r) -> Cell { return r.testCase.shape; }},
    {"", "sampling", [](const CaseRow& r) -> Cell { return r.testCase.sampling; }},
    {"", "noise", [](const CaseRow& r) -> Cell { return r.testCase.noise; }},
    {"algorithm", "algorithm", [](const CaseRow& r) -> Cell { return r.run.algorithm; },
     "algorithm"},
    {"exact", "exact", [](const CaseRow& r) -> Cell { return r.metrics().exact; }, "exact",
     Align::left, 0,
     [](const CaseRow& r) -> std::string {
       return r.run.error.empty() ? (r.metrics().exact ? "yes" : "no") : "failed";
     }},
    {"topology", "topologyCorrect",
     [](const CaseRow& r) -> Cell { return r.metrics().topologyCorrect; }, "topology"},
    {"precision", "precision", [](const CaseRow& r) -> Cell { return r.metrics().precision; },
     "precision", Align::right, 3},
    {"recall", "recall", [](const CaseRow& r) -> Cell { return r.metrics().recall; }, "recall",
     Align::right, 3},
    {"f1", "f1", [](const CaseRow& r) -> Cell { return r.metrics().f1; }, "F1", Align::right, 3},
    {"hausdorff", "hausdorff", [](const CaseRow& r) -> Cell { return r.metrics().hausdorff; },
     "Hausdorff", Align::right, 4},
    {"rms", "rms", [](const CaseRow& r) -> Cell { return r.metrics().rms; }, "RMS", Align::right,
     4},
    {"", "edges", [](const CaseRow& r) -> Cell { return r.metrics().edges; }},
    {"", "truthEdges", [](const CaseRow& r) -> Cell { return r.metrics().truthEdges; }},
    {"components", "components", [](const CaseRow& r) -> Cell { return r.metrics().components; },
     "pieces (truth)", Align::right, 0,
     [](const CaseRow& r) {
       return withTruth(r.metrics().components, r.metrics().truthComponents);
     }},
    {"truth_components", "truthComponents",
     [](const CaseRow& r) -> Cell { return r.metrics().truthComponents; }},
    {"cycles", "cycles", [](const CaseRow& r) -> Cell { return r.metrics().cycles; },
     "cycles (truth)", Align::right, 0,
     [](const CaseRow& r) { return withTruth(r.metrics().cycles, r.metrics().truthCycles); }},
    {"truth_cycles", "truthCycles",
     [](const CaseRow& r) -> Cell { return r.metrics().truthCycles; }},
    {"curves", "curves", [](const CaseRow& r) -> Cell { return r.metrics().curves; },
     "curves (truth)", Align::right, 0,
     [](const CaseRow& r) { return withTruth(r.metrics().curves, r.metrics().truthCurves); }},
    {"truth_curves", "truthCurves",
     [](const CaseRow& r) -> Cell { return r.metrics().truthCurves; }},
    {"open_ends", "openEnds", [](const CaseRow& r) -> Cell { return r.metrics().openEnds; },
     "open ends (truth)", Align::right, 0,
     [](const CaseRow& r) { return withTruth(r.metrics().openEnds, r.metrics().truthOpenEnds); }},
    {"truth_open_ends", "truthOpenEnds",
     [](const CaseRow& r) -> Cell { return r.metrics().truthOpenEnds; }},
    {"manifold", "manifold", [](const CaseRow& r) -> Cell { return r.metrics().manifold; },
     "manifold"},
    {"milliseconds", "milliseconds", [](const CaseRow& r) -> Cell { return r.run.milliseconds; },
     "ms", Align::right, 2},
    {"error", "error", [](const CaseRow& r) -> Cell { return Message{r.run.error}; }},
};

// The index of the column with JSON field `name`; a name with no column fails to compile.
template <class Row, std::size_t N>
constexpr std::size_t jsonColumn(const Column<Row> (&columns)[N], std::string_view name) {
  for (std::size_t i = 0; i < N; ++i)
    if (columns[i].json == name) return i;
  throw std::logic_error("no column has this JSON field");
}

// The fields of `columns` named by `names`, by index, in that order.
template <class Row, std::size_t N, std::size_t M>
constexpr std::array<std::size_t, M> jsonOrder(const Column<Row> (&columns)[N],
                                               const std::string_view (&names)[M]) {
  std::array<std::size_t, M> order{};
  for (std::size_t i = 0; i < M; ++i) order[i] = jsonColumn(columns, names[i]);
  return order;
}

// The case record's fields, in the order its JSON has always had them.
constexpr std::string_view kCaseRecordFields[] = {"case",         "class",       "shape",
                                                  "sampling",     "noise",       "algorithm",
                                                  "exact",        "precision",   "recall",
                                                  "f1",           "hausdorff",   "rms",
                                                  "edges",        "truthEdges",  "curves",
                                                  "truthCurves",  "openEnds",    "truthOpenEnds",
                                                  "manifold",     "components",  "truthComponents",
                                                  "cycles",       "truthCycles", "topologyCorrect",
                                                  "milliseconds", "error"};
constexpr auto kCaseRecord = jsonOrder(kCaseColumns, kCaseRecordFields);

// ---- the three formats, for any table ---------------------------------------------------

template <class Row, std::size_t N>
void writeMarkdown(std::ostream& out, const Column<Row> (&columns)[N],
                   const std::vector<Row>& rows) {
  std::string header = "|", rule = "|";
  for (const Column<Row>& column : columns) {
    if (column.markdown.empty()) continue;
    header += " " + std::string(column.markdown) + " |";
    rule += column.align == Align::right ? "---:|" : "---|";
  }
  out << header << "\n" << rule << "\n";
  for (const Row& row : rows) {
    out << "|";
    for (const Column<Row>& column : columns) {
      if (column.markdown.empty()) continue;
      out << " ";
      if (column.text) {
        out << column.text(row);
      } else {
        std::visit(
            [&](const auto& v) {
              using T = std::decay_t<decltype(v)>;
              if constexpr (std::is_same_v<T, Message>)
                out << v.text;
              else if constexpr (std::is_same_v<T, bool>)
                out << (v ? "yes" : "no");
              else if constexpr (std::is_same_v<T, double>)
                out << fixed(v, column.digits);
              else
                out << v;
            },
            column.value(row));
      }
      out << " |";
    }
    out << "\n";
  }
}

template <class Row, std::size_t N>
void writeCsv(std::ostream& out, const Column<Row> (&columns)[N], const std::vector<Row>& rows) {
  const char* separator = "";
  for (const Column<Row>& column : columns) {
    if (column.csv.empty()) continue;
    out << separator << column.csv;
    separator = ",";
  }
  out << "\n" << std::setprecision(10);
  for (const Row& row : rows) {
    separator = "";
    for (const Column<Row>& column : columns) {
      if (column.csv.empty()) continue;
      out << separator;
      separator = ",";
      std::visit(
          [&](const auto& v) {
            if constexpr (std::is_same_v<std::decay_t<decltype(v)>, Message>)
              out << json::quote(v.text);
            else
              out << v;  // a flag as 1/0
          },
          column.value(row));
    }
    out << "\n";
  }
}

template <class Row>
void writeJsonField(json::ObjectWriter& record, const Column<Row>& column, const Row& row) {
  std::visit(
      [&](const auto& v) {
        if constexpr (std::is_same_v<std::decay_t<decltype(v)>, Message>) {
          if (!v.text.empty()) record.field(column.json, v.text);
        } else {
          record.field(column.json, v);
        }
      },
      column.value(row));
}

void writeSummaryRecord(std::ostream& out, const EvaluationSummary& row) {
  json::ObjectWriter record(out);
  for (const auto& column : kSummaryColumns) writeJsonField(record, column, row);
  record.close();
}

void writeCaseRecord(std::ostream& out, const CaseRow& row) {
  json::ObjectWriter record(out);
  for (const std::size_t i : kCaseRecord) writeJsonField(record, kCaseColumns[i], row);
  record.close();
}

std::vector<CaseRow> caseRows(const std::vector<DatasetCase>& cases,
                              const std::vector<CaseEvaluation>& results) {
  std::vector<CaseRow> rows;
  for (const CaseEvaluation& e : results) rows.push_back({cases[e.caseIndex], e});
  return rows;
}

// `"cases":[...]`, a record per line, inside `object`.
void writeCaseRecords(json::ObjectWriter& object, const std::vector<CaseRow>& rows) {
  json::ArrayWriter records(object.key("cases"), json::ArrayWriter::Layout::onePerLine);
  for (const CaseRow& row : rows) writeCaseRecord(records.item(), row);
  records.close();
}

}  // namespace

void writeDatasetEvaluation(std::ostream& out, const std::vector<DatasetCase>& cases,
                            const std::vector<CaseEvaluation>& results, const std::string& format) {
  const std::vector<EvaluationSummary> summary = summariseEvaluation(cases, results);
  if (format == "markdown") {
    writeMarkdown(out, kSummaryColumns, summary);
  } else if (format == "csv") {
    writeCsv(out, kSummaryColumns, summary);
  } else {
    out << std::setprecision(10);
    json::ObjectWriter object(out);
    json::ArrayWriter records(object.key("summary"), json::ArrayWriter::Layout::onePerLine);
    for (const EvaluationSummary& row : summary) writeSummaryRecord(records.item(), row);
    records.close();
    writeCaseRecords(object, caseRows(cases, results));
    object.close();
    out << "\n";
  }
}

void writeCaseEvaluation(std::ostream& out, const std::vector<DatasetCase>& cases,
                         const std::vector<CaseEvaluation>& results, const std::string& format) {
  const std::vector<CaseRow> rows = caseRows(cases, results);
  if (format == "markdown") {
    writeMarkdown(out, kCaseColumns, rows);
  } else if (format == "csv") {
    writeCsv(out, kCaseColumns, rows);
  } else {
    out << std::setprecision(10);
    json::ObjectWriter object(out);
    writeCaseRecords(object, rows);
    object.close();
    out << "\n";
  }
}

}  // namespace recurve::cli
