#include "dartplan/io/diagnostics.hpp"

#include <string>

namespace dartplan::io {

std::string format_diagnostic(const pddl::InputError& error) {
  std::string text = error.what();
  if (error.line() == 0) return text + "\n";
  text += "\n";
  const std::string& line = error.source_line();
  text += "  " + line + "\n  ";
  // Keep tabs so the caret lines up under the same column as in the source line.
  for (std::uint32_t i = 1; i < error.col() && i - 1 < line.size(); ++i) {
    text += line[i - 1] == '\t' ? '\t' : ' ';
  }
  text += "^\n";
  return text;
}

}  // namespace dartplan::io
