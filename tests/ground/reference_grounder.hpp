#pragma once

// A brute-force grounder for tests: it enumerates every typed parameter tuple of every variant
// and runs the relaxed fixpoint by sweeping all tuples layer by layer, with the semantics stated
// in src/ground/reachability.hpp, written independently of it (it shares only the parser and
// the normaliser). Usable on small tasks only.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "dartplan/ground/normalizer.hpp"
#include "dartplan/pddl/domain.hpp"
#include "dartplan/pddl/problem.hpp"
#include "dartplan/core/rational.hpp"

namespace dartplan::testing {

struct ReferenceGrounding {
  struct Layers {
    std::uint32_t start = 0;
    std::uint32_t end = 0;  // == start for an instantaneous action
  };
  std::map<std::string, Layers> actions;        // "(drive t1 a b)": earliest layers over its variants
  std::map<std::string, std::uint32_t> atoms;   // every atom the relaxation reaches, with its layer
  std::set<std::string> supported_atoms;        // initial, timed, or added by a kept action
};

class ReferenceGrounder {
 public:
  ReferenceGrounder(const pddl::Domain& domain, const pddl::Problem& problem);
  ReferenceGrounding run();

 private:
  enum class Truth { kTrue, kFalse, kUnknown };
  struct Value {
    enum class Kind { kValue, kUndefined, kChanging } kind = Kind::kValue;
    Rational value;
  };
  struct Part {  // effects of one group at one time point
    bool start = true;
    std::set<std::string> required;  // changing atoms the group's condition needs
    std::vector<std::string> adds;
    bool has_effects = false;
    bool fired = false;
  };
  struct Candidate {
    std::string name;
    bool durative = false;
    bool can_end = true;
    std::set<std::string> start_required;
    std::set<std::string> end_required;
    std::vector<std::string> start_adds, end_adds;
    bool unconditional_effects = false;
    std::vector<Part> parts;
    std::optional<std::uint32_t> started, ended;
  };

  std::string key(const pddl::Atom& atom, const std::vector<std::uint32_t>& binding) const;
  bool never_changes(const pddl::Atom& pattern, const pddl::Action& schema) const;
  std::string fluent_key(const pddl::FunctionTerm& f, const std::vector<std::uint32_t>& binding) const;
  Value value(const pddl::NumericExpr& e, const std::vector<std::uint32_t>& binding,
              const std::optional<Rational>& duration) const;
  Truth truth(const ground::NormalLiteral& l, const std::vector<std::uint32_t>& binding,
              const std::optional<Rational>& duration) const;
  void collect_changes(const ground::NormalAction& variant, const std::vector<std::uint32_t>& binding);
  std::optional<Candidate> make(const ground::NormalAction& variant, const std::vector<std::uint32_t>& binding);
  template <class Visit>
  void for_each_tuple(const pddl::Action& schema, Visit visit) const;

  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
  std::vector<ground::NormalAction> variants_;
  std::set<std::string> initial_;
  std::set<std::string> changeable_;
  std::set<std::uint32_t> changing_functions_;
  std::map<std::string, Rational> values_;
};

}  // namespace dartplan::testing
