// libFuzzer entry point of the mesh harness (built only with VFSIM_FUZZ=ON and clang).
#include <cstddef>
#include <cstdint>

#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    vfsim::fuzz::mesh_input(data, size);
    return 0;
}
