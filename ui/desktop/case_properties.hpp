#pragma once
// The editable parameters of a case, as the case tree and the property editor present them: a
// thin adapter over the case schema (core/schema/case_schema.hpp), which gives each field its
// JSON path (the same path the core's InputError names), label, unit, tooltip, human-readable
// choices, special value ("automatic") and where it applies. Only the fields that apply to the
// case are listed (properties_for). No widgets here: unit-testable.
#include <QString>
#include <QStringList>
#include <QVariant>
#include <functional>
#include <string>
#include <vector>

#include "core/model/case.hpp"

namespace shellsph::desktop {

enum class Section { Geometry, Material, Supports, Loads, Discretisation, Analysis, Outputs };
const std::vector<Section>& all_sections();
QString section_name(Section s);

// A node of the case tree: a section, or one item in a section's list.
enum class NodeKind { Section, Support, Load, Probe, Line };
struct NodeRef {
  Section section = Section::Geometry;
  NodeKind kind = NodeKind::Section;
  int index = -1;
  bool operator==(const NodeRef& o) const {
    return section == o.section && kind == o.kind && index == o.index;
  }
};

enum class PropKind { Number, Integer, Choice, Bool, Text, Vector };

struct Property {
  std::string path;  // JSON path, e.g. "geometry.thickness", "supports.1.type"
  QString label;
  QString unit;  // SI unit shown next to the value ("" for dimensionless)
  PropKind kind = PropKind::Number;
  QStringList choices;        // Choice: the names used in case files
  QStringList choice_labels;  // Choice: what the user reads ("Kinetic damping")
  QString tooltip;
  QString file_filter;  // Text: a file path chosen with this dialog filter ("" = plain text)
  // Number, Integer: a special value shown as text instead of the number ("automatic" for -1).
  bool has_special = false;
  double special = 0;
  QString special_text;
  std::function<QVariant(const Case&)> get;  // Number: double, Integer: qlonglong, Choice/Text:
                                             // QString, Bool: bool, Vector: QString "x, y, z"
  std::function<void(Case&, const QVariant&)> set;
};

// The properties shown for a tree node, given the current case (visibility follows the
// geometry type, analysis type, load type, support type, static method...).
std::vector<Property> properties_for(const Case& c, const NodeRef& node);
// Finds a property by path among those currently visible anywhere (nullptr semantics: empty
// path in the result when not found).
Property find_property(const Case& c, const std::string& path);
// The edge names of the generated patch for a geometry (case.hpp documents them).
QStringList edge_name_list(const Case& c);

// What can be attached to a named edge, a surface region or a particle picked in the 3D view,
// read from the case schema (core/schema), not listed here: on an edge, every support condition
// of supports.type but `free` (which adds no condition) and the load types whose `edge` field
// applies; on a region, the load types whose `region` field applies once `area` is `region`; at a
// point, the support conditions whose `location` applies once `on` is `point` and the load types
// whose `location` applies.
enum class AttachTarget { Edge, Region, Point };
struct AttachOption {
  bool support = false;  // a support (supports.N.type), else a load (loads.N.type)
  std::string type;      // the type's name in case files ("clamped", "line_load")
  QString label;         // the schema's label of that choice ("Clamped", "Line load along an edge")
};
std::vector<AttachOption> attach_options(const Case& c, AttachTarget target);
// Appends to `c` the support or load `option` acting on the edge or region `name`, or (Point) at
// `location` [m], its fields set through the schema rows (supports.N.edge, .on, .location,
// loads.N.edge, .area, .region, .location); every other field keeps the default of an item added
// by hand. Returns the new item's node. Throws std::invalid_argument when the option does not fit
// the target.
NodeRef attach(Case& c, const AttachOption& option, AttachTarget target, const std::string& name,
               const Vec3& location = {0, 0, 0});

// Parsing of typed text: numbers in C locale with scientific notation ("2.1e11", "1E-3").
bool parse_number(const QString& text, double* out);
bool parse_vector(const QString& text, Vec3* out);  // "x, y, z" or "x y z"
QString format_number(double v);
QString format_vector(const Vec3& v);

// A short label for a list item in the tree ("x_min: clamped", "pressure 1e+06 Pa").
QString node_label(const Case& c, const NodeRef& node);

}  // namespace shellsph::desktop
