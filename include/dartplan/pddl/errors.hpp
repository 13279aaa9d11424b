#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "dartplan/pddl/source.hpp"

namespace dartplan::pddl {

// An error in an input file. It copies what it needs from the source (path, position, the
// offending line) so that it outlives the SourceFile it points into.
class InputError : public std::runtime_error {
 public:
  InputError(const SourceLoc& loc, const std::string& message);
  // An error about a whole file (it cannot be read, say), with no position in it.
  InputError(std::string path, const std::string& message);

  const std::string& path() const { return path_; }
  std::uint32_t line() const { return line_; }
  std::uint32_t col() const { return col_; }
  const std::string& message() const { return message_; }
  const std::string& source_line() const { return source_line_; }

 private:
  std::string path_;
  std::uint32_t line_ = 0;
  std::uint32_t col_ = 0;
  std::string message_;
  std::string source_line_;
};

// One type per kind of mistake, so tests and callers can tell them apart.
class FileError : public InputError { using InputError::InputError; };
class SyntaxError : public InputError { using InputError::InputError; };
class UnexpectedEndOfFile : public SyntaxError { using SyntaxError::SyntaxError; };
class UnbalancedParenthesis : public SyntaxError { using SyntaxError::SyntaxError; };
class UnknownRequirement : public InputError { using InputError::InputError; };
class UnsupportedFeature : public InputError { using InputError::InputError; };
class UndefinedType : public InputError { using InputError::InputError; };
class UndefinedPredicate : public InputError { using InputError::InputError; };
class UndefinedFunction : public InputError { using InputError::InputError; };
class UndefinedObject : public InputError { using InputError::InputError; };
class UndefinedVariable : public InputError { using InputError::InputError; };
class UndefinedAction : public InputError { using InputError::InputError; };
class ArityMismatch : public InputError { using InputError::InputError; };
class TypeMismatch : public InputError { using InputError::InputError; };
class DuplicateDeclaration : public InputError { using InputError::InputError; };
class DomainMismatch : public InputError { using InputError::InputError; };
// `?duration` outside a durative action, `at start` in an instantaneous action, an untimed
// condition in a durative action, and the like.
class MisplacedConstruct : public InputError { using InputError::InputError; };

}  // namespace dartplan::pddl
