#include "ui/scene/fields.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/model/errors.hpp"

namespace shellsph::scene {
namespace {

struct FieldRow {
  Field field;
  const char* key;
  const char* label;
  const char* unit;
  bool is_signed;
};

const FieldRow kFields[] = {
    {Field::DisplacementMagnitude, "displacement", "Displacement magnitude", "m", false},
    {Field::DisplacementX, "ux", "Displacement x", "m", true},
    {Field::DisplacementY, "uy", "Displacement y", "m", true},
    {Field::DisplacementZ, "uz", "Displacement z", "m", true},
    {Field::RotationMagnitude, "rotation", "Rotation magnitude", "rad", false},
    {Field::RotationX, "rx", "Rotation x", "rad", true},
    {Field::RotationY, "ry", "Rotation y", "rad", true},
    {Field::RotationZ, "rz", "Rotation z", "rad", true},
    {Field::MembraneN11, "n11", "Membrane force n11", "N/m", true},
    {Field::MembraneN22, "n22", "Membrane force n22", "N/m", true},
    {Field::MembraneN12, "n12", "Membrane force n12", "N/m", true},
    {Field::MomentM11, "m11", "Bending moment m11", "N m/m", true},
    {Field::MomentM22, "m22", "Bending moment m22", "N m/m", true},
    {Field::MomentM12, "m12", "Twisting moment m12", "N m/m", true},
    {Field::ShearQ1, "q1", "Transverse shear q1", "N/m", true},
    {Field::ShearQ2, "q2", "Transverse shear q2", "N/m", true},
    {Field::VonMises, "von_mises", "von Mises stress", "Pa", false},
    {Field::MembraneN1, "n_1", "Principal membrane force n_I", "N/m", true},
    {Field::MembraneN2, "n_2", "Principal membrane force n_II", "N/m", true},
    {Field::MomentM1, "m_1", "Principal moment m_I", "N m/m", true},
    {Field::MomentM2, "m_2", "Principal moment m_II", "N m/m", true},
    {Field::StressS1, "stress_1", "Principal stress \u03c3_I", "Pa", true},
    {Field::StressS2, "stress_2", "Principal stress \u03c3_II", "Pa", true},
};

// Sign conventions (docs/user-guide.md, "Rendering"): resultants are per unit length in the
// particle's local frame (1, 2, n); the stress at height z along n is n/h + 12 m z / h^3.
const char* sign_note_of(Field f) {
  switch (f) {
    case Field::MembraneN11:
      return "n11 > 0: tension along local direction 1";
    case Field::MembraneN22:
      return "n22 > 0: tension along local direction 2";
    case Field::MembraneN12:
      return "n12 > 0: shear on the +1 face towards +2";
    case Field::MomentM11:
      return "m11 > 0: tension on the top (+n) face along 1";
    case Field::MomentM22:
      return "m22 > 0: tension on the top (+n) face along 2";
    case Field::MomentM12:
      return "m12 > 0: top-face shear on the +1 face towards +2";
    case Field::ShearQ1:
      return "q1 > 0: force along +n on the +1 face";
    case Field::ShearQ2:
      return "q2 > 0: force along +n on the +2 face";
    case Field::MembraneN1:
    case Field::MembraneN2:
      return "> 0: tension; lines: direction of n_I";
    case Field::MomentM1:
    case Field::MomentM2:
      return "> 0: tension on the top (+n) face; lines: direction of m_I";
    case Field::StressS1:
    case Field::StressS2:
      return "> 0: tension; lines: direction of \u03c3_I";
    default:
      break;
  }
  return "";
}

const FieldRow& row(Field f) {
  for (const FieldRow& r : kFields)
    if (r.field == f) return r;
  return kFields[0];
}

std::string allowed_fields() {
  std::string s;
  for (const FieldRow& r : kFields) s += (s.empty() ? "" : ", ") + std::string(r.key);
  return s;
}

const std::vector<double>& von_mises_array(const Frame& frame, ShellSurface surface) {
  switch (surface) {
    case ShellSurface::Top:
      return frame.von_mises_top;
    case ShellSurface::Bottom:
      return frame.von_mises_bottom;
    case ShellSurface::Mid:
      break;
  }
  return frame.von_mises_mid;
}

// Vector array and component (0..2, or 3 = magnitude) of a vector-valued field.
const std::vector<Vec3>* vector_source(const Frame& frame, Field f, int& component) {
  const int idx = static_cast<int>(f);
  if (idx <= static_cast<int>(Field::DisplacementZ)) {
    component = idx == 0 ? 3 : idx - 1;
    return &frame.displacement;
  }
  if (idx <= static_cast<int>(Field::RotationZ)) {
    component = idx == 4 ? 3 : idx - 5;
    return &frame.rotation;
  }
  if (idx <= static_cast<int>(Field::MembraneN12)) {
    component = idx - static_cast<int>(Field::MembraneN11);
    return &frame.membrane;
  }
  if (idx <= static_cast<int>(Field::MomentM12)) {
    component = idx - static_cast<int>(Field::MomentM11);
    return &frame.moment;
  }
  return nullptr;
}

}  // namespace

const std::vector<Field>& all_fields() {
  static const std::vector<Field> fields = [] {
    std::vector<Field> v;
    for (const FieldRow& r : kFields) v.push_back(r.field);
    return v;
  }();
  return fields;
}

FieldInfo field_info(FieldSelection sel) {
  const FieldRow& r = row(sel.field);
  FieldInfo info{r.key, r.label, r.unit, r.is_signed, sign_note_of(sel.field)};
  if (sel.field == Field::VonMises || sel.field == Field::StressS1 || sel.field == Field::StressS2)
    info.label += std::string(" (") + to_string(sel.surface) + ")";
  return info;
}

int local_directions(Field f) {
  switch (f) {
    case Field::MembraneN11:
    case Field::MomentM11:
    case Field::ShearQ1:
      return 1;
    case Field::MembraneN22:
    case Field::MomentM22:
    case Field::ShearQ2:
      return 2;
    case Field::MembraneN12:
    case Field::MomentM12:
      return 3;
    default:
      break;
  }
  return is_principal(f) ? 4 : 0;
}

bool is_principal(Field f) {
  return f == Field::MembraneN1 || f == Field::MembraneN2 || f == Field::MomentM1 ||
         f == Field::MomentM2 || f == Field::StressS1 || f == Field::StressS2;
}

bool is_resultant(Field f) {
  return static_cast<int>(f) >= static_cast<int>(Field::MembraneN11);
}

Field field_from_string(const std::string& name, const std::string& path) {
  if (name == "u_mag") return Field::DisplacementMagnitude;
  if (name == "r_mag") return Field::RotationMagnitude;
  for (const FieldRow& r : kFields)
    if (name == r.key) return r.field;
  throw InputError(path, "unknown field '" + name + "'; allowed: " + allowed_fields());
}

ShellSurface surface_from_string(const std::string& name, const std::string& path) {
  if (name == "top") return ShellSurface::Top;
  if (name == "mid") return ShellSurface::Mid;
  if (name == "bottom") return ShellSurface::Bottom;
  throw InputError(path, "unknown surface '" + name + "'; allowed: top, mid, bottom");
}

const char* to_string(ShellSurface s) {
  switch (s) {
    case ShellSurface::Top:
      return "top";
    case ShellSurface::Bottom:
      return "bottom";
    case ShellSurface::Mid:
      break;
  }
  return "mid";
}

DisplayUnit display_unit(const std::string& si_unit, double max_abs) {
  const bool small_units = si_unit == "m" || si_unit == "rad" || si_unit == "s";
  const int lo = small_units ? -9 : 0, hi = small_units ? 0 : 9;
  int e = 0;
  if (max_abs > 0 && std::isfinite(max_abs)) {
    e = 3 * static_cast<int>(std::floor(std::log10(max_abs) / 3.0));
    e = std::clamp(e, lo, hi);
  }
  static const char* prefixes[] = {"n", "\u00b5", "m", "", "k", "M", "G"};
  return {prefixes[e / 3 + 3] + si_unit, std::pow(10.0, -e)};
}

namespace {

// Stress (s11, s22, s12) on a shell surface: n / h + z 12 m / h^3 at z = +-h/2 (or 0).
Vec3 surface_stress(const Vec3& n, const Vec3& m, double h, ShellSurface s) {
  const double z = s == ShellSurface::Top ? 1.0 : s == ShellSurface::Bottom ? -1.0 : 0.0;
  return (1.0 / h) * n + (z * 6.0 / (h * h)) * m;
}

// The in-plane tensor (t11, t22, t12) whose principal values and directions a principal field
// shows, at every particle: n, m, or the stress on the selected surface. The one place that
// knows which tensor belongs to which principal field.
std::vector<Vec3> principal_tensors(const Frame& frame, FieldSelection sel,
                                    const std::vector<double>& thickness) {
  require(is_principal(sel.field), "field",
          "'" + field_info(sel).key + "' has no principal direction");
  require(!frame.membrane.empty() && frame.moment.size() == frame.membrane.size(), "field",
          "frame has no resultants for field '" + field_info(sel).key + "'");
  const bool stress = sel.field == Field::StressS1 || sel.field == Field::StressS2;
  if (!stress)
    return sel.field == Field::MembraneN1 || sel.field == Field::MembraneN2 ? frame.membrane
                                                                            : frame.moment;
  std::vector<Vec3> out(frame.membrane.size());
  for (std::size_t a = 0; a < out.size(); ++a) {
    require(a < thickness.size() && thickness[a] > 0, "field",
            "principal stresses need the shell thickness of every particle");
    out[a] = surface_stress(frame.membrane[a], frame.moment[a], thickness[a], sel.surface);
  }
  return out;
}

}  // namespace

std::vector<double> principal_angles(const Frame& frame, FieldSelection sel,
                                     const std::vector<double>& thickness) {
  const std::vector<Vec3> t = principal_tensors(frame, sel, thickness);
  std::vector<double> out(t.size());
  for (std::size_t a = 0; a < out.size(); ++a)
    out[a] = 0.5 * std::atan2(2 * t[a][2], t[a][0] - t[a][1]);
  return out;
}

std::vector<double> field_values(const Frame& frame, FieldSelection sel,
                                 const std::vector<double>& thickness) {
  const std::string missing = "frame has no values for field '" + field_info(sel).key + "'";
  if (is_principal(sel.field)) {
    // Principal values: centre +- radius of Mohr's circle (I the larger).
    const double sign = sel.field == Field::MembraneN1 || sel.field == Field::MomentM1 ||
                                sel.field == Field::StressS1
                            ? 1.0
                            : -1.0;
    const std::vector<Vec3> t = principal_tensors(frame, sel, thickness);
    std::vector<double> out(t.size());
    for (std::size_t a = 0; a < out.size(); ++a)
      out[a] = 0.5 * (t[a][0] + t[a][1]) + sign * std::hypot(0.5 * (t[a][0] - t[a][1]), t[a][2]);
    return out;
  }
  if (sel.field == Field::VonMises) {
    const std::vector<double>& v = von_mises_array(frame, sel.surface);
    require(!v.empty(), "field", missing);
    return v;
  }
  if (sel.field == Field::ShearQ1 || sel.field == Field::ShearQ2) {
    require(!frame.shear.empty(), "field", missing);
    const int c = sel.field == Field::ShearQ1 ? 0 : 1;
    std::vector<double> out(frame.shear.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = frame.shear[i][c];
    return out;
  }
  int c = 0;
  const std::vector<Vec3>* src = vector_source(frame, sel.field, c);
  require(src && !src->empty(), "field", missing);
  std::vector<double> out(src->size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = c == 3 ? norm((*src)[i]) : (*src)[i][c];
  return out;
}

namespace {
void extend(std::pair<double, double>& r, const std::vector<double>& v) {
  for (double x : v) {
    if (!std::isfinite(x)) continue;
    r.first = std::min(r.first, x);
    r.second = std::max(r.second, x);
  }
}
std::pair<double, double> empty_range() {
  return {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
}
std::pair<double, double> finish(std::pair<double, double> r) {
  return r.first <= r.second ? r : std::make_pair(0.0, 0.0);
}
}  // namespace

std::pair<double, double> field_range(const Frame& frame, FieldSelection sel,
                                      const std::vector<double>& thickness) {
  auto r = empty_range();
  extend(r, field_values(frame, sel, thickness));
  return finish(r);
}

std::pair<double, double> field_range(const std::vector<Frame>& frames, FieldSelection sel,
                                      const std::vector<double>& thickness) {
  auto r = empty_range();
  for (const Frame& f : frames) extend(r, field_values(f, sel, thickness));
  return finish(r);
}

std::pair<double, double> value_range(const std::vector<double>& values) {
  auto r = empty_range();
  extend(r, values);
  return finish(r);
}

}  // namespace shellsph::scene
