// The calibration's log lines: to stderr as "calibrate: ..." unless quiet, and to the
// observer's on_message (the studio shows them) whether quiet or not.
#pragma once
#include "app/studies/calibration/events.hpp"

namespace triax::studies::calibration {

class Log {
 public:
  Log(bool quiet, const CalibrationEvents* events) : quiet_(quiet), events_(events) {}
  void operator()(const char* fmt, ...) const __attribute__((format(printf, 2, 3)));

 private:
  bool quiet_;
  const CalibrationEvents* events_;
};

}  // namespace triax::studies::calibration
