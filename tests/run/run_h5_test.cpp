// run.h5 (engine/run/run_h5, h5_file): every column of physics/columns.hpp as a dataset equal to
// the samples, units and description on every dataset, the energy balance per sample, the
// summary, the resolved scenario; written atomically and byte-reproducibly. (h5py reads the same
// files in tests/cli/check_h5.py.)
#include "run/run_h5.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "common/errors.hpp"
#include "common/files.hpp"
#include "physics/columns.hpp"
#include "run/h5_file.hpp"
#include "run/run.hpp"

namespace fs = std::filesystem;

using bs::test::slurp;

namespace {

std::string tmpdir(const std::string& name) {
  return bs::test::fresh_tmpdir(name);
}

std::vector<double> read_doubles(hid_t f, const std::string& name) {
  const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << name;
  if (d < 0) return {};
  const hid_t s = H5Dget_space(d);
  hsize_t n = 1;
  if (H5Sget_simple_extent_ndims(s) == 1) H5Sget_simple_extent_dims(s, &n, nullptr);
  std::vector<double> v(n);
  EXPECT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0) << name;
  H5Sclose(s);
  H5Dclose(d);
  return v;
}

std::string read_attr(hid_t f, const std::string& object, const std::string& name) {
  if (H5Aexists_by_name(f, object.c_str(), name.c_str(), H5P_DEFAULT) <= 0) return "<missing>";
  const hid_t a = H5Aopen_by_name(f, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  const hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  char* p = nullptr;
  H5Aread(a, t, &p);
  std::string s = p ? p : "";
  H5free_memory(p);
  H5Tclose(t);
  H5Aclose(a);
  return s;
}

bs::Scenario short_run(const std::string& dir, double duration) {
  bs::Scenario p =
      bs::Scenario::load_file(std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/default.toml");
  p.set("solver.duration", duration);
  p.set("output.dir", dir);
  return p;
}

}  // namespace

TEST(RunH5, ColumnsEnergySummaryScenario) {
  const std::string dir = tmpdir("run-h5");
  const bs::Scenario p = short_run(dir, 1.0);
  std::vector<bs::Sample> samples;
  bs::run::RunOptions opt;
  opt.sinks.push_back([&](const bs::Model&, const std::string&) {
    struct Keep : bs::run::SampleSink {
      std::vector<bs::Sample>* out;
      void add(const bs::Sample& s) override { out->push_back(s); }
      void finish(const bs::Model&, const bs::RunAnalysis&) override {}
      std::vector<std::string> files() const override { return {}; }
    };
    auto k = std::make_unique<Keep>();
    k->out = &samples;
    return k;
  });
  const auto res = bs::run::run_scenario(p, "default.toml", opt);
  ASSERT_EQ(samples.size(), 21u);  // 1 s at 20 Hz, both ends
  EXPECT_FALSE(fs::exists(dir + "/run.h5.tmp"));
  const hid_t f = H5Fopen((dir + "/run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_EQ(read_attr(f, "/", "format"), "buoyscope-run 1");
  EXPECT_EQ(read_attr(f, "/", "scenario"), p.to_toml());
  EXPECT_EQ(read_attr(f, "/", "scenario"), slurp(dir + "/scenario.resolved.toml"));
  for (const auto& c : bs::sample_columns()) {
    const std::string name = std::string("/timeseries/") + c.name;
    const auto v = read_doubles(f, name);
    ASSERT_EQ(v.size(), samples.size()) << name;
    for (size_t i = 0; i < v.size(); ++i) EXPECT_EQ(v[i], c.get(samples[i])) << name << " " << i;
    EXPECT_EQ(read_attr(f, name, "units"), c.unit) << name;
    EXPECT_EQ(read_attr(f, name, "description"), c.description) << name;
  }
  // Energy balance per sample: the summary's over the run at the last sample.
  const auto err = read_doubles(f, "/energy_balance/balance_error");
  const auto dE = read_doubles(f, "/energy_balance/mechanical_energy_change");
  const auto E = read_doubles(f, "/energy_balance/mechanical_energy");
  ASSERT_EQ(err.size(), samples.size());
  EXPECT_EQ(err[0], 0.0);
  for (size_t i = 0; i < E.size(); ++i) {
    EXPECT_EQ(E[i], samples[i].mechanical_energy);
    EXPECT_EQ(dE[i], samples[i].mechanical_energy - samples[0].mechanical_energy);
  }
  const bs::EnergyBalance b = bs::energy_balance(samples.front(), samples.back());
  EXPECT_EQ(err.back(), b.error);
  EXPECT_EQ(
      read_doubles(f, "/summary/energy_balance/balance_error_j")[0],
      std::stod(res.summary_json.substr(res.summary_json.find("\"balance_error_j\": ") + 19)));
  for (const auto& [name, what] : bs::run::RunH5::energy_datasets()) {
    EXPECT_EQ(read_attr(f, "/energy_balance/" + name, "units"), name == "t" ? "s" : "J");
    EXPECT_EQ(read_attr(f, "/energy_balance/" + name, "description"), what);
  }
  EXPECT_EQ(read_attr(f, "/summary/mean_power_w", "units"), "W");
  EXPECT_EQ(read_attr(f, "/summary/window/t0_s", "units"), "s");
  EXPECT_NE(read_attr(f, "/summary/hydro_model", "units"), "<missing>");
  H5Fclose(f);
}

TEST(RunH5, SameContentSameBytes) {
  const std::string a = tmpdir("run-h5-a"), b = tmpdir("run-h5-b");
  bs::run::RunOptions opt;
  opt.format = bs::run::Format::hdf5;
  bs::run::run_scenario(short_run(a, 0.5), "default.toml", opt);
  // Object times have a resolution of one second: a later second shows them.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  bs::Scenario pb = short_run(a, 0.5);
  pb.set("output.dir", b);
  bs::run::run_scenario(pb, "default.toml", opt);
  EXPECT_FALSE(fs::exists(a + "/timeseries.csv"));  // --format hdf5
  const std::string ha = slurp(a + "/run.h5"), hb = slurp(b + "/run.h5");
  ASSERT_GT(ha.size(), 1000u);
  // The files differ only in the scenario attribute's output.dir (same length here).
  ASSERT_EQ(ha.size(), hb.size());
  size_t diff = 0;
  for (size_t i = 0; i < ha.size(); ++i) diff += ha[i] != hb[i];
  EXPECT_LE(diff, 2u);  // "run-h5-a" vs "run-h5-b" in output.dir
}

TEST(RunH5, AtomicAndErrors) {
  const std::string d = tmpdir("run-h5-atomic");
  const std::string path = d + "/x.h5";
  {
    bs::run::H5File f(path);
    f.column("/v", std::vector<double>{1, 2, 3}, "m", "three");
    f.commit();
  }
  const std::string before = slurp(path);
  {
    bs::run::H5File f(path);  // destroyed without commit(): the earlier file stays
    f.column("/v", std::vector<double>{4, 5}, "m", "two");
    EXPECT_EQ(slurp(path), before);  // built in memory: nothing on disk before commit()
  }
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  EXPECT_EQ(slurp(path), before);
  EXPECT_NE(bs::test::error_of([&] {
              bs::run::H5File f(d + "/no/such/dir/x.h5");
              f.commit();
            }).find(d + "/no/such/dir/x.h5"),
            std::string::npos);
  bs::run::H5File f(d + "/y.h5");
  f.column("/v", std::vector<double>{1}, "", "");
  EXPECT_NE(bs::test::error_of([&] {
              f.column("/v", std::vector<double>{1}, "", "");
            }).find("y.h5: HDF5 write failed: dataset /v"),
            std::string::npos);
}
