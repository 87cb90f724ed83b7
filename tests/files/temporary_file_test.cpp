#include "files/temporary_file.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "files/output_file.h"
#include "support/scratch_folder.h"

namespace mien {
namespace {

using Names = std::vector<std::string>;

// A PID no process has: one that has just ended.
pid_t gone_pid() {
    const pid_t child = ::fork();
    if (child == 0)
        ::_exit(0);
    ::waitpid(child, nullptr, 0);
    return child;
}

TEST(TemporaryFile, NamesAreBesideTheTargetUnpredictableAndShortEnough) {
    const std::string a = temporary_path_beside("dir/out.mp4");
    const std::string b = temporary_path_beside("dir/out.mp4");
    const std::string prefix = "dir/.out.mp4.mien-tmp-" + std::to_string(::getpid()) + "-";
    EXPECT_EQ(a.rfind(prefix, 0), 0u) << a;
    EXPECT_EQ(a.size(), prefix.size() + 16);
    EXPECT_NE(a, b);
    const std::string long_name(250, 'n');
    const std::string cut = temporary_path_beside("/x/" + long_name);
    EXPECT_EQ(std::filesystem::path(cut).filename().string().size(), 255u);
}

TEST(TemporaryFile, CreatesOnlyWhereNothingIs) {
    ScratchFolder folder("temporary");
    put_file(folder / "victim", "precious");
    std::filesystem::create_symlink("victim", folder.path() / "link");
    EXPECT_EQ(create_exclusively(folder / "link"), -1);
    EXPECT_EQ(errno, EEXIST);
    std::filesystem::create_symlink("nowhere", folder.path() / "dangling");
    EXPECT_EQ(create_exclusively(folder / "dangling"), -1);
    EXPECT_FALSE(std::filesystem::exists(folder / "nowhere"));
    EXPECT_EQ(file_text(folder / "victim"), "precious");
}

TEST(TemporaryFile, SweepRemovesOnlyLeftoversOfRunsThatAreGone) {
    ScratchFolder folder("temporary");
    const std::string gone = std::to_string(gone_pid());
    const std::string alive = std::to_string(::getppid());
    const std::string digits = "0123456789abcdef";
    const Names stale = {".out.csv.mien-tmp-" + gone + "-" + digits,
                         "mien-speech-" + gone + "-" + digits + ".wav",
                         "mien-ffmpeg-" + gone + "-" + digits + ".log"};
    const Names kept = {".out.csv.mien-tmp-" + alive + "-" + digits,  // a run still working
                        "mien-speech-" + alive + "-" + digits + ".wav",
                        ".out.csv.mien-tmp-" + gone + "-0123",  // not one of mien's names
                        "mien-speech-" + gone + ".wav", "out.csv"};
    for (const auto& name : stale)
        put_file(folder / name, "left over");
    for (const auto& name : kept)
        put_file(folder / name, "keep");
    // A stale name on a link or a folder is not a file mien made: left alone.
    const std::string link_name = ".link.mien-tmp-" + gone + "-" + digits;
    std::filesystem::create_symlink("out.csv", folder.path() / link_name);

    EXPECT_EQ(sweep_stale_temporaries(folder.path().string()), 3);
    Names expected = kept;
    expected.push_back(link_name);
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(folder.names(), expected);
    // Once per folder and process.
    put_file(folder / stale[0], "again");
    EXPECT_EQ(sweep_stale_temporaries(folder.path().string()), 0);
}

TEST(TemporaryFile, ScratchFilesGoToTmpdirAndAreRemoved) {
    ScratchFolder folder("temporary");
    ::setenv("TMPDIR", folder.path().c_str(), 1);
    std::string error;
    {
        auto scratch = ScratchFile::create("speech", ".wav", error);
        ASSERT_TRUE(scratch) << error;
        const std::string name = std::filesystem::path(scratch->path()).filename();
        EXPECT_EQ(name.rfind("mien-speech-" + std::to_string(::getpid()) + "-", 0), 0u) << name;
        EXPECT_EQ(name.substr(name.size() - 4), ".wav");
        ASSERT_TRUE(scratch->write("RIFF", error)) << error;
        ASSERT_TRUE(scratch->close(error)) << error;
        EXPECT_EQ(file_text(scratch->path()), "RIFF");
    }
    ::unsetenv("TMPDIR");
    EXPECT_EQ(folder.names(), Names{});
}

// SIGINT, SIGTERM and SIGHUP take the temporary files with them and end the process as the
// signal would: in a child, which the signal ends.
TEST(TemporaryFile, SignalsRemoveTemporaryFiles) {
    for (int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
        ScratchFolder folder("temporary");
        put_file(folder / "out.csv", "old");
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            ::setenv("TMPDIR", folder.path().c_str(), 1);
            remove_temporaries_on_signals();
            std::string error;
            auto output = OutputFile::create(folder / "out.csv", {}, error);
            auto scratch = ScratchFile::create("speech", ".wav", error);
            if (!output || !scratch)
                ::_exit(3);
            output->write("half");
            ::raise(signal_number);
            ::_exit(4);  // not reached
        }
        int status = 0;
        ::waitpid(child, &status, 0);
        ASSERT_TRUE(WIFSIGNALED(status)) << status;
        EXPECT_EQ(WTERMSIG(status), signal_number);
        EXPECT_EQ(folder.names(), Names{"out.csv"}) << strsignal(signal_number);
        EXPECT_EQ(file_text(folder / "out.csv"), "old");
    }
}

// A forked child inherits the handler and the list, but the files are its parent's.
TEST(TemporaryFile, AForkedChildRemovesNothingOfItsParent) {
    ScratchFolder folder("temporary");
    remove_temporaries_on_signals();
    std::string error;
    auto output = OutputFile::create(folder / "out.csv", {}, error);
    ASSERT_TRUE(output) << error;
    const pid_t child = ::fork();
    if (child == 0) {
        ::raise(SIGTERM);
        ::_exit(4);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status));
    EXPECT_TRUE(std::filesystem::exists(output->temporary_path()));
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    ::signal(SIGHUP, SIG_DFL);
}

}  // namespace
}  // namespace mien
