// Every reading of the paper this reproduction makes (docs/readings.md), with its reason.
#pragma once

#include <string>
#include <vector>

namespace spacearm::report {

struct Reading {
  std::string where;    // the paper's place: "Eq. (11)", "Section 4", ...
  std::string reading;  // what this project takes it to say
  std::string reason;   // why
};

const std::vector<Reading>& readingsOfThePaper();

}  // namespace spacearm::report
