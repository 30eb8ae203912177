// The calibration's log lines: to stderr as "calibrate: ..." (or "reach: ...") unless quiet, and to
// the observer's on_message (the studio shows them) whether quiet or not.
#pragma once
#include "app/studies/calibration/events.hpp"

namespace triax::studies::calibration {

class Log {
 public:
  // `prefix`: the command the lines are of ("calibrate", "reach").
  Log(bool quiet, const CalibrationEvents* events, const char* prefix = "calibrate")
      : quiet_(quiet), events_(events), prefix_(prefix) {}
  void operator()(const char* fmt, ...) const __attribute__((format(printf, 2, 3)));

 private:
  bool quiet_;
  const CalibrationEvents* events_;
  const char* prefix_;
};

}  // namespace triax::studies::calibration
