// Fuzz target: the bytes of a recording (RUN_DIR/frames.bsrec) -> RunReader (header, every
// record's CRC, the end record, counts and indices against what they refer to, finite numbers)
// -> every frame's snapshot -> the first frame drawn by the renderer in an OSMesa context (HUD
// on, 32 x 18 pixels, one sample: cheap). Each input runs twice: as it is (a corrupt file is
// reported, not drawn) and with its CRCs recomputed, so that mutations reach the decoder and the
// renderer behind the checksums. Property: reading never fails except with an InputError.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <vector>

#include "capture/run_record.hpp"
#include "core/crc32.hpp"
#include "fuzz.hpp"
#include "render/renderer.hpp"

namespace {

// The input with its header and record CRCs made to match (format in capture/run_record.hpp).
std::vector<uint8_t> with_crcs(const uint8_t* data, size_t size) {
  std::vector<uint8_t> b(data, data + size);
  if (b.size() < 24) return b;
  const std::uint32_t h = bs::crc32(b.data(), 20);
  std::memcpy(b.data() + 20, &h, 4);
  size_t at = 24;
  while (at + 13 <= b.size()) {
    std::uint64_t len = 0;
    std::memcpy(&len, b.data() + at + 1, 8);
    if (len > b.size() - at - 13) break;
    const size_t end = at + 9 + static_cast<size_t>(len);
    const std::uint32_t c = bs::crc32(b.data() + at, end - at);
    std::memcpy(b.data() + end, &c, 4);
    at = end + 4;
  }
  return b;
}

void read_and_draw(const std::vector<uint8_t>& bytes) {
  const std::string dir = bs::fuzz::work_dir() + "/run";
  std::filesystem::create_directories(dir);
  bs::fuzz::write_input("run/" + std::string(bs::capture::kRecordFile), bytes.data(), bytes.size());
  bs::fuzz::expect_user_errors([&] {
    bs::capture::RunReader rd(dir);
    const bs::FrameSnapshot first = rd.frame(0);
    for (long k = 1; k < rd.frames(); ++k) rd.frame(k);
    static bs::render::FrameRenderer renderer;
    bs::render::RenderOptions o;
    o.width = 32;
    o.height = 18;
    o.msaa = 1;
    o.hud = true;
    bs::render::Image img;
    renderer.render(first, o, img);
    bs::fuzz::require(img.width == 32 && img.height == 18, "the frame is drawn at its size");
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  read_and_draw(std::vector<uint8_t>(data, data + size));
  read_and_draw(with_crcs(data, size));
  return 0;
}
