#pragma once
// Progress of long work. On a terminal: one line redrawn in place (bar, what the caller
// reports, ETA). Into a log or a pipe: a plain line now and then (once a minute by default),
// like LIGGGHTS' thermo output, so a run under nohup shows where it is without filling the
// log.
#include <chrono>
#include <cstdio>
#include <string>

namespace tpms::evacuation {

// A stage of long set-up work (meshing the shell, building the SDF grid), one line on stderr.
void print_stage(const std::string& stage);

class ProgressBar {
 public:
  // start_fraction: the part already done before this process began (a resumed run), so the
  // ETA counts only the work done here. log_every: the least time between two plain lines.
  explicit ProgressBar(std::string label, double start_fraction = 0.0, std::FILE* out = stderr,
                       std::chrono::milliseconds log_every = std::chrono::minutes(1));
  ~ProgressBar();  // ends the line if one was drawn
  // fraction in [0, 1]; text is shown after the bar. Redraws at most a few times a second on a
  // terminal, writes at most one line per log_every otherwise.
  void update(double fraction, const std::string& text);
  void finish();

 private:
  std::string label_;
  double start_fraction_;
  std::FILE* out_;
  bool terminal_;
  std::chrono::milliseconds interval_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace tpms::evacuation
