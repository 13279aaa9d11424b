#include "arguments.hpp"

#include <cctype>
#include <iostream>

#include "commands.hpp"

namespace po = boost::program_options;

namespace dartplan::cli {

std::optional<po::variables_map> parse_command_line(const std::vector<std::string>& args,
                                                    const po::options_description& options, const CommandLine& line) {
  po::options_description hidden;
  po::positional_options_description positional;
  for (const char* file : line.files) {
    hidden.add_options()(file, po::value<std::string>());
    positional.add(file, 1);
  }
  po::options_description all;
  all.add(options).add(hidden);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
  po::notify(vm);
  if (vm.count("help") != 0U) {
    std::cout << "Usage: dartplan " << line.command << " " << line.usage << "\n\n" << line.description << "\n\n"
              << options;
    return std::nullopt;
  }
  // "ground needs a DOMAIN and a PROBLEM file"
  std::string needed;
  bool missing = false;
  for (std::size_t i = 0; i < line.files.size(); ++i) {
    missing = missing || vm.count(line.files[i]) == 0U;
    std::string name = line.files[i];
    for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    needed += (i == 0 ? "" : i + 1 == line.files.size() ? " and " : ", ") + std::string("a ") + name;
  }
  if (missing) throw UsageError(std::string(line.command) + " needs " + needed + " file");
  return vm;
}

}  // namespace dartplan::cli
