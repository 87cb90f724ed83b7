// The pipeline's inputs kept between runs: read once while their files are unchanged, read again
// when one changes.
#include "perform/perform_cache.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "perform/perform.h"
#include "support/espeak.h"
#include "support/scratch_folder.h"

namespace mien {
namespace {

namespace fs = std::filesystem;

struct Dictionary {
    test::ScratchFolder scratch;
    fs::path folder;
    explicit Dictionary(const std::string& name)
        : scratch(name), folder(scratch.folder("lexicon")) {
        for (const char* entry : {"smile.exp", "blink.exp"})
            fs::copy_file(fs::path(MIEN_SOURCE_DIR) / "lexicon" / entry, folder / entry);
        // Older than the cache's settle time, so that the first read is kept.
        std::this_thread::sleep_for(PerformCache::kSettle + std::chrono::milliseconds(20));
    }
};

PerformResult perform(const std::string& text, const Dictionary& dictionary, PerformCache& cache) {
    PerformRequest request;
    request.lexicon_directory = dictionary.folder.string();
    request.speech = false;
    const fs::path script = dictionary.folder.parent_path() / "cached.mien";
    return perform_source(make_source(script.string(), text), request, cache);
}

TEST(PerformCache, AnUnchangedDictionaryIsNotReadAgain) {
    const Dictionary dictionary("cache_unchanged");
    PerformCache cache;
    const PerformResult first = perform("@idle off\n{smile} Hello.\n", dictionary, cache);
    ASSERT_TRUE(first.ok()) << format_diagnostics(first.diagnostics);
    const PerformResult second =
        perform("@idle off\n{smile} Hello again, and again, and once more, my good old friend.\n",
                dictionary, cache);
    ASSERT_TRUE(second.ok()) << format_diagnostics(second.diagnostics);
    EXPECT_EQ(cache.reads().dictionaries, 1);
    EXPECT_EQ(cache.reads().rules, 1);
    EXPECT_EQ(first.lexicon, second.lexicon);  // the same dictionary, not a copy read again
    EXPECT_GT(second.performance.duration(), first.performance.duration());
}

TEST(PerformCache, AChangedDictionaryIsReadAgain) {
    const Dictionary dictionary("cache_changed");
    PerformCache cache;
    const std::string script = "@idle off\n{grin} Hello.\n";
    const PerformResult before = perform(script, dictionary, cache);
    EXPECT_FALSE(before.ok()) << "no entry 'grin' yet";
    EXPECT_EQ(cache.reads().dictionaries, 1);

    // A new entry file: the folder changed.
    const std::string entry =
        "FEM Expression File\nNAME grin\nDURATION 2000\nONSET 20\nOFFSET 80\nAU12 70\n";
    std::ofstream(dictionary.folder / "grin.exp") << entry;
    const PerformResult added = perform(script, dictionary, cache);
    EXPECT_TRUE(added.ok()) << format_diagnostics(added.diagnostics);
    EXPECT_EQ(cache.reads().dictionaries, 2);
    EXPECT_NE(added.lexicon, before.lexicon);

    // The entry rewritten in place, with the same size: its file's stamp changed.
    std::this_thread::sleep_for(PerformCache::kSettle + std::chrono::milliseconds(20));
    perform(script, dictionary, cache);  // kept now that the new file has settled
    const int reads = cache.reads().dictionaries;
    std::string rewritten = entry;
    rewritten.replace(rewritten.find("AU12 70"), 7, "AU12 40");
    std::ofstream(dictionary.folder / "grin.exp", std::ios::trunc) << rewritten;
    const PerformResult edited = perform(script, dictionary, cache);
    EXPECT_EQ(cache.reads().dictionaries, reads + 1);
    const LexiconEntry* grin = edited.lexicon->lexicon.find("grin");
    const LexiconEntry* old = added.lexicon->lexicon.find("grin");
    ASSERT_NE(grin, nullptr);
    ASSERT_NE(old, nullptr);
    ASSERT_EQ(grin->aus.size(), 1u);
    ASSERT_EQ(old->aus.size(), 1u);
    EXPECT_NEAR(old->aus[0].intensity, 0.70, 1e-9);
    EXPECT_NEAR(grin->aus[0].intensity, 0.40, 1e-9);
}

TEST(PerformCache, RulesAndVisemesAreReadOnceWhileUnchanged) {
    PerformCache cache;
    const auto a = cache.rules(default_blend_rules_path());
    const auto b = cache.rules(default_blend_rules_path());
    EXPECT_EQ(a, b);
    const std::string visemes = default_lexicon_directory() + "/speech/visemes.txt";
    const auto c = cache.visemes(visemes);
    const auto d = cache.visemes(visemes);
    EXPECT_EQ(c, d);
    EXPECT_TRUE(d->ok());
    EXPECT_EQ(cache.reads().rules, 1);
    EXPECT_EQ(cache.reads().viseme_tables, 1);
}

TEST(PerformCache, AFileJustWrittenIsNotKept) {
    // Written now: a second write within the same clock tick would keep its stamp, so the value
    // is read again next time, until the file has settled.
    const fs::path rules = fs::path(testing::TempDir()) / "cache_racy.rules";
    const auto written = std::chrono::steady_clock::now();
    std::ofstream(rules) << "cap 12 at 80%\n";
    PerformCache cache;
    cache.rules(rules.string());
    cache.rules(rules.string());
    if (std::chrono::steady_clock::now() - written < PerformCache::kSettle) {
        EXPECT_EQ(cache.reads().rules, 2);
    }
    std::this_thread::sleep_for(PerformCache::kSettle + std::chrono::milliseconds(20));
    const int reads = cache.reads().rules;
    cache.rules(rules.string());
    cache.rules(rules.string());
    EXPECT_EQ(cache.reads().rules, reads + 1);
    fs::remove(rules);
}

TEST(PerformCache, TheSameTextIsSpokenOnceAndTimedTheSame) {
    REQUIRE_ESPEAK();
    PerformCache cache;
    PerformRequest request;
    const auto spoken = [&](const std::string& text) {
        PerformResult result = perform_source(make_source("spoken.mien", text), request, cache);
        EXPECT_TRUE(result.ok()) << format_diagnostics(result.diagnostics);
        return result;
    };
    const PerformResult first = spoken("@idle off\nHello {smile} there, my friend.\n");
    EXPECT_EQ(cache.reads().syntheses, 1);
    // Only emblems changed: the same words are spoken, so the speech is not asked for again,
    // and the words keep their times though their places in the text moved.
    const PerformResult moved =
        spoken("@idle off\n{blink} Hello {nod 80%} there, my {smile} friend.\n");
    EXPECT_EQ(cache.reads().syntheses, 1);
    ASSERT_TRUE(first.speech && moved.speech);
    EXPECT_EQ(first.speech->speech.samples, moved.speech->speech.samples);
    const Timeline& a = first.speech->timeline;
    const Timeline& b = moved.speech->timeline;
    ASSERT_EQ(a.words.size(), b.words.size());
    for (std::size_t w = 0; w < a.words.size(); ++w) {
        EXPECT_EQ(a.words[w].start, b.words[w].start) << a.words[w].text;
        EXPECT_EQ(a.words[w].end, b.words[w].end) << a.words[w].text;
        EXPECT_NE(a.words[w].source, b.words[w].source) << "the new script's own spans";
    }
    // A word changed: spoken again.
    const PerformResult changed = spoken("@idle off\nHello {smile} there, my old friend.\n");
    EXPECT_EQ(cache.reads().syntheses, 2);
    ASSERT_TRUE(changed.speech);
    EXPECT_GT(changed.speech->speech.samples.size(), first.speech->speech.samples.size());
    // And a new voice setting is a new request.
    spoken("@voice en 200wpm\nHello {smile} there, my old friend.\n");
    EXPECT_EQ(cache.reads().syntheses, 3);
}

}  // namespace
}  // namespace mien
