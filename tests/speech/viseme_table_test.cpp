#include "speech/viseme_table.h"

#include <gtest/gtest.h>

#include <set>

#include "speech/espeak_synthesizer.h"
#include "speech/synthesized_speech.h"
#include "speech/text_grid.h"
#include "support/espeak.h"

namespace mien {
namespace {

const std::string kTable = MIEN_SOURCE_DIR "/lexicon/speech/visemes.txt";

const VisemeTable& table() {
    static const VisemeTableLoad load = load_viseme_table(kTable);
    return load.table;
}

TEST(VisemeTable, ShippedTableLoadsClean) {
    const VisemeTableLoad load = load_viseme_table(kTable);
    EXPECT_TRUE(load.diagnostics.empty()) << format_diagnostics(load.diagnostics);
    EXPECT_GE(load.table.visemes().size(), 15u);
    EXPECT_EQ(load.table.visemes()[static_cast<std::size_t>(load.table.rest())].name, "rest");
}

TEST(VisemeTable, NormalisesStressLengthAndDiacritics) {
    EXPECT_EQ(normalise_phoneme("\xCB\x88"
                                "a\xCB\x90",
                                PhonemeAlphabet::ipa),
              "a");                                                        // ˈaː
    EXPECT_EQ(normalise_phoneme("t\xCA\xB0", PhonemeAlphabet::ipa), "t");  // tʰ
    EXPECT_EQ(normalise_phoneme("ah0", PhonemeAlphabet::arpabet), "AH");
    EXPECT_EQ(normalise_phoneme("IY1", PhonemeAlphabet::arpabet), "IY");
}

std::vector<std::string> names_of(std::string_view label, PhonemeAlphabet alphabet) {
    std::vector<int> indices;
    if (!table().map(label, alphabet, indices))
        return {"<unmapped>"};
    std::vector<std::string> names;
    for (int i : indices)
        names.push_back(table().visemes()[static_cast<std::size_t>(i)].name);
    return names;
}

TEST(VisemeTable, MapsBothAlphabetsAndSplitsDiphthongs) {
    using V = std::vector<std::string>;
    EXPECT_EQ(names_of("m", PhonemeAlphabet::ipa), V{"PP"});
    EXPECT_EQ(names_of("B", PhonemeAlphabet::arpabet), V{"PP"});
    EXPECT_EQ(names_of("a\xC9\xAA", PhonemeAlphabet::ipa), (V{"AA", "IH"}));  // aɪ
    EXPECT_EQ(names_of("AY1", PhonemeAlphabet::arpabet), (V{"AA", "IH"}));
    EXPECT_EQ(names_of("t\xCA\x83", PhonemeAlphabet::ipa), V{"CH"});  // tʃ listed whole
    EXPECT_EQ(names_of("", PhonemeAlphabet::ipa), V{"rest"});
    EXPECT_EQ(names_of("sil", PhonemeAlphabet::arpabet), V{"rest"});
    EXPECT_EQ(names_of("\xE2\x98\x83", PhonemeAlphabet::ipa), V{"<unmapped>"});  // a snowman
}

TEST(VisemeTable, BadTableIsDiagnosed) {
    const VisemeTableLoad load = parse_viseme_table(make_source(
        "v.txt",
        "viseme rest -\nviseme PP 24B dominanse=2\nviseme XX 3\nipa QQ p\nipa PP m m\nfoo\n"));
    ASSERT_EQ(load.diagnostics.size(), 5u) << format_diagnostics(load.diagnostics);
    EXPECT_EQ(
        format_diagnostic(load.diagnostics[0], {false, false}),
        "v.txt:2:15: error: bad viseme option 'dominanse=2'\n  hint: did you mean 'dominance'?\n");
    EXPECT_EQ(load.diagnostics[1].message, "unknown action unit 3");
    EXPECT_EQ(load.diagnostics[1].start(), (LineColumn{3, 11}));
    EXPECT_EQ(load.diagnostics[2].message, "unknown line kind 'foo'");
    EXPECT_EQ(load.diagnostics[3].message, "unknown viseme 'QQ'");
    EXPECT_EQ(load.diagnostics[4].message, "'m' is mapped twice");
    EXPECT_EQ(load.diagnostics[4].start(), (LineColumn{5, 10}));
}

// A reach past any mouth movement is refused at its option (fuzz_viseme_table found reach=8e78
// overflowing the conversion to milliseconds; tests/fuzz/regressions/viseme_table/).
TEST(VisemeTable, AReachBeyondTenSecondsIsRefused) {
    const VisemeTableLoad load = parse_viseme_table(make_source(
        "v.txt", "viseme rest -\nviseme PP 24B reach=8e78\nviseme AA 26 reach=10000\n"));
    ASSERT_EQ(load.diagnostics.size(), 1u) << format_diagnostics(load.diagnostics);
    EXPECT_EQ(load.diagnostics[0].start(), (LineColumn{2, 15}));
    EXPECT_NE(load.diagnostics[0].message.find("longer than any mouth movement"), std::string::npos)
        << load.diagnostics[0].message;
}

// A phonetically varied text per supported voice; every phoneme espeak-ng emits for it must have
// a viseme. A new voice joins the list once this passes for it.
struct VoiceText {
    const char* voice;
    const char* text;
};
constexpr VoiceText kVoiceTexts[] = {
    {"en",
     "The quick brown fox jumps over the lazy dog. Pack my box with five dozen liquor jugs! "
     "How vexingly quick daft zebras jump; the sixth sheik's sixth sheep is sick. "
     "Measure the pleasure of your vision, church bells ring, judge the thin bathers. "
     "Oil, boy, cow, now, ear, air, poor, fire, our, hour, bird, herd, cat, cut, cot, caught, "
     "put, boot, bait, beet, bit, bet, about, sofa, button, little, rhythm, uh-oh, yes."},
    {"en-us",
     "Water, butter, better; the merry marry Mary; caught cot; new tune duke; "
     "Jack's vivid zebra thinks the whale is huge. Fire, hour, pure, roses, wishes."},
    {"de",
     "Zwölf Boxkämpfer jagen Viktor quer über den großen Sylter Deich. Ich mache Bücher, "
     "ach, Nacht, Häuser, Eule, Pfeffer, Zange, Schiff, ökonomisch, Füße, Löwe."},
    {"fr",
     "Portez ce vieux whisky au juge blond qui fume. Un bon vin blanc, brun, le pain, "
     "la rue, le feu, l'œil, gagner, la huile, joie, chance, agneau, deux, peur."},
    {"nl",
     "Pa's wijze lynx bezag vroom het fikse aquaduct. Goedemorgen, hoe gaat het, "
     "huis, ui, reuk, dag, school, meisje, sjaal, eeuw, nieuw, leeuw."},
    {"es",
     "El veloz murciélago hindú comía feliz cardillo y kiwi. La cigüeña tocaba el "
     "saxofón detrás del palenque de paja. Niño, llave, perro, pero, jamón, cacahuete."},
    {"it",
     "Quel vituperabile xenofobo zelante assaggia il whisky ed esclama: alleluja! "
     "Gnocchi, figlio, scena, pizza, zero, chiesa, ghiaccio, cuore."},
};

TEST(VisemeTable, EveryPhonemeOfTheSupportedVoicesIsMapped) {
    REQUIRE_ESPEAK();
    for (const VoiceText& v : kVoiceTexts) {
        SpeechRequest request;
        request.text = v.text;
        request.voice = v.voice;
        request.ssml = false;
        const SynthesisResult result = EspeakSynthesizer::synthesize(request);
        ASSERT_TRUE(result.ok) << v.voice << ": " << result.error;
        std::set<std::string> unmapped;
        for (const PhonemeSegment& p : phoneme_segments(result.speech)) {
            std::vector<int> out;
            if (!table().map(p.label, PhonemeAlphabet::ipa, out))
                unmapped.insert(p.label);
        }
        std::string list;
        for (const std::string& u : unmapped)
            list += " '" + u + "'";
        EXPECT_TRUE(unmapped.empty()) << v.voice << " emits unmapped phonemes:" << list;
    }
}

TEST(VisemeTable, EveryPhoneOfTheSharedAlignmentsIsMapped) {
    const std::string dir = MIEN_SHARED_DIR "/data/textgrid/";
    for (const char* name :
         {"mfa_tests_acoustic_corpus.TextGrid", "mfa_tests_mfa_michael.TextGrid"}) {
        const TextGridRead read = read_text_grid(dir + name);
        if (!read.ok())
            GTEST_SKIP() << "../shared/data/textgrid absent";
        const AlignmentTier* phones = read.grid.phone_tier();
        ASSERT_NE(phones, nullptr) << name;
        std::vector<std::string> labels;
        for (const AlignedInterval& i : phones->intervals)
            labels.push_back(i.text);
        const PhonemeAlphabet alphabet = guess_alphabet(labels);
        for (const std::string& label : labels) {
            std::vector<int> out;
            EXPECT_TRUE(table().map(label, alphabet, out)) << name << ": '" << label << "'";
        }
    }
}

// The phone sets of Montreal Forced Aligner's English models, as they appear in its TextGrids:
// english_mfa (IPA, with aspiration, palatalisation, labialisation, syllabic and dental marks)
// and english_us_arpa (ARPAbet with stress digits, plus its silence and noise labels).
TEST(VisemeTable, EveryPhoneOfMfasEnglishModelsIsMapped) {
    const char* english_mfa[] = {
        "a",  "aj", "aw", "aː", "b",  "bʲ", "c",   "cʰ",  "cʷ", "d",  "dʒ", "dʲ", "d̪",  "e",
        "ej", "f",  "fʲ", "fʷ", "h",  "i",  "iː",  "j",   "k",  "kʰ", "kʷ", "l",  "m",  "mʲ",
        "m̩",  "n",  "n̩",  "o",  "ow", "p",  "pʰ",  "pʲ",  "pʷ", "s",  "t",  "tʃ", "tʰ", "tʲ",
        "tʷ", "t̪",  "u",  "uː", "v",  "vʲ", "vʷ",  "w",   "z",  "æ",  "ç",  "ð",  "ŋ",  "ɐ",
        "ɑ",  "ɑː", "ɒ",  "ɒː", "ɔ",  "ɔj", "ə",   "əw",  "ɚ",  "ɛ",  "ɛː", "ɜ",  "ɜː", "ɝ",
        "ɟ",  "ɟʷ", "ɡ",  "ɡʷ", "ɪ",  "ɫ",  "ɫ̩",   "ɲ",   "ɹ",  "ɾ",  "ɾʲ", "ɾ̃",  "ʃ",  "ʉ",
        "ʉː", "ʊ",  "ʎ",  "ʒ",  "ʔ",  "θ",  "spn", "sil", ""};
    for (const char* phone : english_mfa) {
        std::vector<int> out;
        EXPECT_TRUE(table().map(phone, PhonemeAlphabet::ipa, out)) << "'" << phone << "'";
    }
    const char* english_us_arpa[] = {
        "AA0", "AA1", "AA2", "AE1", "AH0", "AH1", "AO1", "AW1", "AY1", "B",   "CH",  "D",  "DH",
        "EH1", "ER0", "ER1", "EY1", "F",   "G",   "HH",  "IH0", "IH1", "IY0", "IY1", "JH", "K",
        "L",   "M",   "N",   "NG",  "OW0", "OW1", "OY1", "P",   "R",   "S",   "SH",  "T",  "TH",
        "UH1", "UW0", "UW1", "V",   "W",   "Y",   "Z",   "ZH",  "sil", "sp",  "spn", ""};
    for (const char* phone : english_us_arpa) {
        std::vector<int> out;
        EXPECT_TRUE(table().map(phone, PhonemeAlphabet::arpabet, out)) << "'" << phone << "'";
    }
}

TEST(VisemeTable, GuessesTheAlphabet) {
    EXPECT_EQ(guess_alphabet({"AH0", "B", ""}), PhonemeAlphabet::arpabet);
    EXPECT_EQ(guess_alphabet({"m", "\xC9\x91"}), PhonemeAlphabet::ipa);
    // An aligner's labels for noise and silence decide nothing: one `spn` (lower case) among
    // ARPAbet phones used to make the whole tier IPA, and every phone unknown (issue 14).
    EXPECT_EQ(guess_alphabet({"DH", "IH1", "S", "spn", "sil", "sp", "", "<unk>", "AH0"}),
              PhonemeAlphabet::arpabet);
    EXPECT_EQ(guess_alphabet({"spn", "sil"}), PhonemeAlphabet::arpabet);
    // By majority: a stray upper-case label in an IPA tier does not turn it.
    EXPECT_EQ(guess_alphabet({"\xC9\xB9", "a", "t", "N", "spn", "\xC9\x99"}), PhonemeAlphabet::ipa);
}

}  // namespace
}  // namespace mien
