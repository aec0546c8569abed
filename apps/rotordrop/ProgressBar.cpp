#include "ProgressBar.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace rotordrop::app {
namespace {
// Only runs longer than this get a bar: a bar that flashes for a moment is noise.
constexpr double kShowAfter_s = 1.0;
// Redrawing more often than this costs terminal time and shows nothing new.
constexpr double kRedrawInterval_s = 0.1;
constexpr int kBarWidth = 30;

double steadySeconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}
}  // namespace

ProgressBar::ProgressBar(std::string label)
    : ProgressBar(std::move(label), std::cerr, ::isatty(STDERR_FILENO) == 1, steadySeconds) {}

ProgressBar::ProgressBar(std::string label, std::ostream& out, bool is_terminal, Clock clock)
    : label_(std::move(label)),
      out_(out),
      enabled_(is_terminal && !label_.empty()),
      clock_(std::move(clock)),
      start_s_(clock_()) {}

ProgressBar::~ProgressBar() { finish(); }

ProgressCallback ProgressBar::callback() {
  return [this](double time_s, double end_time_s) { update(time_s, end_time_s); };
}

void ProgressBar::update(double time_s, double end_time_s) {
  if (!enabled_ || finished_) return;
  const double now = clock_();
  const double elapsed = now - start_s_;
  if (elapsed < kShowAfter_s) return;
  if (last_draw_s_ >= 0 && now - last_draw_s_ < kRedrawInterval_s) return;
  last_draw_s_ = now;
  const double fraction = end_time_s > 0 ? std::clamp(time_s / end_time_s, 0.0, 1.0) : 0.0;
  draw(fraction, time_s, end_time_s, elapsed);
}

void ProgressBar::draw(double fraction, double time_s, double end_time_s, double elapsed_s) {
  const int filled = static_cast<int>(std::lround(fraction * kBarWidth));
  char numbers[128];
  // Remaining time extrapolates the average rate so far: crude, but the
  // simulated time per wall second is roughly steady within one run.
  if (fraction > 0 && fraction < 1)
    std::snprintf(numbers, sizeof numbers, " %3.0f%%  t = %.4g of %.4g s, %.0f s, ~%.0f s left",
                  fraction * 100, time_s, end_time_s, elapsed_s,
                  elapsed_s * (1 - fraction) / fraction);
  else
    std::snprintf(numbers, sizeof numbers, " %3.0f%%  t = %.4g of %.4g s, %.0f s", fraction * 100,
                  time_s, end_time_s, elapsed_s);
  out_ << '\r' << label_ << " [" << std::string(filled, '#')
       << std::string(kBarWidth - filled, '.') << ']' << numbers << "\033[K" << std::flush;
  drawn_ = true;
}

void ProgressBar::finish() {
  if (finished_) return;
  finished_ = true;
  if (drawn_) out_ << "\r\033[K" << std::flush;  // leave the line clean for the summary
}

}  // namespace rotordrop::app
