#include "app/studies/calibration/log.hpp"

#include <cstdarg>
#include <cstdio>

namespace triax::studies::calibration {

void Log::operator()(const char* fmt, ...) const {
  const bool observed = events_ && events_->on_message;
  if (quiet_ && !observed) return;
  char line[1024];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(line, sizeof line, fmt, ap);
  va_end(ap);
  if (observed) events_->on_message(line);
  if (!quiet_) std::fprintf(stderr, "%s: %s\n", prefix_, line);
}

}  // namespace triax::studies::calibration
