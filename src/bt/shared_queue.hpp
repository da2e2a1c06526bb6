#pragma once
// SharedQueue<T> (BT.CPP 4.x loop_node.h): a queue held by pointer in a blackboard entry, so a
// LoopInt/LoopBool/LoopDouble/LoopString pops it in place, and its text form "a;b;c".
#include <deque>
#include <memory>
#include <string>
#include <string_view>

#include "bt/string_converter.hpp"

namespace c2f::bt {

template <class T>
using SharedQueue = std::shared_ptr<std::deque<T>>;

/// "a;b;c" -> a queue of T, each item parsed by StringConverter<T> (ConversionError naming the
/// item); "" -> an empty queue. Text form: the items joined by ';'.
template <class T>
requires HasStringConverter<T>
struct StringConverter<SharedQueue<T>> {
  static SharedQueue<T> parse(std::string_view text) {
    auto queue = std::make_shared<std::deque<T>>();
    if (text.empty()) return queue;
    for (std::string_view item : split_semicolons(text)) {
      try {
        queue->push_back(StringConverter<T>::parse(item));
      } catch (const ConversionError& e) {
        throw ConversionError("queue item '" + std::string(item) + "' of '" + std::string(text) + "': " + e.what());
      }
    }
    return queue;
  }
  static std::string to_string(const SharedQueue<T>& value) {
    std::string out;
    if (!value) return out;
    for (const T& item : *value) {
      if (!out.empty()) out += ';';
      out += StringConverter<T>::to_string(item);
    }
    return out;
  }
  static std::string type_name() { return "SharedQueue<" + StringConverter<T>::type_name() + ">"; }
};

}  // namespace c2f::bt
