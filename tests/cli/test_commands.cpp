// The command registry (cli/command.hpp): each spec's usage, written once, laid out for the
// top-level help's list and for the command's own --help.
#include <doctest/doctest.h>

#include <string>

#include "cli/command.hpp"

namespace rotconv::cli {

TEST_SUITE("commands") {
  TEST_CASE("a usage's marks break its lines in one place or the other") {
    // resample breaks differently in each, and its list leaves [options] out.
    const CommandSpec& resample = *find_command("resample");
    CHECK(usage_lines(resample, UsageFor::Help) ==
          "Usage: rotconv resample -f FORM [-t FORM[,FORM...]]\n"
          "                        (--fps F | --dt S | --count N | --times T[,T...]) [--method M]\n"
          "                        [options] [NUMBER...]");
    CHECK(usage_lines(resample, UsageFor::List) ==
          "  rotconv resample  -f FORM [-t FORM[,FORM...]] (--fps F | --dt S | --count N | --times T[,T...])\n"
          "                    [--method M] [NUMBER...]");
    // "\n" breaks both; the default command's name is in brackets.
    CHECK(usage_lines(*find_command("compose"), UsageFor::List).find("\n                    [--running]") !=
          std::string::npos);
    CHECK(usage_lines(*find_command("convert"), UsageFor::Help).starts_with("Usage: rotconv [convert] -f FORM "));
  }

  TEST_CASE("every usage: marks balanced, none left in the text shown") {
    for (const CommandSpec* c : commands()) {
      CAPTURE(c->name);
      int depth = 0;
      for (const char* p = c->usage; *p != '\0'; ++p) {
        depth += *p == '{' ? 1 : *p == '}' ? -1 : 0;
        CHECK((depth == 0 || depth == 1));
      }
      CHECK(depth == 0);
      for (const UsageFor where : {UsageFor::List, UsageFor::Help}) {
        const std::string text = usage_lines(*c, where);
        CHECK(text.find_first_of("{}~^") == std::string::npos);
        CHECK(text.find(" \n") == std::string::npos);
      }
    }
  }
}

}  // namespace rotconv::cli
