// The normaliser's disjunctive normal form means what the condition meant: on random
// conditions with quantifiers, implications, negations and equalities, every assignment of
// truth values to the ground atoms gives both the same truth.

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <string>

#include "dartplan/ground/normalizer.hpp"
#include "support/pddl_fixtures.hpp"

namespace dartplan::testing {
namespace {

using ground::NormalLiteral;

const char* kDomainHead = R"((define (domain random)
  (:requirements :typing :adl :equality)
  (:types thing)
  (:constants a b - thing)
  (:predicates (p ?x - thing) (q ?x - thing ?y - thing) (r))
  (:action act :parameters (?z - thing) :precondition )";

// Random condition text over the parameter ?z, the constants and quantified variables in scope.
std::string random_condition(std::mt19937& rng, int depth, std::vector<std::string>& scope) {
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  auto term = [&] {
    std::vector<std::string> terms = scope;
    terms.push_back("a");
    terms.push_back("b");
    return terms[static_cast<std::size_t>(pick(static_cast<int>(terms.size())))];
  };
  const int kind = depth == 0 ? pick(4) : pick(10);
  switch (kind) {
    case 0: return "(p " + term() + ")";
    case 1: return "(q " + term() + " " + term() + ")";
    case 2: return "(r)";
    case 3: return "(= " + term() + " " + term() + ")";
    case 4: return "(not " + random_condition(rng, depth - 1, scope) + ")";
    case 5: return "(and " + random_condition(rng, depth - 1, scope) + " " + random_condition(rng, depth - 1, scope) + ")";
    case 6: return "(or " + random_condition(rng, depth - 1, scope) + " " + random_condition(rng, depth - 1, scope) + ")";
    case 7: return "(imply " + random_condition(rng, depth - 1, scope) + " " + random_condition(rng, depth - 1, scope) + ")";
    default: {
      const std::string var = "?v" + std::to_string(scope.size());
      scope.push_back(var);
      const std::string body = random_condition(rng, depth - 1, scope);
      scope.pop_back();
      return std::string(kind == 8 ? "(exists (" : "(forall (") + var + " - thing) " + body + ")";
    }
  }
}

// The truth of a condition as parsed, under a binding of its variables and a set of true atoms.
bool holds(const pddl::Condition& c, std::vector<std::uint32_t>& binding, const std::set<std::string>& true_atoms,
           const pddl::Domain& domain, const pddl::Problem& problem) {
  using K = pddl::Condition::Kind;
  auto value = [&](const pddl::Term& t) { return t.is_variable() ? binding[t.id] : t.id; };
  switch (c.kind) {
    case K::kAnd:
      for (const auto& child : c.children) {
        if (!holds(child, binding, true_atoms, domain, problem)) return false;
      }
      return true;
    case K::kOr:
      for (const auto& child : c.children) {
        if (holds(child, binding, true_atoms, domain, problem)) return true;
      }
      return false;
    case K::kNot: return !holds(c.children[0], binding, true_atoms, domain, problem);
    case K::kImply:
      return !holds(c.children[0], binding, true_atoms, domain, problem) ||
             holds(c.children[1], binding, true_atoms, domain, problem);
    case K::kExists:
    case K::kForall: {
      const bool exists = c.kind == K::kExists;
      const std::size_t v = c.variables.front().index();
      for (std::uint32_t o = 0; o < problem.objects.size(); ++o) {
        binding[v] = o;
        if (holds(c.children[0], binding, true_atoms, domain, problem) == exists) return exists;
      }
      return !exists;
    }
    case K::kAtom: {
      std::string key = domain.predicates[c.atom.predicate.index()].name;
      for (const pddl::Term& t : c.atom.args) key += " " + problem.objects[value(t)].name;
      return true_atoms.count(key) != 0U;
    }
    case K::kEquals: return value(c.terms[0]) == value(c.terms[1]);
    default: ADD_FAILURE() << "unexpected condition kind"; return false;
  }
}

bool holds(const std::vector<ground::NormalConjunction>& dnf, const std::vector<std::uint32_t>& binding,
           const std::set<std::string>& true_atoms, const pddl::Domain& domain, const pddl::Problem& problem) {
  auto value = [&](const pddl::Term& t) { return t.is_variable() ? binding[t.id] : t.id; };
  auto truth = [&](const NormalLiteral& l) {
    if (l.kind == NormalLiteral::Kind::kEquals) return (value(l.lhs) == value(l.rhs)) == l.positive;
    std::string key = domain.predicates[l.atom.predicate.index()].name;
    for (const pddl::Term& t : l.atom.args) key += " " + problem.objects[value(t)].name;
    return (true_atoms.count(key) != 0U) == l.positive;
  };
  for (const ground::NormalConjunction& conjunction : dnf) {
    bool all = true;
    for (const NormalLiteral& l : conjunction) {
      // A guarded literal is required only where its whole guard holds.
      const bool required = std::all_of(l.guard.begin(), l.guard.end(), truth);
      all = all && (!required || truth(l));
    }
    if (all) return true;
  }
  return false;
}

TEST(Normalizer, DisjunctiveNormalFormIsEquivalentOnRandomConditions) {
  std::mt19937 rng(20261213);
  const std::vector<std::string> atoms{"p a", "p b", "q a a", "q a b", "q b a", "q b b", "r"};
  int checked = 0;
  for (int round = 0; round < 300; ++round) {
    std::vector<std::string> scope{"?z"};
    const std::string condition = random_condition(rng, 4, scope);
    const pddl::Domain domain = pddl::parse_domain_text(std::string(kDomainHead) + condition + " :effect (r)))");
    const pddl::Problem problem =
        pddl::parse_problem_text(domain, "(define (problem x) (:domain random) (:init) (:goal (r)))");
    std::vector<ground::NormalAction> variants;
    try {
      variants = ground::Normalizer(domain, problem).normalize_action(0);
    } catch (const pddl::UnsupportedFeature&) {
      continue;  // too many alternatives: rejected by name, which another test checks
    }
    std::vector<ground::NormalConjunction> dnf;
    for (const ground::NormalAction& v : variants) dnf.push_back(v.condition);
    for (std::uint32_t z = 0; z < 2; ++z) {
      for (unsigned mask = 0; mask < (1U << atoms.size()); ++mask) {
        std::set<std::string> true_atoms;
        for (std::size_t i = 0; i < atoms.size(); ++i) {
          if ((mask >> i & 1U) != 0U) true_atoms.insert(atoms[i]);
        }
        std::vector<std::uint32_t> binding(domain.actions[0].variables.size(), z);
        const bool expected = holds(domain.actions[0].condition, binding, true_atoms, domain, problem);
        binding.assign(domain.actions[0].variables.size(), z);
        ASSERT_EQ(holds(dnf, binding, true_atoms, domain, problem), expected)
            << condition << " with ?z = " << problem.objects[z].name << ", atoms mask " << mask;
      }
    }
    ++checked;
  }
  EXPECT_GT(checked, 250);
}

TEST(Normalizer, SplitsAnEffectUnderAForallIntoOneGroupPerObject) {
  const pddl::Domain domain = pddl::parse_domain_text(std::string(kDomainHead) +
                                                      "(r) :effect (forall (?x - thing) (when (p ?x) (q ?x ?z)))))");
  const pddl::Problem problem = pddl::parse_problem_text(domain, "(define (problem x) (:domain random) (:init) (:goal (r)))");
  const auto variants = ground::Normalizer(domain, problem).normalize_action(0);
  ASSERT_EQ(variants.size(), 1U);
  ASSERT_EQ(variants[0].effects.size(), 3U);  // unconditional (empty), then one per object
  EXPECT_TRUE(variants[0].effects[0].effects.empty());
  for (std::size_t g = 1; g < 3; ++g) {
    ASSERT_EQ(variants[0].effects[g].condition.size(), 1U);
    EXPECT_EQ(variants[0].effects[g].condition[0].atom.args[0].id, g - 1);  // a, then b
    EXPECT_FALSE(variants[0].effects[g].condition[0].atom.args[0].is_variable());
  }
}

}  // namespace
}  // namespace dartplan::testing
