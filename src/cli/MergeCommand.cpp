// `spacearm merge`: the shards of a sweep joined into the database and page of the whole sweep.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "base/JoinedText.h"
#include "base/QuotedText.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "cli/OutputStaging.h"
#include "cli/SweepOutput.h"
#include "sweep/SweepDatabase.h"

namespace spacearm::cli {

namespace {

struct MergeOptions {
  std::vector<std::string> parts;
  std::string out;
  bool force = false;
  std::string format = "sqlite";
};

// What may differ between the parts of one sweep: which shard each is, and the path the
// scenario was read from (the hash says whether it is the same scenario).
bool partOwn(const std::string& key) {
  return key == "shard" || key == "scenario_source";
}

std::filesystem::path databaseOf(const std::string& part) {
  std::error_code ec;
  if (std::filesystem::is_directory(part, ec)) return std::filesystem::path(part) / "sweep.sqlite";
  return part;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i)
    if (i == s.size() || s[i] == ',') {
      if (i > start) out.push_back(s.substr(start, i - start));
      start = i + 1;
    }
  return out;
}

// Runs as "3, 7, 12-15".
std::string runList(const std::vector<long>& runs) {
  std::vector<std::string> spans;
  for (std::size_t i = 0; i < runs.size();) {
    std::size_t j = i;
    while (j + 1 < runs.size() && runs[j + 1] == runs[j] + 1) ++j;
    spans.push_back(std::to_string(runs[i]) + (j > i ? "-" + std::to_string(runs[j]) : ""));
    i = j + 1;
  }
  return base::joined(spans, ", ");
}

sweep::SweepData merged(const std::vector<std::string>& parts) {
  std::vector<sweep::SweepData> read;
  std::vector<std::string> where;
  for (const auto& p : parts) {
    const std::string db = databaseOf(p).string();
    std::error_code ec;
    for (const auto& w : where)
      if (std::filesystem::equivalent(w, db, ec))
        throw sweep::SweepError(db + ": given twice (as " + w + ")");
    where.push_back(db);
    read.push_back(sweep::readSweepDatabase(where.back()));
  }
  const sweep::SweepData& first = read.front();
  for (std::size_t i = 1; i < read.size(); ++i) {
    for (const auto& [key, value] : first.meta) {
      if (partOwn(key)) continue;
      std::string other;
      try {
        other = sweep::metaValue(read[i].meta, key, where[i]);
      } catch (const sweep::SweepError&) {
        throw sweep::SweepError(where[i] + ": meta: " + key + ": missing, " + where[0] + " has \"" +
                                value + "\"");
      }
      if (other != value)
        throw sweep::SweepError(where[i] + ": meta: " + key + ": \"" + other + "\", but " +
                                where[0] + " has \"" + value +
                                "\" (parts of different sweeps are not merged)");
    }
    if (read[i].meta.size() != first.meta.size())
      throw sweep::SweepError(where[i] + ": meta: has other entries than " + where[0]);
    if (read[i].columns.draws != first.columns.draws ||
        read[i].columns.metrics != first.columns.metrics)
      throw sweep::SweepError(where[i] + ": runs: other columns than " + where[0]);
  }
  sweep::SweepData out;
  out.meta = first.meta;
  for (auto& [key, value] : out.meta)
    if (key == "shard") value = "all";
  out.columns = first.columns;
  const auto controllers = split(sweep::metaValue(first.meta, "controllers", where[0]));
  // Checked by the reader: a whole number from 1 to kMaxSweepRuns.
  const long runs = std::stol(sweep::metaValue(first.meta, "runs", where[0]));
  // Which part each (controller, run) came from: a second one is a duplicate.
  std::map<std::pair<std::string, long>, std::size_t> from;
  for (std::size_t i = 0; i < read.size(); ++i)
    for (auto& r : read[i].rows) {
      if (std::find(controllers.begin(), controllers.end(), r.controller) == controllers.end() ||
          r.run < 0 || r.run >= runs)
        throw sweep::SweepError(where[i] + ": runs: run " + std::to_string(r.run) + " of " +
                                r.controller + " is not in the sweep (its controllers: " +
                                sweep::metaValue(first.meta, "controllers", where[0]) +
                                "; runs 0 to " + std::to_string(runs - 1) + ")");
      const auto [it, fresh] = from.emplace(std::make_pair(r.controller, r.run), i);
      if (!fresh)
        throw sweep::SweepError(where[i] + ": runs: run " + std::to_string(r.run) + " of " +
                                r.controller + " is also in " + where[it->second]);
      out.rows.push_back(std::move(r));
    }
  std::vector<std::string> missing;
  for (const auto& c : controllers) {
    std::vector<long> absent;
    for (long k = 0; k < runs; ++k)
      if (!from.count({c, k})) absent.push_back(k);
    if (!absent.empty()) missing.push_back(c + ": " + runList(absent));
  }
  if (!missing.empty())
    throw sweep::SweepError(base::joined(where, ", ") + ": runs: missing runs (of 0 to " +
                            std::to_string(runs - 1) + ") " + base::joined(missing, "; ") +
                            " (a shard not given, or not finished?)");
  sweep::sortRows(out);
  return out;
}

int mergeCommand(const MergeOptions& o) {
  // Everything is read and checked before the output folder is touched.
  sweep::SweepData data;
  try {
    data = merged(o.parts);
  } catch (const sweep::SweepError& e) {
    // The message may quote a part's text: echoed with its control characters escaped.
    std::cerr << "spacearm: " << base::terminalSafe(e.what()) << "\n";
    return 2;
  }
  const bool csv = csvFormat(o.format);
  OutputStaging staging(o.out, sweepEntries(true, csv), o.force,
                        std::vector<std::filesystem::path>(o.parts.begin(), o.parts.end()));
  writeSweepOutput(staging, data, true, csv);
  staging.commit();
  if (!quiet())
    std::cout << base::terminalSafe(sweep::metaValue(data.meta, "scenario_name", o.out)) << ": "
              << data.rows.size() << " runs from " << o.parts.size() << " parts -> " << o.out
              << std::endl;
  return 0;
}

}  // namespace

Action addMergeCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "merge",
      "Join the shards of a sweep (sweep --shard K/N) into the database and page of the whole "
      "sweep; parts of different sweeps, missing and duplicate runs are refused");
  auto o = std::make_shared<MergeOptions>();
  cmd->add_option("parts", o->parts, "The parts: sweep.sqlite files, or folders holding one")
      ->required();
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_flag(
      "--force", o->force,
      "Write into a folder that holds files spacearm did not write (they are left alone)");
  cmd->add_option("--format", o->format, "sqlite (default), or csv: runs.csv beside the database")
      ->check(CLI::IsMember({"sqlite", "csv"}));
  addQuietOption(*cmd);
  return [o] { return mergeCommand(*o); };
}

}  // namespace spacearm::cli
