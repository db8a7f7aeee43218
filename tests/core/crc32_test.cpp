// CRC-32 (core/crc32.hpp) against published check values of the IEEE polynomial and zlib's
// crc32 (an independent implementation), in one piece and continued over splits; the digest of
// a file; a missing file named in the error.
#include "core/crc32.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "core/error.hpp"

using namespace bs;

TEST(Crc32, PublishedCheckValues) {
  EXPECT_EQ(crc32("", 0), 0u);
  EXPECT_EQ(crc32("123456789", 9), 0xCBF43926u);
  const std::string fox = "The quick brown fox jumps over the lazy dog";
  EXPECT_EQ(crc32(fox.data(), fox.size()), 0x414FA339u);
}

TEST(Crc32, EqualsZlibInOnePieceAndContinued) {
  std::mt19937 rng(7);
  std::string bytes(100003, '\0');
  for (char& c : bytes) c = static_cast<char>(rng());
  const auto ref = static_cast<std::uint32_t>(
      ::crc32(0L, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size())));
  EXPECT_EQ(crc32(bytes.data(), bytes.size()), ref);
  for (size_t split : {size_t(0), size_t(1), size_t(7), size_t(4096), bytes.size() - 1}) {
    const std::uint32_t a = crc32(bytes.data(), split);
    EXPECT_EQ(crc32(bytes.data() + split, bytes.size() - split, a), ref) << split;
  }
}

TEST(Crc32, DigestOfAFileAndAMissingOne) {
  const std::string dir = testing::TempDir() + "/crc32_test";
  std::filesystem::create_directories(dir);
  const std::string text(70000, 'x');
  std::ofstream(dir + "/f.bin", std::ios::binary) << text;
  const FileDigest d = digest_file(dir + "/f.bin");
  EXPECT_EQ(d.bytes, text.size());
  EXPECT_EQ(d.crc, crc32(text.data(), text.size()));
  try {
    digest_file(dir + "/none.bin");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/none.bin"), std::string::npos) << e.what();
  }
}
