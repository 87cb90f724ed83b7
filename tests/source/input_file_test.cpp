#include "source/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "source/source_file.h"
#include "support/scratch_folder.h"

namespace mien {
namespace {

// A scratch folder of the test's own, removed afterwards.
class InputFile : public ::testing::Test {
  protected:
    std::string write(const std::string& name, const std::string& text) {
        return scratch_.write(name, text);
    }

    test::ScratchFolder scratch_;
};

TEST_F(InputFile, ReadsARegularFileWhole) {
    std::string error;
    const auto bytes = read_input_file(write("a.mien", "Hello\n"), input_limits::kScript, error);
    ASSERT_TRUE(bytes) << error;
    EXPECT_EQ(*bytes, "Hello\n");
}

TEST_F(InputFile, AMissingFileGivesTheSystemsReason) {
    std::string error;
    EXPECT_FALSE(
        read_input_file((scratch_.path() / "none").string(), input_limits::kScript, error));
    EXPECT_EQ(error, "No such file or directory");
}

TEST_F(InputFile, AFolderIsNotAFile) {
    std::string error;
    EXPECT_FALSE(read_input_file(scratch_.path().string(), input_limits::kScript, error));
    EXPECT_EQ(error, "is a folder, not a file");
}

// A FIFO with no writer blocks a plain open for ever; this one is refused on stat, and the
// open (O_NONBLOCK) could not block either.
TEST_F(InputFile, AFifoIsRefusedWithoutBlocking) {
    const std::string fifo = (scratch_.path() / "pipe").string();
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::string error;
    EXPECT_FALSE(read_input_file(fifo, input_limits::kScript, error));
    EXPECT_EQ(error, "is a FIFO (named pipe), not a regular file");
}

TEST_F(InputFile, ADeviceIsRefused) {
    std::string error;
    EXPECT_FALSE(read_input_file("/dev/zero", input_limits::kScript, error));
    EXPECT_EQ(error, "is a character device, not a regular file");
}

TEST_F(InputFile, AFileOverTheLimitIsRefusedWithBothSizes) {
    const std::string path = write("big.exp", std::string(3000, 'x'));
    std::string error;
    EXPECT_FALSE(read_input_file(path, InputLimit{2048, "a dictionary entry"}, error));
    EXPECT_EQ(error, "is 3 KiB, more than the 2 KiB mien reads for a dictionary entry");
    EXPECT_TRUE(read_input_file(path, InputLimit{3000, "a dictionary entry"}, error)) << error;
}

// /proc files say their size is 0 and are not: the read stops at the limit all the same.
TEST_F(InputFile, AFileLargerThanItsStatSaysStopsAtTheLimit) {
    std::string error;
    const auto small = read_input_file("/proc/self/status", InputLimit{1 << 20, "a test"}, error);
    ASSERT_TRUE(small) << error;
    EXPECT_NE(small->find("Name:"), std::string::npos);
    EXPECT_FALSE(read_input_file("/proc/self/status", InputLimit{16, "a test"}, error));
    EXPECT_NE(error.find("more than the 16 bytes mien reads for a test"), std::string::npos)
        << error;
}

TEST_F(InputFile, ReadSourceFileKeepsThePath) {
    std::string error;
    const std::string path = write("b.mien", "x\n");
    const SourceFilePtr file = read_source_file(path, input_limits::kScript, error);
    ASSERT_TRUE(file) << error;
    EXPECT_EQ(file->path(), path);
    EXPECT_EQ(file->text(), "x\n");
    EXPECT_EQ(read_source_file(scratch_.path().string(), input_limits::kScript, error), nullptr);
}

TEST(DescribeSize, ReadsAsAPersonWouldWriteIt) {
    EXPECT_EQ(describe_size(12), "12 bytes");
    EXPECT_EQ(describe_size(4096), "4 KiB");
    EXPECT_EQ(describe_size(16 << 20), "16 MiB");
    EXPECT_EQ(describe_size((16 << 20) + (1 << 19)), "16.5 MiB");
}

}  // namespace
}  // namespace mien
