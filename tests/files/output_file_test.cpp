#include "files/output_file.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "files/run_inputs.h"
#include "support/scratch_folder.h"

namespace mien {
namespace {

using Names = std::vector<std::string>;

TEST(OutputFile, WritesANewFileAndLeavesNothingElse) {
    ScratchFolder folder("output");
    ASSERT_FALSE(write_file_atomically(folder / "out.txt", "hello"));
    EXPECT_EQ(file_text(folder / "out.txt"), "hello");
    EXPECT_EQ(folder.names(), Names{"out.txt"});
}

TEST(OutputFile, ReplacesARegularFileKeepingItsPermissions) {
    ScratchFolder folder("output");
    put_file(folder / "out.txt", "old");
    ::chmod((folder / "out.txt").c_str(), 0600);
    ASSERT_FALSE(write_file_atomically(folder / "out.txt", "new"));
    EXPECT_EQ(file_text(folder / "out.txt"), "new");
    struct stat status {};
    ASSERT_EQ(::stat((folder / "out.txt").c_str(), &status), 0);
    EXPECT_EQ(status.st_mode & 0777, 0600u);
    EXPECT_EQ(folder.names(), Names{"out.txt"});
}

TEST(OutputFile, StreamsAndTheOldFileStaysUntilTheCommit) {
    ScratchFolder folder("output");
    put_file(folder / "rows.csv", "old rows\n");
    std::string error;
    auto file = OutputFile::create(folder / "rows.csv", {}, error);
    ASSERT_TRUE(file) << error;
    for (int row = 0; row < 20000; ++row)
        file->stream() << row << ",0.5,0.25\n";
    EXPECT_EQ(file_text(folder / "rows.csv"), "old rows\n");  // not yet
    ASSERT_EQ(folder.names().size(), 2u);
    const std::string temporary = std::filesystem::path(file->temporary_path()).filename();
    EXPECT_EQ(temporary.rfind(".rows.csv.mien-tmp-" + std::to_string(::getpid()) + "-", 0), 0u)
        << temporary;
    ASSERT_FALSE(file->commit());
    const std::string text = file_text(folder / "rows.csv");
    EXPECT_EQ(text.substr(0, 11), "0,0.5,0.25\n");
    EXPECT_EQ(text.substr(text.size() - 15), "19999,0.5,0.25\n");
    EXPECT_EQ(folder.names(), Names{"rows.csv"});
}

TEST(OutputFile, AbandonedWriteLeavesTheOldFile) {
    ScratchFolder folder("output");
    put_file(folder / "out.txt", "old");
    {
        std::string error;
        auto file = OutputFile::create(folder / "out.txt", {}, error);
        ASSERT_TRUE(file) << error;
        file->write("half of the new");
    }
    EXPECT_EQ(file_text(folder / "out.txt"), "old");
    EXPECT_EQ(folder.names(), Names{"out.txt"});
}

TEST(OutputFile, RefusesDevicesFoldersAndPipes) {
    ScratchFolder folder("output");
    const auto refusal = write_file_atomically("/dev/null", "x");
    ASSERT_TRUE(refusal);
    EXPECT_EQ(*refusal, "'/dev/null' is a character device; mien replaces only regular files");
    struct stat status {};
    ASSERT_EQ(::stat("/dev/null", &status), 0);
    EXPECT_TRUE(S_ISCHR(status.st_mode));

    std::filesystem::create_directory(folder / "sub");
    const auto folder_refusal = write_file_atomically(folder / "sub", "x");
    ASSERT_TRUE(folder_refusal);
    EXPECT_NE(folder_refusal->find("is a folder"), std::string::npos) << *folder_refusal;

    ASSERT_EQ(::mkfifo((folder / "pipe").c_str(), 0600), 0);
    const auto pipe_refusal = write_file_atomically(folder / "pipe", "x");
    ASSERT_TRUE(pipe_refusal);
    EXPECT_NE(pipe_refusal->find("is a FIFO (named pipe)"), std::string::npos) << *pipe_refusal;
    EXPECT_EQ(folder.names(), (Names{"pipe", "sub"}));
}

TEST(OutputFile, NeverReplacesAnInputOfTheRunByAnyName) {
    ScratchFolder folder("output");
    put_file(folder / "a.mien", "the script");
    ::link((folder / "a.mien").c_str(), (folder / "hard.mien").c_str());
    std::filesystem::create_symlink("a.mien", folder.path() / "soft.mien");
    remember_input(folder / "a.mien");
    for (const char* name : {"a.mien", "hard.mien", "soft.mien"}) {
        const auto refusal = write_file_atomically(folder / name, "clobbered");
        ASSERT_TRUE(refusal) << name;
        EXPECT_NE(refusal->find("is a file this command reads; mien does not write over its own "
                                "input, choose another output"),
                  std::string::npos)
            << *refusal;
    }
    EXPECT_EQ(file_text(folder / "a.mien"), "the script");

    // An editor saving what it opened may.
    OutputOptions editor;
    editor.replaces_its_input = true;
    EXPECT_FALSE(write_file_atomically(folder / "a.mien", "edited", editor));
    EXPECT_EQ(file_text(folder / "a.mien"), "edited");
    forget_inputs();
    EXPECT_FALSE(write_file_atomically(folder / "hard.mien", "free again"));
}

TEST(OutputFile, NoClobberKeepsAnExistingFile) {
    ScratchFolder folder("output");
    put_file(folder / "out.txt", "old");
    OutputOptions keep;
    keep.no_clobber = true;
    const auto refusal = write_file_atomically(folder / "out.txt", "new", keep);
    ASSERT_TRUE(refusal);
    EXPECT_EQ(*refusal, "'" + (folder / "out.txt") +
                            "' exists, and with --no-clobber mien does not replace an existing "
                            "file");
    EXPECT_EQ(file_text(folder / "out.txt"), "old");
    EXPECT_FALSE(write_file_atomically(folder / "new.txt", "new", keep));

    // A file that appears while the output is written is not replaced either.
    std::string error;
    auto file = OutputFile::create(folder / "late.txt", keep, error);
    ASSERT_TRUE(file) << error;
    file->write("mine");
    put_file(folder / "late.txt", "theirs");
    ASSERT_TRUE(file->commit());
    EXPECT_EQ(file_text(folder / "late.txt"), "theirs");
    EXPECT_EQ(folder.names(), (Names{"late.txt", "new.txt", "out.txt"}));
}

// A link the user named and owns: the file it points to is replaced, the link stays.
TEST(OutputFile, FollowsYourOwnLinkAndKeepsIt) {
    ScratchFolder folder("output");
    std::filesystem::create_directory(folder / "real");
    put_file(folder / "real/target.txt", "old");
    std::filesystem::create_symlink("real/target.txt", folder.path() / "link.txt");
    ASSERT_FALSE(write_file_atomically(folder / "link.txt", "new"));
    EXPECT_TRUE(std::filesystem::is_symlink(folder.path() / "link.txt"));
    EXPECT_EQ(file_text(folder / "real/target.txt"), "new");
    EXPECT_EQ(folder.names(), (Names{"link.txt", "real"}));

    std::filesystem::create_symlink("nowhere.txt", folder.path() / "dangling.txt");
    const auto refusal = write_file_atomically(folder / "dangling.txt", "x");
    ASSERT_TRUE(refusal);
    EXPECT_NE(refusal->find("is a symbolic link to nothing"), std::string::npos) << *refusal;
    EXPECT_FALSE(std::filesystem::exists(folder / "nowhere.txt"));

    // A link to a device is refused like the device.
    std::filesystem::create_symlink("/dev/null", folder.path() / "null.txt");
    const auto device = write_file_atomically(folder / "null.txt", "x");
    ASSERT_TRUE(device);
    EXPECT_NE(device->find("(a link to '/dev/null') is a character device"), std::string::npos)
        << *device;
}

TEST(OutputFile, RefusesALinkSomebodyElseOwns) {
    if (::geteuid() != 0)
        GTEST_SKIP() << "making a link owned by another user needs root";
    ScratchFolder folder("output");
    put_file(folder / "victim.txt", "precious");
    std::filesystem::create_symlink("victim.txt", folder.path() / "planted.txt");
    ASSERT_EQ(::lchown((folder / "planted.txt").c_str(), 65534, 65534), 0);
    const auto refusal = write_file_atomically(folder / "planted.txt", "x");
    ASSERT_TRUE(refusal);
    EXPECT_NE(refusal->find("is a symbolic link owned by another user"), std::string::npos)
        << *refusal;
    EXPECT_EQ(file_text(folder / "victim.txt"), "precious");
}

// The old writers used NAME.part and NAME.PID.N.tmp: a link planted there was followed.
TEST(OutputFile, LinksPlantedAtPredictableNamesAreNeverFollowed) {
    ScratchFolder folder("output");
    put_file(folder / "victim.txt", "precious");
    for (const std::string& name :
         {std::string("out.wav.part"), ".out.wav." + std::to_string(::getpid()) + ".0.tmp"}) {
        std::filesystem::create_symlink("victim.txt", folder.path() / name);
    }
    ASSERT_FALSE(write_file_atomically(folder / "out.wav", "speech"));
    EXPECT_EQ(file_text(folder / "victim.txt"), "precious");
    EXPECT_EQ(file_text(folder / "out.wav"), "speech");
    EXPECT_TRUE(std::filesystem::is_symlink(folder.path() / "out.wav.part"));
}

// A full disk, as the file-size limit makes one: every failed write is reported, the old file
// stays, the temporary file goes. In a child process, as the limit is the process's.
TEST(OutputFile, FailedWritesAreReportedAndLoseNothing) {
    ScratchFolder folder("output");
    put_file(folder / "big.csv", "old");
    int pipe_fds[2];
    ASSERT_EQ(::pipe(pipe_fds), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        ::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{4096, 4096};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        std::string failures;
        const auto whole = write_file_atomically(folder / "big.csv", std::string(10000, 'x'));
        failures += whole.value_or("(no failure)") + "\n";
        std::string error;
        auto file = OutputFile::create(folder / "big.csv", {}, error);
        for (int row = 0; file && row < 1000; ++row)
            file->stream() << row << ",0.125,0.25,0.5\n";
        failures += file ? file->commit().value_or("(no failure)") : error;
        (void)!::write(pipe_fds[1], failures.data(), failures.size());
        ::_exit(0);
    }
    ::close(pipe_fds[1]);
    std::string reported;
    char buffer[512];
    for (ssize_t n; (n = ::read(pipe_fds[0], buffer, sizeof buffer)) > 0;)
        reported.append(buffer, static_cast<std::size_t>(n));
    ::close(pipe_fds[0]);
    int status = 0;
    ::waitpid(child, &status, 0);
    const std::string expected = "cannot write '" + (folder / "big.csv") + "': File too large";
    EXPECT_EQ(reported, expected + "\n" + expected);
    EXPECT_EQ(file_text(folder / "big.csv"), "old");
    EXPECT_EQ(folder.names(), Names{"big.csv"});
}

TEST(OutputFile, AMissingFolderIsNamed) {
    ScratchFolder folder("output");
    const auto failure = write_file_atomically(folder / "missing/f.txt", "x");
    ASSERT_TRUE(failure);
    EXPECT_EQ(*failure, "cannot write '" + (folder / "missing/f.txt") +
                            "': cannot create a file in '" + (folder / "missing") +
                            "': No such file or directory");
}

}  // namespace
}  // namespace mien
