// Files on disk (core/atomic_file.hpp): make_dir makes a folder with its parents and names the
// folder and the cause when it cannot.
#include "core/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"

using namespace bs;

TEST(AtomicFile, MakeDirMakesParentsAndNamesTheFolderWhenItCannot) {
  namespace fs = std::filesystem;
  const std::string root = testing::TempDir() + "/atomic_file_test";
  fs::remove_all(root);
  make_dir(root + "/a/b/c");
  EXPECT_TRUE(fs::is_directory(root + "/a/b/c"));
  make_dir(root + "/a/b/c");  // an existing folder is fine
  std::ofstream(root + "/file") << "x";
  try {
    make_dir(root + "/file/sub", "the VTK folder");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(root + "/file/sub: cannot create the VTK folder (", 0), 0u) << m;
    EXPECT_NE(m.find("Not a directory"), std::string::npos) << m;
  }
  try {
    make_dir(root + "/file");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(root + "/file: cannot create output folder (", 0), 0u)
        << e.what();
  }
  write_file_atomic(root + "/a/t.txt", "text");
  std::ifstream in(root + "/a/t.txt");
  std::string s;
  in >> s;
  EXPECT_EQ(s, "text");
  EXPECT_FALSE(fs::exists(root + "/a/t.txt.tmp"));
}
