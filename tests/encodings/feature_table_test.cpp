// The README's table of what each part of the planner takes is `dartplan features`' output,
// which is made from the declarations of the registered encodings and the search.

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "dartplan/encodings/registry.hpp"
#include "dartplan/ground/grounder.hpp"
#include "dartplan/ground/simplifier.hpp"
#include "dartplan/pddl/parser.hpp"
#include "dartplan/ground/task_features.hpp"
#include "dartplan/solve/feature_table.hpp"
#include "support/pddl_fixtures.hpp"

namespace dartplan::testing {
namespace {

TEST(FeatureTable, TheReadmeShowsTheGeneratedTable) {
  std::ifstream readme(source_dir() + "/README.md");
  ASSERT_TRUE(readme) << "README.md";
  std::string table;
  for (std::string line; std::getline(readme, line);) {
    if (table.empty() && line.rfind("| construct |", 0) != 0) continue;
    if (line.empty()) break;
    table += line + "\n";
  }
  EXPECT_EQ(table, solve::feature_table_markdown()) << "regenerate README.md's table with `build/dartplan features`";
}

TEST(FeatureTable, HasAColumnPerEncodingAndSaysYesWhereItDeclaresTheConstruct) {
  const std::string table = solve::feature_table_markdown();
  const std::string header = table.substr(0, table.find('\n'));
  for (const encodings::EncodingInfo& encoding : encodings::registered_encodings()) {
    EXPECT_NE(header.find("| " + encoding.name + " |"), std::string::npos) << header;
  }
  for (const ground::TaskFeature feature : ground::all_task_features()) {
    const std::size_t row = table.find("\n| " + std::string(ground::to_string(feature)) + " |");
    ASSERT_NE(row, std::string::npos) << ground::to_string(feature);
    const std::string parts = solve::parts_taking(feature);
    for (const encodings::EncodingInfo& encoding : encodings::registered_encodings()) {
      EXPECT_EQ(parts.find(encoding.name) != std::string::npos, encoding.supports(feature)) << parts;
    }
  }
  EXPECT_EQ(solve::parts_taking(ground::TaskFeature::kConditionalOverAll), "none");
  EXPECT_EQ(solve::parts_taking(ground::TaskFeature::kRequiredConcurrency).find("search (partly)") != std::string::npos,
            true);
}

std::vector<ground::FeatureUse> uses(const std::string& mend_condition) {
  const pddl::Domain domain = pddl::parse_domain_text(R"((define (domain fuse) (:requirements :durative-actions)
  (:predicates (unused) (light) (mended))
  (:durative-action strike :parameters () :duration (= ?duration 5) :condition (and (at start (unused)) (at end (light)))
    :effect (and (at start (not (unused))) (at start (light)) (at end (not (light)))))
  (:durative-action mend :parameters () :duration (= ?duration 2) :condition )" + mend_condition + R"(
    :effect (at end (mended)))))");
  const pddl::Problem problem = pddl::parse_problem_text(domain, "(define (problem p) (:domain fuse) (:init (unused)) (:goal (mended)))");
  return ground::task_features(ground::simplify(ground::ground(domain, problem)));
}

TEST(FeatureTable, RequiredConcurrencyIsAnActionNeedingWhatOnlyHoldsWhileAnotherRuns) {
  // Striking needs its own light at its end: no concurrency. Mending needs it too: it must run
  // while the match burns, whether it reads the light at its start, its end or throughout.
  EXPECT_TRUE(uses("()").empty());
  for (const char* condition : {"(at start (light))", "(at end (light))", "(over all (light))"}) {
    const std::vector<ground::FeatureUse> found = uses(condition);
    ASSERT_EQ(found.size(), 1U) << condition;
    EXPECT_EQ(found.front().feature, ground::TaskFeature::kRequiredConcurrency);
    EXPECT_EQ(found.front().where.rfind("(mend)", 0), 0U) << found.front().where;
  }
}

}  // namespace
}  // namespace dartplan::testing
