// `buoyscope join OUT.mp4 PART.mp4...`: the videos of a render split with `render --frames A:B`
// joined losslessly (capture/video_join.hpp). Checked by tests/cli/render_commands_test.cpp
// (joined parts decode to the very frames of the single-process render).
#ifdef HAVE_BUOYSCOPE_CAPTURE
#include <iostream>

#include "capture/video_join.hpp"
#include "commands.hpp"
#include "core/error.hpp"

namespace bs::app {
namespace {

const char* kDescription =
    "Joins the MP4 videos PART.mp4... of one render split into frame ranges (`buoyscope render\n"
    "--frames A:B`, in the order given) into OUT.mp4 without re-encoding: the H.264 packets are\n"
    "copied and their times shifted so that each part follows the one before. The parts must\n"
    "come from renders with the same size, frame rate and video settings. OUT.mp4 appears only\n"
    "when complete.\n";

int run(Args& args) {
  const std::string out = args.positional("OUT.mp4");
  std::vector<std::string> parts;
  while (auto p = args.optional_positional()) parts.push_back(*p);
  args.finish();
  if (parts.empty()) throw InputError("join: give the parts after OUT.mp4 (PART.mp4...)");
  const auto res = capture::join_videos(parts, out);
  std::cerr << "joined " << parts.size() << " parts into " << out << " (" << res.packets
            << " frames, " << short_number(res.seconds) << " s)\n";
  return 0;
}

Register reg({"join",
              "join the videos of a render split with render --frames, losslessly",
              "OUT.mp4 PART.mp4...",
              kDescription,
              {},
              run});

}  // namespace
}  // namespace bs::app
#endif  // HAVE_BUOYSCOPE_CAPTURE
