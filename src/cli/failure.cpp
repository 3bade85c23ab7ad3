#include "cli/failure.hpp"

#include <new>

#include "cli/common.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/core/memory.hpp"
#include "mfswarm/study/pipeline.hpp"

namespace mfswarm::cli {
using study::SolverDiverged;

int describe_failure(std::exception_ptr e, std::string& text) {
  try {
    std::rethrow_exception(e);
  } catch (const InputError& err) {
    text.clear();
    for (const Problem& p : err.problems()) text += "error: " + p.str() + '\n';
    text +=
        "mfswarm: " + std::to_string(err.problems().size()) + " problem(s); nothing was written\n";
    return kBadInput;
  } catch (const SolverDiverged& err) {
    text = std::string("error: ") + err.what() + '\n';
    return kDiverged;
  } catch (const std::bad_alloc&) {
    text = "error: " + out_of_memory_message() + "\n";
    return kFailure;
  } catch (const std::exception& err) {
    text = std::string("error: ") + err.what() + '\n';
    return kFailure;
  }
}

}  // namespace mfswarm::cli
