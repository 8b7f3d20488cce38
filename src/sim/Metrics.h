// Performance metrics of a run: pure functions on sampled time series (t, x) (docs/metrics.md).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "control/Reference.h"

namespace spacearm::sim {

// A sampled signal: values at the instants of a time vector of the same size (t non-decreasing).
// Every function throws std::invalid_argument when a signal's size differs from t's.
using Series = std::vector<double>;

// Integrals by the trapezoid rule over the whole series (0 with fewer than 2 samples).
double integralAbsoluteError(const Series& t, const Series& e);      // IAE = int |e| dt
double integralSquaredError(const Series& t, const Series& e);       // ISE = int e^2 dt
double integralTimeAbsoluteError(const Series& t, const Series& e);  // ITAE = int t |e| dt

// The response of a joint angle q to one reference edge (a jump, or a motion of duration > 0),
// over the samples edge.time <= t < window_end.
struct EdgeResponse {
  // Largest excursion beyond the new value, in the edge's direction, in % of |edge size| (>= 0),
  // from the edge's end on (a motion's path may itself pass its end value while it moves).
  double overshoot_percent = 0.0;
  // Time from the edge's end (a jump's time, a motion's last instant) until |q - edge.to| <=
  // band |edge size| for good within the window (the crossing interpolated linearly between
  // samples; 0 if q is within the band for good by the end); nullopt if the window ends outside
  // the band.
  std::optional<double> settling_time;
};
// nullopt for an edge of size 0 or without samples in the window.
std::optional<EdgeResponse> edgeResponse(const Series& t, const Series& q,
                                         const control::ReferenceEdge& edge, double window_end,
                                         double band = 0.02);

// Tracking along a motion: max |e| and the RMS of e, sqrt(int e^2 dt / (t_b - t_a)) (trapezoid),
// over the samples t_a .. t_b within [from, to]; nullopt with fewer than two distinct instants.
struct TrackingError {
  double max_abs = 0.0;
  double rms = 0.0;
};
std::optional<TrackingError> trackingError(const Series& t, const Series& e, double from,
                                           double to);

// The worst over several edges (in time order): each edge's window ends at the next edge, the
// last one at end_time (inclusive). overshoot_edge / settling_edge index the edges that gave the
// worst overshoot and the worst settling time (an edge that does not settle is the worst).
struct WorstEdgeResponse {
  EdgeResponse worst;
  std::size_t overshoot_edge = 0;
  std::size_t settling_edge = 0;
};
// nullopt when no edge has a response (see edgeResponse).
std::optional<WorstEdgeResponse> worstEdgeResponse(const Series& t, const Series& q,
                                                   const std::vector<control::ReferenceEdge>& edges,
                                                   double end_time, double band = 0.02);

// max |e| over the last `fraction` of the time from `since` (e.g. the last reference change) to
// the end: the samples with t >= t_N - fraction (t_N - since); nullopt for an empty series.
std::optional<double> tailError(const Series& t, const Series& e, double since,
                                double fraction = 0.1);

// max |x| (0 for an empty series) and the last value (nullopt for an empty series).
double peakAbs(const Series& x);
std::optional<double> finalValue(const Series& x);

// Control effort int tau^T tau dt (trapezoid), one series per active joint.
double controlEffort(const Series& t, const std::vector<Series>& tau);

// Chattering index: the total variation sum |x_{i+1} - x_i|, leaving out every increment whose
// interval [t_i, t_{i+1}] contains one of jump_times (the reference jumps).
double totalVariation(const Series& t, const Series& x, const std::vector<double>& jump_times = {});

// max |x| over t >= t0; nullopt when no sample is at or after t0.
std::optional<double> peakAbsAfter(const Series& t, const Series& x, double t0);

// Time from t0 until |e| < threshold for good (crossing interpolated linearly; 0 if |e| is below
// the threshold at every sample from t0 on); nullopt if the last sample is not below it or no
// sample is at or after t0.
std::optional<double> recoveryTime(const Series& t, const Series& e, double t0, double threshold);

// Time during which a margin g is positive, g given at each sample and linear between them: an
// interval whose ends have g of both signs counts from where its line crosses 0, so that the
// time converges with the samples (as h^2), not with where they fall (as h). g = 0 does not hold.
using SampleMargin = std::function<double(std::size_t)>;
double durationWherePositive(const Series& t, const SampleMargin& g);
// The share of durationWherePositive(outer) during which inner is positive as well (both linear
// between samples), in [0, 1]; nullopt when outer is never positive.
std::optional<double> shareOfDurationWherePositive(const Series& t, const SampleMargin& outer,
                                                   const SampleMargin& inner);

}  // namespace spacearm::sim
