#pragma once

// The encodings this build has. Each folder under encodings/ registers its class from its own
// CMakeLists.txt (`dartplan_add_encoding`, encodings/CMakeLists.txt), which generates the list
// below: adding an encoding edits nothing outside its folder. An encoding class provides
// `static constexpr const char* kName`, `static constexpr const char* kSummary` (a line for
// `--encoding`'s help) and `static Capabilities capabilities()`, and a constructor taking
// (task, context, solver, options).

#include <z3++.h>

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dartplan/encodings/encoding.hpp"

namespace dartplan::encodings {

using EncodingFactory = std::function<std::unique_ptr<Encoding>(const ground::GroundTask&, z3::context&, z3::solver&,
                                                                const EncodingOptions&)>;

struct EncodingInfo {
  std::string name;
  std::string summary;
  Capabilities capabilities;
  EncodingFactory make;

  bool supports(ground::TaskFeature feature) const;
};

// Every registered encoding, sorted by name.
const std::vector<EncodingInfo>& registered_encodings();
// nullptr for a name no encoding has.
const EncodingInfo* find_encoding(std::string_view name);
std::vector<std::string> encoding_names();

// The first registered encoding (by name) that expresses every construct of the task and of
// which `wanted` holds; nullptr if none.
const EncodingInfo* first_encoding_expressing(const ground::GroundTask& task,
                                              const std::function<bool(const EncodingInfo&)>& wanted);

// Throws UnsupportedTask naming every construct of the task the encoding does not express,
// where it is first used, and which encodings do.
void require_supported(const EncodingInfo& encoding, const ground::GroundTask& task);

// The encoding called `name` for this task, after require_supported; std::invalid_argument for
// an unknown name.
std::unique_ptr<Encoding> make_encoding(const std::string& name, const ground::GroundTask& task, z3::context& context,
                                        z3::solver& solver, const EncodingOptions& options);

// The registry entry of an encoding class (used by the generated list).
template <class E>
EncodingInfo describe_encoding() {
  return {E::kName, E::kSummary, E::capabilities(),
          [](const ground::GroundTask& task, z3::context& context, z3::solver& solver, const EncodingOptions& options) {
            return std::unique_ptr<Encoding>(std::make_unique<E>(task, context, solver, options));
          }};
}

}  // namespace dartplan::encodings
