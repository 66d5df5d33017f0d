# Documentation tests: the man page and the shell completions against the tool (its --help
# and core::form_spellings()). Included from tests/CMakeLists.txt with add_subdirectory(docs).
# They need bash, groff-base, mandoc, jq, bash-completion, zsh, fish and parallel (Debian packages);
# a test whose program is missing fails and names the package (docs/parallel skips without
# parallel, unless ROTCONV_REQUIRE_PARALLEL=1).

set(docs_tests
  options             # every option of --help in the man page and the completion files
  forms               # every FORM spelling in the completion files and the man page
  man_lint            # groff -ww and mandoc -Tlint say nothing
  man_examples        # the man page's EXAMPLES print what it says
  readme_examples     # so does the README's tour
  readme_quickstart   # the README's first command, as root without sudo and as a user with it
  completion_bash     # bash, with bash-completion and without
  completion_zsh      # zsh, compinit in a pseudo terminal
  completion_fish     # fish, complete -C
  generated           # completions/ and the man page's OPTIONS are what rotconv --generate writes
  parallel            # the README's GNU parallel recipes write what one process writes
)
foreach(t ${docs_tests})
  string(REPLACE "_" "-" name ${t})
  add_test(NAME docs/${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_${t}.sh $<TARGET_FILE:rotconv> ${CMAKE_SOURCE_DIR})
  set_tests_properties(docs/${name} PROPERTIES TIMEOUT 300 LABELS docs)
endforeach()
# Without GNU parallel (and without ROTCONV_REQUIRE_PARALLEL=1) the parallel test skips.
set_tests_properties(docs/parallel PROPERTIES SKIP_RETURN_CODE 77)
# The quick start builds the rotconv target from scratch once (in a copy of the tree): the
# longest test, so ctest -j starts it first (COST), not last.
set_tests_properties(docs/readme-quickstart PROPERTIES TIMEOUT 900 COST 1000)
set_tests_properties(docs/parallel docs/completion-bash docs/completion-zsh docs/completion-fish docs/options
                     PROPERTIES COST 100)
