#pragma once

#include <memory>
#include <string>

#include "dartplan/pddl/domain.hpp"
#include "dartplan/pddl/problem.hpp"
#include "dartplan/pddl/source.hpp"

namespace dartplan::pddl {

// Parses and checks a domain. Throws an InputError subclass naming the first mistake.
Domain parse_domain(std::shared_ptr<const SourceFile> file);
// Parses a problem and checks it against `domain`.
Problem parse_problem(const Domain& domain, std::shared_ptr<const SourceFile> file);

// Conveniences for files on disk and for inline text (tests).
Domain parse_domain_file(const std::string& path);
Problem parse_problem_file(const Domain& domain, const std::string& path);
Domain parse_domain_text(const std::string& text, const std::string& name = "domain.pddl");
Problem parse_problem_text(const Domain& domain, const std::string& text,
                           const std::string& name = "problem.pddl");

}  // namespace dartplan::pddl
