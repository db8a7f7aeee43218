// The BEMIO file: a database written and read back gives the same coefficients (the
// normalisation undone exactly), the datasets carry WEC-Sim's names, shapes and normalisation
// (read with the plain HDF5 reader), and a damaged file is an InputError naming the dataset.
#include "hydrodb/bemio_h5.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "core/error.hpp"
#include "hydrodb/h5_arrays.hpp"

namespace bs::hydrodb {
namespace {

HydroDatabase random_database(int nw, int nb) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1, 1);
  auto mat = [&] {
    Mat6 m;
    for (int i = 0; i < 36; ++i) m.data()[i] = 100 * u(gen);
    return m;
  };
  HydroDatabase db;
  db.rho = 1025;
  db.g = 9.80665;
  for (int k = 0; k < nw; ++k) {
    db.omega.push_back(1.0 + 0.5 * k);
    db.added_mass.push_back(mat());
    db.damping.push_back(mat());
  }
  for (int b = 0; b < nb; ++b) db.beta.push_back(0.3 * b);
  db.excitation.assign(nb, std::vector<Vec6c>(nw));
  db.drift_fixed_near.assign(nb, std::vector<Vec6>(nw));
  db.drift_fixed_far.assign(nb, std::vector<Vec6>(nw));
  db.drift_free_near.assign(nb, std::vector<Vec6>(nw));
  db.drift_free_far.assign(nb, std::vector<Vec6>(nw));
  db.drift_fixed_maruo.assign(nb, std::vector<Vec6>(nw));
  db.drift_free_maruo.assign(nb, std::vector<Vec6>(nw));
  for (int b = 0; b < nb; ++b)
    for (int k = 0; k < nw; ++k) {
      for (int i = 0; i < 6; ++i) db.excitation[b][k](i) = Cplx(1000 * u(gen), 1000 * u(gen));
      db.drift_fixed_near[b][k] = 10 * Vec6::Random();
      db.drift_fixed_far[b][k] = 10 * Vec6::Random();
      db.drift_free_near[b][k] = 10 * Vec6::Random();
      db.drift_free_far[b][k] = 10 * Vec6::Random();
      db.drift_fixed_maruo[b][k] = 10 * Vec6::Random();
      db.drift_free_maruo[b][k] = 10 * Vec6::Random();
    }
  db.added_mass_inf = mat();
  db.stiffness = mat();
  db.mass = mat();
  db.cg = Vec3(0.1, -0.2, -0.05);
  db.cb = Vec3(0, 0, -0.1);
  db.volume = 0.032;
  impulse_response(db, 0.05, 5);
  return db;
}

std::string temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("bs_bemio_" + name)).string();
}

TEST(Bemio, WrittenAndReadBackTheSame) {
  const HydroDatabase db = random_database(5, 2);
  const std::string path = temp("roundtrip.h5");
  write_bemio(db, path);
  const HydroDatabase r = read_bemio(path);
  ASSERT_EQ(r.nw(), 5);
  ASSERT_EQ(r.nb(), 2);
  EXPECT_DOUBLE_EQ(r.rho, 1025);
  for (int k = 0; k < 5; ++k) {
    EXPECT_LT((r.added_mass[k] - db.added_mass[k]).norm(), 1e-12 * db.added_mass[k].norm());
    EXPECT_LT((r.damping[k] - db.damping[k]).norm(), 1e-12 * db.damping[k].norm());
    for (int b = 0; b < 2; ++b) {
      EXPECT_LT((r.excitation[b][k] - db.excitation[b][k]).norm(), 1e-9);
      EXPECT_LT((r.drift_fixed_near[b][k] - db.drift_fixed_near[b][k]).norm(), 1e-9);
      EXPECT_LT((r.drift_free_far[b][k] - db.drift_free_far[b][k]).norm(), 1e-9);
      EXPECT_LT((r.drift_fixed_maruo[b][k] - db.drift_fixed_maruo[b][k]).norm(), 1e-9);
      EXPECT_LT((r.drift_free_maruo[b][k] - db.drift_free_maruo[b][k]).norm(), 1e-9);
    }
  }
  EXPECT_LT((r.stiffness - db.stiffness).norm(), 1e-9);
  EXPECT_LT((r.mass - db.mass).norm(), 1e-12);
  EXPECT_LT((r.added_mass_inf - db.added_mass_inf).norm(), 1e-9);
  EXPECT_NEAR(r.beta[1], 0.3, 1e-15);
  ASSERT_EQ(r.irf.size(), db.irf.size());
  EXPECT_LT((r.irf[3] - db.irf[3]).norm(), 1e-9 * (1 + db.irf[3].norm()));
  std::filesystem::remove(path);
}

TEST(Bemio, DatasetsHaveWecSimNamesShapesAndNormalisation) {
  const HydroDatabase db = random_database(3, 1);
  const std::string path = temp("layout.h5");
  write_bemio(db, path);
  H5Reader f(path);
  EXPECT_EQ(f.text("bem_data/code"), "buoyscope");
  EXPECT_EQ(f.text("simulation_parameters/water_depth"), "infinite");
  const H5Array A = f.array("body1/hydro_coeffs/added_mass/all");
  EXPECT_EQ(A.dims, (std::vector<size_t>{6, 6, 3}));
  // h5py's A[2, 4, 1] is A_35(w_2) / rho.
  EXPECT_NEAR(A.values[(2 * 6 + 4) * 3 + 1], db.added_mass[1](2, 4) / db.rho, 1e-12);
  const H5Array B = f.array("body1/hydro_coeffs/radiation_damping/all");
  EXPECT_NEAR(B.values[(0 * 6 + 0) * 3 + 2], db.damping[2](0, 0) / (db.rho * db.omega[2]), 1e-12);
  const H5Array re = f.array("body1/hydro_coeffs/excitation/re");
  EXPECT_EQ(re.dims, (std::vector<size_t>{6, 1, 3}));
  EXPECT_NEAR(re.values[(2 * 1 + 0) * 3 + 0], db.excitation[0][0](2).real() / (db.rho * db.g),
              1e-12);
  const H5Array C = f.array("body1/hydro_coeffs/linear_restoring_stiffness");
  EXPECT_NEAR(C.values[2 * 6 + 2], db.stiffness(2, 2) / (db.rho * db.g), 1e-12);
  EXPECT_EQ(f.array("simulation_parameters/w").dims, (std::vector<size_t>{3, 1}));
  EXPECT_EQ(f.array("body1/properties/cg").dims, (std::vector<size_t>{3, 1}));
  EXPECT_TRUE(f.has("body1/hydro_coeffs/radiation_damping/impulse_response_fun/K"));
  EXPECT_TRUE(f.has("body1/hydro_coeffs/mean_drift/pressure_integration/val"));
  std::filesystem::remove(path);
}

TEST(Bemio, MissingDatasetIsAnInputErrorNamingIt) {
  HydroDatabase db = random_database(2, 1);
  const std::string path = temp("missing.h5");
  {
    H5Writer f(path);
    f.array("simulation_parameters/w", {2, 1}, db.omega, "rad/s", "");
    f.array("simulation_parameters/wave_dir", {1, 1}, {0.0}, "deg", "");
    f.commit();
  }
  try {
    read_bemio(path);
    FAIL() << "read a file without coefficients";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("linear_restoring_stiffness is missing"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
  EXPECT_THROW(read_bemio(temp("does-not-exist.h5")), InputError);
}

}  // namespace
}  // namespace bs::hydrodb
