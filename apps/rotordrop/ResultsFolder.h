#pragma once
// A results folder is written as a unit: a run writes into a private folder
// next to the target and moves it into place once complete, so a reader sees
// either the earlier complete result or the new complete one - never a mix,
// never figures of an earlier model beside new numbers, and concurrent runs
// into one folder each install their own folder whole (the last one wins).

#include <filesystem>
#include <string>
#include <vector>

#include "rotordrop/model/ModelReader.h"

namespace rotordrop::app {

/// 16 lowercase hex digits, different for every run: random_device, the
/// clock and the process id, mixed. Goes into RunStatistics::run_id.
std::string newRunId();

/// The folder `rotordrop run` writes to without --out: results/<model stem>,
/// or results/<model stem>-<8 hex digits> with overrides, the digits a hash
/// of the sorted "path=value" texts (the same overrides in any order give the
/// same folder), so that a variant never overwrites the model's own results.
std::filesystem::path defaultResultsFolder(const std::string& model_path,
                                           const std::vector<ParameterOverride>& overrides);

/// The files a run writes that mark a folder as a results folder:
/// summary.json, trajectory.csv, trajectory.partial.csv, FAILED.txt.
const std::vector<std::string>& runResultFiles();

/// The model as the run used it, written beside them. Not one of
/// runResultFiles(): a folder holding only a model file is someone's, not a
/// run's, and is never replaced.
constexpr const char* kResolvedModelFile = "resolved_model.xml";

/// Throws std::runtime_error if target exists and is not something a
/// command may replace: a non-folder, or a non-empty folder without any of
/// result_files (the files that command writes) - so that a mistyped --out
/// cannot delete someone's files.
void checkReplaceable(const std::filesystem::path& target,
                      const std::vector<std::string>& result_files = runResultFiles());

/// The private folder <target>.tmp-<pid>-<random>, created on construction
/// beside target (the same file system, so the final move is a rename) and
/// removed on destruction unless installed.
class StagingFolder {
 public:
  /// result_files: what install() recognises a replaceable folder by
  /// (checkReplaceable).
  explicit StagingFolder(const std::filesystem::path& target,
                         std::vector<std::string> result_files = runResultFiles());
  ~StagingFolder();
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& target() const { return target_; }

  /// Moves the folder to target, replacing what is there (checkReplaceable
  /// first). Where the kernel can, old and new are exchanged in one step, so
  /// target is never missing; elsewhere the old folder is renamed away just
  /// before the new one is renamed in. The old one is deleted afterwards.
  void install();

 private:
  std::filesystem::path target_;
  std::filesystem::path path_;
  std::vector<std::string> result_files_;
  bool installed_ = false;
};

}  // namespace rotordrop::app
