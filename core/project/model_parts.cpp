#include "core/project/model_parts.h"

#include "core/base/errors.h"
#include "core/base/format_number.h"
#include "core/patch/apply_patch.h"
#include "core/patch/merge_patches.h"

namespace geotext {
namespace {

constexpr std::array<uint8_t, 3> kBaseColour = {200, 200, 200};
constexpr std::array<uint8_t, 3> kTextColour = {220, 60, 40};  // the editor's text colour family

std::string describe(const ProjectItem& item, const ItemReport& report, LengthUnit unit) {
  std::string how = item.offset > 0 ? "embossed " : item.offset < 0 ? "engraved " : "imprinted";
  if (item.offset != 0) how += format_number(std::abs(item.offset)) + " " + unit_symbol(unit);
  if (item.text_only) how = "text solid " + format_number(std::abs(item.offset)) + " " + unit_symbol(unit) + " thick";
  const std::string font = report.font_family.empty() ? item.font : report.font_family;
  if (!item.svg.empty()) return "logo " + item.svg.filename().string() + ", " + how;
  return "\"" + item.text + "\" in " + (font.empty() ? std::string("the default font") : font) + ", " + how;
}

}  // namespace

void make_model_parts(const PipelineMesh& pm, const PipelineResult& result,
                      const std::vector<ProjectItem>& items, LengthUnit unit, ModelParts& out) {
  GEOTEXT_ASSERT(items.size() == result.items.size(), "one built item per project item");
  out = ModelParts{};
  ModelFile& file = out.file;
  file.unit = unit;
  std::string title, description;
  for (size_t i = 0; i < items.size(); ++i) {
    title += (i ? " / " : "") + (items[i].svg.empty() ? items[i].text : items[i].svg.stem().string());
    description += (i ? "; " : "") + describe(items[i], result.report.items[i], unit);
  }
  file.object_name = title;
  file.metadata = {{"Title", title}, {"Description", description}, {"Application", "GeoText"}};

  ModelPart text;
  text.name = "text";
  text.material = "text";
  text.colour = kTextColour;
  if (result.patch.text_only) {
    text.mesh = &result.output;
    file.parts.push_back(text);
    return;
  }

  // The base: the mesh with every item that is not raised above it (engraved, imprinted).
  std::vector<const TextPatch*> sunk;
  bool raised = false;
  for (size_t i = 0; i < items.size(); ++i) {
    if (items[i].offset > 0)
      raised = true;
    else
      sunk.push_back(&result.items[i].patch);
    if (items[i].offset != 0 && result.items[i].text_part.faces.empty())
      throw InputError("items[" + std::to_string(i) + "] has no text part for the 3MF (build it with text parts)");
  }
  // The output or the loaded mesh as they are (no copy); only a mix of raised and sunk items
  // needs a base of its own.
  ModelPart base;
  if (!raised) {
    base.mesh = &result.output;
    out.base_marked = result.output_text_faces;
  } else if (sunk.empty()) {
    base.mesh = &pm.mesh;
  } else {
    apply_patch(pm.mesh, merge_patches(sunk), out.base, &out.base_marked);
    base.mesh = &out.base;
  }
  base.name = "base";
  base.material = "base";
  base.colour = kBaseColour;
  if (!out.base_marked.empty()) {
    base.marked_faces = out.base_marked;
    base.marked_colour = kTextColour;
    base.marked_material = "text (on the base)";
  }
  file.parts.push_back(base);
  if (result.text_part.n_faces() > 0) {
    text.mesh = &result.text_part;
    file.parts.push_back(text);
  }
}

}  // namespace geotext
