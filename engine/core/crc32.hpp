// CRC-32 (the IEEE 802.3 / zlib / PNG polynomial 0xEDB88320, reflected, initial and final value
// 0xFFFFFFFF): the checksum of recordings (capture/run_record.hpp) and of the files listed in a
// run folder's manifest (core/run_files.hpp). crc32("123456789") = 0xCBF43926.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace bs {

// CRC of `n` bytes, continuing from `crc` (the CRC of the bytes before; 0 to start).
std::uint32_t crc32(const void* data, std::size_t n, std::uint32_t crc = 0);

// CRC and size of a whole file; throws InputError naming the file when it cannot be read.
struct FileDigest {
  std::uint64_t bytes = 0;
  std::uint32_t crc = 0;
};
FileDigest digest_file(const std::string& path);

}  // namespace bs
