#include "editor/app/commands.h"

#include "core/base/errors.h"

namespace geotext::editor {
namespace {

ProjectItem& item_at(Project& p, size_t item) {
  GEOTEXT_ASSERT(item < p.items.size(), "text item index out of range");
  return p.items[item];
}

}  // namespace

ProjectItem default_item(double diagonal) {
  ProjectItem item;
  item.text = "GeoText";
  item.size = diagonal > 0 ? 0.06 * diagonal : 1.0;
  item.offset = 0.0;
  return item;
}

int normal_mode_choice(OffsetNormals m) {
  for (size_t i = 0; i < kNormalModeChoices.size(); ++i)
    if (kNormalModeChoices[i] == m) return static_cast<int>(i);
  return 0;
}

ProjectCurvePoint curve_point(const SurfacePoint& p, const Vec3& position) {
  ProjectCurvePoint c;
  c.face = p.face;
  c.bary = p.bary;
  c.position = position;
  return c;
}

void add_item(EditorDocument& doc, const ProjectItem& item) {
  doc.edit("add text item", [&](Project& p) { p.items.push_back(item); });
}

void remove_item(EditorDocument& doc, size_t item) {
  doc.edit("remove text item", [&](Project& p) {
    item_at(p, item);
    p.items.erase(p.items.begin() + static_cast<std::ptrdiff_t>(item));
  });
}

void set_item(EditorDocument& doc, size_t item, const ProjectItem& value, const char* label) {
  doc.edit(label, [&](Project& p) {
    ProjectItem& it = item_at(p, item);
    auto curve = it.curve;  // panels edit parameters; the curve tool owns the points
    bool closed = it.closed;
    it = value;
    it.curve = std::move(curve);
    it.closed = closed;
  });
}

void append_point(EditorDocument& doc, size_t item, const ProjectCurvePoint& pt) {
  doc.edit("add curve point", [&](Project& p) { item_at(p, item).curve.push_back(pt); });
}

void insert_point(EditorDocument& doc, size_t item, size_t at, const ProjectCurvePoint& pt) {
  doc.edit("insert curve point", [&](Project& p) {
    auto& c = item_at(p, item).curve;
    GEOTEXT_ASSERT(at <= c.size(), "curve insert position out of range");
    c.insert(c.begin() + static_cast<std::ptrdiff_t>(at), pt);
  });
}

void move_point(EditorDocument& doc, size_t item, size_t index, const ProjectCurvePoint& pt) {
  doc.edit("move curve point", [&](Project& p) {
    auto& c = item_at(p, item).curve;
    GEOTEXT_ASSERT(index < c.size(), "curve point index out of range");
    ProjectCurvePoint moved = pt;
    moved.extra = c[index].extra;
    c[index] = moved;
  });
}

void delete_point(EditorDocument& doc, size_t item, size_t index) {
  doc.edit("delete curve point", [&](Project& p) {
    auto& c = item_at(p, item).curve;
    GEOTEXT_ASSERT(index < c.size(), "curve point index out of range");
    c.erase(c.begin() + static_cast<std::ptrdiff_t>(index));
  });
}

void set_closed(EditorDocument& doc, size_t item, bool closed) {
  doc.edit(closed ? "close curve" : "open curve",
           [&](Project& p) { item_at(p, item).closed = closed; });
}

void set_unit(EditorDocument& doc, LengthUnit unit) {
  if (doc.project().unit == unit) return;
  doc.edit("set unit to " + unit_symbol(unit), [&](Project& p) { p.unit = unit; });
}

bool use_largest_valid_offset(EditorDocument& doc, size_t item, const ItemValidity& v) {
  if (v.state != ItemValidity::State::Invalid || !v.max_valid_offset) return false;
  const double offset = *v.max_valid_offset;
  doc.edit("use largest valid offset", [&](Project& p) { item_at(p, item).offset = offset; });
  return true;
}

}  // namespace geotext::editor
