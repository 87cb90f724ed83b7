#include "perform/source_check.h"

#include "blend/au_capture.h"
#include "blend/live_link_csv.h"
#include "perform/arkit_capture.h"
#include "perform/arkit_mapping.h"
#include "perform/speech_channel.h"
#include "perform/staged.h"
#include "schedule/script_performance.h"
#include "timing/recorded_speech.h"

namespace mien {

std::vector<Diagnostic> check_capture(const SourceFilePtr& file, const PerformRequest& request) {
    if (is_arkit_take(*file))
        return read_arkit_capture(file, default_arkit_mapping().mapping, request.capture)
            .diagnostics;
    return read_au_capture(file, request.capture).diagnostics;
}

std::vector<Diagnostic> check_recording(const CheckedScript& checked, const SourceFilePtr& script,
                                        PerformCache& inputs) {
    if (!checked.settings.audio && !checked.settings.timing)
        return {};
    RecordedTiming recorded =
        time_by_recording(script_speech_tokens(checked), checked.settings, script);
    Staged staged;
    staged.add(recorded.diagnostics);
    if (recorded.ok())
        add_speech(staged, std::make_shared<SpeechTiming>(std::move(recorded.timing)), inputs);
    return std::move(staged.result.diagnostics);
}

}  // namespace mien
