#pragma once

#include <cstddef>

// Every limit mien puts on what it reads and makes, in one place; docs/limits.md lists them with
// the reasons for their values. An input that passes a limit is reported with a located
// diagnostic, never trusted for an allocation or a loop.

namespace mien {

// The longest performance mien makes, in seconds (24 hours). A script, an animation, a recording
// or an alignment that would play longer is an error: idle blinks, the sampler's time index and
// the frames of a render all grow with the length, and nothing a person performs in one take
// comes near it.
inline constexpr double kLongestPerformanceSeconds = 24 * 3600.0;

// The most mien reads of one kind of input, and the kind's name for messages ("a script").
// Nothing mien reads is trusted to be small: a path can name /dev/zero, a FIFO or a file of
// gigabytes, and every reader holds its whole input in memory. docs/limits.md lists the values
// and why each is what it is.
struct InputLimit {
    std::size_t bytes = 0;
    const char* kind = "a file";
};

namespace input_limits {
inline constexpr std::size_t kMiB = std::size_t{1} << 20;
inline constexpr InputLimit kScript{16 * kMiB, "a script"};
// A BML file (docs/bml.md): the realisers' own files are a few KiB; a long dialogue is a few
// hundred, and the script it becomes is smaller than the XML.
inline constexpr InputLimit kBml{16 * kMiB, "a BML file"};
inline constexpr InputLimit kDictionaryEntry{1 * kMiB, "a dictionary entry"};
inline constexpr InputLimit kBlendRules{1 * kMiB, "blend rules"};
inline constexpr InputLimit kVisemeTable{1 * kMiB, "a viseme table"};
inline constexpr InputLimit kAnimation{16 * kMiB, "an animation"};
inline constexpr InputLimit kTextGrid{64 * kMiB, "a TextGrid"};
inline constexpr InputLimit kSubtitles{16 * kMiB, "subtitles"};
inline constexpr InputLimit kOpenFaceCsv{256 * kMiB, "an OpenFace table"};
// 24 hours of 48 kHz 16-bit mono is 8 GB; 2 GiB holds 24 hours at 8 kHz mono or about 3 hours
// of 48 kHz stereo, and is what every WAVE reader and writer agrees on (the RIFF size field is
// 32 bits, signed in many programs).
inline constexpr InputLimit kWave{2048 * kMiB, "a WAVE file"};
inline constexpr InputLimit kRig{16 * kMiB, "a rig"};
inline constexpr InputLimit kLandmarks{1 * kMiB, "a landmark file"};
inline constexpr InputLimit kImage{256 * kMiB, "an image"};
// A wrinkle file (assets/face/wrinkles.txt: 5 KiB) places a few dozen wrinkles by landmarks.
inline constexpr InputLimit kWrinkles{1 * kMiB, "a wrinkle file"};
// A model file: the model named by --face or @face, each file it refers to (an .mtl, a glTF
// buffer), a neutral mesh. The ICT FaceKit head is 2.5 MiB; photogrammetry heads of millions of
// triangles are a few hundred MiB.
inline constexpr InputLimit kModel{256 * kMiB, "a model file"};
// All the files one model import reads together (the model and every file it refers to).
inline constexpr std::size_t kModelTotalBytes = 512 * kMiB;
}  // namespace input_limits

// The deepest nesting of XML elements mien reads (a BML file nests four or five deep: a wrapper,
// <bml>, <speech>, <text>, <sync>). The reader does not recurse, so this bounds the tree and the
// realiser's walks, not the stack of the parser.
inline constexpr std::size_t kXmlNestingDepth = 256;

}  // namespace mien
