#include "perform/speech_channel.h"

#include <algorithm>

#include "speech/viseme_table.h"

namespace mien {
namespace {

// The speech channel: the coarticulated visemes, with a bilabial's closure made absolute. While
// p, b or m closes the lips, lip pressor rises to the closure and the openings (25, 26, 27) fall
// away; the blend rules' `override speech blend expression 25 26 27 when 24` then closes a mouth
// that an expression opened.
class LipSyncSource : public ChannelSource {
  public:
    explicit LipSyncSource(const LipSync& lip_sync) : lip_sync_(lip_sync) {}
    void add_to(Seconds t, AuFrame& frame) const override {
        const LipSyncFrame lip = lip_sync_.sample(t);
        AuFrame mouth = lip.mouth;
        const float open = 1.0f - lip.closure;
        for (int au : {25, 26, 27})
            mouth.set(au, Side::both, mouth.get(au, Side::both) * open);
        mouth.set(24, Side::both, std::max(mouth.get(24, Side::both), lip.closure));
        for (std::size_t i = 0; i < frame.left.size(); ++i) {
            frame.left[i] = std::min(1.0f, frame.left[i] + mouth.left[i]);
            frame.right[i] = std::min(1.0f, frame.right[i] + mouth.right[i]);
        }
    }

  private:
    const LipSync& lip_sync_;
};

std::string viseme_table_path() {
    return default_lexicon_directory() + "/speech/visemes.txt";
}

}  // namespace

bool add_speech(Staged& staged, std::shared_ptr<const SpeechTiming> timing, PerformCache& inputs) {
    if (!timing->phonemes.empty()) {
        const std::shared_ptr<const VisemeTableLoad> table = inputs.visemes(viseme_table_path());
        staged.add(table->diagnostics);
        if (!table->ok())
            return false;
        LipSyncBuild lip =
            build_lip_sync(timing->phonemes, timing->alphabet, table->table, timing->phoneme_file);
        staged.add(lip.diagnostics);
        auto lip_sync = std::make_shared<LipSync>(std::move(lip.lip_sync));
        staged.result.speech_source = std::make_shared<LipSyncSource>(*lip_sync);
        staged.result.lip_sync = std::move(lip_sync);
    }
    staged.result.speech = std::move(timing);
    return true;
}

}  // namespace mien
