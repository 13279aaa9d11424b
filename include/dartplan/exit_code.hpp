#pragma once

// The process exit codes of `dartplan`, in one place. Only main() returns them.

namespace dartplan {

enum class ExitCode : int {
  kOk = 0,           // success: the check passed, a plan was found, the plan is valid
  kInputError = 1,   // a malformed or unsupported input file, or a file that cannot be read
  kUsageError = 2,   // wrong command-line arguments
  kUnsolvable = 3,   // proven that no plan exists
  kNoPlanInLimits = 4,  // no plan within the time or memory limit
  kPlanRejected = 5,    // internal error: the planner's own plan failed validation
  kInvalidPlan = 6,     // `validate`: the given plan is not valid; `check-proof`: the certificate proves nothing
  kInternalError = 70,  // a bug: an unexpected exception
};

constexpr int to_int(ExitCode code) { return static_cast<int>(code); }

}  // namespace dartplan
