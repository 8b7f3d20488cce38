// Every controller kind the program knows, as a value, and the one table of what each kind is.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace spacearm::control {

// In the order the program lists them; open-loop (prescribed torque, no controller) last.
enum class ControllerKind { Fsmpid, Smpid, Pid, Ctc, FsmpidLiteral, GjmRmrc, OpenLoop };

// The law a kind evaluates (the three sliding-mode kinds share one).
// ResolvedMotionRate: an end-effector task resolved into joint rates through J* (docs/tasks.md).
enum class LawFamily { SlidingModePid, Pid, ComputedTorque, ResolvedMotionRate, PrescribedTorque };

// The [control] sub-tables of a scenario file; a kind reads some of them.
enum class ControlTable { GainRanges, Fuzzy, Smpid, Pid, Ctc, Literal, GjmRmrc };

struct ControllerTraits {
  const char* name;  // as written in scenario files and output folders
  LawFamily family;
  std::vector<ControlTable> reads;
  bool sliding_surface;  // acts on S = K_D de + K_P e + z_S (Eq. 14)
  bool fuzzy_scheduled;  // K_P, K_D, K_I come from the fuzzy rules of Tables 1-3
  bool open_loop;        // no controller: the scenario's prescribed torques
  bool tunable_gains;    // fixed normalised gains that `spacearm tune` searches
  const char* description;
};

const std::vector<ControllerKind>& allControllerKinds();
const ControllerTraits& traitsOf(ControllerKind kind);
std::string nameOf(ControllerKind kind);
// Nullopt for a name no kind has.
std::optional<ControllerKind> controllerKindNamed(std::string_view name);
// "fsmpid, smpid, ..." of the given kinds, for messages.
std::string joinedNames(const std::vector<ControllerKind>& kinds);

// Every table, in the order a scenario file's tables are checked, and its key there.
const std::vector<ControlTable>& allControlTables();
const char* keyOf(ControlTable table);
// The kinds that read `table`, in allControllerKinds() order.
std::vector<ControllerKind> readersOf(ControlTable table);
// Whether one of `kinds` reads `table` (a scenario file writes only the tables its laws read).
bool anyReads(const std::vector<ControllerKind>& kinds, ControlTable table);

// Whether `kind` can run under gjm-rmrc as its joint law: a law on the joints alone (not
// gjm-rmrc itself, not open loop).
bool isJointLaw(ControllerKind kind);
// The joint laws, for messages.
std::vector<ControllerKind> jointLawKinds();
// The laws `kinds` evaluate: `kinds`, with gjm-rmrc's joint law after it when it is listed (the
// tables a scenario's runs read are those these read).
std::vector<ControllerKind> lawsEvaluated(const std::vector<ControllerKind>& kinds,
                                          ControllerKind rmrc_joint_law);

}  // namespace spacearm::control
