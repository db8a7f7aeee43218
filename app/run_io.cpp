// Time-series CSV writer; see run_io.hpp.
#include "run_io.hpp"

#include <filesystem>

#include "core/error.hpp"

namespace bs::app {

const char* const kTimeseriesHeader =
    "t,x,y,z,qw,qx,qy,qz,roll,pitch,yaw,u,v,w,p,q,r,eta7,eta7_dot,pto_torque,pto_power,"
    "energy_absorbed,wave_elevation";

TimeseriesWriter::TimeseriesWriter(const std::string& path) : path_(path), tmp_(path + ".tmp") {
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (!f_) throw InputError(path + ": cannot write");
  std::fprintf(f_, "%s\n", kTimeseriesHeader);
}

TimeseriesWriter::~TimeseriesWriter() {
  if (f_) {
    std::fclose(f_);
    std::remove(tmp_.c_str());
  }
}

void TimeseriesWriter::write(const Sample& s) {
  std::fprintf(f_,
               "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,"
               "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n",
               s.t, s.position.x(), s.position.y(), s.position.z(), s.q.w(), s.q.x(), s.q.y(),
               s.q.z(), s.euler.x(), s.euler.y(), s.euler.z(), s.v.x(), s.v.y(), s.v.z(), s.w.x(),
               s.w.y(), s.w.z(), s.eta7, s.eta7_dot, s.pto_torque, s.pto_power, s.energy_absorbed,
               s.wave_elevation);
}

void TimeseriesWriter::finish() {
  if (!f_) return;
  const bool ok = std::fflush(f_) == 0 && !std::ferror(f_);
  std::fclose(f_);
  f_ = nullptr;
  if (!ok) throw InputError(path_ + ": write failed");
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) throw InputError(path_ + ": cannot write (" + ec.message() + ")");
}

}  // namespace bs::app
