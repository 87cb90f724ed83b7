// The seed's `.exp` example must load verbatim and save back byte for byte, in each layout it
// can be written in: as printed in the report (inside braces, several pairs on one line), without
// the braces, and one key per line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "lexicon/entry_reader.h"
#include "lexicon/entry_writer.h"
#include "support/file_text.h"

namespace mien {
namespace {

namespace fs = std::filesystem;

struct Layouts {
    std::string braced;    // as the report prints it
    std::string unbraced;  // the same without the brace lines
    std::string per_line;  // header, then one key and value per line
};

// Builds the three layouts from the braced text, so that every layout holds the same tokens.
Layouts layouts_of(std::string braced) {
    Layouts l;
    l.braced = braced;
    const std::size_t open = braced.find('{');
    const std::size_t close = braced.rfind('}');
    l.unbraced = braced.substr(braced.find('\n', open) + 1, close - braced.find('\n', open) - 1);
    while (!l.unbraced.empty() && l.unbraced.front() == '\n')
        l.unbraced.erase(0, 1);

    std::istringstream words(l.unbraced);
    std::string word;
    std::vector<std::string> tokens;
    while (words >> word)
        tokens.push_back(word);
    l.per_line = tokens.at(0) + " " + tokens.at(1) + " " + tokens.at(2) + "\n";
    for (std::size_t i = 3; i + 1 < tokens.size(); i += 2) {
        l.per_line += tokens[i] + " " + tokens[i + 1] + "\n";
    }
    return l;
}

// The example block of the seed's section 4.2.2, read from the report itself (the report lives
// outside the repository, in ../shared).
std::optional<std::string> seed_example() {
    const fs::path path = fs::path(MIEN_SHARED_DIR) / "seed" / "facial-animation-report-2004.txt";
    if (!fs::exists(path))
        return std::nullopt;
    const std::string report = file_text(path);
    const std::size_t intro = report.find("Here is an example");
    if (intro == std::string::npos)
        return std::nullopt;
    const std::size_t open = report.find("\n{", intro);
    const std::size_t close = report.find("\n}", open);
    if (open == std::string::npos || close == std::string::npos)
        return std::nullopt;
    return report.substr(open + 1, close + 2 - open - 1) + "\n";
}

// An example of our own in the same form, so that the layouts are tested without ../shared.
constexpr const char* kOwnExample =
    "{\n"
    "\n"
    "FEM Expression File\n"
    "\n"
    "NAME Startled\n"
    "\n"
    "DURATION 800 ONSET 10 OFFSET 70 AU1 60 AU2 55 AU5 85\n"
    "\n"
    "AU26 40\n"
    "\n"
    "}\n";

void expect_round_trip(const std::string& text) {
    const EntryRead read = read_entry(make_source("example.exp", text));
    EXPECT_TRUE(read.diagnostics.empty()) << format_diagnostics(read.diagnostics);
    EXPECT_EQ(entry_text(read.entry), text);
}

void expect_layouts_round_trip(const std::string& braced) {
    const Layouts l = layouts_of(braced);
    {
        SCOPED_TRACE("braced");
        expect_round_trip(l.braced);
    }
    {
        SCOPED_TRACE("unbraced");
        expect_round_trip(l.unbraced);
    }
    {
        SCOPED_TRACE("one key per line");
        expect_round_trip(l.per_line);
    }
}

TEST(RoundTrip, OwnExampleInEveryLayout) {
    const Layouts l = layouts_of(kOwnExample);
    EXPECT_EQ(l.per_line,
              "FEM Expression File\nNAME Startled\nDURATION 800\nONSET 10\nOFFSET 70\nAU1 60\n"
              "AU2 55\nAU5 85\nAU26 40\n");
    EXPECT_EQ(l.unbraced.substr(0, 20), "FEM Expression File\n");
    expect_layouts_round_trip(kOwnExample);
}

TEST(RoundTrip, SeedExampleLoadsVerbatim) {
    const auto example = seed_example();
    if (!example)
        GTEST_SKIP() << "../shared/seed is absent: the seed's report is not available";
    for (const std::string& text : {layouts_of(*example).braced, layouts_of(*example).unbraced,
                                    layouts_of(*example).per_line}) {
        const EntryRead read = read_entry(make_source("scared.exp", text));
        ASSERT_TRUE(read.diagnostics.empty()) << format_diagnostics(read.diagnostics);
        const LexiconEntry& e = read.entry;
        EXPECT_EQ(e.name, "Scared");
        EXPECT_EQ(e.duration, std::chrono::milliseconds(1000));
        EXPECT_EQ(e.onset_percent, 5);
        EXPECT_EQ(e.offset_percent, 65);
        EXPECT_EQ(e.onset_time(), std::chrono::milliseconds(50));
        EXPECT_EQ(e.offset_time(), std::chrono::milliseconds(650));
        ASSERT_EQ(e.aus.size(), 4u);
        EXPECT_EQ(format_facs_code(e.aus), "1@89+5@88+18@66+27@59");
        EXPECT_EQ(e.aus[3].side, Side::both);
        EXPECT_DOUBLE_EQ(e.aus[3].intensity, 0.59);
    }
}

TEST(RoundTrip, SeedExampleSavesBackByteIdenticalInEveryLayout) {
    const auto example = seed_example();
    if (!example)
        GTEST_SKIP() << "../shared/seed is absent: the seed's report is not available";
    expect_layouts_round_trip(*example);
}

TEST(RoundTrip, SavedFileIsByteIdentical) {
    const auto example = seed_example();
    const std::string text = example ? *example : std::string(kOwnExample);
    const fs::path folder =
        fs::temp_directory_path() / ("mien-round-trip-" + std::to_string(::getpid()));
    fs::create_directories(folder);
    const fs::path path = folder / "scared.exp";
    std::ofstream(path, std::ios::binary) << text;

    const EntryRead read = read_entry_file(path.string());
    ASSERT_TRUE(read.ok());
    const auto failure = save_entry(read.entry, path.string());
    ASSERT_FALSE(failure) << failure->message;
    EXPECT_EQ(file_text(path), text);
    fs::remove_all(folder);
}

// Changing one value rewrites that token and nothing else, in every layout.
TEST(RoundTrip, ChangingAValueChangesOnlyThatToken) {
    const auto example = seed_example();
    const Layouts l = layouts_of(example ? *example : std::string(kOwnExample));
    for (const std::string& text : {l.braced, l.unbraced, l.per_line}) {
        const EntryRead read = read_entry(make_source("e.exp", text));
        ASSERT_TRUE(read.ok());
        LexiconEntry changed = read.entry;
        const AuActivation& second = changed.aus.at(1);
        changed.aus[1].intensity = 0.5;
        const std::string old_value = text.substr(second.begin, second.end - second.begin);
        const std::string key = old_value.substr(0, old_value.find(' '));

        std::string expected = text;
        const std::size_t value_at = second.begin + key.size() + 1;
        expected.replace(value_at, second.end - value_at, "50");
        EXPECT_EQ(entry_text(changed), expected);

        changed.duration = std::chrono::milliseconds(1250);
        const std::size_t duration_at = text.find("DURATION ") + 9;
        const std::size_t duration_end = text.find_first_of(" \n", duration_at);
        std::string expected_both = expected;
        expected_both.replace(duration_at, duration_end - duration_at, "1250");
        EXPECT_EQ(entry_text(changed), expected_both);
    }
}

}  // namespace
}  // namespace mien
