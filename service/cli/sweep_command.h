// `indicial sweep`: mistuning statistics in this process, or split into tasks for a batch system.
//
//   indicial sweep [--input FILE] [--db PATH] [--out FILE]
//       every sample here; the statistics document on stdout (or written to FILE)
//   indicial sweep plan [--input FILE] --tasks N --out DIR
//       checks the request and writes DIR/plan.json (the request and each task's samples)
//   indicial sweep run --plan DIR [--task I] [--db PATH]
//       runs task I (else $JOB_COMPLETION_INDEX, else $SLURM_ARRAY_TASK_ID) and writes
//       DIR/task-I.json atomically (a temporary file renamed); a re-run overwrites it identically
//   indicial sweep merge --plan DIR [--out FILE]
//       the statistics of every task's output, the same bytes as the in-process sweep's
//
// Exit codes: 0 success; 2 bad usage or a bad request (the fields named on stderr); 3 merge
// refused because tasks have no output (named on stderr); 1 any other failure (unreadable or
// inconsistent files, a failed computation).
#pragma once

#include <string>
#include <vector>

namespace indicial::service {

// The arguments after "sweep".
int run_sweep_command(const std::vector<std::string>& args);

}  // namespace indicial::service
