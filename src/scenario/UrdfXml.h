// The checks a URDF text passes before any XML parser builds a tree of it (UrdfArm.cpp): bounds on
// its shape, then strict well-formedness. Internal to scenario/.
#pragma once

#include <string>

#include "scenario/UrdfArm.h"

namespace spacearm::scenario {

// Refuses, as a ScenarioError located in `source_name`, a text over the limits' size, element
// count, nesting depth or attributes per element (a linear scan, before any parser sees it), a
// DOCTYPE that declares or references entities, names an external DTD or declares attribute
// defaults, and then, with libxml2 (no entity substitution, no DTD loading, no network), any
// text that is not well-formed XML. On success returns the text with its DOCTYPE (if any)
// blanked out, newlines kept, so that TinyXML and urdfdom see the same lines and columns and
// nothing they would misread.
std::string checkUrdfXml(const std::string& text, const std::string& source_name,
                         const UrdfArmLimits& limits);

}  // namespace spacearm::scenario
