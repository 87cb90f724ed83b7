#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mien {

// Mono 16-bit PCM audio, as espeak-ng makes it and as mien writes and plays it.
struct PcmAudio {
    int sample_rate = 22050;
    std::vector<std::int16_t> samples;
};

// Writes a RIFF/WAVE file; false with `error` on failure. Written to a temporary file and renamed,
// so a crash never leaves half a file under the final name.
bool write_wav(const std::string& path, const PcmAudio& audio, std::string& error);

// The sample rates read_wav accepts: telephone quality to the highest studio rate. Outside them
// a header is damaged (a rate of 1 Hz, or 2^31), not a recording.
inline constexpr std::uint32_t kMinWaveRate = 8000;
inline constexpr std::uint32_t kMaxWaveRate = 384000;
// Reads PCM WAVE files (8/16/24/32-bit integer or 32-bit float, any channel count; channels are
// mixed down to mono, samples converted to 16 bits) through read_input_file: a regular file of
// at most input_limits::kWave.
bool read_wav(const std::string& path, PcmAudio& audio, std::string& error);

}  // namespace mien
