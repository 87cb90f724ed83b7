#include "app/audio_player.h"

#include <alsa/asoundlib.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <mutex>
#include <thread>

namespace mien {
namespace {

// Frames handed to ALSA at a time: 10 ms at 22 kHz, so a seek is heard within a few of them.
constexpr snd_pcm_uframes_t kChunk = 256;
constexpr unsigned kLatencyMicroseconds = 60'000;

// ALSA reports missing devices and configuration trouble on stderr by default; the player says
// itself that it runs silent, once, so ALSA's own messages are dropped.
void quiet_alsa_errors(const char*, int, const char*, int, const char*, ...) {}

}  // namespace

struct AudioPlayer::Device {
    snd_pcm_t* pcm = nullptr;
    std::atomic<int> rate{0};  // set by the device thread, read by device_rate()
    std::thread thread;
    mutable std::mutex mutex;
    std::condition_variable wake;
    std::shared_ptr<const SynthesizedSpeech> audio;
    bool running = false;  // playing (or asked to)
    bool restart = false;  // the position moved: drop what the device still holds
    bool stopping = false;
    double speed = 1.0;    // device samples a second = the audio's rate times this
    std::size_t next = 0;  // next sample to hand to the device
    double heard = 0.0;
    std::uint64_t generation = 0;  // counts moves, so a chunk written before one cannot set `heard`

    bool configure(int sample_rate) {
        if (sample_rate == rate)
            return true;
        snd_pcm_drop(pcm);
        if (snd_pcm_set_params(pcm, SND_PCM_FORMAT_S16, SND_PCM_ACCESS_RW_INTERLEAVED, 1,
                               static_cast<unsigned>(sample_rate), 1, kLatencyMicroseconds) < 0)
            return false;
        rate = sample_rate;
        return true;
    }

    void loop() {
        std::unique_lock lock(mutex);
        while (!stopping) {
            if (restart) {  // silence what the device still holds, at once
                restart = false;
                lock.unlock();
                snd_pcm_drop(pcm);
                snd_pcm_prepare(pcm);
                lock.lock();
                continue;
            }
            if (running && audio && next >= audio->samples.size()) {
                lock.unlock();
                snd_pcm_drain(pcm);  // let the last of the speech be heard
                snd_pcm_prepare(pcm);
                lock.lock();
                if (!restart)
                    running = false;
                continue;
            }
            if (!running || !audio) {
                wake.wait(lock, [&] { return stopping || restart || (running && audio); });
                continue;
            }
            const std::shared_ptr<const SynthesizedSpeech> playing = audio;
            const std::size_t from = next;
            const std::uint64_t chunk_generation = generation;
            const std::size_t count = std::min<std::size_t>(kChunk, playing->samples.size() - from);
            const int device_rate = static_cast<int>(std::lround(playing->sample_rate * speed));
            next = from + count;
            lock.unlock();
            if (!configure(device_rate)) {
                lock.lock();
                running = false;
                continue;
            }
            snd_pcm_sframes_t written = snd_pcm_writei(pcm, playing->samples.data() + from, count);
            if (written < 0)
                snd_pcm_recover(pcm, static_cast<int>(written), 1);
            snd_pcm_sframes_t delay = 0;
            if (snd_pcm_delay(pcm, &delay) < 0)
                delay = 0;
            lock.lock();
            if (chunk_generation == generation)
                heard =
                    double(static_cast<std::int64_t>(from + count) - delay) / playing->sample_rate;
        }
    }
};

std::unique_ptr<AudioPlayer> AudioPlayer::open(std::string& why_not) {
    snd_lib_error_set_handler(quiet_alsa_errors);
    const char* name = std::getenv("MIEN_AUDIO_DEVICE");
    const std::string device_name = name && *name ? name : "default";
    snd_pcm_t* pcm = nullptr;
    const int opened = snd_pcm_open(&pcm, device_name.c_str(), SND_PCM_STREAM_PLAYBACK, 0);
    if (opened < 0) {
        why_not = "no sound device ('" + device_name + "': " + snd_strerror(opened) + ")";
        return nullptr;
    }
    std::unique_ptr<AudioPlayer> player(new AudioPlayer());
    player->device_ = std::make_unique<Device>();
    player->device_->pcm = pcm;
    if (!player->device_->configure(22050)) {
        why_not = "the sound device '" + device_name + "' refuses 16-bit mono";
        snd_pcm_close(pcm);
        player->device_->pcm = nullptr;
        return nullptr;
    }
    Device* device = player->device_.get();
    device->thread = std::thread([device] { device->loop(); });
    return player;
}

AudioPlayer::~AudioPlayer() {
    if (!device_)
        return;
    {
        std::lock_guard lock(device_->mutex);
        device_->stopping = true;
    }
    device_->wake.notify_all();
    if (device_->thread.joinable())
        device_->thread.join();
    if (device_->pcm) {
        snd_pcm_drop(device_->pcm);
        snd_pcm_close(device_->pcm);
    }
}

void AudioPlayer::set_audio(std::shared_ptr<const SynthesizedSpeech> audio) {
    std::lock_guard lock(device_->mutex);
    device_->audio = std::move(audio);
    device_->running = false;
    device_->restart = true;
    device_->next = 0;
    ++device_->generation;
}

void AudioPlayer::play_from(double seconds, double speed) {
    {
        std::lock_guard lock(device_->mutex);
        if (!device_->audio)
            return;
        device_->speed = std::clamp(speed, 0.125, 4.0);
        const double rate = device_->audio->sample_rate;
        device_->next = static_cast<std::size_t>(std::clamp(seconds, 0.0, 1e9) * rate);
        device_->next = std::min(device_->next, device_->audio->samples.size());
        device_->heard = double(device_->next) / rate;
        device_->running = device_->next < device_->audio->samples.size();
        device_->restart = true;
        ++device_->generation;
    }
    device_->wake.notify_all();
}

void AudioPlayer::stop() {
    {
        std::lock_guard lock(device_->mutex);
        device_->running = false;
        device_->restart = true;
    }
    device_->wake.notify_all();
}

bool AudioPlayer::playing() const {
    std::lock_guard lock(device_->mutex);
    return device_->running;
}

std::optional<double> AudioPlayer::position() const {
    std::lock_guard lock(device_->mutex);
    if (!device_->running)
        return std::nullopt;
    return device_->heard;
}

double AudioPlayer::speed() const {
    std::lock_guard lock(device_->mutex);
    return device_->speed;
}

int AudioPlayer::device_rate() const {
    std::lock_guard lock(device_->mutex);
    return device_->rate;
}

double AudioPlayer::length() const {
    std::lock_guard lock(device_->mutex);
    return device_->audio ? double(device_->audio->samples.size()) / device_->audio->sample_rate
                          : 0.0;
}

}  // namespace mien
