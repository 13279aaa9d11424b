#include <cctype>
#include <string>
#include <string_view>
#include <vector>

#include "dartplan/pddl/errors.hpp"
#include "dartplan/validate/plan.hpp"

namespace dartplan::validate {

using pddl::SourceLoc;
using pddl::SyntaxError;

namespace {

// A cursor over one line of the plan file, with its position for messages.
class LineReader {
 public:
  LineReader(const pddl::SourceFile& file, std::string_view line, std::uint32_t number)
      : file_(&file), line_(line), number_(number) {}

  void skip_blanks() {
    while (pos_ < line_.size() && std::isspace(static_cast<unsigned char>(line_[pos_])) != 0) ++pos_;
  }
  bool at_end() { skip_blanks(); return pos_ >= line_.size() || line_[pos_] == ';'; }
  char peek() { skip_blanks(); return pos_ < line_.size() ? line_[pos_] : '\0'; }
  SourceLoc here() const { return SourceLoc{file_, number_, static_cast<std::uint32_t>(pos_ + 1)}; }

  void expect(char c, const char* what) {
    if (peek() != c) throw SyntaxError(here(), std::string("expected ") + what);
    ++pos_;
  }

  // A run of characters up to a blank, a parenthesis, a bracket or a colon, lower-cased.
  std::string word() {
    skip_blanks();
    std::string text;
    while (pos_ < line_.size()) {
      const char c = line_[pos_];
      if (std::isspace(static_cast<unsigned char>(c)) != 0 || c == '(' || c == ')' || c == '[' ||
          c == ']' || c == ':' || c == ';') {
        break;
      }
      text.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
      ++pos_;
    }
    return text;
  }

  Rational number(const char* what, std::string* written = nullptr) {
    const SourceLoc loc = here();
    const std::string text = word();
    const auto value = Rational::parse_decimal(text);
    if (!value) throw SyntaxError(loc, std::string("expected ") + what + " but found '" + text + "'");
    if (written != nullptr) *written = text;
    return *value;
  }

 private:
  const pddl::SourceFile* file_;
  std::string_view line_;
  std::uint32_t number_;
  std::size_t pos_ = 0;
};

// `12:`, `0.5 :` — a line meant as a plan step.
bool looks_like_step(std::string_view line) {
  std::size_t i = 0;
  while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i])) != 0) ++i;
  const std::size_t start = i;
  while (i < line.size() && (std::isdigit(static_cast<unsigned char>(line[i])) != 0 || line[i] == '.')) ++i;
  if (i == start) return false;
  while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i])) != 0) ++i;
  return i < line.size() && line[i] == ':';
}

bool is_blank_or_comment(std::string_view line) {
  for (const char c : line) {
    if (c == ';') return true;
    if (std::isspace(static_cast<unsigned char>(c)) == 0) return false;
  }
  return true;
}

class StepReader {
 public:
  StepReader(const pddl::Domain& domain, const pddl::Problem& problem) : domain_(domain), problem_(problem) {
    for (std::size_t i = 0; i < domain.actions.size(); ++i) actions_.insert(domain.actions[i].name, i);
  }

  PlanStep read(LineReader& in) {
    PlanStep step;
    step.loc = in.here();
    step.time = in.number("a plan step 'time: (action args) [duration]'");
    if (step.time < Rational(0)) throw SyntaxError(step.loc, "a step's time must not be negative");
    in.expect(':', "':' after the time");
    in.expect('(', "'(' and an action");
    const SourceLoc name_loc = in.here();
    const std::string name = in.word();
    const auto action = actions_.find(name);
    if (!action) throw pddl::UndefinedAction(name_loc, "unknown action '" + name + "'");
    step.action = *action;
    const pddl::Action& schema = domain_.actions[*action];
    std::vector<SourceLoc> arg_locs;
    while (in.peek() != ')' && !in.at_end()) {
      arg_locs.push_back(in.here());
      const std::string arg = in.word();
      if (arg.empty()) throw SyntaxError(in.here(), "expected an object or ')'");
      const auto object = problem_.object_index.find(arg);
      if (!object) throw pddl::UndefinedObject(arg_locs.back(), "unknown object '" + arg + "'");
      step.args.push_back(*object);
    }
    in.expect(')', "')' after the arguments");
    if (step.args.size() != schema.num_parameters) {
      throw pddl::ArityMismatch(name_loc, "action '" + name + "' takes " + std::to_string(schema.num_parameters) +
                                              " arguments but is given " + std::to_string(step.args.size()));
    }
    for (std::size_t i = 0; i < step.args.size(); ++i) {
      const pddl::TypedName& object = problem_.objects[step.args[i].index()];
      if (!domain_.has_subtype(object.types, schema.variables[i].types)) {
        throw pddl::TypeMismatch(arg_locs[i], "argument " + std::to_string(i + 1) + " of '" + name + "' is '" +
                                                  object.name + "' of type " + domain_.type_name(object.types) +
                                                  ", but " + domain_.type_name(schema.variables[i].types) +
                                                  " is expected");
      }
    }
    if (in.peek() == '[') {
      const SourceLoc at = in.here();
      in.expect('[', "'['");
      const SourceLoc duration_at = in.here();
      step.duration = in.number("a duration", &step.duration_text);
      if (*step.duration < Rational(0)) throw SyntaxError(duration_at, "a duration must not be negative");
      in.expect(']', "']' after the duration");
      if (!schema.durative) throw SyntaxError(at, "'" + name + "' is not a durative action and takes no duration");
    } else if (schema.durative) {
      throw SyntaxError(in.here(), "durative action '" + name + "' needs a duration '[d]'");
    }
    if (!in.at_end()) throw SyntaxError(in.here(), "unexpected text after the step");
    return step;
  }

 private:
  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
  pddl::NameIndex<std::size_t> actions_;
};

}  // namespace

Plan parse_plan(const pddl::Domain& domain, const pddl::Problem& problem, std::shared_ptr<const pddl::SourceFile> file,
                PlanText form) {
  if (is_blank_or_comment(file->text) && file->text.find(';') == std::string::npos) {
    throw SyntaxError(SourceLoc{file.get(), 1, 1}, "the plan file is empty (an empty plan is a comment line, '; empty plan')");
  }
  Plan plan;
  plan.source = file;
  StepReader reader(domain, problem);
  std::vector<PlanStep> block;
  std::string_view rest = file->text;
  std::uint32_t number = 0;
  while (!rest.empty()) {
    ++number;
    const auto newline = rest.find('\n');
    const std::string_view line = rest.substr(0, newline);
    rest = newline == std::string_view::npos ? std::string_view() : rest.substr(newline + 1);
    if (form == PlanText::kPlanOnly && !is_blank_or_comment(line)) {
      LineReader in(*file, line, number);
      block.push_back(reader.read(in));
    } else if (looks_like_step(line)) {
      LineReader in(*file, line, number);
      block.push_back(reader.read(in));
    } else if (!is_blank_or_comment(line)) {
      // Planner chatter: a later block of steps replaces this one.
      if (!block.empty()) plan.steps = std::move(block);
      block.clear();
    }
  }
  if (!block.empty()) plan.steps = std::move(block);
  return plan;
}

Plan parse_plan_file(const pddl::Domain& domain, const pddl::Problem& problem, const std::string& path, PlanText form) {
  return parse_plan(domain, problem, pddl::SourceFile::load(path), form);
}

Plan parse_plan_text(const pddl::Domain& domain, const pddl::Problem& problem, const std::string& text,
                     const std::string& name, PlanText form) {
  return parse_plan(domain, problem, pddl::SourceFile::from_string(name, text), form);
}

std::string step_name(const pddl::Domain& domain, const pddl::Problem& problem, const PlanStep& step) {
  std::string text = "(" + domain.actions[step.action].name;
  for (const pddl::ObjectId arg : step.args) text += " " + problem.objects[arg.index()].name;
  return text + ")";
}

}  // namespace dartplan::validate
