// End-to-end: run the dartplan executable and check its exit code and output.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "dartplan/version.hpp"
#include "support/pddl_fixtures.hpp"

namespace dartplan {
namespace {

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

CommandResult run(const std::string& arguments) {
  // One file per test: CTest runs tests in parallel processes.
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string err_file = ::testing::TempDir() + "dartplan_cli_" + test->name() + ".stderr";
  const std::string command = std::string(DARTPLAN_BINARY) + " " + arguments + " 2>" + err_file;
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_file);
  result.err.assign(std::istreambuf_iterator<char>(err), {});
  return result;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" + name;
  std::ofstream(path) << text;
  return path;
}

const std::string kDomain = testing::source_dir() + "/domains/railway/domain.pddl";
const std::string kExample = testing::source_dir() + "/problems/railway/example.pddl";

TEST(Cli, HelpListsCommandsAndExitCodes) {
  const CommandResult r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("check"), std::string::npos);
  EXPECT_NE(r.out.find("Exit codes"), std::string::npos);
}

TEST(Cli, Version) {
  const CommandResult r = run("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, std::string("dartplan ") + kVersion + "\n");
}

TEST(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(run("").exit_code, 2);
  const CommandResult unknown = run("fly");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("unknown command 'fly'"), std::string::npos);
  EXPECT_EQ(run("check " + kDomain).exit_code, 2);
  EXPECT_EQ(run("check --bogus " + kDomain + " " + kExample).exit_code, 2);
  EXPECT_EQ(run("check a b c").exit_code, 2);
}

TEST(Cli, CheckHelp) {
  const CommandResult r = run("check --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("dartplan check DOMAIN PROBLEM"), std::string::npos);
}

TEST(Cli, CheckPrintsTheSummaryOfTheSixPointExample) {
  const CommandResult r = run("check " + kDomain + " " + kExample);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("problem       example"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("actions       10 durative, 0 instantaneous, 0 derived rules"), std::string::npos);
  EXPECT_NE(r.out.find("objects       11 (0 domain constants)"), std::string::npos);
  EXPECT_NE(r.out.find("goal          4 conditions"), std::string::npos);
  EXPECT_NE(r.out.find("metric        minimize (total-time)"), std::string::npos);
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(Cli, MalformedInputGivesFileLineColumnAndCaret) {
  const std::string bad = write_temp("bad_domain.pddl", "(define (domain d)\n  (:predicates (p ?x))\n  (:action a :precondition (q ?x) :effect ()))\n");
  const CommandResult r = run("check " + bad + " " + kExample);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(bad + ":3:29: error: undefined predicate 'q'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("  (:action a :precondition (q ?x) :effect ()))\n"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("\n" + std::string(30, ' ') + "^\n"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(Cli, UnreadableFileIsAnInputError) {
  const CommandResult r = run("check /nonexistent/domain.pddl " + kExample);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent/domain.pddl: error: cannot open file"), std::string::npos) << r.err;
}

TEST(Cli, BinaryGarbageIsRejectedNotCrashedOn) {
  const std::string garbage = write_temp("garbage.pddl", std::string("(define \0\xff\x01 (domain", 22));
  const CommandResult r = run("check " + garbage + " " + kExample);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(garbage + ":1:9: error: unexpected character byte 0x00"), std::string::npos) << r.err;
}

TEST(Cli, ValidateAcceptsAValidPlanAndRejectsAnInvalidOne) {
  // The paper's example: t1 alone cannot reach F without both trains' plan, but its first
  // segment is a valid start; the goal is then unmet.
  const std::string partial = write_temp("partial.plan", "0.000: (drive-train t1 a b broad) [60.000]\n");
  const CommandResult invalid = run("validate " + kDomain + " " + kExample + " " + partial);
  EXPECT_EQ(invalid.exit_code, 6) << invalid.err;
  EXPECT_NE(invalid.out.find("INVALID (goal)\nthe goal does not hold at the end of the plan: (train-at t1 f) is false"),
            std::string::npos) << invalid.out;

  const std::string wrong = write_temp("wrong.plan", "0.000: (drive-train t1 a b broad) [59.000]\n");
  const CommandResult duration = run("validate " + kDomain + " " + kExample + " " + wrong);
  EXPECT_EQ(duration.exit_code, 6);
  EXPECT_NE(duration.out.find("has duration 59.000, but its duration must be = 60.000"), std::string::npos) << duration.out;
}

TEST(Cli, GroundSummarisesTheSixPointExample) {
  const CommandResult r = run("ground " + kDomain + " " + kExample);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "74 atoms, 0 fluents, 22 ground actions, 44 happenings\n");
}

TEST(Cli, GroundNamesTheConstructsATaskUsesAndWhichPartsTakeThem) {
  const std::string domain = write_temp("fuse.pddl", R"((define (domain fuse) (:requirements :durative-actions)
  (:predicates (unused) (light) (mended))
  (:durative-action strike :parameters () :duration (= ?duration 5) :condition (at start (unused))
    :effect (and (at start (not (unused))) (at start (light)) (at end (not (light)))))
  (:durative-action mend :parameters () :duration (and (>= ?duration 1) (<= ?duration 2))
    :condition (over all (light)) :effect (at end (mended)))))");
  const std::string problem = write_temp("fuse-p.pddl", "(define (problem p) (:domain fuse) (:init (unused)) (:goal (mended)))");
  const CommandResult r = run("ground " + domain + " " + problem);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("uses duration inequalities (first in (mend), " + domain + ":5:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("uses required concurrency (first in (mend), " + domain + ":5:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("taken by causal, parallel, sequential, search (partly)\n"), std::string::npos) << r.out;
  const CommandResult table = run("features");
  EXPECT_EQ(table.exit_code, 0) << table.err;
  EXPECT_EQ(table.out.rfind("| construct | causal | parallel | sequential | search (first plans) |\n", 0), 0U) << table.out;
}

TEST(Cli, GroundStatsListActionsPerSchemaAndPhases) {
  const CommandResult r = run("ground " + kDomain + " " + kExample + " --stats");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* part : {"drive-train", "16", "turnout", "happenings", "44", "reachability", "peak memory",
                           "goal                                reachable in the relaxation"}) {
    EXPECT_NE(r.out.find(part), std::string::npos) << part << " in\n" << r.out;
  }
}

TEST(Cli, GroundDumpPrintsActionsWithExactDurations) {
  const CommandResult r = run("ground " + kDomain + " " + kExample + " --dump");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(drive-train t2 f e meter)  duration 36.364 (400/11)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("over all  (connected a b) (free b)"), std::string::npos) << r.out;
}

TEST(Cli, GroundExitsThreeWhenTheGoalIsUnreachable) {
  const CommandResult r =
      run("ground " + kDomain + " " + testing::source_dir() + "/tests/fixtures/grounding/unreachable-problem.pddl");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("unreachable goal atoms: (train-at t1 c)"), std::string::npos) << r.err;
}

TEST(Cli, GroundNamesAnUnsupportedConstructWithItsPosition) {
  const std::string domain = write_temp("domain.pddl", R"((define (domain d) (:requirements :durative-actions :numeric-fluents :duration-inequalities)
  (:predicates (q)) (:functions (fuel))
  (:durative-action burn :parameters () :duration (at end (<= ?duration (fuel))) :condition (at start (q))
    :effect (at end (decrease (fuel) 1)))))");
  const std::string problem = write_temp("problem.pddl", "(define (problem p) (:domain d) (:init (q) (= (fuel) 3)) (:goal (q)))");
  const CommandResult r = run("ground " + domain + " " + problem);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("domain.pddl:3:59: error: the at-end duration constraint of (burn) depends on fluents the plan changes"), std::string::npos) << r.err;
}

TEST(Cli, SolvePrintsAValidatedPlanForTheSixPointExample) {
  const CommandResult r = run("solve " + kDomain + " " + kExample + " -q");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("0.000: (drive-train t1 a b broad) [60.000]\n"), std::string::npos) << r.out;
  // What it prints, the validator accepts.
  const std::string plan = write_temp("solved.plan", r.out);
  const CommandResult v = run("validate " + kDomain + " " + kExample + " " + plan);
  EXPECT_EQ(v.out, "VALID (makespan 134.640, 13 actions, metric 134.640)\n") << v.out << v.err;
}

TEST(Cli, SolveJsonCarriesMakespanStatusAndStatistics) {
  const std::string out = write_temp("plan.json", "");
  const CommandResult r = run("solve " + kDomain + " " + kExample + " --json --encoding parallel --out " + out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  std::ifstream in(out);
  const std::string json((std::istreambuf_iterator<char>(in)), {});
  for (const char* part : {"\"makespan\": 134.64", "\"status\": \"optimal for horizon\"", "\"lower_bound\"",
                           "\"assertions\"", "\"action\": \"(turnout e d c)\""}) {
    EXPECT_NE(json.find(part), std::string::npos) << part << " in " << json;
  }
  EXPECT_NE(r.err.find("horizon 10: sat"), std::string::npos) << r.err;
}

// --anytime: every better plan as it is found, each one valid on its own and no longer than the
// one before, then the answer; with --json one object per line, the last one "final"; with
// --out, the file holds one whole valid plan.
TEST(Cli, SolveAnytimeStreamsEachBetterPlanThenTheAnswer) {
  const std::string route = write_temp("route.pddl", run("generate --mode route --loops 3 --trains 2 --seed 1").out);
  const CommandResult r = run("solve " + kDomain + " " + route + " --anytime --time-limit 8 -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> blocks;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("; improvement ", 0) == 0 || line.rfind("; final: ", 0) == 0) blocks.emplace_back();
    ASSERT_FALSE(blocks.empty()) << "text before the first block: " << line;
    blocks.back() += line + "\n";
  }
  ASSERT_GE(blocks.size(), 3U) << r.out;  // the searches' plans, then LNS's, then the answer
  EXPECT_EQ(blocks.back().rfind("; final: ", 0), 0U);
  double last = 1e18;
  for (const std::string& block : blocks) {
    const CommandResult v = run("validate " + kDomain + " " + route + " " + write_temp("block.plan", block));
    EXPECT_EQ(v.exit_code, 0) << block << v.err;
    const double makespan = std::stod(block.substr(block.find("makespan ") + 9));
    EXPECT_LE(makespan, last) << block;
    last = makespan;
  }
  auto steps = [](const std::string& block) {
    std::string body = block.substr(block.find('\n') + 1);
    while (!body.empty() && body.back() == '\n') body.pop_back();
    return body;
  };
  EXPECT_EQ(steps(blocks.back()), steps(blocks[blocks.size() - 2])) << "the answer is the last improvement";

  const CommandResult j = run("solve " + kDomain + " " + route + " --anytime --json --time-limit 4 -q");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  std::istringstream json_lines(j.out);
  std::vector<nlohmann::json> events;
  for (std::string line; std::getline(json_lines, line);) events.push_back(nlohmann::json::parse(line));
  ASSERT_GE(events.size(), 2U);
  for (std::size_t i = 0; i + 1 < events.size(); ++i) EXPECT_EQ(events[i]["event"], "improvement");
  EXPECT_EQ(events.back()["event"], "final");
  EXPECT_EQ(events.back()["makespan"], events[events.size() - 2]["makespan"]);

  const std::string out = write_temp("anytime.plan", "");
  ASSERT_EQ(run("solve " + kDomain + " " + route + " --anytime --time-limit 4 -q --out " + out).exit_code, 0);
  EXPECT_EQ(run("validate " + kDomain + " " + route + " " + out).exit_code, 0);
}

TEST(Cli, SolveExitsThreeWhenTheRelaxationProvesNoPlan) {
  const CommandResult r =
      run("solve " + kDomain + " " + testing::source_dir() + "/tests/fixtures/grounding/unreachable-problem.pddl -q");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("unsolvable: the goal is unreachable"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(train-at t1 c)"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  // With --json the answer is still an object: no plan, the status and the reason.
  const CommandResult j =
      run("solve " + kDomain + " " + testing::source_dir() + "/tests/fixtures/grounding/unreachable-problem.pddl -q --json");
  EXPECT_EQ(j.exit_code, 3);
  const nlohmann::json answer = nlohmann::json::parse(j.out);
  EXPECT_TRUE(answer["plan"].is_null());
  EXPECT_TRUE(answer["makespan"].is_null());
  EXPECT_EQ(answer["status"], "unsolvable");
  EXPECT_NE(answer["reason"].get<std::string>().find("unreachable"), std::string::npos) << j.out;
}

TEST(Cli, SolveExitsFourWithoutAPlanWithinTheHorizon) {
  const CommandResult r = run("solve " + kDomain + " " + kExample + " --horizon 8 -q");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("no plan with 8 steps or fewer"), std::string::npos) << r.err;
}

// The causal encoding's horizon bounds how often each action is used: unsatisfiable at 1 is a
// bounded proof, said as exactly that (exit 4), never "unsolvable"; the pump must run twice.
TEST(Cli, ACausalHorizonWithoutAPlanIsABoundedProofNotUnsolvable) {
  const std::string domain = write_temp("pump.pddl", R"((define (domain pump) (:requirements :durative-actions)
  (:predicates (empty) (full) (drained-once) (drained-twice))
  (:durative-action pump :parameters () :duration (= ?duration 1)
    :condition (at start (empty)) :effect (and (at start (not (empty))) (at end (full))))
  (:durative-action drain-first :parameters () :duration (= ?duration 1)
    :condition (at start (full)) :effect (and (at start (not (full))) (at end (empty)) (at end (drained-once))))
  (:durative-action drain-again :parameters () :duration (= ?duration 1)
    :condition (and (at start (full)) (at start (drained-once)))
    :effect (and (at start (not (full))) (at end (empty)) (at end (drained-twice))))))");
  const std::string problem = write_temp("pump-problem.pddl", "(define (problem p) (:domain pump) (:init (empty)) (:goal (drained-twice)))");
  const CommandResult bounded = run("solve " + domain + " " + problem + " --encoding causal --horizon 1 --no-search -q");
  EXPECT_EQ(bounded.exit_code, 4) << bounded.err;
  EXPECT_NE(bounded.err.find("no plan using each action at most once"), std::string::npos) << bounded.err;
  const CommandResult twice = run("solve " + domain + " " + problem + " --encoding causal --horizon 2 --no-search -q");
  EXPECT_EQ(twice.exit_code, 0) << twice.err;
}

// A numeric task: by default the encoding that can express it takes over from the parallel one
// (and says so); --encoding parallel keeps to it, so the search's plan is the answer, or the
// task is refused by name without the search.
TEST(Cli, SolveFallsBackToAnEncodingThatExpressesTheTaskUnlessOneIsNamed) {
  const std::string domain = write_temp("hops.pddl", R"((define (domain hops) (:requirements :durative-actions :numeric-fluents)
  (:predicates (at-a) (at-b)) (:functions (fuel))
  (:durative-action hop :parameters () :duration (= ?duration 2)
    :condition (and (at start (at-a)) (at start (>= (fuel) 1)))
    :effect (and (at start (not (at-a))) (at end (at-b)) (at start (decrease (fuel) 1))))
  (:durative-action refill :parameters () :duration (= ?duration 3) :condition () :effect (at end (increase (fuel) 1)))))");
  // Without fuel, a refill comes first: the plan (5.001) is above the bound, which ignores fuel.
  const std::string problem =
      write_temp("hops-problem.pddl", "(define (problem p) (:domain hops) (:init (at-a) (= (fuel) 0)) (:goal (at-b)))");
  const CommandResult fallback = run("solve " + domain + " " + problem + " --time-limit 20");
  EXPECT_EQ(fallback.exit_code, 0) << fallback.err;
  EXPECT_NE(fallback.err.find("optimal for horizon 1"), std::string::npos) << fallback.err;
  EXPECT_NE(fallback.err.find("encoding causal (the default cannot take the task: the parallel encoding does not support numeric fluents"),
            std::string::npos)
      << fallback.err;
  const CommandResult named = run("solve " + domain + " " + problem + " --encoding parallel --time-limit 20");
  EXPECT_EQ(named.exit_code, 0) << named.err;
  EXPECT_EQ(named.err.find("encoding causal"), std::string::npos) << named.err;
  EXPECT_NE(named.err.find("the parallel encoding does not support numeric fluents"), std::string::npos) << named.err;
  const CommandResult refused = run("solve " + domain + " " + problem + " --encoding parallel --no-search");
  EXPECT_EQ(refused.exit_code, 1) << refused.err;
}

// With no plan from the search, the default's horizon loop is the causal encoding's (it says
// so), not with --encoding named.
TEST(Cli, SolveWithoutASearchPlanUsesTheCausalEncodingUnlessOneIsNamed) {
  const CommandResult picked = run("solve " + kDomain + " " + kExample + " --no-search --time-limit 30");
  EXPECT_EQ(picked.exit_code, 0) << picked.err;
  EXPECT_NE(picked.err.find("encoding causal (no plan to start from)"), std::string::npos) << picked.err;
  EXPECT_NE(picked.err.find("134.640"), std::string::npos) << picked.err;
  const CommandResult named = run("solve " + kDomain + " " + kExample + " --no-search --encoding parallel --horizon 1");
  EXPECT_EQ(named.err.find("encoding causal"), std::string::npos) << named.err;
}

TEST(Cli, SolveStopsCleanlyAtTheMemoryLimit) {
  const CommandResult r = run("solve " + kDomain + " " + kExample + " --memory-limit 1 --no-search");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("memout"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  // The sequential search needs no solver: its plan is still the answer, as best found.
  const CommandResult searched = run("solve " + kDomain + " " + kExample + " --memory-limit 1");
  EXPECT_EQ(searched.exit_code, 0) << searched.err;
  EXPECT_NE(searched.err.find("best found"), std::string::npos) << searched.err;
  EXPECT_NE(searched.out.find("(board-passengers t1"), std::string::npos) << searched.out;
}

TEST(Cli, GenerateWritesAnInstanceTheDomainAccepts) {
  const std::string out = write_temp("generated.pddl", "");
  const CommandResult r = run("generate --seed 4 --trains 2 --stations 3 --points 20 --blocked-tracks 1 --stats --out " + out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("blocked tracks 1"), std::string::npos) << r.err;
  EXPECT_EQ(run("check " + kDomain + " " + out).exit_code, 0);
  // Deliberately infeasible: proven so by the planner.
  const std::string infeasible = write_temp("infeasible.pddl", "");
  EXPECT_EQ(run("generate --infeasible cut-route --out " + infeasible).exit_code, 0);
  EXPECT_EQ(run("solve " + kDomain + " " + infeasible).exit_code, 3);
}

TEST(Cli, GenerateRejectsBadOptions) {
  EXPECT_EQ(run("generate --mode magic").exit_code, 2);
  EXPECT_EQ(run("generate --suite paper").exit_code, 2);  // needs --out
  EXPECT_EQ(run("generate --suite other --out /tmp").exit_code, 2);
  EXPECT_EQ(run("generate --trains 30 --stations 4 --points 20").exit_code, 2);  // does not fit
  EXPECT_EQ(run("generate --infeasible maybe").exit_code, 2);
  EXPECT_EQ(run("generate --out /nonexistent-dir/x.pddl").exit_code, 1);
}

TEST(Cli, SolveRejectsBadOptions) {
  EXPECT_EQ(run("solve " + kDomain + " " + kExample + " --encoding magic").exit_code, 2);
  EXPECT_EQ(run("solve " + kDomain + " " + kExample + " --epsilon -1").exit_code, 2);
  EXPECT_EQ(run("solve " + kDomain + " " + kExample + " --time-limit 0").exit_code, 2);
  EXPECT_EQ(run("solve " + kDomain).exit_code, 2);
  // Negative or huge counts are refused by name (Boost read "-1" as 2^64 - 1 and it hung).
  for (const char* option : {"--horizon -1", "--horizon 99999999999", "--memory-limit -5", "--time-limit -3"}) {
    const CommandResult r = run("solve " + kDomain + " " + kExample + " " + option);
    EXPECT_EQ(r.exit_code, 2) << option;
    EXPECT_NE(r.err.find("must be between"), std::string::npos) << option << ": " << r.err;
  }
  EXPECT_EQ(run("generate --trains -1").exit_code, 2);
  // Plans are timed in thousandths: a finer epsilon was rounded up to 0.001 silently.
  const CommandResult fine = run("solve " + kDomain + " " + kExample + " --epsilon 0.0005");
  EXPECT_EQ(fine.exit_code, 2);
  EXPECT_NE(fine.err.find("multiple of 0.001"), std::string::npos) << fine.err;
}

// Z3 takes parameters typed: an unsigned given as text was an internal error (exit 70) once
// solving had started, and an unknown name was ignored. Both are the user's error, found first.
TEST(Cli, SolveTakesZ3ParametersTypedAndRefusesUnknownOnes) {
  const CommandResult typed = run("solve " + kDomain + " " + kExample + " --quiet --z3-param random_seed=7 --z3-param arith.solver=2");
  EXPECT_EQ(typed.exit_code, 0) << typed.err;
  EXPECT_NE(typed.out.find("drive-train"), std::string::npos);
  const CommandResult unknown = run("solve " + kDomain + " " + kExample + " --z3-param no_such_parameter=3");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.err;
  EXPECT_NE(unknown.err.find("unknown parameter 'no_such_parameter'"), std::string::npos) << unknown.err;
  EXPECT_EQ(unknown.err.find("Legal parameters"), std::string::npos) << unknown.err;  // one line, not Z3's list
  const CommandResult mistyped = run("solve " + kDomain + " " + kExample + " --z3-param random_seed=seven");
  EXPECT_EQ(mistyped.exit_code, 2) << mistyped.err;
  EXPECT_NE(mistyped.err.find("random_seed"), std::string::npos) << mistyped.err;
}

// An epsilon longer than a turnout (1 min) is legal PDDL: a turnout's start and end interfere,
// so none can run, and no train gets through. That is a reasoned "unsolvable", not the
// internal error (a search plan failing validation) it was.
TEST(Cli, SolveWithAnEpsilonLongerThanSomeActions) {
  const CommandResult r = run("solve " + kDomain + " " + kExample + " --epsilon 100 --time-limit 20");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("shorter than epsilon with interfering start and end"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
}

TEST(Cli, SolveDumpsTheLastFormulaAsSmtLib) {
  const std::string dump = write_temp("last.smt2", "");
  const CommandResult r = run("solve " + kDomain + " " + kExample + " -q --dump-smt2 " + dump);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dump);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("(declare-fun makespan () Int)"), std::string::npos);
  EXPECT_NE(text.find("(check-sat)"), std::string::npos);
}

TEST(Cli, ValidateThePapersPlanForTheSixPointExample) {
  const std::string plan = testing::source_dir() + "/tests/fixtures/railway/example-table1.plan";
  const CommandResult r = run("validate " + kDomain + " " + kExample + " " + plan);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out, "VALID (makespan 134.640, 13 actions, metric 134.640)\n");
}

TEST(Cli, AnalyzeReportsTheRailwayMetricsOfAValidPlanOnly) {
  const std::string plan = write_temp("solved.plan", run("solve " + kDomain + " " + kExample + " -q").out);
  const CommandResult r = run("analyze " + kDomain + " " + kExample + " " + plan + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["makespan"].get<double>(), 134.64);
  EXPECT_EQ(j["plan_length"].get<int>(), 13);
  EXPECT_EQ(j["trains"].size(), 2U);
  EXPECT_DOUBLE_EQ(j["blockage_delay"].get<double>(), 0.0);
  // In thousandths, as the text prints them (the total is a sum of 70/1.1-minute legs).
  const std::string total = j["total_delay"].dump();
  EXPECT_LE(total.size() - total.find('.'), 4U) << total;
  const CommandResult with_twin = run("analyze " + kDomain + " " + kExample + " " + plan + " --nominal " + kExample + " " + plan);
  EXPECT_NE(with_twin.out.find("recovery overhead     0.0%"), std::string::npos) << with_twin.out;
  const std::string bad = write_temp("bad.plan", "0.000: (drive-train t1 b d broad) [10.000]\n");
  EXPECT_EQ(run("analyze " + kDomain + " " + kExample + " " + bad).exit_code, 6);
}

TEST(Cli, ValidateReportsPlanFileErrorsWithTheirPosition) {
  const std::string plan = write_temp("typo.plan", "0.000: (drive-trian t1 a b broad) [60.000]\n");
  const CommandResult r = run("validate " + kDomain + " " + kExample + " " + plan);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(plan + ":1:9: error: unknown action 'drive-trian'"), std::string::npos) << r.err;
  EXPECT_EQ(run("validate " + kDomain + " " + kExample).exit_code, 2);
  EXPECT_EQ(run("validate --epsilon zero " + kDomain + " " + kExample + " " + plan).exit_code, 2);
  // Junk before a good plan, a directory, a device, an empty file, JSON: input errors, never
  // VALID or INVALID (goal).
  const std::string good = run("solve " + kDomain + " " + kExample + " -q").out;
  const std::string junk = write_temp("junk.plan", "junk\n" + good);
  const CommandResult j = run("validate " + kDomain + " " + kExample + " " + junk);
  EXPECT_EQ(j.exit_code, 1) << j.out;
  EXPECT_NE(j.err.find(junk + ":1:1: error: expected a plan step"), std::string::npos) << j.err;
  EXPECT_EQ(run("validate " + kDomain + " " + kExample + " --planner-log " + junk).exit_code, 0);
  for (const std::string& bad : {testing::source_dir(), std::string("/dev/zero"), write_temp("empty.plan", ""),
                                 write_temp("answer.json", run("solve " + kDomain + " " + kExample + " -q --json").out)}) {
    const CommandResult refused = run("validate " + kDomain + " " + kExample + " " + bad);
    EXPECT_EQ(refused.exit_code, 1) << bad << ": " << refused.out;
    EXPECT_NE(refused.err.find(bad), std::string::npos) << refused.err;
  }
  // Through the same parser, gantt refuses garbage too.
  EXPECT_EQ(run("gantt " + kDomain + " " + kExample + " " + junk + " --out " + write_temp("junk.png", "")).exit_code, 1);
}

}  // namespace
}  // namespace dartplan
