// The paper's numbering of the active joints: joint 1 joins the arm to the base, so active joint
// k (from 0) is joint k + 2 in every label, column and message.
#pragma once

#include <string>

namespace spacearm::model {

template <typename Index>
constexpr Index jointNumber(Index k) {
  return k + 2;
}

// "2", "3", ...: as trace columns ("q2"), metrics keys and messages write it.
template <typename Index>
std::string jointLabel(Index k) {
  return std::to_string(jointNumber(k));
}

}  // namespace spacearm::model
