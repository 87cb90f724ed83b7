#include "script/parse_script.h"

#include <gtest/gtest.h>

namespace mien {
namespace {

ScriptParse parse(std::string text) {
    return parse_script(make_source("t.mien", std::move(text)));
}

std::vector<std::string> words_of(const ScriptParse& p) {
    std::vector<std::string> out;
    for (const Word& w : p.script.words)
        out.emplace_back(p.script.text(w));
    return out;
}

std::string first_error(const ScriptParse& p) {
    if (p.diagnostics.empty())
        return "(none)";
    const Diagnostic& d = p.diagnostics.front();
    const LineColumn at = d.start();
    return std::to_string(at.line) + ":" + std::to_string(at.column) + " " + d.message;
}

TEST(ParseScript, EmptyScriptIsEmpty) {
    const ScriptParse p = parse("");
    EXPECT_TRUE(p.diagnostics.empty());
    EXPECT_TRUE(p.script.words.empty());
    EXPECT_TRUE(p.script.emblems.empty());
}

TEST(ParseScript, WordsKeepTheirPunctuationAsByteCounts) {
    const ScriptParse p = parse("Hello, (dear) \"friend\"... don't  go!\n");
    ASSERT_TRUE(p.diagnostics.empty()) << first_error(p);
    EXPECT_EQ(words_of(p),
              (std::vector<std::string>{"Hello,", "(dear)", "\"friend\"...", "don't", "go!"}));
    const Script& s = p.script;
    EXPECT_EQ(s.bare_text(s.words[0]), "Hello");
    EXPECT_EQ(s.trailing_punctuation(s.words[0]), ",");
    EXPECT_EQ(s.leading_punctuation(s.words[1]), "(");
    EXPECT_EQ(s.bare_text(s.words[1]), "dear");
    EXPECT_EQ(s.trailing_punctuation(s.words[2]), "\"...");
    EXPECT_EQ(s.bare_text(s.words[3]), "don't");  // an inner apostrophe is part of the word
    EXPECT_EQ(s.words[4].span, (Span{33, 36}));
}

TEST(ParseScript, UnicodePunctuationAndText) {
    const ScriptParse p = parse("«Ça va…» ¿Qué? “Yes”—");
    ASSERT_TRUE(p.diagnostics.empty()) << first_error(p);
    const Script& s = p.script;
    ASSERT_EQ(s.words.size(), 4u);
    EXPECT_EQ(s.leading_punctuation(s.words[0]), "«");
    EXPECT_EQ(s.bare_text(s.words[1]), "va");
    EXPECT_EQ(s.trailing_punctuation(s.words[1]), "…»");
    EXPECT_EQ(s.leading_punctuation(s.words[2]), "¿");
    EXPECT_EQ(s.bare_text(s.words[3]), "Yes");
    EXPECT_EQ(s.trailing_punctuation(s.words[3]), "”—");
}

TEST(ParseScript, EscapesMakeBracesAndHashesText) {
    const ScriptParse p = parse("a \\{b\\} \\#1 c\\\\d");
    ASSERT_TRUE(p.diagnostics.empty()) << first_error(p);
    const Script& s = p.script;
    ASSERT_EQ(s.words.size(), 4u);
    EXPECT_TRUE(s.emblems.empty());
    EXPECT_EQ(s.spoken_text(s.words[1]), "{b}");
    EXPECT_EQ(s.spoken_text(s.words[2]), "#1");
    EXPECT_EQ(s.spoken_text(s.words[3]), "c\\d");
    EXPECT_FALSE(s.words[0].has_escapes);
    EXPECT_TRUE(s.words[1].has_escapes);
}

TEST(ParseScript, CommentsStartAtLineStartOrAfterBlanks) {
    const ScriptParse p = parse("# a comment\nC#4 is a note # and this a comment\n  # indented\n");
    ASSERT_TRUE(p.diagnostics.empty()) << first_error(p);
    EXPECT_EQ(words_of(p), (std::vector<std::string>{"C#4", "is", "a", "note"}));
}

TEST(ParseScript, PointEmblemRecordsTheNextWord) {
    const ScriptParse p = parse("Hi {smile} there");
    ASSERT_TRUE(p.diagnostics.empty()) << first_error(p);
    ASSERT_EQ(p.script.emblems.size(), 1u);
    const Emblem& e = p.script.emblems[0];
    EXPECT_EQ(e.kind, EmblemKind::open);
    EXPECT_EQ(e.head_kind, HeadKind::name);
    EXPECT_EQ(p.script.head(e), "smile");
    EXPECT_EQ(e.span, (Span{3, 10}));
    EXPECT_EQ(e.head_span, (Span{4, 9}));
    EXPECT_EQ(e.next_word, 1u);
}

TEST(ParseScript, AnEmblemSeparatesWords) {
    const ScriptParse p = parse("Hel{blink}lo");
    ASSERT_TRUE(p.diagnostics.empty()) << first_error(p);
    EXPECT_EQ(words_of(p), (std::vector<std::string>{"Hel", "lo"}));
    EXPECT_EQ(p.script.emblems[0].next_word, 1u);
}

TEST(ParseScript, ClosePauseAndFacsHeads) {
    const ScriptParse p = parse("{/smile} {pause} {pause 250ms} {1+2+5B} {R12A+R14A} {AU6} {/1+2}");
    ASSERT_TRUE(p.diagnostics.empty()) << first_error(p);
    const auto& e = p.script.emblems;
    ASSERT_EQ(e.size(), 7u);
    EXPECT_EQ(e[0].kind, EmblemKind::close);
    EXPECT_EQ(p.script.head(e[0]), "smile");
    EXPECT_EQ(e[1].kind, EmblemKind::pause);
    EXPECT_EQ(e[1].head_kind, HeadKind::keyword);
    const auto pause = p.script.modifiers_of(e[2]);
    ASSERT_EQ(pause.size(), 1u);
    EXPECT_EQ(pause[0].kind, ModifierKind::bare_duration);
    EXPECT_DOUBLE_EQ(pause[0].time.count(), 250.0);
    EXPECT_EQ(e[3].head_kind, HeadKind::facs_code);
    EXPECT_EQ(p.script.head(e[3]), "1+2+5B");
    EXPECT_EQ(e[4].head_kind, HeadKind::facs_code);
    EXPECT_EQ(e[5].head_kind, HeadKind::facs_code);
    EXPECT_EQ(e[6].kind, EmblemKind::close);
    EXPECT_EQ(e[6].head_kind, HeadKind::facs_code);
}

TEST(ParseScript, Modifiers) {
    const ScriptParse p = parse("{ surprise 80% ~2s +200ms -0.1s L C 1.5s }");
    ASSERT_TRUE(p.diagnostics.empty()) << first_error(p);
    const auto m = p.script.modifiers_of(p.script.emblems.at(0));
    ASSERT_EQ(m.size(), 7u);
    EXPECT_EQ(m[0].kind, ModifierKind::intensity_percent);
    EXPECT_DOUBLE_EQ(m[0].percent, 80.0);
    EXPECT_EQ(m[1].kind, ModifierKind::duration);
    EXPECT_DOUBLE_EQ(m[1].time.count(), 2000.0);
    EXPECT_EQ(m[2].kind, ModifierKind::shift);
    EXPECT_DOUBLE_EQ(m[2].time.count(), 200.0);
    EXPECT_DOUBLE_EQ(m[3].time.count(), -100.0);
    EXPECT_EQ(m[4].kind, ModifierKind::side);
    EXPECT_EQ(m[4].side, Side::left);
    EXPECT_EQ(m[5].kind, ModifierKind::intensity_letter);
    EXPECT_EQ(m[5].letter, 'C');
    EXPECT_EQ(m[6].kind, ModifierKind::bare_duration);
    EXPECT_EQ(p.script.text(m[2].span), "+200ms");
}

TEST(ParseScript, ParagraphBreaksCollapseAndNeedTextOnBothSides) {
    const ScriptParse p = parse("\n\nOne.\n\n  \n# note\n\nTwo.\n\n\n");
    ASSERT_TRUE(p.diagnostics.empty()) << first_error(p);
    ASSERT_EQ(p.script.paragraph_breaks.size(), 1u);
    EXPECT_EQ(p.script.paragraph_breaks[0].next_word, 1u);
    EXPECT_EQ(p.script.paragraph_breaks[0].span.begin, 7u);
}

TEST(ParseScript, Directives) {
    const ScriptParse p =
        parse("@voice en-us 160wpm 50   # comment\n  @audio \"my take.wav\"\n@idle off\nHi @me");
    ASSERT_TRUE(p.diagnostics.empty()) << first_error(p);
    const auto& d = p.script.directives;
    ASSERT_EQ(d.size(), 3u);
    EXPECT_EQ(d[0].name, "voice");
    ASSERT_EQ(d[0].arguments.size(), 3u);
    EXPECT_EQ(d[0].arguments[1].text, "160wpm");
    EXPECT_EQ(d[0].span, (Span{0, 22}));
    EXPECT_EQ(d[1].arguments[0].text, "my take.wav");
    EXPECT_TRUE(d[1].arguments[0].quoted);
    EXPECT_EQ(words_of(p), (std::vector<std::string>{"Hi", "@me"}));  // '@' mid-line is text
}

TEST(ParseScript, CrlfAndByteOrderMark) {
    const ScriptParse p = parse("\xEF\xBB\xBFHello {smile}\r\n\r\nThere.\r\n");
    ASSERT_TRUE(p.diagnostics.empty()) << first_error(p);
    EXPECT_EQ(words_of(p), (std::vector<std::string>{"Hello", "There."}));
    EXPECT_EQ(p.script.paragraph_breaks.size(), 1u);
}

// Old Mac files end lines with a lone CR: a leading comment ends there (it swallowed the whole
// script), a blank line is a paragraph break, and a directive ends at its line.
TEST(ParseScript, ALoneCrEndsALine) {
    const ScriptParse p = parse("# comment\r@voice en\rHello {smile}\r\rThere.\r");
    ASSERT_TRUE(p.diagnostics.empty()) << first_error(p);
    EXPECT_EQ(words_of(p), (std::vector<std::string>{"Hello", "There."}));
    EXPECT_EQ(p.script.paragraph_breaks.size(), 1u);
    ASSERT_EQ(p.script.directives.size(), 1u);
    EXPECT_EQ(p.script.directives[0].arguments.size(), 1u);
    // An emblem ends on its line, as with LF.
    const ScriptParse open = parse("{smile\rthere");
    ASSERT_FALSE(open.diagnostics.empty());
    EXPECT_EQ(open.diagnostics[0].message, "missing '}' at the end of the emblem");
}

TEST(ParseScript, RecoversAndReportsEveryBadEmblemOnALine) {
    const ScriptParse p = parse("a {} b {smile 80 c {/} d } e {nod}");
    ASSERT_EQ(p.diagnostics.size(), 4u);
    EXPECT_EQ(first_error(p), "1:3 empty emblem");
    EXPECT_EQ(p.diagnostics[1].message, "an emblem cannot contain '{'");
    EXPECT_EQ(p.diagnostics[2].message, "expected the name of the span to close after '/'");
    EXPECT_EQ(p.diagnostics[3].message, "unmatched '}'");
    // What is well formed is kept.
    EXPECT_EQ(words_of(p), (std::vector<std::string>{"a", "b", "d", "e"}));
    ASSERT_EQ(p.script.emblems.size(), 1u);
    EXPECT_EQ(p.script.head(p.script.emblems[0]), "nod");
}

TEST(ParseScript, MissingCloseBraceNamesTheOpening) {
    const ScriptParse p = parse("Hello {smile there.\nNext line.");
    ASSERT_EQ(p.diagnostics.size(), 1u);
    const Diagnostic& d = p.diagnostics[0];
    EXPECT_EQ(d.message, "missing '}' at the end of the emblem");
    EXPECT_EQ(d.span, (Span{19, 19}));
    ASSERT_EQ(d.related.size(), 1u);
    EXPECT_EQ(d.related[0].span, (Span{6, 7}));
    EXPECT_EQ(words_of(p), (std::vector<std::string>{"Hello", "Next", "line."}));
}

TEST(ParseScript, BinaryGarbageIsOneErrorPerRun) {
    const ScriptParse p = parse("ok \xFF\xFE\xFD ok");
    ASSERT_EQ(p.diagnostics.size(), 1u);
    EXPECT_EQ(p.diagnostics[0].message, "invalid UTF-8 byte 0xFF in the text");
    EXPECT_EQ(p.diagnostics[0].span, (Span{3, 6}));
}

TEST(ParseScript, TooManyErrorsAreCapped) {
    std::string text;
    for (int i = 0; i < 1000; ++i)
        text += "} ";
    const ScriptParse p = parse(text);
    ASSERT_EQ(p.diagnostics.size(), 201u);
    EXPECT_EQ(p.diagnostics.back().message, "too many syntax errors: 800 more not shown");
}

TEST(ParseScript, NullFileGivesAnEmptyScript) {
    const ScriptParse p = parse_script(nullptr);
    EXPECT_TRUE(p.script.words.empty());
    EXPECT_TRUE(p.diagnostics.empty());
}

TEST(ParseScript, ItemsComeInSourceOrder) {
    const ScriptParse p = parse("{a} one\n\n{b} two {c}");
    const std::vector<ItemRef> items = script_items(p.script);
    std::vector<ItemKind> kinds;
    for (const ItemRef& i : items)
        kinds.push_back(i.kind);
    EXPECT_EQ(kinds,
              (std::vector<ItemKind>{ItemKind::emblem, ItemKind::word, ItemKind::paragraph_break,
                                     ItemKind::emblem, ItemKind::word, ItemKind::emblem}));
}

}  // namespace
}  // namespace mien
