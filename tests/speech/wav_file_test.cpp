#include "speech/wav_file.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>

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

// Found by fuzz_wav (tests/fuzz/regressions/wav/float_nan_sample.wav): a 32-bit float sample
// that is NaN was cast to int16 (undefined behaviour; std::clamp lets NaN through). A sample
// that is not a number, or infinite, is read as silence.
TEST(WavFile, ANonFiniteFloatSampleIsSilence) {
    const unsigned char nan_wave[48] = {0x52, 0x49, 0x46, 0x46, 0x28, 0x00, 0x00, 0x00, 0x57, 0x41,
                                        0x56, 0x45, 0x66, 0x6d, 0x74, 0x20, 0x10, 0x00, 0x00, 0x00,
                                        0x03, 0x00, 0x01, 0x00, 0x22, 0x56, 0x00, 0x00, 0x88, 0x58,
                                        0x01, 0x00, 0x04, 0x00, 0x20, 0x00, 0x64, 0x61, 0x74, 0x61,
                                        0x04, 0x00, 0x00, 0x00, 0x00, 0x00, 0xc0, 0x7f};
    const std::string path = testing::TempDir() + "/nan.wav";
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(nan_wave), sizeof nan_wave);
    PcmAudio audio;
    std::string error;
    ASSERT_TRUE(read_wav(path, audio, error)) << error;
    EXPECT_EQ(audio.sample_rate, 22050);
    ASSERT_EQ(audio.samples.size(), 1u);
    EXPECT_EQ(audio.samples[0], 0);

    // An infinity beside a real sample: the real one alone is heard (a NaN cast happens to give
    // 0 on x86, an infinity would have given full scale).
    std::string stereo(reinterpret_cast<const char*>(nan_wave), 36);
    stereo[22] = 2;  // channels
    stereo[32] = 8;  // block align
    stereo += std::string("data\x08\0\0\0", 8);
    const float frame[2] = {std::numeric_limits<float>::infinity(), 0.5f};
    stereo.append(reinterpret_cast<const char*>(frame), sizeof frame);
    std::ofstream(path, std::ios::binary) << stereo;
    ASSERT_TRUE(read_wav(path, audio, error)) << error;
    ASSERT_EQ(audio.samples.size(), 1u);
    EXPECT_EQ(audio.samples[0], 8192);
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
