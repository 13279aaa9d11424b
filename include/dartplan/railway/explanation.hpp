#pragma once

// The facts an unsolvable answer's projection lacks, in a dispatcher's words: the proof stays
// domain-independent (solve/proofs), the words are the railway domain's.

#include <string>
#include <utility>
#include <vector>

namespace dartplan::railway {

// A fact by its predicate and arguments: ("track-gauge", {"p5", "p2", "broad"}).
using FactNames = std::pair<std::string, std::vector<std::string>>;

// "p57–p60 and p60–p59 are not broad gauge; t1 is blocked at p60; t1's engine is damaged at
// p60": what the missing facts say is wrong, grouped by kind; facts of predicates the railway
// domain does not know are named as "(fact) does not hold".
std::string describe_missing_facts(const std::vector<FactNames>& facts);

}  // namespace dartplan::railway
