// The `format` section: each parameter declared once (docs/design.md §2, §5).
#include "wavedir/io/format_params.hpp"

#include "wavedir/core/error.hpp"

namespace wavedir::io {

const params::Section& format_section() {
  static const params::Section s{
      "format",
      "values of the --format file that a run overrides, so one format file serves every site (docs/formats.md)",
      {
          {"yaw_offset_deg", params::Type::Number, params::Json(), -180.0, 180.0, {},
           "added to the heading of a log read through --format in place of the format file's yaw_offset_deg: the "
           "site's magnetic declination, east positive; null: the format file's value (0 when it has none); given "
           "without --format it is an error (a canonical CSV is read as it is)",
           {}},
      }};
  return s;
}

FormatOverrides format_overrides_from_config(const nlohmann::json& config) {
  FormatOverrides o;
  if (!config.is_object() || !config.contains("format")) return o;
  const auto& yaw = params::at(config.at("format"), "yaw_offset_deg");
  if (!yaw.is_null()) o.yaw_offset_deg = yaw.get<double>();
  return o;
}

void require_format_file(const FormatOverrides& overrides, const std::string& input, const std::string& format_path) {
  if (overrides.yaw_offset_deg && format_path.empty())
    throw ConfigError("format.yaw_offset_deg: applies to a log read through --format; " + input +
                      " is a canonical CSV, read as it is");
}

}  // namespace wavedir::io
