// HDF5 files of the project (run.h5 of a run, sweep.h5 of a sweep), written with Debian's HDF5 C
// library (libhdf5-dev). Like every output (core/atomic_file.hpp) a file appears only when
// complete: it is built in memory (HDF5's core driver) and written by commit() through
// write_file_atomic; destroyed without commit(), nothing is written and an earlier PATH stays as
// it was.
//
// Every dataset carries the string attributes `units` ("" when dimensionless), `description` and
// `long_name` (the same text, CF's name for it).
// Numeric columns are float64, chunked and compressed (shuffle + deflate); strings are
// variable-length UTF-8. Groups keep their links in creation order (h5py lists them in file
// order). No object modification times are stored, so the same content gives the same bytes.
// Errors are InputError naming the file and HDF5's message.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace bs::run {

class H5File {
 public:
  explicit H5File(std::string path);
  ~H5File();
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;

  const std::string& path() const { return path_; }

  // A group ("/timeseries", "/summary/window"); its parents must exist.
  void group(const std::string& name);
  // A string attribute of an object ("/" is the file's root group).
  void attribute(const std::string& object, const std::string& name, const std::string& value);
  void attribute(const std::string& object, const std::string& name,
                 const std::vector<std::string>& values);
  void attribute(const std::string& object, const std::string& name, double value);

  // 1-D datasets written at once.
  void column(const std::string& name, const std::vector<double>& values, const std::string& units,
              const std::string& description);
  void column(const std::string& name, const std::vector<std::string>& values,
              const std::string& units, const std::string& description);
  // Scalar datasets.
  void scalar(const std::string& name, double value, const std::string& units,
              const std::string& description);
  void scalar(const std::string& name, const std::string& value, const std::string& units,
              const std::string& description);

  // A growing 1-D float64 dataset (chunks of `chunk` values): append() extends it.
  int growing(const std::string& name, const std::string& units, const std::string& description,
              std::size_t chunk);
  void append(int growing_id, const double* values, std::size_t n);

  // netCDF-4 dimensions (so that xarray and netCDF readers see named dimensions): make the 1-D
  // dataset `scale` the dimension scale `dim_name`, attach it to dimension 0 of each of
  // `datasets`, and link `link` to the object at `target` (a second name, no copy).
  void dimension_scale(const std::string& scale, const std::string& dim_name);
  void attach_scale(const std::string& dataset, const std::string& scale);
  void hard_link(const std::string& target, const std::string& link);

  // Close the file and rename it into place (InputError on failure).
  void commit();

 private:
  struct Impl;
  std::string path_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bs::run
