#include "editor/cli/print_checks.h"

#include "core/base/errors.h"

namespace geotext::cli {

PrintChecks read_print_checks(Args& args) {
  PrintChecks c;
  for (auto [flag, value] : {std::pair{"--min-feature", &c.min_feature}, std::pair{"--min-height", &c.min_height}})
    if (auto v = args.number(flag)) {
      if (!(*v > 0)) throw InputError(std::string(flag) + " must be a positive length in mesh units");
      *value = *v;
    }
  c.strict = args.flag("--strict");
  return c;
}

void apply_print_checks(const PrintChecks& c, LengthUnit unit, PipelineOptions& options) {
  const double mm = 1.0 / millimetres_per_unit(unit);  // one millimetre in mesh units
  options.min_feature = c.min_feature > 0 ? c.min_feature : c.strict ? 0.4 * mm : 0.0;
  options.min_height = c.min_height > 0 ? c.min_height : c.strict ? 0.4 * mm : 0.0;
  options.unit_suffix = " " + unit_symbol(unit);
}

void refuse_unprintable(const PipelineResult& result, bool strict) {
  if (!strict) return;
  std::string list;
  int n = 0;
  for (size_t i = 0; i < result.report.items.size(); ++i)
    for (const PrintFinding& f : result.report.items[i].printability) {
      list += (n++ ? "; " : "") + ("items[" + std::to_string(i) + "]: " + f.message);
    }
  if (n)
    throw InputError("not printable (--strict): " + list +
                     "; make the text larger, emboss it higher or give a smaller --min-feature; "
                     "nothing was written");
}

}  // namespace geotext::cli
