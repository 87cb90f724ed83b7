// What mien promises about the files it writes (docs/limits.md), verb by verb: never over an
// input or a device, --no-clobber, failures reported, and kills and signals that lose nothing.
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/inotify.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "speech/espeak_synthesizer.h"
#include "support/espeak.h"
#include "support/mien_process.h"
#include "support/scratch_folder.h"
#include "support/verb_run.h"

namespace mien::cli {
namespace {

namespace fs = std::filesystem;
using Names = std::vector<std::string>;

const std::string kRecorded = std::string(MIEN_TEST_DIR) + "/../perform/recorded";

// A copy of the recorded take (script, WAVE, TextGrid) in `folder`: every input a run reads.
void copy_take(const ScratchFolder& folder) {
    for (const char* name : {"take.mien", "take.wav", "take.TextGrid"})
        fs::copy_file(kRecorded + "/" + name, folder / name);
}

// A script of `words` words at 80 words a minute, timed by the rate model (--no-speech).
void put_long_script(const std::string& path, int words) {
    std::string text = "@rate 80wpm\n";
    for (int i = 0; i < words; ++i)
        text += i % 8 == 0 ? "{smile} hello " : "there ";
    put_file(path, text + "\n");
}

bool has_temporary(const ScratchFolder& folder) {
    for (const std::string& name : folder.names()) {
        if (name.find(".mien-tmp-") != std::string::npos)
            return true;
    }
    return false;
}

TEST(OutputFiles, ConvertNeverWritesOverWhatItReads) {
    ScratchFolder folder("outputs");
    copy_take(folder);
    fs::copy_file(std::string(MIEN_SOURCE_DIR) + "/lexicon/rules/blend.rules",
                  folder / "blend.rules");
    ::link((folder / "take.mien").c_str(), (folder / "hard-link.mien").c_str());
    const std::string script = file_text(folder / "take.mien");
    for (const char* output :
         {"take.mien", "hard-link.mien", "take.wav", "take.TextGrid", "blend.rules"}) {
        const VerbRun r = run({"convert", folder / "take.mien", "--rules", folder / "blend.rules",
                               "-o", folder / output});
        EXPECT_EQ(r.code, 3) << output << ": " << r.err;
        EXPECT_NE(r.err.find("is a file this command reads; mien does not write over its own "
                             "input, choose another output"),
                  std::string::npos)
            << r.err;
    }
    EXPECT_EQ(file_text(folder / "take.mien"), script);
    EXPECT_EQ(file_text(folder / "take.wav"), file_text(kRecorded + "/take.wav"));
    // An entry of the dictionary it reads, too.
    fs::copy(std::string(MIEN_SOURCE_DIR) + "/lexicon", folder / "lexicon",
             fs::copy_options::recursive);
    const std::string entry = file_text(folder / "lexicon/smile.exp");
    const VerbRun r = run({"convert", folder / "take.mien", "--lexicon", folder / "lexicon", "-o",
                           folder / "lexicon/smile.exp"});
    EXPECT_EQ(r.code, 3) << r.err;
    EXPECT_EQ(file_text(folder / "lexicon/smile.exp"), entry);
    // Another name is fine.
    EXPECT_EQ(run({"convert", folder / "take.mien", "-o", folder / "take.anim"}).code, 0);
}

TEST(OutputFiles, DevicesAreNeverReplaced) {
    ScratchFolder folder("outputs");
    copy_take(folder);
    const VerbRun r = run({"convert", folder / "take.mien", "-o", "/dev/full"});
    EXPECT_EQ(r.code, 3);
    EXPECT_EQ(r.err,
              "mien convert: '/dev/full' is a character device; mien replaces only regular "
              "files\n");
    const VerbRun csv = run({"tracks", folder / "take.mien", "--csv", "/dev/null"});
    EXPECT_EQ(csv.code, 3);
    struct stat status {};
    ASSERT_EQ(::stat("/dev/null", &status), 0);
    EXPECT_TRUE(S_ISCHR(status.st_mode));
}

// Standard output on a full disk: the write fails, and mien says so instead of "success".
TEST(OutputFiles, AFullStandardOutputIsAFailure) {
    ScratchFolder folder("outputs");
    copy_take(folder);
    const std::vector<std::vector<std::string>> commands = {
        {"convert", folder / "take.mien", "-o", "-"},
        {"tracks", folder / "take.mien", "--csv", "-"},
        {"tracks", folder / "take.mien"},
        {"lexicon", "list", "--markdown"},
    };
    for (const auto& args : commands) {
        MienLaunch launch{args, "/dev/full", folder / "err.txt"};
        EXPECT_EQ(run_mien_process(launch), 3) << args[0];
        EXPECT_NE(file_text(folder / "err.txt").find("cannot write to standard output"),
                  std::string::npos)
            << file_text(folder / "err.txt");
    }
}

// A small CSV on a full disk (the file-size limit stands in for one): reported, the old file
// kept, no temporary file left.
TEST(OutputFiles, ASmallCsvOnAFullDiskIsReportedAndLosesNothing) {
    ScratchFolder folder("outputs");
    copy_take(folder);
    put_file(folder / "out.csv", "the old rows\n");
    put_file(folder / "out.anim", "the old animation\n");
    MienLaunch csv{{"tracks", folder / "take.mien", "--csv", folder / "out.csv"},
                   "/dev/null",
                   folder / "err.txt"};
    csv.file_size_limit = 2000;
    EXPECT_EQ(run_mien_process(csv), 3);
    EXPECT_EQ(file_text(folder / "err.txt"),
              "mien tracks: cannot write '" + (folder / "out.csv") + "': File too large\n");
    MienLaunch anim{{"convert", folder / "take.mien", "-o", folder / "out.anim"},
                    "/dev/null",
                    folder / "err.txt"};
    anim.file_size_limit = 100;
    EXPECT_EQ(run_mien_process(anim), 3);
    EXPECT_EQ(file_text(folder / "out.csv"), "the old rows\n");
    EXPECT_EQ(file_text(folder / "out.anim"), "the old animation\n");
    EXPECT_FALSE(has_temporary(folder)) << ::testing::PrintToString(folder.names());
}

TEST(OutputFiles, NoClobberKeepsExistingFilesForEveryWritingVerb) {
    ScratchFolder folder("outputs");
    copy_take(folder);
    for (const char* name : {"out.anim", "out.csv", "out.svg", "out.wav"})
        put_file(folder / name, "old");
    const std::vector<std::vector<std::string>> commands = {
        {"convert", folder / "take.mien", "-o", folder / "out.anim", "--no-clobber"},
        {"tracks", folder / "take.mien", "--csv", folder / "out.csv", "--no-clobber"},
        {"tracks", folder / "take.mien", "--plot", folder / "out.svg", "--no-clobber"},
        {"speak", folder / "take.mien", "-o", folder / "out.wav", "--no-clobber"},
    };
    for (const auto& args : commands) {
        if (args[0] == "speak" && !EspeakSynthesizer::available())
            continue;  // speak needs espeak-ng's data even for a recording
        const VerbRun r = run(args);
        EXPECT_EQ(r.code, 3) << args[0] << ": " << r.err;
        EXPECT_NE(r.err.find("exists, and with --no-clobber mien does not replace an existing "
                             "file"),
                  std::string::npos)
            << r.err;
    }
    for (const char* name : {"out.anim", "out.csv", "out.svg", "out.wav"})
        EXPECT_EQ(file_text(folder / name), "old") << name;
    // A new file is written as usual.
    EXPECT_EQ(
        run({"tracks", folder / "take.mien", "--csv", folder / "new.csv", "--no-clobber"}).code, 0);
    EXPECT_FALSE(has_temporary(folder));
}

// speak used to write OUT.part and rename it: a link planted there overwrote its target.
TEST(OutputFiles, SpeakIgnoresALinkPlantedAtTheOldTemporaryName) {
    REQUIRE_ESPEAK();
    ScratchFolder folder("outputs");
    copy_take(folder);
    put_file(folder / "victim.txt", "precious");
    fs::create_symlink(folder / "victim.txt", folder.path() / "out.wav.part");
    const VerbRun r = run({"speak", folder / "take.mien", "-o", folder / "out.wav"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(file_text(folder / "victim.txt"), "precious");
    EXPECT_EQ(file_text(folder / "out.wav").substr(0, 4), "RIFF");
    EXPECT_TRUE(fs::is_symlink(folder.path() / "out.wav.part"));
    // Nor does it replace a device node.
    const VerbRun device = run({"speak", folder / "take.mien", "-o", "/dev/null"});
    EXPECT_EQ(device.code, 3);
    EXPECT_NE(device.err.find("is a character device"), std::string::npos) << device.err;
}

// Waits for a temporary file of mien's to appear in `folder` (inotify: no sleeping) and sends
// `signal_number` to `pid` at once, while the file is being written. False when none appeared
// within a minute (the signal is sent all the same, so that the test ends).
bool signal_when_writing(pid_t pid, const ScratchFolder& folder, int signal_number) {
    const int watch = ::inotify_init1(IN_CLOEXEC);
    ::inotify_add_watch(watch, folder.path().c_str(), IN_CREATE);
    bool seen = has_temporary(folder);
    alignas(inotify_event) char buffer[4096];
    while (!seen) {
        pollfd ready{watch, POLLIN, 0};
        if (::poll(&ready, 1, 60000) <= 0)
            break;
        const ssize_t n = ::read(watch, buffer, sizeof buffer);
        if (n <= 0)
            break;
        for (ssize_t at = 0; at < n;) {
            const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
            if (event->len > 0 && std::string(event->name).find(".mien-tmp-") != std::string::npos)
                seen = true;
            at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
        }
    }
    ::kill(pid, signal_number);
    ::close(watch);
    return seen;
}

// `mien tracks` of a five-minute script started over FOLDER's out.csv ("the old rows\n"), its
// rows written slowly enough (200 fps) to be caught at it.
pid_t start_long_tracks_over_old_csv(const ScratchFolder& folder) {
    put_long_script(folder / "long.mien", 400);  // five minutes
    put_file(folder / "out.csv", "the old rows\n");
    return start_mien(MienLaunch({"tracks", folder / "long.mien", "--no-speech", "--idle", "off",
                                  "--fps", "200", "--csv", folder / "out.csv"}));
}

// A kill while the CSV is written: the old file stays whole; the temporary file the kill left
// is swept by the next run that writes there.
TEST(OutputFiles, AKilledTracksLeavesTheOldCsvAndTheNextRunSweeps) {
    ScratchFolder folder("outputs");
    const pid_t pid = start_long_tracks_over_old_csv(folder);
    ASSERT_TRUE(signal_when_writing(pid, folder, SIGKILL));
    const int status = wait_status(pid);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << status;
    EXPECT_EQ(file_text(folder / "out.csv"), "the old rows\n");
    EXPECT_TRUE(has_temporary(folder)) << "a kill cannot clean up; the next run does";

    const VerbRun next = run({"tracks", folder / "long.mien", "--no-speech", "--fps", "1", "--csv",
                              folder / "other.csv"});
    ASSERT_EQ(next.code, 0) << next.err;
    EXPECT_EQ(folder.names(), (Names{"long.mien", "other.csv", "out.csv"}));
}

TEST(OutputFiles, SigintOrSigtermWhileWritingLeavesNoTemporaryFile) {
    for (int signal_number : {SIGINT, SIGTERM}) {
        ScratchFolder folder("outputs");
        const pid_t pid = start_long_tracks_over_old_csv(folder);
        ASSERT_TRUE(signal_when_writing(pid, folder, signal_number));
        const int status = wait_status(pid);
        ASSERT_TRUE(WIFSIGNALED(status)) << status;
        EXPECT_EQ(WTERMSIG(status), signal_number);
        EXPECT_EQ(file_text(folder / "out.csv"), "the old rows\n");
        EXPECT_EQ(folder.names(), (Names{"long.mien", "out.csv"})) << strsignal(signal_number);
    }
}

}  // namespace
}  // namespace mien::cli
