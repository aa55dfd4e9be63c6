#include "core/io/h5_node.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <string>

#include "core/io/project.hpp"

namespace shellsph::h5 {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
static_assert(sizeof(std::array<double, 2>) == 2 * sizeof(double), "packed pairs");

Id& Id::operator=(Id&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = -1;
  }
  return *this;
}

void Id::reset() {
  if (id_ >= 0 && close_) close_(id_);
  id_ = -1;
}

void silence_errors() {
  static std::once_flag once;
  std::call_once(once, [] { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); });
}

std::string numbered(std::size_t k) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%05zu", k);
  return buf;
}

namespace {

herr_t close_group(hid_t id) {
  return H5Gclose(id);
}
herr_t close_dataset(hid_t id) {
  return H5Dclose(id);
}
herr_t close_space(hid_t id) {
  return H5Sclose(id);
}
herr_t close_type(hid_t id) {
  return H5Tclose(id);
}
herr_t close_attr(hid_t id) {
  return H5Aclose(id);
}

// Strings are stored fixed-length (size = longest + 1, NUL padded), never variable-length:
// reading variable-length strings goes through HDF5's global heap, which crashes inside the
// library on some damaged files; fixed-length strings are plain bytes.
Id fixed_string_type(std::size_t size) {
  Id t(H5Tcopy(H5T_C_S1), close_type);
  H5Tset_size(t.get(), std::max<std::size_t>(size, 1));
  H5Tset_strpad(t.get(), H5T_STR_NULLPAD);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  return t;
}

// n strings of `width` bytes each -> std::strings (up to the first NUL of each).
std::vector<std::string> split_fixed(const std::vector<char>& bytes, std::size_t width) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k + width <= bytes.size(); k += width) {
    const char* p = bytes.data() + k;
    out.emplace_back(p, std::find(p, p + width, '\0'));
  }
  return out;
}

std::vector<char> pack_fixed(const std::vector<std::string>& v, std::size_t& width) {
  width = 1;
  for (const std::string& x : v) width = std::max(width, x.size() + 1);
  std::vector<char> bytes(v.size() * width, '\0');
  for (std::size_t k = 0; k < v.size(); ++k)
    std::copy(v[k].begin(), v[k].end(), bytes.begin() + k * width);
  return bytes;
}

hsize_t product(const std::vector<hsize_t>& dims, std::size_t from = 0) {
  hsize_t n = 1;
  for (std::size_t k = from; k < dims.size(); ++k) n *= dims[k];
  return n;
}

}  // namespace

std::string Node::where(const std::string& name) const {
  return (path_ == "/" ? "" : path_) + "/" + name;
}

void Node::fail(const std::string& name, const std::string& why) const {
  throw ProjectError(file_ + ": " + (name.empty() ? path_ : where(name)) + ": " + why);
}

// Links and attributes stay in the object headers ("compact" storage), not in "dense"
// storage: the 1.10 format checksums object headers and
// B-trees, but dense storage keeps the links or attributes in fractal-heap blocks that have no
// checksum, so damage there reached HDF5's decoder (fuzz_project_reader, issue 19: a copied
// byte range in the frame group's heap crashed HDF5 1.10.8 inside H5Literate, freeing a
// pointer read from the file). With every metadata byte under a checksum a damaged file is
// refused by HDF5's own checks. Applied to the root group (file creation list), every group
// and every dataset (attributes). Attributes: up to HDF5's limit of 65535 per object (a few
// are used). Links: up to kMaxCompactLinks per group; beyond, a group goes dense after all:
// a compact group is a list searched link by link, so writing and opening n frames took time
// quadratic in n (reliability_project, opening 500 / 2000 frames: ratio 8.7 against 4 for a
// linear cost). Static runs keep at most about 100 frames, the shipped dynamic ones about 50.
void keep_compact(hid_t create_list, bool links) {
  constexpr unsigned kMaxCompact = 65535;     // H5Pset_*_phase_change: at most 65535
  constexpr unsigned kMaxCompactLinks = 256;  // see above
  if (links && H5Pset_link_phase_change(create_list, kMaxCompactLinks, kMaxCompactLinks) < 0)
    throw std::runtime_error("HDF5: cannot set the link storage of a group");
  if (H5Pset_attr_phase_change(create_list, kMaxCompact, kMaxCompact) < 0)
    throw std::runtime_error("HDF5: cannot set the attribute storage");
}

Node Node::create_group(const std::string& name) {
  Node child(-1, file_, where(name));
  Id create(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
  keep_compact(create.get(), true);
  child.owned_ =
      Id(H5Gcreate2(id_, name.c_str(), H5P_DEFAULT, create.get(), H5P_DEFAULT), close_group);
  if (child.owned_.get() < 0) fail(name, "cannot create the group");
  child.id_ = child.owned_.get();
  if (recorded_) {
    auto& slot = recorded_->children[name];
    slot = std::make_unique<Recorder::Object>();
    child.recorded_ = slot.get();
  }
  return child;
}

bool Node::has(const std::string& name) const {
  return H5Lexists(id_, name.c_str(), H5P_DEFAULT) > 0;
}

Node Node::open_group(const std::string& name) const {
  if (!has(name)) fail(name, "missing (not a ShellSPH project, or damaged)");
  Node child(-1, file_, where(name));
  child.owned_ = Id(H5Gopen2(id_, name.c_str(), H5P_DEFAULT), close_group);
  if (child.owned_.get() < 0) fail(name, "is not a readable group (damaged file?)");
  child.id_ = child.owned_.get();
  return child;
}

namespace {

herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* names) {
  try {
    static_cast<std::vector<std::string>*>(names)->emplace_back(name);
  } catch (...) {  // no exception crosses HDF5's C frames
    return -1;
  }
  return 0;
}

}  // namespace

// One pass over the links (H5Literate). Asking for the k-th name (H5Lget_name_by_idx) for
// every k made opening a project quadratic in its frame count: HDF5 builds the name index of
// the group again at each call.
std::vector<std::string> Node::children() const {
  std::vector<std::string> names;
  hsize_t next = 0;
  if (H5Literate(id_, H5_INDEX_NAME, H5_ITER_INC, &next, collect_name, &names) < 0)
    fail("", "cannot list the group (damaged file?)");
  std::sort(names.begin(), names.end());
  return names;
}

namespace {

struct Link {
  std::string name;
  haddr_t address = HADDR_UNDEF;  // hard links only
};

herr_t collect_link(hid_t, const char* name, const H5L_info_t* info, void* links) {
  try {
    static_cast<std::vector<Link>*>(links)->push_back(
        {name, info->type == H5L_TYPE_HARD ? info->u.address : HADDR_UNDEF});
  } catch (...) {  // no exception crosses HDF5's C frames
    return -1;
  }
  return 0;
}

}  // namespace

std::vector<Node> Node::child_groups() const {
  std::vector<Link> links;
  hsize_t next = 0;
  if (H5Literate(id_, H5_INDEX_NAME, H5_ITER_INC, &next, collect_link, &links) < 0)
    fail("", "cannot list the group (damaged file?)");
  std::sort(links.begin(), links.end(),
            [](const Link& a, const Link& b) { return a.name < b.name; });
  std::vector<Node> out;
  out.reserve(links.size());
  for (const Link& l : links) {
    Node child(-1, file_, where(l.name));
    if (l.address != HADDR_UNDEF) child.owned_ = Id(H5Oopen_by_addr(id_, l.address), H5Oclose);
    if (child.owned_.get() < 0 || H5Iget_type(child.owned_.get()) != H5I_GROUP)
      fail(l.name, "is not a readable group (damaged file?)");
    child.id_ = child.owned_.get();
    out.push_back(std::move(child));
  }
  return out;
}

// ---- the digest's items ------------------------------------------------------------------
// What content_digest adds for each thing stored, in one place for the walk over a file and for
// a save's record of what it wrote (Recorder). A sink takes bytes: the digest itself, or the
// record's byte string.

namespace {

class Fnv1a {
 public:
  void add(const void* data, std::size_t size) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < size; ++k) h_ = (h_ ^ b[k]) * 1099511628211ull;
  }
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
    return buf;
  }

 private:
  std::uint64_t h_ = 14695981039346656037ull;
};

struct ByteSink {
  std::string& bytes;
  void add(const void* data, std::size_t size) {
    bytes.append(static_cast<const char*>(data), size);
  }
};

template <class Sink>
void put(Sink& d, const std::string& s) {
  d.add(s.c_str(), s.size() + 1);  // with its NUL: no run-on
}
template <class Sink>
void put(Sink& d, std::uint64_t v) {
  d.add(&v, sizeof v);
}
// A type's class and size.
template <class Sink>
void put_type(Sink& d, H5T_class_t cls, std::size_t size) {
  put(d, static_cast<std::uint64_t>(cls));
  put(d, static_cast<std::uint64_t>(size));
}
// An object's path (relative to the root, "." for it) and kind, before its attributes.
template <class Sink>
void put_object(Sink& d, const std::string& path, H5O_type_t type) {
  put(d, path);
  put(d, static_cast<std::uint64_t>(type));
}
// After an attribute's name: its element count and type, then its bytes (plain values).
template <class Sink>
void put_attribute_head(Sink& d, std::uint64_t n, H5T_class_t cls, std::size_t size) {
  put(d, n);
  put_type(d, cls, size);
}
// A dataset's shape and type, then its bytes (plain values).
template <class Sink>
void put_dataset_head(Sink& d, const std::vector<hsize_t>& dims, H5T_class_t cls,
                      std::size_t size) {
  put(d, static_cast<std::uint64_t>(dims.size()));
  for (hsize_t n : dims) put(d, static_cast<std::uint64_t>(n));
  put_type(d, cls, size);
}

}  // namespace

// ---- writing ------------------------------------------------------------------------------

namespace {

void write_raw(Node& node, const std::string& name, hid_t memtype, const void* data,
               const std::vector<hsize_t>& dims) {
  Id space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), close_space);
  // One chunk per dataset with a Fletcher-32 checksum, so that damaged data are detected on
  // reading instead of returning wrong numbers (empty datasets cannot be chunked).
  Id create(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  keep_compact(create.get(), false);
  if (product(dims) > 0) {
    H5Pset_chunk(create.get(), static_cast<int>(dims.size()), dims.data());
    H5Pset_fletcher32(create.get());
  }
  Id set(H5Dcreate2(node.id(), name.c_str(), memtype, space.get(), H5P_DEFAULT, create.get(),
                    H5P_DEFAULT),
         close_dataset);
  if (space.get() < 0 || set.get() < 0) node.fail(name, "cannot create the dataset");
  if (product(dims) > 0 && H5Dwrite(set.get(), memtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    node.fail(name, "cannot write the dataset (disk full?)");
  node.record_dataset(name, memtype, data, dims);
}

}  // namespace

void Node::record_dataset(const std::string& name, hid_t type, const void* data,
                          const std::vector<hsize_t>& dims) {
  if (!recorded_) return;
  auto& slot = recorded_->children[name];
  slot = std::make_unique<Recorder::Object>();
  slot->dataset = true;
  ByteSink d{slot->body};
  const std::size_t size = H5Tget_size(type);
  put_dataset_head(d, dims, H5Tget_class(type), size);
  if (product(dims) > 0) d.add(data, product(dims) * size);
}

void Node::record_attribute(const std::string& name, hid_t type, const void* data) {
  if (!recorded_) return;
  ByteSink d{recorded_->attributes[name]};
  const std::size_t size = H5Tget_size(type);
  put_attribute_head(d, 1, H5Tget_class(type), size);
  d.add(data, size);
}

void Node::write_doubles(const std::string& name, const double* data, std::vector<hsize_t> dims) {
  const hsize_t n = product(dims), row = std::max<hsize_t>(1, product(dims, 1));
  for (hsize_t k = 0; k < n; ++k)
    if (!std::isfinite(data[k]))
      fail(name, "non-finite value (" + std::to_string(data[k]) + ") in row " +
                     std::to_string(k / row) + "; a project never stores NaN or Inf");
  write_raw(*this, name, H5T_NATIVE_DOUBLE, data, dims);
}

void Node::write(const std::string& name, const std::vector<double>& v) {
  write_doubles(name, v.data(), {v.size()});
}
void Node::write(const std::string& name, const std::vector<Vec3>& v) {
  write_doubles(name, v.empty() ? nullptr : v[0].data(), {v.size(), 3});
}
void Node::write(const std::string& name, const std::vector<std::array<double, 2>>& v) {
  write_doubles(name, v.empty() ? nullptr : v[0].data(), {v.size(), 2});
}
void Node::write(const std::string& name, const std::vector<int>& v, hsize_t cols) {
  std::vector<hsize_t> dims{v.size() / cols};
  if (cols > 1) dims.push_back(cols);
  write_raw(*this, name, H5T_NATIVE_INT, v.data(), dims);
}
void Node::write(const std::string& name, const std::vector<long>& v) {
  write_raw(*this, name, H5T_NATIVE_LONG, v.data(), {v.size()});
}
void Node::write(const std::string& name, const std::vector<std::string>& v) {
  std::size_t width = 1;
  const std::vector<char> bytes = pack_fixed(v, width);
  write_raw(*this, name, fixed_string_type(width).get(), bytes.data(), {v.size()});
}

void Node::write_text(const std::string& name, const std::string& text) {
  write(name, std::vector<std::string>{text});
}

// ---- reading ------------------------------------------------------------------------------

namespace {

// A damaged header can claim any shape: the `bytes` a dataset claims must fit in what it
// stores, and that in the file.
void check_stored(const Node& node, const std::string& name, hid_t set, hsize_t bytes) {
  hsize_t file_size = 0;
  {
    Id file(H5Iget_file_id(set), H5Fclose);
    if (file.get() < 0 || H5Fget_filesize(file.get(), &file_size) < 0)
      node.fail(name, "cannot size the file");
  }
  const hsize_t stored = H5Dget_storage_size(set);
  if (bytes > stored || stored > file_size)
    node.fail(name, "claims " + std::to_string(bytes) + " bytes but stores " +
                        std::to_string(stored) + " (truncated or damaged file)");
}

// Opens a dataset and checks its type class and shape: rank = 1 + trailing.size(), trailing
// dimensions as given.
Id open_checked(const Node& node, const std::string& name, H5T_class_t cls,
                const std::vector<hsize_t>& trailing, std::vector<hsize_t>& dims) {
  if (!node.has(name)) node.fail(name, "missing (not a ShellSPH project, or damaged)");
  Id set(H5Dopen2(node.id(), name.c_str(), H5P_DEFAULT), close_dataset);
  if (set.get() < 0) node.fail(name, "is not a readable dataset (damaged file?)");
  Id type(H5Dget_type(set.get()), close_type);
  if (type.get() < 0 || H5Tget_class(type.get()) != cls)
    node.fail(name,
              std::string("has the wrong type; expected ") + (cls == H5T_FLOAT ? "floating point"
                                                              : cls == H5T_INTEGER ? "integers"
                                                                                   : "strings"));
  Id space(H5Dget_space(set.get()), close_space);
  const int rank = space.get() < 0 ? -1 : H5Sget_simple_extent_ndims(space.get());
  if (rank != static_cast<int>(trailing.size()) + 1)
    node.fail(name, "has rank " + std::to_string(rank) + "; expected " +
                        std::to_string(trailing.size() + 1));
  dims.assign(rank, 0);
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  for (std::size_t k = 0; k < trailing.size(); ++k)
    if (dims[k + 1] != trailing[k])
      node.fail(name, "has " + std::to_string(dims[k + 1]) + " columns; expected " +
                          std::to_string(trailing[k]));
  check_stored(node, name, set.get(), product(dims) * H5Tget_size(type.get()));
  return set;
}

template <class T>
std::vector<T> read_numbers(const Node& node, const std::string& name, H5T_class_t cls,
                            hid_t memtype, const std::vector<hsize_t>& trailing,
                            std::vector<hsize_t>* shape) {
  std::vector<hsize_t> dims;
  Id set = open_checked(node, name, cls, trailing, dims);
  std::vector<T> data(product(dims));
  if (!data.empty() && H5Dread(set.get(), memtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
    node.fail(name, "cannot be read (truncated or damaged file)");
  if (shape) *shape = dims;
  return data;
}

}  // namespace

std::vector<double> Node::read_doubles(const std::string& name, std::vector<hsize_t> trailing,
                                       std::vector<hsize_t>* dims) const {
  std::vector<double> v =
      read_numbers<double>(*this, name, H5T_FLOAT, H5T_NATIVE_DOUBLE, trailing, dims);
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k])) fail(name, "holds a non-finite value (damaged file?)");
  return v;
}

std::vector<double> Node::read_scalars(const std::string& name) const {
  return read_doubles(name, {});
}

std::vector<Vec3> Node::read_vec3(const std::string& name) const {
  const std::vector<double> flat = read_doubles(name, {3});
  std::vector<Vec3> v(flat.size() / 3);
  std::copy(flat.begin(), flat.end(), v.empty() ? nullptr : v[0].data());
  return v;
}

std::vector<std::array<double, 2>> Node::read_vec2(const std::string& name) const {
  const std::vector<double> flat = read_doubles(name, {2});
  std::vector<std::array<double, 2>> v(flat.size() / 2);
  std::copy(flat.begin(), flat.end(), v.empty() ? nullptr : v[0].data());
  return v;
}

std::vector<int> Node::read_ints(const std::string& name, hsize_t cols) const {
  std::vector<hsize_t> trailing;
  if (cols > 1) trailing.push_back(cols);
  return read_numbers<int>(*this, name, H5T_INTEGER, H5T_NATIVE_INT, trailing, nullptr);
}

std::vector<long> Node::read_longs(const std::string& name) const {
  return read_numbers<long>(*this, name, H5T_INTEGER, H5T_NATIVE_LONG, {}, nullptr);
}

std::vector<std::string> Node::read_strings(const std::string& name) const {
  std::vector<hsize_t> dims;
  Id set = open_checked(*this, name, H5T_STRING, {}, dims);
  Id ftype(H5Dget_type(set.get()), close_type);
  if (H5Tis_variable_str(ftype.get()) != 0)
    fail(name, "has the wrong type; expected fixed-length strings");
  const std::size_t width = H5Tget_size(ftype.get());
  std::vector<char> bytes(dims[0] * width);
  if (!bytes.empty() && H5Dread(set.get(), fixed_string_type(width).get(), H5S_ALL, H5S_ALL,
                                H5P_DEFAULT, bytes.data()) < 0)
    fail(name, "cannot be read (truncated or damaged file)");
  return split_fixed(bytes, width);
}

std::string Node::read_text(const std::string& name) const {
  const std::vector<std::string> v = read_strings(name);
  if (v.size() != 1) fail(name, "is not a single text");
  return v[0];
}

// ---- attributes ---------------------------------------------------------------------------

namespace {

void write_attr(Node& node, const std::string& name, hid_t type, const void* data) {
  Id space(H5Screate(H5S_SCALAR), close_space);
  Id a(H5Acreate2(node.id(), name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
       close_attr);
  if (a.get() < 0 || H5Awrite(a.get(), type, data) < 0)
    node.fail("@" + name, "cannot write the attribute");
  node.record_attribute(name, type, data);  // a scalar: one element
}

Id open_attr(const Node& node, const std::string& name, H5T_class_t cls) {
  if (!node.has_attr(name)) node.fail("@" + name, "missing attribute (not a ShellSPH project?)");
  Id a(H5Aopen(node.id(), name.c_str(), H5P_DEFAULT), close_attr);
  Id type(a.get() < 0 ? -1 : H5Aget_type(a.get()), close_type);
  Id space(a.get() < 0 ? -1 : H5Aget_space(a.get()), close_space);
  if (type.get() < 0 || H5Tget_class(type.get()) != cls ||
      H5Sget_simple_extent_npoints(space.get()) != 1)
    node.fail("@" + name, "attribute of the wrong type");
  return a;
}

}  // namespace

void Node::attr(const std::string& name, double v) {
  if (!std::isfinite(v)) fail("@" + name, "non-finite value; a project never stores NaN or Inf");
  write_attr(*this, name, H5T_NATIVE_DOUBLE, &v);
}
void Node::attr(const std::string& name, long v) {
  write_attr(*this, name, H5T_NATIVE_LONG, &v);
}
void Node::attr(const std::string& name, const std::string& v) {
  std::vector<char> bytes(v.begin(), v.end());
  bytes.push_back('\0');
  write_attr(*this, name, fixed_string_type(bytes.size()).get(), bytes.data());
}

bool Node::has_attr(const std::string& name) const {
  return H5Aexists(id_, name.c_str()) > 0;
}

double Node::attr_double(const std::string& name) const {
  Id a = open_attr(*this, name, H5T_FLOAT);
  double v = 0;
  if (H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v) < 0 || !std::isfinite(v))
    fail("@" + name, "unreadable attribute");
  return v;
}

long Node::attr_long(const std::string& name) const {
  Id a = open_attr(*this, name, H5T_INTEGER);
  long v = 0;
  if (H5Aread(a.get(), H5T_NATIVE_LONG, &v) < 0) fail("@" + name, "unreadable attribute");
  return v;
}

std::string Node::attr_string(const std::string& name) const {
  Id a = open_attr(*this, name, H5T_STRING);
  Id ftype(H5Aget_type(a.get()), close_type);
  if (H5Tis_variable_str(ftype.get()) != 0) fail("@" + name, "attribute of the wrong type");
  const std::size_t width = H5Tget_size(ftype.get());
  if (width > (1u << 24)) fail("@" + name, "damaged attribute");
  std::vector<char> bytes(width);
  if (H5Aread(a.get(), fixed_string_type(width).get(), bytes.data()) < 0)
    fail("@" + name, "unreadable attribute");
  return split_fixed(bytes, width).at(0);
}

// ---- content digest ----------------------------------------------------------------------

namespace {

// The state of one walk over the file. HDF5 calls back from C: no exception may cross it, so
// a failure is kept in `error` and the walk stopped.
struct DigestWalk {
  const Node& root;
  Fnv1a digest;
  bool at_root = false;
  std::string error;
  std::vector<char> buffer;
};

// True when a type's bytes are plain values (not variable-length data, whose bytes are
// pointers; a project never stores those).
bool plain(hid_t type) {
  return type >= 0 && H5Tget_class(type) != H5T_VLEN && H5Tis_variable_str(type) == 0;
}

herr_t add_attribute(hid_t location, const char* name, const H5A_info_t*, void* data) {
  auto& w = *static_cast<DigestWalk*>(data);
  if (w.at_root && std::string(name) == kDigestAttribute) return 0;
  put(w.digest, std::string(name));
  Id a(H5Aopen(location, name, H5P_DEFAULT), close_attr);
  Id type(a.get() < 0 ? -1 : H5Aget_type(a.get()), close_type);
  Id space(a.get() < 0 ? -1 : H5Aget_space(a.get()), close_space);
  const hssize_t n = space.get() < 0 ? -1 : H5Sget_simple_extent_npoints(space.get());
  if (type.get() < 0 || n < 0) {
    w.error = "attribute '" + std::string(name) + "' is not readable (damaged file?)";
    return -1;
  }
  put_attribute_head(w.digest, static_cast<std::uint64_t>(n), H5Tget_class(type.get()),
                     H5Tget_size(type.get()));
  if (!plain(type.get())) return 0;
  const hsize_t bytes = static_cast<hsize_t>(n) * H5Tget_size(type.get());
  if (bytes > (hsize_t(1) << 24)) {
    w.error = "attribute '" + std::string(name) + "' claims " + std::to_string(bytes) +
              " bytes (damaged file)";
    return -1;
  }
  w.buffer.assign(bytes, '\0');
  if (bytes > 0 && H5Aread(a.get(), type.get(), w.buffer.data()) < 0) {
    w.error = "attribute '" + std::string(name) + "' cannot be read (damaged file?)";
    return -1;
  }
  w.digest.add(w.buffer.data(), w.buffer.size());
  return 0;
}

void add_dataset(DigestWalk& w, hid_t set, const std::string& name) {
  Id type(H5Dget_type(set), close_type);
  Id space(H5Dget_space(set), close_space);
  const int rank = space.get() < 0 ? -1 : H5Sget_simple_extent_ndims(space.get());
  if (type.get() < 0 || rank < 0) w.root.fail(name, "is not a readable dataset (damaged file?)");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  put_dataset_head(w.digest, dims, H5Tget_class(type.get()), H5Tget_size(type.get()));
  if (!plain(type.get())) return;
  const hsize_t bytes = product(dims) * H5Tget_size(type.get());
  check_stored(w.root, name, set, bytes);
  w.buffer.assign(bytes, '\0');
  if (bytes > 0 && H5Dread(set, type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, w.buffer.data()) < 0)
    w.root.fail(name, "cannot be read (truncated or damaged file)");
  w.digest.add(w.buffer.data(), w.buffer.size());
}

herr_t add_object(hid_t parent, const char* name, const H5O_info_t* info, void* data) {
  auto& w = *static_cast<DigestWalk*>(data);
  const std::string path(name);
  try {
    put_object(w.digest, path, info->type);
    Id object(H5Oopen(parent, name, H5P_DEFAULT), H5Oclose);
    if (object.get() < 0) w.root.fail(path, "cannot be opened (damaged file?)");
    w.at_root = path == ".";
    if (H5Aiterate2(object.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr, add_attribute, &w) < 0) {
      if (w.error.empty()) w.error = "its attributes cannot be listed (damaged file?)";
      w.error = w.root.where(path == "." ? "" : path) + ": " + w.error;
      return -1;
    }
    if (info->type == H5O_TYPE_DATASET) add_dataset(w, object.get(), path);
  } catch (const ProjectError& e) {
    w.error = e.what();
    return -1;
  } catch (const std::bad_alloc&) {
    w.error = w.root.where(path) + ": claims more data than can be held (damaged file)";
    return -1;
  }
  return 0;
}

}  // namespace

std::string content_digest(const Node& root) {
  DigestWalk w{root, {}, false, {}, {}};
  if (H5Ovisit2(root.id(), H5_INDEX_NAME, H5_ITER_INC, add_object, &w, H5O_INFO_BASIC) < 0) {
    if (w.error.empty()) root.fail("", "cannot walk the file's objects (damaged file?)");
    // ProjectError messages start with the file; attribute failures are completed here.
    throw ProjectError(w.error.rfind(root.file(), 0) == 0 ? w.error : root.file() + ": " + w.error);
  }
  return w.digest.hex();
}

namespace {

// The walk of content_digest over a record: the object, its attributes by name, a dataset's
// body, then its children by name, depth first (H5Ovisit2's order by name; HDF5 orders names
// as strcmp does, std::map as std::string, both by unsigned bytes).
void add_recorded(Fnv1a& d, const Recorder::Object& o, const std::string& path) {
  put_object(d, path, o.dataset ? H5O_TYPE_DATASET : H5O_TYPE_GROUP);
  for (const auto& [name, bytes] : o.attributes) {
    if (path == "." && name == kDigestAttribute) continue;
    put(d, name);
    d.add(bytes.data(), bytes.size());
  }
  if (o.dataset) d.add(o.body.data(), o.body.size());
  for (const auto& [name, child] : o.children)
    add_recorded(d, *child, path == "." ? name : path + "/" + name);
}

}  // namespace

std::string recorded_digest(const Recorder& r) {
  Fnv1a d;
  add_recorded(d, r.root, ".");
  return d.hex();
}

}  // namespace shellsph::h5
