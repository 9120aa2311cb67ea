// The scripts `ctl farm` hands to a scheduler (docs/farm.md): a Slurm job array, one task a
// chunk of consecutive frames, each task running `ctl render TABLE --frames CHUNK
// --skip-existing` into the shared output folder; the dependent job that runs `ctl farm
// report`; and the GNU parallel command line for a few workstations without a scheduler.
// Plain text from plain data, so the generated scripts are golden-tested.
#pragma once

#include <string>
#include <vector>

namespace ctl::runtime {

// The frames in chunks of `size` consecutive entries of the list (the last may be shorter).
std::vector<std::vector<int>> chunkFrames(const std::vector<int>& frames, int size);

// The shortest frame list (render_job.h parseFrames) for ascending frames: runs of
// consecutive frames as FIRST-LAST, others alone: {1,2,3,4,7,9,10} is "1-4,7,9-10".
std::string frameListText(const std::vector<int>& frames);

// A word for bash: as it is when it is safe, else in single quotes.
std::string shellQuote(const std::string& word);

struct FarmJob {
  std::string name;            // the job's name in the queue
  std::string ctl;             // the ctl binary, as every node sees it
  std::string table;           // the table every task renders
  std::string pattern;         // the output pattern (an absolute path on the shared folder)
  std::string farmDir;         // DIR/.ctl: logs/ and reports/ under it
  std::string renderer;        // "ray" or "wire"
  int width = 0, samples = 0;  // 0: the table's
  std::vector<std::vector<int>> chunks;  // one a task
  // sbatch options; empty or 0: Slurm's default.
  std::string partition, time, mem;
  int cpusPerTask = 0, maxRunning = 0;
};

// The job array's script: #SBATCH lines (the array 0..K-1, %M at most M at once; each
// task's log at DIR/.ctl/logs/JOB_TASK.log), the chunks, and the render, its threads from
// SLURM_CPUS_PER_TASK, its JSON report at DIR/.ctl/reports/JOB_TASK.json. The task's exit
// status is ctl's, so a failed frame fails the task in Slurm's records.
std::string slurmArrayScript(const FarmJob& job);

// The dependent job's script (submitted with --dependency=afterany:ARRAY): `ctl farm report DIR`.
std::string slurmReportScript(const FarmJob& job, const std::string& outputDir);

// `parallel … ::: CHUNK…`: the same renders through GNU parallel, on `hosts` (its
// --sshlogin list; empty: this machine), `jobs` at once on each; `input` is rendered as given.
std::string parallelCommand(const FarmJob& job, const std::string& input,
                            const std::vector<std::string>& hosts, int jobs);

}  // namespace ctl::runtime
