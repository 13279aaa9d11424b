#include <stdexcept>

#include "dartplan/encodings/encoding.hpp"
#include "../causal/causal_encoding.hpp"
#include "../parallel/parallel_encoding.hpp"
#include "../sequential/sequential_encoding.hpp"

namespace dartplan::encodings {

std::vector<std::string> encoding_names() { return {"parallel", "sequential", "causal"}; }

std::unique_ptr<Encoding> make_encoding(const std::string& name, const ground::GroundTask& task, z3::context& context,
                                        z3::solver& solver, const EncodingOptions& options) {
  if (name == "parallel") return std::make_unique<ParallelEncoding>(task, context, solver, options);
  if (name == "sequential") return std::make_unique<SequentialEncoding>(task, context, solver, options);
  if (name == "causal") return std::make_unique<CausalEncoding>(task, context, solver, options);
  throw std::invalid_argument("unknown encoding '" + name + "' (known: parallel, sequential, causal)");
}

}  // namespace dartplan::encodings
