// Writes ICT FaceKit's neutral and its ARKit-named shapes (../shared/faces/ict-facekit) as a GLB
// with morph targets, composed with tinygltf at test time, for the tests that hand such a face to
// the mien program itself (check_in_node.sh). Nothing of ICT's is committed.
// usage: compose_ict_glb SHARED_DIR OUT.glb   (exit 77 when SHARED_DIR has no ICT FaceKit)
#include <cstdio>
#include <optional>

#include "face/gltf_face.h"

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: compose_ict_glb SHARED_DIR OUT.glb\n");
        return 2;
    }
    const std::optional<std::vector<mien::testing::GltfMeshSpec>> meshes =
        mien::testing::ict_gltf_meshes(argv[1]);
    if (!meshes) {
        std::fprintf(stderr, "SKIP: %s/faces/ict-facekit is absent\n", argv[1]);
        return 77;
    }
    if (!mien::testing::write_bytes(argv[2],
                                    mien::testing::glb_bytes(mien::testing::gltf_face(*meshes)))) {
        std::fprintf(stderr, "compose_ict_glb: cannot write %s\n", argv[2]);
        return 1;
    }
    return 0;
}
