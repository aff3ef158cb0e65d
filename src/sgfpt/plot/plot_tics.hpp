/// @file
/// Explicit, labelled tick lists for log axes, so that an axis spanning less than a decade still
/// has several labelled ticks (gnuplot's own log tics label decades only).
#pragma once

#include <string>

namespace sgfpt::plot {

/// "('label' value, ...)" for a log axis over [lo, hi] (0 < lo <= hi): 1, 2, 5 or more values per
/// decade, as many as make at least four ticks in range (one per decade, or per second decade,
/// when that already makes four). Labels are plain numbers when every tick is in [0.001, 10000),
/// else m×10^{k} in gnuplot's enhanced text.
std::string log_tics(double lo, double hi);

}  // namespace sgfpt::plot
