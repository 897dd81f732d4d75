#pragma once
// Progress of long work on a terminal: one line redrawn in place (bar, what the caller
// reports, ETA). Silent when stderr is not a terminal, so logs and pipes stay clean.
#include <chrono>
#include <string>

namespace tpms::evacuation {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();  // ends the line if one was drawn
  // fraction in [0, 1]; text is shown after the bar. Redraws at most a few times a second.
  void update(double fraction, const std::string& text, bool force = false);
  void finish();

 private:
  std::string label_;
  bool active_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace tpms::evacuation
