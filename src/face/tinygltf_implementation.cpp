// tinygltf's implementation, compiled into mien itself with hidden visibility (src/face/
// CMakeLists.txt), rather than taken from Debian's libtinygltf.so.
//
// Why: Assimp pulls in libdraco, which exports its own copy of tinygltf's symbols, from another
// tinygltf version whose classes have other layouts. With tinygltf in a shared library, which copy
// mien's calls reach was up to the order of libraries on the link line (the dynamic linker binds
// each call to the first library that has the symbol): through draco's, loading a GLB corrupted
// the stack. Compiled in, every tinygltf call in mien is bound when mien is linked, to this copy;
// hidden, it is not exported either, so libdraco keeps its own. tests/export/tinygltf_binding.sh
// checks both on the mien program.
//
// The same macros as Debian's build (images through stb, JSON through nlohmann), so every file that
// includes <tiny_gltf.h> sees the classes this file defines.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
