#include "speech/espeak_synthesizer.h"

#include <espeak-ng/speak_lib.h>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <mutex>

#include "source/ascii_case.h"

namespace mien {
namespace {

std::mutex& espeak_mutex() {
    static std::mutex mutex;
    return mutex;
}

// Filled by the callback during one espeak_Synth call; guarded by espeak_mutex().
SynthesizedSpeech* g_target = nullptr;
// In a synthesis child: samples go straight to this file instead of into g_target, so that the
// child touches no fresh memory for them (on this VM each fresh page costs ~14 us).
int g_sample_file = -1;
bool g_sample_file_failed = false;

bool write_all(int fd, const void* data, std::size_t size);

// Records from a synthesis child: a tag byte, a 64-bit byte count, the bytes.
constexpr char kSamplesRecord = 'S';
constexpr char kResultRecord = 'R';

bool write_record(int fd, char tag, const void* data, std::size_t size) {
    char header[1 + sizeof(std::uint64_t)];
    header[0] = tag;
    const std::uint64_t n = size;
    std::memcpy(header + 1, &n, sizeof n);
    return write_all(fd, header, sizeof header) && write_all(fd, data, size);
}

// Samples on their way to the file, written in large records: espeak-ng hands over a few
// kilobytes at a time, and a system call for each costs more than the copy.
constexpr std::size_t kChunk = std::size_t(1) << 16;  // samples
short g_chunk[kChunk];
std::size_t g_chunk_used = 0;

void flush_samples() {
    if (g_chunk_used > 0 && !g_sample_file_failed &&
        !write_record(g_sample_file, kSamplesRecord, g_chunk, g_chunk_used * sizeof(short)))
        g_sample_file_failed = true;
    g_chunk_used = 0;
}

int collect(short* wav, int count, espeak_EVENT* events) {
    if (!g_target)
        return 1;
    if (wav && count > 0) {
        if (g_sample_file >= 0) {
            for (int i = 0; i < count;) {
                const std::size_t n =
                    std::min<std::size_t>(kChunk - g_chunk_used, std::size_t(count - i));
                std::memcpy(g_chunk + g_chunk_used, wav + i, n * sizeof(short));
                g_chunk_used += n;
                i += static_cast<int>(n);
                if (g_chunk_used == kChunk)
                    flush_samples();
            }
        } else {
            g_target->samples.insert(g_target->samples.end(), wav, wav + count);
        }
    }
    for (espeak_EVENT* e = events; e && e->type != espeakEVENT_LIST_TERMINATED; ++e) {
        SpeechEvent event;
        event.at = std::chrono::milliseconds(e->audio_position);
        // espeak-ng counts text positions from 1.
        event.text_position = std::max(0, e->text_position - 1);
        event.length = e->length;
        switch (e->type) {
            case espeakEVENT_WORD:
                event.kind = SpeechEventKind::word;
                break;
            case espeakEVENT_SENTENCE:
                event.kind = SpeechEventKind::sentence;
                break;
            case espeakEVENT_END:
                event.kind = SpeechEventKind::clause_end;
                break;
            case espeakEVENT_MARK:
                event.kind = SpeechEventKind::mark;
                event.name = e->id.name ? e->id.name : "";
                break;
            case espeakEVENT_PHONEME: {
                event.kind = SpeechEventKind::phoneme;
                const char* s = e->id.string;
                event.name.assign(s, strnlen(s, sizeof e->id.string));
                break;
            }
            default:
                continue;
        }
        g_target->events.push_back(std::move(event));
    }
    return 0;
}

// Initialises once; returns the sample rate, or a value <= 0 when espeak-ng has no data.
int initialise_locked() {
    static int rate = [] {
        const int r =
            espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr,
                              espeakINITIALIZE_PHONEME_EVENTS | espeakINITIALIZE_PHONEME_IPA |
                                  espeakINITIALIZE_DONT_EXIT);
        if (r > 0)
            espeak_SetSynthCallback(collect);
        return r;
    }();
    return rate;
}

std::vector<SpeechVoice> read_voices_locked() {
    std::vector<SpeechVoice> voices;
    const espeak_VOICE** list = espeak_ListVoices(nullptr);
    for (const espeak_VOICE** v = list; v && *v; ++v) {
        SpeechVoice voice;
        voice.name = (*v)->name ? (*v)->name : "";
        voice.identifier = (*v)->identifier ? (*v)->identifier : "";
        // `languages` is a sequence of (priority byte, NUL-terminated name), ended by a 0 byte.
        for (const char* p = (*v)->languages; p && *p;) {
            ++p;  // priority
            const std::string language = p;
            if (!language.empty())
                voice.languages.push_back(language);
            p += language.size() + 1;
        }
        voices.push_back(std::move(voice));
    }
    return voices;
}

// espeak_ListVoices reads every voice file (some 300 opens); the installed voices do not change
// while mien runs, so they are read once.
const std::vector<SpeechVoice>& list_voices_locked() {
    static const std::vector<SpeechVoice> voices = read_voices_locked();
    return voices;
}

bool matches(const SpeechVoice& voice, const std::string& wanted) {
    const std::string w = lower_ascii(wanted);
    if (lower_ascii(voice.name) == w || lower_ascii(voice.identifier) == w)
        return true;
    const auto slash = voice.identifier.rfind('/');
    if (slash != std::string::npos && lower_ascii(voice.identifier.substr(slash + 1)) == w)
        return true;
    return std::any_of(voice.languages.begin(), voice.languages.end(),
                       [&](const std::string& l) { return lower_ascii(l) == w; });
}

// Generously more samples than the text will make: reserved address space that is never touched
// costs nothing, while growing a vector of samples copies it into fresh pages each time.
std::size_t expected_samples(const SpeechRequest& request, int rate) {
    // About 15 characters a second at 175 wpm; slower rates take longer.
    const double seconds = request.text.size() / 15.0 * 175.0 / std::max(80, request.rate_wpm);
    return static_cast<std::size_t>(std::min(2.0 * seconds * rate + rate, 5e8));
}

// Speaks in this process. espeak-ng's wave generator keeps state from one utterance to the next
// in function-local statics (the pitch flutter's phase, the gain control, the cycle count) that
// neither espeak_Initialize nor espeak_Terminate resets, so the same text comes out a few samples
// and milliseconds different each time.
SynthesisResult synthesize_locked(const SpeechRequest& request, const std::string& voice_name,
                                  int rate) {
    SynthesisResult result;
    if (espeak_SetVoiceByName(voice_name.c_str()) != EE_OK) {
        result.error = "unknown voice '" + request.voice + "'";
        return result;
    }
    espeak_SetParameter(espeakRATE, std::clamp(request.rate_wpm, 80, 450), 0);
    espeak_SetParameter(espeakPITCH, std::clamp(request.pitch, 0, 100), 0);

    result.speech.sample_rate = rate;
    if (g_sample_file < 0)
        result.speech.samples.reserve(expected_samples(request, rate));
    g_target = &result.speech;
    unsigned flags = espeakCHARS_UTF8;
    if (request.ssml)
        flags |= espeakSSML;
    // Synchronous mode returns when the text is spoken; espeak_Synchronize is for the playing
    // modes (and never returns once espeak-ng has been terminated and initialised again).
    const espeak_ERROR status = espeak_Synth(request.text.c_str(), request.text.size() + 1, 0,
                                             POS_CHARACTER, 0, flags, nullptr, nullptr);
    g_target = nullptr;
    if (status != EE_OK) {
        result.error = "espeak-ng failed to synthesise the text";
        return result;
    }
    result.ok = true;
    return result;
}

// The result of one synthesis as bytes, to come back from the child process.
class ResultWriter {
  public:
    void put(const void* data, std::size_t size) {
        bytes_.append(static_cast<const char*>(data), size);
    }
    template <typename T>
    void put(T value) {
        put(&value, sizeof value);
    }
    void put_string(const std::string& s) {
        put(static_cast<std::uint64_t>(s.size()));
        put(s.data(), s.size());
    }
    const std::string& bytes() const { return bytes_; }

  private:
    std::string bytes_;
};

class ResultReader {
  public:
    explicit ResultReader(const std::string& bytes) : bytes_(bytes) {}
    bool get(void* data, std::size_t size) {
        if (bytes_.size() - at_ < size)
            return false;
        std::memcpy(data, bytes_.data() + at_, size);
        at_ += size;
        return true;
    }
    template <typename T>
    bool get(T& value) {
        return get(&value, sizeof value);
    }
    bool get_string(std::string& s) {
        std::uint64_t size = 0;
        if (!get(size) || bytes_.size() - at_ < size)
            return false;
        s.assign(bytes_.data() + at_, size);
        at_ += size;
        return true;
    }
    bool done() const { return at_ == bytes_.size(); }

  private:
    const std::string& bytes_;
    std::size_t at_ = 0;
};

// Everything but the samples, which the child has written as they came.
std::string serialise(const SynthesisResult& result) {
    ResultWriter w;
    w.put(static_cast<std::uint8_t>(result.ok));
    w.put_string(result.error);
    w.put(static_cast<std::int32_t>(result.speech.sample_rate));
    w.put(static_cast<std::uint64_t>(result.speech.events.size()));
    for (const SpeechEvent& e : result.speech.events) {
        w.put(static_cast<std::uint8_t>(e.kind));
        w.put(static_cast<std::int64_t>(e.at.count()));
        w.put(static_cast<std::int32_t>(e.text_position));
        w.put(static_cast<std::int32_t>(e.length));
        w.put_string(e.name);
    }
    return w.bytes();
}

bool deserialise(const std::string& bytes, SynthesisResult& result) {
    ResultReader r(bytes);
    std::uint8_t ok = 0;
    std::int32_t sample_rate = 0;
    std::uint64_t count = 0;
    if (!r.get(ok) || !r.get_string(result.error) || !r.get(sample_rate) || !r.get(count) ||
        count > bytes.size())
        return false;
    result.ok = ok != 0;
    result.speech.sample_rate = sample_rate;
    result.speech.events.resize(count);
    for (SpeechEvent& e : result.speech.events) {
        std::uint8_t kind = 0;
        std::int64_t at = 0;
        std::int32_t position = 0, length = 0;
        if (!r.get(kind) || !r.get(at) || !r.get(position) || !r.get(length) ||
            !r.get_string(e.name))
            return false;
        e.kind = static_cast<SpeechEventKind>(kind);
        e.at = std::chrono::milliseconds(at);
        e.text_position = position;
        e.length = length;
    }
    return r.done();
}

// Moves all `size` bytes through `fd` with ::read or ::write, resuming after signals and
// partial transfers; false on an error or an early end.
template <typename Byte, typename Transfer>
bool transfer_all(int fd, Byte* bytes, std::size_t size, Transfer transfer) {
    std::size_t done = 0;
    while (done < size) {
        const ssize_t n = transfer(fd, bytes + done, size - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        done += static_cast<std::size_t>(n);
    }
    return true;
}

bool write_all(int fd, const void* data, std::size_t size) {
    return transfer_all(fd, static_cast<const char*>(data), size, ::write);
}

bool read_all(int fd, void* data, std::size_t size) {
    return transfer_all(fd, static_cast<char*>(data), size, ::read);
}

// Reads the child's records into `result`; false when they stop short or make no sense.
bool read_records(int fd, SynthesisResult& result) {
    for (;;) {
        char header[1 + sizeof(std::uint64_t)];
        if (!read_all(fd, header, sizeof header))
            return false;
        std::uint64_t size = 0;
        std::memcpy(&size, header + 1, sizeof size);
        if (header[0] == kSamplesRecord && size % sizeof(std::int16_t) == 0) {
            auto& samples = result.speech.samples;
            const std::size_t at = samples.size();
            samples.resize(at + size / sizeof(std::int16_t));
            if (!read_all(fd, samples.data() + at, size))
                return false;
        } else if (header[0] == kResultRecord && size < (std::uint64_t(1) << 32)) {
            std::string bytes(size, '\0');
            std::vector<std::int16_t> samples = std::move(result.speech.samples);
            if (!read_all(fd, bytes.data(), size) || !deserialise(bytes, result))
                return false;
            result.speech.samples = std::move(samples);
            return true;
        } else {
            return false;
        }
    }
}

// Speaks in a child process forked from this one, whose espeak-ng has been initialised but has
// never spoken: every utterance starts from that same state, so the same request gives the same
// samples and events each time, in this process and in any other. The child writes its records
// into an in-memory file that this process reads once the child is done: through a pipe, the
// child would wait for this process to be scheduled each time the pipe filled, which on a busy
// machine cost more than the synthesis (docs/performance.md, "Speech").
SynthesisResult synthesize_in_child(const SpeechRequest& request, const std::string& voice_name,
                                    int rate) {
    SynthesisResult result;
    const int file = ::memfd_create("mien-speech", MFD_CLOEXEC);
    if (file < 0) {
        result.error = std::string("cannot start speech synthesis: ") + std::strerror(errno);
        return result;
    }
    const pid_t child = ::fork();
    if (child < 0) {
        ::close(file);
        result.error = std::string("cannot start speech synthesis: ") + std::strerror(errno);
        return result;
    }
    if (child == 0) {
        // Only this thread exists here; _exit skips the parent's atexit handlers and buffers.
        int status = 1;
        try {
            g_sample_file = file;
            const SynthesisResult spoken = synthesize_locked(request, voice_name, rate);
            flush_samples();
            const std::string bytes = serialise(spoken);
            if (!g_sample_file_failed &&
                write_record(file, kResultRecord, bytes.data(), bytes.size()))
                status = 0;
        } catch (...) {
        }
        ::_exit(status);
    }
    int status = 0;
    while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
    bool complete = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (complete) {
        // The child's writes moved the file offset it shares with this process.
        const off_t size = ::lseek(file, 0, SEEK_CUR);
        complete = size > 0 && ::lseek(file, 0, SEEK_SET) == 0;
        if (complete) {
            result.speech.samples.reserve(static_cast<std::size_t>(size) / sizeof(std::int16_t));
            complete = read_records(file, result);
        }
    }
    ::close(file);
    if (!complete) {
        result = {};
        result.error = "espeak-ng's synthesis process failed";
    }
    return result;
}

}  // namespace

bool EspeakSynthesizer::available() {
    std::lock_guard lock(espeak_mutex());
    return initialise_locked() > 0;
}

int EspeakSynthesizer::sample_rate() {
    std::lock_guard lock(espeak_mutex());
    return std::max(0, initialise_locked());
}

std::vector<SpeechVoice> EspeakSynthesizer::voices() {
    std::lock_guard lock(espeak_mutex());
    if (initialise_locked() <= 0)
        return {};
    return list_voices_locked();
}

bool EspeakSynthesizer::has_voice(const std::string& voice) {
    const auto all = voices();
    return std::any_of(all.begin(), all.end(),
                       [&](const SpeechVoice& v) { return matches(v, voice); });
}

SynthesisResult EspeakSynthesizer::synthesize(const SpeechRequest& request) {
    std::lock_guard lock(espeak_mutex());
    SynthesisResult result;
    const int rate = initialise_locked();
    if (rate <= 0) {
        result.error = "espeak-ng could not find its data (install espeak-ng-data)";
        return result;
    }
    // Prefer an exact voice match (name, identifier, language) over espeak-ng's own guessing.
    std::string voice_name;
    for (const SpeechVoice& v : list_voices_locked()) {
        if (matches(v, request.voice)) {
            voice_name = v.identifier.empty() ? v.name : v.identifier;
            break;
        }
    }
    if (voice_name.empty()) {
        result.error = "unknown voice '" + request.voice + "'";
        return result;
    }
    if (!request.isolated)
        return synthesize_locked(request, voice_name, rate);
    return synthesize_in_child(request, voice_name, rate);
}

}  // namespace mien
