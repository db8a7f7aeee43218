# Capture tests: PNG round trips, the image comparison (both directions), MP4 checked with
# ffprobe (frame count, size, rate; a killed encoder still leaves a decodable file), recorded runs.
buoyscope_add_test_dir(test_capture capture buoyscope::capture buoyscope::render)
