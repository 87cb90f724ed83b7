#include "speech/wav_file.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>

#include "source/input_file.h"

namespace mien {
namespace {

void put_u32(std::string& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i)
        out += static_cast<char>((v >> (8 * i)) & 0xFF);
}
void put_u16(std::string& out, std::uint16_t v) {
    out += static_cast<char>(v & 0xFF);
    out += static_cast<char>(v >> 8);
}
std::uint32_t get_u32(const unsigned char* p) {
    return p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
std::uint16_t get_u16(const unsigned char* p) {
    return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}

}  // namespace

std::string wav_file_bytes(const PcmAudio& audio) {
    std::string bytes;
    const auto data_size = static_cast<std::uint32_t>(audio.samples.size() * 2);
    bytes.reserve(44 + data_size);
    bytes += "RIFF";
    put_u32(bytes, 36 + data_size);
    bytes += "WAVEfmt ";
    put_u32(bytes, 16);
    put_u16(bytes, 1);  // PCM
    put_u16(bytes, 1);  // mono
    put_u32(bytes, static_cast<std::uint32_t>(audio.sample_rate));
    put_u32(bytes, static_cast<std::uint32_t>(audio.sample_rate) * 2);
    put_u16(bytes, 2);
    put_u16(bytes, 16);
    bytes += "data";
    put_u32(bytes, data_size);
    for (std::int16_t s : audio.samples)
        put_u16(bytes, static_cast<std::uint16_t>(s));
    return bytes;
}

bool write_wav(const std::string& path, const PcmAudio& audio, std::string& error,
               const OutputOptions& options) {
    if (auto failure = write_file_atomically(path, wav_file_bytes(audio), options)) {
        error = *failure;
        return false;
    }
    return true;
}

bool read_wav(const std::string& path, PcmAudio& audio, std::string& error) {
    std::string reason;
    const std::optional<std::string> read = read_input_file(path, input_limits::kWave, reason);
    if (!read) {
        error = "cannot read '" + path + "': " + reason;
        return false;
    }
    const std::string& bytes = *read;
    const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
    if (bytes.size() < 12 || bytes.compare(0, 4, "RIFF") != 0 || bytes.compare(8, 4, "WAVE") != 0) {
        error = "'" + path + "' is not a WAVE file";
        return false;
    }
    std::uint16_t format = 0, channels = 0, bits = 0;
    std::uint32_t rate = 0;
    const unsigned char* data = nullptr;
    std::size_t data_size = 0;
    for (std::size_t at = 12; at + 8 <= bytes.size();) {
        const std::uint32_t size = get_u32(b + at + 4);
        const std::size_t body = at + 8;
        const std::size_t available = std::min<std::size_t>(size, bytes.size() - body);
        if (bytes.compare(at, 4, "fmt ") == 0 && available >= 16) {
            format = get_u16(b + body);
            channels = get_u16(b + body + 2);
            rate = get_u32(b + body + 4);
            bits = get_u16(b + body + 14);
            if (format == 0xFFFE && available >= 26)
                format = get_u16(b + body + 24);
        } else if (bytes.compare(at, 4, "data") == 0) {
            data = b + body;
            data_size = available;
        }
        at = body + size + (size & 1);
    }
    const bool integer = format == 1 && (bits == 8 || bits == 16 || bits == 24 || bits == 32);
    const bool floating = format == 3 && bits == 32;
    if (!data || channels == 0 || rate == 0 || (!integer && !floating)) {
        error = "'" + path + "': unsupported WAVE encoding (format " + std::to_string(format) +
                ", " + std::to_string(bits) + " bits); use PCM or 32-bit float";
        return false;
    }
    if (rate < kMinWaveRate || rate > kMaxWaveRate) {
        // A rate of 1 Hz makes a second of sound last hours (a render of minutes); 2^31 is
        // negative as an int.
        error = "'" + path + "': a sample rate of " + std::to_string(rate) + " Hz is outside the " +
                std::to_string(kMinWaveRate) + "-" + std::to_string(kMaxWaveRate) +
                " Hz mien reads";
        return false;
    }
    const std::size_t frame_bytes = static_cast<std::size_t>(bits / 8) * channels;
    const std::size_t frames = data_size / frame_bytes;
    if (static_cast<double>(frames) / rate > kLongestPerformanceSeconds) {
        error = "'" + path + "' lasts more than 24 hours, the longest performance mien makes";
        return false;
    }
    audio.sample_rate = static_cast<int>(rate);
    audio.samples.resize(frames);
    for (std::size_t f = 0; f < frames; ++f) {
        double sum = 0;
        for (std::size_t c = 0; c < channels; ++c) {
            const unsigned char* s = data + f * frame_bytes + c * (bits / 8);
            // Everything in 16-bit units so that 16-bit input comes through exactly.
            double v = 0;
            if (floating) {
                float x;
                std::memcpy(&x, s, 4);
                // A NaN passes std::clamp and casting it to int16 is undefined; an infinity
                // would make NaN of a stereo sum. Neither is a sound: read it as silence.
                v = std::isfinite(x) ? x * 32767.0 : 0.0;
            } else if (bits == 8) {
                v = (s[0] - 128) * 256.0;
            } else if (bits == 16) {
                v = static_cast<std::int16_t>(get_u16(s));
            } else if (bits == 24) {
                std::int32_t x = s[0] | (s[1] << 8) | (s[2] << 16);
                if (x & 0x800000)
                    x -= 0x1000000;
                v = x / 256.0;
            } else {
                v = static_cast<std::int32_t>(get_u32(s)) / 65536.0;
            }
            sum += v;
        }
        const double mono = std::clamp(std::round(sum / channels), -32768.0, 32767.0);
        audio.samples[f] = static_cast<std::int16_t>(mono);
    }
    return true;
}

}  // namespace mien
