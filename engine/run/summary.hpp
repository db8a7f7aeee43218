// Reading a run's summary.json back (the HDF5 run file, the sweep table): its scalars in file
// order with nested objects flattened ("window.t0_s"), and the unit each key names. The keys of
// summary.json end with their unit (mean_power_w, drift_speed_m_s, pitch_amplitude_rad, ...;
// physics/analysis.cpp writes them): summary_unit() reads that suffix, so a new summary number
// gets its unit in every table without another list.
#pragma once

#include <string>
#include <vector>

namespace bs::run {

struct JsonScalar {
  std::string key;  // nested objects joined with '.'
  enum Kind { Number, String, Bool, Null } kind = Null;
  std::string text;   // the number as written, the string's value, "true"/"false", ""
  double number = 0;  // Number: the value; Bool: 0/1; Null: NaN
};

// The scalars of a JSON object text; an array of scalars gives key[0], key[1], ... (nested
// arrays are an error).
// Throws InputError naming `source` and the offset on malformed text.
std::vector<JsonScalar> json_scalars(const std::string& text, const std::string& source);

// "W" for mean_power_w, "m/s" for drift_speed_m_s, "" for capture_width_ratio.
std::string summary_unit(const std::string& key);
// What a summary key is (for the description attributes of HDF5 files).
std::string summary_description(const std::string& key);

}  // namespace bs::run
