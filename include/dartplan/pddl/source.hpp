#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace dartplan::pddl {

// The text of one input file. Parsed structures keep a shared_ptr to it so that every
// SourceLoc they hold stays valid.
struct SourceFile {
  std::string path;
  std::string text;

  // Inputs larger than this are refused (a railway problem of 1000 trains is about 3 MB).
  static constexpr std::size_t kMaxInputBytes = std::size_t{64} << 20;

  // Reads a file, or standard input for "-"; throws InputError (no location) if it cannot be
  // read, is a directory or a device, or is larger than kMaxInputBytes.
  static std::shared_ptr<const SourceFile> load(const std::string& path);
  static std::shared_ptr<const SourceFile> from_string(std::string path, std::string text);

  // The text of 1-based line `line`, without its newline ("" past the end).
  std::string_view line_text(std::uint32_t line) const;
};

// A position in a source file: 1-based line and column (column counts bytes).
struct SourceLoc {
  const SourceFile* file = nullptr;
  std::uint32_t line = 0;
  std::uint32_t col = 0;

  bool known() const { return file != nullptr && line > 0; }
};

}  // namespace dartplan::pddl
