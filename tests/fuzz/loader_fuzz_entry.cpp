#include "loader_fuzz_entry.hpp"

#include <memory>
#include <string_view>

#include "bt/clock.hpp"
#include "bt/factory.hpp"
#include "bt/load_error.hpp"

namespace c2f::fuzz {

void load_tree_from_bytes(const std::uint8_t* data, std::size_t size) {
  // One factory per process: registration is not what is being fuzzed.
  static const std::unique_ptr<bt::Factory> factory = [] {
    auto f = std::make_unique<bt::Factory>();
    f->set_clock(std::make_shared<bt::ManualClock>());
    return f;
  }();
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  try {
    const bt::Tree tree = factory->create_tree_from_text(xml, "fuzz.xml");
    (void)tree.nodes().size();
  } catch (const bt::LoadError&) {
    // Bad input, correctly reported.
  }
}

}  // namespace c2f::fuzz
