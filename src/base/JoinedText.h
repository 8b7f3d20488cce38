// Items written one after another with a separator between them, as the lists in messages are.
#pragma once

#include <string>
#include <string_view>

namespace spacearm::base {

// The text of each item of `items` (`text(item)`, a string or anything a string can append),
// with `separator` between two items: "" for no items, no separator before the first or after
// the last.
template <class Items, class Text>
std::string joined(const Items& items, std::string_view separator, Text text) {
  std::string out;
  bool first = true;
  for (const auto& item : items) {
    if (!first) out += separator;
    first = false;
    out += text(item);
  }
  return out;
}

// The same for items that are text already: "a, b, c" for joined({"a", "b", "c"}, ", ").
template <class Items>
std::string joined(const Items& items, std::string_view separator) {
  return joined(items, separator, [](const auto& item) -> std::string_view { return item; });
}

}  // namespace spacearm::base
