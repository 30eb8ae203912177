// The --checkpoint-every option of run, series and resume, and run_one (run_command.cpp),
// which resume shares.
#pragma once
#include <string>

#include "app/cli/run_session.hpp"

namespace CLI {
class App;
}

namespace triax {

void add_checkpoint_option(CLI::App& cmd, std::string& value);
// The policy for the option's text (empty: the default); throws CLI::RuntimeError(2)
// after printing the problem.
CheckpointPolicy checkpoint_policy_or_exit(const std::string& value);
// Runs one session, prints its summary; returns the exit code (0, 2, 3, 1).
int run_one(const TriaxConfig& cfg, const SessionOptions& so);
// For `series --resume`: true (with r filled) if so.out_dir holds a finished run of cfg;
// otherwise sets so.resume_from when it holds a checkpoint and returns false.
bool series_resume_point(const TriaxConfig& cfg, SessionOptions& so, SessionResult& r);

}  // namespace triax
