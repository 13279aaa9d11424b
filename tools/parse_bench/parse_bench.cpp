// Times the PDDL front end on domain/problem pairs and writes one CSV row per pair:
// the whole parse of the problem against its domain, and beside it, as the baseline of the
// same run, only reading the problem's s-expressions (lexing, no checking).
//
// usage: parse_bench RUNS DOMAIN PROBLEM [PROBLEM...]   (CSV on stdout, header first)

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "dartplan/pddl/errors.hpp"
#include "dartplan/pddl/parser.hpp"
#include "dartplan/pddl/sexpr.hpp"

namespace {

using Clock = std::chrono::steady_clock;

template <class Work>
std::vector<double> time_runs(int runs, Work work) {
  work();  // warm-up: page cache, allocator
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    const auto start = Clock::now();
    work();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms;
}

double median(const std::vector<double>& sorted) {
  const std::size_t n = sorted.size();
  return n % 2 == 1 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: parse_bench RUNS DOMAIN PROBLEM [PROBLEM...]\n";
    return 2;
  }
  const int runs = std::max(1, std::atoi(argv[1]));
  try {
    const auto domain_file = dartplan::pddl::SourceFile::load(argv[2]);
    const auto domain = dartplan::pddl::parse_domain(domain_file);
    std::cout << "problem,bytes,runs,sexpr_median_ms,parse_median_ms,parse_min_ms,parse_max_ms,"
                 "parse_over_sexpr\n";
    for (int i = 3; i < argc; ++i) {
      const auto file = dartplan::pddl::SourceFile::load(argv[i]);
      const auto sexpr = time_runs(runs, [&] { (void)dartplan::pddl::read_sexpr(*file); });
      const auto parse = time_runs(runs, [&] { (void)dartplan::pddl::parse_problem(domain, file); });
      std::cout << argv[i] << ',' << file->text.size() << ',' << runs << ',' << median(sexpr) << ','
                << median(parse) << ',' << parse.front() << ',' << parse.back() << ','
                << median(parse) / median(sexpr) << '\n';
    }
  } catch (const dartplan::pddl::InputError& error) {
    std::cerr << error.what() << '\n';
    return 1;
  }
  return 0;
}
