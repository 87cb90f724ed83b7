#pragma once

#include <memory>
#include <optional>
#include <string>

#include "files/output_file.h"
#include "render/image.h"

// Frames to a video file through the ffmpeg program (Debian's ffmpeg binary): a second thread
// converts each frame to yuv420p (render/yuv420.h) and pipes it into ffmpeg's standard input, so
// rendering the next frame overlaps converting and encoding the last. An audio file, when given,
// is muxed in. ffmpeg writes a temporary file beside the video (files/output_file.h), renamed over
// it when the video is complete: a failed or abandoned video leaves any old file as it was.
namespace mien {

struct VideoOptions {
    std::string path;      // .mp4, .mov, .mkv (H.264 + AAC) or .webm (VP9 + Opus)
    OutputOptions output;  // how `path` may be replaced
    int width = 1280;
    int height = 720;
    double fps = 30.0;
    // libx264's speed/size trade-off. Rendering and encoding share this machine's two cores:
    // "ultrafast" leaves the renderer the most (about 1.25 Mbit/s at 1280x720 and the default
    // quality); "veryfast" makes files about 4x smaller and was up to 10 % slower.
    std::string preset = "ultrafast";
    int quality = 20;  // constant rate factor: lower is better and larger
    // A WAV file to mux, from `audio_offset` seconds into it for at most `audio_duration`; the
    // sound track ends with the last frame written (a video finished early has no more sound).
    std::optional<std::string> audio_path;
    double audio_offset = 0.0;
    std::optional<double> audio_duration;  // seconds of audio to take (the video's length)
    std::string ffmpeg = "ffmpeg";         // the program, looked up on PATH unless it holds a '/'
};

// Where a program is on PATH (or the path itself when it names a file): nullopt when absent.
std::optional<std::string> find_program(const std::string& name);

class VideoEncoder {
  public:
    // Starts ffmpeg. nullptr with `error` set when ffmpeg is missing or cannot be started, the
    // size is odd (yuv420p halves both), the extension is not one of the four, or `path` may
    // not be written (output_file.h).
    static std::unique_ptr<VideoEncoder> open(const VideoOptions& options, std::string& error);
    ~VideoEncoder();  // abandons an unfinished video (kills ffmpeg; `path` stays as it was)
    VideoEncoder(const VideoEncoder&) = delete;
    VideoEncoder& operator=(const VideoEncoder&) = delete;

    // Queues one frame of the options' size (rows from the top). Blocks while the queue is full,
    // so a slow encoder slows the renderer instead of filling memory. False once ffmpeg has
    // failed; finish() then says why. `changed`, when given, is where the frame can differ from
    // the one written before it (a face moving over a background that does not): only that part
    // is converted again.
    bool write(Image frame, std::optional<PixelRect> changed = std::nullopt);
    // Closes the pipe, waits for ffmpeg and puts the video in place. False with `error` set
    // (ffmpeg's own last lines) when the video could not be made.
    bool finish(std::string& error);
    int frames_written() const;

  private:
    VideoEncoder() = default;
    struct Shared;
    std::unique_ptr<Shared> shared_;
};

}  // namespace mien
