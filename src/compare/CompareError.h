// Input `spacearm compare` cannot compare (exit status 2): the message names the path.
#pragma once

#include <stdexcept>

namespace spacearm::compare {

class CompareError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace spacearm::compare
