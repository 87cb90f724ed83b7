#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "lexicon/lexicon.h"
#include "script/parse_script.h"
#include "source/diagnostic.h"
#include "source/source_file.h"
#include "source/span.h"

namespace mien {

// BML (Behavior Markup Language 1.0, and the dialects of AsapRealizer, Greta and SmartBody) turned
// into a mien script: the speech becomes the script's words, and every face, head and gaze
// behaviour an emblem anchored to the word its sync reference lands on. The result is the script
// text (what `mien convert FILE.xml -o OUT.mien` writes) and its parse, the same value the .mien
// parser yields, so checking, timing and scheduling need nothing of their own for BML.
// docs/bml.md lists what is realised, what is warned about, and how each behaviour is mapped.

// Where one piece of the realised script came from: an emblem from a behaviour element, a word
// from the speech text. Diagnostics of the realised script are moved back through these.
struct BmlOrigin {
    Span script;          // in BmlRealisation::script_file
    Span bml;             // in the BML file: the behaviour's start tag, or the word in the text
    std::string id;       // the behaviour's id (empty for words)
    std::string element;  // its local name: "faceLexeme", "head", "gaze", ... ("word" for words)
};

// One viseme of NVBG's and SmartBody's <lips viseme="Ih" start="0.17" end="0.31"/> lists, for a
// mouth that follows them instead of the speech's visemes (BmlOptions::lips).
struct BmlViseme {
    std::string label;   // as an ARPAbet phone ("IH", "B"), for the viseme table; empty: silence
    Span anchor;         // in script_file: the word or pause its times count from; empty: the end
    double start = 0.0;  // seconds after the anchor starts
    double end = 0.0;    // >= start
    Span bml;            // its viseme attribute's value in the BML
};

// When one beat of the realised script (a word or pause of the speech) starts and ends, in seconds
// from any origin: only differences are used.
struct BmlBeatTime {
    double start = 0.0;
    double end = 0.0;  // >= start
};

struct BmlOptions {
    // Read <lips> viseme lists into BmlRealisation::lips (the mouth follows them: `--lips bml`)
    // instead of warning that they are not realised.
    bool lips = false;
    // The times of the beats of a first realisation of the same file (BmlRealisation::beats,
    // in its order), from timing its script: then a <before>/<after> whose order depends on how
    // long the words take is decided by these times, and a behaviour held between two moments
    // of one word becomes a span over that word (its rise its own, its hold the rest). Empty, or
    // not one per beat: the words' times are not known (BmlRealisation::wants_beat_times).
    std::vector<BmlBeatTime> beat_times;
    // A recording of the file's speech and its alignment (file names in the BML file's folder):
    // the realised script says them as @audio and @timing, so the speech is timed and heard
    // from the recording. Empty: none (the speech is synthesised). bml_recording_beside finds
    // them by SmartBody's convention of a recording named as its BML.
    std::string audio;
    std::string timing;
};

struct BmlRealisation {
    SourceFilePtr bml_file;
    // The realised script; its path is the BML file's with ".mien" appended, which names no
    // file on disk: check diagnostics are moved back into the BML (located_in_bml).
    SourceFilePtr script_file;
    ScriptParse parse;                    // of script_file; valid when the XML was well-formed
    std::vector<Diagnostic> diagnostics;  // malformed XML, and what was not realised, in the BML
    std::vector<BmlOrigin> origins;       // in the order of the script
    std::vector<BmlViseme> lips;          // with BmlOptions::lips, in the order of the file
    // Where each beat of the speech (a word or a pause) is written in script_file, in the order
    // of the speech; an empty span for a beat that is not written (a pause no behaviour needs).
    std::vector<Span> beats;
    // True when something was placed without the words' times that they would place exactly (a
    // constraint whose order depends on them, a behaviour held within one word): realise again
    // with BmlOptions::beat_times from this realisation's timed script.
    bool wants_beat_times = false;

    bool well_formed = false;

    // Diagnostics of the realised script (its parse and check) located in the BML file instead:
    // at the behaviour that made the emblem, or the word. The message names the emblem.
    std::vector<Diagnostic> located_in_bml(std::vector<Diagnostic> script_diagnostics) const;
    // The origin of the emblem or word at `script_span`, or null.
    const BmlOrigin* origin_of(Span script_span) const;
};

// Realises the BML in `file` against `lexicon` (face lexemes are looked up by name, alias and
// meaning). Never throws; malformed XML is an error diagnostic with its location, everything that
// cannot be realised a warning naming the element with its line and column.
BmlRealisation realise_bml(const SourceFilePtr& file, const Lexicon& lexicon,
                           const BmlOptions& options = {});

// The recording beside a BML file, named as it is (SmartBody's pre-recorded voices pair
// `utt.bml` with `utt.wav`): of `turn.xml`, `turn.TextGrid`, `turn.srt` or `turn.vtt` (the first
// that `exists` says is there) as the timing, and `turn.wav` as the audio when there is a timing
// (mien does not align recordings itself). Names without their folder; empty when absent.
struct BmlRecording {
    std::string audio;
    std::string timing;
};
BmlRecording bml_recording_beside(std::string_view path,
                                  const std::function<bool(const std::string&)>& exists);

// True for names ending in .xml or .bml (any case).
bool has_bml_extension(std::string_view path);
// True when the file is to be read as BML: by its name (has_bml_extension), or by its text,
// which begins (after a byte order mark, blanks and XML comments) with "<?xml", "<bml", "<act"
// or "<fml-apml". A script cannot begin so: it would be spoken as markup.
bool is_bml_file(std::string_view path, std::string_view text);

}  // namespace mien
