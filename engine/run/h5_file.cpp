// HDF5 files written atomically; see h5_file.hpp.
#include "run/h5_file.hpp"

#include <hdf5.h>
#include <hdf5_hl.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "hydrodb/h5_arrays.hpp"

namespace bs::run {

namespace {

// An HDF5 identifier closed on scope exit.
class Hid {
 public:
  Hid(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Hid() { reset(); }
  Hid(Hid&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Hid(const Hid&) = delete;
  Hid& operator=(const Hid&) = delete;
  hid_t get() const { return id_; }
  herr_t reset() {
    herr_t r = 0;
    if (id_ >= 0) r = close_(id_);
    id_ = -1;
    return r;
  }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

herr_t collect(unsigned n, const H5E_error2_t* e, void* out) {
  auto* s = static_cast<std::string*>(out);
  if (n == 0 && e->desc) *s = e->desc;
  return 0;
}

// The innermost message of HDF5's error stack (printing is switched off).
std::string h5_message() {
  std::string s;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collect, &s);
  H5Eclear2(H5E_DEFAULT);
  return s.empty() ? std::string("HDF5 error") : s;
}

void quiet() {
  static const bool once = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)once;
}

Hid string_type() {
  Hid t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t.get(), H5T_VARIABLE);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  return t;
}

constexpr std::size_t kChunk = 4096;

}  // namespace

struct H5File::Impl {
  std::string path;
  hid_t file = -1;
  std::vector<hid_t> growing;  // open datasets of growing()
  std::vector<hsize_t> sizes;

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path + ": HDF5 write failed: " + what + " (" + h5_message() + ")");
  }
  hid_t check(hid_t id, const std::string& what) const {
    if (id < 0) fail(what);
    return id;
  }
  void ok(herr_t r, const std::string& what) const {
    if (r < 0) fail(what);
  }
  // Object creation properties: no modification times (same content, same bytes).
  Hid dataset_props(std::size_t chunk) const {
    Hid p(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    H5Pset_obj_track_times(p.get(), 0);
    if (chunk > 0) {
      const hsize_t c = chunk;
      H5Pset_chunk(p.get(), 1, &c);
      H5Pset_shuffle(p.get());
      H5Pset_deflate(p.get(), 6);
    }
    return p;
  }
  void describe(hid_t obj, const std::string& units, const std::string& description) const {
    put_string(obj, "units", units);
    put_string(obj, "description", description);
    put_string(obj, "long_name", description);  // the CF name of the same text
  }
  void put_string(hid_t obj, const std::string& name, const std::string& value) const {
    Hid type = string_type();
    Hid space(H5Screate(H5S_SCALAR), H5Sclose);
    Hid a(check(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                "attribute " + name),
          H5Aclose);
    const char* p = value.c_str();
    ok(H5Awrite(a.get(), type.get(), &p), "attribute " + name);
  }
};

H5File::H5File(std::string path) : path_(std::move(path)), impl_(std::make_unique<Impl>()) {
  quiet();
  impl_->path = path_;
  Hid fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  H5Pset_obj_track_times(fcpl.get(), 0);
  H5Pset_link_creation_order(fcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  // Built in memory (the core driver without a backing store) and written by commit() through
  // AtomicFile: HDF5 never writes to the disk itself, so a full disk is an ordinary write error
  // (HDF5 1.10 crashes at exit after a failed close of a file on disk), no file lock is taken
  // (cluster file systems often refuse flock), and a killed run leaves no HDF5 temporary.
  Hid fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_core(fapl.get(), 1 << 20, false);
  impl_->file = H5Fcreate(path_.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get());
  if (impl_->file < 0) throw InputError(path_ + ": cannot write (" + h5_message() + ")");
}

H5File::~H5File() {
  if (impl_->file < 0) return;
  for (hid_t d : impl_->growing) H5Dclose(d);
  H5Fclose(impl_->file);
}

void H5File::group(const std::string& name) {
  Hid gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
  H5Pset_obj_track_times(gcpl.get(), 0);
  H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  Hid g(impl_->check(H5Gcreate2(impl_->file, name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT),
                     "group " + name),
        H5Gclose);
}

void H5File::attribute(const std::string& object, const std::string& name,
                       const std::string& value) {
  Hid o(impl_->check(H5Oopen(impl_->file, object.c_str(), H5P_DEFAULT), object), H5Oclose);
  impl_->put_string(o.get(), name, value);
}

void H5File::attribute(const std::string& object, const std::string& name,
                       const std::vector<std::string>& values) {
  Hid o(impl_->check(H5Oopen(impl_->file, object.c_str(), H5P_DEFAULT), object), H5Oclose);
  Hid type = string_type();
  const hsize_t n = values.size();
  Hid space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Hid a(impl_->check(
            H5Acreate2(o.get(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
            "attribute " + name),
        H5Aclose);
  std::vector<const char*> p;
  for (const auto& v : values) p.push_back(v.c_str());
  if (n) impl_->ok(H5Awrite(a.get(), type.get(), p.data()), "attribute " + name);
}

void H5File::attribute(const std::string& object, const std::string& name, double value) {
  Hid o(impl_->check(H5Oopen(impl_->file, object.c_str(), H5P_DEFAULT), object), H5Oclose);
  Hid space(H5Screate(H5S_SCALAR), H5Sclose);
  Hid a(impl_->check(H5Acreate2(o.get(), name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                H5P_DEFAULT),
                     "attribute " + name),
        H5Aclose);
  impl_->ok(H5Awrite(a.get(), H5T_NATIVE_DOUBLE, &value), "attribute " + name);
}

void H5File::column(const std::string& name, const std::vector<double>& values,
                    const std::string& units, const std::string& description) {
  const hsize_t n = values.size();
  Hid space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Hid dcpl = impl_->dataset_props(n ? std::min<std::size_t>(n, kChunk) : 0);
  Hid d(impl_->check(H5Dcreate2(impl_->file, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                dcpl.get(), H5P_DEFAULT),
                     "dataset " + name),
        H5Dclose);
  if (n)
    impl_->ok(H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
              "dataset " + name);
  impl_->describe(d.get(), units, description);
}

void H5File::column(const std::string& name, const std::vector<std::string>& values,
                    const std::string& units, const std::string& description) {
  const hsize_t n = values.size();
  Hid type = string_type();
  Hid space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Hid dcpl = impl_->dataset_props(0);
  Hid d(impl_->check(H5Dcreate2(impl_->file, name.c_str(), type.get(), space.get(), H5P_DEFAULT,
                                dcpl.get(), H5P_DEFAULT),
                     "dataset " + name),
        H5Dclose);
  std::vector<const char*> p;
  for (const auto& v : values) p.push_back(v.c_str());
  if (n)
    impl_->ok(H5Dwrite(d.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()),
              "dataset " + name);
  impl_->describe(d.get(), units, description);
}

void H5File::scalar(const std::string& name, double value, const std::string& units,
                    const std::string& description) {
  Hid space(H5Screate(H5S_SCALAR), H5Sclose);
  Hid dcpl = impl_->dataset_props(0);
  Hid d(impl_->check(H5Dcreate2(impl_->file, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                dcpl.get(), H5P_DEFAULT),
                     "dataset " + name),
        H5Dclose);
  impl_->ok(H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value),
            "dataset " + name);
  impl_->describe(d.get(), units, description);
}

void H5File::scalar(const std::string& name, const std::string& value, const std::string& units,
                    const std::string& description) {
  Hid type = string_type();
  Hid space(H5Screate(H5S_SCALAR), H5Sclose);
  Hid dcpl = impl_->dataset_props(0);
  Hid d(impl_->check(H5Dcreate2(impl_->file, name.c_str(), type.get(), space.get(), H5P_DEFAULT,
                                dcpl.get(), H5P_DEFAULT),
                     "dataset " + name),
        H5Dclose);
  const char* p = value.c_str();
  impl_->ok(H5Dwrite(d.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &p), "dataset " + name);
  impl_->describe(d.get(), units, description);
}

int H5File::growing(const std::string& name, const std::string& units,
                    const std::string& description, std::size_t chunk) {
  const hsize_t zero = 0, unlimited = H5S_UNLIMITED;
  Hid space(H5Screate_simple(1, &zero, &unlimited), H5Sclose);
  Hid dcpl = impl_->dataset_props(std::max<std::size_t>(chunk, 1));
  const hid_t d = impl_->check(H5Dcreate2(impl_->file, name.c_str(), H5T_IEEE_F64LE, space.get(),
                                          H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                               "dataset " + name);
  impl_->growing.push_back(d);
  impl_->sizes.push_back(0);
  impl_->describe(d, units, description);
  return static_cast<int>(impl_->growing.size()) - 1;
}

void H5File::append(int growing_id, const double* values, std::size_t n) {
  if (n == 0) return;
  const hid_t d = impl_->growing.at(static_cast<std::size_t>(growing_id));
  hsize_t& size = impl_->sizes[static_cast<std::size_t>(growing_id)];
  const hsize_t start = size, count = n, total = size + n;
  impl_->ok(H5Dset_extent(d, &total), "extend dataset");
  Hid fspace(impl_->check(H5Dget_space(d), "dataset space"), H5Sclose);
  impl_->ok(H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, &start, nullptr, &count, nullptr),
            "select");
  Hid mspace(H5Screate_simple(1, &count, nullptr), H5Sclose);
  impl_->ok(H5Dwrite(d, H5T_NATIVE_DOUBLE, mspace.get(), fspace.get(), H5P_DEFAULT, values),
            "write");
  size = total;
}

void H5File::dimension_scale(const std::string& scale, const std::string& dim_name) {
  Hid d(impl_->check(H5Dopen2(impl_->file, scale.c_str(), H5P_DEFAULT), scale), H5Dclose);
  impl_->check(H5DSset_scale(d.get(), dim_name.c_str()), scale + " (dimension scale)");
}

void H5File::attach_scale(const std::string& dataset, const std::string& scale) {
  Hid d(impl_->check(H5Dopen2(impl_->file, dataset.c_str(), H5P_DEFAULT), dataset), H5Dclose);
  Hid s(impl_->check(H5Dopen2(impl_->file, scale.c_str(), H5P_DEFAULT), scale), H5Dclose);
  impl_->check(H5DSattach_scale(d.get(), s.get(), 0), dataset + " (attach " + scale + ")");
}

void H5File::hard_link(const std::string& target, const std::string& link) {
  impl_->check(H5Lcreate_hard(impl_->file, target.c_str(), impl_->file, link.c_str(), H5P_DEFAULT,
                              H5P_DEFAULT),
               link);
}

void H5File::commit() {
  if (impl_->file < 0) return;
  bool ok = true;
  for (hid_t d : impl_->growing) ok = H5Dclose(d) >= 0 && ok;
  impl_->growing.clear();
  if (ok) {
    ok = hydrodb::commit_memory_file(impl_->file, path_);
  } else {
    H5Fclose(impl_->file);
  }
  impl_->file = -1;
  if (!ok) throw InputError(path_ + ": HDF5 write failed (" + h5_message() + ")");
}

}  // namespace bs::run
