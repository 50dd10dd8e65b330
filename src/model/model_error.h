// The one exception a model file raises: a single line naming file, line, element and what was
// expected, for example
//   models/bad.urdf:12: <rail:spring_damper name="p11">: attribute 'stiffness' must be > 0, got
//   "-5"
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace railsim {

class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A piece of an input file for a message: quoted, on one line, at most 60 characters, anything
// unprintable (a binary file's bytes) shown as '?'.
inline std::string quoteInput(std::string_view text) {
  constexpr size_t kMax = 60;
  std::string quoted = "\"";
  for (size_t i = 0; i < text.size() && i < kMax; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    quoted += c >= 0x20 && c < 0x7f ? static_cast<char>(c) : '?';
  }
  return quoted + (text.size() > kMax ? "...\"" : "\"");
}

// A message on one line: a library's multi-line text (SimTK's exceptions) joined with single
// spaces, without leading or trailing ones.
inline std::string joinLines(std::string_view text) {
  std::string line;
  for (char c : text) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    if (c == ' ' && (line.empty() || line.back() == ' ')) continue;
    line += c;
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

}  // namespace railsim
