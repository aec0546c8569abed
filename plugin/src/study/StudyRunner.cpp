#include "rotordrop/study/StudyRunner.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "rotordrop/analysis/DropMetrics.h"
#include "rotordrop/direct/DirectEngine.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/simbody/SimbodyEngine.h"
#include "rotordrop/study/PointStatistics.h"
#include "rotordrop/study/SeededRandom.h"
#include "rotordrop/study/StudyReader.h"

namespace rotordrop::study {
namespace fs = std::filesystem;

namespace {

// The stream of the study seed that run seeds come from; far from the
// parameter streams (1, 2) of StudyExpansion.cpp.
constexpr std::uint64_t kRunStream = 1ULL << 32;

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Writes text to the end of a file in one write(), so that a killed process
/// leaves whole rows (and at worst one cut-off last line, which the next
/// start cuts away).
void append(int fd, const std::string& text, const std::string& path) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) throw std::runtime_error("cannot append to " + path);
    done += static_cast<std::size_t>(n);
  }
}

// Against a power cut rows are synced to the disk at most this long after
// they were written: a sync per row (~10 ms here) would cost more than a
// direct-engine drop. What a power cut loses in between is run again.
constexpr double kSyncInterval_s = 1.0;

void writeFileAtomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  const fs::path temporary = path.string() + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(temporary);
    write(out);
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
  }
  fs::rename(temporary, path);
}

std::vector<bool> categoricalFlags(const std::vector<MetricDefinition>& metrics) {
  std::vector<bool> flags;
  for (const auto& m : metrics) flags.push_back(m.categorical);
  return flags;
}

std::vector<MetricDefinition> studyMetrics(const StudyDescription& study) {
  const ModelDescription base = readBaseModel(study);
  try {
    return selectMetrics(base, study.metrics);
  } catch (const std::invalid_argument& error) {
    throw ModelError(study.file, study.metrics_line, error.what());
  }
}

}  // namespace

std::vector<RunTask> studyRunTasks(const StudyDescription& study) {
  std::vector<RunTask> tasks;
  const int runs = study.ensemble.runs;
  for (const auto& point : expandStudyPoints(study))
    for (int member = 0; member < runs; ++member) {
      RunTask t;
      t.index = static_cast<long>(point.id) * runs + member;
      t.point = point;
      t.member = member;
      t.seed = derivedSeed(study.seed, kRunStream + point.id, member);
      tasks.push_back(std::move(t));
    }
  return tasks;
}

RunRecord runStudyTask(const StudyDescription& study, const RunTask& task, StudyEngine engine,
                       const std::string& trajectory_path) {
  RunRecord r;
  r.point = task.point.id;
  r.member = task.member;
  r.seed = task.seed;
  r.parameter_values = task.point.values;
  r.engine = keyword(engine);
  r.metrics.resize(study.metrics.size());
  const auto start = Clock::now();
  try {
    ModelDescription model = readModelFile(study.model_path, pointOverrides(study, task.point));
    const auto metrics = selectMetrics(model, study.metrics);
    if (task.member > 0) {
      const double drop_s = firstScheduledFailureTime(model);
      if (std::isnan(drop_s))
        throw std::invalid_argument(
            model.failures.empty()
                ? "an ensemble needs a failure (the drop) in the model"
                : "an ensemble perturbs the state at the drop, and this model's drop is set off by a "
                  "<failure trigger=...>, whose time only the run knows: give the model a scheduled "
                  "failure (time=...) to perturb at");
      StatePerturbation p;
      p.time_s = drop_s;
      p.body = study.ensemble.body.empty() ? model.stations.at(0).name : study.ensemble.body;
      if (model.stationIndex(p.body) < 0 && model.raceIndex(p.body) < 0)
        throw std::invalid_argument("<ensemble body=\"" + p.body + "\">: the model has no station or race of that name");
      // A direction uniform on the circle, from the run's own seed.
      const double angle = 2 * M_PI * SplitMix64(task.seed).uniform();
      p.dx_m = study.ensemble.size_m * std::cos(angle);
      p.dy_m = study.ensemble.size_m * std::sin(angle);
      model.perturbations.push_back(p);
    }
    const Trajectory trajectory = engine == StudyEngine::Direct ? simulateDirect(model) : simulateWithSimbody(model);
    const DropMetrics drop = computeDropMetrics(model, trajectory);
    for (std::size_t m = 0; m < metrics.size(); ++m) r.metrics[m] = metrics[m].extract(drop);
    if (!trajectory_path.empty()) {
      std::ofstream out(trajectory_path);
      writeTrajectoryCsv(trajectory, out);
      if (!out) throw std::runtime_error("cannot write " + trajectory_path);
    }
    r.ok = true;
  } catch (const ModelError& error) {
    // "command line" is the reader's name for overrides: here, the point's values.
    r.reason = error.file() == "command line" ? "invalid model at this point's values: " + error.message()
                                              : std::string("invalid model: ") + error.what();
  } catch (const SimulationFailed& failure) {
    std::ostringstream text;
    text << "simulation failed";
    if (!std::isnan(failure.time())) text << " at t = " << failure.time() << " s";
    text << ": " << failure.what();
    r.reason = text.str();
  } catch (const std::exception& error) {
    r.reason = error.what();
  }
  if (!r.ok) r.metrics.assign(study.metrics.size(), MetricValue{});
  r.wall_time_s = secondsSince(start);
  return r;
}

std::vector<RunRecord> readRunsTable(const StudyDescription& study, const std::string& out_dir) {
  const auto metrics = studyMetrics(study);
  std::ifstream in(fs::path(out_dir) / "runs.csv");
  std::string line;
  std::getline(in, line);
  std::vector<RunRecord> records;
  while (std::getline(in, line))
    if (!line.empty()) records.push_back(parseRunsRow(line, study.parameters.size(), categoricalFlags(metrics)));
  return records;
}

namespace {

/// Opens runs.csv for appending after checking what it holds; returns how
/// many complete rows it has and the number of failed ones.
std::pair<long, long> prepareTable(const StudyDescription& study, const std::vector<RunTask>& tasks,
                                   const std::vector<bool>& categorical, const fs::path& path) {
  const std::string header = runsHeader(study);
  if (!fs::exists(path)) {
    writeFileAtomically(path, [&](std::ostream& o) { o << header << '\n'; });
    return {0, 0};
  }
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  // A row cut off by a kill in the middle of its write: away with it.
  const auto last_newline = text.rfind('\n');
  const std::size_t complete = last_newline == std::string::npos ? 0 : last_newline + 1;
  if (complete != text.size()) {
    fs::resize_file(path, complete);
    text.resize(complete);
  }
  std::istringstream lines(text);
  std::string line;
  if (!std::getline(lines, line) || line != header)
    throw std::runtime_error(path.string() + " was made by another study (its header differs); remove it or choose "
                             "another --out to start afresh");
  long rows = 0, failed = 0;
  while (std::getline(lines, line)) {
    const std::string where = path.string() + ":" + std::to_string(rows + 2);
    if (rows >= static_cast<long>(tasks.size()))
      throw std::runtime_error(where + ": more rows than the study has runs; it was made by another study");
    RunRecord r;
    try {
      r = parseRunsRow(line, study.parameters.size(), categorical);
    } catch (const std::exception& error) {
      throw std::runtime_error(where + ": " + error.what());
    }
    const RunTask& t = tasks[rows];
    if (r.point != t.point.id || r.member != t.member || r.seed != t.seed || r.parameter_values != t.point.values ||
        r.engine != keyword(study.engine))
      throw std::runtime_error(where + ": the row is not this study's run " + std::to_string(rows) +
                               " (point, run, seed, parameters or engine differ); the study file changed since the "
                               "table was begun: remove it or choose another --out");
    failed += !r.ok;
    ++rows;
  }
  return {rows, failed};
}

class Progress {
 public:
  Progress(std::ostream* out, long total, long done) : out_(out), total_(total), start_done_(done) {
    interactive_ = out_ == &std::cerr && ::isatty(2);
  }
  void update(long done, long failed, bool final = false) {
    if (!out_) return;
    const double elapsed = secondsSince(start_);
    if (!final && elapsed - last_ < (interactive_ ? 0.2 : 5.0)) return;
    last_ = elapsed;
    const double rate = elapsed > 0 ? (done - start_done_) / elapsed : 0;
    char line[200];
    std::snprintf(line, sizeof line, "study: %ld/%ld runs, %ld failed, %.3g runs/s", done, total_, failed, rate);
    std::string text = line;
    if (final) {
      text += ", done";
    } else if (rate > 0) {
      char eta[64];
      std::snprintf(eta, sizeof eta, ", about %.0f s left", (total_ - done) / rate);
      text += eta;
    }
    *out_ << (interactive_ ? "\r\033[K" : "") << text << (interactive_ && !final ? "" : "\n") << std::flush;
  }

 private:
  std::ostream* out_;
  long total_, start_done_;
  bool interactive_ = false;
  Clock::time_point start_ = Clock::now();
  double last_ = -1e9;
};

}  // namespace

struct RunsTableAppender::State {
  std::string path;
  int fd = -1;
  std::mutex mutex;
  long written = 0, failed = 0;
  std::map<long, std::string> waiting;  // rows done before an earlier one
  std::unique_ptr<Progress> progress;
  Clock::time_point last_sync = Clock::now();
};

RunsTableAppender::RunsTableAppender(const StudyDescription& study, const std::vector<RunTask>& tasks,
                                     const std::string& path, std::ostream* progress)
    : state_(new State) {
  std::unique_ptr<State> guard(state_);
  const auto categorical = categoricalFlags(studyMetrics(study));
  const auto [rows, failed] = prepareTable(study, tasks, categorical, path);
  resumed_ = rows;
  state_->path = path;
  state_->written = rows;
  state_->failed = failed;
  state_->fd = ::open(path.c_str(), O_WRONLY | O_APPEND);
  if (state_->fd < 0) throw std::runtime_error("cannot open " + path + " for appending");
  state_->progress = std::make_unique<Progress>(progress, static_cast<long>(tasks.size()), rows);
  guard.release();
}

RunsTableAppender::~RunsTableAppender() {
  if (state_->fd >= 0) ::close(state_->fd);
  delete state_;
}

void RunsTableAppender::add(long index, const std::string& row, bool failed) {
  std::lock_guard<std::mutex> lock(state_->mutex);
  state_->failed += failed;
  state_->waiting[index] = row + "\n";
  // Rows go out in run order: the table is then the same for any thread count.
  std::string ready;
  while (!state_->waiting.empty() && state_->waiting.begin()->first == state_->written) {
    ready += state_->waiting.begin()->second;
    state_->waiting.erase(state_->waiting.begin());
    ++state_->written;
  }
  if (!ready.empty()) {
    append(state_->fd, ready, state_->path);
    if (secondsSince(state_->last_sync) >= kSyncInterval_s) {
      ::fdatasync(state_->fd);
      state_->last_sync = Clock::now();
    }
  }
  state_->progress->update(state_->written, state_->failed);
}

long RunsTableAppender::written() const {
  std::lock_guard<std::mutex> lock(state_->mutex);
  return state_->written;
}

long RunsTableAppender::failed() const {
  std::lock_guard<std::mutex> lock(state_->mutex);
  return state_->failed;
}

void RunsTableAppender::finish() {
  std::lock_guard<std::mutex> lock(state_->mutex);
  ::fdatasync(state_->fd);
  state_->progress->update(state_->written, state_->failed, true);
}

void writeStudyStatistics(const StudyDescription& study, const std::string& out_dir) {
  const auto metrics = studyMetrics(study);
  const fs::path dir = out_dir;
  const auto points = pointStatistics(study, readRunsTable(study, out_dir), metrics);
  writeFileAtomically(dir / "points.csv", [&](std::ostream& o) { writePointsCsv(o, study, metrics, points); });
  writeFileAtomically(dir / "points.json", [&](std::ostream& o) { writePointsJson(o, study, metrics, points); });
}

StudyRunSummary runStudy(const StudyDescription& study, const StudyRunOptions& options) {
  const auto start = Clock::now();
  const std::vector<RunTask> tasks = studyRunTasks(study);
  const fs::path dir = options.out_dir;
  fs::create_directories(dir);
  if (options.keep_trajectories) fs::create_directories(dir / "trajectories");
  RunsTableAppender table(study, tasks, (dir / "runs.csv").string(), options.progress);

  StudyRunSummary summary;
  summary.total_runs = static_cast<long>(tasks.size());
  summary.resumed_runs = table.resumed();
  long stop_at = summary.total_runs;
  if (options.stop_after_runs > 0) stop_at = std::min(stop_at, table.resumed() + options.stop_after_runs);

  std::atomic<long> next{table.resumed()};
  std::mutex error_mutex;
  std::string error;
  auto worker = [&] {
    for (long i; (i = next++) < stop_at;) {
      const RunTask& task = tasks[i];
      const std::string trajectory =
          options.keep_trajectories ? (dir / "trajectories" /
                                       ("point" + std::to_string(task.point.id) + "-run" + std::to_string(task.member) +
                                        ".csv")).string()
                                    : "";
      const RunRecord record = runStudyTask(study, task, study.engine, trajectory);
      try {
        table.add(i, runsRow(record), !record.ok);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(error_mutex);
        error = e.what();
        next = stop_at;  // the others stop after their current run
        return;
      }
    }
  };
  int threads = options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::max(1, std::min<int>(threads, std::max<long>(1, stop_at - table.resumed())));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (!error.empty()) throw std::runtime_error(error);
  table.finish();

  summary.new_runs = table.written() - table.resumed();
  summary.failed_runs = table.failed();
  if (table.written() == summary.total_runs) writeStudyStatistics(study, dir.string());
  summary.wall_time_s = secondsSince(start);
  return summary;
}

}  // namespace rotordrop::study
