#include "dartplan/io/diagnostics.hpp"

#include <string>

namespace dartplan::io {

namespace {

// At most this many characters of a source line or a message are echoed (a 1 MB identifier
// is not repeated to the terminal).
constexpr std::size_t kEchoLimit = 160;

// The offending line, indented, and a caret under the column; a long line only around the
// column, control bytes as '?'.
std::string quote_line(std::string line, std::uint32_t col) {
  if (line.size() > kEchoLimit) {
    const std::size_t from = col > kEchoLimit / 2 ? col - kEchoLimit / 2 : 0;
    line = (from > 0 ? "..." : "") + line.substr(from, kEchoLimit) + (from + kEchoLimit < line.size() ? "..." : "");
    col = static_cast<std::uint32_t>(col - from + (from > 0 ? 3 : 0));
  }
  for (char& c : line) {
    if (static_cast<unsigned char>(c) < 0x20 && c != '\t') c = '?';
  }
  std::string text = "  " + line + "\n  ";
  // Keep tabs so the caret lines up under the same column as in the source line.
  for (std::uint32_t i = 1; i < col && i - 1 < line.size(); ++i) text += line[i - 1] == '\t' ? '\t' : ' ';
  return text + "^\n";
}

}  // namespace

std::string format_diagnostic(const pddl::InputError& error) {
  std::string text = error.what();
  if (text.size() > 2 * kEchoLimit) text = text.substr(0, 2 * kEchoLimit) + "...";
  if (error.line() == 0) return text + "\n";
  return text + "\n" + quote_line(error.source_line(), error.col());
}

std::string format_warning(const pddl::SourceLoc& loc, const std::string& message) {
  if (!loc.known()) return "warning: " + message + "\n";
  return loc.file->path + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.col) + ": warning: " + message +
         "\n" + quote_line(std::string(loc.file->line_text(loc.line)), loc.col);
}

}  // namespace dartplan::io
