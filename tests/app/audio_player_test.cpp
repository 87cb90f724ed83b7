#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "app/audio_player.h"

namespace mien {
namespace {

// ALSA's "null" device takes samples like a sound card but plays them nowhere, so the playback
// thread, seeking and stopping run for real on a machine without sound hardware.
std::unique_ptr<AudioPlayer> open_null_device(std::string& why_not) {
    setenv("MIEN_AUDIO_DEVICE", "null", 1);
    auto player = AudioPlayer::open(why_not);
    unsetenv("MIEN_AUDIO_DEVICE");
    return player;
}

std::shared_ptr<const SynthesizedSpeech> tone(double seconds) {
    auto audio = std::make_shared<SynthesizedSpeech>();
    audio->samples.resize(static_cast<std::size_t>(seconds * audio->sample_rate));
    for (std::size_t i = 0; i < audio->samples.size(); ++i)
        audio->samples[i] = static_cast<std::int16_t>((i % 50) * 200 - 5000);
    return audio;
}

TEST(AudioPlayer, AMissingDeviceSaysWhyInsteadOfFailing) {
    setenv("MIEN_AUDIO_DEVICE", "hw:97,0", 1);
    std::string why_not;
    const auto player = AudioPlayer::open(why_not);
    unsetenv("MIEN_AUDIO_DEVICE");
    EXPECT_EQ(player, nullptr);
    EXPECT_NE(why_not.find("no sound device ('hw:97,0'"), std::string::npos) << why_not;
}

TEST(AudioPlayer, PlaysFromWhereItIsToldStopsAndEnds) {
    std::string why_not;
    auto player = open_null_device(why_not);
    if (!player)
        GTEST_SKIP() << "ALSA's null device is not available: " << why_not;
    EXPECT_FALSE(player->position());
    player->set_audio(tone(1.0));
    EXPECT_DOUBLE_EQ(player->length(), 1.0);

    // The null device takes samples as fast as they come, so the sound may already be over
    // when it is asked; while it plays, it is where it was told to start or later.
    player->play_from(0.4);
    if (const auto at = player->position()) {
        EXPECT_GE(*at, 0.4 - 1e-9);
        EXPECT_LE(*at, 1.0);
    }
    for (int i = 0; i < 300 && player->playing(); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    EXPECT_FALSE(player->playing()) << "played to its end, the sound stops by itself";

    player->play_from(0.0);
    player->stop();
    EXPECT_FALSE(player->playing());
    EXPECT_FALSE(player->position());

    player->play_from(5.0);  // past the end: nothing to play
    EXPECT_FALSE(player->playing());
}

TEST(AudioPlayer, OtherSpeedsPlayAsATapeWould) {
    std::string why_not;
    auto player = open_null_device(why_not);
    if (!player)
        GTEST_SKIP() << "ALSA's null device is not available: " << why_not;
    player->set_audio(tone(30.0));  // long enough to be still playing when asked
    player->play_from(1.0, 0.5);
    EXPECT_DOUBLE_EQ(player->speed(), 0.5);
    for (int i = 0; i < 200 && player->device_rate() != 11025; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_EQ(player->device_rate(), 11025) << "half the speed: half the audio's 22,050 Hz";
    // Where the sound is, is counted in the audio's own samples, whatever the device's rate.
    if (const auto at = player->position()) {
        EXPECT_GE(*at, 1.0 - 1e-9);
        EXPECT_LE(*at, 30.0);
    }
    player->play_from(1.0, 2.0);
    for (int i = 0; i < 200 && player->device_rate() != 44100; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_EQ(player->device_rate(), 44100);
    player->stop();
}

TEST(AudioPlayer, NewAudioStopsTheOld) {
    std::string why_not;
    auto player = open_null_device(why_not);
    if (!player)
        GTEST_SKIP() << "ALSA's null device is not available: " << why_not;
    player->set_audio(tone(2.0));
    player->play_from(0.0);
    player->set_audio(tone(0.5));
    EXPECT_FALSE(player->playing());
    EXPECT_DOUBLE_EQ(player->length(), 0.5);
}

}  // namespace
}  // namespace mien
