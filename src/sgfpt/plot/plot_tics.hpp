/// @file
/// Explicit, labelled tick lists for log axes, so that an axis spanning less than a decade still
/// has several labelled ticks (gnuplot's own log tics label decades only).
#pragma once

#include <string>

namespace sgfpt::plot {

/// "('label' value, ...)" for a log axis over [lo, hi] (0 < lo <= hi): the sparsest of 1; 1, 3;
/// 1, 2, 5; 1, 2, 3, 5, 7 or 1…9 per decade that makes at least three ticks in range (one per
/// decade, or per second decade over more than eight decades). Labels are plain numbers when every tick is in [0.001, 10000),
/// else m×10^{k} in gnuplot's enhanced text.
std::string log_tics(double lo, double hi);

}  // namespace sgfpt::plot
