#include "evacuation/progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace tpms::evacuation {

void print_stage(const std::string& stage) { std::fprintf(stderr, "tpms_dem: %s\n", stage.c_str()); }

namespace {

// "1h02m", "3m07s", "12s"
std::string format_duration(double s) {
  char buf[32];
  const long t = std::lround(std::max(0.0, s));
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, t / 60 % 60);
  else if (t >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

}  // namespace

ProgressBar::ProgressBar(std::string label, double start_fraction, std::FILE* out, std::chrono::milliseconds log_every)
    : label_(std::move(label)), start_fraction_(std::clamp(start_fraction, 0.0, 1.0)), out_(out),
      terminal_(::isatty(::fileno(out)) != 0), interval_(terminal_ ? std::chrono::milliseconds(250) : log_every),
      start_(std::chrono::steady_clock::now()), last_(terminal_ ? start_ - interval_ : start_) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(double fraction, const std::string& text) {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < interval_) return;
  last_ = now;
  fraction = std::clamp(fraction, 0.0, 1.0);
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double done_here = fraction - start_fraction_;
  const std::string eta = done_here > 0.0 ? format_duration(elapsed * (1.0 - fraction) / done_here) : std::string("?");
  if (!terminal_) {
    std::fprintf(out_, "%s %5.1f%% %s ETA %s\n", label_.c_str(), 100.0 * fraction, text.c_str(), eta.c_str());
    std::fflush(out_);
    return;
  }
  constexpr int kWidth = 24;
  const int filled = static_cast<int>(fraction * kWidth);
  std::string bar(filled, '#');
  bar.resize(kWidth, '.');
  std::fprintf(out_, "\r%s [%s] %5.1f%% %s ETA %s\033[K", label_.c_str(), bar.c_str(), 100.0 * fraction, text.c_str(),
               eta.c_str());
  std::fflush(out_);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (drawn_) std::fprintf(out_, "\n");
  drawn_ = false;
}

}  // namespace tpms::evacuation
