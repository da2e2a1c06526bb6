#pragma once
// The body of the loader fuzz target, shared by the libFuzzer binary and the corpus replay test.
#include <cstddef>
#include <cstdint>

namespace c2f::fuzz {

/// Loads `data` as tree XML. LoadError is the expected outcome of bad input and is swallowed;
/// any other exception escapes (libFuzzer reports it as a crash; the replay test fails).
void load_tree_from_bytes(const std::uint8_t* data, std::size_t size);

}  // namespace c2f::fuzz
