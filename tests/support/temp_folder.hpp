// A scratch folder for tests that write input files (POSIX mkdtemp), removed with its contents.
#pragma once

#include <catch2/catch.hpp>

#include <stdlib.h>  // mkdtemp

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace criminowl::test {

struct TempFolder {
  std::filesystem::path root;
  explicit TempFolder(const std::string& prefix = "criminowl-test") {
    std::string name = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
    REQUIRE(mkdtemp(name.data()) != nullptr);
    root = name;
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(root, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  // Writes `text` to root/name (its folders made), returns the path.
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const std::filesystem::path path = root / name;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  // A file of `size` bytes that takes no disk: a hole.
  std::filesystem::path sparse(const std::string& name, std::uintmax_t size) const {
    const std::filesystem::path path = write(name, "x");
    std::filesystem::resize_file(path, size);
    return path;
  }
};

}  // namespace criminowl::test
