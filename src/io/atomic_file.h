// Writes a file so that it appears whole or not at all: the text goes to a temporary file beside
// the target, which is renamed over it once complete. A failure leaves no partial output.
#pragma once

#include <string>

namespace railsim {

// Throws std::runtime_error ("<path>: cannot write: <reason>") on failure.
void writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace railsim
