#include "dartplan/pddl/source.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "dartplan/pddl/errors.hpp"

namespace dartplan::pddl {

std::shared_ptr<const SourceFile> SourceFile::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw FileError(path, std::string("cannot open file: ") + std::strerror(errno));
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw FileError(path, "cannot read file");
  return from_string(path, buffer.str());
}

std::shared_ptr<const SourceFile> SourceFile::from_string(std::string path, std::string text) {
  auto file = std::make_shared<SourceFile>();
  file->path = std::move(path);
  file->text = std::move(text);
  return file;
}

std::string_view SourceFile::line_text(std::uint32_t line) const {
  std::string_view rest = text;
  for (std::uint32_t i = 1; i < line; ++i) {
    const auto newline = rest.find('\n');
    if (newline == std::string_view::npos) return {};
    rest.remove_prefix(newline + 1);
  }
  const auto end = rest.find_first_of("\r\n");
  return rest.substr(0, end);
}

namespace {

std::string describe(const SourceLoc& loc, const std::string& message) {
  if (!loc.known()) return message;
  std::ostringstream out;
  out << loc.file->path << ':' << loc.line << ':' << loc.col << ": error: " << message;
  return out.str();
}

}  // namespace

InputError::InputError(const SourceLoc& loc, const std::string& message)
    : std::runtime_error(describe(loc, message)),
      path_(loc.file != nullptr ? loc.file->path : std::string()),
      line_(loc.line),
      col_(loc.col),
      message_(message),
      source_line_(loc.known() ? std::string(loc.file->line_text(loc.line)) : std::string()) {}

InputError::InputError(std::string path, const std::string& message)
    : std::runtime_error(path + ": error: " + message), path_(std::move(path)), message_(message) {}

}  // namespace dartplan::pddl
