// The traits table of the controller kinds.
#include "control/ControllerKind.h"

#include <algorithm>

namespace spacearm::control {

namespace {

using T = ControlTable;

// One row per kind, in enum order.
const std::vector<ControllerTraits>& traitsTable() {
  static const std::vector<ControllerTraits> table = {
      {"fsmpid",
       LawFamily::SlidingModePid,
       {T::GainRanges, T::Fuzzy},
       /*sliding_surface=*/true,
       /*fuzzy_scheduled=*/true,
       /*open_loop=*/false,
       /*tunable_gains=*/false,
       "the paper's law: sliding-mode PID of Eqs. (13-22), K_P, K_D and K_I scheduled by the fuzzy "
       "rules of Tables 1-3, on the controller's DEM model"},
      {"smpid",
       LawFamily::SlidingModePid,
       {T::GainRanges, T::Smpid},
       /*sliding_surface=*/true,
       /*fuzzy_scheduled=*/false,
       /*open_loop=*/false,
       /*tunable_gains=*/true,
       "the same sliding-mode PID law with fixed gains, the centre of the ranges (K_P = 8, K_D = "
       "4, K_I = 8)"},
      {"pid",
       LawFamily::Pid,
       {T::GainRanges, T::Pid},
       /*sliding_surface=*/false,
       /*fuzzy_scheduled=*/false,
       /*open_loop=*/false,
       /*tunable_gains=*/true,
       "model-free joint PID with fixed gains (K_P = 10, K_D = 4, K_I = 25/3)"},
      {"ctc",
       LawFamily::ComputedTorque,
       {T::Ctc},
       /*sliding_surface=*/false,
       /*fuzzy_scheduled=*/false,
       /*open_loop=*/false,
       /*tunable_gains=*/false,
       "computed torque on the controller's reduced model, error poles at (s + w)^3, w = 4.5 "
       "rad/s"},
      {"fsmpid-literal",
       LawFamily::SlidingModePid,
       {T::GainRanges, T::Fuzzy, T::Literal},
       /*sliding_surface=*/true,
       /*fuzzy_scheduled=*/true,
       /*open_loop=*/false,
       /*tunable_gains=*/false,
       "fsmpid with the printed reference rate dq_r = lambda1 dq_d + lambda2 e + lambda3 int e "
       "read literally (docs/readings.md)"},
      {"gjm-rmrc",
       LawFamily::ResolvedMotionRate,
       {T::GjmRmrc},
       /*sliding_surface=*/false,
       /*fuzzy_scheduled=*/false,
       /*open_loop=*/false,
       /*tunable_gains=*/false,
       "the [[task]]'s end-effector motion resolved into joint rates through the damped "
       "pseudo-inverse of the generalized Jacobian J* (or in the reaction null space: mode = "
       "\"rns\"), tracked by a joint law, ctc's unless [control.gjm-rmrc] joint_law names another "
       "(docs/tasks.md); no task: the end effector holds still"},
      {"open-loop",
       LawFamily::PrescribedTorque,
       {},
       /*sliding_surface=*/false,
       /*fuzzy_scheduled=*/false,
       /*open_loop=*/true,
       /*tunable_gains=*/false,
       "no controller: the scenario's prescribed torques"},
  };
  return table;
}

}  // namespace

const std::vector<ControllerKind>& allControllerKinds() {
  static const std::vector<ControllerKind> kinds = {
      ControllerKind::Fsmpid,  ControllerKind::Smpid,         ControllerKind::Pid,
      ControllerKind::Ctc,     ControllerKind::FsmpidLiteral, ControllerKind::GjmRmrc,
      ControllerKind::OpenLoop};
  return kinds;
}

const ControllerTraits& traitsOf(ControllerKind kind) {
  return traitsTable().at(static_cast<std::size_t>(kind));
}

std::string nameOf(ControllerKind kind) {
  return traitsOf(kind).name;
}

std::optional<ControllerKind> controllerKindNamed(std::string_view name) {
  for (ControllerKind k : allControllerKinds())
    if (name == traitsOf(k).name) return k;
  return std::nullopt;
}

std::string joinedNames(const std::vector<ControllerKind>& kinds) {
  std::string out;
  for (ControllerKind k : kinds) out += (out.empty() ? "" : ", ") + nameOf(k);
  return out;
}

const std::vector<ControlTable>& allControlTables() {
  static const std::vector<ControlTable> tables = {T::GainRanges, T::Fuzzy,   T::Smpid,  T::Pid,
                                                   T::Ctc,        T::Literal, T::GjmRmrc};
  return tables;
}

const char* keyOf(ControlTable table) {
  switch (table) {
    case T::GainRanges:
      return "gain_ranges";
    case T::Fuzzy:
      return "fuzzy";
    case T::Smpid:
      return "smpid";
    case T::Pid:
      return "pid";
    case T::Ctc:
      return "ctc";
    case T::Literal:
      return "literal";
    case T::GjmRmrc:
      return "gjm-rmrc";
  }
  return "";
}

std::vector<ControllerKind> readersOf(ControlTable table) {
  std::vector<ControllerKind> out;
  for (ControllerKind k : allControllerKinds())
    if (anyReads({k}, table)) out.push_back(k);
  return out;
}

bool anyReads(const std::vector<ControllerKind>& kinds, ControlTable table) {
  return std::any_of(kinds.begin(), kinds.end(), [table](ControllerKind k) {
    const auto& reads = traitsOf(k).reads;
    return std::find(reads.begin(), reads.end(), table) != reads.end();
  });
}

bool isJointLaw(ControllerKind kind) {
  const LawFamily family = traitsOf(kind).family;
  return family != LawFamily::ResolvedMotionRate && family != LawFamily::PrescribedTorque;
}

std::vector<ControllerKind> jointLawKinds() {
  std::vector<ControllerKind> out;
  for (ControllerKind k : allControllerKinds())
    if (isJointLaw(k)) out.push_back(k);
  return out;
}

std::vector<ControllerKind> lawsEvaluated(const std::vector<ControllerKind>& kinds,
                                          ControllerKind rmrc_joint_law) {
  std::vector<ControllerKind> out;
  for (ControllerKind k : kinds) {
    out.push_back(k);
    if (k == ControllerKind::GjmRmrc) out.push_back(rmrc_joint_law);
  }
  return out;
}

}  // namespace spacearm::control
