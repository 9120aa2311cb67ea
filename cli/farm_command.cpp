// ctl farm submit|status|resubmit|report|script: rendering on a Slurm cluster (docs/farm.md).
// `submit` compiles once, writes the table and a job-array script beside the output (under
// DIR/.ctl/) and hands them to sbatch, with a dependent job running `ctl farm report`;
// `status` reads the manifest and the queue; `resubmit` submits only the frames missing or
// stale (the content hashes --skip-existing uses); `report` collects the tasks' JSON
// reports; `script` prints the job script, or (--parallel) the GNU parallel command line.
// No scheduler of our own (SPEC §11, scale-out): Slurm runs the tasks, each an ordinary
// `ctl render`.
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>

#include "base/file_read.h"
#include "cli/command.h"
#include "runtime/image/image_io.h"
#include "runtime/output/farm_script.h"
#include "runtime/output/output_place.h"
#include "runtime/output/render_job.h"
#include "runtime/output/video.h"
#include "table/frame_list.h"

namespace ctl::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The scheduler refused, or is not installed (README: exit codes).
constexpr int kSchedulerError = 5;

struct FarmArgs {
  // submit, script
  std::string file, output, frames, renderer, partition, time, mem, ctl;
  int chunk = 10, width = 0, samples = 0, cpus = 0, maxRunning = 0;
  bool dryRun = false, allowOutside = false;
  // script
  bool parallel = false;
  std::vector<std::string> hosts;
  int jobs = 1;
  // status, resubmit, report
  std::string dir;
};

std::string farmDir(const fs::path& dir) {
  return (dir / ".ctl").string();
}
fs::path recordPath(const fs::path& dir) {
  return dir / ".ctl" / "farm.json";
}

// A command's output and exit status (stdout and stderr together).
struct Ran {
  int status = -1;
  std::string out;
};

Ran runCommand(const std::string& cmd) {
  Ran r;
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int rc = ::pclose(p);
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return r;
}

// `program args`, the program found on PATH by runtime::findProgram (absolute entries only:
// the shell would take an empty entry for the current folder); 127 when it is not there.
Ran runProgram(const std::string& program, const std::string& args) {
  const std::optional<std::string> path = runtime::findProgram(program);
  if (!path) return Ran{127, program + ": not found on PATH\n"};
  return runCommand(runtime::shellQuote(*path) + " " + args);
}

// `sbatch --parsable …` prints "ID" or "ID;CLUSTER" as its last line.
std::optional<std::string> sbatch(const std::string& args, const std::string& script,
                                  const Common& common) {
  const Ran r =
      runProgram("sbatch", fmt::format("--parsable {} {}", args, runtime::shellQuote(script)));
  std::string last;
  size_t end = r.out.find_last_not_of("\n ");
  if (end != std::string::npos) {
    size_t start = r.out.find_last_of('\n', end);
    last = r.out.substr(start == std::string::npos ? 0 : start + 1,
                        end + 1 - (start == std::string::npos ? 0 : start + 1));
  }
  last = last.substr(0, last.find(';'));
  const bool id = !last.empty() && std::all_of(last.begin(), last.end(), ::isdigit);
  if (r.status != 0 || !id) {
    report(common, "error") << fmt::format(
        "sbatch {} failed{}:\n{}", script,
        r.status == 127 ? " (is Slurm installed? sbatch is not on the PATH)" : "", r.out);
    return std::nullopt;
  }
  return last;
}

std::string selfPath() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("ctl") : p.string();
}

// What one submission renders: the table through its text (what the tasks read), the
// frames, where, and how.
struct Plan {
  table::Table table;
  std::string tableText;
  std::vector<int> frames;
  std::string pattern;  // absolute
  fs::path dir;         // the pattern's folder
  runtime::Renderer renderer = runtime::Renderer::ray;
  runtime::RenderSettings settings;
};

// Loads FILE and settles the frames, the pattern and the renderer as `ctl render` would;
// nullopt with the exit code in `status`.
std::optional<Plan> makePlan(const std::string& file, const std::string& framesSpec,
                             const std::string& output, const std::string& rendererWord, int width,
                             int samples, bool allowOutside, const Common& common, int& status) {
  auto loaded = loadTable(file, common, status);
  if (!loaded) return std::nullopt;
  Plan p;
  p.tableText = table::write(*loaded);
  table::ReadError err;
  auto t = table::read(p.tableText, err);
  if (!t) {
    report(common, "internal error")
        << fmt::format("the table does not read back ({}: {})\n", err.line, err.message);
    status = kScriptError;
    return std::nullopt;
  }
  p.table = std::move(*t);
  const std::string word = rendererWord.empty() ? p.table.models.render.renderer : rendererWord;
  const auto renderer = runtime::rendererNamed(word);
  if (!renderer) {
    report(common, "error") << fmt::format("unknown renderer '{}' (ray or wire)\n", word);
    status = kScriptError;
    return std::nullopt;
  }
  p.renderer = *renderer;
  if (framesSpec.empty()) {
    for (int f = p.table.firstFrame; f <= p.table.lastFrame; ++f) p.frames.push_back(f);
  } else {
    std::string error;
    auto parsed = table::parseFrameList(framesSpec, error);
    if (!parsed) {
      status = usage(common, "--frames: " + error);
      return std::nullopt;
    }
    for (int f : *parsed)
      if (f < p.table.firstFrame || f > p.table.lastFrame) {
        status =
            usage(common, fmt::format("--frames: frame {} is outside the scene (frames {}..{})", f,
                                      p.table.firstFrame, p.table.lastFrame));
        return std::nullopt;
      }
    p.frames = std::move(*parsed);
  }
  std::string pattern = output;
  if (pattern.empty()) {
    // The script's own pattern: relative to the script, and inside its folder (issue 17).
    std::string error;
    auto own =
        runtime::scriptOutputPattern(file, p.table.models.render.output, allowOutside, error);
    if (!own) {
      report(common, "error") << fmt::format("{}: {}\n", file, error);
      status = kScriptError;
      return std::nullopt;
    }
    pattern = std::move(*own);
  }
  p.pattern = fs::absolute(pattern).lexically_normal().string();
  p.dir = fs::path(p.pattern).parent_path();
  if (!runtime::isImageFormat(p.pattern)) {
    status =
        usage(common, fmt::format("output '{}': the extension names the format: .png, .exr, .tif, "
                                  ".tiff, .jpg or .jpeg",
                                  pattern));
    return std::nullopt;
  }
  if (fs::path(p.pattern).filename().string().find('#') == std::string::npos &&
      p.frames.size() > 1) {
    status = usage(common, fmt::format("output '{}' has no #### for the frame number", pattern));
    return std::nullopt;
  }
  // sbatch reads #SBATCH lines by words: a folder with spaces would be cut.
  if (p.dir.string().find_first_of(" \t\n#") != std::string::npos) {
    status =
        usage(common, fmt::format("output folder '{}': a farm's folder may not hold spaces or '#' "
                                  "(sbatch reads its #SBATCH lines by words)",
                                  p.dir.string()));
    return std::nullopt;
  }
  p.settings = runtime::renderSettingsFor(p.table, width, samples);
  return p;
}

runtime::FarmJob farmJob(const Plan& p, const json& options, const std::string& table,
                         std::vector<std::vector<int>> chunks) {
  runtime::FarmJob j;
  std::string name = p.table.title.empty() ? fs::path(p.pattern).stem().string() : p.table.title;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '-';
  j.name = "ctl-" + name;
  j.ctl = options.value("ctl", selfPath());
  j.table = table;
  j.pattern = p.pattern;
  j.farmDir = farmDir(p.dir);
  j.renderer = runtime::rendererName(p.renderer);
  j.width = options.value("width", 0);
  j.samples = options.value("samples", 0);
  j.chunks = std::move(chunks);
  j.partition = options.value("partition", "");
  j.time = options.value("time", "");
  j.mem = options.value("mem", "");
  j.cpusPerTask = options.value("cpus_per_task", 0);
  j.maxRunning = options.value("max_running", 0);
  return j;
}

std::optional<json> readRecord(const fs::path& dir, const Common& common) {
  std::string error;
  const std::optional<std::string> read = base::readFile(recordPath(dir), error);
  const std::string text = read.value_or("");
  if (!read) {
    report(common, "error") << fmt::format(
        "no farm render in '{}' (no {}; start one with `ctl farm submit`)\n", dir.string(),
        recordPath(dir).string());
    return std::nullopt;
  }
  try {
    json j = json::parse(text);
    if (j.value("ctl_farm", 0) == 1 && j.contains("submissions")) return j;
  } catch (const json::exception&) {
  }
  report(common, "error") << fmt::format("'{}' is not a farm record of this ctl\n",
                                         recordPath(dir).string());
  return std::nullopt;
}

// Writes the submission's files, submits the array and the report job, records both; the
// exit code. With `dryRun`, prints the script and writes nothing.
int submitChunks(const Plan& p, json record, std::vector<std::vector<int>> chunks, bool dryRun,
                 const char* verb, const Common& common) {
  const int n = int(record["submissions"].size()) + 1;
  const fs::path sub = fs::path(farmDir(p.dir)) / "farm" / std::to_string(n);
  const fs::path table = sub / "scene.table";
  const runtime::FarmJob job = farmJob(p, record["options"], table.string(), chunks);
  const std::string script = runtime::slurmArrayScript(job);
  if (dryRun) {
    std::cout << script;
    return kOk;
  }
  std::error_code ec;
  for (const char* d : {"logs", "reports"})
    fs::create_directories(fs::path(farmDir(p.dir)) / d, ec);
  const fs::path arrayScript = sub / "job.sbatch", reportScript = sub / "report.sbatch";
  for (const auto& [path, text] :
       {std::pair{table, p.tableText}, std::pair{arrayScript, script},
        std::pair{reportScript, runtime::slurmReportScript(job, p.dir.string())}})
    if (writeOutput(common, path.string(), text) != kOk) return kWriteError;
  const auto arrayId = sbatch("", arrayScript.string(), common);
  if (!arrayId) return kSchedulerError;
  const auto reportId = sbatch("--dependency=afterany:" + *arrayId, reportScript.string(), common);
  json chunkList = json::array();
  for (const auto& c : chunks) chunkList.push_back(runtime::frameListText(c));
  record["submissions"].push_back({{"number", n},
                                   {"table", table.string()},
                                   {"array_job", *arrayId},
                                   {"report_job", reportId.value_or("")},
                                   {"chunks", chunkList}});
  if (writeOutput(common, recordPath(p.dir).string(), record.dump(2) + "\n") != kOk) {
    report(common, "note") << fmt::format("job {} is submitted all the same\n", *arrayId);
    return kWriteError;
  }
  size_t frames = 0;
  for (const auto& c : chunks) frames += c.size();
  std::cout << fmt::format("ctl farm {}: job {}: {} frame{} in {} task{}, into {}\n", verb,
                           *arrayId, frames, frames == 1 ? "" : "s", chunks.size(),
                           chunks.size() == 1 ? "" : "s", p.dir.string());
  std::cout << fmt::format("  then job {} reports; follow it with: ctl farm status {}\n",
                           reportId.value_or("(not submitted)"), p.dir.string());
  return reportId ? kOk : kSchedulerError;
}

int submit(const FarmArgs& a, const Common& common) {
  int status = kOk;
  auto plan = makePlan(a.file, a.frames, a.output, a.renderer, a.width, a.samples, a.allowOutside,
                       common, status);
  if (!plan) return status;
  std::vector<std::string> includes;
  for (const auto& i : common.includes) includes.push_back(fs::absolute(i).string());
  json options = {{"ctl", a.ctl.empty() ? selfPath() : fs::absolute(a.ctl).string()},
                  {"chunk", a.chunk},
                  {"width", a.width},
                  {"samples", a.samples},
                  {"renderer", runtime::rendererName(plan->renderer)},
                  {"partition", a.partition},
                  {"time", a.time},
                  {"mem", a.mem},
                  {"cpus_per_task", a.cpus},
                  {"max_running", a.maxRunning}};
  json record = {{"ctl_farm", 1},
                 {"input", fs::absolute(a.file).lexically_normal().string()},
                 {"includes", includes},
                 {"pattern", plan->pattern},
                 {"frames", runtime::frameListText(plan->frames)},
                 {"options", options},
                 {"submissions", json::array()}};
  // A new submit starts the folder's record again; submissions number on from the last.
  if (auto old = fs::exists(recordPath(plan->dir)) ? readRecord(plan->dir, common) : std::nullopt)
    for (size_t k = 0; k < (*old)["submissions"].size(); ++k)
      record["submissions"].push_back({{"number", int(k) + 1}, {"superseded", true}});
  return submitChunks(*plan, record, runtime::chunkFrames(plan->frames, a.chunk), a.dryRun,
                      "submit", common);
}

// ---------------------------------------------------------------- status

enum class State { done, running, queued, failed, missing };

struct FrameStatus {
  State state = State::missing;
  bool fileExists = false;
  std::string task;  // JOB_TASK of the task that last had it
  std::string why;   // a failed task's error
};

struct Survey {
  Plan plan;
  json record;
  std::map<int, FrameStatus> frames;
  std::map<std::string, std::string> queue;  // JOB_TASK → Slurm state
  bool queueRead = false;
};

// JOB_TASK → state for the array jobs still in the queue (`squeue -r`: one line a task).
std::map<std::string, std::string> readQueue(const std::vector<std::string>& ids, bool& ok) {
  std::map<std::string, std::string> q;
  ok = false;
  for (const auto& id : ids) {  // one at a time: squeue fails on an id it has forgotten
    const Ran r = runProgram("squeue", fmt::format("-h -r -o '%i %T' -j {}", id));
    if (r.status == 127) return q;
    ok = ok || r.status == 0;
    if (r.status != 0) continue;
    std::istringstream in(r.out);
    std::string task, state;
    while (in >> task >> state) q[task] = state;
  }
  return q;
}

// A task squeue lists is queued or running; one in an end state (squeue may list those
// for a while) goes by its report.
std::optional<State> queueState(const std::string& slurm) {
  for (const char* s : {"PENDING", "REQUEUED", "REQUEUE_FED", "REQUEUE_HOLD", "RESV_DEL_HOLD"})
    if (slurm == s) return State::queued;
  for (const char* s : {"RUNNING", "CONFIGURING", "COMPLETING", "SUSPENDED", "STAGE_OUT",
                        "SIGNALING", "RESIZING", "STOPPED"})
    if (slurm == s) return State::running;
  return std::nullopt;
}

std::optional<json> readJson(const fs::path& path) {
  std::string error;
  const std::optional<std::string> text = base::readFile(path, error);
  if (!text) return std::nullopt;
  try {
    return json::parse(*text);
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

// The frames' states: done by the manifest and the content hashes of `plan`'s table; the
// others by the task that last had them: in the queue, failed (its report says so, or it
// ended without one), or missing.
Survey survey(Plan plan, json record) {
  Survey s{std::move(plan), std::move(record), {}, {}, false};
  const Plan& p = s.plan;
  const runtime::Manifest manifest = runtime::readManifest(p.dir);
  std::map<int, std::string> owner;  // frame → JOB_TASK, the latest submission's
  std::vector<std::string> ids;
  for (const auto& sub : s.record["submissions"]) {
    if (!sub.contains("array_job")) continue;
    const std::string id = sub["array_job"];
    ids.push_back(id);
    const auto& chunks = sub["chunks"];
    for (size_t k = 0; k < chunks.size(); ++k) {
      std::string error;
      for (int f :
           table::parseFrameList(chunks[k].get<std::string>(), error).value_or(std::vector<int>{}))
        owner[f] = fmt::format("{}_{}", id, k);
    }
  }
  s.queue = readQueue(ids, s.queueRead);
  const fs::path logs = fs::path(farmDir(p.dir)) / "logs",
                 reports = fs::path(farmDir(p.dir)) / "reports";
  for (int f : p.frames) {
    FrameStatus fsx;
    const fs::path path = runtime::framePath(p.pattern, f);
    fsx.fileExists = fs::exists(path);
    const std::string hash = runtime::frameHash(p.table, f, p.settings, p.renderer);
    auto o = owner.find(f);
    if (o != owner.end()) fsx.task = o->second;
    if (runtime::frameUpToDate(manifest, path, f, hash)) {
      fsx.state = State::done;
    } else if (o != owner.end()) {
      auto q = s.queue.find(o->second);
      const std::optional<State> queued = q == s.queue.end() ? std::nullopt : queueState(q->second);
      if (queued) {
        fsx.state = *queued;
      } else if (auto rep = readJson(reports / (o->second + ".json"))) {
        if (rep->value("failed", 0) > 0) {
          fsx.state = State::failed;
          fsx.why = (*rep)["failures"][0].value("error", "");
        }
      } else if (fs::exists(logs / (o->second + ".log"))) {
        fsx.state = State::failed;
        fsx.why =
            "the task ended without a report (killed, out of time or memory, or its node "
            "failed)";
      }
    }
    s.frames[f] = fsx;
  }
  return s;
}

// What status, resubmit and report start from: the folder's record, the plan of its
// input and the frames' states. The input is the submitted table (what was rendered),
// or with `current` the input the record names, as it is now (an edited script's
// changed frames are stale). Reports a missing or unreadable record or input;
// nullopt with the exit code in `status`.
std::optional<Survey> surveyFolder(const fs::path& dir, bool current, const Common& commonIn,
                                   int& status) {
  auto record = readRecord(dir, commonIn);
  if (!record) {
    status = kReadError;
    return std::nullopt;
  }
  Common common = commonIn;
  std::string input;
  if (current) {
    for (const auto& i : (*record)["includes"]) common.includes.push_back(i.get<std::string>());
    input = (*record)["input"].get<std::string>();
  } else {
    for (const auto& sub : (*record)["submissions"])
      if (sub.contains("table")) input = sub["table"];
    if (input.empty()) {
      report(common, "error") << "the farm record holds no submitted table\n";
      status = kReadError;
      return std::nullopt;
    }
  }
  const json& o = (*record)["options"];
  auto plan =
      makePlan(input, (*record)["frames"].get<std::string>(),
               (*record)["pattern"].get<std::string>(), o.value("renderer", ""),
               o.value("width", 0), o.value("samples", 0), /*allowOutside=*/false, common, status);
  if (!plan) return std::nullopt;
  return survey(std::move(*plan), std::move(*record));
}

// "frame 13" or "frames 13-16,20".
std::string framesWord(const std::vector<int>& frames) {
  return fmt::format("frame{} {}", frames.size() == 1 ? "" : "s", runtime::frameListText(frames));
}

const char* stateName(State s) {
  switch (s) {
    case State::done:
      return "done";
    case State::running:
      return "running";
    case State::queued:
      return "queued";
    case State::failed:
      return "failed";
    case State::missing:
      return "missing";
  }
  return "";
}

std::map<State, std::vector<int>> byState(const Survey& s) {
  std::map<State, std::vector<int>> out;
  for (const auto& [f, st] : s.frames) out[st.state].push_back(f);
  return out;
}

std::string countsLine(const Survey& s) {
  auto groups = byState(s);
  std::string out = fmt::format("{} frames:", s.frames.size());
  for (State st : {State::done, State::running, State::queued, State::failed, State::missing})
    out += fmt::format("{} {} {}", st == State::done ? "" : ",", groups[st].size(), stateName(st));
  return out;
}

int status(const FarmArgs& a, const Common& common) {
  const fs::path dir = fs::absolute(a.dir).lexically_normal();
  int rc = kOk;
  const auto surveyed = surveyFolder(dir, /*current=*/false, common, rc);
  if (!surveyed) return rc;
  const Survey& s = *surveyed;
  std::cout << fmt::format("ctl farm status {}: {}\n", dir.string(), countsLine(s));
  for (const auto& sub : s.record["submissions"])
    if (sub.contains("array_job"))
      std::cout << fmt::format("  submission {}: job {} ({} task{}), report job {}\n",
                               sub.value("number", 0), sub.value("array_job", ""),
                               sub["chunks"].size(), sub["chunks"].size() == 1 ? "" : "s",
                               sub.value("report_job", ""));
  if (!s.queueRead) std::cout << "  (the queue could not be read: squeue failed or is missing)\n";
  // Failed frames by task, with the log to read.
  std::map<std::string, std::vector<int>> failed;
  std::map<std::string, std::string> why;
  for (const auto& [f, st] : s.frames)
    if (st.state == State::failed) failed[st.task].push_back(f), why[st.task] = st.why;
  for (const auto& [task, frames] : failed)
    std::cout << fmt::format("  failed: {}, task {}: {}\n    log: {}\n", framesWord(frames), task,
                             why[task],
                             (fs::path(farmDir(dir)) / "logs" / (task + ".log")).string());
  const auto groups = byState(s);
  for (State st : {State::running, State::queued, State::missing})
    if (auto it = groups.find(st); it != groups.end() && !it->second.empty())
      std::cout << fmt::format("  {}: {}\n", stateName(st), framesWord(it->second));
  return kOk;
}

// ---------------------------------------------------------------- resubmit

int resubmit(const FarmArgs& a, const Common& common) {
  const fs::path dir = fs::absolute(a.dir).lexically_normal();
  // The input again, as it is now: an edited script's changed frames are stale.
  int rc = kOk;
  const auto surveyed = surveyFolder(dir, /*current=*/true, common, rc);
  if (!surveyed) return rc;
  const Survey& s = *surveyed;
  std::vector<int> todo;
  int missing = 0, stale = 0, busy = 0;
  for (const auto& [f, st] : s.frames) {
    if (st.state == State::done) continue;
    if (st.state == State::running || st.state == State::queued) {
      ++busy;
      continue;
    }
    todo.push_back(f);
    ++(st.fileExists ? stale : missing);
  }
  if (busy)
    std::cout << fmt::format(
        "ctl farm resubmit: {} frame{} still queued or running, left to "
        "their tasks\n",
        busy, busy == 1 ? "" : "s");
  if (todo.empty()) {
    std::cout << fmt::format("ctl farm resubmit: nothing to render: {}\n", countsLine(s));
    return kOk;
  }
  std::cout << fmt::format(
      "ctl farm resubmit: {} of {} frames to render again ({} missing, {} "
      "stale or failed): {}\n",
      todo.size(), s.frames.size(), missing, stale, runtime::frameListText(todo));
  return submitChunks(s.plan, s.record,
                      runtime::chunkFrames(todo, s.record["options"].value("chunk", 10)), a.dryRun,
                      "resubmit", common);
}

// ---------------------------------------------------------------- report

int collectReports(const FarmArgs& a, const Common& common) {
  const fs::path dir = fs::absolute(a.dir).lexically_normal();
  int rc = kOk;
  const auto surveyed = surveyFolder(dir, /*current=*/false, common, rc);
  if (!surveyed) return rc;
  const Survey& s = *surveyed;
  const json& last = s.record["submissions"].back();
  const std::string id = last.value("array_job", "");
  const size_t tasks = last.contains("chunks") ? last["chunks"].size() : 0;
  size_t reported = 0, failedTasks = 0;
  long rendered = 0, skipped = 0;
  double seconds = 0;
  std::uint64_t rays = 0;
  std::set<std::string> hosts;
  json failures = json::array();
  for (size_t k = 0; k < tasks; ++k) {
    const std::string task = fmt::format("{}_{}", id, k);
    auto rep = readJson(fs::path(farmDir(dir)) / "reports" / (task + ".json"));
    if (!rep) continue;
    ++reported;
    rendered += rep->value("rendered", 0L);
    skipped += rep->value("skipped", 0L);
    seconds += rep->value("render_seconds", 0.0);
    rays += rep->value("rays", std::uint64_t(0));
    hosts.insert(rep->value("host", ""));
    if (rep->value("failed", 0) > 0) {
      ++failedTasks;
      for (auto f : (*rep)["failures"]) {
        f["task"] = task;
        failures.push_back(f);
      }
    }
  }
  const auto groups = byState(s);
  auto count = [&](State st) {
    auto it = groups.find(st);
    return it == groups.end() ? size_t(0) : it->second.size();
  };
  json summary = {{"ctl_farm_report", 1},
                  {"folder", dir.string()},
                  {"frames", s.frames.size()},
                  {"done", count(State::done)},
                  {"running", count(State::running)},
                  {"queued", count(State::queued)},
                  {"failed", count(State::failed)},
                  {"missing", count(State::missing)},
                  {"submission", last.value("number", 0)},
                  {"array_job", id},
                  {"tasks", tasks},
                  {"tasks_reported", reported},
                  {"tasks_failed", failedTasks},
                  {"rendered", rendered},
                  {"skipped", skipped},
                  {"render_seconds", seconds},
                  {"rays", rays},
                  {"hosts", hosts},
                  {"failures", failures}};
  const fs::path out = fs::path(farmDir(dir)) / "report.json";
  if (writeOutput(common, out.string(), summary.dump(2) + "\n") != kOk) return kWriteError;
  std::cout << fmt::format(
      "ctl farm report {}: {} of {} frames done; submission {} (job {}): {} of {} tasks "
      "reported, {} failed; {} frames rendered, {} skipped, {:.1f} s rendering on {} host{}, "
      "{:.2f} Mrays\n  written: {}\n",
      dir.string(), count(State::done), s.frames.size(), last.value("number", 0), id, reported,
      tasks, failedTasks, rendered, skipped, seconds, hosts.size(), hosts.size() == 1 ? "" : "s",
      double(rays) / 1e6, out.string());
  return count(State::done) == s.frames.size() ? kOk : kScriptError;
}

// ---------------------------------------------------------------- script

int script(const FarmArgs& a, const Common& common) {
  int status = kOk;
  auto plan = makePlan(a.file, a.frames, a.output, a.renderer, a.width, a.samples, a.allowOutside,
                       common, status);
  if (!plan) return status;
  json options = {{"ctl", a.ctl.empty() ? selfPath() : fs::absolute(a.ctl).string()},
                  {"width", a.width},
                  {"samples", a.samples},
                  {"partition", a.partition},
                  {"time", a.time},
                  {"mem", a.mem},
                  {"cpus_per_task", a.cpus},
                  {"max_running", a.maxRunning}};
  auto chunks = runtime::chunkFrames(plan->frames, a.chunk);
  if (!a.parallel) {
    const fs::path table = fs::path(farmDir(plan->dir)) / "farm" / "N" / "scene.table";
    std::cout << runtime::slurmArrayScript(farmJob(*plan, options, table.string(), chunks));
    return kOk;
  }
  // parallel writes its job log there; the tasks' reports make their own folder.
  std::error_code ec;
  fs::create_directories(fs::path(farmDir(plan->dir)) / "logs", ec);
  std::cout << runtime::parallelCommand(farmJob(*plan, options, "", chunks),
                                        fs::absolute(a.file).lexically_normal().string(), a.hosts,
                                        a.jobs);
  return kOk;
}

// The options `submit` and `script` share.
void addJobOptions(CLI::App* sub, FarmArgs& a) {
  sub->add_option("FILE", a.file, "The script or animation table")->required();
  sub->add_option("-o,--output", a.output,
                  "Frame file pattern on the shared folder, #### = the frame number (default: "
                  "the script's render output)");
  sub->add_option("--frames", a.frames, "Frames to render: 1-420x2,500 (default: all)");
  sub->add_option("--chunk", a.chunk, "Consecutive frames a task (default 10)")
      ->check(CLI::Range(1, 1000000));
  sub->add_option("--width", a.width, "Image width in pixels (default: the scene's)")
      ->check(CLI::Range(1, 65536));
  sub->add_option("--samples", a.samples, "Samples per pixel (default: the script's)")
      ->check(CLI::Range(1, 1024));
  sub->add_option("--renderer", a.renderer, "ray or wire (default: the script's)")
      ->check(CLI::IsMember({"ray", "wire"}));
  sub->add_option("--partition", a.partition, "sbatch --partition");
  sub->add_option("--time", a.time, "sbatch --time, a task's limit: HH:MM:SS");
  sub->add_option("--mem", a.mem, "sbatch --mem, a task's memory: 4G");
  sub->add_option("--cpus-per-task", a.cpus, "sbatch --cpus-per-task (a task's threads)")
      ->check(CLI::Range(1, 4096));
  sub->add_option("--max-running", a.maxRunning, "At most this many tasks at once (--array=…%M)")
      ->check(CLI::Range(1, 1000000));
  sub->add_option("--ctl", a.ctl, "The ctl binary as every node sees it (default: this one)");
  sub->add_flag("--allow-outside", a.allowOutside,
                "Let the script's render output leave the script's folder");
}

}  // namespace

Command addFarmCommand(CLI::App& app, Common& common) {
  auto* farm =
      app.add_subcommand("farm", "Render on a Slurm cluster: submit, status, resubmit, report");
  farm->require_subcommand(1);
  farm->footer(
      "Examples:\n"
      "  ctl farm submit examples/procession.ctl --chunk 10 --dry-run -o "
      "/shared/out/frame.####.png\n"
      "  ctl farm status /shared/out\n"
      "  ctl farm resubmit /shared/out");
  auto a = std::make_shared<FarmArgs>();

  auto* sub =
      farm->add_subcommand("submit", "Compile once and submit a Slurm job array of renders");
  addJobOptions(sub, *a);
  sub->add_flag("--dry-run", a->dryRun, "Print the job script; submit nothing, write nothing");
  addCommonFlags(sub, common);

  auto* st = farm->add_subcommand("status", "Frames done, running, queued, failed and missing");
  st->add_option("DIR", a->dir, "The output folder")->required();
  addCommonFlags(st, common);

  auto* re = farm->add_subcommand("resubmit", "Submit only the frames missing or stale");
  re->add_option("DIR", a->dir, "The output folder")->required();
  re->add_flag("--dry-run", a->dryRun, "Print the job script; submit nothing, write nothing");
  addCommonFlags(re, common);

  auto* rp = farm->add_subcommand("report", "Collect the tasks' reports into DIR/.ctl/report.json");
  rp->add_option("DIR", a->dir, "The output folder")->required();
  addCommonFlags(rp, common);

  auto* sc =
      farm->add_subcommand("script", "Print the job script, or the GNU parallel command line");
  addJobOptions(sc, *a);
  sc->add_flag("--parallel", a->parallel, "GNU parallel over ssh instead of Slurm");
  sc->add_option("--hosts", a->hosts, "parallel's --sshlogin hosts (default: this machine)")
      ->delimiter(',');
  sc->add_option("--jobs", a->jobs, "Renders at once on each host (default 1)")
      ->check(CLI::Range(1, 4096));
  addCommonFlags(sc, common);

  return {farm, [=, &common] {
            if (sub->parsed()) return submit(*a, common);
            if (st->parsed()) return status(*a, common);
            if (re->parsed()) return resubmit(*a, common);
            if (rp->parsed()) return collectReports(*a, common);
            if (sc->parsed()) return script(*a, common);
            return usage(common, "choose submit, status, resubmit, report or script");
          }};
}

}  // namespace ctl::cli
