// Project files: RunResult + ShellModel <-> HDF5 (layout documented in project.hpp).
#include "core/io/project.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/geometry/mesh_source.hpp"
#include "core/geometry/shape.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/case_json.hpp"
#include "core/io/h5_node.hpp"
#include "core/model/errors.hpp"
#include "core/simulation/frame_fields.hpp"

namespace shellsph {

namespace {

using h5::Node;
using h5::numbered;

herr_t close_file(hid_t id) {
  return H5Fclose(id);
}

// ---- saving -------------------------------------------------------------------------------

// The imported surface the run used (geometry type mesh), so that the project reopens and reruns
// without the mesh file: /surface with the triangles as read (after the unit scale), the file's
// numbering, named groups, and the key it was read as (geometry::mesh_key).
void save_surface(Node& root, const Case& c) {
  if (geometry::shape_of(c.geometry.type).parametric()) return;
  const auto mesh = geometry::surface_mesh(c.geometry, c.discretisation.spacing);
  Node s = root.create_group("surface");
  s.attr("read_as", geometry::mesh_key(c.geometry, c.discretisation.spacing));
  s.attr("source", mesh->source);
  s.attr("welded", static_cast<long>(mesh->welded));
  s.write("nodes", mesh->nodes);
  std::vector<int> tri;
  for (const auto& t : mesh->triangles) tri.insert(tri.end(), t.begin(), t.end());
  s.write("triangles", tri, 3);
  if (!mesh->node_tags.empty()) s.write("node_tags", mesh->node_tags);
  if (!mesh->triangle_tags.empty()) s.write("triangle_tags", mesh->triangle_tags);
  if (!mesh->node_normals.empty()) s.write("node_normals", mesh->node_normals);
  std::vector<std::string> edge_names, region_names;
  for (const auto& [name, segments] : mesh->edge_groups) {
    if (segments.empty()) continue;
    std::vector<int> flat;
    for (const auto& seg : segments) flat.insert(flat.end(), seg.begin(), seg.end());
    s.write("edge_group_" + std::to_string(edge_names.size()), flat, 2);
    edge_names.push_back(name);
  }
  for (const auto& [name, triangles] : mesh->region_groups) {
    if (triangles.empty()) continue;
    s.write("region_group_" + std::to_string(region_names.size()), triangles);
    region_names.push_back(name);
  }
  if (!edge_names.empty()) s.write("edge_group_names", edge_names);
  if (!region_names.empty()) s.write("region_group_names", region_names);
}

void save_model(Node& root, const ShellModel& m) {
  Node model = root.create_group("model");
  model.attr("spacing", m.spacing);
  model.attr("flat", static_cast<long>(m.flat));
  Node p = model.create_group("particles");
  p.write("position", m.particles.position);
  p.write("normal", m.particles.normal);
  p.write("tangent1", m.particles.tangent1);
  p.write("tangent2", m.particles.tangent2);
  p.write("area", m.particles.area);
  p.write("thickness", m.particles.thickness);
  p.write("surface_coords", m.particles.surface_coords);
  Node s = model.create_group("stress_points");
  s.write("position", m.stress_points.position);
  s.write("normal", m.stress_points.normal);
  s.write("tangent1", m.stress_points.tangent1);
  s.write("tangent2", m.stress_points.tangent2);
  s.write("weight", m.stress_points.weight);
  s.write("thickness", m.stress_points.thickness);
  Node edges = model.create_group("edges");
  for (const auto& [name, indices] : m.edges) edges.write(name, indices);
  std::vector<int> tri;
  for (const auto& t : m.triangles) tri.insert(tri.end(), t.begin(), t.end());
  model.write("triangles", tri, 3);
}

void save_frame(Node& g, const Frame& f) {
  g.attr("time", f.time);
  g.attr("step", f.step);
  for_each_frame_field(f, [&](const FrameFieldInfo& info, const auto& v) { g.write(info.key, v); });
}

void save_frames(Node& root, const std::vector<Frame>& frames) {
  Node all = root.create_group("frames");
  for (std::size_t k = 0; k < frames.size(); ++k) {
    Node g = all.create_group(numbered(k));
    save_frame(g, frames[k]);
  }
}

// The stability check of a nonlinear static run (issue 18), with its mode as a frame. Runs
// that were not checked write nothing (their files read as before the check existed).
void save_stability(Node& root, const StabilityReport& st) {
  if (st.verdict == Stability::NotChecked && st.message.empty()) return;
  Node g = root.create_group("stability");
  g.attr("verdict", std::string(to_string(st.verdict)));
  g.attr("negative", static_cast<long>(st.negative));
  g.attr("unloaded", st.unloaded);
  g.attr("ratio", st.ratio);
  g.attr("seconds", st.seconds);
  g.attr("message", st.message);
  g.write("lowest", st.lowest);
  if (!st.mode.displacement.empty()) {
    Node m = g.create_group("mode");
    save_frame(m, st.mode);
  }
}

void save_series(Node& root, const RunResult& r) {
  Node probes = root.create_group("probes");
  std::vector<std::string> names;
  std::vector<int> particles;
  std::vector<Vec3> positions;
  for (const ProbeInfo& p : r.probes) {
    names.push_back(p.name);
    particles.push_back(p.particle);
    positions.push_back(p.position);
  }
  probes.write("name", names);
  probes.write("particle", particles);
  probes.write("position", positions);
  Node histories = root.create_group("histories");
  for (std::size_t k = 0; k < r.histories.size(); ++k) {
    Node g = histories.create_group(numbered(k));
    g.attr("name", r.histories[k].name);
    g.write("time", r.histories[k].time);
    g.write("displacement", r.histories[k].displacement);
    g.write("rotation", r.histories[k].rotation);
  }
  Node lines = root.create_group("lines");
  for (std::size_t k = 0; k < r.lines.size(); ++k) {
    const LineProfile& l = r.lines[k];
    Node g = lines.create_group(numbered(k));
    g.attr("name", l.name);
    g.write("arc_length", l.arc_length);
    g.write("position", l.position);
    std::vector<double> flat;
    for (const std::vector<Vec3>& frame : l.displacement) {
      if (frame.size() != l.arc_length.size())
        g.fail("displacement", "frame with " + std::to_string(frame.size()) +
                                   " samples; the line has " + std::to_string(l.arc_length.size()));
      for (const Vec3& u : frame) flat.insert(flat.end(), u.begin(), u.end());
    }
    g.write_doubles("displacement", flat.data(), {l.displacement.size(), l.arc_length.size(), 3});
  }
  Node reactions = root.create_group("reactions");
  for (std::size_t k = 0; k < r.reactions.size(); ++k) {
    Node g = reactions.create_group(numbered(k));
    g.attr("edge", r.reactions[k].edge);
    g.write("time", r.reactions[k].time);
    g.write("force", r.reactions[k].force);
  }
}

void save_records(Node& root, const RunResult& r) {
  std::vector<double> energies;
  for (const EnergyRecord& e : r.energies)
    energies.insert(energies.end(), {e.time, e.kinetic, e.strain, e.external_work});
  root.write_doubles("energies", energies.data(), {r.energies.size(), 4});
  Node conv = root.create_group("convergence");
  std::vector<long> steps;
  std::vector<double> residual, kinetic;
  for (const ConvergenceRecord& c : r.convergence) {
    steps.push_back(c.step);
    residual.push_back(c.residual);
    kinetic.push_back(c.kinetic_ratio);
  }
  conv.write("step", steps);
  conv.write("residual", residual);
  conv.write("kinetic_ratio", kinetic);
  root.write("log", r.log);
  root.write("stages", r.stages);
}

void save_stats_and_reference(Node& root, const RunResult& r) {
  Node stats = root.create_group("stats");
  const RunStats& s = r.stats;
  stats.attr("particles", static_cast<long>(s.particles));
  stats.attr("stress_points", static_cast<long>(s.stress_points));
  stats.attr("steps", s.steps);
  stats.attr("dt", s.dt);
  stats.attr("dt_stable", s.dt_stable);
  stats.attr("dt_limited_by", s.dt_limited_by);
  stats.attr("rotary_inertia_scale", s.rotary_inertia_scale);
  stats.attr("wall_s", s.wall_s);
  stats.attr("setup_s", s.setup_s);
  stats.attr("peak_memory_mb", s.peak_memory_mb);
  stats.attr("neighbour_rebuilds", static_cast<long>(s.neighbour_rebuilds));
  Node ref = root.create_group("reference");
  std::vector<std::string> quantity, source;
  std::vector<double> expected, computed, rel_error, tolerance;
  std::vector<int> pass;
  for (const ReferenceResult& x : r.reference) {
    quantity.push_back(x.quantity);
    source.push_back(x.source);
    expected.push_back(x.expected);
    computed.push_back(x.computed);
    rel_error.push_back(x.rel_error);
    tolerance.push_back(x.tolerance);
    pass.push_back(x.pass ? 1 : 0);
  }
  ref.write("quantity", quantity);
  ref.write("source", source);
  ref.write("expected", expected);
  ref.write("computed", computed);
  ref.write("rel_error", rel_error);
  ref.write("tolerance", tolerance);
  ref.write("pass", pass);
}

// The project is built in memory (HDF5's core driver, no backing store) and written to disk by
// write_bytes_atomically: a full disk then fails an ordinary write, never inside HDF5 (HDF5 1.10
// left a file whose flush failed in a state that crashed the process at exit, in its shutdown).
// The driver's buffer is taken over when HDF5 closes the file (file image callbacks), so the
// image is the closed file's, complete and marked closed.
class MemoryImage {
 public:
  MemoryImage() = default;
  MemoryImage(const MemoryImage&) = delete;
  MemoryImage& operator=(const MemoryImage&) = delete;
  ~MemoryImage() { std::free(kept_); }

  // A file access property list whose core driver hands its buffer to this object at close.
  void attach(hid_t access) {
    H5Pset_fapl_core(access, kIncrement, 0);
    H5FD_file_image_callbacks_t cb{};
    cb.image_malloc = [](std::size_t size, H5FD_file_image_op_t, void* self) {
      return static_cast<MemoryImage*>(self)->grow(nullptr, size);
    };
    cb.image_memcpy = [](void* dst, const void* src, std::size_t size, H5FD_file_image_op_t,
                         void*) { return std::memcpy(dst, src, size); };
    cb.image_realloc = [](void* ptr, std::size_t size, H5FD_file_image_op_t, void* self) {
      return static_cast<MemoryImage*>(self)->grow(ptr, size);
    };
    cb.image_free = [](void* ptr, H5FD_file_image_op_t op, void* self) -> herr_t {
      auto* me = static_cast<MemoryImage*>(self);
      if (op == H5FD_FILE_IMAGE_OP_FILE_CLOSE && ptr && ptr == me->live_) {
        std::free(me->kept_);
        me->kept_ = ptr, me->kept_size_ = me->live_size_;  // taken over, freed by ~MemoryImage
        me->live_ = nullptr, me->capacity_ = 0;
      } else {
        if (ptr == me->live_) me->live_ = nullptr, me->capacity_ = 0;
        std::free(ptr);
      }
      return 0;
    };
    cb.udata_copy = [](void* self) { return self; };  // the property list refers to this object
    cb.udata_free = [](void*) -> herr_t { return 0; };
    cb.udata = this;
    H5Pset_file_image_callbacks(access, &cb);
  }

  // The closed file's bytes: the buffer up to the end of file its superblock records (the
  // driver allocates in increments). Empty when HDF5 did not close the file.
  const char* data() const { return static_cast<const char*>(kept_); }
  std::size_t size() const {
    if (!kept_ || kept_size_ < 36) return 0;
    // Superblock versions 2 and 3 (HDF5 file format specification): the signature (8 bytes),
    // version, sizes of offsets and lengths, flags, then base address, superblock extension
    // address and end-of-file address, 8 bytes each: the end of file at byte 28.
    const unsigned char* b = static_cast<const unsigned char*>(kept_);
    if ((b[8] != 2 && b[8] != 3) || b[9] != 8) return kept_size_;
    std::uint64_t eof = 0;
    for (int k = 7; k >= 0; --k) eof = (eof << 8) | b[28 + k];
    return eof > 0 && eof <= kept_size_ ? static_cast<std::size_t>(eof) : kept_size_;
  }

 private:
  // The driver grows its file by this much at a time (and zeroes each new part); the buffer
  // beneath grows by doubling (grow), so a large project is not copied at every step and a
  // small one is not given megabytes to clear (4 MB steps cost the 148 kB roof project 4 MB of
  // zeroing and its page faults).
  static constexpr std::size_t kIncrement = std::size_t(64) << 10;

  // The driver's buffer of `size` bytes: `ptr` itself while the capacity holds it.
  void* grow(void* ptr, std::size_t size) {
    if (ptr && ptr == live_ && size <= capacity_) {
      live_size_ = size;
      return ptr;
    }
    const std::size_t cap = ptr && ptr == live_ ? std::max(size, 2 * capacity_) : size;
    void* p = ptr ? std::realloc(ptr, cap) : std::malloc(cap);
    if (p) live_ = p, live_size_ = size, capacity_ = cap;
    return p;
  }

  void* live_ = nullptr;  // the driver's current buffer
  std::size_t live_size_ = 0, capacity_ = 0;
  void* kept_ = nullptr;  // the buffer of the closed file
  std::size_t kept_size_ = 0;
};

void save_to(MemoryImage& image, const std::string& shown, const ShellModel& model,
             const RunResult& r, const std::string& view) {
  // The 1.10 file format checksums all metadata (object headers, B-trees), so damage there is
  // detected too, provided links and attributes are kept out of the unchecksummed fractal
  // heap (h5::keep_compact); the data are checksummed per dataset (see h5_node.cpp).
  h5::Id access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_libver_bounds(access.get(), H5F_LIBVER_V110, H5F_LIBVER_V110);
  image.attach(access.get());
  h5::Id create(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  h5::keep_compact(create.get(), true);  // the root group's links and attributes
  h5::Id f(H5Fcreate(shown.c_str(), H5F_ACC_TRUNC, create.get(), access.get()), close_file);
  if (f.get() < 0) throw ProjectError(shown + ": cannot create the project (in memory)");
  Node root(f.get(), shown, "/");
  h5::Recorder written;  // for the digest, without reading the file back
  root.record_into(written);
  root.attr("format", std::string(kProjectFormatName));
  root.attr("format_version", static_cast<long>(kProjectFormat));
  root.attr("software_version", std::string(SHELLSPH_VERSION));
  root.attr("status", std::string(to_string(r.status)));
  root.attr("message", r.message);
  root.write_text("case", case_to_json(r.input));
  save_surface(root, r.input);
  save_model(root, model);
  save_frames(root, r.frames);
  save_stability(root, r.stability);
  save_series(root, r);
  save_records(root, r);
  save_stats_and_reference(root, r);
  if (!view.empty()) root.write_text("view", view);
  // Last: the digest of everything above, checked by every reader (project_load.cpp), from
  // the record of what was written (h5::recorded_digest: the value h5::content_digest reads
  // off the file; reading every dataset back was 40 % of the roof's save).
  root.attr(h5::kDigestAttribute, h5::recorded_digest(written));
  const herr_t closed = H5Fclose(f.release());
  if (closed < 0 || image.size() == 0)
    throw ProjectError(shown + ": cannot complete the project (HDF5 did not close it)");
}

}  // namespace

void save_project(const std::string& path, const ShellModel& model, const RunResult& result,
                  const std::string& view) {
  h5::silence_errors();
  MemoryImage image;
  save_to(image, path, model, result, view);
  try {
    write_bytes_atomically(path, image.data(), image.size());
  } catch (const std::runtime_error& e) {
    throw ProjectError(path + ": " + e.what() + " (disk full?); the previous file is unchanged");
  }
}

bool looks_like_project(const std::string& path) {
  static const char signature[8] = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};
  // Only a regular file can be a project; opening a FIFO to look would wait for a writer.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  std::ifstream in(path, std::ios::binary);
  char head[8] = {};
  return in.read(head, 8) && std::memcmp(head, signature, 8) == 0;
}

}  // namespace shellsph
