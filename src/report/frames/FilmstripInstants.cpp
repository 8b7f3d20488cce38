// The filmstrip's instants from the events of the case and the error the trace records.
#include "report/frames/FilmstripInstants.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "graphics/render/Filmstrip.h"

namespace spacearm::report {

namespace {

enum Precedence { kStart, kEvent, kPeak, kSettled, kEnd, kFill };

struct Candidate {
  std::size_t row;
  Precedence precedence;
  std::string what;
};

std::size_t firstRowAtOrAfter(const std::vector<double>& t, double x) {
  return static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), x) - t.begin());
}

// max_k |e_k| at a row.
double largestError(const std::vector<const std::vector<double>*>& e, std::size_t i) {
  double m = 0;
  for (const auto* ek : e) m = std::max(m, std::abs((*ek)[i]));
  return m;
}

// The first row after the last one in [first, last) with max_k |e_k| >= band; none when that
// last row ends the segment (not settled inside it) or no row is outside (settled throughout).
std::optional<std::size_t> settlingRow(const std::vector<const std::vector<double>*>& e,
                                       std::size_t first, std::size_t last, double band) {
  for (std::size_t i = last; i > first; --i)
    if (largestError(e, i - 1) >= band) {
      if (i == last) return std::nullopt;
      return i;
    }
  return std::nullopt;
}

// The peak and settling candidates of the segment [first, last) of rows.
void segmentCandidates(const std::vector<const std::vector<double>*>& e, std::size_t first,
                       std::size_t last, bool disturbance, bool settles,
                       std::vector<Candidate>& out) {
  if (e.empty() || first + 1 >= last) return;
  double peak = 0, band = 0;
  std::size_t peak_row = first;
  if (disturbance) {
    for (std::size_t i = first; i < last; ++i)
      if (const double m = largestError(e, i); m > peak) peak = m, peak_row = i;
    if (peak > 0) out.push_back({peak_row, kPeak, "peak error"});
    band = 0.02 * peak;
  } else {
    // Overshoot: an error of the sign opposite to the one the edge left on that joint.
    std::vector<double> sign;
    for (const auto* ek : e) sign.push_back(((*ek)[first] > 0) - ((*ek)[first] < 0));
    for (std::size_t i = first; i < last; ++i)
      for (std::size_t k = 0; k < e.size(); ++k)
        if (const double o = -sign[k] * (*e[k])[i]; o > peak) peak = o, peak_row = i;
    if (peak > 0) out.push_back({peak_row, kPeak, "peak overshoot"});
    band = 0.02 * largestError(e, first);
  }
  if (band > 0 && settles)
    if (const auto row = settlingRow(e, first, last, band))
      out.push_back({*row, kSettled, "settled"});
}

}  // namespace

std::vector<FilmstripInstant> filmstripInstants(const sim::Trace& trace,
                                                const std::vector<double>& reference_edges,
                                                std::optional<double> disturbance_onset,
                                                bool settles, int count) {
  const std::vector<double>& t = trace.column("t");
  if (t.empty() || count < 1) return {};
  std::vector<const std::vector<double>*> e;
  for (int k = 2; trace.indexOf("e" + std::to_string(k)) >= 0; ++k)
    e.push_back(&trace.column("e" + std::to_string(k)));

  // The segments: from the start and from each event inside the run.
  std::map<double, bool> starts{{t.front(), false}};  // time -> is the disturbance onset
  std::vector<Candidate> candidates{{0, kStart, "start"}};
  for (double te : reference_edges)
    if (te >= t.front() && te < t.back()) {
      starts.emplace(te, false);
      candidates.push_back({firstRowAtOrAfter(t, te), kEvent, "reference edge"});
    }
  if (disturbance_onset && *disturbance_onset >= t.front() && *disturbance_onset < t.back()) {
    starts[*disturbance_onset] = true;
    candidates.push_back({firstRowAtOrAfter(t, *disturbance_onset), kEvent, "disturbance on"});
  }
  bool settled_at_end = false;
  for (auto it = starts.begin(); it != starts.end(); ++it) {
    const auto next = std::next(it);
    const std::size_t first = firstRowAtOrAfter(t, it->first);
    const std::size_t last = next == starts.end() ? t.size() : firstRowAtOrAfter(t, next->first);
    const std::size_t before = candidates.size();
    segmentCandidates(e, first, last, it->second, settles, candidates);
    if (next == starts.end())
      for (std::size_t c = before; c < candidates.size(); ++c)
        settled_at_end = settled_at_end || candidates[c].precedence == kSettled;
  }
  // The end only when the motion has not settled before it: else it repeats the settled pose.
  if (!settled_at_end) candidates.push_back({t.size() - 1, kEnd, "end"});

  // One per row, the one of highest precedence; then the `count` of highest precedence.
  std::map<std::size_t, Candidate> by_row;
  for (const Candidate& c : candidates) {
    auto [it, fresh] = by_row.emplace(c.row, c);
    if (!fresh && c.precedence < it->second.precedence) it->second = c;
  }
  std::vector<Candidate> chosen;
  for (const auto& [row, c] : by_row) chosen.push_back(c);
  std::stable_sort(chosen.begin(), chosen.end(), [](const Candidate& a, const Candidate& b) {
    return a.precedence < b.precedence;
  });
  if (chosen.size() > static_cast<std::size_t>(count)) chosen.resize(count);
  const auto byRow = [](const Candidate& a, const Candidate& b) { return a.row < b.row; };
  std::sort(chosen.begin(), chosen.end(), byRow);

  // Fill: halve the largest gap up to the last instant that is not the end (up to the end when
  // nothing but the start is known).
  std::size_t span_end = 0;
  for (const Candidate& c : chosen)
    if (c.precedence != kEnd) span_end = std::max(span_end, c.row);
  if (span_end == 0) span_end = t.size() - 1;
  while (chosen.size() < static_cast<std::size_t>(count)) {
    std::size_t best = 0;
    double widest = 0;
    for (std::size_t i = 0; i + 1 < chosen.size() && chosen[i + 1].row <= span_end; ++i)
      if (chosen[i + 1].row > chosen[i].row + 1 && t[chosen[i + 1].row] - t[chosen[i].row] > widest)
        widest = t[chosen[i + 1].row] - t[chosen[i].row], best = i;
    if (!(widest > 0)) break;
    const double mid = (t[chosen[best].row] + t[chosen[best + 1].row]) / 2;
    std::size_t row = graphics::render::nearestSamples(t, {mid}).front();
    row = std::clamp(row, chosen[best].row + 1, chosen[best + 1].row - 1);
    chosen.push_back({row, kFill, ""});
    std::sort(chosen.begin(), chosen.end(), byRow);
  }

  std::vector<FilmstripInstant> out;
  for (const Candidate& c : chosen) out.push_back({t[c.row], c.what});
  return out;
}

std::string filmstripLabel(const FilmstripInstant& instant) {
  const std::string time = graphics::render::timeLabel(instant.t);
  // Two lines: "t = 20.84 s, peak error" is wider than a tile.
  return instant.what.empty() ? time : time + "\n" + instant.what;
}

}  // namespace spacearm::report
