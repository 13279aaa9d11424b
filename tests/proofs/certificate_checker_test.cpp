// Unsolvability certificates: what the prover writes, the checker (which shares none of the
// prover's code) accepts on the task it proves; corrupted, or held against a solvable twin, it
// is rejected.

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "dartplan/ground/grounder.hpp"
#include "dartplan/ground/simplifier.hpp"
#include "dartplan/pddl/errors.hpp"
#include "dartplan/railway/generator.hpp"
#include "dartplan/railway/pddl_writer.hpp"
#include "dartplan/solve/projection_proof.hpp"
#include "dartplan/validate/certificate_checker.hpp"
#include "support/pddl_fixtures.hpp"
#include "support/solving.hpp"

namespace dartplan::testing {
namespace {

struct Task {
  pddl::Domain domain;
  pddl::Problem problem;
  ground::GroundTask grounded;    // what check-proof sees
  ground::GroundTask simplified;  // what the planner proves on
};

pddl::Domain railway_domain() { return pddl::parse_domain_file(source_dir() + "/domains/railway/domain.pddl"); }

std::unique_ptr<Task> make_task(const std::string& problem) {
  auto t = std::make_unique<Task>();
  t->domain = railway_domain();
  t->problem = pddl::parse_problem_text(t->domain, problem);
  t->grounded = ground::ground(t->domain, t->problem);
  t->simplified = ground::simplify(t->grounded);
  return t;
}

std::string head_on(std::size_t loops, std::size_t trains, bool passable) {
  railway::Instance instance = railway::generate_route({loops, trains, 1, 1, loops});
  railway::make_head_on(instance, passable);
  railway::add_disruptions(instance, {0, 1, 3, 0}, loops + 500);
  return railway::write_problem(instance);
}

std::string certificate_of(const Task& t) {
  solve::proofs::ProverLimits limits;
  limits.certificate = true;
  const std::optional<solve::proofs::ProjectionProof> proof = solve::proofs::prove_by_projections(t.simplified, limits);
  if (!proof) return {};
  return proof->certificate;
}

validate::CertificateVerdict check(const Task& t, const std::string& certificate) {
  return validate::check_certificate(t.grounded, pddl::SourceFile::from_string("proof.cert", certificate));
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}
std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}
std::vector<std::size_t> lines_starting(const std::vector<std::string>& lines, const std::string& prefix) {
  std::vector<std::size_t> found;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].rfind(prefix, 0) == 0) found.push_back(i);
  }
  return found;
}

TEST(CertificateChecker, AcceptsTheProversCertificatesOfHeadOnDeadlocks) {
  for (const auto& [loops, trains] : {std::pair<std::size_t, std::size_t>{2, 2}, {4, 4}, {12, 8}}) {
    const auto t = make_task(head_on(loops, trains, false));
    const std::string certificate = certificate_of(*t);
    ASSERT_FALSE(certificate.empty()) << loops << "x" << trains;
    const validate::CertificateVerdict verdict = check(*t, certificate);
    EXPECT_TRUE(verdict.proves) << loops << "x" << trains << ": " << verdict.reason;
    EXPECT_GT(verdict.states, 0U);
    // With trains set aside, the proof rests on groups and stand-ins the checker verified.
    if (trains > 2) {
      EXPECT_GT(verdict.groups, 0U);
    }
  }
}

TEST(CertificateChecker, RejectsTheCertificateHeldAgainstTheFeasibleTwin) {
  for (const auto& [loops, trains] : {std::pair<std::size_t, std::size_t>{2, 2}, {4, 4}, {12, 8}}) {
    const std::string certificate = certificate_of(*make_task(head_on(loops, trains, false)));
    ASSERT_FALSE(certificate.empty());
    const validate::CertificateVerdict verdict = check(*make_task(head_on(loops, trains, true)), certificate);
    EXPECT_FALSE(verdict.proves) << loops << "x" << trains;
    EXPECT_NE(verdict.reason.find("not closed"), std::string::npos) << verdict.reason;
  }
}

// Every change that takes away what the proof rests on is caught.
TEST(CertificateChecker, RejectsCorruptedCertificates) {
  const auto t = make_task(head_on(4, 4, false));
  const std::vector<std::string> lines = lines_of(certificate_of(*t));
  ASSERT_TRUE(check(*t, joined(lines)).proves);
  const std::vector<std::size_t> states = lines_starting(lines, "state ");
  ASSERT_GT(states.size(), 10U);

  auto rejected = [&](std::vector<std::string> changed, const std::string& what) {
    const validate::CertificateVerdict verdict = check(*t, joined(changed));
    EXPECT_FALSE(verdict.proves) << what;
    return verdict.reason;
  };
  for (const std::size_t i : {states[0], states[1], states[states.size() / 2], states.back()}) {
    std::vector<std::string> without = lines;
    without.erase(without.begin() + static_cast<std::ptrdiff_t>(i));
    rejected(without, "without " + lines[i]);
  }
  // A bit of a state flipped: the state it was is missing now.
  for (const std::size_t i : {states[1], states[states.size() / 3]}) {
    std::vector<std::string> flipped = lines;
    char& digit = flipped[i][std::string("state ").size()];
    digit = digit == '0' ? '1' : '0';
    rejected(flipped, "flipped " + lines[i]);
  }
  // The stand-ins or the equalities left out, or a group's member: the dropped trains' moves
  // or the tokens' exclusiveness are no longer accounted for. (One stand-in alone may not
  // matter: a segment t1 and t2 never use is free in every state anyway.)
  for (const char* kind : {"stand-in ", "equal "}) {
    std::vector<std::string> without;
    for (const std::string& line : lines) {
      if (line.rfind(kind, 0) != 0) without.push_back(line);
    }
    ASSERT_LT(without.size(), lines.size()) << kind;
    rejected(without, std::string("without the ") + kind + "lines");
  }
  const std::size_t group = lines_starting(lines, "group ").front();
  std::vector<std::string> smaller = lines;
  smaller[group] = smaller[group].substr(0, smaller[group].rfind(" @("));
  EXPECT_NE(rejected(smaller, "a group's member left out").find("group 0 is not exclusive"), std::string::npos);
  // A state where both trains are home: the goal is in reach.
  const std::vector<std::size_t> atoms = lines_starting(lines, "atom ");
  std::string goal_state = lines[states[0]];
  for (std::size_t a = 0; a < atoms.size(); ++a) {
    const std::string& atom = lines[atoms[a]];
    if (atom != "atom (train-at t1 p24)" && atom != "atom (train-at t2 p26)") continue;
    char& digit = goal_state[std::string("state ").size() + a / 4];
    const int value = (digit >= 'a' ? digit - 'a' + 10 : digit - '0') | (1 << (a % 4));
    digit = "0123456789abcdef"[value];
  }
  std::vector<std::string> with_goal = lines;
  with_goal.push_back(goal_state.substr(0, goal_state.find(' ', 6)));
  EXPECT_NE(rejected(with_goal, "a goal state").find("may satisfy the goal"), std::string::npos);
  // Names of another task are a mismatch, not a proof.
  std::vector<std::string> renamed = lines;
  renamed[atoms[0]] = "atom (track-accessible p0 p99)";
  EXPECT_NE(rejected(renamed, "an unknown atom").find("not an atom this task can change"), std::string::npos);
}

TEST(CertificateChecker, MalformedCertificatesAreInputErrorsAtTheirLine) {
  const auto t = make_task(head_on(2, 2, false));
  const std::vector<std::string> lines = lines_of(certificate_of(*t));
  auto position = [&](const std::string& text) -> std::pair<std::uint32_t, std::uint32_t> {
    try {
      check(*t, text);
    } catch (const pddl::SyntaxError& error) {
      return {error.line(), error.col()};
    }
    ADD_FAILURE() << "no syntax error in:\n" << text.substr(0, 200);
    return {0, 0};
  };
  EXPECT_EQ(position("state 0\n"), (std::pair<std::uint32_t, std::uint32_t>{1, 1}));
  EXPECT_EQ(position(""), (std::pair<std::uint32_t, std::uint32_t>{1, 1}));
  EXPECT_EQ(position("dartplan-unsolvability-certificate 1\nmaybe (free p1)\n"), (std::pair<std::uint32_t, std::uint32_t>{2, 1}));
  EXPECT_EQ(position("dartplan-unsolvability-certificate 1\natom (free p1\n"), (std::pair<std::uint32_t, std::uint32_t>{2, 14}));
  // One hex digit too many for the atoms declared.
  std::vector<std::string> widened = lines;
  const std::size_t state = lines_starting(lines, "state ").front();
  widened[state].insert(6, "0");
  EXPECT_EQ(position(joined(widened)).first, state + 1);
}

// Where the relaxation already leaves no goal, the certificate tracks nothing and the checker's
// grounding (the same relaxed reachability) shows it; on a task with a goal it proves nothing.
TEST(CertificateChecker, TheRelaxationsCertificateHoldsOnlyWhereTheGoalIsUnreachable) {
  railway::Instance instance = railway::generate_nominal({3, 5, 50, 2, 3});
  railway::make_infeasible(instance, railway::Infeasibility::kCutRoute, 903);
  solve::SolveOptions options;
  options.time_limit_seconds = 30;
  options.unsolvability_certificate = true;
  const auto s = solve_problem(railway_domain(), railway::write_problem(instance), "", options);
  ASSERT_EQ(s->result.outcome, solve::Outcome::kUnsolvable) << s->result.reason;
  ASSERT_FALSE(s->result.certificate.empty());
  EXPECT_TRUE(check(*make_task(railway::write_problem(instance)), s->result.certificate).proves);
  auto six_point = std::make_unique<Task>();
  six_point->domain = railway_domain();
  six_point->problem = pddl::parse_problem_file(six_point->domain, source_dir() + "/problems/railway/example.pddl");
  six_point->grounded = ground::ground(six_point->domain, six_point->problem);
  const validate::CertificateVerdict verdict = check(*six_point, s->result.certificate);
  EXPECT_FALSE(verdict.proves);
  EXPECT_NE(verdict.reason.find("may satisfy the goal"), std::string::npos) << verdict.reason;
}

TEST(CertificateChecker, ThePlannerKeepsTheCertificateOfItsProof) {
  solve::SolveOptions options;
  options.time_limit_seconds = 60;
  options.unsolvability_certificate = true;
  const std::string problem = head_on(3, 4, false);
  const auto s = solve_problem(railway_domain(), problem, "", options);
  ASSERT_EQ(s->result.outcome, solve::Outcome::kUnsolvable) << s->result.reason;
  EXPECT_TRUE(check(*make_task(problem), s->result.certificate).proves);
  options.unsolvability_certificate = false;
  EXPECT_TRUE(solve_problem(railway_domain(), problem, "", options)->result.certificate.empty());
}

}  // namespace
}  // namespace dartplan::testing
