#pragma once

#include <boost/program_options.hpp>

#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"

namespace dartplan::cli {

// What every subcommand parses: its options and the input files it names by position.
struct CommandLine {
  const char* command;              // "ground"
  const char* usage;                // "DOMAIN PROBLEM [--stats] [--dump]"
  const char* description;          // paragraph(s) printed under the usage line by --help
  std::vector<const char*> files;   // positional names, in order: {"domain", "problem"}
};

// Parses `args`. With --help, prints the usage, the description and the options, and returns
// nullopt. Throws UsageError if a file is missing, boost::program_options errors on bad options.
std::optional<boost::program_options::variables_map> parse_command_line(
    const std::vector<std::string>& args, const boost::program_options::options_description& options,
    const CommandLine& line);

// A numeric option's value, checked against [low, high] when the command line is read: a
// usage error otherwise (Boost reads "-1" as a huge unsigned number, which this refuses too).
template <class T>
boost::program_options::typed_value<T>* ranged(const char* name, T low, T high) {
  return boost::program_options::value<T>()->notifier([name, low, high](const T& value) {
    if (value >= low && value <= high) return;
    std::ostringstream text;
    text << "--" << name << " must be between " << low << " and " << high;
    throw UsageError(text.str());
  });
}

}  // namespace dartplan::cli
