#include "source/path_policy.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <string>

#include "support/scratch_folder.h"

namespace mien {
namespace {

TEST(PathPolicy, ALinkLoopIsAProblemNotAnException) {
    const test::ScratchFolder scratch;
    const std::string loop = scratch.link("loop", "loop");
    const PathStatus status = path_status(loop);
    EXPECT_EQ(status.kind, PathKind::unresolved);
    EXPECT_NE(status.problem.find("symbolic link loop"), std::string::npos) << status.problem;
    const ResolvedPath resolved = resolve_path(loop + "/entry.exp");
    EXPECT_FALSE(resolved.ok());
    EXPECT_NE(resolved.problem.find("symbolic link loop"), std::string::npos) << resolved.problem;
}

TEST(PathPolicy, AnOverlongNameIsAProblemNotAnException) {
    const test::ScratchFolder scratch;
    const std::string name = scratch / std::string(256, 'a');
    EXPECT_EQ(path_status(name).kind, PathKind::unresolved);
    EXPECT_NE(path_status(name).problem.find("longer than the file system allows"),
              std::string::npos);
}

TEST(PathPolicy, KindsOfFiles) {
    const test::ScratchFolder scratch;
    EXPECT_EQ(path_status(scratch.write("a.txt", "x")).kind, PathKind::file);
    EXPECT_EQ(path_status(scratch.folder("sub")).kind, PathKind::folder);
    EXPECT_EQ(path_status(scratch.fifo("pipe")).kind, PathKind::other);
    EXPECT_EQ(path_status("/dev/zero").kind, PathKind::other);
    EXPECT_EQ(path_status(scratch / "none").kind, PathKind::missing);
    EXPECT_EQ(path_status(scratch / "a.txt/under-a-file").kind, PathKind::missing);
}

TEST(PathPolicy, ResolvingFollowsLinksAndKeepsWhatDoesNotExist) {
    const test::ScratchFolder scratch;
    scratch.folder("real/inner");
    scratch.link("via", "real/inner");
    const std::string root = resolve_path(scratch.path().string()).path;
    EXPECT_EQ(resolve_path(scratch / "via/../x.wav").path, root + "/real/x.wav");
    EXPECT_EQ(resolve_path(scratch / "real/missing/../y").path, root + "/real/y");
    EXPECT_EQ(resolve_path(scratch / "via/new/file.txt").path, root + "/real/inner/new/file.txt");
    const ResolvedPath self = resolve_path("/proc/self");
    ASSERT_TRUE(self.ok());
    EXPECT_EQ(self.path, "/proc/" + std::to_string(::getpid()));
}

TEST(PathPolicy, WithinComparesWholeNames) {
    EXPECT_TRUE(is_within("/data/dict/a.exp", "/data/dict"));
    EXPECT_TRUE(is_within("/data/dict", "/data/dict"));
    EXPECT_TRUE(is_within("/data/dict/a.exp", "/data/dict/"));
    EXPECT_FALSE(is_within("/data/dictionary-old/a.exp", "/data/dict"));
    EXPECT_FALSE(is_within("/data", "/data/dict"));
    EXPECT_TRUE(is_within("/etc/passwd", "/"));
}

TEST(PathPolicy, AllowsOnlyUnderItsFolders) {
    const test::ScratchFolder scratch;
    scratch.folder("mine");
    scratch.folder("theirs");
    scratch.link("mine/out", "../theirs");
    PathPolicy policy;
    ASSERT_TRUE(policy.allow(scratch / "mine"));
    EXPECT_FALSE(policy.allow(scratch.link("loop", "loop")));
    EXPECT_EQ(policy.roots().size(), 1u);
    EXPECT_TRUE(policy.allows(resolve_path(scratch / "mine/take.wav").path));
    // Through the link the name leaves the folder: its resolved form is what counts.
    EXPECT_FALSE(policy.allows(resolve_path(scratch / "mine/out/take.wav").path));
    EXPECT_FALSE(policy.allows(resolve_path(scratch / "mine/../theirs/take.wav").path));
    EXPECT_FALSE(policy.allows(resolve_path("/proc/self").path));
}

}  // namespace
}  // namespace mien
