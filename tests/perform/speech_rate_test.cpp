// A script spoken at two rates: the schedule follows the speech, so every instance stays on its
// words and moves with them (docs/scheduling.md: emblems are anchored to words, not to times).
#include <gtest/gtest.h>

#include "perform/perform.h"
#include "speech/espeak_synthesizer.h"
#include "support/espeak.h"

namespace mien {
namespace {

// TEXT performed as the script NAME, from memory: it names no file of its own.
PerformResult load(const std::string& name, const std::string& text) {
    return perform_source(make_source(name, text));
}

TEST(SpeechRate, TwoRatesScaleTheSchedule) {
    REQUIRE_ESPEAK();
    const std::string body =
        "{smile} We will see you all tomorrow morning, {surprise} then we can talk about "
        "{happy} everything that happened {/happy} at the river. {frown} Not now.\n";
    const PerformResult slow = load("slow_rate.mien", "@idle off\n@rate 110wpm\n" + body);
    const PerformResult fast = load("fast_rate.mien", "@idle off\n@rate 220wpm\n" + body);
    ASSERT_TRUE(slow.ok()) << format_diagnostics(slow.diagnostics);
    ASSERT_TRUE(fast.ok()) << format_diagnostics(fast.diagnostics);
    ASSERT_TRUE(slow.speech && fast.speech);

    const Timeline& ts = slow.performance.timeline();
    const Timeline& tf = fast.performance.timeline();
    ASSERT_EQ(ts.words.size(), tf.words.size());
    const double ratio = ts.words.back().end.count() / tf.words.back().end.count();
    EXPECT_GT(ratio, 1.6);
    EXPECT_LT(ratio, 2.4);

    const auto a = slow.performance.instances();
    const auto b = fast.performance.instances();
    ASSERT_EQ(a.size(), 4u);
    ASSERT_EQ(b.size(), a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        SCOPED_TRACE(a[i].name);
        ASSERT_EQ(a[i].first_word, b[i].first_word);
        ASSERT_EQ(a[i].last_word, b[i].last_word);
        // The anchor word moves with the rate...
        const Seconds anchor_slow = ts.words[a[i].first_word].start;
        const Seconds anchor_fast = tf.words[b[i].first_word].start;
        if (a[i].first_word > 0) {
            EXPECT_NEAR(anchor_slow / anchor_fast, ratio, 0.35);
        }
        // ...and the instance keeps its place relative to it: the same lead before the word
        // (the scheduler's fixed 120 ms, clamped at 0 for the first word).
        EXPECT_NEAR((a[i].envelope.start - anchor_slow).count(),
                    (b[i].envelope.start - anchor_fast).count(),
                    a[i].first_word == 0 ? 0.13 : 1e-9);
    }
    // The span holds its apex over its words at either rate: its apex lasts about `ratio` as
    // long when spoken slowly.
    const ExpressionInstance& happy_slow = a[2];
    const ExpressionInstance& happy_fast = b[2];
    ASSERT_EQ(happy_slow.name, "happy");
    const double apex_slow =
        (happy_slow.envelope.apex_end - happy_slow.envelope.apex_start).count();
    const double apex_fast =
        (happy_fast.envelope.apex_end - happy_fast.envelope.apex_start).count();
    EXPECT_NEAR(apex_slow / apex_fast, ratio, 0.5);
}

}  // namespace
}  // namespace mien
