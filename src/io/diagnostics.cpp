#include "dartplan/io/diagnostics.hpp"

#include <string>

namespace dartplan::io {

namespace {

// The offending line, indented, and a caret under the column.
std::string quote_line(const std::string& line, std::uint32_t col) {
  std::string text = "  " + line + "\n  ";
  // Keep tabs so the caret lines up under the same column as in the source line.
  for (std::uint32_t i = 1; i < col && i - 1 < line.size(); ++i) text += line[i - 1] == '\t' ? '\t' : ' ';
  return text + "^\n";
}

}  // namespace

std::string format_diagnostic(const pddl::InputError& error) {
  const std::string text = error.what();
  if (error.line() == 0) return text + "\n";
  return text + "\n" + quote_line(error.source_line(), error.col());
}

std::string format_warning(const pddl::SourceLoc& loc, const std::string& message) {
  if (!loc.known()) return "warning: " + message + "\n";
  return loc.file->path + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.col) + ": warning: " + message +
         "\n" + quote_line(std::string(loc.file->line_text(loc.line)), loc.col);
}

}  // namespace dartplan::io
