// Linked into rotconv_reference alone (tests/CMakeLists.txt): forces the reference routes
// (io/number.hpp, reference_paths()) before main() runs, so that the golden cases can compare
// the fast routes' whole output with theirs. The rotconv program has no way to turn them on.
#include "io/number.hpp"

namespace {
[[maybe_unused]] const bool forced = (rotconv::io::force_reference_paths(), true);
}  // namespace
