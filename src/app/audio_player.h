#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "speech/synthesized_speech.h"

// The player's sound: the performance's speech played through ALSA on a thread of its own. Its
// position is the clock the face follows while it plays, so picture and sound never drift apart.
// Without a sound device (a server, CI, a container) it stays silent and the player runs on its
// own clock.
namespace mien {

class AudioPlayer {
  public:
    // Opens `device` ("default" unless MIEN_AUDIO_DEVICE names another). nullptr with `why_not`
    // set when there is no such device.
    static std::unique_ptr<AudioPlayer> open(std::string& why_not);
    ~AudioPlayer();
    AudioPlayer(const AudioPlayer&) = delete;
    AudioPlayer& operator=(const AudioPlayer&) = delete;

    // Replaces what plays (stopping it): mono samples, sample 0 at performance time 0. Shared
    // with the loaded performance, so that a reload does not copy them.
    void set_audio(std::shared_ptr<const SynthesizedSpeech> audio);
    // Starts (or moves) playback at `seconds` of the audio; past its end nothing sounds. At a
    // `speed` other than 1 the sound plays as a tape would (0.5: half as fast, an octave lower),
    // which keeps every syllable where the face says it.
    void play_from(double seconds, double speed = 1.0);
    double speed() const;  // of the playback last started
    // The rate the device is set to (samples a second): the audio's rate times the speed.
    int device_rate() const;
    void stop();
    bool playing() const;
    // The point of the audio being heard now (the device's delay taken off), while playing.
    std::optional<double> position() const;
    // The audio's length in seconds (0 without audio).
    double length() const;

  private:
    AudioPlayer() = default;
    struct Device;
    std::unique_ptr<Device> device_;
};

}  // namespace mien
