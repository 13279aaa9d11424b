#include "certificate_reader.hpp"

#include <cctype>
#include <string_view>
#include <unordered_map>

#include "dartplan/pddl/errors.hpp"

namespace dartplan::validate {

using pddl::SourceLoc;
using pddl::SyntaxError;

namespace {

constexpr std::string_view kHeader = "dartplan-unsolvability-certificate";

// A name of this task did not resolve: not malformed, but not a certificate for this task.
struct Mismatch {
  std::string message;
};

class CertificateLine {
 public:
  CertificateLine(const pddl::SourceFile& file, std::string_view text, std::uint32_t number)
      : file_(file), text_(text), number_(number) {}

  bool at_end() {
    skip_blanks();
    return pos_ >= text_.size() || text_[pos_] == ';';
  }
  SourceLoc here() const { return SourceLoc{&file_, number_, static_cast<std::uint32_t>(pos_ + 1)}; }
  std::uint32_t number() const { return number_; }

  std::string word() {
    skip_blanks();
    std::string out;
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_])) == 0 && text_[pos_] != ';' &&
           text_[pos_] != '(') {
      out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(text_[pos_]))));
      ++pos_;
    }
    return out;
  }

  // `(name arg ...)`, normalised to single blanks and lower case.
  std::string term() {
    skip_blanks();
    if (pos_ >= text_.size() || text_[pos_] != '(') throw SyntaxError(here(), "expected '(' and a name");
    std::string out = "(";
    ++pos_;
    bool blank = false;
    while (pos_ < text_.size() && text_[pos_] != ')') {
      const char c = text_[pos_++];
      if (c == '(' || c == ';') throw SyntaxError(SourceLoc{&file_, number_, static_cast<std::uint32_t>(pos_)}, "expected ')'");
      if (std::isspace(static_cast<unsigned char>(c)) != 0) {
        blank = out.size() > 1;
        continue;
      }
      if (blank) out.push_back(' ');
      blank = false;
      out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    }
    if (pos_ >= text_.size()) throw SyntaxError(here(), "expected ')'");
    ++pos_;
    if (out.size() == 1) throw SyntaxError(here(), "empty name '()'");
    return out + ")";
  }

  bool next_is(char c) {
    skip_blanks();
    return pos_ < text_.size() && text_[pos_] == c;
  }
  void skip(char c) {
    if (!next_is(c)) throw SyntaxError(here(), std::string("expected '") + c + "'");
    ++pos_;
  }

  std::size_t number_word(const char* what) {
    const SourceLoc at = here();
    const std::string text = word();
    std::size_t value = 0;
    if (text.empty() || text.size() > 12) throw SyntaxError(at, std::string("expected ") + what);
    for (const char c : text) {
      if (std::isdigit(static_cast<unsigned char>(c)) == 0) throw SyntaxError(at, std::string("expected ") + what + ", not '" + text + "'");
      value = value * 10 + static_cast<std::size_t>(c - '0');
    }
    return value;
  }

 private:
  void skip_blanks() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_])) != 0) ++pos_;
  }

  const pddl::SourceFile& file_;
  std::string_view text_;
  std::uint32_t number_;
  std::size_t pos_ = 0;
};

class Reader {
 public:
  explicit Reader(const ground::GroundTask& task) : task_(task) {
    for (const ground::AtomId a : task.atoms.ids()) atoms_.emplace(ground::atom_name(task, task.atom(a)), a);
    for (const ground::ActionId a : task.actions.ids()) {
      const ground::GroundAction& action = task.action(a);
      std::string name = ground::action_name(task, action);
      if (action.variant != 0) name += "#" + std::to_string(action.variant);
      actions_.emplace(std::move(name), a);
    }
  }

  Certificate read(const pddl::SourceFile& file) {
    Certificate out;
    std::string_view rest = file.text;
    std::uint32_t number = 0;
    bool header = false;
    while (!rest.empty()) {
      ++number;
      const auto newline = rest.find('\n');
      const std::string_view text = rest.substr(0, newline);
      rest = newline == std::string_view::npos ? std::string_view() : rest.substr(newline + 1);
      CertificateLine line(file, text, number);
      if (line.at_end()) continue;
      const SourceLoc at = line.here();
      const std::string keyword = line.word();
      if (!header) {
        if (keyword != kHeader) throw SyntaxError(at, "expected 'dartplan-unsolvability-certificate 1' first");
        if (line.number_word("the format's version") != 1) throw SyntaxError(at, "only version 1 of the format is known");
        header = true;
      } else if (keyword == "atom") {
        out.atoms.push_back(atom(line));
      } else if (keyword == "action") {
        out.actions.push_back(action(line));
      } else if (keyword == "group") {
        out.groups.emplace_back();
        out.group_lines.push_back(number);
        while (!line.at_end()) out.groups.back().push_back(member(line));
        if (out.groups.back().empty()) throw SyntaxError(line.here(), "a group needs members");
      } else if (keyword == "stand-in") {
        CertificateStandIn s{atom(line), line.number_word("a group's index"), {}, number};
        while (!line.at_end()) s.members.push_back(member(line));
        out.stand_ins.push_back(std::move(s));
      } else if (keyword == "equal") {
        const ground::AtomId a = atom(line);
        out.equal.emplace_back(a, atom(line));
      } else if (keyword == "state") {
        out.states.push_back(state(line, out));
      } else {
        throw SyntaxError(at, "expected atom, action, group, stand-in, equal or state, not '" + keyword + "'");
      }
      if (!line.at_end()) throw SyntaxError(line.here(), "unexpected text at the end of the line");
    }
    if (!header) throw SyntaxError(SourceLoc{&file, 1, 1}, "the certificate is empty");
    return out;
  }

 private:
  ground::AtomId atom(CertificateLine& line) {
    const std::string name = line.term();
    const auto it = atoms_.find(name);
    if (it == atoms_.end()) throw Mismatch{"line " + std::to_string(line.number()) + ": " + name + " is not an atom this task can change"};
    return it->second;
  }

  ground::ActionId action(CertificateLine& line) {
    line.skip('@');
    std::string name = line.term();
    if (line.next_is('#')) {
      line.skip('#');
      name += "#" + std::to_string(line.number_word("a variant's number"));
    }
    const auto it = actions_.find(name);
    if (it == actions_.end()) throw Mismatch{"line " + std::to_string(line.number()) + ": " + name + " is not an action of this task"};
    return it->second;
  }

  GroupMember member(CertificateLine& line) {
    if (line.next_is('@')) return {true, {}, action(line)};
    return {false, atom(line), {}};
  }

  static CertificateState state(CertificateLine& line, const Certificate& so_far) {
    CertificateState s;
    s.line = line.number();
    const SourceLoc at = line.here();
    const std::string hex = line.word();
    const std::size_t n = so_far.atoms.size();
    if (hex.size() != std::max<std::size_t>(1, (n + 3) / 4)) {
      throw SyntaxError(at, "expected " + std::to_string(std::max<std::size_t>(1, (n + 3) / 4)) + " hex digits for the " +
                                std::to_string(n) + " atoms declared before it");
    }
    s.atoms.assign(n, false);
    for (std::size_t d = 0; d < hex.size(); ++d) {
      const char c = hex[d];
      const int value = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
      if (value < 0) throw SyntaxError(at, "'" + hex + "' is not a hex number");
      for (std::size_t b = 0; b < 4; ++b) {
        if (((value >> b) & 1) == 0) continue;
        if (d * 4 + b >= n) throw SyntaxError(at, "a bit past the atoms declared is set");
        s.atoms[d * 4 + b] = true;
      }
    }
    while (!line.at_end()) {
      const SourceLoc running_at = line.here();
      std::string text = line.word();
      const bool many = !text.empty() && text.back() == '*';
      if (many) text.pop_back();
      std::size_t index = 0;
      if (text.empty() || text.size() > 9) throw SyntaxError(running_at, "expected a tracked action's index");
      for (const char c : text) {
        if (std::isdigit(static_cast<unsigned char>(c)) == 0) throw SyntaxError(running_at, "expected a tracked action's index");
        index = index * 10 + static_cast<std::size_t>(c - '0');
      }
      if (index >= so_far.actions.size()) throw SyntaxError(running_at, "no tracked action " + text + " is declared before it");
      if (!s.running.empty() && s.running.back().first >= index) throw SyntaxError(running_at, "running actions must be listed in increasing order");
      s.running.emplace_back(static_cast<std::uint32_t>(index), many);
    }
    return s;
  }

  const ground::GroundTask& task_;
  std::unordered_map<std::string, ground::AtomId> atoms_;
  std::unordered_map<std::string, ground::ActionId> actions_;
};

}  // namespace

ReadCertificate read_certificate(const ground::GroundTask& task, const pddl::SourceFile& file) {
  try {
    return {Reader(task).read(file), {}};
  } catch (const Mismatch& mismatch) {
    return {std::nullopt, mismatch.message};
  }
}

}  // namespace dartplan::validate
