// The HDF5 run file; see run_h5.hpp.
#include "run/run_h5.hpp"

#include <filesystem>
#include <set>

#include "core/json.hpp"
#include "core/version.hpp"
#include "physics/analysis.hpp"
#include "physics/columns.hpp"
#include "physics/summary_keys.hpp"
#include "run/summary.hpp"

namespace bs::run {

namespace {

constexpr std::size_t kChunk = 4096;  // samples per chunk

// The energy-balance values of sample s since `first`, in energy_datasets() order.
std::vector<double> energy_values(const Sample& first, const Sample& s) {
  const EnergyBalance e = energy_balance(first, s);
  return {s.t,
          s.mechanical_energy,
          e.mechanical_energy_change,
          e.pressure_work,
          e.damping_dissipated,
          e.pto_absorbed,
          e.external_work,
          e.error};
}

}  // namespace

const std::vector<std::pair<std::string, std::string>>& RunH5::energy_datasets() {
  static const std::vector<std::pair<std::string, std::string>> d = {
      {"t", "simulated time"},
      {"mechanical_energy", "kinetic + gravitational potential energy of hull and pendulum"},
      {"mechanical_energy_change", "mechanical energy minus its value at the first sample"},
      {"pressure_work",
       "work of the pressure loads (hydrostatic, incident, disturbance, "
       "impulsive) since the first sample"},
      {"damping_dissipated",
       "energy dissipated by the damping matrix and viscous drag since the "
       "first sample"},
      {"pto_absorbed", "energy absorbed by the PTO since the first sample"},
      {"external_work", "work of the external load since the first sample"},
      {"balance_error",
       "mechanical_energy_change - (pressure_work - damping_dissipated + "
       "external_work - pto_absorbed): the integration's energy error"},
  };
  return d;
}

RunH5::RunH5(const std::string& path, std::string scenario_toml)
    : file_(path),
      name_(std::filesystem::path(path).filename().string()),
      scenario_(std::move(scenario_toml)) {
  file_.attribute("/", "format", "buoyscope-run 1");
  file_.attribute("/", "program", provenance().program);
  file_.attribute("/", "version", provenance().version);
  file_.attribute("/", "commit", provenance().commit);
  file_.attribute("/", "build_type", provenance().build_type);
  // The dimension of every time series (netCDF-4: xarray opens the file as time-indexed
  // variables): the sample times, first so that it reads as the coordinate.
  time_id_ =
      file_.growing("/time", "s", "simulated time of each sample: the dimension `time`", kChunk);
  file_.group("/timeseries");
  for (const auto& c : sample_columns())
    ids_.push_back(
        file_.growing(std::string("/timeseries/") + c.name, c.unit, c.description, kChunk));
  file_.group("/energy_balance");
  for (const auto& [name, what] : energy_datasets())
    ids_.push_back(file_.growing("/energy_balance/" + name, name == "t" ? "s" : "J", what, kChunk));
  buf_.resize(ids_.size());
  for (auto& b : buf_) b.reserve(kChunk);
}

void RunH5::add(const Sample& s) {
  if (!have_first_) {
    first_ = s;
    have_first_ = true;
  }
  size_t k = 0;
  // + 0.0: no -0 (the CSV's values exactly)
  for (const auto& c : sample_columns()) buf_[k++].push_back(c.get(s) + 0.0);
  for (double v : energy_values(first_, s)) buf_[k++].push_back(v + 0.0);
  if (buf_[0].size() >= kChunk) flush();
}

void RunH5::flush() {
  file_.append(time_id_, buf_[0].data(), buf_[0].size());  // column 0 is t
  for (size_t k = 0; k < ids_.size(); ++k) {
    file_.append(ids_[k], buf_[k].data(), buf_[k].size());
    buf_[k].clear();
  }
}

void RunH5::finish(const Model&, const RunAnalysis& analysis) {
  flush();
  // netCDF-4 conventions: /time is the dimension scale `time` of every time series and energy
  // column, and the time series are also linked at the root (one object, two names), so that
  // xarray.open_dataset(run.h5, engine="h5netcdf") gives them indexed by time with their units.
  file_.dimension_scale("/time", "time");
  for (const auto& c : sample_columns()) {
    const std::string name = std::string("/timeseries/") + c.name;
    file_.attach_scale(name, "/time");
    file_.hard_link(name, std::string("/") + c.name);
  }
  for (const auto& [name, what] : energy_datasets())
    file_.attach_scale("/energy_balance/" + name, "/time");
  file_.group("/summary");
  std::set<std::string> groups;
  for (const auto& v : summary_scalars(analysis.summary(), file_.path() + " summary")) {
    std::string path = "/summary";
    // Nested objects of summary.json become groups.
    size_t start = 0;
    for (size_t dot = v.key.find('.'); dot != std::string::npos; dot = v.key.find('.', start)) {
      path += "/" + v.key.substr(start, dot - start);
      if (groups.insert(path).second) file_.group(path);
      start = dot + 1;
    }
    path += "/" + v.key.substr(start);
    const std::string unit = summary_unit(v.key), what = summary_description(v.key);
    if (v.kind == JsonScalar::String)
      file_.scalar(path, v.text, unit, what);
    else
      file_.scalar(path, v.number, unit, what);
  }
  file_.attribute("/", "scenario", scenario_);
  file_.commit();
}

}  // namespace bs::run
