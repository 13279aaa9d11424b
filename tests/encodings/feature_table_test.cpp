// The README's table of what each encoding expresses says what the registry says: a row per
// construct of task_features.hpp, a column per registered encoding, "yes" exactly where the
// encoding's capabilities list the construct.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dartplan/encodings/registry.hpp"
#include "dartplan/ground/task_features.hpp"
#include "support/pddl_fixtures.hpp"

namespace dartplan::testing {
namespace {

// The cells of a Markdown table row, trimmed.
std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::stringstream in(row.substr(1));
  for (std::string cell; std::getline(in, cell, '|');) {
    const std::size_t first = cell.find_first_not_of(' ');
    const std::size_t last = cell.find_last_not_of(' ');
    out.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
  }
  return out;
}

TEST(FeatureTable, TheReadmeSaysWhatEachEncodingExpresses) {
  std::ifstream readme(source_dir() + "/README.md");
  ASSERT_TRUE(readme) << "README.md";
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(readme, line);) {
    if (line.rfind("| construct |", 0) == 0) header = cells(line);
    if (!header.empty() && line.rfind("| ", 0) == 0) rows.push_back(cells(line));
    if (!header.empty() && line.empty()) break;
  }
  ASSERT_FALSE(header.empty()) << "no table with a 'construct' column in README.md";
  for (const encodings::EncodingInfo& encoding : encodings::registered_encodings()) {
    const auto column = std::find(header.begin(), header.end(), encoding.name);
    ASSERT_NE(column, header.end()) << "README's feature table has no column for " << encoding.name;
    const std::size_t c = static_cast<std::size_t>(column - header.begin());
    for (const ground::TaskFeature feature : ground::all_task_features()) {
      const std::string name = ground::to_string(feature);
      const auto row = std::find_if(rows.begin(), rows.end(), [&](const auto& r) { return r.front().rfind(name, 0) == 0; });
      ASSERT_NE(row, rows.end()) << "README's feature table has no row for " << name;
      ASSERT_LT(c, row->size());
      EXPECT_EQ((*row)[c].rfind("yes", 0) == 0, encoding.supports(feature)) << encoding.name << ", " << name << ": " << (*row)[c];
    }
  }
}

}  // namespace
}  // namespace dartplan::testing
