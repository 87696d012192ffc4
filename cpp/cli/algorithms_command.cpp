// `recurve algorithms`: the registry, one algorithm per line, tab-separated (id, name,
// description, incremental or global), each followed by its parameters, one per line
// starting with a tab (the option, its label, its description, and its default or
// "off when absent", and its range). With `--format json`, every descriptor whole, as the
// wasm module lists it plus the About texts the wasm build leaves out: what
// .ci/algorithm-list.mjs writes to the page's generated algorithm list.
#include <iostream>
#include <sstream>
#include <string>

#include "arguments.hpp"
#include "commands.hpp"
#include "io/json.hpp"
#include "recurve/reconstruct.hpp"

namespace recurve::cli {

namespace {

void writeText() {
  for (const auto& a : algorithms()) {
    std::cout << a.id << "\t" << a.name << "\t" << a.description << "\t"
              << (a.incremental ? "incremental" : "global") << "\n";
    for (const ParamInfo& p : a.params) {
      std::cout << "\t--" << p.name << "\t" << p.label << "\t" << p.description << "\t";
      if (p.optional)
        std::cout << "off when absent";
      else
        std::cout << "default " << p.defaultValue;
      std::cout << ", " << p.min << " to " << p.max << "\n";
    }
  }
}

// The fields in the order the wasm module's algorithms() gives them, so that the two lists
// compare equal once the About texts are left out.
std::string descriptorsJson() {
  std::ostringstream out;
  out.precision(17);
  json::ArrayWriter list(out, json::ArrayWriter::Layout::onePerLine);
  for (const AlgorithmInfo& a : algorithms()) {
    json::ObjectWriter info(list.item());
    info.field("id", a.id).field("name", a.name).field("description", a.description);
    info.field("incremental", a.incremental);
    {
      json::ArrayWriter params(info.key("params"));
      for (const ParamInfo& p : a.params) {
        json::ObjectWriter param(params.item());
        param.field("name", p.name).field("label", p.label).field("description", p.description);
        param.field("defaultValue", p.defaultValue).field("min", p.min).field("max", p.max);
        param.field("optional", p.optional);
        if (p.preset) param.field("preset", *p.preset);
        param.close();
      }
      params.close();
    }
    json::ObjectWriter(info.key("cost"))
        .field("exponent", a.cost.exponent)
        .field("prior", a.cost.prior)
        .close();
    json::ObjectWriter(info.key("pointLimit"))
        .field("points", a.pointLimit.points)
        .field("instead", a.pointLimit.instead)
        .close();
    json::ObjectWriter(info.key("capabilities"))
        .field("dependsOnOrder", a.capabilities.dependsOnOrder)
        .field("closedCurvesOnly", a.capabilities.closedCurvesOnly)
        .field("simplifies", a.capabilities.simplifies)
        .close();
    json::ObjectWriter about(info.key("about"));
    about.field("summary", a.summary).field("source", a.source);
    {
      json::ArrayWriter params(about.key("params"));
      for (const ParamInfo& p : a.params)
        json::ObjectWriter(params.item())
            .field("name", p.name)
            .field("whenToChange", p.whenToChange)
            .close();
      params.close();
    }
    about.close();
    info.close();
  }
  list.close();
  out << "\n";
  return out.str();
}

}  // namespace

int runAlgorithms(int argc, char** argv) {
  std::string format = "text";
  const Command command{
      "algorithms", {{"--format", [&](const std::string& v) { format = v; }}}, nullptr, {}};
  if (!parseArguments(command, argc, argv)) {
    printHelp(std::cout);
    return 0;
  }
  if (format == "json")
    emit(descriptorsJson());
  else if (format == "text")
    writeText();
  else
    throw UsageError("unknown algorithms format '" + format + "' (text or json)");
  return 0;
}

}  // namespace recurve::cli
