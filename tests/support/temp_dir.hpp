// A temporary folder removed with everything in it when the test ends, and small file helpers.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace lwv::test {

class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / ("lwv-test-" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline void writeFile(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// ../shared/data/<name> (or $LWV_SHARED_DATA_DIR/<name>, e.g. on a GPU machine that has only a
/// copy), or empty when the shared data is not there.
inline std::filesystem::path sharedData(const std::string& name) {
  const char* override = std::getenv("LWV_SHARED_DATA_DIR");
  const std::filesystem::path p = std::filesystem::path(override ? override : LWV_SHARED_DATA_DIR) / name;
  return std::filesystem::exists(p) ? p : std::filesystem::path();
}

}  // namespace lwv::test
