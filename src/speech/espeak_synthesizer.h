#pragma once

#include <string>
#include <vector>

#include "speech/synthesized_speech.h"

namespace mien {

struct SpeechVoice {
    std::string name;                    // espeak-ng's voice name ("English (Great Britain)")
    std::string identifier;              // file path inside espeak-ng-data/voices ("gmw/en")
    std::vector<std::string> languages;  // "en-gb", "en"
};

struct SpeechRequest {
    std::string text;  // UTF-8; SSML allowed (mien places emblems as <mark name="..."/>)
    bool ssml = true;
    std::string voice = "en";  // a voice name, identifier or language
    int rate_wpm = 175;        // espeak-ng accepts 80..450
    int pitch = 50;            // 0..100, 50 is the voice's normal pitch
    // Synthesise in a child process, so that the result does not depend on what was spoken
    // before (see EspeakSynthesizer). False only to measure what that costs: speaking in this
    // process changes what every later utterance sounds like.
    bool isolated = true;
};

struct SynthesisResult {
    bool ok = false;
    SynthesizedSpeech speech;
    std::string error;  // why synthesis failed ("unknown voice 'xx'"), when !ok
};

// libespeak-ng in synchronous (retrieval) mode: the audio comes back with WORD, SENTENCE, MARK
// and PHONEME events at their audio positions. espeak-ng keeps global state, so calls are
// serialised inside; the first call initialises the library. Deterministic: the same request
// gives the same samples and events, in one process and across processes, because each
// utterance is spoken by a forked child from the initialised-but-silent state (espeak-ng 1.51
// carries state from one utterance to the next that no API call resets).
class EspeakSynthesizer {
  public:
    // True when libespeak-ng found its data (espeak-ng-data) and can speak.
    static bool available();
    static int sample_rate();
    static std::vector<SpeechVoice> voices();
    // True when `voice` names an installed voice by name, identifier or language.
    static bool has_voice(const std::string& voice);

    static SynthesisResult synthesize(const SpeechRequest& request);
};

}  // namespace mien
