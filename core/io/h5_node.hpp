#pragma once
// A thin layer over the HDF5 C API for the project file (internal to core/io): a group with
// its path, typed array and attribute read/write, every failure a ProjectError naming the
// file path and the dataset. HDF5's own error printing is switched off.
#include <hdf5.h>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/model/vec.hpp"

namespace shellsph::h5 {

// Owns an HDF5 identifier; closes it with the function given.
class Id {
 public:
  Id() = default;
  Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Id(Id&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Id& operator=(Id&& o) noexcept;
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() { reset(); }
  hid_t get() const { return id_; }
  void reset();
  // Gives up ownership (the caller closes the identifier and sees the close's status).
  hid_t release() {
    const hid_t id = id_;
    id_ = -1;
    return id;
  }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

// Switches off HDF5's automatic error stack printing (once per process).
void silence_errors();
// Sets a creation property list (file, group: links = true; dataset: false) so that links and
// attributes stay in the object headers, which the file format checksums (h5_node.cpp).
void keep_compact(hid_t create_list, bool links);

// What a save writes, taken down as it is written (Node::record_into), so that the save's
// digest is had without reading the file back: recorded_digest gives the value content_digest
// computes from the file (the file's types of the data being the native ones written).
class Recorder {
 public:
  struct Object {
    bool dataset = false;
    std::map<std::string, std::string> attributes;  // name -> the digest's bytes after the name
    std::string body;                               // a dataset's shape, type and bytes
    std::map<std::string, std::unique_ptr<Object>> children;
  };
  Object root;
};

// A group (or the file root) and its path inside the file, for messages.
class Node {
 public:
  Node(hid_t id, std::string file, std::string path)
      : id_(id), file_(std::move(file)), path_(std::move(path)) {}

  Node create_group(const std::string& name);
  Node open_group(const std::string& name) const;
  bool has(const std::string& name) const;
  std::vector<std::string> children() const;  // names in the group, sorted
  // Every child group, in name order, opened from the one pass over the links: a group's
  // links are kept in its object header (keep_compact), where a lookup by name scans them
  // all, so opening n children by name would take time quadratic in n.
  std::vector<Node> child_groups() const;
  std::string where(const std::string& name) const;  // "/frames/00001/displacement"
  [[noreturn]] void fail(const std::string& name, const std::string& why) const;

  // Arrays. `cols` = 1 writes a 1-D dataset [n]; otherwise [n, cols]. Doubles must be finite.
  void write_doubles(const std::string& name, const double* data, std::vector<hsize_t> dims);
  void write(const std::string& name, const std::vector<double>& v);
  void write(const std::string& name, const std::vector<Vec3>& v);
  void write(const std::string& name, const std::vector<std::array<double, 2>>& v);
  void write(const std::string& name, const std::vector<int>& v, hsize_t cols = 1);
  void write(const std::string& name, const std::vector<long>& v);
  void write(const std::string& name, const std::vector<std::string>& v);
  void write_text(const std::string& name, const std::string& text);  // scalar string

  // Reads check rank and trailing dimensions and return the flat data; dims receives the shape.
  std::vector<double> read_doubles(const std::string& name, std::vector<hsize_t> trailing,
                                   std::vector<hsize_t>* dims = nullptr) const;
  std::vector<double> read_scalars(const std::string& name) const;
  std::vector<Vec3> read_vec3(const std::string& name) const;
  std::vector<std::array<double, 2>> read_vec2(const std::string& name) const;
  std::vector<int> read_ints(const std::string& name, hsize_t cols = 1) const;
  std::vector<long> read_longs(const std::string& name) const;
  std::vector<std::string> read_strings(const std::string& name) const;
  std::string read_text(const std::string& name) const;

  // Attributes on this group.
  void attr(const std::string& name, double v);
  void attr(const std::string& name, long v);
  void attr(const std::string& name, const std::string& v);
  double attr_double(const std::string& name) const;
  long attr_long(const std::string& name) const;
  std::string attr_string(const std::string& name) const;
  bool has_attr(const std::string& name) const;

  hid_t id() const { return id_; }
  const std::string& file() const { return file_; }

  // From now on this group (the root) and the groups, datasets and attributes made from it
  // are recorded in `r` as they are written.
  void record_into(Recorder& r) { recorded_ = &r.root; }
  // The record of a dataset or attribute just written (h5_node.cpp's writers).
  void record_dataset(const std::string& name, hid_t type, const void* data,
                      const std::vector<hsize_t>& dims);
  void record_attribute(const std::string& name, hid_t type, const void* data);

 private:
  hid_t id_;
  Id owned_;
  std::string file_, path_;
  Recorder::Object* recorded_ = nullptr;
};

// "00042": the name of the k-th member of a numbered group.
std::string numbered(std::size_t k);

// The root attribute holding content_digest at save (project.cpp, project_load.cpp).
constexpr const char* kDigestAttribute = "content_digest";

// A digest (64-bit FNV-1a, as 16 hex digits) of everything a project stores: the path and type
// of every group and dataset (in name order), every dataset's shape and stored bytes, every
// attribute's name, type and bytes, except the root's kDigestAttribute. Reads every dataset
// (a damaged one fails as in reading it: ProjectError naming it). Not a signature: it detects
// damage, not a deliberate alteration that recomputes it.
std::string content_digest(const Node& root);
// The same digest of what a recorder took down (the root's kDigestAttribute left out).
std::string recorded_digest(const Recorder& r);

}  // namespace shellsph::h5
