// Emboss / engrave / imprint / text-only (paper §3.3, "text generation", and Fig. 8): cut the
// mapped outlines into the mesh (core/cut), label T_F by the nonzero winding rule, move T_F
// by the signed offset d along a direction field and stitch side walls between each
// boundary vertex of V_pair and its copy. The base mesh is never modified: the result is a
// TextPatch (core/patch/text_patch.h); apply_patch turns it into the output mesh.
// Every patch is judged by an exact intersection check against itself and the surface near
// it (core/patch/find_intersections.h); an invalid one says what collides where and the
// largest offset of the same sign that is valid (docs/ARCHITECTURE.md, "Output checks").
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/patch/text_patch.h"
#include "core/cut/embed_contours.h"
#include "core/cut/label_winding.h"
#include "core/geodesic/mesh_geometry.h"
#include "core/layout/mapped_text.h"

namespace geotext {

class SurfaceQuery;
class GroupsAhead;

enum class OffsetNormals {
  Vertex,        // per-vertex normals of the base surface: folds where |d| exceeds the
                 // radius of curvature, which on a scan is the size of its noise
  GlyphAverage,  // the paper's choice: one area-weighted normal per connected piece of text
                 // (a translation: the top never folds, but does not follow the relief)
  Smooth,        // normals smoothed over a radius of smooth_radius x |d|
                 // (core/patch/offset_directions.h); where that still intersects, a 3x wider
                 // radius, then the paper's average, and the first valid one is kept; with
                 // none valid, a mix: each piece of text takes the first valid for it
};

// One glyph's part in an intersection of the built solid.
struct GlyphCollision {
  int glyph = -1;     // MappedContour::glyph, -1 = the cut surface around the text
  std::string with;   // "itself", "glyph 'G' (glyph 0)", "the far side of a thin part",
                      // "a nearby surface", "a degenerate triangle"
  int pairs = 0;      // intersecting triangle pairs
};

struct BuildOptions {
  double offset = 0.0;     // mesh units; > 0 emboss, < 0 engrave, 0 imprint (conventions.h)
  bool text_only = false;  // true: a separate watertight solid (needs offset != 0)
  OffsetNormals normals = OffsetNormals::Smooth;
  double smooth_radius = 2.0;  // Smooth: the smoothing radius, times |offset|
  CutOptions cut;
  LabelOptions label;
  // With the MappedText given, label.min_piece_width is at least this times its em size
  // (MappedText::scale): a piece of text a thousandth of the letter height wide is no
  // feature of any font, only the sliver of an outline that crosses itself.
  double min_piece_width_em = 1e-3;
  // Ray queries on the base mesh for the thickness check of engravings; without one the
  // check is skipped (BuildReport::thickness_checked = false).
  const SurfaceQuery* query = nullptr;
  bool check_self_intersections = true;  // test the patch against itself and its surroundings
  // When the patch intersects: find the largest offset of the same sign that is valid by
  // bisection on the patch (BuildReport::max_valid_offset).
  bool find_max_valid_offset = true;
  // Cooperative cancellation (PipelineOptions::cancel): checked between the steps (cut,
  // label, offset, checks, self-intersection); once *cancel is true, throws Cancelled.
  const std::atomic<bool>* cancel = nullptr;
  // Cut each exact check in halves searched side by side: build_text sets it for a text built
  // in one piece (no other glyph group is built beside it to take the other core).
  bool cut_checks = false;
  // Given the patch merged from glyph groups built apart and the checks that judge it (where
  // the groups meet, the merged patch's topology), which it must run to the end before it
  // returns, on any core: the patch is the one build_text returns unless those checks send
  // the text to be built together. Work that needs only the patch (the output mesh) is done
  // there beside them rather than after the report (docs/ARCHITECTURE.md, "Glyphs on both
  // cores"). Not called for a text built together.
  using AroundGroupChecks = std::function<void(const TextPatch& patch, const std::function<void()>& checks)>;
  AroundGroupChecks around_group_checks;
};

struct BuildReport {
  // Milliseconds per step.
  double ms_cut = 0, ms_label = 0, ms_offset = 0, ms_checks = 0, ms_self_intersection = 0;
  // Counts.
  int contours = 0, contour_points = 0;
  int faces_cut = 0;            // base faces retriangulated by the outlines
  int fast_path_faces = 0, cdt_faces = 0, crossing_points = 0;
  int text_faces = 0;           // |T_F|: region triangles with nonzero winding
  int enclosed_base_faces = 0;  // untouched base faces inside the text
  int v_pair = 0;               // |V_pair|: boundary vertices, each with its offset copy
  int wall_faces = 0;
  int patch_vertices = 0, patch_faces = 0;
  int glyph_groups = 1;         // groups of glyphs built apart (1: the text was built together)
  int replaced_faces = 0;
  int output_faces = 0;         // base faces - replaced + patch faces (or patch faces, text-only)
  // Geometry.
  double text_area = 0;         // area of T_F on the base surface
  double volume_change = 0;     // output volume - base volume (text-only: the solid's volume)
  // Guarantees, checked locally around the patch (the base elsewhere is left as it was).
  bool winding_consistent = true;
  std::vector<int> inconsistent_glyphs;  // glyphs (MappedContour::glyph) where it failed, sorted
  bool seamless = false;        // every patch edge meets exactly one opposite edge, same orientation
  bool manifold = false;        // every patch vertex has a single fan of faces
  int self_intersections = -1;  // intersecting triangle pairs in and around the patch (exact);
                                // -1 = not checked
  bool valid_solid = false;     // checked: no intersecting pair, seamless and manifold
  std::vector<GlyphCollision> collisions;  // what intersects, per glyph (empty when valid)
  // When not valid and searched: the largest offset of the same sign (|.| <= |offset|) whose
  // patch is valid, found by bisection (0: none, not even a small one).
  std::optional<double> max_valid_offset;
  std::string offset_field;     // the direction field used: "vertex", "average", "smooth",
                                // "smooth (wide)" (Smooth falls back in that order), or
                                // "per piece (smooth, average)": the fields mixed per piece
                                // of text when none is valid for the whole
  std::string invalid_reason;   // when not valid: one sentence naming glyphs, what collides
                                // and the largest valid offset (for an error message)
  int folded_faces = 0;         // offset faces whose normal turned over (d beyond a curvature radius)
  // With a text part asked for: its intersecting triangle pairs (exact, the solid against
  // itself); -1 = none made or not checked.
  int text_part_intersections = -1;
  bool thickness_checked = false;
  std::vector<std::string> warnings;  // name the glyph
};

// The report's counts of `patch`: its vertices, faces and replaced faces, and the output's
// faces (the patch alone for a text-only solid).
void count_patch(const Mesh& mesh, const TextPatch& patch, bool text_only, BuildReport& report);

// Builds the text patch of `text` on `mesh` (geom = make_mesh_geometry(mesh)). Throws
// InputError for a non-finite or absurd offset, a text-only build with offset 0, or outlines
// that do not lie on the mesh; expected problems (deep offsets, inconsistent winding) are
// warnings in the report.
// `text_part`, when given for an emboss or engraving, receives the text's own watertight
// solid (a text-only patch) offset along the same directions as the returned patch: the
// raised volume of an embossing, the removed volume of an engraving (a 3MF's text part).
// Imprints and text-only builds leave it untouched.
// `ahead`, when given, holds glyph groups of `text` built while it was laid out
// (core/patch/build_groups_ahead.h), made with the same `opt` and `text_part` request: those
// of the final grouping are taken instead of built again.
TextPatch build_text(const Mesh& mesh, const MeshGeometry& geom, const MappedText& text,
                     const BuildOptions& opt = {}, BuildReport* report = nullptr,
                     TextPatch* text_part = nullptr, GroupsAhead* ahead = nullptr);

// The same from contours directly (glyph names in warnings then come from `text`, if given).
// Groups of glyphs whose outlines share no face (core/patch/glyph_groups.h) are built on
// all cores, each by build_text_together, and merged in group order, so the output does not
// depend on the thread count; their meeting is checked exactly. Where the groups turn out
// not to be apart (one encloses faces another cuts, their solids meet), or any group is not
// a valid solid, throws, or has inconsistent winding, the text is built together instead,
// so errors, collisions and the largest valid offset are those of the whole text.
TextPatch build_text(const Mesh& mesh, const MeshGeometry& geom,
                     const std::vector<const MappedContour*>& contours,
                     const BuildOptions& opt = {}, BuildReport* report = nullptr,
                     const MappedText* text = nullptr, TextPatch* text_part = nullptr,
                     GroupsAhead* ahead = nullptr);

// Every contour in one cut, labelled, offset and checked together, on the calling thread.
TextPatch build_text_together(const Mesh& mesh, const MeshGeometry& geom,
                              const std::vector<const MappedContour*>& contours,
                              const BuildOptions& opt = {}, BuildReport* report = nullptr,
                              const MappedText* text = nullptr, TextPatch* text_part = nullptr);

// build_text_together in two halves, for a caller building several texts side by side (glyph
// groups): draft_text cuts, labels and makes the first direction field's patch, unchecked;
// finish_text checks it and goes on as build_text_together does, with the same result.
// Drafting every text before finishing any lets the checks, most of the work, spread over
// the cores that come free (docs/ARCHITECTURE.md, "Glyphs on both cores"). A draft keeps
// references to the mesh, its geometry, the contours and the text; draft_text throws what
// build_text_together throws before its checks.
struct TextDraft;
struct TextDraftDeleter {
  void operator()(TextDraft* draft) const;
};
using TextDraftPtr = std::unique_ptr<TextDraft, TextDraftDeleter>;
TextDraftPtr draft_text(const Mesh& mesh, const MeshGeometry& geom,
                        const std::vector<const MappedContour*>& contours, const BuildOptions& opt = {},
                        const MappedText* text = nullptr);
TextPatch finish_text(TextDraftPtr draft, BuildReport* report = nullptr, TextPatch* text_part = nullptr);

}  // namespace geotext
