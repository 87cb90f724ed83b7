#pragma once

#include <chrono>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "facs/facs_code.h"
#include "source/diagnostic.h"

namespace mien {

enum class PhonemeAlphabet { ipa, arpabet };

// A mouth shape: the action units a sound articulates, and how strongly it holds its shape
// against its neighbours in coarticulation.
struct Viseme {
    std::string name;
    std::vector<AuActivation> targets;     // intensities 0..1
    double dominance = 1.0;                // relative weight in the Cohen-Massaro blend
    bool closure = false;                  // must close the lips (p b m)
    std::chrono::milliseconds reach{100};  // how far either side of its core its influence goes
};

// The data of lexicon/speech/visemes.txt: visemes and the phonemes of each alphabet that make
// them. Immutable once loaded.
class VisemeTable {
  public:
    const std::vector<Viseme>& visemes() const { return visemes_; }
    int rest() const { return rest_; }
    int find_viseme(std::string_view name) const;

    // The visemes of one phoneme label, in order (a diphthong gives two). False when the label,
    // once stress, length and diacritics are stripped, is not in the table. An empty label or a
    // pause symbol gives the rest viseme.
    bool map(std::string_view label, PhonemeAlphabet alphabet, std::vector<int>& out) const;

    friend struct VisemeTableLoader;

  private:
    std::vector<Viseme> visemes_;
    std::map<std::string, std::vector<int>, std::less<>> ipa_;
    std::map<std::string, std::vector<int>, std::less<>> arpabet_;
    int rest_ = 0;
};

struct VisemeTableLoad {
    VisemeTable table;
    std::vector<Diagnostic> diagnostics;
    bool ok() const { return !has_errors(diagnostics); }
};

VisemeTableLoad parse_viseme_table(const SourceFilePtr& file);
VisemeTableLoad load_viseme_table(const std::string& path);

// The label without stress marks, length marks and combining diacritics ("ˈaː" -> "a"); ARPAbet
// labels also lose their stress digits and are upper-cased ("ah0" -> "AH").
std::string normalise_phoneme(std::string_view label, PhonemeAlphabet alphabet);

// The alphabet of one tier's phone labels, by majority: a label written as ARPAbet is one to
// three upper-case letters and a stress digit at most ("AH0", "NG"); one with a non-ASCII
// character or a lower-case letter is IPA ("ɹ", "tʲ", "a"). Labels that are neither (an
// aligner's "spn", "sil", "<unk>", a bracketed noise, digits) take no part, so one `spn` among
// ARPAbet phones leaves the tier ARPAbet. ARPAbet when no label decides.
PhonemeAlphabet guess_alphabet(const std::vector<std::string>& labels);

}  // namespace mien
