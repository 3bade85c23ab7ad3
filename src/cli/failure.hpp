#pragma once
// What a subcommand's failure prints and which exit code it gives (common.hpp's Exit), shared by
// main() and the ranks of an MPI job (which must all print and exit alike).
#include <exception>
#include <string>

namespace mfswarm::cli {

// The text to print on stderr (one or more lines, each ending in '\n') and the exit code for an
// exception thrown by a subcommand: InputError 2, SolverDiverged 3, any other exception 1 (a
// failed allocation with a message that names memory and the keys that set it).
int describe_failure(std::exception_ptr e, std::string& text);

}  // namespace mfswarm::cli
