// N-dimensional float64 datasets and string datasets in HDF5 files, for the database formats
// (BEMIO, Capytaine NetCDF): a file built in memory and written atomically, and a reader that
// names the file and the dataset in every error (InputError). Row-major (C, h5py) order.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace bs::hydrodb {

class H5Writer {
 public:
  explicit H5Writer(std::string path);
  ~H5Writer();
  H5Writer(const H5Writer&) = delete;
  H5Writer& operator=(const H5Writer&) = delete;
  // Groups on the way are created.
  void array(const std::string& name, const std::vector<size_t>& dims,
             const std::vector<double>& values, const std::string& units,
             const std::string& description);
  void text(const std::string& name, const std::string& value);
  void commit();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Closes `file` (an HDF5 file built in memory by the core driver, flushed) and writes its image to
// `path` atomically (core/atomic_file.hpp); false when HDF5 could not produce the image (the
// file is closed either way). `file` is an hid_t.
bool commit_memory_file(long long file, const std::string& path);

struct H5Array {
  std::vector<size_t> dims;
  std::vector<double> values;
  size_t size() const { return values.size(); }
};

class H5Reader {
 public:
  explicit H5Reader(std::string path);
  ~H5Reader();
  H5Reader(const H5Reader&) = delete;
  H5Reader& operator=(const H5Reader&) = delete;
  bool has(const std::string& name) const;
  bool is_string(const std::string& name) const;
  H5Array array(const std::string& name) const;  // any numeric type, read as float64
  std::string text(const std::string& name) const;
  // A 1-D string dataset (fixed or variable length), e.g. a netCDF string coordinate.
  std::vector<std::string> strings(const std::string& name) const;
  // The names of the dimension scales attached to each dimension of a dataset (netCDF-4
  // dimensions; "" where none is attached).
  std::vector<std::string> dimension_names(const std::string& name) const;
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bs::hydrodb
