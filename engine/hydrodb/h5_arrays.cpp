// HDF5 arrays for the database formats; see h5_arrays.hpp.
#include "hydrodb/h5_arrays.hpp"

#include <hdf5.h>
#include <hdf5_hl.h>

#include <algorithm>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace bs::hydrodb {
namespace {
void quiet() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

struct Hid {
  hid_t id = -1;
  herr_t (*close)(hid_t) = nullptr;
  Hid(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  ~Hid() {
    if (id >= 0 && close) close(id);
  }
  Hid(const Hid&) = delete;
  Hid& operator=(const Hid&) = delete;
};

// Opens (creating when missing) every group on the way to `name`'s parent.
void make_parents(hid_t file, const std::string& name) {
  for (size_t p = name.find('/', 1); p != std::string::npos; p = name.find('/', p + 1)) {
    const std::string g = name.substr(0, p);
    if (H5Lexists(file, g.c_str(), H5P_DEFAULT) > 0) continue;
    Hid gid(H5Gcreate2(file, g.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  }
}

void string_attribute(hid_t obj, const std::string& name, const std::string& value) {
  Hid type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.id, std::max<size_t>(1, value.size()));
  H5Tset_cset(type.id, H5T_CSET_UTF8);
  Hid space(H5Screate(H5S_SCALAR), H5Sclose);
  Hid a(H5Acreate2(obj, name.c_str(), type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  H5Awrite(a.id, type.id, value.c_str());
}
}  // namespace

struct H5Writer::Impl {
  std::string path;
  hid_t file = -1;
  bool ok = true;
};

H5Writer::H5Writer(std::string path) : impl_(std::make_unique<Impl>()) {
  quiet();
  impl_->path = std::move(path);
  Hid fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  H5Pset_obj_track_times(fcpl.id, 0);
  Hid fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_core(fapl.id, 1 << 20, false);  // in memory; commit() writes it atomically
  impl_->file = H5Fcreate(impl_->path.c_str(), H5F_ACC_TRUNC, fcpl.id, fapl.id);
  if (impl_->file < 0) throw InputError(impl_->path + ": cannot create an HDF5 file");
}

H5Writer::~H5Writer() {
  if (impl_->file >= 0) H5Fclose(impl_->file);
}

void H5Writer::array(const std::string& name, const std::vector<size_t>& dims,
                     const std::vector<double>& values, const std::string& units,
                     const std::string& description) {
  size_t n = 1;
  std::vector<hsize_t> d(dims.begin(), dims.end());
  for (size_t x : dims) n *= x;
  if (n != values.size()) throw std::logic_error("H5Writer: " + name + ": size mismatch");
  make_parents(impl_->file, name);
  Hid space(H5Screate_simple(static_cast<int>(d.size()), d.data(), nullptr), H5Sclose);
  Hid dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_obj_track_times(dcpl.id, 0);
  Hid ds(H5Dcreate2(impl_->file, name.c_str(), H5T_IEEE_F64LE, space.id, H5P_DEFAULT, dcpl.id,
                    H5P_DEFAULT),
         H5Dclose);
  if (ds.id < 0) throw InputError(impl_->path + ": cannot create dataset " + name);
  if (n > 0)
    impl_->ok =
        H5Dwrite(ds.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0 &&
        impl_->ok;
  string_attribute(ds.id, "units", units);
  string_attribute(ds.id, "description", description);
}

void H5Writer::text(const std::string& name, const std::string& value) {
  make_parents(impl_->file, name);
  Hid type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.id, std::max<size_t>(1, value.size()));
  H5Tset_cset(type.id, H5T_CSET_UTF8);
  Hid space(H5Screate(H5S_SCALAR), H5Sclose);
  Hid ds(H5Dcreate2(impl_->file, name.c_str(), type.id, space.id, H5P_DEFAULT, H5P_DEFAULT,
                    H5P_DEFAULT),
         H5Dclose);
  if (ds.id < 0) throw InputError(impl_->path + ": cannot create dataset " + name);
  impl_->ok =
      H5Dwrite(ds.id, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, value.c_str()) >= 0 && impl_->ok;
}

static_assert(sizeof(hid_t) <= sizeof(long long), "hid_t fits the header's long long");

bool commit_memory_file(long long id, const std::string& path) {
  const hid_t file = static_cast<hid_t>(id);
  bool ok = H5Fflush(file, H5F_SCOPE_GLOBAL) >= 0;
  std::string image;
  const ssize_t n = ok ? H5Fget_file_image(file, nullptr, 0) : -1;
  if (n > 0) {
    image.resize(static_cast<size_t>(n));
    ok = H5Fget_file_image(file, image.data(), image.size()) == n;
  } else {
    ok = false;
  }
  ok = H5Fclose(file) >= 0 && ok;
  if (ok) write_file_atomic(path, image);
  return ok;
}

void H5Writer::commit() {
  const bool ok = impl_->ok && commit_memory_file(impl_->file, impl_->path);
  impl_->file = -1;
  if (!ok) throw InputError(impl_->path + ": HDF5 write failed");
}

struct H5Reader::Impl {
  std::string path;
  hid_t file = -1;
};

H5Reader::H5Reader(std::string path) : impl_(std::make_unique<Impl>()) {
  quiet();
  impl_->path = std::move(path);
  if (H5Fis_hdf5(impl_->path.c_str()) <= 0)
    throw InputError(impl_->path + ": not a readable HDF5 file");
  impl_->file = H5Fopen(impl_->path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (impl_->file < 0) throw InputError(impl_->path + ": cannot open as HDF5");
}

H5Reader::~H5Reader() {
  if (impl_->file >= 0) H5Fclose(impl_->file);
}

const std::string& H5Reader::path() const {
  return impl_->path;
}

bool H5Reader::has(const std::string& name) const {
  for (size_t p = name.find('/', 1);; p = name.find('/', p + 1)) {
    const std::string part = name.substr(0, p);
    if (H5Lexists(impl_->file, part.c_str(), H5P_DEFAULT) <= 0) return false;
    if (p == std::string::npos) return true;
  }
}

bool H5Reader::is_string(const std::string& name) const {
  if (!has(name)) return false;
  Hid ds(H5Dopen2(impl_->file, name.c_str(), H5P_DEFAULT), H5Dclose);
  Hid type(H5Dget_type(ds.id), H5Tclose);
  return H5Tget_class(type.id) == H5T_STRING;
}

H5Array H5Reader::array(const std::string& name) const {
  if (!has(name)) throw InputError(impl_->path + ": dataset " + name + " is missing");
  Hid ds(H5Dopen2(impl_->file, name.c_str(), H5P_DEFAULT), H5Dclose);
  Hid type(H5Dget_type(ds.id), H5Tclose);
  const H5T_class_t cls = H5Tget_class(type.id);
  if (cls != H5T_FLOAT && cls != H5T_INTEGER)
    throw InputError(impl_->path + ": dataset " + name + " is not numeric");
  Hid space(H5Dget_space(ds.id), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.id);
  std::vector<hsize_t> d(std::max(rank, 0));
  if (rank > 0) H5Sget_simple_extent_dims(space.id, d.data(), nullptr);
  H5Array a;
  size_t n = 1;
  for (hsize_t x : d) {
    a.dims.push_back(static_cast<size_t>(x));
    n *= static_cast<size_t>(x);
  }
  a.values.resize(n);
  if (n > 0 &&
      H5Dread(ds.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, a.values.data()) < 0)
    throw InputError(impl_->path + ": cannot read dataset " + name);
  return a;
}

std::string H5Reader::text(const std::string& name) const {
  if (!is_string(name)) throw InputError(impl_->path + ": " + name + " is not a string dataset");
  Hid ds(H5Dopen2(impl_->file, name.c_str(), H5P_DEFAULT), H5Dclose);
  Hid type(H5Dget_type(ds.id), H5Tclose);
  if (H5Tis_variable_str(type.id) > 0) {
    Hid mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.id, H5T_VARIABLE);
    H5Tset_cset(mem.id, H5Tget_cset(type.id));
    char* p = nullptr;
    if (H5Dread(ds.id, mem.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, &p) < 0 || !p)
      throw InputError(impl_->path + ": cannot read " + name);
    std::string s(p);
    H5free_memory(p);
    return s;
  }
  const size_t n = H5Tget_size(type.id);
  std::string s(n, '\0');
  Hid mem(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(mem.id, n);
  H5Tset_cset(mem.id, H5Tget_cset(type.id));
  H5Tset_strpad(mem.id, H5Tget_strpad(type.id));
  if (H5Dread(ds.id, mem.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.data()) < 0)
    throw InputError(impl_->path + ": cannot read " + name);
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

std::vector<std::string> H5Reader::strings(const std::string& name) const {
  if (!is_string(name)) throw InputError(impl_->path + ": " + name + " is not a string dataset");
  Hid ds(H5Dopen2(impl_->file, name.c_str(), H5P_DEFAULT), H5Dclose);
  Hid type(H5Dget_type(ds.id), H5Tclose);
  Hid space(H5Dget_space(ds.id), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.id);
  std::vector<std::string> out;
  if (n <= 0) return out;
  if (H5Tis_variable_str(type.id) > 0) {
    std::vector<char*> p(static_cast<size_t>(n), nullptr);
    Hid mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.id, H5T_VARIABLE);
    H5Tset_cset(mem.id, H5Tget_cset(type.id));
    if (H5Dread(ds.id, mem.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()) < 0)
      throw InputError(impl_->path + ": cannot read " + name);
    for (char* c : p) out.emplace_back(c ? c : "");
    H5Dvlen_reclaim(mem.id, space.id, H5P_DEFAULT, p.data());
    return out;
  }
  const size_t len = H5Tget_size(type.id);
  std::string buf(len * static_cast<size_t>(n), '\0');
  Hid mem(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(mem.id, len);
  H5Tset_cset(mem.id, H5Tget_cset(type.id));
  if (H5Dread(ds.id, mem.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
    throw InputError(impl_->path + ": cannot read " + name);
  for (hssize_t i = 0; i < n; ++i) {
    std::string s = buf.substr(static_cast<size_t>(i) * len, len);
    while (!s.empty() && (s.back() == '\0' || s.back() == ' ')) s.pop_back();
    out.push_back(s);
  }
  return out;
}

namespace {
herr_t scale_name(hid_t, unsigned, hid_t scale, void* data) {
  char buf[256] = {0};
  if (H5DSget_scale_name(scale, buf, sizeof buf) > 0) {
    *static_cast<std::string*>(data) = buf;
  } else {
    const ssize_t n = H5Iget_name(scale, buf, sizeof buf);
    std::string s = n > 0 ? std::string(buf) : "";
    if (!s.empty() && s[0] == '/') s.erase(0, 1);
    *static_cast<std::string*>(data) = s;
  }
  return 1;  // the first scale
}
}  // namespace

std::vector<std::string> H5Reader::dimension_names(const std::string& name) const {
  if (!has(name)) throw InputError(impl_->path + ": dataset " + name + " is missing");
  Hid ds(H5Dopen2(impl_->file, name.c_str(), H5P_DEFAULT), H5Dclose);
  Hid space(H5Dget_space(ds.id), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.id);
  std::vector<std::string> out(std::max(rank, 0));
  for (int d = 0; d < rank; ++d) {
    std::string n;
    if (H5DSget_num_scales(ds.id, static_cast<unsigned>(d)) > 0)
      H5DSiterate_scales(ds.id, static_cast<unsigned>(d), nullptr, &scale_name, &n);
    // netCDF-4 names a dimension scale "This is a netCDF dimension but not a netCDF variable."
    // when it has no coordinate variable; fall back to the scale dataset's own name then.
    out[d] = n;
  }
  return out;
}

}  // namespace bs::hydrodb
