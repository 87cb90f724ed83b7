#include "speech/wav_file.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <fstream>

namespace mien {
namespace {

TEST(WavFile, RoundTrip) {
    PcmAudio audio;
    audio.sample_rate = 16000;
    for (int i = 0; i < 1000; ++i)
        audio.samples.push_back(static_cast<std::int16_t>(i * 37 - 18000));
    const std::string path = testing::TempDir() + "/round.wav";
    std::string error;
    ASSERT_TRUE(write_wav(path, audio, error)) << error;
    PcmAudio back;
    ASSERT_TRUE(read_wav(path, back, error)) << error;
    EXPECT_EQ(back.sample_rate, 16000);
    EXPECT_EQ(back.samples, audio.samples);
}

// A WAVE header (RIFF size left unset) whose "data" chunk says `data_bytes`: FORMAT is 1 for
// PCM, 3 for float.
std::string wave_header(std::uint16_t format, std::uint16_t channels, std::uint32_t rate,
                        std::uint16_t bits, std::uint32_t data_bytes) {
    std::string bytes = "RIFF____WAVEfmt ";
    auto u32 = [&](std::uint32_t v) {
        for (int i = 0; i < 4; ++i)
            bytes += static_cast<char>((v >> (8 * i)) & 0xFF);
    };
    auto u16 = [&](std::uint16_t v) {
        bytes += static_cast<char>(v & 0xFF);
        bytes += static_cast<char>(v >> 8);
    };
    const auto frame_bytes = static_cast<std::uint16_t>(channels * bits / 8);
    u32(16);
    u16(format);
    u16(channels);
    u32(rate);
    u32(rate * frame_bytes);
    u16(frame_bytes);
    u16(bits);
    bytes += "data";
    u32(data_bytes);
    return bytes;
}

TEST(WavFile, StereoFloatIsMixedToMono) {
    std::string bytes = wave_header(3, 2, 8000, 32, 16);
    const float frames[4] = {0.5f, -0.5f, 1.0f, 0.0f};
    bytes.append(reinterpret_cast<const char*>(frames), sizeof frames);
    const std::string path = testing::TempDir() + "/float.wav";
    std::ofstream(path, std::ios::binary) << bytes;
    PcmAudio audio;
    std::string error;
    ASSERT_TRUE(read_wav(path, audio, error)) << error;
    ASSERT_EQ(audio.samples.size(), 2u);
    EXPECT_EQ(audio.samples[0], 0);
    EXPECT_EQ(audio.samples[1], 16384);
}

// A mono 16-bit WAVE header with the given rate and one second of silence at 8 kHz.
std::string wave_with_rate(std::uint32_t rate) {
    return wave_header(1, 1, rate, 16, 16000) + std::string(16000, '\0');
}

// A rate of 1 Hz made a second of samples last hours (a render of minutes); 2^31 was read as a
// negative int. Both are damaged headers.
TEST(WavFile, ARateOutsideWhatRecordersUseIsRefused) {
    for (const std::uint32_t rate : {1u, 7999u, 384001u, 2147483648u, 4294967295u}) {
        const std::string path = testing::TempDir() + "/rate.wav";
        std::ofstream(path, std::ios::binary) << wave_with_rate(rate);
        PcmAudio audio;
        std::string error;
        EXPECT_FALSE(read_wav(path, audio, error)) << rate;
        EXPECT_NE(error.find("a sample rate of " + std::to_string(rate) +
                             " Hz is outside the 8000-384000 Hz mien reads"),
                  std::string::npos)
            << error;
    }
    const std::string path = testing::TempDir() + "/rate.wav";
    std::ofstream(path, std::ios::binary) << wave_with_rate(8000);
    PcmAudio audio;
    std::string error;
    EXPECT_TRUE(read_wav(path, audio, error)) << error;
    EXPECT_EQ(audio.samples.size(), 8000u);
}

TEST(WavFile, AFolderIsNotAWaveFile) {
    PcmAudio audio;
    std::string error;
    EXPECT_FALSE(read_wav(testing::TempDir(), audio, error));
    EXPECT_NE(error.find("is a folder, not a file"), std::string::npos) << error;
}

TEST(WavFile, NotAWaveFile) {
    const std::string path = testing::TempDir() + "/no.wav";
    std::ofstream(path) << "hello";
    PcmAudio audio;
    std::string error;
    EXPECT_FALSE(read_wav(path, audio, error));
    EXPECT_NE(error.find("is not a WAVE file"), std::string::npos);
}

}  // namespace
}  // namespace mien
