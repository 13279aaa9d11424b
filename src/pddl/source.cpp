#include "dartplan/pddl/source.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>

#include "dartplan/pddl/errors.hpp"

namespace dartplan::pddl {

namespace {

// Reads at most kMaxInputBytes (and one more, to see that there is more).
std::string read_capped(std::istream& in, const std::string& path, std::size_t expected_size = 0) {
  std::string text;
  text.reserve(std::min(expected_size, SourceFile::kMaxInputBytes) + 1);  // no doubling of a large file
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > SourceFile::kMaxInputBytes) {
      throw FileError(path, "larger than the input limit of " + std::to_string(SourceFile::kMaxInputBytes >> 20) + " MB");
    }
  }
  if (in.bad()) throw FileError(path, std::string("cannot read file: ") + std::strerror(errno));
  return text;
}

}  // namespace

std::shared_ptr<const SourceFile> SourceFile::load(const std::string& path) {
  if (path == "-") return from_string("<stdin>", read_capped(std::cin, "<stdin>"));
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) throw FileError(path, std::string("cannot open file: ") + std::strerror(errno));
  // A pipe (`<(command)`) is read like a file; a directory or a device (/dev/zero) is not.
  if (S_ISDIR(info.st_mode)) throw FileError(path, "is a directory, not a file");
  if (!S_ISREG(info.st_mode) && !S_ISFIFO(info.st_mode)) throw FileError(path, "not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, std::string("cannot open file: ") + std::strerror(errno));
  return from_string(path, read_capped(in, path, S_ISREG(info.st_mode) ? static_cast<std::size_t>(info.st_size) : 0));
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
