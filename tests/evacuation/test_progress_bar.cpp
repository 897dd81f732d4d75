// Progress into a log (not a terminal): plain lines, at most one per interval, and an ETA
// that counts only the work of this process (a resumed run starts part-way).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "evacuation/progress_bar.hpp"

namespace tpms::evacuation {
namespace {

struct Log {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file{std::tmpfile(), &std::fclose};
  std::string text() const {
    std::fflush(file.get());
    std::rewind(file.get());
    std::string s;
    for (int c; (c = std::fgetc(file.get())) != EOF;) s.push_back(static_cast<char>(c));
    return s;
  }
};

TEST(ProgressBar, WritesPlainLinesIntoALog) {
  Log log;
  ASSERT_NE(log.file, nullptr);
  {
    ProgressBar bar("evacuate", 0.0, log.file.get(), std::chrono::milliseconds(0));
    bar.update(0.25, "step 25/100");
    bar.update(0.5, "step 50/100");
  }
  const std::string s = log.text();
  EXPECT_EQ(s.find('\r'), std::string::npos);
  EXPECT_EQ(s.find('\033'), std::string::npos);
  EXPECT_EQ(s.rfind("evacuate  25.0% step 25/100 ETA ", 0), 0u) << s;
  const auto second = s.find("\nevacuate  50.0% step 50/100 ETA ");
  ASSERT_NE(second, std::string::npos) << s;
  EXPECT_EQ(s.find('\n', second + 1), s.size() - 1) << s;  // two lines, each ended
}

TEST(ProgressBar, WritesNothingBeforeTheInterval) {
  Log log;
  ASSERT_NE(log.file, nullptr);
  {
    ProgressBar bar("pack", 0.0, log.file.get(), std::chrono::minutes(1));
    for (int k = 1; k <= 100; ++k) bar.update(0.01 * k, "relaxing");
  }
  EXPECT_EQ(log.text(), "");
}

TEST(ProgressBar, EtaIsUnknownUntilThisProcessHasDoneWork) {
  Log log;
  ASSERT_NE(log.file, nullptr);
  {
    ProgressBar bar("evacuate", 0.6, log.file.get(), std::chrono::milliseconds(0));
    bar.update(0.6, "resumed");  // nothing done here yet: no rate to extrapolate
  }
  EXPECT_EQ(log.text(), "evacuate  60.0% resumed ETA ?\n");
}

}  // namespace
}  // namespace tpms::evacuation
