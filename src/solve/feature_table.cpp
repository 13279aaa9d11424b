#include "dartplan/solve/feature_table.hpp"

#include <algorithm>
#include <vector>

#include "dartplan/encodings/registry.hpp"
#include "dartplan/ground/task_features.hpp"
#include "dartplan/solve/sequential_search.hpp"

namespace dartplan::solve {
namespace {

struct Column {
  std::string name;     // as parts_taking names it
  std::string heading;  // in the table
  std::vector<ground::FeatureSupport> features;

  const ground::FeatureSupport* find(ground::TaskFeature feature) const {
    const auto it = std::find_if(features.begin(), features.end(), [&](const ground::FeatureSupport& s) { return s.feature == feature; });
    return it == features.end() ? nullptr : &*it;
  }
};

// "yes", "yes (how)", "partly (how)" or "no".
std::string cell(const Column& column, ground::TaskFeature feature) {
  const ground::FeatureSupport* support = column.find(feature);
  if (support == nullptr) return "no";
  const std::string word = support->partly ? "partly" : "yes";
  return support->how.empty() ? word : word + " (" + support->how + ")";
}

std::string row(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const std::string& c : cells) out += " " + c + " |";
  return out + "\n";
}

const std::vector<Column>& columns() {
  static const std::vector<Column> kColumns = [] {
    std::vector<Column> all;
    for (const encodings::EncodingInfo& info : encodings::registered_encodings()) {
      all.push_back({info.name, info.name, info.capabilities.features});
    }
    all.push_back({"search", "search (first plans)", search_features()});
    return all;
  }();
  return kColumns;
}

}  // namespace

std::string parts_taking(ground::TaskFeature feature) {
  std::string out;
  for (const Column& c : columns()) {
    const ground::FeatureSupport* support = c.find(feature);
    if (support == nullptr) continue;
    out += (out.empty() ? "" : ", ") + c.name + (support->partly ? " (partly)" : "");
  }
  return out.empty() ? "none" : out;
}

std::string feature_table_markdown() {
  std::vector<std::string> header{"construct"};
  std::vector<std::string> rule{"---"};
  std::vector<std::string> compiled{ground::constructs_compiled_away()};
  for (const Column& c : columns()) {
    header.push_back(c.heading);
    rule.emplace_back("---");
    compiled.emplace_back("yes");
  }
  std::string out = row(header) + row(rule) + row(compiled);
  for (const ground::TaskFeature feature : ground::all_task_features()) {
    std::vector<std::string> cells{ground::to_string(feature)};
    for (const Column& c : columns()) cells.push_back(cell(c, feature));
    out += row(cells);
  }
  return out;
}

}  // namespace dartplan::solve
