#include "ui/desktop/case_properties.hpp"

#include <QLocale>
#include <QRegularExpression>

#include "core/schema/case_schema.hpp"
#include "core/validate/validate_case.hpp"
#include "ui/desktop/file_io.hpp"

namespace shellsph::desktop {

namespace {

using schema::Kind;
using schema::Value;

QString qs(const std::string& s) {
  return QString::fromStdString(s);
}

bool parse_pair(const QString& text, std::array<double, 2>* out) {
  const QStringList parts = text.split(QRegularExpression("[,;\\s]+"), Qt::SkipEmptyParts);
  double a = 0, b = 0;
  if (parts.size() != 2 || !parse_number(parts[0], &a) || !parse_number(parts[1], &b)) return false;
  *out = {a, b};
  return true;
}

// "0, 1, 2.5" (commas, semicolons or spaces): a list of numbers; false if an entry is not one.
bool parse_numbers(const QString& text, std::vector<double>* out) {
  out->clear();
  for (const QString& part : text.split(QRegularExpression("[,;\\s]+"), Qt::SkipEmptyParts)) {
    double x = 0;
    if (!parse_number(part, &x)) return false;
    out->push_back(x);
  }
  return true;
}

QVariant to_variant(const Value& v) {
  return std::visit(
      [](const auto& x) -> QVariant {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, double>)
          return x;
        else if constexpr (std::is_same_v<T, long long>)
          return qlonglong(x);
        else if constexpr (std::is_same_v<T, bool>)
          return x;
        else if constexpr (std::is_same_v<T, std::string>)
          return qs(x);
        else if constexpr (std::is_same_v<T, Vec3>)
          return format_vector(x);
        else if constexpr (std::is_same_v<T, std::array<double, 2>>)
          return format_number(x[0]) + ", " + format_number(x[1]);
        else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
          QStringList l;
          for (const auto& e : x) l << qs(e);
          return l.join(", ");
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
          QStringList l;
          for (double e : x) l << format_number(e);
          return l.join(", ");
        } else {
          return QVariant();
        }
      },
      v);
}

// The editor's value as a schema value of the field's kind; false when the text does not parse.
bool from_variant(const schema::Field& f, const QVariant& v, Value* out) {
  switch (f.kind) {
    case Kind::Number:
      *out = v.toDouble();
      return true;
    case Kind::Integer:
      *out = static_cast<long long>(v.toLongLong());
      return true;
    case Kind::Bool:
      *out = v.toBool();
      return true;
    case Kind::Text:
    case Kind::Choice:
      *out = v.toString().toStdString();
      return true;
    case Kind::Vector3: {
      Vec3 x;
      if (!parse_vector(v.toString(), &x)) return false;
      *out = x;
      return true;
    }
    case Kind::Pair: {
      std::array<double, 2> x;
      if (!parse_pair(v.toString(), &x)) return false;
      *out = x;
      return true;
    }
    case Kind::TextList: {
      std::vector<std::string> l;
      for (const QString& e : v.toString().split(',', Qt::SkipEmptyParts))
        if (!e.trimmed().isEmpty()) l.push_back(e.trimmed().toStdString());
      *out = l;
      return true;
    }
    case Kind::NumberList: {
      std::vector<double> l;
      if (!parse_numbers(v.toString(), &l)) return false;
      *out = l;
      return true;
    }
    default:
      return false;
  }
}

PropKind prop_kind(const schema::Field& f, const Case& c) {
  switch (f.kind) {
    case Kind::Number:
      return PropKind::Number;
    case Kind::Integer:
      return PropKind::Integer;
    case Kind::Bool:
      return PropKind::Bool;
    case Kind::Choice:
      return PropKind::Choice;
    case Kind::Text:
      return f.case_choices && !f.choices_for(c).empty() ? PropKind::Choice : PropKind::Text;
    case Kind::Vector3:
    case Kind::Pair:
      return PropKind::Vector;
    default:
      return PropKind::Text;
  }
}

// Label and unit that depend on the item (a load's vector is an acceleration, a force or a
// direction).
void describe(const schema::Field& f, const Case& c, std::size_t item, Property& p) {
  if (f.section != "loads") return;
  const LoadType t = c.loads[item].type;
  if (f.key == "direction") {
    switch (t) {
      case LoadType::Gravity:
        p.label = "Acceleration", p.unit = "m/s^2";
        break;
      case LoadType::PointForce:
        p.label = "Force", p.unit = "N";
        break;
      case LoadType::LineLoad:
        p.label = "Force per length", p.unit = "N/m";
        break;
      case LoadType::PointMoment:
        p.label = "Moment", p.unit = "N m";
        break;
      default:
        p.label = "Fixed direction (optional)", p.unit = "";
    }
  } else if (f.key == "magnitude") {
    const bool moment = t == LoadType::EdgeMoment;
    p.label = moment ? "Moment per length" : "Pressure";
    p.unit = moment ? "N m/m" : "Pa";
  }
}

Property make_property(const schema::Field& f, const Case& c, std::size_t item) {
  Property p;
  p.path = f.path(item);
  p.label = qs(f.label_for(c));
  p.unit = qs(f.unit);
  p.kind = prop_kind(f, c);
  p.tooltip = qs(f.tooltip_for(c));
  const Range r = f.range_for(c);
  if (f.numeric() && r.limited())
    p.tooltip += (p.tooltip.isEmpty() ? "" : "\n") + qs("Allowed: " + r.allowed(f.unit));
  if (r.has_special)
    p.has_special = true, p.special = r.special, p.special_text = r.special_meaning;
  if (p.kind == PropKind::Choice)
    for (const schema::Choice& ch : f.choices_for(c))
      p.choices << qs(ch.name), p.choice_labels << qs(ch.label);
  if (f.roles & schema::kSurfacePath) p.file_filter = surface_file_filter();
  describe(f, c, item, p);
  const schema::Field* field = &f;
  p.get = [field, item](const Case& k) { return to_variant(field->get(k, item)); };
  p.set = [field, item](Case& k, const QVariant& v) {
    Value value;
    if (from_variant(*field, v, &value)) field->set(k, item, value);
  };
  return p;
}

std::vector<Property> props_of(const Case& c, const std::string& section, std::size_t item) {
  std::vector<Property> out;
  for (const schema::Field* f : schema::fields_in(section)) {
    if (f->kind == Kind::Object || f->kind == Kind::List) continue;
    if (f->applies_to(c, item)) out.push_back(make_property(*f, c, item));
  }
  return out;
}

const char* section_key(Section s) {
  switch (s) {
    case Section::Geometry:
      return "geometry";
    case Section::Material:
      return "material";
    case Section::Supports:
      return "supports";
    case Section::Loads:
      return "loads";
    case Section::Discretisation:
      return "discretisation";
    case Section::Analysis:
      return "analysis";
    case Section::Outputs:
      return "outputs";
  }
  return "";
}

}  // namespace

const std::vector<Section>& all_sections() {
  static const std::vector<Section> s = {
      Section::Geometry,       Section::Material, Section::Supports, Section::Loads,
      Section::Discretisation, Section::Analysis, Section::Outputs};
  return s;
}

QString section_name(Section s) {
  for (const schema::Field& f : schema::fields())
    if (f.section.empty() && f.key == section_key(s)) return qs(f.label);
  return {};
}

QStringList edge_name_list(const Case& c) {
  QStringList out;
  try {
    for (const auto& e : shellsph::edge_names(c)) out << qs(e);
  } catch (const std::exception&) {  // invalid geometry parameters: no edges to offer
  }
  return out;
}

namespace {

// The schema row of a list item's field ("supports", 3, "edge"); throws when there is none.
const schema::Field& row(const std::string& section, std::size_t item, const std::string& key) {
  const schema::Located at = schema::locate(section + "." + std::to_string(item) + "." + key);
  if (!at.field) throw std::logic_error("no schema row for " + section + "." + key);
  return *at.field;
}

void set_text(Case& c, const std::string& section, std::size_t item, const std::string& key,
              const std::string& value) {
  if (!row(section, item, key).set(c, item, Value(value)))
    throw std::invalid_argument(section + "." + std::to_string(item) + "." + key + ": '" + value +
                                "' is not allowed");
}

// The item `option` appended to `c` on the edge or region `name`, or at the particle nearest to
// `location`, its fields set; false (and `c` as it may now be, the caller discards it) when the
// schema says the target's field does not apply to it.
bool append(Case& c, const AttachOption& o, AttachTarget target, const std::string& name,
            const Vec3& location) {
  const std::string section = o.support ? "supports" : "loads";
  const std::size_t i = o.support ? c.supports.size() : c.loads.size();
  if (o.support)
    c.supports.emplace_back();
  else
    c.loads.emplace_back();
  set_text(c, section, i, "type", o.type);
  switch (target) {
    case AttachTarget::Edge:
      // A support acts on an edge unless told otherwise (supports.N.on stays "edge").
      if (!row(section, i, "edge").applies_to(c, i)) return false;
      set_text(c, section, i, "edge", name);
      return true;
    case AttachTarget::Region: {
      if (o.support || !row(section, i, "area").applies_to(c, i)) return false;
      set_text(c, section, i, "area", std::string(to_string(LoadArea::Region)));
      if (!row(section, i, "region").applies_to(c, i)) return false;
      set_text(c, section, i, "region", name);
      return true;
    }
    case AttachTarget::Point:
      if (o.support) {
        if (!row(section, i, "on").applies_to(c, i)) return false;
        set_text(c, section, i, "on", std::string(to_string(SupportTarget::Point)));
      }
      if (!row(section, i, "location").applies_to(c, i)) return false;
      return row(section, i, "location").set(c, i, Value(location));
  }
  return false;
}

}  // namespace

std::vector<AttachOption> attach_options(const Case& c, AttachTarget target) {
  std::vector<AttachOption> out;
  for (const bool support : {true, false}) {
    const schema::Field& type = row(support ? "supports" : "loads", 0, "type");
    for (const schema::Choice& choice : type.choices) {
      if (support && choice.name == to_string(SupportType::Free)) continue;
      AttachOption o{support, choice.name, qs(choice.label)};
      Case trial = c;
      if (append(trial, o, target, "edge_or_region", {0, 0, 0})) out.push_back(o);
    }
  }
  return out;
}

NodeRef attach(Case& c, const AttachOption& option, AttachTarget target, const std::string& name,
               const Vec3& location) {
  Case after = c;
  const char* where[] = {"an edge", "a region", "a point"};
  if (!append(after, option, target, name, location))
    throw std::invalid_argument((option.support ? "a support of type " : "a load of type ") +
                                option.type + " cannot act on " + where[int(target)]);
  c = std::move(after);
  return option.support ? NodeRef{Section::Supports, NodeKind::Support, int(c.supports.size()) - 1}
                        : NodeRef{Section::Loads, NodeKind::Load, int(c.loads.size()) - 1};
}

std::vector<Property> properties_for(const Case& c, const NodeRef& n) {
  const auto in = [](int i, std::size_t size) { return i >= 0 && std::size_t(i) < size; };
  switch (n.kind) {
    case NodeKind::Support:
      return in(n.index, c.supports.size()) ? props_of(c, "supports", n.index)
                                            : std::vector<Property>{};
    case NodeKind::Load:
      return in(n.index, c.loads.size()) ? props_of(c, "loads", n.index) : std::vector<Property>{};
    case NodeKind::Probe:
      return in(n.index, c.outputs.probes.size()) ? props_of(c, "outputs.probes", n.index)
                                                  : std::vector<Property>{};
    case NodeKind::Line:
      return in(n.index, c.outputs.lines.size()) ? props_of(c, "outputs.lines", n.index)
                                                 : std::vector<Property>{};
    case NodeKind::Section:
      break;
  }
  if (n.section == Section::Supports || n.section == Section::Loads) return {};
  return props_of(c, section_key(n.section), 0);
}

Property find_property(const Case& c, const std::string& path) {
  const schema::Located at = schema::locate(path);
  if (!at.field || at.item >= schema::items(c, at.field->section) ||
      !at.field->applies_to(c, at.item))
    return {};
  return make_property(*at.field, c, at.item);
}

bool parse_number(const QString& text, double* out) {
  bool ok = false;
  const double v = QLocale::c().toDouble(text.trimmed(), &ok);
  if (ok && std::isfinite(v)) *out = v;
  return ok && std::isfinite(v);
}

bool parse_vector(const QString& text, Vec3* out) {
  const QStringList parts = text.split(QRegularExpression("[,;\\s]+"), Qt::SkipEmptyParts);
  if (parts.size() != 3) return false;
  Vec3 v;
  for (int k = 0; k < 3; ++k)
    if (!parse_number(parts[k], &v[std::size_t(k)])) return false;
  *out = v;
  return true;
}

QString format_number(double v) {
  return QLocale::c().toString(v, 'g', 10);
}
QString format_vector(const Vec3& v) {
  return format_number(v[0]) + ", " + format_number(v[1]) + ", " + format_number(v[2]);
}

// The unit the editor shows for a load's field: describe() is the one place of the per-type
// units of the shared `direction` and `magnitude` rows.
QString load_unit(const Case& c, std::size_t i, const char* key) {
  for (const schema::Field& f : schema::fields())
    if (f.section == "loads" && f.key == key) return make_property(f, c, i).unit;
  return {};
}

QString node_label(const Case& c, const NodeRef& n) {
  const std::size_t i = std::size_t(n.index);
  switch (n.kind) {
    case NodeKind::Section:
      return section_name(n.section);
    case NodeKind::Support: {
      const SupportSpec& s = c.supports[i];
      const QString where =
          s.on == SupportTarget::Point ? "point (" + format_vector(s.location) + ")" : qs(s.edge);
      return QString("%1: %2").arg(where, label_of(s.type));
    }
    case NodeKind::Load: {
      const LoadSpec& l = c.loads[i];
      const bool scalar = l.type == LoadType::Pressure || l.type == LoadType::EdgeMoment;
      const QString value =
          scalar ? format_number(l.magnitude) : "(" + format_vector(l.direction) + ")";
      QString text =
          QString("%1 %2 %3")
              .arg(label_of(l.type), value, load_unit(c, i, scalar ? "magnitude" : "direction"));
      if (l.type == LoadType::LineLoad || l.type == LoadType::EdgeMoment)
        text += " on " + qs(l.edge);
      if (l.type == LoadType::Pressure && l.area == LoadArea::Region) text += " on " + qs(l.region);
      if (l.type == LoadType::Pressure && l.area == LoadArea::Box) text += " in a box";
      return text.trimmed();
    }
    case NodeKind::Probe:
      return "Probe " + qs(c.outputs.probes[i].name);
    case NodeKind::Line:
      return "Line " + qs(c.outputs.lines[i].name);
  }
  return {};
}

}  // namespace shellsph::desktop
