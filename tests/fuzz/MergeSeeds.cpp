// The merge reader's seeds: sweep files as spacearm writes them (two shards of a small sweep, a
// failed run, a NULL metric), into the folder given. Run by .ci/sanitize before the fuzzer.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "sweep/SweepDatabase.h"

int main(int argc, char** argv) {
  namespace sw = spacearm::sweep;
  if (argc != 2) {
    std::fprintf(stderr, "usage: merge_seeds FOLDER\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  for (int shard = 1; shard <= 2; ++shard) {
    sw::SweepData d;
    d.meta = {{"schema_version", std::to_string(sw::kSweepSchemaVersion)},
              {"scenario_name", "seed"},
              {"scenario_source", "embedded:paper-step"},
              {"controllers", "fsmpid,pid"},
              {"runs", "4"},
              {"spread", "0.2"},
              {"seed", "11"},
              {"parameters", "mass,inertia"},
              {"distribution", "uniform"},
              {"shard", std::to_string(shard) + "/2"}};
    d.columns = {{"m0", "m1", "I0_zz", "I1_zz"}, {"iae_2", "overshoot_pct_2", "chattering"}};
    for (long k = shard - 1; k < 4; k += 2)
      for (const char* c : {"fsmpid", "pid"}) {
        const bool ok = k != 3;
        d.rows.push_back({k,
                          c,
                          static_cast<std::uint64_t>(1000 + k),
                          {4.0 + 0.1 * k, 1.1, 0.5, 0.25},
                          {ok ? std::optional<double>(0.1 * k) : std::nullopt, 12.5, 3.0},
                          ok,
                          ok ? "" : "stopped at max_steps",
                          100 + k,
                          0.25});
      }
    const std::filesystem::path p = dir / ("shard-" + std::to_string(shard) + ".sqlite");
    std::filesystem::remove(p);
    sw::writeSweepDatabase(p, d);
  }
  return 0;
}
