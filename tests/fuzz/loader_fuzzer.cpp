// libFuzzer target: the tree loader must never crash, leak or hang on any input.
#include <cstddef>
#include <cstdint>

#include "loader_fuzz_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  c2f::fuzz::load_tree_from_bytes(data, size);
  return 0;
}
