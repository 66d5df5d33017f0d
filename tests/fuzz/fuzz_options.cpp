// The option parser: argv from the fuzzer (NUL-separated words). A command line that parses
// is run, with its positional numbers or an empty standard input.
#include <cstdint>
#include <string>
#include <vector>

#include "cli/options.hpp"
#include "fuzz_support.hpp"

using namespace rotconv;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> words = {"rotconv"};
  std::string word;
  for (std::size_t i = 0; i < size && words.size() < 64; ++i) {
    if (data[i] == 0) {
      words.push_back(word);
      word.clear();
    } else {
      word += static_cast<char>(data[i]);
    }
  }
  if (!word.empty()) words.push_back(word);
  std::vector<const char*> argv;
  for (const auto& w : words) argv.push_back(w.c_str());
  cli::ParseOutcome outcome = cli::parse_command_line(static_cast<int>(argv.size()), argv.data());
  if (!outcome.run) {
    if (outcome.status != 0 && outcome.status != 2) std::abort();
    if (outcome.status == 2 && outcome.err.empty()) std::abort();  // every usage error says why
    return 0;
  }
  outcome.config.sample_limit = 2000;
  if (!outcome.config.input.empty() && outcome.config.input != "-") return 0;  // no files
  fuzz::run(outcome.config, nullptr, 0);
  return 0;
}
