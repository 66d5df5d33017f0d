// `rotconv --generate WHAT` (cli/generate.cpp): complete-bash, complete-zsh, complete-fish (the
// files of completions/) or man-options (the OPTIONS section of man/rotconv.1), made from the
// option table; nothing for another WHAT.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace rotconv::cli {

std::optional<std::string> generate(std::string_view what);

// The words generate() takes, for its message.
inline constexpr const char* kGenerateWhat = "complete-bash, complete-zsh, complete-fish or man-options";

}  // namespace rotconv::cli
