// The edits the editor's tools and panels make, each one undoable step on an
// EditorDocument (a drag is one step: wrap move_point calls in a gesture).
#pragma once

#include <array>
#include <cstddef>

#include "core/geodesic/surface_point.h"
#include "editor/app/document.h"
#include "editor/app/item_validity.h"

namespace geotext::editor {

// The text item a new document starts with, and "Add item" adds, scaled to a model whose
// bounding box diagonal is `diagonal` (text height 6% of it, imprint).
ProjectItem default_item(double diagonal);

// The Normals combo's entries in the order shown: the default (ProjectItem::normal_mode)
// first; labels are their project-file names (to_string). The combo index maps through
// this, never by casting to OffsetNormals.
inline constexpr std::array<OffsetNormals, 3> kNormalModeChoices = {
    OffsetNormals::Smooth, OffsetNormals::Vertex, OffsetNormals::GlyphAverage};
// The combo index of `m` (0 for a value not in the list).
int normal_mode_choice(OffsetNormals m);

ProjectCurvePoint curve_point(const SurfacePoint& p, const Vec3& position);

void add_item(EditorDocument& doc, const ProjectItem& item);
void remove_item(EditorDocument& doc, size_t item);
void set_item(EditorDocument& doc, size_t item, const ProjectItem& value, const char* label);
void append_point(EditorDocument& doc, size_t item, const ProjectCurvePoint& p);
// Inserts before index `at` (0 <= at <= size).
void insert_point(EditorDocument& doc, size_t item, size_t at, const ProjectCurvePoint& p);
void move_point(EditorDocument& doc, size_t item, size_t index, const ProjectCurvePoint& p);
void delete_point(EditorDocument& doc, size_t item, size_t index);
void set_closed(EditorDocument& doc, size_t item, bool closed);
// What one mesh unit is (the project's "unit"): one undo step; no geometry changes.
void set_unit(EditorDocument& doc, LengthUnit unit);
// Sets the item's offset to v.max_valid_offset, one undo step "use largest valid offset"
// like a move of the offset slider. Returns false (and edits nothing) when v is not
// Invalid or has no searched offset.
bool use_largest_valid_offset(EditorDocument& doc, size_t item, const ItemValidity& v);

}  // namespace geotext::editor
