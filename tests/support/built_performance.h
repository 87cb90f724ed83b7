#pragma once

#include <gtest/gtest.h>

#include "schedule/performance.h"

namespace mien::test {

// The performance a valid draft builds; a refused draft fails the test, saying why, and gives
// an empty performance.
inline Performance built(PerformanceDraft draft) {
    PerformanceBuild build = Performance::build(std::move(draft));
    EXPECT_TRUE(build.ok()) << format_diagnostics(build.diagnostics);
    return build.ok() ? std::move(*build.performance) : Performance{};
}

}  // namespace mien::test
