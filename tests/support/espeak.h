#pragma once

// The guard for tests that need espeak-ng's voice data: without it they are skipped, with the
// reason, instead of failing on a machine that lacks an optional package.

#include <gtest/gtest.h>

#include "speech/espeak_synthesizer.h"

// Skips the running test when espeak-ng cannot speak (a statement: `REQUIRE_ESPEAK();`).
#define REQUIRE_ESPEAK()                                    \
    do {                                                    \
        if (!::mien::EspeakSynthesizer::available())        \
            GTEST_SKIP() << "espeak-ng data not installed"; \
    } while (false)
