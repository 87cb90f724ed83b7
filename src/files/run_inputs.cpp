#include "files/run_inputs.h"

#include <sys/stat.h>

#include <algorithm>
#include <mutex>
#include <utility>
#include <vector>

namespace mien {
namespace {

using Identity = std::pair<unsigned long long, unsigned long long>;  // device, inode

struct Inputs {
    std::mutex mutex;
    std::vector<Identity> files;
};

Inputs& inputs() {
    static Inputs all;
    return all;
}

void remember(const struct stat& status) {
    const Identity identity{status.st_dev, status.st_ino};
    Inputs& all = inputs();
    std::lock_guard lock(all.mutex);
    if (std::find(all.files.begin(), all.files.end(), identity) == all.files.end())
        all.files.push_back(identity);
}

}  // namespace

void remember_input(const std::string& path) {
    struct stat status {};
    if (::stat(path.c_str(), &status) == 0)
        remember(status);
}

void remember_input(int descriptor) {
    struct stat status {};
    if (::fstat(descriptor, &status) == 0)
        remember(status);
}

bool is_input_of_this_run(unsigned long long device, unsigned long long inode) {
    Inputs& all = inputs();
    std::lock_guard lock(all.mutex);
    return std::find(all.files.begin(), all.files.end(), Identity{device, inode}) !=
           all.files.end();
}

void forget_inputs() {
    Inputs& all = inputs();
    std::lock_guard lock(all.mutex);
    all.files.clear();
}

}  // namespace mien
