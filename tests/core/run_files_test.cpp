// Run-folder manifests (core/run_files.hpp): commit lists each added file with its size and
// CRC and reads back; a changed or missing file and a file that is not a manifest are named;
// a rerun removes the earlier run's files it does not write again, leftover .tmp files and the
// derived outputs of another manifest; a partial run says why it stopped.
#include "core/run_files.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/crc32.hpp"
#include "core/error.hpp"

using namespace bs;
namespace fs = std::filesystem;

namespace {

std::string fresh(const std::string& name) {
  const std::string d = testing::TempDir() + "/run_files_test/" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void put(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// The InputError message of f(), "" when it throws none.
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RunFiles, CommitListsEachFileAndReadsBack) {
  const std::string d = fresh("commit");
  put(d + "/a.csv", "t,x\n0,1\n");
  put(d + "/b.json", "{}\n");
  RunFiles files(d, kRunManifest, "simulate", {"a.csv", "b.json"});
  files.add("a.csv");
  files.add("b.json");
  EXPECT_TRUE(files.commit().empty());
  const auto m = read_manifest(d, kRunManifest);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->producer, "simulate");
  EXPECT_FALSE(m->partial());
  ASSERT_EQ(m->files.size(), 2u);
  const ManifestFile* a = m->find("a.csv");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->bytes, 8u);
  EXPECT_EQ(a->crc32, crc32("t,x\n0,1\n", 8));
  EXPECT_NO_THROW(verify_manifest(d, *m));
  EXPECT_FALSE(read_manifest(d, kRenderManifest));  // none there
}

TEST(RunFiles, ChangedMissingAndForeignFilesAreNamed) {
  const std::string d = fresh("verify");
  put(d + "/a.csv", "0123456789");
  RunFiles files(d, kRunManifest, "simulate");
  files.add("a.csv");
  files.commit();
  const auto m = read_manifest(d, kRunManifest);
  ASSERT_TRUE(m);
  put(d + "/a.csv", "0123456788");  // same size, one byte changed
  EXPECT_NE(error_of([&] { verify_manifest(d, *m); }).find("a.csv"), std::string::npos);
  fs::remove(d + "/a.csv");
  EXPECT_NE(error_of([&] { verify_manifest(d, *m); }).find("a.csv"), std::string::npos);
  put(d + "/" + kRenderManifest, "this is not a manifest [[\n");
  EXPECT_NE(error_of([&] { read_manifest(d, kRenderManifest); }).find(kRenderManifest),
            std::string::npos);
}

TEST(RunFiles, RerunRemovesStaleAndDerivedFiles) {
  const std::string d = fresh("rerun");
  put(d + "/a.csv", "1");
  put(d + "/frames.bsrec", "old recording");
  RunFiles first(d, kRunManifest, "simulate", {"a.csv", "frames.bsrec"});
  first.add("a.csv");
  first.add("frames.bsrec");
  first.commit();
  put(d + "/frame_000001.png", "png");
  RunFiles render(d, kRenderManifest, "render");
  render.add("frame_000001.png");
  render.commit();
  // The second run writes a.csv only; a killed run left a .tmp.
  put(d + "/a.csv", "2");
  put(d + "/a.csv.tmp", "half");
  RunFiles second(d, kRunManifest, "simulate", {"a.csv", "frames.bsrec"});
  second.also_stale(kRenderManifest);
  second.add("a.csv");
  const std::vector<std::string> removed = second.commit();
  for (const char* gone : {"frames.bsrec", "frame_000001.png", kRenderManifest}) {
    EXPECT_FALSE(fs::exists(d + "/" + gone)) << gone;
    EXPECT_NE(std::find(removed.begin(), removed.end(), gone), removed.end()) << gone;
  }
  EXPECT_FALSE(fs::exists(d + "/a.csv.tmp"));  // removed, not listed
  const auto m = read_manifest(d, kRunManifest);
  ASSERT_TRUE(m);
  ASSERT_EQ(m->files.size(), 1u);
  EXPECT_NO_THROW(verify_manifest(d, *m));
}

TEST(RunFiles, PartialRunSaysWhy) {
  const std::string d = fresh("partial");
  put(d + "/a.csv", "1");
  RunFiles files(d, kRunManifest, "simulate");
  files.add("a.csv");
  files.commit("partial", "at t = 3.2 s: interrupted");
  const auto m = read_manifest(d, kRunManifest);
  ASSERT_TRUE(m);
  EXPECT_TRUE(m->partial());
  EXPECT_EQ(m->stopped, "at t = 3.2 s: interrupted");
}
