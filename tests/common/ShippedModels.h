#pragma once
// Every model file the project ships (models/**.xml), sorted; study files
// are not models (their own schema and tests are in tests/study).

#include <algorithm>
#include <filesystem>
#include <vector>

namespace rotordrop::test {

inline std::vector<std::filesystem::path> shippedModels() {
  std::vector<std::filesystem::path> models;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(std::filesystem::path(ROTORDROP_SOURCE_DIR) / "models"))
    if (entry.is_regular_file() && entry.path().extension() == ".xml" &&
        entry.path().parent_path().filename() != "studies")
      models.push_back(entry.path());
  std::sort(models.begin(), models.end());
  return models;
}

}  // namespace rotordrop::test
